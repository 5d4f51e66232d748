//! Property tests against literal transcriptions of the paper's pseudocode.

use super::*;
use proptest::prelude::*;
use proptest::sample::Index;

/// A recorded library: `single[p]`, `start[p]`, `interp[from][to]`.
#[derive(Debug, Clone)]
struct TestLibrary {
    single: Vec<Vec<f64>>,
    start: Vec<Vec<f64>>,
    interp: Vec<Vec<Vec<f64>>>,
}

impl TraceSource for TestLibrary {
    fn single(&self, primitive: usize) -> &[f64] {
        &self.single[primitive]
    }
    fn start_single(&self, primitive: usize) -> &[f64] {
        &self.start[primitive]
    }
    fn interpolation(&self, from: usize, to: usize) -> &[f64] {
        &self.interp[from][to]
    }
}

impl TestLibrary {
    fn segments(&self, sequence: &[usize]) -> Vec<Segment<'_>> {
        sequence
            .windows(2)
            .map(|w| Segment {
                interpolation: &self.interp[w[0]][w[1]],
                start_single: &self.start[w[1]],
            })
            .collect()
    }
}

// ---- Algorithms 2–5 as the paper writes them: the transcription the integration tests use too ----

use profeasm_test_support::reference;

fn reference_params(p: &Params) -> reference::ReferenceParams {
    reference::ReferenceParams {
        inertial_multiplier: p.inertial_multiplier,
        fallen_threshold: p.fallen_threshold,
        acc_threshold: p.acc_threshold,
        step_multiplier_dec: p.step_multiplier_dec,
    }
}

/// The paper's 1-based per-primitive inputs of Stitch (slots 0 and 1 unused).
fn reference_inputs(s: &[usize], lib: &TestLibrary) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let mut interpolation = vec![Vec::new(), Vec::new()];
    let mut start_single = vec![Vec::new(), Vec::new()];
    for w in s.windows(2) {
        interpolation.push(lib.interp[w[0]][w[1]].clone());
        start_single.push(lib.start[w[1]].clone());
    }
    (interpolation, start_single)
}

fn reference_stitch(s: &[usize], lib: &TestLibrary) -> Vec<f64> {
    let (interpolation, start_single) = reference_inputs(s, lib);
    reference::stitch(&lib.single[s[0]], &interpolation, &start_single)
}

fn reference_feasibility(
    s: &[usize],
    lib: &TestLibrary,
    params: &Params,
) -> (Outcome, Trajectories) {
    let single = &lib.single[s[0]];
    let expected =
        reference::feasibility(single, &reference_stitch(s, lib), &reference_params(params));
    let peak = expected
        .predict_traj
        .iter()
        .fold(0.0, |m: f64, x| m.max(x.abs()));
    let outcome = Outcome {
        falls: expected.has_fallen,
        first_fall_index: expected.first_fall_index,
        peak_abs_angle: peak,
    };
    (
        outcome,
        Trajectories {
            predicted: expected.predict_traj,
            stitched: expected.data,
        },
    )
}

// ---- comparison to 1e-9 (relative for large values; equal infinities match) ----

fn close(x: f64, y: f64) -> bool {
    x == y || (x - y).abs() <= 1e-9 * x.abs().max(y.abs()).max(1.0)
}

fn assert_same_outcome(actual: &Outcome, expected: &Outcome) {
    assert_eq!(actual.falls, expected.falls, "{actual:?} vs {expected:?}");
    assert_eq!(
        actual.first_fall_index, expected.first_fall_index,
        "{actual:?} vs {expected:?}"
    );
    assert!(
        close(actual.peak_abs_angle, expected.peak_abs_angle),
        "{actual:?} vs {expected:?}"
    );
}

fn assert_same_trace(actual: &[f64], expected: &[f64]) {
    assert_eq!(actual.len(), expected.len());
    for (i, (&x, &y)) in actual.iter().zip(expected).enumerate() {
        assert!(close(x, y), "sample {i}: {x} vs {y}");
    }
}

