//! Where a recorded trace itself passes the fall threshold. The paper's premise is that each
//! primitive alone is stable (Section 4.1: "We also ran 10 iterations to ensure that each
//! motion primitive in the library is stable"); a `single` or `start_single` recording that
//! falls breaks it, and every prediction through that primitive then falls there, so the
//! service tells whoever records one.

use crate::domain::Axis;

/// The first sample of a trace whose |angle| passes the threshold on a watched axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordedFall {
    /// Its index, from 0.
    pub sample: usize,
    /// The axis that passed (X or Y; Y first when both pass at one sample, as predictions
    /// report it).
    pub axis: Axis,
    /// Its angle (rad).
    pub angle: f64,
}

/// The first sample where `axis`'s angles (`angle_x`, `angle_y`) pass `threshold` in magnitude,
/// as Algorithm 3 judges a predicted angle (`|angle| > fallenThresh`); `None` if none does.
#[must_use]
pub fn first_fall(
    angle_x: &[f64],
    angle_y: &[f64],
    axis: Axis,
    threshold: f64,
) -> Option<RecordedFall> {
    let [watch_x, watch_y] = axis.watches();
    let beyond = |samples: &[f64], watched: bool, axis: Axis| {
        watched
            .then(|| samples.iter().position(|a| a.abs() > threshold))
            .flatten()
            .map(|sample| RecordedFall {
                sample,
                axis,
                angle: samples[sample],
            })
    };
    match (
        beyond(angle_y, watch_y, Axis::Y),
        beyond(angle_x, watch_x, Axis::X),
    ) {
        (Some(y), Some(x)) => Some(if x.sample < y.sample { x } else { y }),
        (y, x) => y.or(x),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_sample_beyond_the_threshold_on_a_watched_axis() {
        let x = [0.0, -1.5, 0.0, 0.0];
        let y = [0.2, 0.9, 1.0, -1.2];
        assert_eq!(
            first_fall(&x, &y, Axis::Y, 1.0),
            Some(RecordedFall {
                sample: 3,
                axis: Axis::Y,
                angle: -1.2
            }),
            "1.0 itself is not beyond, and a negative angle falls too"
        );
        assert_eq!(first_fall(&x, &y, Axis::X, 1.0).map(|f| f.sample), Some(1));
        assert_eq!(
            first_fall(&x, &y, Axis::Both, 1.0).map(|f| f.axis),
            Some(Axis::X)
        );
        assert_eq!(first_fall(&x, &y, Axis::Y, 1.3), None);
        assert_eq!(
            first_fall(&[1.5], &[1.5], Axis::Both, 1.0).map(|f| f.axis),
            Some(Axis::Y)
        );
        assert_eq!(first_fall(&[], &[], Axis::Both, 1.0), None);
    }
}
