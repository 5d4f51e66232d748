//! Stage 6: what the experiment says of its own probabilities. Every sequence is assessed
//! with the inertialMultiplier its held-out fold chose and a calibration fitted without its
//! own trials (leave one sequence out), then scored against its trials: the Brier score, the
//! precision and recall of `p_fall > 0.5`, and which sequences are `unsure`. Each sequence
//! that fell gets its best repair (the same labels in any order, with that held-out
//! calibration), and every distinct repair is executed [`REPAIR_RUNS`] times in simulation.

use super::campaign::{on_cpu_slots, series_seed};
use super::{KeyframedPrimitives, Protocol};
use crate::app::App;
use crate::app::calibration::Tried;
use crate::app::error::{Error, Result};
use crate::app::evaluations::EvaluationReport;
use crate::app::library;
use crate::app::sequences::resolve_sequences;
use crate::storage;
use profeasm_core::algorithms::{LabelOrder, Params, SearchLimits};
use profeasm_core::batch::{AxisTables, keys_needed_by};
use profeasm_core::domain::Name;
use profeasm_core::ensemble::LaneOutcome;
use profeasm_core::risk::{self, Calibration, Features, Runs, Trial};
use profeasm_core::scoring::{Confusion, Scores};
use profeasm_sim::{Execution, iteration_seed};
use serde::Serialize;
use std::sync::Arc;

/// The series of the repairs' runs (see `campaign::series_seed`).
const REPAIR_SERIES: i64 = 3;

/// The prefix budget of each repair search: far beyond a charades task's.
const REPAIR_PREFIXES: u64 = 100_000;

fn params_of(inertial_multiplier: f64) -> Params {
    Params {
        inertial_multiplier,
        ..Params::default()
    }
}

/// How one sequence's held-out probability compares with its trials.
#[derive(Debug, Clone, Serialize)]
pub struct SequenceRisk {
    /// The sequence.
    pub sequence: Vec<Name>,
    /// Its trials' fall fraction.
    pub fall_fraction: f64,
    /// Whether its trials make it knife-edge.
    pub knife_edge: bool,
    /// The multiplier its held-out fold chose (the recommendation without folds).
    pub inertial_multiplier: f64,
    /// Algorithm 1's bit at that multiplier.
    pub falls: bool,
    /// The ensemble's lanes, and how many of them fall.
    pub lanes: usize,
    /// How many lanes fall.
    pub falling_lanes: usize,
    /// The ensemble's score (mean capped peak share of the threshold).
    pub score: f64,
    /// Where lane 0 first crosses, when it falls.
    pub first_unsafe_segment: Option<String>,
    /// The probability from a calibration fitted without this sequence's trials.
    pub p_fall: f64,
    /// Whether the answer is flagged unsure.
    pub unsure: bool,
    /// When the sequence fell (by majority): its best repair, executed.
    pub repair: Option<RepairRuns>,
}

/// A falling sequence's best repair and how it fared when executed.
#[derive(Debug, Clone, Serialize)]
pub struct RepairRuns {
    /// The repair.
    pub sequence: Vec<Name>,
    /// Its held-out probability of falling.
    pub p_fall: f64,
    /// Seeded runs made.
    pub runs: usize,
    /// Runs that fell.
    pub runs_fell: usize,
}

/// Seeded runs each repair is executed.
pub const REPAIR_RUNS: usize = 10;

/// The share of a repair's runs that must stand for it to count as standing.
const REPAIR_STANDS: f64 = 0.9;

/// How many of some sequences have a property.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Tally {
    /// Those that have it.
    pub count: usize,
    /// Of this many.
    pub of: usize,
}

/// The held-out probabilities of a condition, scored.
#[derive(Debug, Clone, Serialize)]
pub struct RiskReport {
    /// The Brier score of the held-out `p_fall` against each sequence's fall fraction.
    pub brier: Option<f64>,
    /// `p_fall > 0.5` as the prediction, against the majority of the trials.
    pub scores: Scores,
    /// Knife-edge sequences flagged unsure.
    pub knife_edge: Tally,
    /// Firm (not knife-edge) sequences flagged unsure.
    pub firm: Tally,
    /// Falling sequences whose repair stood in at least 90 % of its runs, of those with one.
    pub repairs_standing: Tally,
    /// Falling sequences without a repair (none of the task's other sequences stands).
    pub falling_without_repair: usize,
    /// Per sequence.
    pub sequences: Vec<SequenceRisk>,
}