fn assert_same_trajectories(actual: &Trajectories, expected: &Trajectories) {
    assert_same_trace(&actual.predicted, &expected.predicted);
    assert_same_trace(&actual.stitched, &expected.stitched);
}

// ---- strategies ----

/// A body-angle trace: a random walk whose step size is drawn per trace, from almost
/// still (predictions stay low) to jerky (stepMultiplier grows, predictions fall).
fn trace(min_len: usize, max_len: usize) -> impl Strategy<Value = Vec<f64>> {
    (
        -0.3f64..0.3,
        prop_oneof![Just(0.002), Just(0.01), Just(0.05), Just(0.2)],
        prop::collection::vec(-1.0f64..1.0, min_len.saturating_sub(1)..max_len),
    )
        .prop_map(move |(start, scale, steps)| {
            let mut angle = start;
            let mut out = Vec::with_capacity(steps.len() + 1);
            if min_len > 0 || !steps.is_empty() {
                out.push(angle);
            }
            for step in steps {
                angle += step * scale;
                out.push(angle);
            }
            out
        })
}

fn library() -> impl Strategy<Value = TestLibrary> {
    library_of(8)
}

/// A library of 1 to 4 primitives whose traces hold fewer than `max_len` samples.
fn library_of(max_len: usize) -> impl Strategy<Value = TestLibrary> {
    (1usize..=4).prop_flat_map(move |n| library_with(n, max_len))
}

/// A library of `n` primitives whose traces hold fewer than `max_len` samples.
fn library_with(n: usize, max_len: usize) -> impl Strategy<Value = TestLibrary> {
    (
        prop::collection::vec(trace(1, max_len), n),
        prop::collection::vec(trace(0, max_len), n),
        prop::collection::vec(prop::collection::vec(trace(0, max_len), n), n),
    )
        .prop_map(|(single, start, interp)| TestLibrary {
            single,
            start,
            interp,
        })
}

fn params() -> impl Strategy<Value = Params> {
    (0.0f64..120.0, 0.2f64..1.5, 0.0f64..0.02, 0.0f64..0.01).prop_map(|(im, ft, at, dec)| Params {
        inertial_multiplier: im,
        fallen_threshold: ft,
        acc_threshold: at,
        step_multiplier_dec: dec,
    })
}

/// A sequence over `n` primitives, 1 to 6 long, with no primitive repeated back to back.
fn sequence(n: usize) -> impl Strategy<Value = Vec<usize>> {
    prop::collection::vec(0..n, 1..7).prop_map(|mut s| {
        s.dedup();
        s
    })
}

fn case() -> impl Strategy<Value = (TestLibrary, Params, Vec<usize>)> {
    (library(), params()).prop_flat_map(|(lib, p)| {
        let n = lib.single.len();
        (Just(lib), Just(p), sequence(n))
    })
}

/// A batch of sequences with shared prefixes and duplicates, in random order.
fn batch() -> impl Strategy<Value = (TestLibrary, Params, Vec<Vec<usize>>)> {
    batch_of(library(), params())
}

/// [`batch`] over longer traces and up to three times the paper's inertialMultiplier: long
/// segments, most of them tabulated, some overflowing `exp`.
fn long_batch() -> impl Strategy<Value = (TestLibrary, Params, Vec<Vec<usize>>)> {
    let params =
        (0.0f64..300.0, 0.2f64..1.5, 0.0f64..0.02, 0.0f64..0.01).prop_map(|(im, ft, at, dec)| {
            Params {
                inertial_multiplier: im,
                fallen_threshold: ft,
                acc_threshold: at,
                step_multiplier_dec: dec,
            }
        });
    batch_of(library_of(120), params)
}

