//! Importers (and one exporter) for the keyframe-motion and sensor-trace files NAO users
//! already have: Webots `.motion`, Choregraphe Python exports, Choregraphe `.xar`/`.anim`
//! timelines, body-angle CSV logs and ROS 2 bags of the inertial unit.
//!
//! Every parser is pure and synchronous: text (or a bag's bytes) in, our model out, or a [`FormatError`] that
//! says what is wrong and on which line. None of them executes or trusts the input; they are
//! stricter than the tools that wrote the files, so that a user learns about a broken file at
//! import time rather than from a robot that moves oddly.
//!
//! The Choregraphe parsers describe each joint as a curve of keys with Bézier handles and
//! share one merge of those ragged per-joint curves into keyframes (`merge_curves`): poses at
//! the sorted union of key times (within 1e-6 s = one instant), each carrying the joints whose
//! key span contains its instant; a joint outside its span is left out, i.e. it holds.
//!
//! What users see of all this (content types, fitting, errors) is in docs/formats.md.
#![warn(missing_docs)]

use std::fmt;

use profeasm_core::domain::Keyframe;

pub mod choregraphe;
pub mod fit;
pub mod imu;
pub mod imu_csv;
pub mod ros_bag;
pub mod webots;
pub mod xar;

/// One pose of an imported motion: the keyframe plus where it came from, for messages.
#[derive(Debug, Clone, PartialEq)]
pub struct Pose {
    /// The pose's name in the file (Webots) or `t=<seconds>` (Choregraphe).
    pub name: String,
    /// 1-based line in the file, 0 if none.
    pub line: usize,
    /// The pose as the rest of the service uses it.
    pub keyframe: Keyframe,
}

/// What is wrong with a file, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct FormatError {
    /// The 1-based line at fault; `None` when the file as a whole is.
    pub line: Option<usize>,
    /// What is wrong, without the line (see the `Display` impl).
    pub message: String,
}

impl FormatError {
    /// An error on a known 1-based line.
    pub(crate) fn at(line: usize, message: impl Into<String>) -> Self {
        FormatError {
            line: Some(line),
            message: message.into(),
        }
    }

    /// An error about the file as a whole.
    pub(crate) fn whole(message: impl Into<String>) -> Self {
        FormatError {
            line: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for FormatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "line {line}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for FormatError {}

/// A file that holds several motions (or IMU topics) where one is imported: none was chosen,
/// or the choice names none or several of them. `candidates` describe each, for the user to
/// pick.
#[derive(Debug, Clone, PartialEq)]
pub struct Choose<C> {
    /// What is wrong, naming the query parameter that chooses, as a sentence.
    pub message: String,
    /// Every motion of the file, in document order (their `index` counts from 1).
    pub candidates: Vec<C>,
}

/// Why a file with several motions was not imported.
#[derive(Debug, Clone, PartialEq)]
pub enum ImportError<C> {
    /// The file is malformed.
    Format(FormatError),
    /// It holds several motions and none, or not one, was chosen.
    Choose(Choose<C>),
}

impl<C> From<FormatError> for ImportError<C> {
    fn from(error: FormatError) -> Self {
        ImportError::Format(error)
    }
}

impl<C> fmt::Display for ImportError<C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ImportError::Format(error) => error.fmt(f),
            ImportError::Choose(choose) => f.write_str(&choose.message),
        }
    }
}

/// Which of `candidates` (`what`, in the plural, which `hold` what is imported; chosen by
/// `?parameter=`) `selector` picks: a 1-based index, or else the one candidate `named` accepts
/// it for; without a selector, the only one.
fn choose<C>(
    candidates: Vec<C>,
    selector: Option<&str>,
    named: impl Fn(&C, &str) -> bool,
    (what, hold, parameter): (&str, &str, &'static str),
) -> Result<(usize, Vec<C>), Choose<C>> {
    let count = candidates.len();
    let refuse = |message: String, candidates| {
        Err(Choose {
            message,
            candidates,
        })
    };
    let Some(selector) = selector else {
        return match count {
            1 => Ok((0, candidates)),
            _ => refuse(
                format!("{count} {what} {hold}; choose one with ?{parameter}= (see candidates)"),
                candidates,
            ),
        };
    };
    if let Ok(index) = selector.parse::<usize>() {
        return match index {
            1.. if index <= count => Ok((index - 1, candidates)),
            _ => refuse(
                format!("?{parameter}={index}: the file has {count} {what}, numbered from 1"),
                candidates,
            ),
        };
    }
    let named_so: Vec<usize> = (0..count)
        .filter(|&i| named(&candidates[i], selector))
        .collect();
    match named_so.as_slice() {
        [one] => Ok((*one, candidates)),
        [] => refuse(
            format!("?{parameter}={selector:?} names none of the file's {what}"),
            candidates,
        ),
        several => refuse(
            format!(
                "?{parameter}={selector:?} names {} of the file's {what}; choose by index",
                several.len()
            ),
            candidates,
        ),
    }
}

/// Times closer than this (seconds) are the same instant when curves are merged.
const SAME_INSTANT_S: f64 = 1e-6;

/// How a curve leaves a key (right handle) or arrives at it (left handle), as in ALMath.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Handle {
    /// The control point sits on the key itself.
    Linear,
    /// On a right handle: hold the key's value until the next key. On a left handle it
    /// acts like [`Handle::Linear`], since the segment's shape is then decided by its start.
    Constant,
    /// The control point is the key plus (`dt` seconds, `dv` in the joint's unit).
    Bezier { dt: f64, dv: f64 },
}

