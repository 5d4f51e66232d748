//! Algorithm 3 (Feasibility), computed incrementally together with Algorithm 4.

use super::stitch::{Segment, segment_deltas};
use super::tabulated::{FALL_BAND, SegmentTable, SegmentTables};
use super::traces::TraceSource;
use super::{Params, multiplier};

/// What Algorithm 3 decides for one sequence, plus where and how close.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// `hasFallen`: some predicted sample beyond `single_{P1}` exceeded the threshold.
    pub falls: bool,
    /// 0-based index into the predicted trajectory of the first such sample.
    pub first_fall_index: Option<usize>,
    /// `max |predictTraj(i)|` over the whole predicted trajectory, `single_{P1}` included.
    /// Infinite if `exp(stepMultiplier)` overflowed while the angle moved: `|∞| > threshold`,
    /// so the sequence falls, as the paper's arithmetic says.
    pub peak_abs_angle: f64,
}

/// The per-sample trajectories behind an [`Outcome`]; always of equal length.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trajectories {
    /// `predictTraj` of Algorithm 3.
    pub predicted: Vec<f64>,
    /// `data`, the output of Algorithm 4.
    pub stitched: Vec<f64>,
}

/// Algorithm 3 (with Algorithm 4) for the sequence `single_first`, then `rest`.
///
/// # Panics
///
/// If `single_first` is empty.
#[must_use]
pub fn feasibility(
    single_first: &[f64],
    rest: &[Segment<'_>],
    params: &Params,
) -> (Outcome, Trajectories) {
    let mut trajectories = Trajectories::default();
    let mut predictor = Predictor::start(single_first, params, Some(&mut trajectories));
    for segment in rest {
        predictor.append(segment, params, Some(&mut trajectories));
    }
    (predictor.outcome(), trajectories)
}

/// Algorithm 3 for every sequence of primitive indices in `sequences`, results in input
/// order; with `with_trajectories` each result also carries its [`Trajectories`].
///
/// Consecutive primitives should differ (the paper records no interpolation from a
/// primitive to itself); this is not checked. Each distinct prefix is computed once: the
/// sequences are walked in sorted order, keeping the state after every primitive of the
/// current one. Without trajectories each segment is tabulated on first use
/// ([`SegmentTable`]), so a prefix costs O(log n) of its last segment's n samples; with
/// them, it costs its samples.
///
/// # Panics
///
/// If a sequence is empty or the library returns an empty single trace for its first
/// primitive.
#[must_use]
pub fn predict_batch<L: TraceSource + ?Sized>(
    library: &L,
    sequences: &[Vec<usize>],
    params: &Params,
    with_trajectories: bool,
) -> Vec<(Outcome, Option<Trajectories>)> {
    if with_trajectories {
        walk(
            library,
            sequences,
            params,
            &mut Walk::Trajectories(Trajectories::default()),
        )
    } else {
        predict_outcomes(library, sequences, &mut SegmentTables::new(*params))
            .into_iter()
            .map(|outcome| (outcome, None))
            .collect()
    }
}

/// [`predict_batch`] without trajectories, through `tables` (for their parameters): the
/// segments they lack are tabulated into them, for later batches over the same library.
///
/// # Panics
///
/// As [`predict_batch`].
#[must_use]
pub fn predict_outcomes<L: TraceSource + ?Sized>(
    library: &L,
    sequences: &[Vec<usize>],
    tables: &mut SegmentTables,
) -> Vec<Outcome> {
    let params = *tables.params();
    walk(library, sequences, &params, &mut Walk::Tabulated(tables))
        .into_iter()
        .map(|(outcome, _)| outcome)
        .collect()
}

/// How [`walk`] extends a prefix by a segment.
enum Walk<'t> {
    /// Sample by sample, keeping the current path's trajectories.
    Trajectories(Trajectories),
    /// Through the segments' tables.
    Tabulated(&'t mut SegmentTables),
}

/// The batch walk behind [`predict_batch`] and [`predict_outcomes`].
fn walk<L: TraceSource + ?Sized>(
    library: &L,
    sequences: &[Vec<usize>],
    params: &Params,
    how: &mut Walk<'_>,
) -> Vec<(Outcome, Option<Trajectories>)> {
    let mut order: Vec<usize> = (0..sequences.len()).collect();
    order.sort_unstable_by(|&x, &y| sequences[x].cmp(&sequences[y]));

    let mut results = vec![None; sequences.len()];
    // `states[k]` is the state after `path[..=k]`; a `Walk::Trajectories` holds the current
    // path's trajectories.
    let mut path: Vec<usize> = Vec::new();
    let mut states: Vec<Predictor> = Vec::new();

    for index in order {
        let sequence = &sequences[index];
        assert!(!sequence.is_empty(), "sequence {index} is empty");

        let shared = path
            .iter()
            .zip(sequence)
            .take_while(|(a, b)| a == b)
            .count();
        path.truncate(shared);
        states.truncate(shared);
        if let Walk::Trajectories(t) = how {
            let len = states.last().map_or(0, |s| s.len);
            t.predicted.truncate(len);
            t.stitched.truncate(len);
        }

        for &primitive in &sequence[shared..] {
            let state = match (path.last(), states.last(), &mut *how) {
                (Some(&previous), Some(&state), Walk::Tabulated(tables)) => {
                    let mut state = state;
                    state.append_tabulated(tables.get(library, previous, primitive), params);
                    state
                }
                (Some(&previous), Some(&state), Walk::Trajectories(t)) => {
                    let mut state = state;
                    let segment = Segment {
                        interpolation: library.interpolation(previous, primitive),
                        start_single: library.start_single(primitive),
                    };
                    state.append(&segment, params, Some(t));
                    state
                }
                (_, _, how) => {
                    let trajectories = match how {
                        Walk::Trajectories(t) => Some(t),
                        Walk::Tabulated(_) => None,
                    };
                    Predictor::start(library.single(primitive), params, trajectories)
                }
            };
            path.push(primitive);
            states.push(state);
        }

        let outcome = states.last().expect("sequence is not empty").outcome();
        let trajectories = match how {
            Walk::Trajectories(t) => Some(t.clone()),
            Walk::Tabulated(_) => None,
        };
        results[index] = Some((outcome, trajectories));
    }

    results
        .into_iter()
        .map(|r| r.expect("every sequence is visited once in `order`"))
        .collect()
}

/// The state of Algorithm 3 after its first `len` samples. Everything a later sample
/// needs is here: Alg. 4 only adds onto the last stitched angle, v and a only look one
/// sample back, and `predictTraj(i)` only needs `predictTraj(i−1)`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Predictor {
    len: usize,
    /// `data(len)`, Alg. 4's `lastAngle`
    stitched: f64,
    /// `v(len)`
    velocity: f64,
    /// `stepMultiplier` after the update with `a(len)`
    step_multiplier: f64,
    /// `predictTraj(len)`
    predicted: f64,
    first_fall_index: Option<usize>,
    peak_abs_angle: f64,
}

