//! Beyond the paper: ProFeaSM over every recorded iteration, not only the one Process
//! (Algorithm 2) chose. Algorithm 1 keeps one iteration per recording key, the most typical;
//! the others say how much the robot's executions of that key vary, which is what a
//! probability of falling needs.
//!
//! The ensemble's **lanes** are libraries of one trace per key and axis: lane 0 is Process's
//! choice (the prediction Algorithm 1 makes), and member `m` (lane `m + 1`) takes iteration
//! `m mod n` of every key recorded `n` times, for `m` below the largest `n` (at most
//! [`MAX_MEMBERS`]). A member is a world in which every key executed as in one of its recorded
//! runs; the members together use every iteration of every key (up to the cap). A key recorded
//! once is the same in every lane, so a library recorded once has no member: lane 0 is then
//! the whole ensemble.
//! Each lane is predicted by Algorithm 3 exactly as lane 0 is.

use crate::algorithms::{
    self, GenerateError, LabelOrder, Outcome, Params, Ranking, SearchLimits, SearchOutcome,
};
use crate::batch::{AxisTables, Processed, SequencePrediction, Traces};
use crate::domain::{Axis, RecordingKey};
pub use crate::risk::LaneOutcome;
use std::collections::HashMap;
use std::sync::Arc;

/// The most ensemble members (iterations of a key beyond this many are not used by members).
pub const MAX_MEMBERS: usize = 16;

/// Every recorded iteration of one key on one axis, and the one Process chose.
#[derive(Debug, Clone)]
pub struct KeyRuns {
    /// The iterations in recording order; never empty.
    pub runs: Arc<[Arc<[f64]>]>,
    /// The index Process (Algorithm 2) chose among them.
    pub chosen: usize,
}

impl KeyRuns {
    /// Process of `runs` (which must not be empty).
    ///
    /// # Panics
    ///
    /// If `runs` is empty.
    #[must_use]
    pub fn processed(runs: Vec<Arc<[f64]>>) -> Self {
        let slices: Vec<&[f64]> = runs.iter().map(|run| &run[..]).collect();
        let chosen = algorithms::process(&slices).expect("a key has an iteration");
        KeyRuns {
            runs: runs.into(),
            chosen,
        }
    }

    /// The trace lane `lane` reads.
    fn of_lane(&self, lane: usize) -> &Arc<[f64]> {
        match lane {
            0 => &self.runs[self.chosen],
            member => &self.runs[(member - 1) % self.runs.len()],
        }
    }

    /// Samples held, for caches that bound their memory.
    #[must_use]
    pub fn samples(&self) -> usize {
        self.runs.iter().map(|run| run.len()).sum()
    }
}

/// The members of an ensemble over keys recorded at most `most` times: `most`, at most
/// [`MAX_MEMBERS`]; none when no key has more than one iteration.
#[must_use]
pub fn members_for(most: usize) -> usize {
    if most <= 1 { 0 } else { most.min(MAX_MEMBERS) }
}

/// Every iteration of one axis' keys.
pub type AxisRuns = HashMap<RecordingKey<usize>, KeyRuns>;

/// Every iteration of every key a batch needs, per watched axis.
#[derive(Debug, Default, Clone)]
pub struct Recorded {
    /// Angle X's, when it is watched.
    pub x: Option<AxisRuns>,
    /// Angle Y's, when it is watched.
    pub y: Option<AxisRuns>,
}

impl Recorded {
    /// Nothing yet, for the axes `axis` watches.
    #[must_use]
    pub fn empty(axis: Axis) -> Self {
        let [x, y] = axis.watches().map(|w| w.then(AxisRuns::new));
        Recorded { x, y }
    }

    /// Adds `other`'s keys (of the same axes).
    pub fn extend(&mut self, other: Recorded) {
        for (mine, theirs) in [(&mut self.x, other.x), (&mut self.y, other.y)] {
            if let (Some(mine), Some(theirs)) = (mine.as_mut(), theirs) {
                mine.extend(theirs);
            }
        }
    }

    /// Lane `lane`'s traces (0: Process's choice, `m + 1`: member `m`).
    #[must_use]
    pub fn lane(&self, lane: usize) -> Processed {
        let traces = |axis: &AxisRuns| {
            Traces(
                axis.iter()
                    .map(|(key, runs)| (*key, runs.of_lane(lane).clone()))
                    .collect(),
            )
        };
        Processed {
            x: self.x.as_ref().map(traces),
            y: self.y.as_ref().map(traces),
        }
    }