/// One key of a joint curve.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CurveKey {
    /// Time from the start of the motion (s).
    pub t: f64,
    /// The joint's value (rad; hands: open fraction).
    pub v: f64,
    /// How the curve arrives at the key.
    pub left: Handle,
    /// How the curve leaves the key.
    pub right: Handle,
    /// Where the key was written, for the pose made at its instant.
    pub line: usize,
}

/// One joint's keys, in strictly increasing time.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Curve {
    /// The NAOqi joint name.
    pub joint: String,
    /// The keys, times strictly increasing.
    pub keys: Vec<CurveKey>,
}

impl Curve {
    /// Checks that key times strictly increase, naming the first key that does not.
    pub(crate) fn new(joint: String, keys: Vec<CurveKey>) -> Result<Self, FormatError> {
        if let Some(pair) = keys.windows(2).find(|pair| pair[1].t <= pair[0].t) {
            return Err(FormatError::at(
                pair[1].line,
                format!("{joint}: key time {} is not after {}", pair[1].t, pair[0].t),
            ));
        }
        Ok(Curve { joint, keys })
    }

    /// The joint's value at `t`, or `None` outside its first..last key (the joint holds).
    fn value_at(&self, t: f64) -> Option<f64> {
        let first = self.keys.first()?;
        let last = self.keys.last()?;
        if t < first.t - SAME_INSTANT_S || t > last.t + SAME_INSTANT_S {
            return None;
        }
        let next = self.keys.partition_point(|k| k.t < t - SAME_INSTANT_S);
        let end = self.keys.get(next)?;
        if (end.t - t).abs() <= SAME_INSTANT_S {
            return Some(end.v);
        }
        let start = self.keys.get(next.checked_sub(1)?)?;
        Some(segment_value(start, end, t))
    }
}