impl Predictor {
    /// Lines 5–9 of Alg. 3 over `single_{P1}` (Alg. 4 line 1): predicted = stitched =
    /// recorded, and only `stepMultiplier` evolves. These samples are never checked.
    pub(super) fn start(
        single_first: &[f64],
        params: &Params,
        mut trajectories: Option<&mut Trajectories>,
    ) -> Self {
        assert!(
            !single_first.is_empty(),
            "single trace of the first primitive must not be empty"
        );
        let mut state = Self {
            len: 0,
            stitched: 0.0,
            velocity: 0.0,
            step_multiplier: 0.0,
            predicted: 0.0,
            first_fall_index: None,
            peak_abs_angle: 0.0,
        };
        for &angle in single_first {
            state.push(angle, false, params, trajectories.as_deref_mut());
        }
        state
    }

    /// Lines 11–18 of Alg. 3 over the samples one further primitive adds (Alg. 4 lines 4–11).
    fn append(
        &mut self,
        segment: &Segment<'_>,
        params: &Params,
        mut trajectories: Option<&mut Trajectories>,
    ) {
        for delta in segment_deltas(segment) {
            self.push(
                self.stitched + delta,
                true,
                params,
                trajectories.as_deref_mut(),
            );
        }
    }

    /// [`Self::append`] without trajectories, through the segment's table: O(log n) unless the
    /// segment may hold the first fall or overflow `exp`, where it goes sample by sample.
    pub(super) fn append_tabulated(&mut self, table: &SegmentTable, params: &Params) {
        let Some((&first, later)) = table.deltas().split_first() else {
            return;
        };
        self.push(self.stitched + first, true, params, None);
        let threshold = params.fallen_threshold;
        let band = FALL_BAND * threshold.max(1.0);
        match table.effect(self.step_multiplier, self.predicted) {
            Some(effect)
                if self.first_fall_index.is_some()
                    || effect.peak_abs_angle() < threshold - band =>
            {
                self.len += later.len();
                self.stitched += table.later_delta();
                self.velocity = *table.deltas().last().expect("the first delta is there");
                self.step_multiplier = effect.step_multiplier;
                self.predicted = effect.predicted;
                self.peak_abs_angle = self.peak_abs_angle.max(effect.peak_abs_angle());
            }
            _ => {
                for &delta in later {
                    self.push(self.stitched + delta, true, params, None);
                }
            }
        }
    }

