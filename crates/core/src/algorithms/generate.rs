//! The candidate sequences for a task (Sections 3.1 and 4.1): one primitive per label,
//! never two primitives that share a label next to each other.

use std::collections::{BTreeSet, HashMap, HashSet};
use std::fmt;

/// In which order the labels of a task may be expressed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LabelOrder {
    /// In the given order.
    Fixed,
    /// In every order: all permutations of the label positions, in lexicographic order.
    #[default]
    Any,
}

impl LabelOrder {
    /// The most labels [`count_sequences`] and [`generate_sequences`] accept.
    ///
    /// Deciding whether any sequence exists is a Hamiltonian-path problem when the order
    /// is free, and the exact count costs up to `2^labels` states. Twelve labels already
    /// allow 12! ≈ 4.8 · 10^8 orders, far beyond any useful enumeration. In a fixed order
    /// the cost is linear in the number of labels; the limit is only the width of a mask.
    #[must_use]
    pub const fn max_labels(self) -> usize {
        match self {
            Self::Fixed => 64,
            Self::Any => 12,
        }
    }
}

/// Why no sequences were generated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GenerateError {
    /// More labels than [`LabelOrder::max_labels`] allows.
    TooManyLabels {
        /// How many labels were given.
        labels: usize,
        /// The most the order allows.
        max: usize,
    },
    /// The enumeration would walk `count` (label order, primitive choice) pairs, more
    /// than `limit`; see [`count_sequences`].
    TooMany {
        /// The exact number of pairs (saturated at `u128::MAX`).
        count: u128,
        /// The caller's limit.
        limit: usize,
    },
}

impl fmt::Display for GenerateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::TooManyLabels { labels, max } => {
                write!(
                    f,
                    "{labels} labels given, at most {max} are supported for this order"
                )
            }
            Self::TooMany { count, limit } => {
                write!(
                    f,
                    "{count} sequences would be generated, more than the limit of {limit}"
                )
            }
        }
    }
}

impl std::error::Error for GenerateError {}

/// The number of (label order, primitive choice) pairs [`generate_sequences`] walks,
/// computed exactly (saturating at `u128::MAX`) without enumerating them. It equals the
/// number of sequences returned unless a primitive carries two of the labels (then one
/// sequence can arise from several orders and is listed once).
///
/// # Errors
///
/// [`GenerateError::TooManyLabels`] beyond [`LabelOrder::max_labels`].
pub fn count_sequences(
    labels: &[String],
    primitive_labels: &[Vec<String>],
    order: LabelOrder,
) -> Result<u128, GenerateError> {
    let space = Space::new(labels, primitive_labels, order)?;
    Ok(space.total(&mut HashMap::new()))
}

/// Enumerates the sequences (lists of primitive indices) that express every label once,
/// each position with one primitive carrying that label, where no two neighbours share
/// any label (which also keeps a primitive from following itself). `primitive_labels[p]`
/// lists the labels of primitive `p`; labels compare as exact strings.
///
/// The order is deterministic: label permutations outermost (only the given one for
/// [`LabelOrder::Fixed`]), then primitives in index order per position, the first
/// position varying slowest. For the paper's charades task (three labels, two primitives
/// each, any order) that is 2 × 2 × 2 × 3! = 48 sequences.
///
/// A primitive may carry labels besides the one it stands for; they neither count as
/// expressed nor keep it from standing for another label elsewhere in the sequence. A
/// sequence that several label orders produce is listed once, at its first occurrence.
/// No labels give no sequences, since a sequence needs at least one primitive.
///
/// # Errors
///
/// The count of [`count_sequences`] is computed first, so if it exceeds `limit` the
/// enumeration is refused with [`GenerateError::TooMany`] before anything is allocated;
/// [`GenerateError::TooManyLabels`] beyond [`LabelOrder::max_labels`]. The enumeration
/// itself never enters a dead end, so its work is proportional to its output.
pub fn generate_sequences(
    labels: &[String],
    primitive_labels: &[Vec<String>],
    order: LabelOrder,
    limit: usize,
) -> Result<Vec<Vec<usize>>, GenerateError> {
    let space = Space::new(labels, primitive_labels, order)?;
    let mut memo = HashMap::new();
    let count = space.total(&mut memo);
    let len = usize::try_from(count)
        .ok()
        .filter(|&len| len <= limit)
        .ok_or(GenerateError::TooMany { count, limit })?;
    let mut out = Vec::with_capacity(len);
    if len > 0 {
        Walk {
            seen: (!space.unambiguous()).then(HashSet::new),
            space: &space,
            memo: &mut memo,
            permutation: Vec::with_capacity(labels.len()),
            out: &mut out,
        }
        .permutations(0, &[START]);
    }
    Ok(out)
}

