//! ProFeaSM over a robot's recordings (Algorithm 1): which recordings a batch needs, Process
//! per recording key and axis, Feasibility per axis, and the axes combined. Pure: the service
//! loads the recordings and shapes the answer.

use crate::algorithms::{
    self, GenerateError, LabelOrder, Params, SearchLimits, SearchOutcome, SegmentTables,
    TraceSource, Trajectories,
};
use crate::domain::{Axis, RecordingKey};
use std::collections::{BTreeSet, HashMap};
use std::sync::Arc;

/// The recordings a sequence needs: single of its first primitive, then per later primitive
/// the interpolation into it and its start_single (Algorithm 4).
pub fn needed_keys(sequence: &[usize]) -> impl Iterator<Item = RecordingKey<usize>> + '_ {
    let first = sequence.first().map(|&p| (None, p));
    let rest = sequence.windows(2).map(|pair| (Some(pair[0]), pair[1]));
    first.into_iter().chain(rest).flat_map(step_keys)
}

/// Every recording the sequences (over `primitives` primitives) need, each once: what
/// [`needed_keys`] gives for each, found by marking first primitives and steps, so that a large
/// batch costs one pass.
///
/// # Panics
///
/// If a sequence names a primitive from `primitives` on.
pub fn keys_needed_by(
    sequences: &[Vec<usize>],
    primitives: usize,
) -> BTreeSet<RecordingKey<usize>> {
    let mut first = vec![false; primitives];
    let mut step = vec![false; primitives * primitives];
    for sequence in sequences {
        if let Some(&p) = sequence.first() {
            first[p] = true;
        }
        for pair in sequence.windows(2) {
            assert!(
                pair[1] < primitives,
                "primitive {} of {primitives}",
                pair[1]
            );
            step[pair[0] * primitives + pair[1]] = true;
        }
    }
    let firsts = (0..primitives).filter(|&p| first[p]).map(|p| (None, p));
    let steps = (0..primitives * primitives)
        .filter(|&i| step[i])
        .map(|i| (Some(i / primitives), i % primitives));
    firsts.chain(steps).flat_map(step_keys).collect()
}

/// The recordings one step of a sequence needs: single of a first primitive, or the
/// interpolation into a later one and its start_single.
fn step_keys(
    (previous, next): (Option<usize>, usize),
) -> impl Iterator<Item = RecordingKey<usize>> {
    let (first, start_single) = match previous {
        None => (RecordingKey::Single { primitive: next }, None),
        Some(from) => (
            RecordingKey::Interpolation { from, to: next },
            Some(RecordingKey::StartSingle { primitive: next }),
        ),
    };
    std::iter::once(first).chain(start_single)
}

/// The recordings a search over the task may need (every step of its candidates).
///
/// # Errors
///
/// [`GenerateError::TooManyLabels`] beyond [`LabelOrder::max_labels`].
pub fn search_keys(
    labels: &[String],
    primitive_labels: &[Vec<String>],
    order: LabelOrder,
) -> Result<BTreeSet<RecordingKey<usize>>, GenerateError> {
    Ok(algorithms::search_steps(labels, primitive_labels, order)?
        .into_iter()
        .flat_map(step_keys)
        .collect())
}

/// One trace per recording key, addressed by primitive index: what Feasibility reads.
/// Shared, so that a cache and the batches it serves hold one copy.
#[derive(Debug, Default, Clone)]
pub struct Traces(pub HashMap<RecordingKey<usize>, Arc<[f64]>>);

impl TraceSource for Traces {
    fn single(&self, primitive: usize) -> &[f64] {
        &self.0[&RecordingKey::Single { primitive }]
    }
    fn start_single(&self, primitive: usize) -> &[f64] {
        &self.0[&RecordingKey::StartSingle { primitive }]
    }
    fn interpolation(&self, from: usize, to: usize) -> &[f64] {
        &self.0[&RecordingKey::Interpolation { from, to }]
    }
}

/// The trace Process chose for every key, per watched axis.
#[derive(Debug, Default, Clone)]
pub struct Processed {
    /// Angle X's, when it is watched.
    pub x: Option<Traces>,
    /// Angle Y's, when it is watched.
    pub y: Option<Traces>,
}

/// Segment tables per watched axis, all for one parameter set (see [`SegmentTables`]).
#[derive(Debug, Clone)]
pub struct AxisTables {
    /// Angle X's, when it is watched.
    pub x: Option<SegmentTables>,
    /// Angle Y's, when it is watched.
    pub y: Option<SegmentTables>,
}