    /// Process's choice of every key: what Algorithm 1 predicts from.
    #[must_use]
    pub fn processed(&self) -> Processed {
        self.lane(0)
    }

    /// Process's choice, then `members` members. A service sizes the ensemble from its
    /// whole library ([`members_for`] of the most iterations any key has), not from the keys
    /// one batch reads, so that a sequence's answer never depends on what else was asked.
    #[must_use]
    pub fn ensemble_of(&self, members: usize) -> Ensemble {
        Ensemble {
            lanes: (0..=members).map(|lane| self.lane(lane)).collect(),
        }
    }
}

/// Every iteration of every key, both axes, in iteration order.
#[derive(Debug, Default)]
pub struct Iterations {
    x: HashMap<RecordingKey<usize>, Vec<Vec<f64>>>,
    y: HashMap<RecordingKey<usize>, Vec<Vec<f64>>>,
}

impl Iterations {
    /// Adds one iteration of `key`, both axes (AngleX and AngleY samples), after those already
    /// held.
    pub fn push(&mut self, key: RecordingKey<usize>, angle_x: Vec<f64>, angle_y: Vec<f64>) {
        self.x.entry(key).or_default().push(angle_x);
        self.y.entry(key).or_default().push(angle_y);
    }

    /// Whether any iteration of `key` was pushed.
    pub fn contains(&self, key: &RecordingKey<usize>) -> bool {
        self.y.contains_key(key)
    }

    /// Process (Algorithm 2) of every key, for the axes `axis` watches. It depends on the
    /// recordings alone, so a sweep over parameters, or a prediction and its figure, does it
    /// once.
    pub fn processed(&self, axis: Axis) -> Processed {
        self.recorded(axis).processed()
    }

    /// Every iteration of every key, with Process's choice, for the axes `axis` watches.
    pub fn recorded(&self, axis: Axis) -> Recorded {
        let runs = |iterations: &HashMap<RecordingKey<usize>, Vec<Vec<f64>>>| -> AxisRuns {
            iterations
                .iter()
                .map(|(key, runs)| {
                    let runs = runs.iter().map(|run| Arc::from(run.as_slice())).collect();
                    (*key, KeyRuns::processed(runs))
                })
                .collect()
        };
        Recorded {
            x: axis.watches()[0].then(|| runs(&self.x)),
            y: axis.watches()[1].then(|| runs(&self.y)),
        }
    }
}

/// The ensemble's lanes (see the module's notes).
#[derive(Debug, Clone)]
pub struct Ensemble {
    /// Lane 0 is Process's choice; then one lane per member.
    pub lanes: Vec<Processed>,
}

impl From<&SequencePrediction> for LaneOutcome {
    fn from(prediction: &SequencePrediction) -> Self {
        LaneOutcome {
            first_fall_index: prediction.first_fall.map(|(index, _)| index),
            peak_abs_angle: prediction.peak_abs_angle,
        }
    }
}

/// The ensemble's prediction of one sequence.
#[derive(Debug, Clone, PartialEq)]
pub struct EnsemblePrediction {
    /// Lane 0's: Algorithm 1's prediction, with trajectories when asked for.
    pub primary: SequencePrediction,
    /// Every lane's outcome, lane 0's included.
    pub lanes: Vec<LaneOutcome>,
}

impl Ensemble {
    /// Tables for every lane, none tabulated yet.
    #[must_use]
    pub fn tables(&self, params: Params) -> Vec<AxisTables> {
        self.lanes.iter().map(|lane| lane.tables(params)).collect()
    }

    /// Every lane's prediction of each sequence, through `tables` (one [`AxisTables`] per
    /// lane, as [`Self::tables`] gives them, perhaps kept from earlier batches); lane 0 with
    /// its trajectories when `with_trajectories`. On up to `threads` threads per lane.
    ///
    /// # Panics
    ///
    /// Unless `tables` has one entry per lane, all for `params`.
    #[must_use]
    pub fn predict(
        &self,
        sequences: &[Vec<usize>],
        params: &Params,
        with_trajectories: bool,
        tables: &mut [AxisTables],
        threads: usize,
    ) -> Vec<EnsemblePrediction> {
        assert_eq!(tables.len(), self.lanes.len(), "one table set per lane");
        let primary = if with_trajectories {
            self.lanes[0].predict(sequences, params, true, threads)
        } else {
            self.lanes[0].predict_outcomes(sequences, &mut tables[0], threads)
        };
        let mut predictions: Vec<EnsemblePrediction> = primary
            .into_iter()
            .map(|primary| EnsemblePrediction {
                lanes: vec![LaneOutcome::from(&primary)],
                primary,
            })
            .collect();
        for (lane, tables) in self.lanes.iter().zip(tables.iter_mut()).skip(1) {
            let outcomes = lane.predict_outcomes(sequences, tables, threads);
            for (prediction, outcome) in predictions.iter_mut().zip(&outcomes) {
                prediction.lanes.push(LaneOutcome::from(outcome));
            }
        }
        predictions
    }
}

