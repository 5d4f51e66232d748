//! Fitting imported poses to a robot model: real files name joints the model lacks and go
//! slightly past its limits, so an import keeps what the model can play and says exactly what
//! it changed, instead of refusing a file a choreographer cannot easily edit.

use super::Pose;
use profeasm_core::domain::{Keyframe, Model, Name};
use profeasm_core::nao;
use serde::Serialize;

/// How far past a joint's limit an angle is still taken as at the limit: set to it without
/// being listed as a clamp. Files that store the limit itself in degrees, or with fewer
/// digits than the limit table, land up to about 1.3e-7 rad off it.
pub const LIMIT_TOLERANCE_RAD: f64 = 1e-6;

/// Why an imported angle was changed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ClampReason {
    /// Past the joint's position limits on the model: set to the nearest limit.
    JointLimit,
    /// RHipYawPitch disagreed with LHipYawPitch, which is the same motor and drives it.
    HipYawPitchCoupling,
}

/// One changed angle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Clamp {
    /// Index of the pose (keyframe) in the file, from 0.
    pub pose: usize,
    /// The pose's name ([`Pose::name`]).
    pub pose_name: String,
    /// The joint whose angle changed.
    pub joint: String,
    /// The angle in the file.
    pub from: f64,
    /// The angle imported.
    pub to: f64,
    /// Why it changed.
    pub reason: ClampReason,
}

/// An import fitted to a model: what to store, and what fitting changed.
#[derive(Debug, Clone, PartialEq)]
pub struct Fitted {
    /// The poses' keyframes, in file order, as the model can play them.
    pub keyframes: Vec<Keyframe>,
    /// Every angle fitting changed, in pose order.
    pub clamps: Vec<Clamp>,
    /// NAO joints the model does not have (the H21's wrists and hands), left out of every
    /// keyframe, each named once.
    pub dropped_joints: Vec<String>,
}

/// Fits poses to `model`, or names every joint that is no joint of a NAO at all (for model
/// `other`: every column that is not a valid name).
///
/// # Errors
///
/// The unknown joint names, each once, in the order they first appear.
pub fn fit(model: Model, poses: Vec<Pose>) -> Result<Fitted, Vec<String>> {
    let mut unknown: Vec<String> = Vec::new();
    let mut dropped: Vec<String> = Vec::new();
    let mut clamps = Vec::new();
    let mut keyframes = Vec::with_capacity(poses.len());
    for (index, pose) in poses.into_iter().enumerate() {
        let mut keyframe = pose.keyframe;
        let mut clamp = |joint: &str, from: f64, to: f64, reason| {
            clamps.push(Clamp {
                pose: index,
                pose_name: pose.name.clone(),
                joint: joint.to_owned(),
                from,
                to,
                reason,
            })
        };
        keyframe.joints.retain(|joint, angle| {
            let known_to_nao = nao::JOINTS.iter().any(|j| j.name == joint);
            match (model, nao::find_joint(model, joint)) {
                (Model::Other, _) => {
                    if Name::try_from(joint.clone()).is_err() {
                        note_once(&mut unknown, joint);
                    }
                    true
                }
                (_, Some(limits)) => {
                    let clamped = angle.clamp(limits.lower, limits.upper);
                    if (clamped - *angle).abs() > LIMIT_TOLERANCE_RAD {
                        clamp(joint, *angle, clamped, ClampReason::JointLimit);
                    }
                    *angle = clamped;
                    true
                }
                (_, None) if known_to_nao => {
                    note_once(&mut dropped, joint);
                    false
                }
                (_, None) => {
                    note_once(&mut unknown, joint);
                    false
                }
            }
        });
        let (left, right) = nao::COUPLED_HIP_YAW_PITCH;
        if model != Model::Other
            && let Some(&l) = keyframe.joints.get(left)
            && let Some(r) = keyframe.joints.get_mut(right)
            && l != *r
        {
            clamp(right, *r, l, ClampReason::HipYawPitchCoupling);
            *r = l;
        }
        keyframes.push(keyframe);
    }
    if unknown.is_empty() {
        Ok(Fitted {
            keyframes,
            clamps,
            dropped_joints: dropped,
        })
    } else {
        Err(unknown)
    }
}