/// Stage 6 over the evaluation's sequences (its trials, its held-out folds' multipliers).
pub(super) async fn assess_held_out(
    app: &App,
    library: &KeyframedPrimitives,
    evaluation: &EvaluationReport,
    protocol: &Protocol,
) -> Result<RiskReport> {
    let seed = protocol.seed;
    let task = protocol.labels.clone();
    let recommended = evaluation
        .recommended_inertial_multiplier
        .unwrap_or(Params::default().inertial_multiplier);
    let multiplier_of = |sequence: &Vec<Name>| {
        evaluation
            .holdout
            .iter()
            .flat_map(|h| &h.folds)
            .find(|fold| fold.sequences.contains(sequence))
            .map_or(recommended, |fold| fold.chosen_inertial_multiplier)
    };
    let named: Vec<Vec<Name>> = evaluation
        .sequences
        .iter()
        .map(|t| t.sequence.clone())
        .collect();
    let multipliers: Vec<f64> = named.iter().map(multiplier_of).collect();
    let mut conn = app.db.acquire().await?;
    let robot = storage::robots::find(&mut conn, library.robot().name.as_str())
        .await?
        .ok_or_else(|| Error::NotFound("the experiment's robot".into()))?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    let sequences = resolve_sequences(&named, &primitives)?;
    let needed = keys_needed_by(&sequences, primitives.len());
    let axis = profeasm_core::domain::Axis::default();
    let loaded = library::load(app, &mut conn, &robot, &primitives, needed, axis)
        .await?
        .complete(&primitives)?;
    drop(conn);
    let tried = Tried {
        sequences,
        runs: evaluation
            .sequences
            .iter()
            .map(|t| Runs {
                runs: t.runs as u32,
                fell: t.runs_fell as u32,
            })
            .collect(),
    };
    let names: Vec<Name> = primitives.iter().map(|p| p.name.clone()).collect();
    // A repair must be executable, and its recordings loaded: it may use only the
    // primitives with keyframes, as the protocol's sequences do.
    let labels_of: Vec<Vec<String>> = primitives
        .iter()
        .map(|p| {
            if p.keyframes.is_some() {
                p.labels.clone()
            } else {
                Vec::new()
            }
        })
        .collect();
    let fell: Vec<bool> = evaluation.sequences.iter().map(|t| t.fell).collect();
    let (features, held_out, repairs) = {
        let multipliers = multipliers.clone();
        let tried = tried.clone();
        app.run_cpu(move || {
            let library = loaded.process();
            let ensemble = library.ensemble(true);
            let name = |i: usize| names[i].to_string();
            let mut distinct = multipliers.clone();
            distinct.sort_by(f64::total_cmp);
            distinct.dedup();
            let mut tables: Vec<(f64, Vec<AxisTables>)> = Vec::new();
            let mut features: Vec<Option<Features>> = vec![None; multipliers.len()];
            for &multiplier in &distinct {
                let params = params_of(multiplier);
                let mut lane_tables = ensemble.tables(params);
                let all = tried.features(&ensemble, &params, &mut lane_tables, &name);
                for (i, f) in all.into_iter().enumerate() {
                    if multipliers[i] == multiplier {
                        features[i] = Some(f);
                    }
                }
                tables.push((multiplier, lane_tables));
            }
            let features: Vec<Features> = features
                .into_iter()
                .map(|f| f.expect("every multiplier was predicted"))
                .collect();
            // Each sequence against the others' trials: its calibration is fitted on the other
            // sequences' features, each at its own fold's multiplier.
            let trials: Vec<Trial> = tried.with_features(features.clone());
            let held_out: Vec<(Option<Calibration>, Option<f64>)> =
                risk::held_out_calibrations(&trials)
                    .into_iter()
                    .zip(&trials)
                    .map(|(calibration, trial)| {
                        let p = calibration.as_ref().map(|c| c.p_fall(&trial.features));
                        (calibration, p)
                    })
                    .collect();
            let repairs: Vec<Option<(Vec<Name>, f64)>> = (0..trials.len())
                .map(|i| {
                    if !fell[i] {
                        return None;
                    }
                    let sequence = &tried.sequences[i];
                    // The protocol's label each primitive was generated for.
                    let labels: Vec<String> = sequence
                        .iter()
                        .map(|&p| {
                            labels_of[p]
                                .iter()
                                .find(|l| task.contains(l))
                                .expect("the sequences were generated from the labels")
                                .clone()
                        })
                        .collect();
                    let lane_tables = &mut tables
                        .iter_mut()
                        .find(|(m, _)| *m == multipliers[i])
                        .expect("tabulated")
                        .1;
                    let calibration = held_out[i].0.as_ref();
                    let threshold = Params::default().fallen_threshold;
                    let p_fall = |lanes: &[LaneOutcome]| {
                        risk::p_fall(&Features::of(lanes, threshold, None), calibration).0
                    };
                    let limits = SearchLimits {
                        k: 2,
                        max_prefixes: REPAIR_PREFIXES,
                    };
                    let (_, found) = ensemble
                        .search(
                            &labels,
                            &labels_of,
                            LabelOrder::Any,
                            lane_tables,
                            limits,
                            &p_fall,
                        )
                        .ok()?;
                    found
                        .into_iter()
                        .find(|f| f.sequence != *sequence)
                        .map(|f| {
                            let named: Vec<Name> =
                                f.sequence.iter().map(|&p| names[p].clone()).collect();
                            (named, f.cost)
                        })
                })
                .collect();
            let held_out: Vec<Option<f64>> = held_out.into_iter().map(|(_, p)| p).collect();
            (features, held_out, repairs)
        })
        .await?
    };
    let executed = execute_repairs(app, library, &repairs, seed).await?;
    let rows: Vec<SequenceRisk> = evaluation
        .sequences
        .iter()
        .zip(&features)
        .zip(held_out)
        .zip(&multipliers)
        .zip(executed)
        .map(|((((truth, f), p), &multiplier), repair)| {
            let p = p.unwrap_or_else(|| risk::uncalibrated(f));
            SequenceRisk {
                sequence: truth.sequence.clone(),
                fall_fraction: truth.fall_fraction,
                knife_edge: truth.knife_edge,
                inertial_multiplier: multiplier,
                falls: f.falls,
                lanes: f.lanes,
                falling_lanes: f.falling,
                score: f.score,
                first_unsafe_segment: f.crossing.as_ref().map(|c| c.segment.clone()),
                p_fall: p,
                unsure: risk::unsure(p, f),
                repair,
            }
        })
        .collect();
    let flagged = |knife_edge: bool| Tally {
        count: rows
            .iter()
            .filter(|r| r.knife_edge == knife_edge && r.unsure)
            .count(),
        of: rows.iter().filter(|r| r.knife_edge == knife_edge).count(),
    };
    Ok(RiskReport {
        brier: risk::brier(rows.iter().map(|r| (r.p_fall, r.fall_fraction))),
        scores: Confusion::count(
            rows.iter()
                .zip(&evaluation.sequences)
                .map(|(r, t)| (r.p_fall > 0.5, t.fell)),
        )
        .into(),
        knife_edge: flagged(true),
        firm: flagged(false),
        repairs_standing: Tally {
            count: rows
                .iter()
                .filter_map(|r| r.repair.as_ref())
                .filter(|r| (r.runs - r.runs_fell) as f64 >= REPAIR_STANDS * r.runs as f64)
                .count(),
            of: rows.iter().filter(|r| r.repair.is_some()).count(),
        },
        falling_without_repair: rows
            .iter()
            .zip(&evaluation.sequences)
            .filter(|(r, t)| t.fell && r.repair.is_none())
            .count(),
        sequences: rows,
    })
}