/// The dense id of "no primitive yet", which fits before anything.
pub(super) const START: usize = usize::MAX;

/// `(mask of expressed label positions, dense id of the last primitive)` → number of
/// ways to express the remaining labels.
pub(super) type Memo = HashMap<(u64, usize), u128>;

/// The primitives that carry any requested label, renumbered densely.
pub(super) struct Space {
    order: LabelOrder,
    /// `candidates[j]`: dense ids of the primitives carrying `labels[j]`, ascending.
    pub(super) candidates: Vec<Vec<usize>>,
    /// dense id → primitive index; dense ids follow primitive order.
    pub(super) primitives: Vec<usize>,
    /// `compatible[x * primitives.len() + y]`: x and y share no label (so x ≠ y).
    compatible: Vec<bool>,
    /// The mask of every label position: a complete sequence.
    pub(super) full: u64,
}

impl Space {
    pub(super) fn new(
        labels: &[String],
        primitive_labels: &[Vec<String>],
        order: LabelOrder,
    ) -> Result<Self, GenerateError> {
        let max = order.max_labels();
        if labels.len() > max {
            return Err(GenerateError::TooManyLabels {
                labels: labels.len(),
                max,
            });
        }
        let primitives: Vec<usize> = (0..primitive_labels.len())
            .filter(|&p| primitive_labels[p].iter().any(|l| labels.contains(l)))
            .collect();
        let candidates = labels
            .iter()
            .map(|label| {
                (0..primitives.len())
                    .filter(|&x| primitive_labels[primitives[x]].contains(label))
                    .collect()
            })
            .collect();
        let compatible = primitives
            .iter()
            .flat_map(|&p| {
                primitives.iter().map(move |&q| {
                    !primitive_labels[p]
                        .iter()
                        .any(|l| primitive_labels[q].contains(l))
                })
            })
            .collect();
        Ok(Self {
            order,
            candidates,
            primitives,
            compatible,
            full: match labels.len() {
                64 => u64::MAX,
                n => (1 << n) - 1,
            },
        })
    }

    /// Whether every primitive stands for one label position only, so that a sequence
    /// determines its label order and no order can repeat another's sequence.
    pub(super) fn unambiguous(&self) -> bool {
        let mut uses = vec![0usize; self.primitives.len()];
        for &x in self.candidates.iter().flatten() {
            uses[x] += 1;
        }
        uses.iter().all(|&n| n == 1)
    }

    pub(super) fn fits(&self, previous: usize, next: usize) -> bool {
        previous == START || self.compatible[previous * self.primitives.len() + next]
    }

    /// The label positions that may come next after those in `mask`.
    pub(super) fn next_positions(&self, mask: u64) -> impl Iterator<Item = usize> + use<> {
        let n = self.candidates.len();
        let range = match self.order {
            // in a fixed order the mask is always a prefix
            LabelOrder::Fixed => {
                let done = mask.count_ones() as usize;
                done..(done + 1).min(n)
            }
            LabelOrder::Any => 0..n,
        };
        range.filter(move |j| mask & (1 << j) == 0)
    }