    /// One sample `i = len + 1` of Alg. 3, with `data(i) = stitched`. `beyond_first`:
    /// whether `i > |single_{P1}|`, i.e. whether the sample is predicted and checked.
    fn push(
        &mut self,
        stitched: f64,
        beyond_first: bool,
        params: &Params,
        trajectories: Option<&mut Trajectories>,
    ) {
        // v(1) = 0 and, as `velocity` starts at 0, a(1) = 0
        let velocity = if self.len == 0 {
            0.0
        } else {
            stitched - self.stitched
        };
        let acceleration = velocity - self.velocity;
        let predicted = if beyond_first {
            // line 12 uses stepMultiplier from before line 13's update. 0·e^sm is 0 for every
            // sm; computing it would give NaN once e^sm overflows to infinity.
            let change = if velocity == 0.0 {
                0.0
            } else {
                velocity * self.step_multiplier.exp()
            };
            change + self.predicted
        } else {
            stitched
        };
        self.step_multiplier = multiplier(acceleration, self.step_multiplier, params);
        if beyond_first && predicted.abs() > params.fallen_threshold {
            self.first_fall_index.get_or_insert(self.len);
        }
        self.peak_abs_angle = self.peak_abs_angle.max(predicted.abs());
        self.stitched = stitched;
        self.velocity = velocity;
        self.predicted = predicted;
        self.len += 1;
        if let Some(t) = trajectories {
            t.stitched.push(stitched);
            t.predicted.push(predicted);
        }
    }

