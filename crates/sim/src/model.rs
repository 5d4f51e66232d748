//! Our description of NAO V4.0 as rigid links: masses, centres of mass, inertias, joint
//! origins and axes, servo speed and torque limits, and the simple collision shapes.
//!
//! docs/nao-model.md describes this model and where its numbers come from; the sections it
//! cites below are that page's:
//! - links, joints, axes, masses, CoMs and inertias: §Joints and §Links (the NAO V4 H25/H21
//!   reference figures, i.e. the ROS nao_description URDF of Aldebaran's model `NaoH25V40`);
//! - the H21's rigid hand: §Links (Aldebaran's H21 masses; its inertia about the CoM derived by
//!   the parallel-axis theorem);
//! - velocity and torque limits: the URDF's per-joint values, §Joints and §Motors;
//! - collision primitives: B-Human's H21 scene, §Collision shapes, and the sole box of §Sole;
//! - position limits: [`profeasm_core::nao::JOINTS`] (same source, not repeated here).
//!
//! The right side is the mirror image of the left (y → −y for origins and CoMs, ixy and iyz
//! change sign; §Mirroring): the URDF copied the left masses and CoMs to the right but kept
//! right-side inertias derived from older asymmetric values. Joint axes are the URDF's own for
//! each side (the right roll joints keep +X, with mirrored limits).
//!
//! Simplifications, chosen for speed and documented in the crate docs (`lib.rs`) and §Hands:
//! - the hand (H25: `l_wrist`/`r_wrist`, moved by WristYaw, plus the 2 mg finger dummies moved by
//!   LHand/RHand; H21: the rigid hand) is welded into the forearm. WristYaw and the hands are
//!   still commanded (they count for interpolation times) but do not move a body: the H25 wrist's
//!   CoM lies 3.2 mm from the WristYaw axis, so turning it moves at most 0.19 kg by 6.4 mm.

use profeasm_core::domain::Model;

/// A link of the kinematic tree and the joint that moves it relative to its parent.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LinkSpec {
    /// URDF link name.
    pub name: &'static str,
    /// Index of the parent in the link table; `None` for the torso (the floating root).
    pub parent: Option<usize>,
    /// NAOqi joint name moving this link, from [`profeasm_core::nao::JOINTS`].
    pub joint: &'static str,
    /// Joint origin in the parent link's frame (m). All link frames are parallel to the torso
    /// at q = 0 (docs/nao-model.md §Frames), so this is also where the child frame sits at q = 0.
    pub origin: [f64; 3],
    /// Joint axis, the same in parent and child frame at q = 0.
    pub axis: [f64; 3],
    /// The link's mass properties.
    pub inertial: Inertial,
    /// Its collision primitives (none for the small intermediate links).
    pub shapes: &'static [Shape],
}

/// Mass (kg), CoM in the link frame (m), inertia about the CoM with axes parallel to the link
/// frame: ixx, iyy, izz, ixy, ixz, iyz (kg·m², tensor entries as in the URDF).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Inertial {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the link frame (m).
    pub com: [f64; 3],
    /// ixx, iyy, izz, ixy, ixz, iyz about the CoM (kg·m²).
    pub inertia: [f64; 6],
}

/// A collision primitive in the link frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Shape {
    /// Box with half extents, centred at `center`.
    Cuboid {
        /// Half extents along x, y, z (m).
        half: [f64; 3],
        /// Centre in the link frame (m).
        center: [f64; 3],
    },
    /// Capsule between two points with a radius.
    Capsule {
        /// One end of the segment (m).
        a: [f64; 3],
        /// The other end (m).
        b: [f64; 3],
        /// Radius around the segment (m).
        radius: f64,
    },
    /// Sphere.
    Ball {
        /// Centre in the link frame (m).
        center: [f64; 3],
        /// Radius (m).
        radius: f64,
    },
}

/// Servo data of one commanded joint: maximum velocity (rad/s; hands: open fraction/s) and the
/// torque limit (N·m), the URDF's per-joint figures (docs/nao-model.md §Joints, §Motors).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ServoSpec {
    /// The joint, as in [`profeasm_core::nao::JOINTS`].
    pub name: &'static str,
    /// Maximum velocity (rad/s; hands: open fraction per s).
    pub max_velocity: f64,
    /// Torque limit (N·m).
    pub effort: f64,
}

