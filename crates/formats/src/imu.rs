//! Body-angle traces from timestamped samples, brought to the robot's fixed sample rate: what
//! the CSV logs ([`crate::imu_csv`]) and the ROS 2 bags ([`crate::ros_bag`]) both become.
//!
//! Real logs come from polling loops and message queues on a host clock, so their time steps
//! jitter. What a trace is used for needs samples at a fixed rate, so an irregular trace is
//! resampled.

use super::FormatError;

/// Body angles at a fixed sample rate, starting at the first sample's time.
#[derive(Debug, Clone, PartialEq)]
pub struct ImuTrace {
    /// Roll (AngleX), rad, one value per sample.
    pub angle_x: Vec<f64>,
    /// Pitch (AngleY), rad, one value per sample.
    pub angle_y: Vec<f64>,
    /// How many timestamped samples (rows, messages) the file had.
    pub rows: usize,
    /// Whether the samples were interpolated rather than taken as they are.
    pub resampled: bool,
}

/// Most samples a trace may have, before or after resampling.
pub(crate) const MAX_SAMPLES: usize = 1_000_000;
/// The robot's sensors run at 1 Hz to 10 kHz; rates outside are a unit mistake.
const RATE_HZ: std::ops::RangeInclusive<f64> = 1.0..=10_000.0;
/// Time steps within this many seconds of 1/rate count as regular.
const STEP_TOLERANCE_S: f64 = 1e-6;

/// Refuses a robot sample rate outside 1..10000 Hz.
pub(crate) fn check_rate(sample_rate_hz: f64) -> Result<(), FormatError> {
    if RATE_HZ.contains(&sample_rate_hz) {
        Ok(())
    } else {
        Err(FormatError::whole(format!(
            "sample rate {sample_rate_hz} Hz is outside 1..10000 Hz"
        )))
    }
}

/// The error for a trace of `samples` samples, past [`MAX_SAMPLES`].
pub(crate) fn too_many(samples: usize) -> FormatError {
    FormatError::whole(format!("{samples} samples is more than {MAX_SAMPLES}"))
}

/// The trace at `sample_rate_hz` of angles sampled at `times` (s from the first sample, which
/// is at 0; strictly increasing; at least one).
///
/// If every time step is within 1e-6 s of 1/rate, the samples are taken as they are.
/// Otherwise each angle is linearly interpolated between the two samples around t_k = k/rate,
/// for k = 0..=floor(T·rate) where T is the last sample's time.
///
/// # Errors
///
/// More than 1,000,000 samples, before or after resampling.
pub(crate) fn at_rate(
    times: &[f64],
    angle_x: Vec<f64>,
    angle_y: Vec<f64>,
    sample_rate_hz: f64,
) -> Result<ImuTrace, FormatError> {
    let rows = times.len();
    let period = 1.0 / sample_rate_hz;
    if times
        .windows(2)
        .all(|w| (w[1] - w[0] - period).abs() <= STEP_TOLERANCE_S)
    {
        if rows > MAX_SAMPLES {
            return Err(too_many(rows));
        }
        return Ok(ImuTrace {
            angle_x,
            angle_y,
            rows,
            resampled: false,
        });
    }
    let samples = (times[rows - 1] * sample_rate_hz + 1e-9).floor() + 1.0;
    if samples > MAX_SAMPLES as f64 {
        return Err(too_many(samples as usize));
    }
    let samples = samples as usize;
    Ok(ImuTrace {
        angle_x: resample(times, &angle_x, samples, period),
        angle_y: resample(times, &angle_y, samples, period),
        rows,
        resampled: true,
    })
}

/// `values` (at increasing `times`, at least two) linearly interpolated at k·period.
fn resample(times: &[f64], values: &[f64], samples: usize, period: f64) -> Vec<f64> {
    let mut segment = 0;
    (0..samples)
        .map(|k| {
            let t = k as f64 * period;
            while segment + 2 < times.len() && times[segment + 1] < t {
                segment += 1;
            }
            let (t0, t1) = (times[segment], times[segment + 1]);
            let w = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
            values[segment] + (values[segment + 1] - values[segment]) * w
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn regular_steps_are_kept_and_jittery_ones_interpolated() {
        let regular = at_rate(&[0.0, 0.01, 0.02], vec![1.0, 2.0, 3.0], vec![0.0; 3], 100.0);
        assert_eq!(
            regular.unwrap(),
            ImuTrace {
                angle_x: vec![1.0, 2.0, 3.0],
                angle_y: vec![0.0; 3],
                rows: 3,
                resampled: false
            }
        );
        let jittery = at_rate(
            &[0.0, 0.02, 0.025],
            vec![0.0, 2.0, 4.0],
            vec![0.0; 3],
            100.0,
        )
        .unwrap();
        assert!(jittery.resampled);
        assert_eq!(jittery.angle_x.len(), 3);
        assert!((jittery.angle_x[1] - 1.0).abs() < 1e-12);
        assert!((jittery.angle_x[2] - 2.0).abs() < 1e-12);
    }

    proptest! {
        /// Resampling a straight line gives the line back, at every rate.
        #[test]
        fn a_straight_line_resamples_to_itself(
            steps in proptest::collection::vec(0.001..0.05f64, 1..50),
            slope in -10.0..10.0f64,
            rate in 1.0..1_000.0f64,
        ) {
            let times: Vec<f64> = std::iter::once(0.0)
                .chain(steps.iter().scan(0.0, |t, dt| { *t += dt; Some(*t) }))
                .collect();
            let line: Vec<f64> = times.iter().map(|t| slope * t).collect();
            let trace = at_rate(&times, line.clone(), line, rate).unwrap();
            let last = times[times.len() - 1];
            for (k, x) in trace.angle_x.iter().enumerate() {
                let t = if trace.resampled { (k as f64 / rate).min(last) } else { times[k] };
                prop_assert!((x - slope * t).abs() < 1e-9, "k={k}: {x} vs {}", slope * t);
            }
        }
    }
}
