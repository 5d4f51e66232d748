//! Beyond the paper: the probability that a sequence falls, from the ensemble's lanes
//! ([`crate::ensemble`]) and, when the robot has trials, calibrated on them
//! (docs/calibration.md says how and what it measured).
//!
//! A sequence's [`Features`] are what the ensemble says of it: whether lane 0 (Algorithm 1)
//! falls and in which segment it first crosses the threshold, how many lanes fall, and the
//! **score**, the mean over lanes of the peak |angle| as a share of the threshold (capped at
//! [`SCORE_CAP`]). The score never decreases as a sequence is extended (every lane's peak only
//! grows), so neither does a probability that grows with it: what lets the repairs' search
//! rank by probability exactly.
//!
//! Without trials the probability is [`uncalibrated`]: a logistic of the score centred on the
//! threshold. With trials, [`Calibration::fit`] fits two monotone logistic curves of the score,
//! one on the trials of sequences lane 0 predicts to stand and one on those it predicts to
//! fall. A sequence predicted to fall then reads the trials of its **neighbours**: the tried
//! sequences that first cross in the same segment, and those that take the step it first
//! crosses in (the same two primitives) at the same position. With at least
//! [`SEGMENT_CURVE_SEQUENCES`] of them, a curve of their own (how their trials fell, and how
//! that grew with the score); with fewer, their runs pooled with the falling curve (a Beta
//! prior of [`SEGMENT_PRIOR_RUNS`] runs centred on it).

use std::collections::HashMap;
use std::sync::Mutex;

/// The largest share of the threshold one lane's peak adds to the score: past it, a lane has
/// fallen whatever its peak (an overflowed prediction is infinite).
pub const SCORE_CAP: f64 = 2.0;

/// The width, in score, of the uncalibrated logistic: a score 0.1 below the threshold's (1.0)
/// gives 1/(1 + e) ≈ 0.27.
const UNCALIBRATED_WIDTH: f64 = 0.1;

/// How many runs' weight the calibrated curve has against a segment's own trials, when the
/// segment has too few tried sequences for a curve of its own.
pub const SEGMENT_PRIOR_RUNS: f64 = 10.0;

/// How many neighbours (tried sequences) give a crossing a curve of its own.
pub const SEGMENT_CURVE_SEQUENCES: usize = 3;

/// The probabilities for which an answer is `unsure`: tuned on the charades experiment's
/// held-out probabilities (docs/calibration.md).
pub const UNSURE_BAND: (f64, f64) = (0.06, 0.85);

/// The share of lanes falling from which, and up to one minus which, the ensemble disagrees.
pub const DISAGREEMENT: f64 = 1.0 / 3.0;

/// The least probability a falling answer carries, and one minus the most a standing one does:
/// the bit and the probability never contradict each other.
pub const COHERENCE: f64 = 0.001;

/// What one lane predicts for a sequence, the watched axes merged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneOutcome {
    /// The first predicted sample past the threshold on any watched axis.
    pub first_fall_index: Option<usize>,
    /// Largest |angle| of the lane's predicted trajectories over the watched axes.
    pub peak_abs_angle: f64,
}

/// What the ensemble says of one sequence.
#[derive(Debug, Clone, PartialEq)]
pub struct Features {
    /// Whether lane 0 (Algorithm 1) falls.
    pub falls: bool,
    /// How many lanes, and how many of them fall.
    pub lanes: usize,
    /// How many lanes fall.
    pub falling: usize,
    /// Mean over lanes of min(peak |angle| / threshold, [`SCORE_CAP`]).
    pub score: f64,
    /// Where lane 0 first crosses the threshold, when it falls.
    pub crossing: Option<Crossing>,
}

/// One step of a sequence: the primitive `to` after `from` (indices into the library), at
/// `position` (1 for the second primitive).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Step {
    /// The primitive before.
    pub from: usize,
    /// The primitive the step adds.
    pub to: usize,
    /// Its position in the sequence.
    pub position: usize,
}

impl Step {
    /// Every step of a sequence of primitive indices.
    #[must_use]
    pub fn all(sequence: &[usize]) -> Vec<Step> {
        sequence
            .windows(2)
            .enumerate()
            .map(|(i, pair)| Step {
                from: pair[0],
                to: pair[1],
                position: i + 1,
            })
            .collect()
    }