const fn servo(name: &'static str, max_velocity: f64, effort: f64) -> ServoSpec {
    ServoSpec {
        name,
        max_velocity,
        effort,
    }
}

/// One entry per joint in [`profeasm_core::nao::JOINTS`] (docs/nao-model.md §Joints, columns
/// "max vel" and "effort").
pub(crate) const SERVOS: [ServoSpec; 26] = [
    servo("HeadYaw", 8.26797, 1.547),
    servo("HeadPitch", 7.19407, 1.532),
    servo("LShoulderPitch", 8.26797, 1.329),
    servo("LShoulderRoll", 7.19407, 1.7835),
    servo("LElbowYaw", 8.26797, 1.547),
    servo("LElbowRoll", 7.19407, 1.532),
    servo("LWristYaw", 24.6229, 0.4075),
    servo("LHand", 8.33, 0.292),
    servo("RShoulderPitch", 8.26797, 1.329),
    servo("RShoulderRoll", 7.19407, 1.783),
    servo("RElbowYaw", 8.26797, 1.547),
    servo("RElbowRoll", 7.19407, 1.532),
    servo("RWristYaw", 24.6229, 0.4075),
    servo("RHand", 8.33, 0.292),
    servo("LHipYawPitch", 4.16174, 3.348),
    servo("LHipRoll", 4.16174, 3.348),
    servo("LHipPitch", 6.40239, 3.023),
    servo("LKneePitch", 6.40239, 3.023),
    servo("LAnklePitch", 6.40239, 3.023),
    servo("LAnkleRoll", 4.16174, 3.348),
    servo("RHipYawPitch", 4.16174, 3.348),
    servo("RHipRoll", 4.16174, 3.348),
    servo("RHipPitch", 6.40239, 3.0226),
    servo("RKneePitch", 6.40239, 3.0226),
    servo("RAnklePitch", 6.40239, 3.0226),
    servo("RAnkleRoll", 4.16174, 3.348),
];

/// The X axis (the legs' roll joints and the elbow yaws).
const X: [f64; 3] = [1.0, 0.0, 0.0];
/// The Y axis (pitch joints).
const Y: [f64; 3] = [0.0, 1.0, 0.0];
/// The Z axis (HeadYaw and the arms' roll joints).
const Z: [f64; 3] = [0.0, 0.0, 1.0];
/// The origin, and the torso's (absent) axis.
const O: [f64; 3] = [0.0, 0.0, 0.0];

const fn inertial(mass: f64, com: [f64; 3], inertia: [f64; 6]) -> Inertial {
    Inertial { mass, com, inertia }
}