fn batch_of(
    library: impl Strategy<Value = TestLibrary>,
    params: impl Strategy<Value = Params>,
) -> impl Strategy<Value = (TestLibrary, Params, Vec<Vec<usize>>)> {
    (library, params).prop_flat_map(|(lib, p)| {
        let n = lib.single.len();
        let sequences = prop::collection::vec((sequence(n), any::<Index>(), any::<bool>()), 1..6)
            .prop_map(|picks| {
                let mut all = Vec::new();
                for (s, cut, twice) in picks {
                    all.push(s[..=cut.index(s.len())].to_vec());
                    if twice {
                        all.push(s.clone());
                    }
                    all.push(s);
                }
                all
            })
            .prop_shuffle();
        (Just(lib), Just(p), sequences)
    })
}

proptest! {
    #[test]
    fn feasibility_matches_the_paper((lib, p, s) in case()) {
        let (outcome, trajectories) = feasibility(&lib.single[s[0]], &lib.segments(&s), &p);
        let (e_outcome, e_trajectories) = reference_feasibility(&s, &lib, &p);
        assert_same_outcome(&outcome, &e_outcome);
        assert_same_trajectories(&trajectories, &e_trajectories);
        prop_assert_eq!(trajectories.predicted.len(), trajectories.stitched.len());
    }

    #[test]
    fn stitch_matches_the_paper((lib, p, s) in case()) {
        let stitched = stitch(&lib.single[s[0]], &lib.segments(&s));
        assert_same_trace(&stitched, &reference_stitch(&s, &lib));
        // and is exactly what feasibility reports
        let (_, trajectories) = feasibility(&lib.single[s[0]], &lib.segments(&s), &p);
        prop_assert_eq!(stitched, trajectories.stitched);
    }

    #[test]
    fn batch_matches_the_paper((lib, p, sequences) in batch(), with_trajectories in any::<bool>()) {
        let results = predict_batch(&lib, &sequences, &p, with_trajectories);
        prop_assert_eq!(results.len(), sequences.len());
        for (s, (outcome, trajectories)) in sequences.iter().zip(&results) {
            let (e_outcome, e_trajectories) = reference_feasibility(s, &lib, &p);
            assert_same_outcome(outcome, &e_outcome);
            match trajectories {
                Some(t) => assert_same_trajectories(t, &e_trajectories),
                None => prop_assert!(!with_trajectories),
            }
        }
    }

    #[test]
    fn tabulated_batch_matches_the_paper((lib, p, sequences) in long_batch()) {
        let results = predict_batch(&lib, &sequences, &p, false);
        for (s, (outcome, _)) in sequences.iter().zip(&results) {
            assert_same_outcome(outcome, &reference_feasibility(s, &lib, &p).0);
        }
    }

    #[test]
    fn tables_kept_from_one_batch_predict_the_next_exactly(
        (lib, p, sequences) in long_batch(),
        split in any::<Index>(),
    ) {
        // The first batch tabulates some segments; the second starts from them, as a cache
        // serves them, and must predict exactly what fresh tables do.
        let (first, second) = sequences.split_at(split.index(sequences.len() + 1));
        let mut tables = SegmentTables::new(p);
        let _ = predict_outcomes(&lib, first, &mut tables);
        let kept = std::sync::Arc::new(tables.added().clone());
        let mut from_kept = SegmentTables::with_shared(p, kept.clone());
        let outcomes = predict_outcomes(&lib, second, &mut from_kept);
        let fresh = predict_outcomes(&lib, second, &mut SegmentTables::new(p));
        prop_assert_eq!(&outcomes, &fresh);
        // Only the segments the first batch lacked were tabulated again.
        prop_assert!(from_kept.added().keys().all(|segment| !kept.contains_key(segment)));
    }

    #[test]
    fn batch_with_and_without_trajectories_agree((lib, p, sequences) in batch()) {
        let with = predict_batch(&lib, &sequences, &p, true);
        let without = predict_batch(&lib, &sequences, &p, false);
        for ((o1, t1), (o2, t2)) in with.iter().zip(&without) {
            // without trajectories the segments are tabulated: equal falls, peaks to rounding
            assert_same_outcome(o2, o1);
            prop_assert!(t1.is_some() && t2.is_none());
        }
    }

    #[test]
    fn one_primitive_never_falls(
        single in prop::collection::vec(-10.0f64..10.0, 1..20),
        p in params(),
    ) {
        let (outcome, trajectories) = feasibility(&single, &[], &p);
        prop_assert!(!outcome.falls);
        prop_assert_eq!(outcome.first_fall_index, None);
        let peak = single.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
        prop_assert_eq!(outcome.peak_abs_angle, peak);
        prop_assert_eq!(&trajectories.predicted, &single);
        prop_assert_eq!(&trajectories.stitched, &single);
    }

    #[test]
    fn extensions_keep_prefix_and_fall((lib, p, s) in case(), cut in any::<Index>()) {
        let prefix = &s[..=cut.index(s.len())];
        let (short, short_t) = feasibility(&lib.single[s[0]], &lib.segments(prefix), &p);
        let (long, long_t) = feasibility(&lib.single[s[0]], &lib.segments(&s), &p);
        prop_assert_eq!(&long_t.predicted[..short_t.predicted.len()], &short_t.predicted[..]);
        prop_assert_eq!(&long_t.stitched[..short_t.stitched.len()], &short_t.stitched[..]);
        prop_assert!(long.peak_abs_angle >= short.peak_abs_angle);
        if short.falls {
            prop_assert!(long.falls);
            prop_assert_eq!(long.first_fall_index, short.first_fall_index);
        }
    }
}