    /// The step whose interpolation or start_single part is part `part` of the sequence's
    /// stitched trajectory (as `Processed::part_starts` numbers them: 2k − 1 and 2k for the
    /// k-th step).
    ///
    /// # Panics
    ///
    /// For part 0 (single P1, no step's) or beyond the sequence.
    #[must_use]
    pub fn of_part(sequence: &[usize], part: usize) -> Step {
        assert!(part >= 1, "part 0 is no step's");
        let position = part.div_ceil(2);
        Step {
            from: sequence[position - 1],
            to: sequence[position],
            position,
        }
    }
}

/// Where a prediction first crosses the threshold.
#[derive(Debug, Clone, PartialEq)]
pub struct Crossing {
    /// The segment's name (the primitive, or `from-to` for an interpolation).
    pub segment: String,
    /// The step the segment belongs to.
    pub step: Step,
}

impl Features {
    /// The features of `lanes` (lane 0 first, at least one) for `threshold`, with lane 0's
    /// first unsafe segment's name.
    ///
    /// # Panics
    ///
    /// If `lanes` is empty.
    #[must_use]
    pub fn of(lanes: &[LaneOutcome], threshold: f64, crossing: Option<Crossing>) -> Self {
        assert!(!lanes.is_empty(), "lane 0 at least");
        Features {
            falls: lanes[0].first_fall_index.is_some(),
            lanes: lanes.len(),
            falling: lanes
                .iter()
                .filter(|l| l.first_fall_index.is_some())
                .count(),
            score: score(lanes.iter().map(|l| l.peak_abs_angle), threshold),
            crossing,
        }
    }

    /// Whether the lanes disagree: between [`DISAGREEMENT`] and one minus it of them fall.
    #[must_use]
    pub fn disagree(&self) -> bool {
        let share = self.falling as f64 / self.lanes as f64;
        (DISAGREEMENT..=1.0 - DISAGREEMENT).contains(&share)
    }
}

/// The score of lanes with these peaks (see [`Features::score`]).
#[must_use]
pub fn score(peaks: impl ExactSizeIterator<Item = f64>, threshold: f64) -> f64 {
    let lanes = peaks.len() as f64;
    peaks
        .map(|peak| (peak / threshold).min(SCORE_CAP))
        .sum::<f64>()
        / lanes
}

/// The probability without trials: a logistic of the score, 0.5 at the threshold.
#[must_use]
pub fn uncalibrated(features: &Features) -> f64 {
    coherent(
        logistic((features.score - 1.0) / UNCALIBRATED_WIDTH),
        features.falls,
    )
}

/// `p` moved into `[COHERENCE, 1]` for a falling answer, `[0, 1 − COHERENCE]` for a standing
/// one.
#[must_use]
pub fn coherent(p: f64, falls: bool) -> f64 {
    if falls {
        p.max(COHERENCE)
    } else {
        p.min(1.0 - COHERENCE)
    }
}

/// Whether an answer with probability `p` and these features should not be trusted as a bit.
#[must_use]
pub fn unsure(p: f64, features: &Features) -> bool {
    (UNSURE_BAND.0..=UNSURE_BAND.1).contains(&p) || features.disagree()
}

fn logistic(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

/// A sequence's trials: how many runs, how many fell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Runs {
    /// Runs made.
    pub runs: u32,
    /// Runs that fell.
    pub fell: u32,
}

impl Runs {
    fn add(&mut self, other: Runs) {
        self.runs += other.runs;
        self.fell += other.fell;
    }
}

/// `p = 1 / (1 + e^−(a + b·score))` with `b ≥ 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Curve {
    a: f64,
    b: f64,
}

/// The ridge on both coefficients: keeps the fit finite when the trials separate perfectly.
const RIDGE: f64 = 0.01;

impl Curve {
    fn p(&self, score: f64) -> f64 {
        logistic(self.a + self.b * score)
    }