// --- Inertials, docs/nao-model.md §Links (left side; the right side mirrors them) ---
const TORSO: Inertial = inertial(
    1.04956,
    [-0.00413, 0.0, 0.04342],
    [
        0.00308361,
        0.0028835,
        0.0015924,
        1.43116e-05,
        -3.30211e-05,
        -2.70793e-05,
    ],
);
const NECK: Inertial = inertial(
    0.06442,
    [-1e-05, 0.0, -0.02742],
    [
        2.65584e-05,
        2.75654e-05,
        5.53372e-06,
        1.57e-09,
        0.0,
        -5.295e-08,
    ],
);
const HEAD: Inertial = inertial(
    0.60533,
    [-0.00112, 0.0, 0.05258],
    [
        0.000957766,
        0.000816836,
        0.000984976,
        8.78814e-06,
        5.33702e-06,
        -2.99579e-05,
    ],
);
const SHOULDER: Inertial = inertial(
    0.07504,
    [-0.00165, -0.02663, 0.00014],
    [
        3.10677e-05,
        1.39498e-05,
        3.30001e-05,
        1.2692e-06,
        6.04576e-09,
        -2.99484e-07,
    ],
);
const BICEP: Inertial = inertial(
    0.15777,
    [0.02455, 0.00563, 0.0033],
    [
        8.7181e-05,
        0.000274712,
        0.000241812,
        -2.53381e-05,
        -1.4213e-05,
        4.71439e-07,
    ],
);
const ELBOW: Inertial = inertial(
    0.06483,
    [-0.02744, 0.0, -0.00014],
    [
        5.59588e-06,
        2.66179e-05,
        2.76294e-05,
        4.21e-09,
        2.92241e-07,
        -1.84e-09,
    ],
);
const FOREARM: Inertial = inertial(
    0.07761,
    [0.02556, 0.00281, 0.00076],
    [
        2.46746e-05,
        3.83837e-05,
        3.59708e-05,
        3.23152e-06,
        1.58221e-06,
        1.39194e-07,
    ],
);
/// H25 `l_wrist` (moved by LWristYaw), frame at (0.05595, 0, 0) in the forearm frame.
const WRIST_H25: Inertial = inertial(
    0.18533,
    [0.03434, -0.00088, 0.00308],
    [
        6.86477e-05,
        0.000135756,
        0.000133228,
        1.15465e-07,
        -2.87254e-06,
        2.67539e-06,
    ],
);
/// Where the H25 wrist's frame (the WristYaw origin) sits in the forearm frame.
const WRIST_H25_ORIGIN: [f64; 3] = [0.05595, 0.0, 0.0];
/// H21 rigid hand, CoM from the ElbowRoll origin; inertia about the CoM (docs/nao-model.md
/// §Links, derived by the parallel-axis theorem).
const HAND_H21: Inertial = inertial(
    0.18405,
    [0.06530, 0.00114, 0.00051],
    [
        7.7817e-5, 3.3599e-4, 3.3710e-4, 1.367e-6, 1.357e-5, -4.39e-7,
    ],
);
const PELVIS: Inertial = inertial(
    0.06981,
    [-0.00781, -0.01114, 0.02661],
    [
        2.3407e-05,
        4.76355e-05,
        4.97021e-05,
        1.07922e-06,
        -1.76003e-06,
        2.76058e-06,
    ],
);
const HIP: Inertial = inertial(
    0.13053,
    [-0.01549, 0.00029, -0.00515],
    [
        2.41106e-05,
        6.34892e-05,
        5.67694e-05,
        -6.08684e-07,
        6.33119e-06,
        -1.99137e-07,
    ],
);
const THIGH: Inertial = inertial(
    0.38968,
    [0.00138, 0.00221, -0.05373],
    [
        0.000509844,
        0.000465358,
        0.000301098,
        2.11296e-06,
        5.64129e-05,
        -7.91029e-06,
    ],
);
const TIBIA: Inertial = inertial(
    0.29142,
    [0.00453, 0.00225, -0.04936],
    [
        0.000470586,
        0.000412654,
        0.000185772,
        3.60392e-06,
        -2.86648e-05,
        7.13013e-06,
    ],
);
const ANKLE_PITCH: Inertial = inertial(
    0.13416,
    [0.00045, 0.00029, 0.00685],
    [
        3.22034e-05,
        6.7943e-05,
        5.48269e-05,
        -8.83212e-09,
        4.27549e-06,
        2.84849e-07,
    ],
);
const FOOT: Inertial = inertial(
    0.16184,
    [0.02542, 0.0033, -0.03239],
    [
        9.78911e-05,
        0.000369977,
        0.000419417,
        7.88039e-06,
        6.1279e-06,
        1.44233e-06,
    ],
);

