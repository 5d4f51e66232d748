//! What predictions and repairs share beyond Algorithm 1: the robot's trials as a calibration
//! of the probability of falling ([`profeasm_core::risk`]), and each sequence's assessment.

use super::error::Result;
use super::sequences::resolve_sequences;
use crate::storage::{self, Connection, primitives::Primitive};
use profeasm_core::algorithms::Params;
use profeasm_core::batch::{AxisTables, Processed, keys_needed_by, needed_keys};
use profeasm_core::domain::RecordingKey;
use profeasm_core::ensemble::{Ensemble, EnsemblePrediction};
use profeasm_core::risk::{Assessment, Calibration, Crossing, Features, Runs, Step, Trial};
use std::collections::BTreeSet;

/// The sequences the robot was tried on (those its current primitives can express), with
/// their trials.
#[derive(Debug, Default, Clone)]
pub struct Tried {
    /// Primitive indices.
    pub sequences: Vec<Vec<usize>>,
    /// Each one's trials.
    pub runs: Vec<Runs>,
}

impl Tried {
    /// Every tried sequence of the robot, each with its trials.
    pub(super) async fn load(
        conn: &mut Connection,
        robot_id: i64,
        primitives: &[Primitive],
    ) -> Result<Self> {
        let mut tried = Tried::default();
        for row in storage::trials::runs_by_sequence(conn, robot_id).await? {
            // A sequence naming a primitive since deleted says nothing of this library.
            let Ok(mut resolved) = resolve_sequences(&[row.sequence], primitives) else {
                continue;
            };
            tried.sequences.push(resolved.remove(0));
            tried.runs.push(Runs {
                runs: u32::try_from(row.runs).unwrap_or(u32::MAX),
                fell: u32::try_from(row.fell).unwrap_or(u32::MAX),
            });
        }
        Ok(tried)
    }

    /// The recordings their predictions need.
    pub fn keys(&self, primitives: usize) -> BTreeSet<RecordingKey<usize>> {
        keys_needed_by(&self.sequences, primitives)
    }

    /// Only the sequences none of whose recordings is in `missing`.
    #[must_use]
    pub fn recorded(self, missing: &[RecordingKey<usize>]) -> Self {
        if missing.is_empty() {
            return self;
        }
        let missing: BTreeSet<_> = missing.iter().collect();
        let (sequences, runs) = self
            .sequences
            .into_iter()
            .zip(self.runs)
            .filter(|(sequence, _)| needed_keys(sequence).all(|key| !missing.contains(&key)))
            .unzip();
        Tried { sequences, runs }
    }

    /// Each tried sequence's features, predicted through `tables` (one set per lane).
    pub fn features(
        &self,
        ensemble: &Ensemble,
        params: &Params,
        tables: &mut [AxisTables],
        name: &dyn Fn(usize) -> String,
    ) -> Vec<Features> {
        ensemble
            .predict(&self.sequences, params, false, tables, 1)
            .iter()
            .zip(&self.sequences)
            .map(|(prediction, sequence)| {
                let segment = first_unsafe_segment(&ensemble.lanes[0], sequence, prediction, name);
                Features::of(
                    &prediction.lanes,
                    params.fallen_threshold,
                    crossing(sequence, segment),
                )
            })
            .collect()
    }

    /// Each tried sequence as the calibration reads it: its features, trials and steps.
    pub fn trials(
        &self,
        ensemble: &Ensemble,
        params: &Params,
        tables: &mut [AxisTables],
        name: &dyn Fn(usize) -> String,
    ) -> Vec<Trial> {
        self.with_features(self.features(ensemble, params, tables, name))
    }

    /// Each tried sequence with its features (in order), as the calibration reads it.
    pub fn with_features(&self, features: Vec<Features>) -> Vec<Trial> {
        features
            .into_iter()
            .zip(&self.runs)
            .zip(&self.sequences)
            .map(|((features, &runs), sequence)| Trial {
                features,
                runs,
                steps: Step::all(sequence),
            })
            .collect()
    }

    /// The calibration fitted on every tried sequence (`None` without trials).
    pub fn calibration(
        &self,
        ensemble: &Ensemble,
        params: &Params,
        tables: &mut [AxisTables],
        name: &dyn Fn(usize) -> String,
    ) -> Option<Calibration> {
        Calibration::fit(&self.trials(ensemble, params, tables, name))
    }
}

/// Where lane 0 first passes the threshold: the part's position among the stitched
/// trajectory's parts (as Fig. 2 marks them) and its name.
pub fn first_unsafe_segment(
    processed: &Processed,
    sequence: &[usize],
    prediction: &EnsemblePrediction,
    name: &dyn Fn(usize) -> String,
) -> Option<(usize, String)> {
    Some(processed.part_at(sequence, prediction.primary.first_fall?, name))
}

/// The crossing the calibration reads, from a sequence's first unsafe segment.
fn crossing(sequence: &[usize], segment: Option<(usize, String)>) -> Option<Crossing> {
    segment.map(|(part, segment)| Crossing {
        segment,
        step: Step::of_part(sequence, part),
    })
}

/// A sequence's assessment given its first unsafe segment ([`first_unsafe_segment`]),
/// calibrated when `calibration` is given.
pub fn assess(
    sequence: &[usize],
    prediction: &EnsemblePrediction,
    segment: Option<(usize, String)>,
    params: &Params,
    calibration: Option<&Calibration>,
) -> Assessment {
    Assessment::of(
        &prediction.lanes,
        params.fallen_threshold,
        crossing(sequence, segment),
        calibration,
    )
}
