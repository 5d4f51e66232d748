//! The k safest sequences of a task, found without enumerating its candidates.
//!
//! A prefix's peak |angle| never decreases when it is extended, and a prefix that falls makes
//! every extension fall at the same sample (see the module's notes on `Predictor`). So a
//! best-first search over prefixes, ordered by (peak, sequence), meets complete sequences in
//! exactly the order of the answer: when a complete one leaves the frontier, nothing left can
//! complete to a lower peak, nor to the same peak earlier in sequence order. Falling
//! prefixes are dropped, and only prefixes that can still be completed under the labelling
//! rule (the memoised counts of [`count_sequences`](super::count_sequences)) are entered.

use super::generate::{LabelOrder, Memo, START, Space};
use super::predict::Predictor;
use super::{GenerateError, Outcome, Params, SegmentTables, TraceSource};
use std::cmp::Ordering;
use std::collections::HashSet;

/// What to search for, and how much work it may take.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchLimits {
    /// How many sequences to return at most.
    pub k: usize,
    /// The most prefixes the search may predict; past it the answer is the best found.
    pub max_prefixes: u64,
}

/// One sequence a search returned.
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// Primitive indices.
    pub sequence: Vec<usize>,
    /// Its prediction (it does not fall).
    pub outcome: Outcome,
}

/// What a search returned.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOutcome {
    /// The non-falling sequences with the lowest peak |angle|, best first; ties in sequence
    /// order (by primitive index, position by position).
    pub results: Vec<Found>,
    /// How many candidates the task has (as [`count_sequences`](super::count_sequences)).
    pub candidates: u128,
    /// How many prefixes were predicted.
    pub explored: u64,
    /// Whether the search finished: the results are then exactly the `k` best, or every
    /// non-falling candidate when fewer. Otherwise `max_prefixes` stopped it, and the results
    /// are the best complete candidates it met, best first.
    pub exhausted: bool,
}

/// The most axes (libraries of one robot) a search watches at once.
pub const MAX_AXES: usize = 2;

/// The `k` non-falling candidates of a task (as [`generate_sequences`](super::generate_sequences)
/// defines them) with the lowest peak |angle|, over one library per watched axis: a candidate
/// falls when it falls on any of them, and its peak is the largest of theirs. `tables` holds
/// each library's segment tables, all for the same parameters; the segments they lack are
/// tabulated into them.
///
/// # Errors
///
/// [`GenerateError::TooManyLabels`] beyond [`LabelOrder::max_labels`].
///
/// # Panics
///
/// Unless 1 to [`MAX_AXES`] libraries are given, each with its tables for one parameter set.
pub fn search_safest<L: TraceSource + ?Sized>(
    libraries: &[&L],
    tables: &mut [&mut SegmentTables],
    labels: &[String],
    primitive_labels: &[Vec<String>],
    order: LabelOrder,
    limits: SearchLimits,
) -> Result<SearchOutcome, GenerateError> {
    let space = Space::new(labels, primitive_labels, order)?;
    let mut memo = Memo::new();
    let candidates = space.total(&mut memo);
    assert!(
        (1..=MAX_AXES).contains(&libraries.len()) && tables.len() == libraries.len(),
        "1 to {MAX_AXES} libraries, each with its tables"
    );
    let params = *tables[0].params();
    assert!(
        tables.iter().all(|t| *t.params() == params),
        "every library's tables are for the same parameters"
    );
    let mut search = Search {
        space: &space,
        memo,
        libraries,
        tables,
        params,
        nodes: Vec::new(),
        frontier: Vec::new(),
        scratch: (Vec::new(), Vec::new()),
    };
    let mut seen = (!space.unambiguous()).then(HashSet::new);
    let mut results = Vec::new();
    let mut explored = 0u64;
    let mut budget_left = true;
    if candidates > 0 {
        budget_left = search.expand(None, &mut explored, limits.max_prefixes);
    }
    while results.len() < limits.k {
        let Some(id) = search.pop() else { break };
        let node = search.nodes[id];
        if node.mask == space.full {
            let sequence = search.sequence(id);
            if seen
                .as_mut()
                .is_none_or(|seen| seen.insert(sequence.clone()))
            {
                results.push(Found {
                    sequence,
                    outcome: Outcome {
                        falls: false,
                        first_fall_index: None,
                        peak_abs_angle: node.peak_abs_angle,
                    },
                });
            }
        } else if budget_left {
            budget_left = search.expand(Some(id), &mut explored, limits.max_prefixes);
        }
    }
    Ok(SearchOutcome {
        results,
        candidates,
        explored,
        exhausted: budget_left,
    })
}

/// Every step some candidate of the task takes, as `(previous, next)` primitive indices
/// (`previous` is `None` for a first primitive): the recordings [`search_safest`] may read.
///
/// # Errors
///
/// [`GenerateError::TooManyLabels`] beyond [`LabelOrder::max_labels`].
pub fn search_steps(
    labels: &[String],
    primitive_labels: &[Vec<String>],
    order: LabelOrder,
) -> Result<Vec<(Option<usize>, usize)>, GenerateError> {
    let space = Space::new(labels, primitive_labels, order)?;
    Ok(space
        .steps(&mut Memo::new())
        .into_iter()
        .map(|(last, next)| {
            let previous = (last != START).then(|| space.primitives[last]);
            (previous, space.primitives[next])
        })
        .collect())
}