// --- Collision shapes (link frames, left side), docs/nao-model.md §Collision shapes ---
/// B-Human torso box 0.100 × 0.120 × 0.190 at z +0.020.
const TORSO_SHAPES: &[Shape] = &[Shape::Cuboid {
    half: [0.05, 0.06, 0.095],
    center: [0.0, 0.0, 0.02],
}];
/// B-Human head sphere r 0.062 at z +0.055.
const HEAD_SHAPES: &[Shape] = &[Shape::Ball {
    center: [0.0, 0.0, 0.055],
    radius: 0.062,
}];
/// B-Human upper arm box 0.140 long at x +0.025, 0.050 thick, as a capsule of the same
/// reach (x −0.045 … +0.095) and radius 0.025.
const BICEP_SHAPES: &[Shape] = &[Shape::Capsule {
    a: [-0.02, 0.0, 0.0],
    b: [0.07, 0.0, 0.0],
    radius: 0.025,
}];
/// B-Human lower arm box 0.145 long at x +0.070, as a capsule over x −0.0025 … 0.1425.
const FOREARM_SHAPES: &[Shape] = &[Shape::Capsule {
    a: [0.0225, 0.0, 0.0],
    b: [0.1175, 0.0, 0.0],
    radius: 0.025,
}];
/// B-Human hip sphere r 0.055 at z −0.010 on the HipRoll body.
const HIP_SHAPES: &[Shape] = &[Shape::Ball {
    center: [0.0, 0.0, -0.01],
    radius: 0.055,
}];
/// B-Human thigh box 0.070 × 0.070 × 0.090 at z −0.050.
const THIGH_SHAPES: &[Shape] = &[Shape::Cuboid {
    half: [0.035, 0.035, 0.045],
    center: [0.0, 0.0, -0.05],
}];
/// B-Human tibia box 0.070 × 0.070 × 0.090 at z −0.051375.
const TIBIA_SHAPES: &[Shape] = &[Shape::Cuboid {
    half: [0.035, 0.035, 0.045],
    center: [0.0, 0.0, -0.051375],
}];
/// The left sole box (docs/nao-model.md §Sole): half extents (0.075, 0.040, 0.010) at
/// (0.020, 0.004, −0.0352) from the ankle-roll joint; bottom face 0.0452 below the ankle,
/// heel at x −0.055, toe at +0.095.
const FOOT_SHAPES: &[Shape] = &[Shape::Cuboid {
    half: [0.075, 0.040, 0.010],
    center: [0.020, 0.004, -0.0352],
}];
/// For the links that carry no collider.
const NO_SHAPES: &[Shape] = &[];

/// Height of the sole plane below the ankle-roll axis: the bottom face of [`FOOT_SHAPES`].
pub(crate) const SOLE_BELOW_ANKLE: f64 = 0.0452;

/// The URDF names of the foot links, which carry the soles.
pub(crate) const LEFT_FOOT: &str = "l_ankle";
/// See [`LEFT_FOOT`].
pub(crate) const RIGHT_FOOT: &str = "r_ankle";

/// Indices into the link table, fixed by [`links`].
pub(crate) const TORSO_LINK: usize = 0;