    /// The maximum a-posteriori fit to `(score, runs)` (Newton's method with step halving);
    /// when the slope comes out negative, the best constant instead. `None` without runs.
    fn fit(points: &[(f64, Runs)]) -> Option<Self> {
        let total = points.iter().fold(Runs::default(), |mut all, (_, r)| {
            all.add(*r);
            all
        });
        if total.runs == 0 {
            return None;
        }
        let loss = |c: Curve| {
            let data: f64 = points
                .iter()
                .map(|&(s, r)| {
                    let z = c.a + c.b * s;
                    // −log-likelihood, stable for large |z|: log(1 + e^z) − y·z
                    f64::from(r.runs) * softplus(z) - f64::from(r.fell) * z
                })
                .sum();
            data + RIDGE / 2.0 * (c.a * c.a + c.b * c.b)
        };
        let mut curve = Curve { a: 0.0, b: 0.0 };
        for _ in 0..100 {
            let (mut ga, mut gb, mut haa, mut hab, mut hbb) =
                (RIDGE * curve.a, RIDGE * curve.b, RIDGE, 0.0, RIDGE);
            for &(s, r) in points {
                let p = curve.p(s);
                let n = f64::from(r.runs);
                let residual = n * p - f64::from(r.fell);
                let w = n * p * (1.0 - p);
                ga += residual;
                gb += residual * s;
                haa += w;
                hab += w * s;
                hbb += w * s * s;
            }
            let det = haa * hbb - hab * hab;
            let step = Curve {
                a: (hbb * ga - hab * gb) / det,
                b: (haa * gb - hab * ga) / det,
            };
            let before = loss(curve);
            let mut scale = 1.0;
            let mut next = curve;
            while scale > 1e-6 {
                next = Curve {
                    a: curve.a - scale * step.a,
                    b: curve.b - scale * step.b,
                };
                if loss(next) <= before {
                    break;
                }
                scale /= 2.0;
            }
            let moved = (next.a - curve.a).abs() + (next.b - curve.b).abs();
            curve = next;
            if moved < 1e-10 {
                break;
            }
        }
        if curve.b < 0.0 {
            // Monotone or nothing: the best constant (the ridge's, as above).
            let p = (f64::from(total.fell) + 0.5) / (f64::from(total.runs) + 1.0);
            curve = Curve {
                a: (p / (1.0 - p)).ln(),
                b: 0.0,
            };
        }
        Some(curve)
    }
}

fn softplus(z: f64) -> f64 {
    if z > 30.0 { z } else { z.exp().ln_1p() }
}

/// What a crossing's neighbours say.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Neighbours {
    /// Enough of them for a curve of their own.
    Curve(Curve),
    /// Too few: their runs, pooled with the falling curve.
    Pooled(Runs),
}

/// One tried sequence: its features, its trials and its steps.
#[derive(Debug, Clone, PartialEq)]
pub struct Trial {
    /// What the ensemble says of it.
    pub features: Features,
    /// Its trials.
    pub runs: Runs,
    /// Its steps ([`Step::all`]).
    pub steps: Vec<Step>,
}

/// A probability fitted on a robot's trials (see the module's notes).
#[derive(Debug)]
pub struct Calibration {
    /// The curve over sequences predicted to stand, and over those predicted to fall (each
    /// the other's, or the pooled one, when its side has no trials).
    standing: Curve,
    falling: Curve,
    trials: Vec<Trial>,
    /// What each crossing met so far has for neighbours, worked out once.
    neighbours: Mutex<HashMap<(String, Step), Neighbours>>,
}

impl Calibration {
    /// Fits the calibration on the tried sequences; `None` without a run.
    #[must_use]
    pub fn fit(trials: &[Trial]) -> Option<Self> {
        let points = |falls: Option<bool>| -> Vec<(f64, Runs)> {
            trials
                .iter()
                .filter(|t| falls.is_none_or(|falls| t.features.falls == falls))
                .map(|t| (t.features.score, t.runs))
                .collect()
        };
        let pooled = Curve::fit(&points(None))?;
        Some(Calibration {
            standing: Curve::fit(&points(Some(false))).unwrap_or(pooled),
            falling: Curve::fit(&points(Some(true))).unwrap_or(pooled),
            trials: trials.to_vec(),
            neighbours: Mutex::default(),
        })
    }

