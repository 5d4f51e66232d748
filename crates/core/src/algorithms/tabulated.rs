//! Algorithm 3 over one segment in O(log n) instead of O(n): an exact re-arrangement, tabulated
//! once per segment and parameter set, then applied to any incoming state.
//!
//! # Derivation
//!
//! Let the segment add the stitched changes `d_0 … d_m`. Sample 0 couples to what came
//! before (its acceleration `d_0 − v` uses the previous velocity), so it is pushed as usual.
//! Every later sample `i ≥ 1` has the acceleration `a_i = d_i − d_{i−1}`, known in advance, so
//! Algorithm 5's branch is known too, and its update is `f_i(s) = max(0, s + δ_i)` with
//! `δ_i = −stepMultiplierDec` or `a_i · inertialMultiplier`. Such maps compose within their
//! form: `G_k = f_k ∘ … ∘ f_1` is `s ↦ max(A_k, s + D_k)` with
//!
//! ```text
//! D_0 = 0, A_0 = 0;   D_k = D_{k−1} + δ_k,   A_k = max(0, A_{k−1} + δ_k)
//! ```
//!
//! (`A_0 = 0` is the identity on `s ≥ 0`, which every stepMultiplier is.) `G_k(s) = s + D_k`
//! exactly when `s ≥ T_k = A_k − D_k`, and `T_k = max(T_{k−1}, −D_k)` never decreases. So for
//! the stepMultiplier `x` left by sample 0, the samples split at `c = #{k : T_k ≤ x}`
//! (a binary search): sample `i` predicts with `e^{G_{i−1}(x)}`, which is `e^x · e^{D_{i−1}}`
//! for `i ≤ c` and `e^{A_{i−1}}` after. With the prefix sums
//! `P_i = Σ_{j≤i} d_j e^{D_{j−1}}` and `Q_i = Σ_{j≤i} d_j e^{A_{j−1}}`,
//!
//! ```text
//! predicted_i = predicted_0 + e^x · P_i                          (i ≤ c)
//! predicted_i = predicted_0 + e^x · P_c + (Q_i − Q_c)            (i > c)
//! ```
//!
//! and the segment's extreme angles come from the running maxima and minima of `P` (from the
//! start) and of `Q` (from the end). The outgoing stepMultiplier is `max(A_m, x + D_m)`.
//!
//! # When it goes sample by sample instead
//!
//! - When `exp` could overflow (an exponent past [`MAX_FAST_EXPONENT`]) or the incoming
//!   angle is already infinite: the linear path's arithmetic with infinities is the paper's.
//! - When the segment may hold the first fall (its peak within [`FALL_BAND`] of the
//!   threshold or beyond): the fall and its index are then the linear algorithm's, not a
//!   rounding of them.
//!
//! Only the outcome is tabulated; trajectories are always computed sample by sample.

use super::stitch::{Segment, segment_deltas};
use super::traces::TraceSource;
use super::{Params, increment};
use std::collections::HashMap;
use std::sync::Arc;

/// The largest exponent the tabulated path evaluates; `exp` overflows past about 709.78,
/// and `e^x · P` must stay finite as well.
pub const MAX_FAST_EXPONENT: f64 = 600.0;

/// How close (relative to the threshold, at least absolutely) a tabulated peak may come to
/// `fallenThresh` before the segment is recomputed sample by sample. The tabulated angles
/// differ from the linear ones by rounding only (sums re-associated, about `n · 1e-16` of
/// the threshold while every angle stays below it), far inside this band.
pub const FALL_BAND: f64 = 1e-9;

/// Row `k − 1` of a [`SegmentTable`], for the sample `i = k` (`k = 1 … m`).
#[derive(Debug, Clone, Copy, Default)]
struct Row {
    /// `T_{k−1}`, the switch point: non-decreasing along the rows.
    switch: f64,
    /// `P_k`, `max_{j≤k} P_j`, `min_{j≤k} P_j`.
    free: f64,
    free_max: f64,
    free_min: f64,
    /// `Q_k`, `max_{j≥k} Q_j`, `min_{j≥k} Q_j`.
    clamped: f64,
    clamped_max_after: f64,
    clamped_min_after: f64,
}