/// The links of a model; the first is the torso. The hand is welded into the forearm (see the
/// module docs), so H25 and H21 differ only in the forearm's mass properties.
pub(crate) fn links(model: Model) -> Option<Vec<LinkSpec>> {
    let hand = match model {
        Model::NaoH25 => shifted(WRIST_H25, WRIST_H25_ORIGIN),
        Model::NaoH21 => HAND_H21,
        Model::Other => return None,
    };
    let lower_arm = combine(&[FOREARM, hand]);

    let mut out = vec![LinkSpec {
        name: "torso",
        parent: None,
        joint: "",
        origin: O,
        axis: O,
        inertial: TORSO,
        shapes: TORSO_SHAPES,
    }];
    let mut add = |name, parent: usize, joint, origin, axis, inertial, shapes| {
        out.push(LinkSpec {
            name,
            parent: Some(parent),
            joint,
            origin,
            axis,
            inertial,
            shapes,
        });
        out.len() - 1
    };

    let neck = add(
        "Neck",
        TORSO_LINK,
        "HeadYaw",
        [0.0, 0.0, 0.1265],
        Z,
        NECK,
        NO_SHAPES,
    );
    add("Head", neck, "HeadPitch", O, Y, HEAD, HEAD_SHAPES);

    for side in [Side::Left, Side::Right] {
        let m = |v: [f64; 3]| side.mirror_point(v);
        let i = |v: Inertial| side.mirror_inertial(v);
        let s = side.mirror_shapes();
        let j = |name: &'static str| side.joint(name);
        let shoulder = add(
            side.name("Shoulder"),
            TORSO_LINK,
            j("ShoulderPitch"),
            m([0.0, 0.098, 0.1]),
            Y,
            i(SHOULDER),
            NO_SHAPES,
        );
        let bicep = add(
            side.name("Bicep"),
            shoulder,
            j("ShoulderRoll"),
            O,
            Z,
            i(BICEP),
            BICEP_SHAPES,
        );
        let elbow = add(
            side.name("Elbow"),
            bicep,
            j("ElbowYaw"),
            m([0.105, 0.015, 0.0]),
            X,
            i(ELBOW),
            NO_SHAPES,
        );
        add(
            side.name("ForeArm"),
            elbow,
            j("ElbowRoll"),
            O,
            Z,
            i(lower_arm),
            FOREARM_SHAPES,
        );
        // The URDF's (0, 0.707106, ∓0.707106): 45° in the Y-Z plane.
        const S: f64 = std::f64::consts::FRAC_1_SQRT_2;
        let hyp_axis = match side {
            Side::Left => [0.0, S, -S],
            Side::Right => [0.0, S, S],
        };
        let pelvis = add(
            side.name("Pelvis"),
            TORSO_LINK,
            j("HipYawPitch"),
            m([0.0, 0.05, -0.085]),
            hyp_axis,
            i(PELVIS),
            NO_SHAPES,
        );
        let hip = add(
            side.name("Hip"),
            pelvis,
            j("HipRoll"),
            O,
            X,
            i(HIP),
            HIP_SHAPES,
        );
        let thigh = add(
            side.name("Thigh"),
            hip,
            j("HipPitch"),
            O,
            Y,
            i(THIGH),
            THIGH_SHAPES,
        );
        let tibia = add(
            side.name("Tibia"),
            thigh,
            j("KneePitch"),
            [0.0, 0.0, -0.1],
            Y,
            i(TIBIA),
            TIBIA_SHAPES,
        );
        let ankle = add(
            side.name("AnklePitch"),
            tibia,
            j("AnklePitch"),
            [0.0, 0.0, -0.1029],
            Y,
            i(ANKLE_PITCH),
            NO_SHAPES,
        );
        add(
            side.name("Foot"),
            ankle,
            j("AnkleRoll"),
            O,
            X,
            i(FOOT),
            s.foot,
        );
    }
    Some(out)
}

/// Which side of the robot a limb is built for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// +y, the table's own values.
    Left,
    /// −y, the mirror image.
    Right,
}

/// The shapes that differ between the sides.
struct SideShapes {
    /// The sole box.
    foot: &'static [Shape],
}

/// [`FOOT_SHAPES`] mirrored: the sole box's y offset is −0.004 on the right foot.
const RIGHT_FOOT_SHAPES: &[Shape] = &[Shape::Cuboid {
    half: [0.075, 0.040, 0.010],
    center: [0.020, -0.004, -0.0352],
}];

