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
    /// The point of one `(multiplier, counts)` pair as [`points`] returns them.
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

/// Whether ProFeaSM predicts each sequence to fall, per multiplier: `[m][s]` for
/// `multipliers[m]` and `sequences[s]`.
pub fn predictions(
    processed: &Processed,
    sequences: &[Vec<usize>],
    base: &Params,
    multipliers: &[f64],
) -> Vec<Vec<bool>> {
    multipliers
        .iter()
        .map(|&inertial_multiplier| {
            let params = Params {
                inertial_multiplier,
                ..*base
            };
            processed
                .predict(sequences, &params, false, 1)
                .iter()
                .map(|p| p.first_fall.is_some())
                .collect()
        })
        .collect()
}

/// `(multiplier, counts)` per multiplier over the sequences `subset` (indices) of a
/// [`predictions`] matrix.
pub fn points(
    multipliers: &[f64],
    predicted: &[Vec<bool>],
    actual: &[bool],
    subset: &[usize],
) -> Vec<(f64, Confusion)> {
    multipliers
        .iter()
        .zip(predicted)
        .map(|(&m, row)| (m, Confusion::over(row, actual, subset)))
        .collect()
}

/// The fall fractions (runs fell / runs) between which a sequence's outcome is uncertain,
/// both included: with 10 runs, 2 to 8 falls.
pub const KNIFE_EDGE: (f64, f64) = (0.2, 0.8);

/// Whether a sequence whose `fell` of `runs` fell is knife-edge ([`KNIFE_EDGE`]).
pub fn knife_edge(runs: usize, fell: usize) -> bool {
    let fraction = fell as f64 / runs.max(1) as f64;
    (KNIFE_EDGE.0 - 1e-12..=KNIFE_EDGE.1 + 1e-12).contains(&fraction)
}

/// One fold of a held-out calibration: the multiplier its training part chose and how it
/// scored on the fold.
#[derive(Debug, Clone, PartialEq)]
pub struct Fold {
    /// Indices of the fold's (test) sequences.
    pub test: Vec<usize>,
    /// The multiplier chosen on the other folds.
    pub chosen: f64,
    /// Whether it reached the target recall there (if none did: the highest recall's).
    pub reached_target: bool,
    /// Its predictions on this fold.
    pub counts: Confusion,
}

/// Stratified k-fold assignment: the falling sequences (in order) dealt to folds 0, 1, …, k−1,
/// 0, …, then the standing ones continuing the deal, so each fold gets its share of both.
pub fn fold_of(actual: &[bool], k: usize) -> Vec<usize> {
    let mut fold = vec![0; actual.len()];
    let mut next = 0;
    for want in [true, false] {
        for (s, &fell) in actual.iter().enumerate() {
            if fell == want {
                fold[s] = next % k;
                next += 1;
            }
        }
    }
    fold
}

/// Held-out calibration: for each of `k` stratified folds ([`fold_of`]), choose the multiplier
/// on the other folds as [`recommend`] does (falling back to the highest recall, then the
/// highest precision, then the smaller multiplier, when none reaches `target_recall`) and
/// score it on the fold.
pub fn held_out(
    multipliers: &[f64],
    predicted: &[Vec<bool>],
    actual: &[bool],
    k: usize,
    target_recall: f64,
) -> Vec<Fold> {
    let fold = fold_of(actual, k);
    (0..k)
        .map(|f| {
            let (test, train): (Vec<usize>, Vec<usize>) =
                (0..actual.len()).partition(|&s| fold[s] == f);
            let trained = points(multipliers, predicted, actual, &train);
            let recommended = recommend(&trained, target_recall);
            let chosen = recommended.unwrap_or_else(|| highest_recall(&trained));
            let row = multipliers
                .iter()
                .position(|&m| m == chosen)
                .expect("chosen among the multipliers");
            Fold {
                counts: Confusion::over(&predicted[row], actual, &test),
                test,
                chosen,
                reached_target: recommended.is_some(),
            }
        })
        .collect()
}

/// A held-out calibration's counts added up: every sequence predicted once, by the multiplier
/// its fold's training part chose; over all the folds' sequences, and over those `kept`
/// (`kept[s]`; an evaluation keeps those that are not knife-edge).
///
/// # Panics
///
/// If a fold's multiplier is not among `multipliers`.
pub fn pooled(
    folds: &[Fold],
    multipliers: &[f64],
    predicted: &[Vec<bool>],
    actual: &[bool],
    kept: &[bool],
) -> (Confusion, Confusion) {
    folds.iter().fold(
        (Confusion::default(), Confusion::default()),
        |(all, robust), fold| {
            let row = multipliers
                .iter()
                .position(|&m| m == fold.chosen)
                .expect("chosen among the multipliers");
            let kept_test: Vec<usize> = fold.test.iter().copied().filter(|&s| kept[s]).collect();
            (
                all.plus(fold.counts),
                robust.plus(Confusion::over(&predicted[row], actual, &kept_test)),
            )
        },
    )
}

