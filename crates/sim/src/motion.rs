//! Keyframes to joint targets over time: the interpolation time T of the paper (Section 3.1),
//! the four executions and the target angle and velocity of every joint at any time.

use super::model::{SERVOS, STAND_INIT};
use super::{Execution, SimError};
use profeasm_core::domain::{InterpolationProfile, Keyframe, Model};
use profeasm_core::nao::{self, COUPLED_HIP_YAW_PITCH};
use std::collections::BTreeMap;

/// Number of commanded joints: one per entry of [`nao::JOINTS`] (the H21 leaves four unused).
pub(crate) const N: usize = nao::JOINTS.len();

/// A full pose: one value per entry of [`nao::JOINTS`].
pub(crate) type JointAngles = [f64; N];

/// Index of a joint name in [`nao::JOINTS`] if `model` has it.
pub(crate) fn joint_index(model: Model, name: &str) -> Option<usize> {
    nao::find_joint(model, name)?;
    nao::JOINTS.iter().position(|j| j.name == name)
}

/// Indices in [`nao::JOINTS`] of LHipYawPitch and RHipYawPitch, the one shared motor.
fn coupled_indices() -> (usize, usize) {
    let index = |name| {
        nao::JOINTS
            .iter()
            .position(|j| j.name == name)
            .expect("HipYawPitch is in the joint table")
    };
    (
        index(COUPLED_HIP_YAW_PITCH.0),
        index(COUPLED_HIP_YAW_PITCH.1),
    )
}

/// StandInit as a full pose.
pub(crate) fn stand_init_pose() -> JointAngles {
    let mut pose = [0.0; N];
    for (slot, (_, value)) in pose.iter_mut().zip(STAND_INIT) {
        *slot = value;
    }
    pose
}

/// Overlays named joint values on `pose`, clamped to the joint limits. The two HipYawPitch
/// joints are one motor: a value for either sets both, and LHipYawPitch wins when both are
/// named (it is the master in the URDF's mimic relation; docs/nao-model.md §Hip yaw-pitch).
pub(crate) fn overlay(
    model: Model,
    pose: &mut JointAngles,
    joints: &BTreeMap<String, f64>,
) -> Result<(), SimError> {
    for (name, &value) in joints {
        let i = joint_index(model, name).ok_or_else(|| SimError::UnknownJoint(name.clone()))?;
        if !value.is_finite() {
            return Err(SimError::InvalidValue(name.clone()));
        }
        let j = &nao::JOINTS[i];
        pose[i] = value.clamp(j.lower, j.upper);
    }
    let (l, r) = coupled_indices();
    if joints.contains_key(COUPLED_HIP_YAW_PITCH.0) {
        pose[r] = pose[l];
    } else if joints.contains_key(COUPLED_HIP_YAW_PITCH.1) {
        pose[l] = pose[r];
    }
    Ok(())
}

/// Peak over mean speed of the profile: the least time at a speed limit grows by this factor.
fn peak_factor(profile: InterpolationProfile) -> f64 {
    match profile {
        InterpolationProfile::Linear => 1.0,
        // s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ peaks at ds/dτ = 15/8 at τ = 1/2.
        InterpolationProfile::MinimumJerk => 15.0 / 8.0,
    }
}

/// T(from, to) for full poses: the longer of `duration_s` and the least time in which every
/// joint covers its change without exceeding `velocity_fraction` × its maximum velocity under
/// the profile.
pub(crate) fn segment_time(
    model: Model,
    from: &JointAngles,
    to: &JointAngles,
    duration_s: f64,
    velocity_fraction: f64,
    profile: InterpolationProfile,
) -> f64 {
    let mut least = 0.0f64;
    for (i, servo) in SERVOS.iter().enumerate() {
        if nao::find_joint(model, servo.name).is_none() {
            continue;
        }
        let speed = velocity_fraction * servo.max_velocity;
        least = least.max((to[i] - from[i]).abs() / speed);
    }
    duration_s.max(least * peak_factor(profile))
}

/// One move between two full poses.
#[derive(Debug, Clone)]
pub(crate) struct Move {
    /// When the move starts (s from time 0).
    pub t0: f64,
    /// When it ends: `t0` + T(from, to).
    pub t1: f64,
    /// The pose it starts from.
    pub from: JointAngles,
    /// The pose it reaches.
    pub to: JointAngles,
}

/// The targets of a whole execution, time 0 being the start of the motion.
#[derive(Debug, Clone)]
pub(crate) struct Timeline {
    /// The pose the robot is placed and settled in before time 0.
    pub start: JointAngles,
    /// The moves in order, each starting where the one before ended.
    pub segments: Vec<Move>,
    /// Where each part starts (see [`super::Trace::boundaries_s`]).
    pub boundaries_s: Vec<f64>,
    /// End of the recording: the last segment's end plus any hold.
    pub duration_s: f64,
    /// How targets move within each segment.
    pub profile: InterpolationProfile,
}

/// The start pose of an execution and the keyframes that follow it, grouped into parts.
struct Plan<'k> {
    start: JointAngles,
    /// Each part is a run of keyframes; a new part starts a new boundary.
    parts: Vec<&'k [Keyframe]>,
    hold_s: f64,
}