impl AxisTables {
    fn watched(&mut self) -> Vec<&mut SegmentTables> {
        [self.x.as_mut(), self.y.as_mut()]
            .into_iter()
            .flatten()
            .collect()
    }

    fn params(&self) -> Params {
        *[&self.x, &self.y]
            .into_iter()
            .flatten()
            .next()
            .expect("at least one axis is watched")
            .params()
    }

    /// Keeps the tables `other` (a copy of these, used elsewhere) added.
    fn absorb(&mut self, other: AxisTables) {
        for (mine, theirs) in [(&mut self.x, other.x), (&mut self.y, other.y)] {
            if let (Some(mine), Some(theirs)) = (mine.as_mut(), theirs) {
                mine.absorb(theirs);
            }
        }
    }
}

impl Processed {
    /// The length of the sequence's stitched trajectory on the longer processed axis: what
    /// predicting it costs, per axis. Every key it needs must have been processed.
    pub fn stitched_length(&self, sequence: &[usize]) -> u64 {
        let length = |key: &RecordingKey<usize>| {
            [&self.x, &self.y]
                .into_iter()
                .flatten()
                .map(|traces| traces.0[key].len())
                .max()
                .unwrap_or(0)
        };
        needed_keys(sequence)
            .enumerate()
            .map(|(i, key)| {
                // Stitch keeps single_{P1} whole and appends the deltas of the rest.
                if i == 0 {
                    length(&key)
                } else {
                    length(&key).saturating_sub(1)
                }
            })
            .sum::<usize>() as u64
    }

    /// No table yet, for the processed axes and `params`.
    pub fn tables(&self, params: Params) -> AxisTables {
        AxisTables {
            x: self.x.as_ref().map(|_| SegmentTables::new(params)),
            y: self.y.as_ref().map(|_| SegmentTables::new(params)),
        }
    }

    /// Where each part of the sequence's stitched trajectory starts, as a sample index and a
    /// label: single P1 at 0, then per later primitive its interpolation and its
    /// start_single part (what Fig. 2 marks). Read from angle Y's traces when it is watched.
    pub fn part_starts(
        &self,
        sequence: &[usize],
        name: impl Fn(usize) -> String,
    ) -> Vec<(usize, String)> {
        self.part_starts_on(Axis::Y, sequence, name)
    }

    /// [`Self::part_starts`] on `axis`'s traces (the other's when it is not processed):
    /// Process chooses per axis, so the two axes' chosen iterations may differ in length.
    fn part_starts_on(
        &self,
        axis: Axis,
        sequence: &[usize],
        name: impl Fn(usize) -> String,
    ) -> Vec<(usize, String)> {
        let (x, y) = (self.x.as_ref(), self.y.as_ref());
        let traces =
            if axis == Axis::X { x.or(y) } else { y.or(x) }.expect("an axis was processed");
        let mut starts = vec![(0, name(sequence[0]))];
        let mut next = traces.single(sequence[0]).len();
        for pair in sequence.windows(2) {
            starts.push((next, format!("{}-{}", name(pair[0]), name(pair[1]))));
            next += traces
                .interpolation(pair[0], pair[1])
                .len()
                .saturating_sub(1);
            starts.push((next, name(pair[1])));
            next += traces.start_single(pair[1]).len().saturating_sub(1);
        }
        starts
    }

    /// The part of the sequence's stitched trajectory on `axis` that holds sample `index`
    /// (see [`Self::part_starts`]): its position among the parts and its label.
    pub fn part_at(
        &self,
        sequence: &[usize],
        (index, axis): (usize, Axis),
        name: impl Fn(usize) -> String,
    ) -> (usize, String) {
        let mut parts = self.part_starts_on(axis, sequence, name);
        let at = parts
            .iter()
            .rposition(|&(start, _)| start <= index)
            .expect("the first part starts at 0");
        (at, parts.swap_remove(at).1)
    }

    /// ProFeaSM for a batch over the processed axes, on up to `threads` threads (each with a
    /// share of the first primitives, so that shared prefixes stay shared): every key the
    /// sequences need must have been processed. Results are the same for any `threads`.
    pub fn predict(
        &self,
        sequences: &[Vec<usize>],
        params: &Params,
        with_trajectories: bool,
        threads: usize,
    ) -> Vec<SequencePrediction> {
        let mut tables = (!with_trajectories).then(|| self.tables(*params));
        self.predict_in_parts(sequences, params, tables.as_mut(), threads)
    }