/// The multiplier of the highest recall, then precision, then the smaller multiplier.
fn highest_recall(points: &[(f64, Confusion)]) -> f64 {
    let key = |c: &Confusion| (c.recall().unwrap_or(0.0), c.precision().unwrap_or(0.0));
    points
        .iter()
        .fold(None, |best: Option<&(f64, Confusion)>, point| match best {
            Some(b) if key(&b.1) >= key(&point.1) => Some(b),
            _ => Some(point),
        })
        .map_or(0.0, |(m, _)| *m)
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
    /// Counts the sequences `subset` (indices) of `predicted` against `actual`.
    pub fn over(predicted: &[bool], actual: &[bool], subset: &[usize]) -> Self {
        Confusion::count(subset.iter().map(|&s| (predicted[s], actual[s])))
    }

    /// The counts of both together.
    pub fn plus(self, other: Confusion) -> Self {
        Confusion {
            tp: self.tp + other.tp,
            fp: self.fp + other.fp,
            fn_: self.fn_ + other.fn_,
            tn: self.tn + other.tn,
        }
    }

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

/// The fewest further runs that could decide [`majority_fell`] over `runs` once `fell` of the
/// first ones fell and `stood` stood: 0 when it is decided (more than half fell, or at least
/// half stood) or no run is left.
pub fn runs_to_decide_majority(runs: usize, fell: usize, stood: usize) -> usize {
    let to_fall = (runs / 2 + 1).saturating_sub(fell);
    let to_stand = runs.div_ceil(2).saturating_sub(stood);
    to_fall.min(to_stand).min(runs.saturating_sub(fell + stood))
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
    fn pooled_adds_the_folds_and_the_kept_sequences_of_each() {
        let multipliers = [10.0, 20.0];
        let predicted = vec![
            vec![true, false, false, false],
            vec![true, true, true, false],
        ];
        let actual = [true, true, false, false];
        let fold = |test: Vec<usize>, row: usize| Fold {
            counts: Confusion::over(&predicted[row], &actual, &test),
            test,
            chosen: multipliers[row],
            reached_target: true,
        };
        // Fold 0 (sequences 0, 2) chose 20: a true and a false positive; fold 1 (1, 3)
        // chose 10: a false and a true negative. Sequence 1 is not kept.
        let folds = [fold(vec![0, 2], 1), fold(vec![1, 3], 0)];
        let kept = [true, false, true, true];
        let (all, robust) = pooled(&folds, &multipliers, &predicted, &actual, &kept);
        let counts = |tp, fp, fn_, tn| Confusion { tp, fp, fn_, tn };
        assert_eq!(all, counts(1, 1, 1, 1));
        assert_eq!(robust, counts(1, 1, 0, 1));
    }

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
    fn a_majority_is_decided_by_six_falls_or_five_stands_of_ten() {
        assert_eq!(runs_to_decide_majority(10, 0, 0), 5);
        assert_eq!(runs_to_decide_majority(10, 4, 3), 2);
        assert_eq!(runs_to_decide_majority(10, 6, 0), 0);
        assert_eq!(runs_to_decide_majority(10, 0, 5), 0);
        assert_eq!(runs_to_decide_majority(10, 5, 4), 1);
        assert_eq!(runs_to_decide_majority(2, 1, 0), 1);
        assert_eq!(runs_to_decide_majority(0, 0, 0), 0);
    }

    #[test]
    fn knife_edge_is_two_to_eight_of_ten() {
        let edges: Vec<usize> = (0..=10).filter(|&fell| knife_edge(10, fell)).collect();
        assert_eq!(edges, [2, 3, 4, 5, 6, 7, 8]);
        assert!(!knife_edge(1, 1) && !knife_edge(1, 0));
    }

    #[test]
    fn folds_are_stratified_and_cover_every_sequence_once() {
        let actual = [
            true, false, false, true, false, true, false, false, true, false,
        ];
        let fold = fold_of(&actual, 3);
        for f in 0..3 {
            let falls = (0..10).filter(|&s| fold[s] == f && actual[s]).count();
            let stands = (0..10).filter(|&s| fold[s] == f && !actual[s]).count();
            assert!(
                (1..=2).contains(&falls) && (1..=3).contains(&stands),
                "{fold:?}"
            );
        }
    }

    #[test]
    fn held_out_folds_choose_on_the_rest_and_score_on_themselves() {
        // Four sequences, two multipliers. Multiplier 10 catches only sequence 0's fall;
        // 20 catches both falls and raises a false alarm on sequence 3.
        let actual = [true, true, false, false];
        let predicted = vec![
            vec![true, false, false, false],
            vec![true, true, false, true],
        ];
        let folds = held_out(&[10.0, 20.0], &predicted, &actual, 2, 1.0);
        // Folds by the stratified deal: {0, 2} and {1, 3}.
        assert_eq!(folds[0].test, [0, 2]);
        assert_eq!(folds[1].test, [1, 3]);
        // Training on {1, 3}: only 20 reaches recall 1 (catches 1); it scores {0, 2} cleanly.
        assert_eq!((folds[0].chosen, folds[0].reached_target), (20.0, true));
        assert_eq!(
            folds[0].counts,
            Confusion {
                tp: 1,
                fp: 0,
                fn_: 0,
                tn: 1
            }
        );
        // Training on {0, 2}: both reach recall 1 at precision 1; the smaller, 10, misses 1.
        assert_eq!((folds[1].chosen, folds[1].reached_target), (10.0, true));
        assert_eq!(
            folds[1].counts,
            Confusion {
                tp: 0,
                fp: 0,
                fn_: 1,
                tn: 1
            }
        );
        // When no multiplier reaches the target, the highest recall is taken: fold 1 trains
        // on {0, 2, 4}, where 20 catches one of the two falls and 10 none.
        let actual = [true, true, true, false, false, false];
        let mut catches_0 = vec![false; 6];
        catches_0[0] = true;
        let none = held_out(&[10.0, 20.0], &[vec![false; 6], catches_0], &actual, 2, 1.0);
        assert_eq!(none[1].test, [1, 3, 5]);
        assert_eq!((none[1].chosen, none[1].reached_target), (20.0, false));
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