// ---- Algorithm 2 ----

use reference::{process as reference_process, process_distances as reference_distances};

fn slices(iterations: &[Vec<f64>]) -> Vec<&[f64]> {
    iterations.iter().map(Vec::as_slice).collect()
}

fn iterations() -> impl Strategy<Value = Vec<Vec<f64>>> {
    // few distinct values, so that ties and equal medians happen
    let value = prop_oneof![(-4i32..4).prop_map(|x| f64::from(x) / 4.0), -1.0f64..1.0];
    prop::collection::vec(prop::collection::vec(value, 0..8), 0..7)
}

proptest! {
    #[test]
    fn process_matches_definition(its in iterations()) {
        let chosen = process(&slices(&its));
        prop_assert_eq!(chosen, reference_process(&its));
        prop_assert_eq!(chosen.is_some(), !its.is_empty());
        if let Some(j) = chosen {
            prop_assert!(j < its.len());
        }
    }

    #[test]
    fn process_of_one_iteration_is_it(it in prop::collection::vec(-1.0f64..1.0, 0..10)) {
        prop_assert_eq!(process(&[&it]), Some(0));
    }

    #[test]
    fn process_ignores_samples_beyond_the_common_prefix(its in iterations()) {
        let shortest = its.iter().map(Vec::len).min().unwrap_or(0);
        let truncated: Vec<Vec<f64>> = its.iter().map(|it| it[..shortest].to_vec()).collect();
        prop_assert_eq!(process(&slices(&its)), process(&slices(&truncated)));
    }

    #[test]
    fn process_is_invariant_to_sign_and_binary_scale(its in iterations()) {
        // negation and scaling by 2 are exact and commute with median and |x − m|
        let negated: Vec<Vec<f64>> = its.iter().map(|it| it.iter().map(|x| -x).collect()).collect();
        let doubled: Vec<Vec<f64>> = its.iter().map(|it| it.iter().map(|x| x * 2.0).collect()).collect();
        let chosen = process(&slices(&its));
        prop_assert_eq!(process(&slices(&negated)), chosen);
        prop_assert_eq!(process(&slices(&doubled)), chosen);
    }

    #[test]
    fn process_picks_the_same_recording_in_any_order(
        (its, order) in iterations().prop_flat_map(|its| {
            let n = its.len();
            (Just(its), Just((0..n).collect::<Vec<usize>>()).prop_shuffle())
        })
    ) {
        // distances do not depend on the order of the iterations, so the chosen one is
        // as close as before, and is the same recording when the minimum is unique
        let shuffled: Vec<Vec<f64>> = order.iter().map(|&j| its[j].clone()).collect();
        if let (Some(a), Some(b)) = (process(&slices(&its)), process(&slices(&shuffled))) {
            let distances = reference_distances(&its);
            prop_assert_eq!(distances[order[b]], distances[a]);
            if distances.iter().filter(|&&d| d == distances[a]).count() == 1 {
                prop_assert_eq!(order[b], a);
            }
        }
    }
}