/// Adds `name` to `names` unless it is there already (keeps first-seen order).
fn note_once(names: &mut Vec<String>, name: &str) {
    if !names.iter().any(|n| n == name) {
        names.push(name.to_owned());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(name: &str, joints: &[(&str, f64)]) -> Pose {
        Pose {
            name: name.into(),
            line: 0,
            keyframe: Keyframe {
                duration_s: 0.04,
                joints: joints.iter().map(|(j, a)| (j.to_string(), *a)).collect(),
            },
        }
    }

    #[test]
    fn angles_past_the_limits_are_clamped_and_listed() {
        let fitted = fit(
            Model::NaoH25,
            vec![
                pose("P1", &[("HeadPitch", 0.6), ("HeadYaw", 0.1)]),
                pose("P2", &[("LElbowRoll", 0.0)]),
            ],
        )
        .unwrap();
        assert_eq!(fitted.keyframes[0].joints["HeadPitch"], 0.514872);
        assert_eq!(fitted.keyframes[0].joints["HeadYaw"], 0.1);
        assert_eq!(fitted.keyframes[1].joints["LElbowRoll"], -0.0349066);
        let listed: Vec<_> = fitted
            .clamps
            .iter()
            .map(|c| (c.pose, c.pose_name.as_str(), c.joint.as_str(), c.from, c.to))
            .collect();
        assert_eq!(
            listed,
            [
                (0, "P1", "HeadPitch", 0.6, 0.514872),
                (1, "P2", "LElbowRoll", 0.0, -0.0349066)
            ]
        );
        assert!(
            fitted
                .clamps
                .iter()
                .all(|c| c.reason == ClampReason::JointLimit)
        );
    }

    #[test]
    fn angles_a_rounding_past_a_limit_are_set_to_it_unlisted() {
        // HeadPitch's upper limit, 29.5°, is 0.514872 rad in the table: 1.3e-7 below 29.5° in rad.
        let in_degrees = 29.5f64.to_radians();
        let fitted = fit(
            Model::NaoH25,
            vec![pose(
                "P",
                &[("HeadPitch", in_degrees), ("HeadYaw", 2.08567 + 2e-6)],
            )],
        )
        .unwrap();
        assert_eq!(fitted.keyframes[0].joints["HeadPitch"], 0.514872);
        assert_eq!(fitted.keyframes[0].joints["HeadYaw"], 2.08567);
        let listed: Vec<&str> = fitted.clamps.iter().map(|c| c.joint.as_str()).collect();
        assert_eq!(listed, ["HeadYaw"], "2e-6 rad past is a clamp, 1e-7 is not");
    }

    #[test]
    fn the_right_hip_follows_the_left_one() {
        let fitted = fit(
            Model::NaoH25,
            vec![pose("P", &[("LHipYawPitch", -0.2), ("RHipYawPitch", -0.1)])],
        )
        .unwrap();
        assert_eq!(fitted.keyframes[0].joints["RHipYawPitch"], -0.2);
        assert_eq!(fitted.clamps[0].reason, ClampReason::HipYawPitchCoupling);
        assert_eq!((fitted.clamps[0].from, fitted.clamps[0].to), (-0.1, -0.2));
    }

    #[test]
    fn joints_the_model_lacks_are_dropped_and_unknown_ones_refused() {
        let fitted = fit(
            Model::NaoH21,
            vec![
                pose("P1", &[("LHand", 0.5), ("HeadYaw", 0.1)]),
                pose("P2", &[("LHand", 0.7), ("LWristYaw", 0.2)]),
            ],
        )
        .unwrap();
        assert_eq!(fitted.dropped_joints, ["LHand", "LWristYaw"]);
        assert_eq!(fitted.keyframes[1].joints.len(), 0);
        assert_eq!(
            fit(
                Model::NaoH25,
                vec![pose("P", &[("Tail", 1.0), ("HeadYaw", 0.0), ("Wing", 1.0)])]
            ),
            Err(vec!["Tail".to_string(), "Wing".to_string()])
        );
        assert!(fit(Model::Other, vec![pose("P", &[("Tail", 9.0)])]).is_ok());
        assert!(fit(Model::Other, vec![pose("P", &[("a b", 9.0)])]).is_err());
    }
}