impl Side {
    /// The URDF name of this side's link `part` (e.g. `LThigh`; the feet are `l_ankle`/`r_ankle`).
    fn name(self, part: &str) -> &'static str {
        // A closed set of names, so a match keeps them 'static without leaking.
        match (self, part) {
            (Side::Left, "Shoulder") => "LShoulder",
            (Side::Left, "Bicep") => "LBicep",
            (Side::Left, "Elbow") => "LElbow",
            (Side::Left, "ForeArm") => "LForeArm",
            (Side::Left, "Pelvis") => "LPelvis",
            (Side::Left, "Hip") => "LHip",
            (Side::Left, "Thigh") => "LThigh",
            (Side::Left, "Tibia") => "LTibia",
            (Side::Left, "AnklePitch") => "LAnklePitch",
            (Side::Left, "Foot") => LEFT_FOOT,
            (Side::Right, "Shoulder") => "RShoulder",
            (Side::Right, "Bicep") => "RBicep",
            (Side::Right, "Elbow") => "RElbow",
            (Side::Right, "ForeArm") => "RForeArm",
            (Side::Right, "Pelvis") => "RPelvis",
            (Side::Right, "Hip") => "RHip",
            (Side::Right, "Thigh") => "RThigh",
            (Side::Right, "Tibia") => "RTibia",
            (Side::Right, "AnklePitch") => "RAnklePitch",
            (Side::Right, "Foot") => RIGHT_FOOT,
            _ => unreachable!("unknown link part {part}"),
        }
    }

    /// The NAOqi name of this side's joint `part` (e.g. `RHipPitch`).
    fn joint(self, part: &str) -> &'static str {
        match (self, part) {
            (Side::Left, "ShoulderPitch") => "LShoulderPitch",
            (Side::Left, "ShoulderRoll") => "LShoulderRoll",
            (Side::Left, "ElbowYaw") => "LElbowYaw",
            (Side::Left, "ElbowRoll") => "LElbowRoll",
            (Side::Left, "HipYawPitch") => "LHipYawPitch",
            (Side::Left, "HipRoll") => "LHipRoll",
            (Side::Left, "HipPitch") => "LHipPitch",
            (Side::Left, "KneePitch") => "LKneePitch",
            (Side::Left, "AnklePitch") => "LAnklePitch",
            (Side::Left, "AnkleRoll") => "LAnkleRoll",
            (Side::Right, "ShoulderPitch") => "RShoulderPitch",
            (Side::Right, "ShoulderRoll") => "RShoulderRoll",
            (Side::Right, "ElbowYaw") => "RElbowYaw",
            (Side::Right, "ElbowRoll") => "RElbowRoll",
            (Side::Right, "HipYawPitch") => "RHipYawPitch",
            (Side::Right, "HipRoll") => "RHipRoll",
            (Side::Right, "HipPitch") => "RHipPitch",
            (Side::Right, "KneePitch") => "RKneePitch",
            (Side::Right, "AnklePitch") => "RAnklePitch",
            (Side::Right, "AnkleRoll") => "RAnkleRoll",
            _ => unreachable!("unknown joint part {part}"),
        }
    }

    /// A left-side point or vector as this side has it.
    fn mirror_point(self, [x, y, z]: [f64; 3]) -> [f64; 3] {
        match self {
            Side::Left => [x, y, z],
            Side::Right => [x, -y, z],
        }
    }

    /// Left-side mass properties as this side has them.
    fn mirror_inertial(self, v: Inertial) -> Inertial {
        match self {
            Side::Left => v,
            Side::Right => {
                let [ixx, iyy, izz, ixy, ixz, iyz] = v.inertia;
                Inertial {
                    mass: v.mass,
                    com: self.mirror_point(v.com),
                    inertia: [ixx, iyy, izz, -ixy, ixz, -iyz],
                }
            }
        }
    }

    /// This side's shapes that are not symmetric in y.
    fn mirror_shapes(self) -> SideShapes {
        // Only the foot box is off-centre in y; the other shapes are symmetric.
        match self {
            Side::Left => SideShapes { foot: FOOT_SHAPES },
            Side::Right => SideShapes {
                foot: RIGHT_FOOT_SHAPES,
            },
        }
    }
}

/// The same body described in a parent frame whose origin is at `-origin` of its own, i.e. its
/// CoM moved by `origin` (the inertia about the CoM is unchanged: frames stay parallel).
fn shifted(v: Inertial, origin: [f64; 3]) -> Inertial {
    Inertial {
        mass: v.mass,
        com: [
            v.com[0] + origin[0],
            v.com[1] + origin[1],
            v.com[2] + origin[2],
        ],
        inertia: v.inertia,
    }
}

/// Rigidly combines bodies given in one frame: total mass, mass-weighted CoM, and inertia about
/// the new CoM by the parallel-axis theorem.
pub(crate) fn combine(parts: &[Inertial]) -> Inertial {
    let mass: f64 = parts.iter().map(|p| p.mass).sum();
    let mut com = [0.0; 3];
    for p in parts {
        for (c, pc) in com.iter_mut().zip(p.com) {
            *c += p.mass * pc / mass;
        }
    }
    let mut inertia = [0.0; 6];
    for p in parts {
        let d = [p.com[0] - com[0], p.com[1] - com[1], p.com[2] - com[2]];
        let m = p.mass;
        inertia[0] += p.inertia[0] + m * (d[1] * d[1] + d[2] * d[2]);
        inertia[1] += p.inertia[1] + m * (d[0] * d[0] + d[2] * d[2]);
        inertia[2] += p.inertia[2] + m * (d[0] * d[0] + d[1] * d[1]);
        inertia[3] += p.inertia[3] - m * d[0] * d[1];
        inertia[4] += p.inertia[4] - m * d[0] * d[2];
        inertia[5] += p.inertia[5] - m * d[1] * d[2];
    }
    Inertial { mass, com, inertia }
}