    /// [`Self::predict`] without trajectories through `tables` (from [`Self::tables`], for
    /// their parameters, perhaps kept from earlier batches), which keep what this batch
    /// tabulates.
    pub fn predict_outcomes(
        &self,
        sequences: &[Vec<usize>],
        tables: &mut AxisTables,
        threads: usize,
    ) -> Vec<SequencePrediction> {
        let params = tables.params();
        self.predict_in_parts(sequences, &params, Some(tables), threads)
    }

    /// Outcomes through `tables` when given, otherwise trajectories too.
    fn predict_in_parts(
        &self,
        sequences: &[Vec<usize>],
        params: &Params,
        mut tables: Option<&mut AxisTables>,
        threads: usize,
    ) -> Vec<SequencePrediction> {
        let parts = split_by_first_primitive(sequences, threads);
        if parts.len() <= 1 {
            return self.predict_on_this_thread(sequences, params, tables);
        }
        let predicted: Vec<(Vec<SequencePrediction>, Option<AxisTables>)> =
            std::thread::scope(|scope| {
                let handles: Vec<_> = parts
                    .iter()
                    .map(|part| {
                        let part: Vec<Vec<usize>> =
                            part.iter().map(|&i| sequences[i].clone()).collect();
                        let mut part_tables = tables.as_deref().cloned();
                        scope.spawn(move || {
                            let predicted =
                                self.predict_on_this_thread(&part, params, part_tables.as_mut());
                            (predicted, part_tables)
                        })
                    })
                    .collect();
                handles
                    .into_iter()
                    .map(|handle| handle.join().expect("a part of the batch panicked"))
                    .collect()
            });
        let mut results: Vec<Option<SequencePrediction>> = vec![None; sequences.len()];
        for (part, (predictions, part_tables)) in parts.iter().zip(predicted) {
            if let (Some(tables), Some(part_tables)) = (tables.as_deref_mut(), part_tables) {
                tables.absorb(part_tables);
            }
            for (&i, prediction) in part.iter().zip(predictions) {
                results[i] = Some(prediction);
            }
        }
        results
            .into_iter()
            .map(|r| r.expect("every sequence is in one part"))
            .collect()
    }

    fn predict_on_this_thread(
        &self,
        sequences: &[Vec<usize>],
        params: &Params,
        tables: Option<&mut AxisTables>,
    ) -> Vec<SequencePrediction> {
        let (x, y) = match tables {
            Some(tables) => {
                let run = |traces: &Traces, tables: &mut Option<SegmentTables>| {
                    let tables = tables.as_mut().expect("tables for every processed axis");
                    algorithms::predict_outcomes(traces, sequences, tables)
                        .into_iter()
                        .map(|outcome| (outcome, None))
                        .collect()
                };
                (
                    self.x.as_ref().map(|traces| run(traces, &mut tables.x)),
                    self.y.as_ref().map(|traces| run(traces, &mut tables.y)),
                )
            }
            None => {
                let run =
                    |traces: &Traces| algorithms::predict_batch(traces, sequences, params, true);
                (self.x.as_ref().map(run), self.y.as_ref().map(run))
            }
        };
        merge_axes(sequences.len(), x, y)
    }

    /// The safest candidates of a task over the processed axes (see
    /// [`algorithms::search_safest`]) through `tables` (from [`Self::tables`]): every key of
    /// [`search_keys`] must have been processed.
    ///
    /// # Errors
    ///
    /// [`GenerateError::TooManyLabels`] beyond [`LabelOrder::max_labels`].
    pub fn search(
        &self,
        labels: &[String],
        primitive_labels: &[Vec<String>],
        order: LabelOrder,
        tables: &mut AxisTables,
        limits: SearchLimits,
    ) -> Result<SearchOutcome, GenerateError> {
        let libraries: Vec<&Traces> = [&self.x, &self.y].into_iter().flatten().collect();
        algorithms::search_safest(
            &libraries,
            &mut tables.watched(),
            labels,
            primitive_labels,
            order,
            limits,
        )
    }
}

/// The batch's indices in at most `parts` parts, each whole first primitives (their prefixes
/// are shared), balanced by sequence count: the largest groups first, each to the lightest part.
fn split_by_first_primitive(sequences: &[Vec<usize>], parts: usize) -> Vec<Vec<usize>> {
    let mut groups: HashMap<usize, Vec<usize>> = HashMap::new();
    for (i, sequence) in sequences.iter().enumerate() {
        groups.entry(sequence[0]).or_default().push(i);
    }
    let mut groups: Vec<Vec<usize>> = groups.into_values().collect();
    groups.sort_unstable_by_key(|group| (std::cmp::Reverse(group.len()), group[0]));
    let mut split: Vec<Vec<usize>> = vec![Vec::new(); parts.clamp(1, groups.len().max(1))];
    for group in groups {
        let lightest = split
            .iter_mut()
            .min_by_key(|part| part.len())
            .expect("at least one part");
        lightest.extend(group);
    }
    split.retain(|part| !part.is_empty());
    split
}