/// One segment (an interpolation and the start_single after it) tabulated for one set of
/// parameters: what Algorithm 3 does over it, for any incoming state, in O(log n).
#[derive(Debug, Clone)]
pub struct SegmentTable {
    /// `d_0 … d_m`, the stitched changes: the first is always pushed, and the linear
    /// fallback pushes the rest.
    deltas: Vec<f64>,
    /// Per sample after the first, one row: what the effect of a segment reads together
    /// stays on one or two cache lines.
    rows: Vec<Row>,
    /// `D_m` and `A_m`: the outgoing stepMultiplier is `max(A_m, x + D_m)`.
    end_offset: f64,
    end_floor: f64,
    /// `max D_k` and `max A_k` over `k < m`: the exponents the samples may use.
    max_offset: f64,
    max_floor: f64,
    /// `Σ_{i≥1} d_i`: what the samples after the first add to the stitched angle.
    later_delta: f64,
}

impl SegmentTable {
    /// Tabulates `segment` (Algorithm 4's changes) for `params`, in O(n).
    #[must_use]
    pub fn new(segment: &Segment<'_>, params: &Params) -> Self {
        let deltas: Vec<f64> = segment_deltas(segment).collect();
        let m = deltas.len().saturating_sub(1);
        let mut table = Self {
            rows: Vec::with_capacity(m),
            end_offset: 0.0,
            end_floor: 0.0,
            max_offset: 0.0,
            max_floor: 0.0,
            later_delta: deltas.iter().skip(1).sum(),
            deltas,
        };
        let (mut offset, mut floor, mut switch) = (0.0f64, 0.0f64, 0.0f64);
        let (mut free, mut clamped) = (0.0, 0.0);
        let (mut free_max, mut free_min) = (f64::NEG_INFINITY, f64::INFINITY);
        for pair in table.deltas.windows(2) {
            let (previous, delta) = (pair[0], pair[1]);
            // The sample with change `delta` predicts with G before its own update.
            table.max_offset = table.max_offset.max(offset);
            table.max_floor = table.max_floor.max(floor);
            // As the linear path: no change adds nothing, whatever the factor.
            if delta != 0.0 {
                free += delta * offset.exp();
                clamped += delta * floor.exp();
            }
            free_max = free_max.max(free);
            free_min = free_min.min(free);
            table.rows.push(Row {
                switch,
                free,
                free_max,
                free_min,
                clamped,
                ..Row::default()
            });
            let increment = increment(delta - previous, params);
            offset += increment;
            floor = (floor + increment).max(0.0);
            switch = switch.max(-offset);
        }
        let (mut max_after, mut min_after) = (f64::NEG_INFINITY, f64::INFINITY);
        for row in table.rows.iter_mut().rev() {
            max_after = max_after.max(row.clamped);
            min_after = min_after.min(row.clamped);
            row.clamped_max_after = max_after;
            row.clamped_min_after = min_after;
        }
        table.end_offset = offset;
        table.end_floor = floor;
        table
    }

    /// The stitched changes `d_0 … d_m`.
    pub(super) fn deltas(&self) -> &[f64] {
        &self.deltas
    }

    /// What the samples after the first do to a state whose stepMultiplier (after the
    /// first sample) is `x` and whose angle (at the first sample) is `predicted`; `None` where
    /// `exp` could overflow, which the linear path must then handle.
    pub(super) fn effect(&self, x: f64, predicted: f64) -> Option<Effect> {
        let rows = &self.rows;
        let m = rows.len();
        if m == 0 {
            return Some(Effect {
                predicted,
                step_multiplier: x,
                highest: predicted,
                lowest: predicted,
            });
        }
        if !predicted.is_finite()
            || x + self.max_offset > MAX_FAST_EXPONENT
            || self.max_floor > MAX_FAST_EXPONENT
        {
            return None;
        }
        let scale = x.exp();
        // Samples 1..=c use the free form; T_0 = 0 ≤ x, so c ≥ 1.
        let c = rows.partition_point(|row| row.switch <= x).max(1);
        let last_free = &rows[c - 1];
        let at_switch = predicted + scale * last_free.free;
        let mut highest = predicted.max(predicted + scale * last_free.free_max);
        let mut lowest = predicted.min(predicted + scale * last_free.free_min);
        let mut end = at_switch;
        if let Some(first_clamped) = rows.get(c) {
            let base = at_switch - last_free.clamped;
            highest = highest.max(base + first_clamped.clamped_max_after);
            lowest = lowest.min(base + first_clamped.clamped_min_after);
            end = base + rows[m - 1].clamped;
        }
        Some(Effect {
            predicted: end,
            step_multiplier: self.end_floor.max(x + self.end_offset),
            highest,
            lowest,
        })
    }

