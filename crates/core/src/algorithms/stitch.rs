//! Algorithm 4 (Stitch).

/// The recordings that primitive `P(l)`, `l ≥ 2`, adds to a sequence: the
/// interpolation from `P(l−1)` to `P(l)`, then `startSingle` of `P(l)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment<'a> {
    /// `interpolation_{P(l−1),P(l)}`
    pub interpolation: &'a [f64],
    /// `startSingle_{P(l)}`
    pub start_single: &'a [f64],
}

/// Algorithm 4: `single_first` followed by the sample-to-sample changes of each
/// segment's traces, accumulated onto the last angle. Only the changes are used, so a
/// trace's first sample (and a trace of length 0 or 1) adds no sample.
///
/// # Panics
///
/// If `single_first` is empty: the paper's `lastAngle` starts at its last sample.
#[must_use]
pub fn stitch(single_first: &[f64], rest: &[Segment<'_>]) -> Vec<f64> {
    let mut last_angle = *single_first
        .last()
        .expect("single trace of the first primitive must not be empty");
    let mut data = single_first.to_vec();
    for delta in rest.iter().flat_map(segment_deltas) {
        last_angle += delta;
        data.push(last_angle);
    }
    data
}

/// `trace(i) − trace(i−1)` for `i = 2..|trace|`, the quantity Algorithm 4 accumulates.
pub(super) fn deltas(trace: &[f64]) -> impl Iterator<Item = f64> + '_ {
    trace.windows(2).map(|w| w[1] - w[0])
}

pub(super) fn segment_deltas<'a>(segment: &Segment<'a>) -> impl Iterator<Item = f64> + 'a {
    deltas(segment.interpolation).chain(deltas(segment.start_single))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_close(actual: &[f64], expected: &[f64]) {
        assert_eq!(actual.len(), expected.len(), "{actual:?} vs {expected:?}");
        for (a, e) in actual.iter().zip(expected) {
            assert!((a - e).abs() < 1e-12, "{actual:?} vs {expected:?}");
        }
    }

    #[test]
    fn first_primitive_alone_is_its_single_trace() {
        assert_eq!(stitch(&[0.1, -0.2, 0.3], &[]), vec![0.1, -0.2, 0.3]);
    }

    #[test]
    fn appends_deltas_onto_the_last_angle() {
        // last angle 0.2; interpolation deltas +0.5, −0.25; startSingle delta +0.1
        let seg = Segment {
            interpolation: &[5.0, 5.5, 5.25],
            start_single: &[1.0, 1.1],
        };
        assert_close(&stitch(&[0.1, 0.2], &[seg]), &[0.1, 0.2, 0.7, 0.45, 0.55]);
    }

    #[test]
    fn short_traces_contribute_nothing() {
        let empty = Segment {
            interpolation: &[7.0],
            start_single: &[],
        };
        let one = Segment {
            interpolation: &[],
            start_single: &[3.0],
        };
        let step = Segment {
            interpolation: &[0.0, -1.0],
            start_single: &[9.0],
        };
        assert_eq!(stitch(&[0.5], &[empty, one]), vec![0.5]);
        assert_close(&stitch(&[0.5], &[empty, step, one]), &[0.5, -0.5]);
    }

    #[test]
    #[should_panic(expected = "must not be empty")]
    fn empty_first_trace_panics() {
        let _ = stitch(&[], &[]);
    }
}
