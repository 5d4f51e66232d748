//! The NAO V4.0 joint table: names as NAOqi spells them and position limits in radians
//! (hands: open fraction 0..1).
//!
//! The values are the NAO V4 H25/H21 reference figures (Aldebaran documentation and the ROS
//! nao_description URDF), tabulated with their left/right differences in docs/nao-model.md
//! §Joints. The H21 has the same joints and limits minus the wrist yaws and hands.

use crate::domain::Model;

/// One entry of the joint table: a commanded joint and its position range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Joint {
    /// The name as NAOqi and Choregraphe spell it, e.g. `LHipPitch`.
    pub name: &'static str,
    /// Lowest position (rad; hands: open fraction).
    pub lower: f64,
    /// Highest position (rad; hands: open fraction).
    pub upper: f64,
    /// Absent on the H21, whose hands are rigid.
    pub h25_only: bool,
}

/// A joint both models have.
const fn joint(name: &'static str, lower: f64, upper: f64) -> Joint {
    Joint {
        name,
        lower,
        upper,
        h25_only: false,
    }
}

/// A joint only the H25 has (wrist yaws and hands).
const fn h25_joint(name: &'static str, lower: f64, upper: f64) -> Joint {
    Joint {
        name,
        lower,
        upper,
        h25_only: true,
    }
}

/// Every joint of the H25: head, left arm, right arm, left leg, right leg.
/// Other tables indexed by joint (the simulator's servos and StandInit) follow this order.
pub const JOINTS: [Joint; 26] = [
    joint("HeadYaw", -2.08567, 2.08567),
    joint("HeadPitch", -0.671952, 0.514872),
    joint("LShoulderPitch", -2.08567, 2.08567),
    joint("LShoulderRoll", -0.314159, 1.32645),
    joint("LElbowYaw", -2.08567, 2.08567),
    joint("LElbowRoll", -1.54462, -0.0349066),
    h25_joint("LWristYaw", -1.82387, 1.82387),
    h25_joint("LHand", 0.0, 1.0),
    joint("RShoulderPitch", -2.08567, 2.08567),
    joint("RShoulderRoll", -1.32645, 0.314159),
    joint("RElbowYaw", -2.08567, 2.08567),
    joint("RElbowRoll", 0.0349066, 1.54462),
    h25_joint("RWristYaw", -1.82387, 1.82387),
    h25_joint("RHand", 0.0, 1.0),
    joint("LHipYawPitch", -1.14529, 0.740718),
    joint("LHipRoll", -0.379435, 0.79046),
    joint("LHipPitch", -1.53589, 0.48398),
    joint("LKneePitch", -0.0923279, 2.11255),
    joint("LAnklePitch", -1.18944, 0.922581),
    joint("LAnkleRoll", -0.397761, 0.768992),
    joint("RHipYawPitch", -1.14529, 0.740718),
    joint("RHipRoll", -0.79046, 0.379435),
    joint("RHipPitch", -1.53589, 0.48398),
    joint("RKneePitch", -0.0923279, 2.11255),
    joint("RAnklePitch", -1.1863, 0.932006),
    joint("RAnkleRoll", -0.768992, 0.397761),
];

/// LHipYawPitch and RHipYawPitch are one motor on the real robot: a keyframe may name either,
/// but naming both with different angles asks for the impossible.
pub const COUPLED_HIP_YAW_PITCH: (&str, &str) = ("LHipYawPitch", "RHipYawPitch");

/// The joints of a model, or `None` for `other`, whose joints the service does not know.
pub fn joints(model: Model) -> Option<impl Iterator<Item = &'static Joint>> {
    let h25 = match model {
        Model::NaoH25 => true,
        Model::NaoH21 => false,
        Model::Other => return None,
    };
    Some(JOINTS.iter().filter(move |j| h25 || !j.h25_only))
}

/// The joint of `model` called `name`; `None` if the model has no such joint (or is `other`).
pub fn find_joint(model: Model, name: &str) -> Option<&'static Joint> {
    joints(model)?.find(|j| j.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn h25_has_26_joint_entries_and_h21_22() {
        // 25 actuators on the H25: the two HipYawPitch entries are one motor.
        assert_eq!(joints(Model::NaoH25).unwrap().count(), 26);
        assert_eq!(joints(Model::NaoH21).unwrap().count(), 22);
        assert!(find_joint(Model::NaoH21, "LWristYaw").is_none());
        assert!(find_joint(Model::NaoH21, "HeadPitch").is_some());
        assert!(joints(Model::Other).is_none());
    }

    #[test]
    fn every_range_is_proper_and_right_side_mirrors_left_for_arms() {
        for j in JOINTS {
            assert!(j.lower < j.upper, "{}", j.name);
        }
        let left = find_joint(Model::NaoH25, "LShoulderRoll").unwrap();
        let right = find_joint(Model::NaoH25, "RShoulderRoll").unwrap();
        assert_eq!((left.lower, left.upper), (-right.upper, -right.lower));
    }
}