    /// What the samples after the first add to the stitched angle.
    pub(super) fn later_delta(&self) -> f64 {
        self.later_delta
    }

    /// The bytes the table holds on the heap, for caches that bound their memory.
    #[must_use]
    pub fn heap_bytes(&self) -> usize {
        self.deltas.capacity() * size_of::<f64>() + self.rows.capacity() * size_of::<Row>()
    }
}

/// Segment tables by `(from, to)` primitive index.
pub type TableMap = HashMap<(usize, usize), Arc<SegmentTable>>;

/// One library's segment tables for one parameter set: those a cache already holds
/// (`shared`, read-only, so many batches can read one copy), and those tabulated since, on
/// first use (`added`, for the cache to keep).
#[derive(Debug, Clone)]
pub struct SegmentTables {
    params: Params,
    shared: Arc<TableMap>,
    added: TableMap,
}

impl SegmentTables {
    /// No table yet, for `params`.
    #[must_use]
    pub fn new(params: Params) -> Self {
        Self::with_shared(params, Arc::default())
    }

    /// Starting from `shared`, which must have been tabulated for `params` over the same
    /// library.
    #[must_use]
    pub fn with_shared(params: Params, shared: Arc<TableMap>) -> Self {
        Self {
            params,
            shared,
            added: TableMap::new(),
        }
    }

    /// The parameters the tables are for.
    #[must_use]
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The tables tabulated since [`Self::with_shared`].
    #[must_use]
    pub fn added(&self) -> &TableMap {
        &self.added
    }

    /// The tables tabulated since [`Self::with_shared`], letting go of the shared ones (so
    /// that a cache holding them can extend them in place).
    #[must_use]
    pub fn into_added(self) -> TableMap {
        self.added
    }

    /// Keeps the tables `other` added (over the same library and parameters).
    pub fn absorb(&mut self, other: SegmentTables) {
        self.added.extend(other.added);
    }

    /// The table of the segment that `to` adds after `from` in `library`.
    pub(super) fn get<L: TraceSource + ?Sized>(
        &mut self,
        library: &L,
        from: usize,
        to: usize,
    ) -> &SegmentTable {
        if let Some(table) = self.shared.get(&(from, to)) {
            return table;
        }
        let params = &self.params;
        self.added.entry((from, to)).or_insert_with(|| {
            let segment = Segment {
                interpolation: library.interpolation(from, to),
                start_single: library.start_single(to),
            };
            Arc::new(SegmentTable::new(&segment, params))
        })
    }
}

/// What a segment's samples after the first do, from [`SegmentTable::effect`].
#[derive(Debug, Clone, Copy)]
pub(super) struct Effect {
    /// The predicted angle after the last sample.
    pub predicted: f64,
    /// stepMultiplier after the last sample.
    pub step_multiplier: f64,
    /// The highest and lowest predicted angle over the first sample and those after it.
    pub highest: f64,
    pub lowest: f64,
}

impl Effect {
    /// The largest |predicted angle| over the segment's samples.
    pub fn peak_abs_angle(&self) -> f64 {
        self.highest.abs().max(self.lowest.abs())
    }
}

#[cfg(test)]
mod tests {
    use super::super::multiplier;
    use super::*;
    use proptest::prelude::*;

    /// The samples after the first, one by one as Algorithm 3 runs them, from stepMultiplier
    /// `x` and angle `predicted`: the end angle and multiplier, the highest and lowest angle,
    /// and the sum of |changes| (the scale of the arithmetic's rounding).
    fn linear(deltas: &[f64], x: f64, predicted: f64, params: &Params) -> [f64; 5] {
        let (mut s, mut p, mut highest, mut lowest, mut scale) =
            (x, predicted, predicted, predicted, predicted.abs());
        for pair in deltas.windows(2) {
            if pair[1] != 0.0 {
                let change = pair[1] * s.exp();
                p += change;
                scale += change.abs();
            }
            highest = highest.max(p);
            lowest = lowest.min(p);
            s = multiplier(pair[1] - pair[0], s, params);
        }
        [p, s, highest, lowest, scale]
    }