/// StandInit (docs/nao-model.md §Postures); hands as open fractions.
pub(crate) const STAND_INIT: [(&str, f64); 26] = [
    ("HeadYaw", 0.0),
    ("HeadPitch", 0.0),
    ("LShoulderPitch", 1.4),
    ("LShoulderRoll", 0.3),
    ("LElbowYaw", -1.39),
    ("LElbowRoll", -1.01),
    ("LWristYaw", 0.0),
    ("LHand", 0.25),
    ("RShoulderPitch", 1.4),
    ("RShoulderRoll", -0.3),
    ("RElbowYaw", 1.39),
    ("RElbowRoll", 1.01),
    ("RWristYaw", 0.0),
    ("RHand", 0.25),
    ("LHipYawPitch", 0.0),
    ("LHipRoll", 0.0),
    ("LHipPitch", -0.45),
    ("LKneePitch", 0.7),
    ("LAnklePitch", -0.35),
    ("LAnkleRoll", 0.0),
    ("RHipYawPitch", 0.0),
    ("RHipRoll", 0.0),
    ("RHipPitch", -0.45),
    ("RKneePitch", 0.7),
    ("RAnklePitch", -0.35),
    ("RAnkleRoll", 0.0),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn h25_mass_matches_the_published_total() {
        // docs/nao-model.md §Links: the 25 links sum to 5.19535 kg; welding keeps every gram.
        let total: f64 = links(Model::NaoH25)
            .unwrap()
            .iter()
            .map(|l| l.inertial.mass)
            .sum();
        assert!((total - 5.19535).abs() < 1e-9, "{total}");
        // The H21 swaps the 0.18533 kg wrist for a 0.18405 kg hand on each side (§Links).
        let h21: f64 = links(Model::NaoH21)
            .unwrap()
            .iter()
            .map(|l| l.inertial.mass)
            .sum();
        assert!(
            (h21 - (5.19535 - 2.0 * (0.18533 - 0.18405))).abs() < 1e-9,
            "{h21}"
        );
    }

    #[test]
    fn h21_lower_arm_matches_the_reference_figures() {
        // docs/nao-model.md §Hands: forearm + hand = 0.26166 kg at (0.05351, 0.00164, 0.00058),
        // ixx 1.0265e-4, iyy 4.6059e-4, izz 4.5943e-4 (derived from the reference figures).
        let arm = combine(&[FOREARM, HAND_H21]);
        assert!((arm.mass - 0.26166).abs() < 1e-9);
        for (got, want) in arm.com.iter().zip([0.05351, 0.00164, 0.00058]) {
            assert!((got - want).abs() < 1e-5, "{got} vs {want}");
        }
        for (got, want) in arm.inertia[..3]
            .iter()
            .zip([1.0265e-4, 4.6059e-4, 4.5943e-4])
        {
            assert!((got - want).abs() < 2e-7, "{got} vs {want}");
        }
    }

    #[test]
    fn every_link_joint_and_servo_is_in_the_nao_table() {
        for model in [Model::NaoH25, Model::NaoH21] {
            for link in links(model).unwrap().iter().skip(1) {
                assert!(
                    profeasm_core::nao::find_joint(model, link.joint).is_some(),
                    "{}",
                    link.joint
                );
            }
        }
        for (servo, joint) in SERVOS.iter().zip(profeasm_core::nao::JOINTS) {
            assert_eq!(servo.name, joint.name);
        }
        for ((name, _), joint) in STAND_INIT.iter().zip(profeasm_core::nao::JOINTS) {
            assert_eq!(*name, joint.name);
        }
    }
}