    pub(super) fn total(&self, memo: &mut Memo) -> u128 {
        if self.candidates.is_empty() {
            0
        } else {
            self.completions(memo, 0, START)
        }
    }

    /// Every step a completable prefix can take, as `(last, next)` dense ids (`last` is
    /// [`START`] for a first primitive): the recordings a search may need.
    pub(super) fn steps(&self, memo: &mut Memo) -> BTreeSet<(usize, usize)> {
        let mut steps = BTreeSet::new();
        let mut seen = HashSet::from([(0, START)]);
        let mut open = vec![(0u64, START)];
        while let Some((mask, last)) = open.pop() {
            for j in self.next_positions(mask) {
                let child = mask | (1 << j);
                for &next in &self.candidates[j] {
                    if self.fits(last, next) && self.completions(memo, child, next) > 0 {
                        steps.insert((last, next));
                        if seen.insert((child, next)) {
                            open.push((child, next));
                        }
                    }
                }
            }
        }
        steps
    }

    /// The number of ways to express the labels outside `mask` after primitive `last`.
    pub(super) fn completions(&self, memo: &mut Memo, mask: u64, last: usize) -> u128 {
        if mask == self.full {
            return 1;
        }
        if let Some(&count) = memo.get(&(mask, last)) {
            return count;
        }
        let mut count = 0u128;
        for j in self.next_positions(mask) {
            for &p in &self.candidates[j] {
                if self.fits(last, p) {
                    count = count.saturating_add(self.completions(memo, mask | (1 << j), p));
                }
            }
        }
        memo.insert((mask, last), count);
        count
    }
}

/// The enumeration: label permutations, pruned by the memoised counts, then for each
/// permutation the primitive choices along it.
struct Walk<'a> {
    space: &'a Space,
    memo: &'a mut Memo,
    permutation: Vec<usize>,
    /// The sequences emitted so far, when an order could repeat another's.
    seen: Option<HashSet<Vec<usize>>>,
    out: &'a mut Vec<Vec<usize>>,
}

