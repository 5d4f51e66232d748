//! The counting half of the experiment's fidelity check: which trials made at the experiment's
//! setting to make again at the reference, and how the outcomes of both agree. The
//! simulations themselves are the caller's. Pure.

use crate::scoring::{majority_fell, runs_to_decide_majority};
use serde::Serialize;

/// The next round of reference runs: for each sequence `s` with `runs[s]` trials of which the
/// first `reference[s].len()` were made again at the reference, the fewest next trials that
/// could decide the reference's majority over all `runs[s]`, as `(sequence, trial index)` in
/// order. Empty once every sequence's majority is decided: rounds of these make most
/// sequences stop at about half of their trials.
///
/// # Panics
///
/// If `reference` has fewer sequences than `runs`, or one has more outcomes than trials.
pub fn reference_round(runs: &[usize], reference: &[Vec<bool>]) -> Vec<(usize, usize)> {
    runs.iter()
        .zip(reference)
        .enumerate()
        .flat_map(|(s, (&n, made))| {
            let fell = made.iter().filter(|f| **f).count();
            let more = runs_to_decide_majority(n, fell, made.len() - fell);
            (made.len()..made.len() + more).map(move |trial| (s, trial))
        })
        .collect()
}

/// One sequence at both settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct SequenceCounts {
    /// Runs that fell at the experiment's setting.
    pub runs_fell: usize,
    /// Runs made at the experiment's setting.
    pub runs: usize,
    /// The first of the same runs (same seeds) made again at the reference: as many as it
    /// took to decide the reference's majority over all `runs`.
    pub reference_runs: usize,
    /// Those that fell.
    pub reference_runs_fell: usize,
    /// Whether the majority outcomes agree.
    pub same_majority: bool,
}

/// How the outcomes at the two settings agree, run by run and by majority.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Agreement {
    /// Per sequence, in the order given.
    pub per_sequence: Vec<SequenceCounts>,
    /// The runs made at both settings.
    pub runs: usize,
    /// Of those, the runs whose outcome (fell or not) is the same at both.
    pub same_outcome_runs: usize,
}

impl Agreement {
    /// [`Agreement::same_outcome_runs`] as a share of the runs compared (0 for none).
    pub fn same_outcome_fraction(&self) -> f64 {
        self.same_outcome_runs as f64 / self.runs.max(1) as f64
    }

    /// The sequences whose majority outcome is the same at both settings.
    pub fn same_majority_sequences(&self) -> usize {
        self.per_sequence.iter().filter(|s| s.same_majority).count()
    }
}

/// Compares each sequence's outcomes at the experiment's setting (`fell[s]`, all its runs)
/// with those of its first runs made again at the reference (`reference[s]`, as
/// [`reference_round`] chose them): the runs pairwise, and the majorities over all of
/// `fell[s]`'s runs (the reference's decided by the runs it made).
///
/// # Panics
///
/// If `reference` has fewer sequences than `fell`.
pub fn agreement(fell: &[Vec<bool>], reference: &[Vec<bool>]) -> Agreement {
    let per_sequence = fell
        .iter()
        .zip(reference)
        .map(|(runs, reference)| {
            let n = runs.len();
            let runs_fell = runs.iter().filter(|f| **f).count();
            let reference_runs_fell = reference.iter().filter(|f| **f).count();
            SequenceCounts {
                runs_fell,
                runs: n,
                reference_runs: reference.len(),
                reference_runs_fell,
                same_majority: majority_fell(n, runs_fell) == majority_fell(n, reference_runs_fell),
            }
        })
        .collect();
    let compared: Vec<(bool, bool)> = fell
        .iter()
        .zip(reference)
        .flat_map(|(runs, reference)| runs.iter().zip(reference).map(|(f, r)| (*f, *r)))
        .collect();
    Agreement {
        per_sequence,
        runs: compared.len(),
        same_outcome_runs: compared.iter().filter(|(f, r)| f == r).count(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_add_the_fewest_runs_that_could_decide_each_majority() {
        // 10 runs: nothing made yet needs 5 (5 standing decide; a fall needs 6).
        assert_eq!(reference_round(&[10], &[vec![]]).len(), 5);
        // 4 stood of the first 5: one more standing decides.
        let made = vec![false, false, true, false, false];
        assert_eq!(
            reference_round(&[10], std::slice::from_ref(&made)),
            [(0, 5)]
        );
        // Decided: 5 stood.
        let mut decided = made;
        decided.push(false);
        // 1 run: one made decides; the second sequence starts at its first run.
        assert_eq!(
            reference_round(&[10, 1, 1], &[decided, vec![true], vec![]]),
            [(2, 0)]
        );
    }

    #[test]
    fn rounds_until_decided_make_what_a_run_of_all_would_decide() {
        // Sequences whose every run falls, or stands, or alternates, at the reference.
        let truth: [fn(usize) -> bool; 3] = [|_| true, |_| false, |i| i % 2 == 0];
        let runs = [10, 10, 7];
        let mut made: Vec<Vec<bool>> = vec![Vec::new(); 3];
        loop {
            let round = reference_round(&runs, &made);
            if round.is_empty() {
                break;
            }
            for (s, trial) in round {
                assert_eq!(trial, made[s].len(), "the next trial, in order");
                made[s].push(truth[s](trial));
            }
        }
        assert_eq!(made.iter().map(Vec::len).collect::<Vec<_>>(), [6, 5, 7]);
        for (s, made) in made.iter().enumerate() {
            let all: usize = (0..runs[s]).filter(|&i| truth[s](i)).count();
            let fell = made.iter().filter(|f| **f).count();
            assert_eq!(majority_fell(runs[s], fell), majority_fell(runs[s], all));
        }
    }

    #[test]
    fn agreement_compares_the_runs_made_at_both_and_the_majorities_over_all() {
        let fell = vec![
            vec![true, true, true, false],
            vec![false, false, true, false],
        ];
        // The first sequence: 3 of 4 fell; the reference's 3 first runs all fell (same
        // majority). The second: 1 of 4; the reference stood once, then fell twice (2 of 4: no
        // majority either).
        let reference = vec![vec![true, true, true], vec![false, true, true]];
        let agreement = agreement(&fell, &reference);
        assert_eq!(
            agreement.per_sequence,
            [
                SequenceCounts {
                    runs_fell: 3,
                    runs: 4,
                    reference_runs: 3,
                    reference_runs_fell: 3,
                    same_majority: true,
                },
                SequenceCounts {
                    runs_fell: 1,
                    runs: 4,
                    reference_runs: 3,
                    reference_runs_fell: 2,
                    same_majority: true,
                },
            ]
        );
        assert_eq!((agreement.runs, agreement.same_outcome_runs), (6, 5));
        assert_eq!(agreement.same_outcome_fraction(), 5.0 / 6.0);
        assert_eq!(agreement.same_majority_sequences(), 2);
        assert_eq!(super::agreement(&[], &[]).same_outcome_fraction(), 0.0);
    }
}