/// Value at `t` (strictly inside the segment) of the 2-D cubic Bézier from key `a` to key `b`:
/// P0 = a, P1 = a + a's right handle, P2 = b + b's left handle, P3 = b. Handle times are
/// clamped into the segment, which keeps x(s) monotone, so x(s) = t has one solution; it is
/// found by bisection on s to 1e-12.
fn segment_value(a: &CurveKey, b: &CurveKey, t: f64) -> f64 {
    let span = b.t - a.t;
    let (x1, y1) = match a.right {
        Handle::Constant => return a.v,
        Handle::Linear => (0.0, a.v),
        Handle::Bezier { dt, dv } => (dt.max(0.0).min(span), a.v + dv),
    };
    let (x2, y2) = match b.left {
        Handle::Linear | Handle::Constant => (span, b.v),
        Handle::Bezier { dt, dv } => (span + dt.min(0.0).max(-span), b.v + dv),
    };
    let x = t - a.t;
    if x1 == 0.0 && y1 == a.v && x2 == span && y2 == b.v {
        // Both control points on their keys: the curve is the straight line.
        return a.v + (b.v - a.v) * (x / span);
    }
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    while hi - lo > 1e-12 {
        let mid = 0.5 * (lo + hi);
        if cubic(0.0, x1, x2, span, mid) < x {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    cubic(a.v, y1, y2, b.v, 0.5 * (lo + hi))
}

/// One coordinate of a cubic Bézier at parameter `s`.
fn cubic(p0: f64, p1: f64, p2: f64, p3: f64, s: f64) -> f64 {
    let r = 1.0 - s;
    r * r * r * p0 + 3.0 * r * r * s * p1 + 3.0 * r * s * s * p2 + s * s * s * p3
}

/// Most joints a merged file may have (a NAO has 26; more is not a motion for our robots).
const MAX_CURVES: usize = 256;
/// Most keyframes a merge may give, the most a primitive may have. Checked before merging,
/// whose work grows with instants × joints.
const MAX_INSTANTS: usize = 10_000;

/// Turns per-joint curves with their own key times into keyframes.
///
/// The keyframe instants are the sorted union of all key times (times within 1e-6 s are one
/// instant). Keyframe k lasts t_k − t_{k−1} (the first lasts t_0) and carries every joint
/// whose key span contains t_k, valued by its curve; a joint outside its span is left out,
/// which in our model means it holds its previous target. Poses are named `t=<seconds>`.
pub(crate) fn merge_curves(curves: &[Curve]) -> Result<Vec<Pose>, FormatError> {
    if curves.len() > MAX_CURVES {
        return Err(FormatError::whole(format!(
            "{} joints; at most {MAX_CURVES} can be imported",
            curves.len()
        )));
    }
    let mut instants: Vec<(f64, usize)> = curves
        .iter()
        .flat_map(|c| c.keys.iter().map(|k| (k.t, k.line)))
        .collect();
    instants.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    instants.dedup_by(|later, kept| later.0 - kept.0 <= SAME_INSTANT_S);
    if instants.len() > MAX_INSTANTS {
        return Err(FormatError::whole(format!(
            "{} distinct key times; a primitive has at most {MAX_INSTANTS} keyframes",
            instants.len()
        )));
    }
    let mut previous = 0.0;
    let poses = instants
        .into_iter()
        .map(|(t, line)| {
            let joints = curves
                .iter()
                .filter_map(|c| c.value_at(t).map(|v| (c.joint.clone(), v)))
                .collect();
            let duration_s = t - previous;
            previous = t;
            Pose {
                name: format!("t={}", (t * 1e6).round() / 1e6),
                line,
                keyframe: Keyframe { duration_s, joints },
            }
        })
        .collect();
    Ok(poses)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(t: f64, v: f64, left: Handle, right: Handle) -> CurveKey {
        CurveKey {
            t,
            v,
            left,
            right,
            line: 1,
        }
    }

    #[test]
    fn error_display_names_the_line() {
        assert_eq!(FormatError::at(7, "bad").to_string(), "line 7: bad");
        assert_eq!(FormatError::whole("bad").to_string(), "bad");
    }

    /// The segment from (0, 0) to (`end`, `v`) with a right handle on the first key and a left
    /// handle on the second, valued at `t`.
    fn segment_at(end: f64, v: f64, right: Handle, left: Handle, t: f64) -> f64 {
        segment_value(
            &key(0.0, 0.0, Handle::Linear, right),
            &key(end, v, left, Handle::Linear),
            t,
        )
    }

    #[test]
    fn bezier_segment_matches_hand_computation() {
        // P0=(0,0) P1=(1,3) P2=(2,3) P3=(3,0): x(s)=3s, so at t=1.5, s=0.5 and
        // y = 3*0.25*0.5*3 + 3*0.5*0.25*3 = 2.25.
        let right = Handle::Bezier { dt: 1.0, dv: 3.0 };
        let left = Handle::Bezier { dt: -1.0, dv: 3.0 };
        assert!((segment_at(3.0, 0.0, right, left, 1.5) - 2.25).abs() < 1e-9);
    }

    #[test]
    fn handle_times_are_clamped_into_the_segment() {
        // Handles far outside the segment behave like handles at its ends: still monotone.
        let right = Handle::Bezier { dt: 50.0, dv: 0.0 };
        let left = Handle::Bezier { dt: -50.0, dv: 0.0 };
        let samples: Vec<f64> = (1..10)
            .map(|i| segment_at(1.0, 1.0, right, left, i as f64 / 10.0))
            .collect();
        assert!(samples.windows(2).all(|w| w[0] <= w[1]));
        assert_eq!(segment_at(1.0, 1.0, Handle::Constant, left, 0.9), 0.0);
    }

    #[test]
    fn merge_unions_instants_and_omits_joints_outside_their_span() {
        let lin = |t, v| key(t, v, Handle::Linear, Handle::Linear);
        let curves = [
            Curve::new("A".into(), vec![lin(0.5, 0.0), lin(1.5, 1.0)]).unwrap(),
            Curve::new(
                "B".into(),
                vec![lin(1.0, 2.0), lin(1.0000004, 9.0), lin(2.0, 3.0)],
            )
            .unwrap(),
        ];
        let poses = merge_curves(&curves).unwrap();
        let names: Vec<&str> = poses.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["t=0.5", "t=1", "t=1.5", "t=2"]);
        let durations: Vec<f64> = poses.iter().map(|p| p.keyframe.duration_s).collect();
        assert_eq!(durations, [0.5, 0.5, 0.5, 0.5]);
        assert_eq!(poses[0].keyframe.joints.get("B"), None);
        assert_eq!(poses[1].keyframe.joints["A"], 0.5);
        assert_eq!(poses[1].keyframe.joints["B"], 2.0);
        assert_eq!(poses[3].keyframe.joints.get("A"), None);
    }

    #[test]
    fn curve_refuses_non_increasing_times() {
        let lin = |t| key(t, 0.0, Handle::Linear, Handle::Linear);
        let err = Curve::new("A".into(), vec![lin(1.0), lin(1.0)]).unwrap_err();
        assert_eq!(err.line, Some(1));
    }
}