    /// The tried sequences that first cross in the same segment, or take the same step at
    /// the same position.
    fn neighbours(&self, crossing: &Crossing) -> Neighbours {
        let key = (crossing.segment.clone(), crossing.step);
        let mut memo = self.neighbours.lock().unwrap_or_else(|e| e.into_inner());
        *memo.entry(key).or_insert_with(|| {
            let points: Vec<(f64, Runs)> = self
                .trials
                .iter()
                .filter(|t| {
                    let same_segment = t.features.falls
                        && t.features
                            .crossing
                            .as_ref()
                            .is_some_and(|c| c.segment == crossing.segment);
                    same_segment || t.steps.contains(&crossing.step)
                })
                .map(|t| (t.features.score, t.runs))
                .collect();
            let curve = (points.len() >= SEGMENT_CURVE_SEQUENCES)
                .then(|| Curve::fit(&points))
                .flatten();
            curve.map_or_else(
                || {
                    Neighbours::Pooled(points.iter().fold(Runs::default(), |mut all, (_, r)| {
                        all.add(*r);
                        all
                    }))
                },
                Neighbours::Curve,
            )
        })
    }

    /// How many sequences' trials it was fitted on.
    #[must_use]
    pub fn sequences(&self) -> usize {
        self.trials.len()
    }

    /// The probability that a sequence with these features falls.
    #[must_use]
    pub fn p_fall(&self, features: &Features) -> f64 {
        let p = if features.falls {
            let prior = self.falling.p(features.score);
            match features.crossing.as_ref().map(|c| self.neighbours(c)) {
                Some(Neighbours::Curve(curve)) => curve.p(features.score),
                Some(Neighbours::Pooled(runs)) => {
                    (f64::from(runs.fell) + SEGMENT_PRIOR_RUNS * prior)
                        / (f64::from(runs.runs) + SEGMENT_PRIOR_RUNS)
                }
                None => prior,
            }
        } else {
            self.standing.p(features.score)
        };
        coherent(p, features.falls)
    }
}

/// The probability of `features`: calibrated when there is a calibration, and whether it was.
#[must_use]
pub fn p_fall(features: &Features, calibration: Option<&Calibration>) -> (f64, bool) {
    match calibration {
        Some(calibration) => (calibration.p_fall(features), true),
        None => (uncalibrated(features), false),
    }
}

/// Each tried sequence's calibration fitted on the other sequences' trials alone (leave one
/// sequence out): what the calibration says of a sequence it has not seen. `None` for a
/// sequence when the others have no run.
#[must_use]
pub fn held_out_calibrations(trials: &[Trial]) -> Vec<Option<Calibration>> {
    (0..trials.len())
        .map(|i| {
            let mut others = trials.to_vec();
            others.remove(i);
            Calibration::fit(&others)
        })
        .collect()
}

/// The Brier score of probabilities against observed fall fractions, weighted equally per
/// sequence: the mean squared difference. `None` without a pair.
#[must_use]
pub fn brier(pairs: impl IntoIterator<Item = (f64, f64)>) -> Option<f64> {
    let (sum, n) = pairs.into_iter().fold((0.0, 0usize), |(sum, n), (p, f)| {
        (sum + (p - f).powi(2), n + 1)
    });
    (n > 0).then(|| sum / n as f64)
}

/// What a prediction adds to Algorithm 1's bit for a planner.
#[derive(Debug, Clone, PartialEq)]
pub struct Assessment {
    /// What the ensemble says.
    pub features: Features,
    /// The probability of falling.
    pub p_fall: f64,
    /// Whether it was calibrated on trials.
    pub calibrated: bool,
    /// The earliest and latest first predicted sample past the threshold over the lanes that
    /// fall (lane 0 included); `None` when none does.
    pub fall_indices: Option<(usize, usize)>,
    /// The threshold minus lane 0's peak |angle|: positive is room to spare.
    pub margin_rad: f64,
    /// Whether the answer should not be trusted as a bit.
    pub unsure: bool,
}