/// Where an execution starts and which keyframes it then plays, by the rules of the crate docs.
fn plan<'k>(
    model: Model,
    initial: &JointAngles,
    execution: &Execution<'k>,
) -> Result<Plan<'k>, SimError> {
    let nonempty = |k: &'k [Keyframe]| {
        if k.is_empty() {
            Err(SimError::NoKeyframes)
        } else {
            Ok(k)
        }
    };
    let placed = |keyframes: &[Keyframe]| -> Result<JointAngles, SimError> {
        let mut pose = *initial;
        for k in keyframes {
            overlay(model, &mut pose, &k.joints)?;
        }
        Ok(pose)
    };
    Ok(match execution {
        Execution::Single(p) => Plan {
            start: *initial,
            parts: vec![nonempty(p)?],
            hold_s: 0.0,
        },
        Execution::StartSingle(p) => {
            let p = nonempty(p)?;
            Plan {
                start: placed(&p[..1])?,
                parts: vec![&p[1..]],
                hold_s: 0.0,
            }
        }
        Execution::Interpolation { from, to } => {
            let (from, to) = (nonempty(from)?, nonempty(to)?);
            Plan {
                start: placed(from)?,
                parts: vec![&to[..1]],
                hold_s: 0.0,
            }
        }
        Execution::Sequence { primitives, hold_s } => {
            if primitives.is_empty() {
                return Err(SimError::NoKeyframes);
            }
            if !(hold_s.is_finite() && *hold_s >= 0.0) {
                return Err(SimError::InvalidValue("hold_s".into()));
            }
            let mut parts = Vec::with_capacity(2 * primitives.len());
            for (l, p) in primitives.iter().enumerate() {
                let p = nonempty(p)?;
                if l == 0 {
                    parts.push(p);
                } else {
                    // The interpolation into P_l, then the rest of P_l (its start_single).
                    parts.push(&p[..1]);
                    parts.push(&p[1..]);
                }
            }
            Plan {
                start: *initial,
                parts,
                hold_s: *hold_s,
            }
        }
    })
}

impl Timeline {
    /// The timeline of `execution` from `initial` (the robot's initial pose); every keyframe is
    /// checked and clamped as [`overlay`] does.
    pub(crate) fn new(
        model: Model,
        initial: &JointAngles,
        execution: &Execution<'_>,
        velocity_fraction: f64,
        profile: InterpolationProfile,
    ) -> Result<Timeline, SimError> {
        let plan = plan(model, initial, execution)?;
        let mut segments = Vec::new();
        let mut boundaries_s = Vec::new();
        let mut pose = plan.start;
        let mut t = 0.0;
        for part in plan.parts {
            boundaries_s.push(t);
            for k in part {
                if !(k.duration_s.is_finite() && k.duration_s >= 0.0) {
                    return Err(SimError::InvalidValue("duration_s".into()));
                }
                let mut next = pose;
                overlay(model, &mut next, &k.joints)?;
                let dt = segment_time(
                    model,
                    &pose,
                    &next,
                    k.duration_s,
                    velocity_fraction,
                    profile,
                );
                segments.push(Move {
                    t0: t,
                    t1: t + dt,
                    from: pose,
                    to: next,
                });
                t += dt;
                pose = next;
            }
        }
        if plan.hold_s > 0.0 {
            boundaries_s.push(t);
        }
        Ok(Timeline {
            start: plan.start,
            segments,
            boundaries_s,
            duration_s: t + plan.hold_s,
            profile,
        })
    }

    /// The pose commanded at the end of the motion.
    pub(crate) fn end_pose(&self) -> JointAngles {
        self.segments.last().map_or(self.start, |s| s.to)
    }

    /// Target angle and velocity of every joint at time `t` (≥ 0), with `start` replacing the
    /// timeline's nominal start pose in the first segment (the perturbed initial angles: the
    /// first move starts where the robot actually stands, as NAOqi's interpolation does).
    pub(crate) fn target(
        &self,
        t: f64,
        start: &JointAngles,
        pos: &mut JointAngles,
        vel: &mut JointAngles,
    ) {
        *vel = [0.0; N];
        let Some(index) = self.segment_at(t) else {
            *pos = if self.segments.is_empty() {
                *start
            } else {
                self.end_pose()
            };
            return;
        };
        let s = &self.segments[index];
        let from = if index == 0 { start } else { &s.from };
        let span = s.t1 - s.t0;
        if span <= 0.0 {
            *pos = s.to;
            return;
        }
        let tau = ((t - s.t0) / span).clamp(0.0, 1.0);
        let (blend, rate) = match self.profile {
            InterpolationProfile::Linear => (tau, 1.0 / span),
            InterpolationProfile::MinimumJerk => {
                let t2 = tau * tau;
                (
                    t2 * tau * (10.0 - 15.0 * tau + 6.0 * t2),
                    30.0 * t2 * (1.0 - tau) * (1.0 - tau) / span,
                )
            }
        };
        for i in 0..N {
            let d = s.to[i] - from[i];
            pos[i] = from[i] + blend * d;
            vel[i] = rate * d;
        }
    }

    /// The segment in motion at `t`, or `None` before the first or after the last.
    fn segment_at(&self, t: f64) -> Option<usize> {
        let first = self.segments.first()?;
        if t < first.t0 {
            return None;
        }
        let i = self.segments.partition_point(|s| s.t1 <= t);
        (i < self.segments.len()).then_some(i)
    }
}

/// The initial pose of a robot: StandInit overlaid with the given joints.
pub(crate) fn initial_pose(
    model: Model,
    joints: &BTreeMap<String, f64>,
) -> Result<JointAngles, SimError> {
    let mut pose = stand_init_pose();
    overlay(model, &mut pose, joints)?;
    Ok(pose)
}
