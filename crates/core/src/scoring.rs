//! How well predictions match what happened: confusion counts, precision and recall per
//! inertialMultiplier (the paper's Fig. 3), and the multiplier to recommend. Pure.

use crate::algorithms::Params;
use crate::batch::Processed;
use serde::{Deserialize, Serialize};

/// Precision, recall and the counts behind them, as reports show them.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Scores {
    /// [`Confusion::precision`]: None when nothing was predicted to fall.
    pub precision: Option<f64>,
    /// [`Confusion::recall`]: None when nothing fell.
    pub recall: Option<f64>,
    /// The counts both are computed from.
    #[serde(flatten)]
    pub counts: Confusion,
}

impl From<Confusion> for Scores {
    fn from(counts: Confusion) -> Self {
        Scores {
            precision: counts.precision(),
            recall: counts.recall(),
            counts,
        }
    }
}

/// One point of a sweep: a multiplier and its scores.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Point {
    /// The `inertialMultiplier` the predictions were made with.
    pub inertial_multiplier: f64,
    /// How those predictions scored.
    #[serde(flatten)]
    pub scores: Scores,
}

impl Point {
    /// The point of one `(multiplier, counts)` pair as [`sweep`] returns them.
    pub fn of(&(inertial_multiplier, counts): &(f64, Confusion)) -> Self {
        Point {
            inertial_multiplier,
            scores: counts.into(),
        }
    }
}

/// The paper's sweep of inertialMultiplier (Section 4.1): 10, 20, …, 100.
pub const PAPER_MULTIPLIERS: [f64; 10] =
    [10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 100.0];

/// ProFeaSM's predictions of `sequences` against what happened (`actual`, one per sequence)
/// for each multiplier, and the stitch-only baseline: multiplier 0, where exp(stepMultiplier)
/// stays 1 and the prediction is the stitched trajectory itself.
pub fn sweep(
    processed: &Processed,
    sequences: &[Vec<usize>],
    actual: &[bool],
    base: &Params,
    multipliers: &[f64],
) -> (Vec<(f64, Confusion)>, Confusion) {
    let score = |inertial_multiplier: f64| {
        let params = Params {
            inertial_multiplier,
            ..*base
        };
        let predicted = processed.predict(sequences, &params, false);
        Confusion::count(
            predicted
                .iter()
                .map(|p| p.first_fall.is_some())
                .zip(actual.iter().copied()),
        )
    };
    (
        multipliers.iter().map(|&m| (m, score(m))).collect(),
        score(0.0),
    )
}

/// Counts of predicted against actual falls; a fall is the positive class, as in the paper.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Confusion {
    /// True positives: predicted to fall, and fell.
    pub tp: usize,
    /// False positives: predicted to fall, but stood.
    pub fp: usize,
    /// False negatives: predicted to stand, but fell (`fn` on the wire).
    #[serde(rename = "fn")]
    pub fn_: usize,
    /// True negatives: predicted to stand, and stood.
    pub tn: usize,
}

impl Confusion {
    /// Counts `(predicted_fall, actual_fall)` pairs.
    pub fn count(pairs: impl IntoIterator<Item = (bool, bool)>) -> Self {
        let mut c = Confusion::default();
        for pair in pairs {
            match pair {
                (true, true) => c.tp += 1,
                (true, false) => c.fp += 1,
                (false, true) => c.fn_ += 1,
                (false, false) => c.tn += 1,
            }
        }
        c
    }

    /// TP / (TP + FP); None when nothing was predicted to fall.
    pub fn precision(&self) -> Option<f64> {
        ratio(self.tp, self.tp + self.fp)
    }

    /// TP / (TP + FN); None when nothing fell.
    pub fn recall(&self) -> Option<f64> {
        ratio(self.tp, self.tp + self.fn_)
    }
}

fn ratio(numerator: usize, denominator: usize) -> Option<f64> {
    (denominator > 0).then(|| numerator as f64 / denominator as f64)
}

/// A sequence counts as falling when more than half of its runs fell.
pub fn majority_fell(runs: usize, fell: usize) -> bool {
    2 * fell > runs
}

/// The multiplier with the highest precision among those whose recall reaches the target
/// (the smaller multiplier on a tie); None when none reaches it.
pub fn recommend(points: &[(f64, Confusion)], target_recall: f64) -> Option<f64> {
    points
        .iter()
        .filter(|(_, c)| c.recall().is_some_and(|r| r >= target_recall))
        .map(|(m, c)| (*m, c.precision().unwrap_or(0.0)))
        .fold(None, |best: Option<(f64, f64)>, (m, p)| match best {
            Some((bm, bp)) if bp > p || (bp == p && bm <= m) => Some((bm, bp)),
            _ => Some((m, p)),
        })
        .map(|(m, _)| m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_precision_and_recall() {
        let c = Confusion::count([
            (true, true),
            (true, false),
            (false, true),
            (false, false),
            (true, true),
        ]);
        assert_eq!(
            c,
            Confusion {
                tp: 2,
                fp: 1,
                fn_: 1,
                tn: 1
            }
        );
        assert_eq!(c.precision(), Some(2.0 / 3.0));
        assert_eq!(c.recall(), Some(2.0 / 3.0));
        let nothing_predicted = Confusion::count([(false, true), (false, false)]);
        assert_eq!(nothing_predicted.precision(), None);
        assert_eq!(nothing_predicted.recall(), Some(0.0));
        assert_eq!(Confusion::count([(true, false)]).recall(), None);
    }

    #[test]
    fn majority_means_more_than_half() {
        assert!(majority_fell(10, 6));
        assert!(!majority_fell(10, 5));
        assert!(majority_fell(1, 1));
    }

    #[test]
    fn the_recommendation_keeps_the_target_recall() {
        let point = |m: f64, tp, fp, fn_| (m, Confusion { tp, fp, fn_, tn: 0 });
        let points = [
            point(60.0, 2, 0, 2),
            point(80.0, 4, 3, 0),
            point(90.0, 4, 2, 0),
            point(100.0, 4, 2, 0),
        ];
        assert_eq!(
            recommend(&points, 1.0),
            Some(90.0),
            "highest precision at full recall, smaller on a tie"
        );
        assert_eq!(recommend(&points, 0.5), Some(60.0));
        assert_eq!(recommend(&points[..1], 1.0), None);
    }
}