    pub(super) fn outcome(&self) -> Outcome {
        Outcome {
            falls: self.first_fall_index.is_some(),
            first_fall_index: self.first_fall_index,
            peak_abs_angle: self.peak_abs_angle,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    fn assert_all_close(actual: &[f64], expected: &[f64]) {
        assert_eq!(actual.len(), expected.len(), "{actual:?} vs {expected:?}");
        assert!(
            actual.iter().zip(expected).all(|(&a, &e)| close(a, e)),
            "{actual:?} vs {expected:?}"
        );
    }

    // Worked by hand with inertialMultiplier = 1, accThres = 0.005, stepMultiplierDec =
    // 0.001, fallenThresh = 0.7.
    //
    // single_{P1} = (−0.3, −0.2, 0.0): v = (0, 0.1, 0.2), a = (0, 0.1, 0.1)
    //   sm: i=1 a=0 → 0 − 0.001 → clamped 0; i=2 → 0.1; i=3 → 0.2
    // segment 1: interpolation (0, 0.5), startSingle (2, 2): data(4) = 0.5, data(5) = 0.5
    //   i=4: v=0.5, a=0.3: pred = 0.5·e^0.2 + 0 = 0.610701, then sm = 0.5
    //        (the updated sm would give 0.5·e^0.5 = 0.824 > 0.7, a fall)
    //   i=5: v=0,  a=−0.5: pred = 0 + 0.610701, then sm = 0
    // segment 2: interpolation (1, 1.1), startSingle (4): data(6) = 0.6
    //   i=6: v=0.1, a=0.1: pred = 0.1·e^0 + 0.610701 = 0.710701 > 0.7 → falls at i=6
    //        (0-based index 5), then sm = 0.1
    // Had v(1) been data(1) = −0.3, a would start (−0.3, 0.4, 0.1), sm would end the
    // single part at 0.5 and i=4 would already give 0.824 > 0.7.
    const HAND: Params = Params {
        inertial_multiplier: 1.0,
        fallen_threshold: 0.7,
        acc_threshold: 0.005,
        step_multiplier_dec: 0.001,
    };
    const SINGLE: [f64; 3] = [-0.3, -0.2, 0.0];
    const SEGMENTS: [Segment<'static>; 2] = [
        Segment {
            interpolation: &[0.0, 0.5],
            start_single: &[2.0, 2.0],
        },
        Segment {
            interpolation: &[1.0, 1.1],
            start_single: &[4.0],
        },
    ];

    #[test]
    fn an_overflowed_multiplier_falls_and_never_makes_nan() {
        let params = Params {
            inertial_multiplier: 1000.0,
            ..Params::default()
        };
        // a = 0.8 at the jump drives stepMultiplier to 800, past exp's range (≈ 709.8); the
        // zero velocity that follows must leave the angle where it is, not turn it into NaN.
        let segments = [Segment {
            interpolation: &[0.0, 0.8, 0.8, 0.8],
            start_single: &[0.0, 0.5, 1.0],
        }];
        let (outcome, t) = feasibility(&[0.0, 0.0], &segments, &params);
        assert!(t.predicted.iter().all(|p| !p.is_nan()), "{:?}", t.predicted);
        assert!(outcome.falls);
        assert_eq!(t.predicted[3], 0.8);
        assert_eq!(outcome.first_fall_index, Some(5));
        assert!(outcome.peak_abs_angle > 1e200);
    }

    #[test]
    fn hand_case_without_fall() {
        let (outcome, t) = feasibility(&SINGLE, &SEGMENTS[..1], &HAND);
        let p4 = 0.5 * 0.2f64.exp();
        assert!(!outcome.falls);
        assert_eq!(outcome.first_fall_index, None);
        assert!(close(outcome.peak_abs_angle, p4));
        assert_all_close(&t.stitched, &[-0.3, -0.2, 0.0, 0.5, 0.5]);
        assert_all_close(&t.predicted, &[-0.3, -0.2, 0.0, p4, p4]);
    }

    #[test]
    fn hand_case_with_fall() {
        let (outcome, t) = feasibility(&SINGLE, &SEGMENTS, &HAND);
        let p4 = 0.5 * 0.2f64.exp();
        let p6 = 0.1 + p4;
        assert!(outcome.falls);
        assert_eq!(outcome.first_fall_index, Some(5));
        assert!(close(outcome.peak_abs_angle, p6));
        assert_all_close(&t.stitched, &[-0.3, -0.2, 0.0, 0.5, 0.5, 0.6]);
        assert_all_close(&t.predicted, &[-0.3, -0.2, 0.0, p4, p4, p6]);
        assert_eq!(t.stitched, super::super::stitch(&SINGLE, &SEGMENTS));
    }

    #[test]
    fn single_part_is_not_checked() {
        // 1.5 exceeds the threshold but belongs to single_{P1}; the flat interpolation
        // predicts 0 + 0.0.
        let flat = Segment {
            interpolation: &[0.3, 0.3],
            start_single: &[],
        };
        let (outcome, t) = feasibility(&[0.0, 1.5, 0.0], &[flat], &Params::default());
        assert!(!outcome.falls);
        assert_eq!(outcome.first_fall_index, None);
        assert_eq!(outcome.peak_abs_angle, 1.5);
        assert_eq!(t.predicted, vec![0.0, 1.5, 0.0, 0.0]);
    }

    #[test]
    fn first_fall_index_is_the_first_one() {
        // Two samples over the threshold; the first is reported.
        let jump = Segment {
            interpolation: &[0.0, 2.0, 4.0],
            start_single: &[],
        };
        let (outcome, _) = feasibility(&[0.0], &[jump], &Params::default());
        assert_eq!(outcome.first_fall_index, Some(1));
    }

    struct Lib;

    impl TraceSource for Lib {
        fn single(&self, _: usize) -> &[f64] {
            &SINGLE
        }
        fn start_single(&self, primitive: usize) -> &[f64] {
            SEGMENTS[primitive - 1].start_single
        }
        fn interpolation(&self, from: usize, to: usize) -> &[f64] {
            assert_eq!(from + 1, to);
            SEGMENTS[from].interpolation
        }
    }

    #[test]
    fn batch_matches_feasibility_and_keeps_input_order() {
        let sequences = vec![vec![0, 1, 2], vec![0], vec![0, 1], vec![0, 1, 2]];
        let results = predict_batch(&Lib, &sequences, &HAND, true);
        let expected = [
            feasibility(&SINGLE, &SEGMENTS, &HAND),
            feasibility(&SINGLE, &[], &HAND),
            feasibility(&SINGLE, &SEGMENTS[..1], &HAND),
            feasibility(&SINGLE, &SEGMENTS, &HAND),
        ];
        for ((outcome, t), (e_outcome, e_t)) in results.into_iter().zip(expected) {
            assert_eq!(outcome, e_outcome);
            assert_eq!(t, Some(e_t));
        }
        let without = predict_batch(&Lib, &sequences, &HAND, false);
        assert!(without.iter().all(|(_, t)| t.is_none()));
        assert_eq!(without[0].0.first_fall_index, Some(5));
    }

    #[test]
    fn empty_batch() {
        assert!(predict_batch(&Lib, &[], &HAND, true).is_empty());
    }

    #[test]
    #[should_panic(expected = "is empty")]
    fn empty_sequence_panics() {
        let _ = predict_batch(&Lib, &[vec![]], &HAND, false);
    }
}
