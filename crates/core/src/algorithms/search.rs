//! The k safest sequences of a task, found without enumerating its candidates.
//!
//! A search predicts each prefix on several *lanes*, each a library with its segment tables.
//! The first lanes are *primary* (the watched axes): a prefix that falls on any of them is
//! dropped. The others are *members* of an ensemble (say, the other recorded iterations of
//! each axis): they may fall and go on being predicted, and only the caller's cost reads them.
//!
//! The frontier is ordered by the key (cost, peak, sequence), where peak is the largest peak
//! |angle| over the primary lanes and cost is the caller's function of every lane's outcome.
//! A prefix's peak never decreases when it is extended, and a prefix that falls makes every
//! extension fall at the same sample (see the module's notes on `Predictor`): so on every lane
//! an extension's outcome is the prefix's or worse, and a cost that is monotone in them (the
//! contract of [`Ranking::cost`]) never decreases either. The pair of cost and peak is then
//! monotone too: an extension's cost is higher, or equal with a peak at least as high. And a
//! prefix comes before its extensions in sequence order, so every extension's key is above
//! its prefix's. A best-first search over prefixes therefore meets complete sequences in
//! exactly the order of the answer: when a complete one leaves the frontier, nothing left
//! can complete to a lower key. Only prefixes that can still be completed under the
//! labelling rule (the memoised counts of [`count_sequences`](super::count_sequences)) are
//! entered.
//!
//! [`search_safest`] is the plain case: every lane primary and a constant cost, so the key
//! is (peak, sequence).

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

/// How a [`search_lanes`] ranks its candidates.
#[derive(Debug, Clone, Copy)]
pub struct Ranking<F> {
    /// How many of the lanes, the first ones, are primary: a candidate that falls on any of
    /// them is never returned. From 1 to every lane.
    pub primary: usize,
    /// The cost a candidate is ranked by first (lower is better; then the peak over the
    /// primary lanes, then sequence order), from every lane's outcome, in lane order.
    ///
    /// It must be monotone: never lower when a lane's `peak_abs_angle` grows or when a lane
    /// starts to fall, the other outcomes staying as they are. That is all that extending a
    /// prefix can do to its outcomes, and the search is exact because of it; with a cost that
    /// is not monotone, the results are still candidates that stand on the primary lanes, but
    /// not necessarily the best ones. A peak may be infinite (see
    /// [`Outcome::peak_abs_angle`]); the cost should not be NaN (it is ordered by
    /// [`f64::total_cmp`]).
    pub cost: F,
}

/// One sequence a search returned.
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// Primitive indices.
    pub sequence: Vec<usize>,
    /// Its prediction over the primary lanes: it does not fall, and its peak is the largest
    /// of theirs.
    pub outcome: Outcome,
    /// Its [`Ranking::cost`] (0 from [`search_safest`]).
    pub cost: f64,
    /// Its prediction on every lane, in lane order (a member lane's may fall).
    pub lanes: Vec<Outcome>,
}

/// What a search returned.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOutcome {
    /// The candidates that stand on every primary lane with the lowest (cost, peak |angle|),
    /// best first; ties in sequence order (by primitive index, position by position).
    pub results: Vec<Found>,
    /// How many candidates the task has (as [`count_sequences`](super::count_sequences)).
    pub candidates: u128,
    /// How many prefixes were predicted.
    pub explored: u64,
    /// Whether the search finished: the results are then exactly the `k` best, or every
    /// candidate that stands when fewer. Otherwise `max_prefixes` stopped it, and the results
    /// are the best complete candidates it met, best first.
    pub exhausted: bool,
}

/// The `k` non-falling candidates of a task (as [`generate_sequences`](super::generate_sequences)
/// defines them) with the lowest peak |angle|, over one library per watched axis: a candidate
/// falls when it falls on any of them, and its peak is the largest of theirs. `tables` holds
/// each library's segment tables, all for the same parameters; the segments they lack are
/// tabulated into them.
///
/// This is [`search_lanes`] with every library a primary lane and a constant cost: each
/// result's `cost` is 0 and its `lanes` are its outcomes per axis.
///
/// # Errors
///
/// [`GenerateError::TooManyLabels`] beyond [`LabelOrder::max_labels`].
///
/// # Panics
///
/// Unless at least one library is given, each with its tables for one parameter set.
pub fn search_safest<L: TraceSource + ?Sized>(
    libraries: &[&L],
    tables: &mut [&mut SegmentTables],
    labels: &[String],
    primitive_labels: &[Vec<String>],
    order: LabelOrder,
    limits: SearchLimits,
) -> Result<SearchOutcome, GenerateError> {
    let ranking = Ranking {
        primary: libraries.len(),
        cost: |_: &[Outcome]| 0.0,
    };
    search_lanes(
        libraries,
        tables,
        ranking,
        labels,
        primitive_labels,
        order,
        limits,
    )
}

