//! The algorithmic core of `ProFeaSM` (Tay, Chen & Veloso 2014, Section 3.2): predicting
//! whether a sequence of motion primitives makes a humanoid robot fall, from body
//! angles recorded while executing single primitives and pairwise interpolations.
//!
//! Pure functions over `f64` slices: no I/O, no state between calls.
//!
//! # Mapping to the paper
//!
//! | Paper | Here |
//! |---|---|
//! | Alg. 1 `ProFeaSM` | composed by the service: [`process()`] per recording and axis, then [`predict_batch`] |
//! | Alg. 2 Process | [`process()`], which returns the *index* of the chosen iteration |
//! | Alg. 3 Feasibility | [`feasibility`] (one sequence) and [`predict_batch`] (many, sharing prefixes; each segment in O(log n) through its [`SegmentTable`]) |
//! | Alg. 4 Stitch | [`stitch()`]; also available as [`Trajectories::stitched`] |
//! | Alg. 5 Multiplier | [`multiplier`] |
//! | `inertialMultiplier`, `fallenThresh`, `accThres`, `stepMultiplierDec` | [`Params`] |
//! | the "list of possible combinations of sequences" (Sections 3.1, 4.1) | [`generate_sequences`] |
//! | (beyond the paper) the safest of those sequences, without listing them | [`search_safest`]; by an ensemble's cost, [`search_lanes`] |
//!
//! Alg. 1 runs Process only when more than one iteration was recorded; as [`process()`]
//! of a single iteration returns that iteration, the service can call it unconditionally.
//!
//! The paper indexes from 1; this module stores 0-based slices, and the one index it
//! reports, [`Outcome::first_fall_index`], is 0-based.
//!
//! Feasibility and Stitch are computed together by one incremental step machine (the
//! private `Predictor`). Each primitive's contribution depends only on the state left by
//! the primitives before it. That is why [`predict_batch`] can compute a shared prefix
//! once, and why a prefix that falls still falls, at the same index, however it is
//! extended.
//!
//! Traces passed in must hold finite values; the edge of the service checks this.

mod generate;
mod predict;
mod process;
mod search;
mod stitch;
mod tabulated;
mod traces;

#[cfg(test)]
mod tests;

pub use generate::{GenerateError, LabelOrder, count_sequences, generate_sequences};
pub use predict::{Outcome, Trajectories, feasibility, predict_batch, predict_outcomes};
pub use process::process;
pub use search::{
    Found, Ranking, SearchLimits, SearchOutcome, search_lanes, search_safest, search_steps,
};
pub use stitch::{Segment, stitch};
pub use tabulated::{FALL_BAND, MAX_FAST_EXPONENT, SegmentTable, SegmentTables, TableMap};
pub use traces::TraceSource;

/// The tunable constants of Algorithms 3 and 5. The defaults are the values the paper
/// reports using (Section 4.1; `inertial_multiplier` = 90 gave full recall).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Params {
    /// `inertialMultiplier`: scales the acceleration's effect on `stepMultiplier`.
    pub inertial_multiplier: f64,
    /// `fallenThresh`: a predicted body angle whose magnitude exceeds this counts as a fall.
    pub fallen_threshold: f64,
    /// `accThres`: accelerations with a smaller magnitude count as zero.
    pub acc_threshold: f64,
    /// `stepMultiplierDec`: how much `stepMultiplier` decays at (near) zero acceleration.
    pub step_multiplier_dec: f64,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            inertial_multiplier: 90.0,
            fallen_threshold: 1.0,
            acc_threshold: 0.005,
            step_multiplier_dec: 0.001,
        }
    }
}

/// Algorithm 5: the step multiplier after a time step with body-angle acceleration `a`.
///
/// At (near) zero acceleration the multiplier decays by `step_multiplier_dec`; otherwise
/// it moves by `a × inertial_multiplier`. It never goes below 0, so the velocity factor
/// `exp(stepMultiplier)` used by Algorithm 3 is always at least 1.
#[must_use]
pub fn multiplier(a: f64, step_multiplier: f64, params: &Params) -> f64 {
    let updated = step_multiplier + increment(a, params);
    if updated < 0.0 { 0.0 } else { updated }
}

/// Algorithm 5's change to the step multiplier before the clamp at 0. It depends on the
/// acceleration alone, never on the multiplier: what makes [`SegmentTable`] possible.
fn increment(a: f64, params: &Params) -> f64 {
    if a.abs() < params.acc_threshold {
        -params.step_multiplier_dec
    } else {
        a * params.inertial_multiplier
    }
}

#[cfg(test)]
mod multiplier_tests {
    use super::*;

    const P: Params = Params {
        inertial_multiplier: 90.0,
        fallen_threshold: 1.0,
        acc_threshold: 0.005,
        step_multiplier_dec: 0.001,
    };

    #[test]
    fn default_params_are_the_papers() {
        assert_eq!(Params::default(), P);
    }

    #[test]
    fn small_acceleration_decays() {
        // |0.004| < 0.005: 0.5 − 0.001
        assert!((multiplier(0.004, 0.5, &P) - 0.499).abs() < 1e-15);
        assert!((multiplier(-0.004, 0.5, &P) - 0.499).abs() < 1e-15);
    }

    #[test]
    fn large_acceleration_scales_by_inertial_multiplier() {
        // 0.2 + 0.01 × 90 = 1.1
        assert!((multiplier(0.01, 0.2, &P) - 1.1).abs() < 1e-12);
        // 2.0 − 0.01 × 90 = 1.1
        assert!((multiplier(-0.01, 2.0, &P) - 1.1).abs() < 1e-12);
    }

    #[test]
    fn threshold_itself_is_not_small() {
        // |a| = accThres fails the strict test `|a| < accThres`: 0 + 0.005 × 90 = 0.45
        assert!((multiplier(0.005, 0.0, &P) - 0.45).abs() < 1e-12);
    }

    #[test]
    fn clamps_at_zero() {
        assert_eq!(multiplier(0.0, 0.0005, &P), 0.0); // decay below 0
        assert_eq!(multiplier(0.0, 0.0, &P), 0.0);
        assert_eq!(multiplier(-0.01, 0.5, &P), 0.0); // 0.5 − 0.9 < 0
    }
}