/// Executes each distinct repair [`REPAIR_RUNS`] times with seeds of its own (directly, like
/// the singles: the runs check the repairs, they are not trials of the robot), and answers
/// each falling sequence's repair with its runs.
async fn execute_repairs(
    app: &App,
    library: &KeyframedPrimitives,
    repairs: &[Option<(Vec<Name>, f64)>],
    seed: i64,
) -> Result<Vec<Option<RepairRuns>>> {
    let mut distinct: Vec<Vec<usize>> = Vec::new();
    for (sequence, _) in repairs.iter().flatten() {
        let indices = library.indices(sequence)?;
        if !distinct.contains(&indices) {
            distinct.push(indices);
        }
    }
    let keyframes = Arc::new(library.keyframes.clone());
    let sequences = Arc::new(distinct.clone());
    let (settings, setup) = (app.workers().settings().clone(), library.setup.clone());
    let fell = on_cpu_slots(app, distinct.len() * REPAIR_RUNS, move |i| {
        let (s, run) = (i / REPAIR_RUNS, i % REPAIR_RUNS);
        let execution = Execution::Sequence {
            primitives: sequences[s]
                .iter()
                .map(|&p| keyframes[p].as_slice())
                .collect(),
            hold_s: crate::worker::SEQUENCE_HOLD_S,
        };
        let seed = iteration_seed(series_seed(seed, REPAIR_SERIES, s), run as i64);
        profeasm_sim::simulate(&setup, &execution, seed, &settings, &|| false).map(|t| t.fell)
    })
    .await?
    .into_iter()
    .collect::<std::result::Result<Vec<bool>, _>>()
    .map_err(Error::internal)?;
    repairs
        .iter()
        .map(|repair| {
            repair
                .as_ref()
                .map(|(sequence, p_fall)| {
                    let indices = library.indices(sequence)?;
                    let s = distinct
                        .iter()
                        .position(|d| *d == indices)
                        .expect("every repair is among the distinct ones");
                    let runs = &fell[s * REPAIR_RUNS..(s + 1) * REPAIR_RUNS];
                    Ok(RepairRuns {
                        sequence: sequence.clone(),
                        p_fall: *p_fall,
                        runs: REPAIR_RUNS,
                        runs_fell: runs.iter().filter(|&&f| f).count(),
                    })
                })
                .transpose()
        })
        .collect()
}