    fn table(deltas: &[f64], params: &Params) -> SegmentTable {
        // One trace whose changes are `deltas`: its first sample is 0.
        let trace: Vec<f64> = std::iter::once(0.0)
            .chain(deltas.iter().scan(0.0, |angle, d| {
                *angle += d;
                Some(*angle)
            }))
            .collect();
        let mut table = SegmentTable::new(
            &Segment {
                interpolation: &trace,
                start_single: &[],
            },
            params,
        );
        // Compare on exactly these changes, not the trace's re-rounded differences.
        table.deltas = deltas.to_vec();
        table
    }

    fn deltas() -> impl Strategy<Value = Vec<f64>> {
        (
            prop_oneof![Just(0.0005), Just(0.003), Just(0.01), Just(0.05)],
            prop::collection::vec(prop_oneof![4 => -1.0f64..1.0, 1 => Just(0.0)], 0..80),
        )
            .prop_map(|(scale, steps)| steps.into_iter().map(|s| s * scale).collect())
    }

    fn params() -> impl Strategy<Value = Params> {
        (0.0f64..300.0, 0.0f64..0.02, 0.0f64..0.01).prop_map(|(im, at, dec)| Params {
            inertial_multiplier: im,
            fallen_threshold: 1.0,
            acc_threshold: at,
            step_multiplier_dec: dec,
        })
    }

    proptest! {
        #[test]
        fn the_effect_is_the_sample_by_sample_one(
            deltas in deltas(),
            x in prop_oneof![Just(0.0), 0.0f64..8.0],
            predicted in -1.0f64..1.0,
            params in params(),
        ) {
            let table = table(&deltas, &params);
            let [p, s, highest, lowest, scale] = linear(&deltas, x, predicted, &params);
            match table.effect(x, predicted) {
                Some(effect) => {
                    // Re-associated sums: rounding relative to the terms summed.
                    let tolerance = 1e-9 * scale.max(1.0);
                    prop_assert!((effect.predicted - p).abs() <= tolerance, "{effect:?} vs {p}");
                    prop_assert!((effect.highest - highest).abs() <= tolerance, "{effect:?} vs {highest}");
                    prop_assert!((effect.lowest - lowest).abs() <= tolerance, "{effect:?} vs {lowest}");
                    prop_assert!((effect.step_multiplier - s).abs() <= 1e-9 * s.max(1.0), "{effect:?} vs {s}");
                }
                None => prop_assert!(x + table.max_offset > MAX_FAST_EXPONENT
                    || table.max_floor > MAX_FAST_EXPONENT),
            }
        }

        #[test]
        fn switch_points_never_decrease(deltas in deltas(), params in params()) {
            let table = table(&deltas, &params);
            prop_assert!(table.rows.windows(2).all(|w| w[0].switch <= w[1].switch));
            prop_assert_eq!(table.rows.first().map_or(0.0, |row| row.switch), 0.0);
        }
    }

    #[test]
    fn a_multiplier_past_the_exponent_limit_goes_sample_by_sample() {
        let params = Params::default();
        let table = table(&[0.0, 0.1, 0.2], &params);
        assert!(table.effect(MAX_FAST_EXPONENT + 1.0, 0.0).is_none());
        assert!(table.effect(1.0, f64::INFINITY).is_none());
        assert!(table.effect(1.0, 0.0).is_some());
    }

    #[test]
    fn a_segment_of_one_change_leaves_the_state_to_its_first_sample() {
        let table = table(&[0.3], &Params::default());
        let effect = table.effect(2.0, 0.5).expect("nothing to overflow");
        assert_eq!(
            [
                effect.predicted,
                effect.step_multiplier,
                effect.highest,
                effect.lowest
            ],
            [0.5, 2.0, 0.5, 0.5]
        );
    }
}