impl Walk<'_> {
    /// `reachable`: the primitives that can end a valid choice for the permutation so far.
    fn permutations(&mut self, mask: u64, reachable: &[usize]) {
        if mask == self.space.full {
            self.choices();
            return;
        }
        for j in self.space.next_positions(mask) {
            let next: Vec<usize> = self.space.candidates[j]
                .iter()
                .copied()
                .filter(|&p| reachable.iter().any(|&r| self.space.fits(r, p)))
                .collect();
            let mask = mask | (1 << j);
            // only permutations with at least one complete sequence are entered
            if next
                .iter()
                .any(|&p| self.space.completions(self.memo, mask, p) > 0)
            {
                self.permutation.push(j);
                self.permutations(mask, &next);
                self.permutation.pop();
            }
        }
    }

    /// Every valid choice of primitives along the completed permutation.
    fn choices(&mut self) {
        let space = self.space;
        // alive[t]: candidates at position t from which the rest can be completed
        let mut alive: Vec<Vec<usize>> = vec![Vec::new(); self.permutation.len()];
        for t in (0..self.permutation.len()).rev() {
            alive[t] = space.candidates[self.permutation[t]]
                .iter()
                .copied()
                .filter(|&p| {
                    alive
                        .get(t + 1)
                        .is_none_or(|after| after.iter().any(|&q| space.fits(p, q)))
                })
                .collect();
        }
        let mut chain = Vec::with_capacity(alive.len());
        self.emit(&alive, &mut chain);
    }

    fn emit(&mut self, alive: &[Vec<usize>], chain: &mut Vec<usize>) {
        let Some(position) = alive.get(chain.len()) else {
            let sequence: Vec<usize> = chain.iter().map(|&x| self.space.primitives[x]).collect();
            if self
                .seen
                .as_mut()
                .is_none_or(|seen| seen.insert(sequence.clone()))
            {
                self.out.push(sequence);
            }
            return;
        };
        for &p in position {
            if self.space.fits(chain.last().copied().unwrap_or(START), p) {
                chain.push(p);
                self.emit(alive, chain);
                chain.pop();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strings(words: &[&str]) -> Vec<String> {
        words.iter().map(|w| (*w).to_owned()).collect()
    }

    fn charades() -> (Vec<String>, Vec<Vec<String>>) {
        let labels = strings(&["angry", "sad", "surprised"]);
        let primitives = ["angry", "angry", "sad", "sad", "surprised", "surprised"]
            .iter()
            .map(|l| strings(&[l]))
            .collect();
        (labels, primitives)
    }

    #[test]
    fn charades_any_order_gives_48() {
        let (labels, primitives) = charades();
        let all = generate_sequences(&labels, &primitives, LabelOrder::Any, 1000).unwrap();
        assert_eq!(all.len(), 48);
        assert_eq!(
            count_sequences(&labels, &primitives, LabelOrder::Any),
            Ok(48)
        );
        // permutation (angry, sad, surprised) first, primitives in index order
        assert_eq!(
            &all[..5],
            &[
                vec![0, 2, 4],
                vec![0, 2, 5],
                vec![0, 3, 4],
                vec![0, 3, 5],
                vec![1, 2, 4]
            ]
        );
        // then (angry, surprised, sad)
        assert_eq!(all[8], vec![0, 4, 2]);
        // last: (surprised, sad, angry)
        assert_eq!(all[47], vec![5, 3, 1]);
        let mut distinct = all.clone();
        distinct.sort();
        distinct.dedup();
        assert_eq!(distinct.len(), 48);
        for sequence in &all {
            let mut groups: Vec<usize> = sequence.iter().map(|p| p / 2).collect();
            groups.sort_unstable();
            assert_eq!(groups, vec![0, 1, 2]);
        }
    }

    #[test]
    fn charades_fixed_order_gives_8() {
        let (labels, primitives) = charades();
        let all = generate_sequences(&labels, &primitives, LabelOrder::Fixed, 8).unwrap();
        assert_eq!(all.len(), 8);
        assert_eq!(all[0], vec![0, 2, 4]);
        assert_eq!(all[7], vec![1, 3, 5]);
    }

    #[test]
    fn neighbours_never_share_a_label() {
        // a: {0}; b: {1, 3}; c: {1, 2}. 0-1-1 repeats a primitive, 0-1-2 shares c, 0-3-1
        // shares b; only 0-3-2 remains.
        let labels = strings(&["a", "b", "c"]);
        let primitives = vec![
            strings(&["a"]),
            strings(&["b", "c"]),
            strings(&["c"]),
            strings(&["b"]),
        ];
        assert_eq!(
            generate_sequences(&labels, &primitives, LabelOrder::Fixed, 10),
            Ok(vec![vec![0, 3, 2]])
        );
        // Any order: 1 can only stand next to 0. (b, a, c) and (c, a, b) both give
        // 1-0-1, which is listed once: 12 (order, choice) pairs, 11 sequences.
        let any = generate_sequences(&labels, &primitives, LabelOrder::Any, 12).unwrap();
        let expected = [
            [0, 3, 2], // (a, b, c)
            [0, 2, 3], // (a, c, b)
            [1, 0, 1], // (b, a, c)
            [1, 0, 2],
            [3, 0, 1],
            [3, 0, 2],
            [3, 2, 0], // (b, c, a)
            [1, 0, 3], // (c, a, b), after its 1-0-1
            [2, 0, 1],
            [2, 0, 3],
            [2, 3, 0], // (c, b, a)
        ];
        assert_eq!(any, expected.map(Vec::from));
        assert_eq!(
            count_sequences(&labels, &primitives, LabelOrder::Any),
            Ok(12)
        );
    }

    #[test]
    fn a_primitive_may_recur_apart() {
        let labels = strings(&["a", "b", "c"]);
        let primitives = vec![strings(&["a", "c"]), strings(&["b"])];
        assert_eq!(
            generate_sequences(&labels, &primitives, LabelOrder::Fixed, 10),
            Ok(vec![vec![0, 1, 0]])
        );
    }

    #[test]
    fn a_primitive_never_follows_itself() {
        let labels = strings(&["a", "b"]);
        let primitives = vec![strings(&["a", "b"])];
        assert_eq!(
            generate_sequences(&labels, &primitives, LabelOrder::Any, 10),
            Ok(vec![])
        );
    }

    #[test]
    fn unexpressible_or_no_labels_give_nothing() {
        let (_, primitives) = charades();
        let labels = strings(&["angry", "happy"]);
        assert_eq!(
            generate_sequences(&labels, &primitives, LabelOrder::Any, 10),
            Ok(vec![])
        );
        assert_eq!(
            generate_sequences(&[], &primitives, LabelOrder::Any, 10),
            Ok(vec![])
        );
        assert_eq!(count_sequences(&[], &primitives, LabelOrder::Fixed), Ok(0));
    }

    #[test]
    fn limit_is_checked_before_enumerating() {
        let (labels, primitives) = charades();
        assert_eq!(
            generate_sequences(&labels, &primitives, LabelOrder::Any, 47),
            Err(GenerateError::TooMany {
                count: 48,
                limit: 47
            })
        );
        assert!(generate_sequences(&labels, &primitives, LabelOrder::Any, 48).is_ok());
        assert_eq!(
            generate_sequences(&labels, &primitives, LabelOrder::Fixed, 0),
            Err(GenerateError::TooMany { count: 8, limit: 0 })
        );
    }

    #[test]
    fn huge_counts_saturate_without_enumerating() {
        // 64 labels, 5 primitives each, in a fixed order: 5^64 ≈ 5.4e44 > u128::MAX
        let labels: Vec<String> = (0..64).map(|j| format!("l{j}")).collect();
        let primitives: Vec<Vec<String>> = (0..320).map(|p| vec![labels[p / 5].clone()]).collect();
        assert_eq!(
            count_sequences(&labels, &primitives, LabelOrder::Fixed),
            Ok(u128::MAX)
        );
        assert_eq!(
            generate_sequences(&labels, &primitives, LabelOrder::Fixed, usize::MAX),
            Err(GenerateError::TooMany {
                count: u128::MAX,
                limit: usize::MAX
            })
        );
    }

    #[test]
    fn too_many_labels() {
        let labels: Vec<String> = (0..13).map(|j| format!("l{j}")).collect();
        let primitives: Vec<Vec<String>> = labels.iter().map(|l| vec![l.clone()]).collect();
        assert_eq!(
            count_sequences(&labels, &primitives, LabelOrder::Any),
            Err(GenerateError::TooManyLabels {
                labels: 13,
                max: 12
            })
        );
        assert_eq!(
            count_sequences(&labels, &primitives, LabelOrder::Fixed),
            Ok(1)
        );
        assert_eq!(
            count_sequences(&labels[..12], &primitives, LabelOrder::Any),
            Ok(479_001_600)
        );
    }

    #[test]
    fn dead_ends_are_pruned() {
        // z's only primitive shares a tag with each of the others, so it fits next to
        // none of them: nothing exists, and the 11! orders of the others are not walked.
        let mut labels: Vec<String> = (0..11).map(|j| format!("l{j}")).collect();
        let mut primitives: Vec<Vec<String>> = labels
            .iter()
            .map(|l| vec![l.clone(), format!("tag-{l}")])
            .collect();
        let mut z = strings(&["z"]);
        z.extend(labels.iter().map(|l| format!("tag-{l}")));
        labels.push("z".to_owned());
        primitives.push(z);
        assert_eq!(
            generate_sequences(&labels, &primitives, LabelOrder::Any, usize::MAX),
            Ok(vec![])
        );
    }
}