/// A predicted prefix.
#[derive(Debug, Clone, Copy)]
struct Node {
    /// The prefix without its last primitive; `None` for a first primitive.
    parent: Option<usize>,
    /// The dense id of the last primitive.
    last: usize,
    /// The label positions expressed.
    mask: u64,
    /// Per watched axis, Algorithm 3's state after the prefix (the unwatched ones unused).
    states: [Predictor; MAX_AXES],
    /// The largest peak |angle| over the watched axes.
    peak_abs_angle: f64,
}

struct Search<'a, 't, L: ?Sized> {
    space: &'a Space,
    memo: Memo,
    /// Per watched axis, the library and its tables.
    libraries: &'a [&'a L],
    tables: &'a mut [&'t mut SegmentTables],
    params: Params,
    nodes: Vec<Node>,
    /// A binary min-heap of node ids by [`Search::cmp`].
    frontier: Vec<usize>,
    /// Two paths' buffers for comparing sequences.
    scratch: (Vec<usize>, Vec<usize>),
}

impl<L: TraceSource + ?Sized> Search<'_, '_, L> {
    /// Predicts every completable, non-falling child of `parent` (the first primitives for
    /// `None`) onto the frontier; `false` once `max_prefixes` stopped it.
    fn expand(&mut self, parent: Option<usize>, explored: &mut u64, max_prefixes: u64) -> bool {
        let (mask, last, states) = parent.map_or((0, START, None), |id| {
            let node = &self.nodes[id];
            (node.mask, node.last, Some(node.states))
        });
        for j in self.space.next_positions(mask) {
            let child_mask = mask | (1 << j);
            for index in 0..self.space.candidates[j].len() {
                let next = self.space.candidates[j][index];
                if !self.space.fits(last, next)
                    || self.space.completions(&mut self.memo, child_mask, next) == 0
                {
                    continue;
                }
                if *explored == max_prefixes {
                    return false;
                }
                *explored += 1;
                let primitive = self.space.primitives[next];
                let mut child = [None; MAX_AXES];
                for (axis, (&library, tables)) in self
                    .libraries
                    .iter()
                    .zip(self.tables.iter_mut())
                    .enumerate()
                {
                    child[axis] = Some(match states {
                        Some(states) => {
                            let mut state = states[axis];
                            let table = tables.get(library, self.space.primitives[last], primitive);
                            state.append_tabulated(table, &self.params);
                            state
                        }
                        None => Predictor::start(library.single(primitive), &self.params, None),
                    });
                }
                let watched = || child.iter().flatten().map(Predictor::outcome);
                if !watched().any(|outcome| outcome.falls) {
                    let peak_abs_angle = watched().map(|o| o.peak_abs_angle).fold(0.0, f64::max);
                    let first = child[0].expect("one axis at least");
                    self.nodes.push(Node {
                        parent,
                        last: next,
                        mask: child_mask,
                        states: child.map(|state| state.unwrap_or(first)),
                        peak_abs_angle,
                    });
                    self.push(self.nodes.len() - 1);
                }
            }
        }
        true
    }

    /// The node's primitive indices, first to last.
    fn sequence(&self, id: usize) -> Vec<usize> {
        let mut path = Vec::new();
        self.path(id, &mut path);
        path.into_iter().map(|x| self.space.primitives[x]).collect()
    }

    /// The node's dense ids, first to last, into `path`.
    fn path(&self, mut id: usize, path: &mut Vec<usize>) {
        path.clear();
        loop {
            let node = &self.nodes[id];
            path.push(node.last);
            match node.parent {
                Some(parent) => id = parent,
                None => break,
            }
        }
        path.reverse();
    }

    /// Frontier order: lower peak first, then sequence order (dense ids follow primitive
    /// order, and a prefix comes before its extensions).
    fn cmp(&mut self, a: usize, b: usize) -> Ordering {
        let peak = |id: usize| self.nodes[id].peak_abs_angle;
        peak(a).total_cmp(&peak(b)).then_with(|| {
            let (mut x, mut y) = std::mem::take(&mut self.scratch);
            self.path(a, &mut x);
            self.path(b, &mut y);
            let order = x.cmp(&y);
            self.scratch = (x, y);
            order
        })
    }

    fn push(&mut self, id: usize) {
        self.frontier.push(id);
        let mut child = self.frontier.len() - 1;
        while child > 0 {
            let parent = (child - 1) / 2;
            if self.cmp(self.frontier[child], self.frontier[parent]) != Ordering::Less {
                break;
            }
            self.frontier.swap(child, parent);
            child = parent;
        }
    }

    fn pop(&mut self) -> Option<usize> {
        let last = self.frontier.len().checked_sub(1)?;
        self.frontier.swap(0, last);
        let top = self.frontier.pop();
        let mut parent = 0;
        loop {
            let (left, right) = (2 * parent + 1, 2 * parent + 2);
            let mut smallest = parent;
            for child in [left, right] {
                if child < self.frontier.len()
                    && self.cmp(self.frontier[child], self.frontier[smallest]) == Ordering::Less
                {
                    smallest = child;
                }
            }
            if smallest == parent {
                break;
            }
            self.frontier.swap(parent, smallest);
            parent = smallest;
        }
        top
    }
}
