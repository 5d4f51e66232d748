//! Keyframes shared by the simulator's tests and its benchmark.

use profeasm_core::domain::Keyframe;

/// A keyframe; a name without an L/R prefix (other than Head…) sets both sides.
pub fn pose(duration_s: f64, parts: &[(&str, f64)]) -> Keyframe {
    let mut joints = std::collections::BTreeMap::new();
    for (name, v) in parts {
        if name.starts_with('L') || name.starts_with('R') || name.starts_with("Head") {
            joints.insert(name.to_string(), *v);
        } else {
            joints.insert(format!("L{name}"), *v);
            joints.insert(format!("R{name}"), *v);
        }
    }
    Keyframe { duration_s, joints }
}

/// Straight knees, then the hips swung from −0.45 to −1.5 rad at full speed and back up:
/// the upper body's momentum throws the robot forward.
pub fn hip_whip() -> Vec<Keyframe> {
    vec![
        pose(
            1.0,
            &[("HipPitch", -0.45), ("KneePitch", 0.0), ("AnklePitch", 0.0)],
        ),
        pose(0.0, &[("HipPitch", -1.5)]),
        pose(0.0, &[("HipPitch", 0.0)]),
    ]
}

/// Ankles pitched up with straight knees: the robot tips over backwards.
pub fn lean_back() -> Vec<Keyframe> {
    vec![pose(
        0.5,
        &[("AnklePitch", 0.5), ("HipPitch", 0.2), ("KneePitch", 0.0)],
    )]
}

/// A gentle left-arm wave that never threatens the balance.
pub fn arm_wave() -> Vec<Keyframe> {
    vec![
        pose(0.6, &[("LShoulderPitch", -1.0), ("LShoulderRoll", 0.6)]),
        pose(0.4, &[("LElbowRoll", -0.4)]),
        pose(0.4, &[("LElbowRoll", -1.3)]),
        pose(0.4, &[("LElbowRoll", -0.4)]),
        pose(0.4, &[("LElbowRoll", -1.3)]),
        pose(
            0.6,
            &[
                ("LShoulderPitch", 1.4),
                ("LShoulderRoll", 0.3),
                ("LElbowRoll", -1.01),
            ],
        ),
    ]
}