impl Assessment {
    /// The assessment of `lanes` (lane 0 first) for `threshold`, with lane 0's first unsafe
    /// segment's name, calibrated when `calibration` is given.
    ///
    /// # Panics
    ///
    /// If `lanes` is empty.
    #[must_use]
    pub fn of(
        lanes: &[LaneOutcome],
        threshold: f64,
        crossing: Option<Crossing>,
        calibration: Option<&Calibration>,
    ) -> Self {
        let features = Features::of(lanes, threshold, crossing);
        let (p_fall, calibrated) = p_fall(&features, calibration);
        let falls = lanes.iter().filter_map(|l| l.first_fall_index);
        let fall_indices = falls.clone().min().zip(falls.max());
        Assessment {
            p_fall,
            calibrated,
            fall_indices,
            margin_rad: threshold - lanes[0].peak_abs_angle,
            unsure: unsure(p_fall, &features),
            features,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A step no test trial takes: crossings then group by segment alone.
    const NOWHERE: Step = Step {
        from: 0,
        to: 0,
        position: 0,
    };

    fn features(falls: bool, score: f64, crossing: Option<&str>) -> Features {
        Features {
            falls,
            lanes: 1,
            falling: usize::from(falls),
            score,
            crossing: crossing.map(|segment| Crossing {
                segment: segment.to_string(),
                step: NOWHERE,
            }),
        }
    }

    /// A tried sequence without steps.
    fn tried(features: Features, runs: Runs) -> Trial {
        Trial {
            features,
            runs,
            steps: Vec::new(),
        }
    }

    #[test]
    fn the_score_is_the_mean_capped_share_of_the_threshold() {
        let lanes = [
            LaneOutcome {
                first_fall_index: None,
                peak_abs_angle: 0.5,
            },
            LaneOutcome {
                first_fall_index: Some(3),
                peak_abs_angle: f64::INFINITY,
            },
        ];
        let f = Features::of(&lanes, 1.0, None);
        assert_eq!((f.falls, f.lanes, f.falling), (false, 2, 1));
        assert_eq!(f.score, (0.5 + SCORE_CAP) / 2.0);
        assert!(f.disagree());
        let lanes = [lanes[0]; 3];
        assert!(!Features::of(&lanes, 1.0, None).disagree());
    }

    #[test]
    fn without_trials_there_is_no_calibration() {
        assert!(Calibration::fit(&[]).is_none());
        let f = features(false, 1.0, None);
        assert_eq!(p_fall(&f, None), (0.5, false));
    }

    #[test]
    fn a_segment_that_fell_in_the_trials_pulls_its_crossings_up() {
        let trials = [
            tried(
                features(true, 1.5, Some("A-B")),
                Runs { runs: 10, fell: 10 },
            ),
            tried(features(true, 1.5, Some("B-C")), Runs { runs: 10, fell: 0 }),
            tried(features(false, 0.5, None), Runs { runs: 10, fell: 0 }),
        ];
        let c = Calibration::fit(&trials).unwrap();
        let ab = c.p_fall(&features(true, 1.5, Some("A-B")));
        let bc = c.p_fall(&features(true, 1.5, Some("B-C")));
        let unseen = c.p_fall(&features(true, 1.5, Some("C-A")));
        assert!(ab > unseen && unseen > bc, "{ab} {unseen} {bc}");
        assert!(c.p_fall(&features(false, 0.5, None)) < 0.1);
        assert_eq!(c.sequences(), 3);
    }

    #[test]
    fn a_segment_tried_often_enough_has_a_curve_of_its_own() {
        // Its crossings fall more as the score grows, unlike the others'.
        let mut trials: Vec<Trial> = [(1.2, 2), (1.4, 6), (1.6, 10)]
            .map(|(score, fell)| tried(features(true, score, Some("A-B")), Runs { runs: 10, fell }))
            .into();
        trials.push(tried(
            features(true, 1.3, Some("B-C")),
            Runs { runs: 10, fell: 10 },
        ));
        let c = Calibration::fit(&trials).unwrap();
        let low = c.p_fall(&features(true, 1.2, Some("A-B")));
        let high = c.p_fall(&features(true, 1.6, Some("A-B")));
        assert!(low < 0.4 && high > 0.8, "{low} {high}");
        let pooled = c.p_fall(&features(true, 1.2, Some("B-C")));
        assert!(pooled > low, "{pooled} {low}");
    }

    #[test]
    fn the_sequences_through_the_same_step_are_neighbours_too() {
        // Two sequences take the step 0 → 1 second and fell; the query crosses in it under
        // another segment's name.
        let step = Step {
            from: 0,
            to: 1,
            position: 1,
        };
        let through = |fell| Trial {
            features: features(false, 0.5, None),
            runs: Runs { runs: 10, fell },
            steps: Step::all(&[0, 1, 2]),
        };
        let trials = [
            through(10),
            through(10),
            tried(features(true, 1.5, Some("B")), Runs { runs: 10, fell: 0 }),
        ];
        let c = Calibration::fit(&trials).unwrap();
        let query = |step| Features {
            crossing: Some(Crossing {
                segment: "0-1".into(),
                step,
            }),
            ..features(true, 1.5, None)
        };
        assert_eq!(Step::all(&[0, 1, 2])[0], step);
        assert_eq!(Step::of_part(&[0, 1, 2], 1), step);
        assert_eq!(Step::of_part(&[0, 1, 2], 2), step);
        assert_eq!(Step::of_part(&[0, 1, 2], 3).position, 2);
        let other = Step {
            position: 2,
            ..step
        };
        assert!(c.p_fall(&query(step)) > c.p_fall(&query(other)) + 0.2);
    }

    #[test]
    fn held_out_leaves_each_sequence_out_and_brier_is_the_mean_square() {
        let trials = [
            tried(
                features(true, 1.5, Some("A-B")),
                Runs { runs: 10, fell: 10 },
            ),
            tried(features(true, 1.5, Some("A-B")), Runs { runs: 10, fell: 0 }),
        ];
        let p: Vec<Option<f64>> = held_out_calibrations(&trials)
            .iter()
            .zip(&trials)
            .map(|(c, t)| c.as_ref().map(|c| c.p_fall(&t.features)))
            .collect();
        let alone = |r: Runs| Calibration::fit(&[tried(trials[0].features.clone(), r)]).unwrap();
        assert_eq!(
            p[0],
            Some(alone(trials[1].runs).p_fall(&trials[0].features))
        );
        assert_eq!(
            p[1],
            Some(alone(trials[0].runs).p_fall(&trials[1].features))
        );
        assert!(p[0].unwrap() < p[1].unwrap());
        assert!(held_out_calibrations(&trials[..1])[0].is_none());
        assert_eq!(brier([(0.5, 1.0), (0.0, 0.0)]), Some(0.125));
        assert_eq!(brier([]), None);
    }

    #[test]
    fn trials_that_fall_less_with_the_score_give_a_constant() {
        let trials = [
            tried(features(false, 0.2, None), Runs { runs: 10, fell: 9 }),
            tried(features(false, 0.8, None), Runs { runs: 10, fell: 1 }),
        ];
        let c = Calibration::fit(&trials).unwrap();
        let low = c.p_fall(&features(false, 0.2, None));
        assert!((low - c.p_fall(&features(false, 0.8, None))).abs() < 1e-12);
        assert!((low - 10.5 / 21.0).abs() < 1e-9);
    }

    proptest! {
        #[test]
        fn calibrated_probabilities_grow_with_the_score_and_never_contradict_the_bit(
            trials in prop::collection::vec(
                (any::<bool>(), 0.0f64..2.0, 0u32..5, 1u32..20, 0u32..20),
                1..20,
            ),
            scores in (0.0f64..2.0, 0.0f64..2.0),
        ) {
            let trials: Vec<Trial> = trials
                .into_iter()
                .map(|(falls, score, segment, runs, fell)| {
                    let crossing = falls.then(|| format!("s{segment}"));
                    let f = features(falls, score, crossing.as_deref());
                    // Some take the step every query crosses in.
                    let steps = if segment % 2 == 0 { vec![NOWHERE] } else { Vec::new() };
                    Trial { features: f, runs: Runs { runs, fell: fell.min(runs) }, steps }
                })
                .collect();
            let c = Calibration::fit(&trials).unwrap();
            let (low, high) = if scores.0 <= scores.1 { scores } else { (scores.1, scores.0) };
            for falls in [false, true] {
                let crossing = falls.then_some("s1");
                let p_low = c.p_fall(&features(falls, low, crossing));
                let p_high = c.p_fall(&features(falls, high, crossing));
                prop_assert!(p_low <= p_high + 1e-12, "{p_low} > {p_high}");
                prop_assert!((0.0..=1.0).contains(&p_low));
                if falls {
                    prop_assert!(p_low >= COHERENCE);
                } else {
                    prop_assert!(p_high <= 1.0 - COHERENCE);
                }
            }
        }
    }
}