/// The `k` candidates of a task (as [`generate_sequences`](super::generate_sequences) defines
/// them) that stand on every primary lane, with the lowest `ranking.cost`, then the lowest
/// peak |angle| over the primary lanes, then first in sequence order.
///
/// Lane `i` is `libraries[i]` with its segment tables `tables[i]`, all for the same
/// parameters; the segments they lack are tabulated into them. Each prefix is predicted on
/// every lane (a member lane after a primary one has fallen is not, as the prefix is dropped).
///
/// # Errors
///
/// [`GenerateError::TooManyLabels`] beyond [`LabelOrder::max_labels`].
///
/// # Panics
///
/// Unless at least one library is given, each with its tables for one parameter set, and
/// `ranking.primary` is from 1 to the number of libraries.
pub fn search_lanes<L, F>(
    libraries: &[&L],
    tables: &mut [&mut SegmentTables],
    ranking: Ranking<F>,
    labels: &[String],
    primitive_labels: &[Vec<String>],
    order: LabelOrder,
    limits: SearchLimits,
) -> Result<SearchOutcome, GenerateError>
where
    L: TraceSource + ?Sized,
    F: Fn(&[Outcome]) -> f64,
{
    let space = Space::new(labels, primitive_labels, order)?;
    let mut memo = Memo::new();
    let candidates = space.total(&mut memo);
    assert!(
        !libraries.is_empty() && tables.len() == libraries.len(),
        "one lane at least, each library with its tables"
    );
    assert!(
        (1..=libraries.len()).contains(&ranking.primary),
        "1 to {} primary lanes, not {}",
        libraries.len(),
        ranking.primary
    );
    let params = *tables[0].params();
    assert!(
        tables.iter().all(|t| *t.params() == params),
        "every lane's tables are for the same parameters"
    );
    let mut search = Search {
        space: &space,
        memo,
        libraries,
        tables,
        params,
        primary: ranking.primary,
        cost: ranking.cost,
        nodes: Vec::new(),
        states: Vec::new(),
        outcomes: Vec::with_capacity(libraries.len()),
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
                    cost: node.cost,
                    lanes: search.states(id).iter().map(Predictor::outcome).collect(),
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

/// A predicted prefix, standing on every primary lane.
#[derive(Debug, Clone, Copy)]
struct Node {
    /// The prefix without its last primitive; `None` for a first primitive.
    parent: Option<usize>,
    /// The dense id of the last primitive.
    last: usize,
    /// The label positions expressed.
    mask: u64,
    /// [`Ranking::cost`] of the lanes' outcomes.
    cost: f64,
    /// The largest peak |angle| over the primary lanes.
    peak_abs_angle: f64,
}

struct Search<'a, 't, L: ?Sized, F> {
    space: &'a Space,
    memo: Memo,
    /// Per lane, the library and its tables.
    libraries: &'a [&'a L],
    tables: &'a mut [&'t mut SegmentTables],
    params: Params,
    /// How many lanes, the first ones, are primary.
    primary: usize,
    cost: F,
    nodes: Vec<Node>,
    /// Per node, Algorithm 3's state after its prefix on every lane: node `id`'s are
    /// `states[id * lanes..(id + 1) * lanes]`, one arena rather than an allocation a node.
    states: Vec<Predictor>,
    /// A child's outcomes per lane, for the cost.
    outcomes: Vec<Outcome>,
    /// A binary min-heap of node ids by [`Search::cmp`].
    frontier: Vec<usize>,
    /// Two paths' buffers for comparing sequences.
    scratch: (Vec<usize>, Vec<usize>),
}

impl<L: TraceSource + ?Sized, F: Fn(&[Outcome]) -> f64> Search<'_, '_, L, F> {
    /// Predicts every completable child of `parent` (the first primitives for `None`) that
    /// stands on the primary lanes onto the frontier; `false` once `max_prefixes` stopped it.
    fn expand(&mut self, parent: Option<usize>, explored: &mut u64, max_prefixes: u64) -> bool {
        let lanes = self.libraries.len();
        let (mask, last) = parent.map_or((0, START), |id| {
            let node = &self.nodes[id];
            (node.mask, node.last)
        });
        for j in self.space.next_positions(mask) {
            let child_mask = mask | (1 << j);
            'child: for index in 0..self.space.candidates[j].len() {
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
                let offset = self.states.len();
                for (lane, (&library, tables)) in self
                    .libraries
                    .iter()
                    .zip(self.tables.iter_mut())
                    .enumerate()
                {
                    let state = match parent {
                        Some(id) => {
                            let mut state = self.states[id * lanes + lane];
                            let table = tables.get(library, self.space.primitives[last], primitive);
                            state.append_tabulated(table, &self.params);
                            state
                        }
                        None => Predictor::start(library.single(primitive), &self.params, None),
                    };
                    if lane < self.primary && state.outcome().falls {
                        self.states.truncate(offset);
                        continue 'child;
                    }
                    self.states.push(state);
                }
                self.outcomes.clear();
                self.outcomes
                    .extend(self.states[offset..].iter().map(Predictor::outcome));
                let peak_abs_angle = self.outcomes[..self.primary]
                    .iter()
                    .map(|o| o.peak_abs_angle)
                    .fold(0.0, f64::max);
                self.nodes.push(Node {
                    parent,
                    last: next,
                    mask: child_mask,
                    cost: (self.cost)(&self.outcomes),
                    peak_abs_angle,
                });
                self.push(self.nodes.len() - 1);
            }
        }
        true
    }

    /// The node's states, one per lane.
    fn states(&self, id: usize) -> &[Predictor] {
        let lanes = self.libraries.len();
        &self.states[id * lanes..(id + 1) * lanes]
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

    /// Frontier order: lower cost first, then lower peak, then sequence order (dense ids
    /// follow primitive order, and a prefix comes before its extensions).
    fn cmp(&mut self, a: usize, b: usize) -> Ordering {
        let (x, y) = (&self.nodes[a], &self.nodes[b]);
        let by_key = x
            .cost
            .total_cmp(&y.cost)
            .then_with(|| x.peak_abs_angle.total_cmp(&y.peak_abs_angle));
        by_key.then_with(|| {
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