// ---- sequence generation against brute force ----

fn lexicographic_permutations(n: usize) -> Vec<Vec<usize>> {
    if n == 0 {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for first in 0..n {
        for rest in lexicographic_permutations(n - 1) {
            let mut p = vec![first];
            p.extend(rest.into_iter().map(|x| if x >= first { x + 1 } else { x }));
            out.push(p);
        }
    }
    out
}

/// Every order × every choice of primitives, filtered by the adjacency rule.
fn brute_force(
    labels: &[String],
    primitive_labels: &[Vec<String>],
    order: LabelOrder,
) -> (usize, Vec<Vec<usize>>) {
    if labels.is_empty() {
        return (0, Vec::new());
    }
    let orders = match order {
        LabelOrder::Fixed => vec![(0..labels.len()).collect()],
        LabelOrder::Any => lexicographic_permutations(labels.len()),
    };
    let share = |p: usize, q: usize| {
        primitive_labels[p]
            .iter()
            .any(|l| primitive_labels[q].contains(l))
    };
    let mut pairs = Vec::new();
    for permutation in orders {
        let mut partial: Vec<Vec<usize>> = vec![Vec::new()];
        for &j in &permutation {
            let carriers: Vec<usize> = (0..primitive_labels.len())
                .filter(|&p| primitive_labels[p].contains(&labels[j]))
                .collect();
            partial = partial
                .into_iter()
                .flat_map(|s| carriers.iter().map(move |&p| [s.clone(), vec![p]].concat()))
                .collect();
        }
        pairs.extend(
            partial
                .into_iter()
                .filter(|s| s.windows(2).all(|w| !share(w[0], w[1]))),
        );
    }
    let count = pairs.len();
    let mut distinct: Vec<Vec<usize>> = Vec::new();
    for s in pairs {
        if !distinct.contains(&s) {
            distinct.push(s);
        }
    }
    (count, distinct)
}

fn label_problem() -> impl Strategy<Value = (Vec<String>, Vec<Vec<String>>, LabelOrder)> {
    let alphabet = ["a", "b", "c", "d", "e"];
    let label = prop::sample::select(alphabet.to_vec()).prop_map(str::to_owned);
    (
        prop::sample::subsequence(alphabet.to_vec(), 0..=4).prop_shuffle(),
        prop::collection::vec(prop::collection::vec(label, 0..3), 0..7),
        prop_oneof![Just(LabelOrder::Fixed), Just(LabelOrder::Any)],
    )
        .prop_map(|(labels, primitives, order)| {
            (
                labels.into_iter().map(str::to_owned).collect(),
                primitives,
                order,
            )
        })
}

proptest! {
    #[test]
    fn generation_matches_brute_force((labels, primitives, order) in label_problem()) {
        let (count, expected) = brute_force(&labels, &primitives, order);
        prop_assert_eq!(count_sequences(&labels, &primitives, order), Ok(count as u128));
        prop_assert_eq!(generate_sequences(&labels, &primitives, order, count), Ok(expected));
        if count > 0 {
            prop_assert_eq!(
                generate_sequences(&labels, &primitives, order, count - 1),
                Err(GenerateError::TooMany { count: count as u128, limit: count - 1 })
            );
        }
    }
}

// ---- the safest sequences against brute force ----

/// A labelled library and a task over it: up to 6 primitives with one or two of 3 labels.
fn search_problem()
-> impl Strategy<Value = (TestLibrary, Vec<Vec<String>>, Vec<String>, LabelOrder)> {
    let alphabet = ["a", "b", "c"];
    let label = prop::sample::select(alphabet.to_vec()).prop_map(str::to_owned);
    (2usize..=6).prop_flat_map(move |n| {
        (
            library_with(n, 40),
            prop::collection::vec(prop::collection::vec(label.clone(), 1..3), n),
            prop::sample::subsequence(alphabet.to_vec(), 1..=3)
                .prop_shuffle()
                .prop_map(|labels| labels.into_iter().map(str::to_owned).collect()),
            prop_oneof![Just(LabelOrder::Fixed), Just(LabelOrder::Any)],
        )
    })
}

proptest! {
    #[test]
    fn search_finds_the_brute_force_top_k(
        (lib, primitive_labels, labels, order) in search_problem(),
        p in params(),
        k in 1usize..8,
        two_axes in any::<bool>(),
    ) {
        // A second axis: the same motions, swaying half as much again.
        let scaled = |traces: &[Vec<f64>]| -> Vec<Vec<f64>> {
            traces.iter().map(|t| t.iter().map(|x| x * 1.5).collect()).collect()
        };
        let other = TestLibrary {
            single: scaled(&lib.single),
            start: scaled(&lib.start),
            interp: lib.interp.iter().map(|row| scaled(row)).collect(),
        };
        let libraries: Vec<&TestLibrary> = if two_axes { vec![&lib, &other] } else { vec![&lib] };
        let all = generate_sequences(&labels, &primitive_labels, order, usize::MAX).unwrap();
        let per_axis: Vec<_> = libraries.iter().map(|l| predict_batch(*l, &all, &p, false)).collect();
        let mut expected: Vec<Found> = all
            .iter()
            .enumerate()
            .filter(|&(i, _)| per_axis.iter().all(|axis| !axis[i].0.falls))
            .map(|(i, sequence)| Found {
                sequence: sequence.clone(),
                outcome: Outcome {
                    falls: false,
                    first_fall_index: None,
                    peak_abs_angle: per_axis.iter().map(|axis| axis[i].0.peak_abs_angle).fold(0.0, f64::max),
                },
                cost: 0.0,
                lanes: per_axis.iter().map(|axis| axis[i].0).collect(),
            })
            .collect();
        expected.sort_by(|a, b| {
            a.outcome
                .peak_abs_angle
                .total_cmp(&b.outcome.peak_abs_angle)
                .then_with(|| a.sequence.cmp(&b.sequence))
        });
        expected.truncate(k);
        let limits = SearchLimits { k, max_prefixes: u64::MAX };
        let mut tables = vec![SegmentTables::new(p); libraries.len()];
        let mut tables: Vec<&mut SegmentTables> = tables.iter_mut().collect();
        let found = search_safest(&libraries, &mut tables, &labels, &primitive_labels, order, limits).unwrap();
        prop_assert_eq!(&found.results, &expected);
        prop_assert!(found.exhausted);
        prop_assert_eq!(
            found.candidates,
            count_sequences(&labels, &primitive_labels, order).unwrap()
        );
        // Each prefix predicted is one of a (label order, choice) pair's, and at most once.
        prop_assert!(u128::from(found.explored) <= found.candidates * labels.len() as u128);
    }

    #[test]
    fn search_steps_are_those_of_the_candidates(
        (_, primitive_labels, labels, order) in search_problem(),
    ) {
        let all = generate_sequences(&labels, &primitive_labels, order, usize::MAX).unwrap();
        let mut expected: Vec<(Option<usize>, usize)> = all
            .iter()
            .flat_map(|s| {
                std::iter::once((None, s[0])).chain(s.windows(2).map(|w| (Some(w[0]), w[1])))
            })
            .collect();
        expected.sort_unstable();
        expected.dedup();
        let mut steps = search_steps(&labels, &primitive_labels, order).unwrap();
        steps.sort_unstable();
        prop_assert_eq!(steps, expected);
    }

    #[test]
    fn a_stopped_search_returns_safe_candidates_best_first(
        (lib, primitive_labels, labels, order) in search_problem(),
        p in params(),
        max_prefixes in 0u64..6,
    ) {
        let limits = SearchLimits { k: 5, max_prefixes };
        let found = search_safest(&[&lib], &mut [&mut SegmentTables::new(p)], &labels, &primitive_labels, order, limits).unwrap();
        prop_assert!(found.explored <= max_prefixes);
        let all = generate_sequences(&labels, &primitive_labels, order, usize::MAX).unwrap();
        for result in &found.results {
            prop_assert!(all.contains(&result.sequence));
            prop_assert!(!result.outcome.falls);
        }
        prop_assert!(found
            .results
            .windows(2)
            .all(|w| w[0].outcome.peak_abs_angle <= w[1].outcome.peak_abs_angle));
        if !found.exhausted {
            prop_assert_eq!(found.explored, max_prefixes);
        }
    }
}

// ---- the search over lanes: primary ones that must stand, members ranked by a cost ----

/// [`search_problem`] with lanes: its library first, then up to four libraries of the same
/// primitives, each its own recording (as other iterations of the keys would be), and how many
/// of them, the first ones, are primary (1 or 2, at most every lane).
fn lanes_problem() -> impl Strategy<
    Value = (
        Vec<TestLibrary>,
        usize,
        Vec<Vec<String>>,
        Vec<String>,
        LabelOrder,
    ),
> {
    search_problem().prop_flat_map(|(lib, primitive_labels, labels, order)| {
        let n = lib.single.len();
        (
            prop::collection::vec(library_with(n, 40), 0..=4),
            1usize..=2,
        )
            .prop_map(move |(members, primary)| {
                let libraries: Vec<TestLibrary> =
                    std::iter::once(lib.clone()).chain(members).collect();
                let primary = primary.min(libraries.len());
                (
                    libraries,
                    primary,
                    primitive_labels.clone(),
                    labels.clone(),
                    order,
                )
            })
    })
}

/// A monotone ensemble cost: the falling lanes, then a quarter of the lanes' mean peak (each
/// capped at 4, so an infinite one counts as 4).
fn ensemble_cost(outcomes: &[Outcome]) -> f64 {
    let falling = outcomes.iter().filter(|o| o.falls).count() as f64;
    let peaks: f64 = outcomes.iter().map(|o| o.peak_abs_angle.min(4.0)).sum();
    falling + 0.25 * peaks / outcomes.len() as f64
}

/// Fresh tables, one per lane.
fn lane_tables(lanes: usize, p: Params) -> Vec<SegmentTables> {
    vec![SegmentTables::new(p); lanes]
}

fn assert_same_found(actual: &[Found], expected: &[Found]) {
    let sequences =
        |found: &[Found]| -> Vec<Vec<usize>> { found.iter().map(|f| f.sequence.clone()).collect() };
    assert_eq!(sequences(actual), sequences(expected));
    for (a, e) in actual.iter().zip(expected) {
        assert!(close(a.cost, e.cost), "{a:?} vs {e:?}");
        assert_same_outcome(&a.outcome, &e.outcome);
        assert_eq!(a.lanes.len(), e.lanes.len());
        for (x, y) in a.lanes.iter().zip(&e.lanes) {
            assert_same_outcome(x, y);
        }
    }
}

proptest! {
    #[test]
    fn a_search_over_lanes_finds_the_brute_force_top_k(
        (libraries, primary, primitive_labels, labels, order) in lanes_problem(),
        p in params(),
        k in 1usize..8,
    ) {
        let libraries: Vec<&TestLibrary> = libraries.iter().collect();
        // Every candidate on every lane, without the search's tables.
        let all = generate_sequences(&labels, &primitive_labels, order, usize::MAX).unwrap();
        let per_lane: Vec<_> = libraries.iter().map(|l| predict_batch(*l, &all, &p, false)).collect();
        let mut expected: Vec<Found> = all
            .iter()
            .enumerate()
            .map(|(i, sequence)| {
                let lanes: Vec<Outcome> = per_lane.iter().map(|lane| lane[i].0).collect();
                let primaries = &lanes[..primary];
                Found {
                    sequence: sequence.clone(),
                    outcome: Outcome {
                        falls: primaries.iter().any(|o| o.falls),
                        first_fall_index: None,
                        peak_abs_angle: primaries.iter().map(|o| o.peak_abs_angle).fold(0.0, f64::max),
                    },
                    cost: ensemble_cost(&lanes),
                    lanes,
                }
            })
            .filter(|found| !found.outcome.falls)
            .collect();
        expected.sort_by(|a, b| {
            a.cost
                .total_cmp(&b.cost)
                .then_with(|| a.outcome.peak_abs_angle.total_cmp(&b.outcome.peak_abs_angle))
                .then_with(|| a.sequence.cmp(&b.sequence))
        });
        expected.truncate(k);
        let limits = SearchLimits { k, max_prefixes: u64::MAX };
        let mut tables = lane_tables(libraries.len(), p);
        let mut tables: Vec<&mut SegmentTables> = tables.iter_mut().collect();
        let ranking = Ranking { primary, cost: ensemble_cost };
        let found = search_lanes(&libraries, &mut tables, ranking, &labels, &primitive_labels, order, limits).unwrap();
        assert_same_found(&found.results, &expected);
        prop_assert!(found.exhausted);
        prop_assert_eq!(
            found.candidates,
            count_sequences(&labels, &primitive_labels, order).unwrap()
        );
    }

    #[test]
    fn a_constant_cost_ranks_by_the_primary_lanes_alone(
        (libraries, primary, primitive_labels, labels, order) in lanes_problem(),
        p in params(),
        k in 1usize..8,
        max_prefixes in prop_oneof![Just(u64::MAX), 0u64..40],
    ) {
        // The members change nothing, not even where a budget stops the search.
        let libraries: Vec<&TestLibrary> = libraries.iter().collect();
        let limits = SearchLimits { k, max_prefixes };
        let mut tables = lane_tables(primary, p);
        let mut tables: Vec<&mut SegmentTables> = tables.iter_mut().collect();
        let plain = search_safest(&libraries[..primary], &mut tables, &labels, &primitive_labels, order, limits).unwrap();
        let mut tables = lane_tables(libraries.len(), p);
        let mut tables: Vec<&mut SegmentTables> = tables.iter_mut().collect();
        // A cost behind `dyn`, as a caller choosing it at run time would pass it.
        let cost: &dyn Fn(&[Outcome]) -> f64 = &|_| 2.5;
        let ranking = Ranking { primary, cost };
        let ranked = search_lanes(&libraries, &mut tables, ranking, &labels, &primitive_labels, order, limits).unwrap();
        prop_assert_eq!(
            (ranked.candidates, ranked.explored, ranked.exhausted),
            (plain.candidates, plain.explored, plain.exhausted)
        );
        prop_assert_eq!(ranked.results.len(), plain.results.len());
        for (r, s) in ranked.results.iter().zip(&plain.results) {
            prop_assert_eq!(&r.sequence, &s.sequence);
            prop_assert_eq!(r.outcome, s.outcome);
            prop_assert_eq!(r.cost, 2.5);
            prop_assert_eq!(s.cost, 0.0);
            prop_assert_eq!(&r.lanes[..primary], &s.lanes[..]);
            prop_assert_eq!(r.lanes.len(), libraries.len());
        }
    }
}