/// One lane's outcome per watched axis, merged as [`SequencePrediction`] merges them: the
/// first fall on any axis, the larger peak.
fn merged(axes: &[Outcome]) -> LaneOutcome {
    LaneOutcome {
        first_fall_index: axes.iter().filter_map(|o| o.first_fall_index).min(),
        peak_abs_angle: axes.iter().map(|o| o.peak_abs_angle).fold(0.0, f64::max),
    }
}

/// One sequence an ensemble search returned (it stands in lane 0).
#[derive(Debug, Clone, PartialEq)]
pub struct EnsembleFound {
    /// Primitive indices.
    pub sequence: Vec<usize>,
    /// Its cost.
    pub cost: f64,
    /// Every lane's outcome, lane 0's first.
    pub lanes: Vec<LaneOutcome>,
}

impl Ensemble {
    /// The `limits.k` candidates of a task (as [`algorithms::generate_sequences`] defines them)
    /// that stand in lane 0, lowest `cost` of their lanes first, then lowest lane-0 peak, then
    /// sequence order: exactly, without listing the candidates, when `cost` never decreases as
    /// a lane's peak grows or a lane starts to fall (see [`Ranking`]). `tables` has one set per
    /// lane, all for one parameter set.
    ///
    /// # Errors
    ///
    /// [`GenerateError::TooManyLabels`] beyond [`LabelOrder::max_labels`].
    ///
    /// # Panics
    ///
    /// Unless `tables` has one set per lane.
    pub fn search(
        &self,
        labels: &[String],
        primitive_labels: &[Vec<String>],
        order: LabelOrder,
        tables: &mut [AxisTables],
        limits: SearchLimits,
        cost: &dyn Fn(&[LaneOutcome]) -> f64,
    ) -> Result<(SearchOutcome, Vec<EnsembleFound>), GenerateError> {
        assert_eq!(tables.len(), self.lanes.len(), "one table set per lane");
        let mut libraries = Vec::new();
        let mut lane_tables = Vec::new();
        for (lane, tables) in self.lanes.iter().zip(tables.iter_mut()) {
            for (traces, axis_tables) in [(&lane.x, &mut tables.x), (&lane.y, &mut tables.y)] {
                if let (Some(traces), Some(axis_tables)) = (traces, axis_tables.as_mut()) {
                    libraries.push(traces);
                    lane_tables.push(axis_tables);
                }
            }
        }
        let axes = libraries.len() / self.lanes.len();
        let lanes_of = |outcomes: &[Outcome]| -> Vec<LaneOutcome> {
            outcomes.chunks(axes).map(merged).collect()
        };
        let ranking = Ranking {
            primary: axes,
            cost: |outcomes: &[Outcome]| cost(&lanes_of(outcomes)),
        };
        let outcome = algorithms::search_lanes(
            &libraries,
            &mut lane_tables,
            ranking,
            labels,
            primitive_labels,
            order,
            limits,
        )?;
        let found = outcome
            .results
            .iter()
            .map(|found| EnsembleFound {
                sequence: found.sequence.clone(),
                cost: found.cost,
                lanes: lanes_of(&found.lanes),
            })
            .collect();
        Ok((outcome, found))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::risk::{Assessment, Calibration, Crossing, Features, Runs, Step, Trial};
    use profeasm_test_support::reference;
    use proptest::prelude::*;

    type Key = RecordingKey<usize>;

    /// Every key of `primitives` primitives with 1 to 4 iterations each, of 2 to 6 samples.
    fn library(primitives: usize) -> impl Strategy<Value = Vec<(Key, Vec<Vec<f64>>)>> {
        let mut keys = Vec::new();
        for p in 0..primitives {
            keys.push(RecordingKey::Single { primitive: p });
            keys.push(RecordingKey::StartSingle { primitive: p });
            for q in (0..primitives).filter(|&q| q != p) {
                keys.push(RecordingKey::Interpolation { from: p, to: q });
            }
        }
        let trace = prop::collection::vec(-0.3f64..0.3, 2..6).prop_map(|steps| {
            steps
                .iter()
                .scan(0.0, |angle, step| {
                    *angle += step;
                    Some(*angle)
                })
                .collect::<Vec<f64>>()
        });
        let runs = prop::collection::vec(trace, 1..5);
        prop::collection::vec(runs, keys.len())
            .prop_map(move |runs| keys.iter().copied().zip(runs).collect())
    }

    fn sequences(primitives: usize) -> impl Strategy<Value = Vec<Vec<usize>>> {
        let sequence = prop::collection::vec(0..primitives, 1..5)
            .prop_filter("no primitive twice in a row", |s: &Vec<usize>| {
                s.windows(2).all(|w| w[0] != w[1])
            });
        prop::collection::vec(sequence, 1..12)
    }

    /// Lane `lane`'s trace of a key as the module's notes define it, from the paper's Process.
    fn lane_trace(runs: &[Vec<f64>], lane: usize) -> Vec<f64> {
        match lane {
            0 => runs[reference::process(runs).expect("runs")].clone(),
            member => runs[(member - 1) % runs.len()].clone(),
        }
    }

    /// Lane `lane` of `sequence` by the paper's Stitch and Feasibility, sample by sample: its
    /// first fall, its peak, and where each stitched part starts.
    fn brute_lane(
        library: &[(Key, Vec<Vec<f64>>)],
        sequence: &[usize],
        lane: usize,
        params: &Params,
    ) -> (LaneOutcome, Vec<usize>) {
        let trace = |key: Key| {
            let runs = &library
                .iter()
                .find(|(k, _)| *k == key)
                .expect("every key")
                .1;
            lane_trace(runs, lane)
        };
        let single = trace(RecordingKey::Single {
            primitive: sequence[0],
        });
        let (mut interpolation, mut start_single) = (vec![vec![], vec![]], vec![vec![], vec![]]);
        let mut starts = vec![0, single.len()];
        for pair in sequence.windows(2) {
            let i = trace(RecordingKey::Interpolation {
                from: pair[0],
                to: pair[1],
            });
            let s = trace(RecordingKey::StartSingle { primitive: pair[1] });
            let last = *starts.last().expect("a start");
            starts.push(last + i.len() - 1);
            starts.push(last + i.len() - 1 + s.len() - 1);
            interpolation.push(i);
            start_single.push(s);
        }
        starts.pop();
        let data = reference::stitch(&single, &interpolation, &start_single);
        let p = reference::ReferenceParams {
            inertial_multiplier: params.inertial_multiplier,
            fallen_threshold: params.fallen_threshold,
            acc_threshold: params.acc_threshold,
            step_multiplier_dec: params.step_multiplier_dec,
        };
        let outcome = reference::feasibility(&single, &data, &p);
        let peak = outcome
            .predict_traj
            .iter()
            .fold(0.0, |m: f64, x| m.max(x.abs()));
        let lane = LaneOutcome {
            first_fall_index: outcome.first_fall_index,
            peak_abs_angle: peak,
        };
        (lane, starts)
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
    }

    #[test]
    fn process_picks_the_median_iteration_per_axis() {
        let mut iterations = Iterations::default();
        let key = RecordingKey::Single { primitive: 0 };
        for (x, y) in [(0.0, 3.0), (1.0, 2.0), (2.0, 1.0)] {
            iterations.push(key, vec![x], vec![y]);
        }
        let processed = iterations.processed(Axis::Both);
        assert_eq!(*processed.x.unwrap().0[&key], [1.0]);
        assert_eq!(*processed.y.unwrap().0[&key], [2.0]);
    }

    /// Repairs over a space of 10^5 candidates (5 labels in a fixed order, 10 primitives each,
    /// three iterations of every key) equal brute force: every candidate predicted on every
    /// lane, the standing ones sorted by probability, peak and sequence.
    #[test]
    fn an_ensemble_search_over_ten_to_the_five_candidates_is_the_brute_force_one() {
        let (labels_n, per_label) = (5, 10);
        let n = labels_n * per_label;
        let labels: Vec<String> = (0..labels_n).map(|l| format!("l{l}")).collect();
        let primitive_labels: Vec<Vec<String>> = (0..n)
            .map(|p| vec![labels[p / per_label].clone()])
            .collect();
        let mut seed = 5u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut iterations = Iterations::default();
        let trace = |next: &mut dyn FnMut() -> f64| -> Vec<f64> {
            let scale = [0.004, 0.02, 0.05][(next() * 3.0) as usize % 3];
            let mut angle = 0.1 * (next() - 0.5);
            (0..12 + (next() * 8.0) as usize)
                .map(|_| {
                    angle += scale * (next() - 0.5);
                    angle
                })
                .collect()
        };
        for p in 0..n {
            for q in (0..n).filter(|&q| q / per_label == p / per_label + 1) {
                for _ in 0..3 {
                    let t = trace(&mut next);
                    iterations.push(RecordingKey::Interpolation { from: p, to: q }, t.clone(), t);
                }
            }
            for key in [
                RecordingKey::Single { primitive: p },
                RecordingKey::StartSingle { primitive: p },
            ] {
                for _ in 0..3 {
                    let t = trace(&mut next);
                    iterations.push(key, t.clone(), t);
                }
            }
        }
        let ensemble = iterations.recorded(Axis::Y).ensemble_of(members_for(3));
        assert_eq!(ensemble.lanes.len(), 4);
        let params = Params {
            inertial_multiplier: 120.0,
            ..Params::default()
        };
        let candidates =
            algorithms::generate_sequences(&labels, &primitive_labels, LabelOrder::Fixed, 200_000)
                .unwrap();
        assert_eq!(candidates.len(), 100_000);
        let mut tables = ensemble.tables(params);
        let predicted = ensemble.predict(&candidates, &params, false, &mut tables, 2);
        // A calibration from some candidates' made-up trials, as a robot's would be.
        let trials: Vec<Trial> = predicted
            .iter()
            .zip(&candidates)
            .step_by(997)
            .map(|(p, sequence)| {
                let falls = p
                    .lanes
                    .iter()
                    .filter(|l| l.first_fall_index.is_some())
                    .count();
                Trial {
                    features: Features::of(&p.lanes, 1.0, None),
                    runs: Runs {
                        runs: 4,
                        fell: falls.min(4) as u32,
                    },
                    steps: Step::all(sequence),
                }
            })
            .collect();
        for calibration in [None, Calibration::fit(&trials)] {
            let cost = |lanes: &[LaneOutcome]| {
                crate::risk::p_fall(&Features::of(lanes, 1.0, None), calibration.as_ref()).0
            };
            let mut standing: Vec<(f64, f64, &Vec<usize>)> = predicted
                .iter()
                .zip(&candidates)
                .filter(|(p, _)| p.primary.first_fall.is_none())
                .map(|(p, s)| (cost(&p.lanes), p.lanes[0].peak_abs_angle, s))
                .collect();
            standing.sort_by(|a, b| {
                a.0.total_cmp(&b.0)
                    .then(a.1.total_cmp(&b.1))
                    .then(a.2.cmp(b.2))
            });
            assert!(
                standing.len() > 1_000 && standing.len() < 100_000,
                "{}",
                standing.len()
            );
            let limits = SearchLimits {
                k: 50,
                max_prefixes: 1_000_000,
            };
            let (outcome, found) = ensemble
                .search(
                    &labels,
                    &primitive_labels,
                    LabelOrder::Fixed,
                    &mut tables,
                    limits,
                    &cost,
                )
                .unwrap();
            assert!(outcome.exhausted);
            assert_eq!(outcome.candidates, 100_000);
            let expected: Vec<&Vec<usize>> = standing.iter().take(50).map(|s| s.2).collect();
            let got: Vec<&Vec<usize>> = found.iter().map(|f| &f.sequence).collect();
            assert_eq!(got, expected);
            for (f, (p, peak, _)) in found.iter().zip(&standing) {
                assert!(
                    (f.cost - p).abs() < 1e-9 && (f.lanes[0].peak_abs_angle - peak).abs() < 1e-9
                );
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        /// Every lane, the probability, the fall interval and the first unsafe segment agree
        /// with the ensemble computed lane by lane from the paper's Stitch and Feasibility.
        #[test]
        fn the_ensemble_is_the_brute_force_one_over_every_iteration(
            (library, sequences) in (2usize..4).prop_flat_map(|n| (library(n), sequences(n))),
            inertial_multiplier in 0.0f64..200.0,
            fell in prop::collection::vec(0u32..=10, 12),
            threads in 1usize..3,
        ) {
            let params = Params { inertial_multiplier, ..Params::default() };
            let mut iterations = Iterations::default();
            for (key, runs) in &library {
                for run in runs {
                    iterations.push(*key, run.clone(), run.clone());
                }
            }
            let recorded = iterations.recorded(Axis::Y);
            let most = library.iter().map(|(_, runs)| runs.len()).max().unwrap_or(1);
            let members = if most == 1 { 0 } else { most.min(MAX_MEMBERS) };
            prop_assert_eq!(members_for(most), members);
            let ensemble = recorded.ensemble_of(members);
            prop_assert_eq!(ensemble.lanes.len(), members + 1);
            let mut tables = ensemble.tables(params);
            let predicted = ensemble.predict(&sequences, &params, false, &mut tables, threads);
            let name = |i: usize| ["A", "B", "C"][i].to_string();

            // A calibration from the first sequences as trials, to check calibrated answers too.
            let brute: Vec<(Vec<LaneOutcome>, Vec<usize>)> = sequences
                .iter()
                .map(|sequence| {
                    let lanes: Vec<(LaneOutcome, Vec<usize>)> = (0..=members)
                        .map(|lane| brute_lane(&library, sequence, lane, &params))
                        .collect();
                    let starts = lanes[0].1.clone();
                    (lanes.into_iter().map(|(l, _)| l).collect(), starts)
                })
                .collect();
            let crossing = |sequence: &[usize], lanes: &[LaneOutcome], starts: &[usize]| {
                lanes[0].first_fall_index.map(|index| {
                    let at = starts.iter().rposition(|&s| s <= index).expect("part 0");
                    let label = if at % 2 == 1 {
                        format!("{}-{}", name(sequence[at / 2]), name(sequence[at / 2 + 1]))
                    } else {
                        name(sequence[at / 2])
                    };
                    (at, label)
                })
            };
            let crossing_of = |sequence: &[usize], segment: &Option<(usize, String)>| {
                segment.clone().map(|(at, segment)| Crossing { segment, step: Step::of_part(sequence, at) })
            };
            let trials: Vec<Trial> = sequences
                .iter()
                .zip(&brute)
                .zip(&fell)
                .map(|((sequence, (lanes, starts)), &fell)| {
                    let segment = crossing_of(sequence, &crossing(sequence, lanes, starts));
                    Trial {
                        features: Features::of(lanes, params.fallen_threshold, segment),
                        runs: Runs { runs: 10, fell },
                        steps: Step::all(sequence),
                    }
                })
                .collect();
            let calibration = Calibration::fit(&trials);

            for ((sequence, prediction), (lanes, starts)) in sequences.iter().zip(&predicted).zip(&brute) {
                prop_assert_eq!(prediction.lanes.len(), lanes.len());
                for (got, want) in prediction.lanes.iter().zip(lanes) {
                    prop_assert_eq!(got.first_fall_index, want.first_fall_index, "{:?}", sequence);
                    prop_assert!(close(got.peak_abs_angle, want.peak_abs_angle), "{:?} {:?}", got, want);
                }
                let segment = crossing(sequence, lanes, starts);
                let got_segment = prediction
                    .primary
                    .first_fall
                    .map(|fall| ensemble.lanes[0].part_at(sequence, fall, name));
                prop_assert_eq!(&got_segment, &segment);
                for calibration in [None, calibration.as_ref()] {
                    let segment_name = crossing_of(sequence, &segment);
                    let got = Assessment::of(&prediction.lanes, params.fallen_threshold, segment_name.clone(), calibration);
                    let want = Assessment::of(lanes, params.fallen_threshold, segment_name, calibration);
                    prop_assert!(close(got.p_fall, want.p_fall), "{} vs {}", got.p_fall, want.p_fall);
                    prop_assert_eq!(got.fall_indices, want.fall_indices);
                    let falls = lanes.iter().filter_map(|l| l.first_fall_index);
                    prop_assert_eq!(want.fall_indices, falls.clone().min().zip(falls.max()));
                    prop_assert!(close(got.margin_rad, params.fallen_threshold - lanes[0].peak_abs_angle));
                    // The bit and the probability never contradict each other.
                    if got.features.falls {
                        prop_assert!(got.p_fall >= crate::risk::COHERENCE);
                    } else {
                        prop_assert!(got.p_fall <= 1.0 - crate::risk::COHERENCE);
                    }
                    prop_assert_eq!(got.features.falls, segment.is_some());
                }
            }
        }
    }
}