/// The prediction of one sequence, both axes merged.
#[derive(Debug, Clone, PartialEq)]
pub struct SequencePrediction {
    /// The first predicted sample past the threshold on any watched axis, and that axis.
    pub first_fall: Option<(usize, Axis)>,
    /// Largest |angle| of the predicted trajectories of the watched axes (infinite when
    /// exp(stepMultiplier) overflowed: such a sequence falls).
    pub peak_abs_angle: f64,
    /// The watched axis' trajectories; with both axes, angle Y's.
    pub trajectories: Option<Trajectories>,
    /// With both axes, angle X's trajectories.
    pub trajectories_x: Option<Trajectories>,
}

/// One prediction per sequence from the per-axis results: the first fall on any axis, the
/// larger peak, and the trajectories (angle Y's first).
fn merge_axes(
    count: usize,
    x: Option<Vec<(algorithms::Outcome, Option<Trajectories>)>>,
    y: Option<Vec<(algorithms::Outcome, Option<Trajectories>)>>,
) -> Vec<SequencePrediction> {
    let both = x.is_some() && y.is_some();
    let mut x = x.map(Vec::into_iter);
    let mut y = y.map(Vec::into_iter);
    let next = |axis: &mut Option<std::vec::IntoIter<_>>| {
        axis.as_mut()
            .map(|it| it.next().expect("one result per sequence"))
    };
    (0..count)
        .map(|_| {
            let (x, y) = (next(&mut x), next(&mut y));
            let watched = [(Axis::X, x.as_ref()), (Axis::Y, y.as_ref())];
            let first_fall = watched
                .iter()
                .filter_map(|&(axis, result)| Some((result?.0.first_fall_index?, axis)))
                .min_by_key(|&(index, _)| index);
            let peak_abs_angle = watched
                .iter()
                .filter_map(|&(_, result)| result.map(|(outcome, _)| outcome.peak_abs_angle))
                .fold(0.0, f64::max);
            let (trajectories, trajectories_x) = match (x, y) {
                (x, Some(y)) => (y.1, if both { x.and_then(|x| x.1) } else { None }),
                (Some(x), None) => (x.1, None),
                (None, None) => unreachable!("at least one axis is watched"),
            };
            SequencePrediction {
                first_fall,
                peak_abs_angle,
                trajectories,
                trajectories_x,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One iteration per key, both axes: what Process leaves.
    #[derive(Default)]
    struct Keys(Vec<(RecordingKey<usize>, Vec<f64>, Vec<f64>)>);

    impl Keys {
        fn push(&mut self, key: RecordingKey<usize>, angle_x: Vec<f64>, angle_y: Vec<f64>) {
            self.0.push((key, angle_x, angle_y));
        }

        fn processed(&self, axis: Axis) -> Processed {
            let traces = |y: bool| {
                let trace = |(key, x, y_): &(RecordingKey<usize>, Vec<f64>, Vec<f64>)| {
                    (
                        *key,
                        Arc::from(if y { y_.as_slice() } else { x.as_slice() }),
                    )
                };
                Traces(self.0.iter().map(trace).collect())
            };
            Processed {
                x: axis.watches()[0].then(|| traces(false)),
                y: axis.watches()[1].then(|| traces(true)),
            }
        }
    }

    fn predict(
        iterations: &Keys,
        sequences: &[Vec<usize>],
        params: &Params,
        axis: Axis,
        with_trajectories: bool,
        threads: usize,
    ) -> Vec<SequencePrediction> {
        iterations
            .processed(axis)
            .predict(sequences, params, with_trajectories, threads)
    }

    fn iterations() -> Keys {
        let mut iterations = Keys::default();
        iterations.push(
            RecordingKey::Single { primitive: 0 },
            vec![0.0, 0.0],
            vec![0.0, 0.0],
        );
        // X swings hard and falls; Y barely moves.
        iterations.push(
            RecordingKey::Interpolation { from: 0, to: 1 },
            vec![0.0, 0.5, 1.5],
            vec![0.0, 0.01, 0.02],
        );
        iterations.push(
            RecordingKey::StartSingle { primitive: 1 },
            vec![0.0, 0.1],
            vec![0.0, 0.01],
        );
        iterations
    }

    #[test]
    fn a_batch_needs_each_key_of_its_sequences_once() {
        let sequences = [vec![2, 0, 1], vec![2, 0], vec![1], vec![0, 2, 0]];
        let expected: BTreeSet<_> = sequences.iter().flat_map(|s| needed_keys(s)).collect();
        assert_eq!(keys_needed_by(&sequences, 3), expected);
    }

    #[test]
    fn needed_keys_follow_stitch() {
        let keys: Vec<_> = needed_keys(&[2, 0, 1]).collect();
        assert_eq!(
            keys,
            [
                RecordingKey::Single { primitive: 2 },
                RecordingKey::Interpolation { from: 2, to: 0 },
                RecordingKey::StartSingle { primitive: 0 },
                RecordingKey::Interpolation { from: 0, to: 1 },
                RecordingKey::StartSingle { primitive: 1 },
            ]
        );
    }

    #[test]
    fn both_axes_fall_when_either_falls_and_keep_y_trajectories_first() {
        let params = Params::default();
        let sequences = [vec![0, 1]];
        let y = predict(&iterations(), &sequences, &params, Axis::Y, true, 1);
        let x = predict(&iterations(), &sequences, &params, Axis::X, true, 1);
        let both = predict(&iterations(), &sequences, &params, Axis::Both, true, 1);
        assert_eq!(y[0].first_fall, None);
        assert_eq!(x[0].first_fall.map(|(_, axis)| axis), Some(Axis::X));
        assert_eq!(both[0].first_fall, x[0].first_fall);
        assert_eq!(
            both[0].peak_abs_angle,
            x[0].peak_abs_angle.max(y[0].peak_abs_angle)
        );
        assert_eq!(both[0].trajectories, y[0].trajectories);
        assert_eq!(both[0].trajectories_x, x[0].trajectories);
        assert_eq!(y[0].trajectories_x, None);
    }

    /// [`iterations`] with the keys of 1 → 0 too, and sequences over both.
    fn both_ways() -> (Keys, [Vec<usize>; 6]) {
        let mut iterations = iterations();
        for (key, x) in [
            (RecordingKey::Single { primitive: 1 }, vec![0.1, 0.2]),
            (
                RecordingKey::Interpolation { from: 1, to: 0 },
                vec![0.0, -0.3, 0.2],
            ),
            (RecordingKey::StartSingle { primitive: 0 }, vec![0.0, 0.05]),
        ] {
            iterations.push(key, x.clone(), x);
        }
        let sequences = [
            vec![0, 1],
            vec![1, 0, 1],
            vec![1],
            vec![0],
            vec![1, 0],
            vec![0, 1, 0],
        ];
        (iterations, sequences)
    }

    #[test]
    fn outcomes_through_tables_on_two_threads_keep_every_segment() {
        let (iterations, sequences) = both_ways();
        let processed = iterations.processed(Axis::Both);
        let params = Params::default();
        let mut tables = processed.tables(params);
        let outcomes = processed.predict_outcomes(&sequences, &mut tables, 2);
        assert_eq!(outcomes, processed.predict(&sequences, &params, false, 1));
        for axis in [&tables.x, &tables.y] {
            let mut kept: Vec<_> = axis.as_ref().unwrap().added().keys().copied().collect();
            kept.sort_unstable();
            assert_eq!(kept, [(0, 1), (1, 0)]);
        }
    }

    #[test]
    fn any_number_of_threads_predicts_the_same() {
        let (iterations, sequences) = both_ways();
        let one = predict(
            &iterations,
            &sequences,
            &Params::default(),
            Axis::Both,
            true,
            1,
        );
        for threads in [2, 3, 8] {
            let many = predict(
                &iterations,
                &sequences,
                &Params::default(),
                Axis::Both,
                true,
                threads,
            );
            assert_eq!(many, one, "{threads} threads");
        }
        let parts = split_by_first_primitive(&sequences, 2);
        assert_eq!(parts, [vec![0, 3, 5], vec![1, 2, 4]]);
    }

    #[test]
    fn the_stitched_length_counts_what_stitch_appends() {
        let processed = iterations().processed(Axis::Both);
        // single 2 + (interpolation 3 − 1) + (start_single 2 − 1)
        assert_eq!(processed.stitched_length(&[0, 1]), 5);
        assert_eq!(processed.stitched_length(&[0]), 2);
    }

    #[test]
    fn parts_start_where_stitch_appends_them() {
        let starts = iterations()
            .processed(Axis::Y)
            .part_starts(&[0, 1], |p| ["A", "B"][p].to_string());
        // single 2 samples; the interpolation adds 2, start_single 1
        assert_eq!(
            starts,
            [
                (0, "A".to_string()),
                (2, "A-B".to_string()),
                (4, "B".to_string())
            ]
        );
    }
}
