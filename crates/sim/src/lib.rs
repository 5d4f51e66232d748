//! A physics simulation of NAO V4.0 (H25 and H21) executing keyframe motions, reporting the
//! body angles its inertial unit would: what fills missing recordings and runs whole-sequence
//! trials. Pure and synchronous (rapier3d only); one call simulates one execution.
//!
//! # Interface
//! - [`supports`]`(model)`: whether [`simulate`] knows the model (`nao-h25`, `nao-h21`).
//! - [`simulate`]`(setup, execution, seed, settings, cancelled) -> Result<`[`Trace`]`, `[`SimError`]`>`:
//!   places the robot, settles it, runs the execution and samples the body angles.
//!   `cancelled` is polled every [`Settings::cancel_check_steps`] physics steps; when it returns
//!   true the call ends with [`SimError::Cancelled`]. A run whose physics blows up (a state
//!   that is not finite, or the torso turning faster than [`MAX_TORSO_SPEED`]) ends with
//!   [`SimError::Diverged`], never with a trace.
//!
//! # Executions (paper, Section 3.2)
//! "Placed in a pose" means: the initial pose overlaid with the keyframes up to that point (a
//! keyframe's joints override, the others keep their value), then settled on the floor for
//! [`Settings::settle_s`] before time 0.
//! - [`Execution::Single`]: initial pose → every keyframe of the primitive.
//! - [`Execution::StartSingle`]: placed in the primitive's first keyframe → the rest.
//! - [`Execution::Interpolation`]: placed in P_i's last keyframe → P_j's first keyframe.
//! - [`Execution::Sequence`]: initial pose → P_1 → P_2 … → P_L (each primitive's first keyframe
//!   is the interpolation into it), then a hold.
//!
//! Each move between keyframes takes T(k_n, k_{n+1}) = max(`duration_s` of k_{n+1}, the least
//! time in which every joint covers its change at `velocity_fraction` × its maximum velocity);
//! with [`InterpolationProfile::MinimumJerk`] the least time grows by the profile's peak/mean speed ratio 15/8.
//! Joint targets move linearly by default. The two HipYawPitch joints are one motor: a keyframe
//! naming either sets both (LHipYawPitch wins if both are named). Targets are clamped to the
//! joint limits of [`profeasm_core::nao`]. A joint the model does not have is an error.
//!
//! # Body angles and falls
//! AngleX (roll) and AngleY (pitch) of the torso relative to gravity, as NAO's inertial unit
//! reports them (AngleY > 0 leaning forward, AngleX > 0 leaning right), sampled at
//! `sample_rate_hz` from time 0: b = ⌈d·f⌉ + 1 samples for a motion of d seconds (d·f + 1 when
//! d·f is whole), each wrapped to (−π, π]. A fall is the first sample whose |angle| exceeds
//! [`Settings::fallen_threshold`] on [`Settings::fall_axis`]; the recording stops
//! [`Settings::stop_after_fall_s`] later, so a fallen trace can be shorter than b.
//!
//! # The model (docs/nao-model.md describes it; `model.rs` holds every number)
//! - Links, joints, masses, CoMs and inertias of NAO V4.0 (docs/nao-model.md §Joints, §Links);
//!   the right side mirrors the left (§Mirroring). 22 simulated revolute
//!   joints in a floating multibody rooted at the torso (23 bodies, 28 generalized
//!   coordinates). The hands are welded into the forearms: the H25's WristYaw and hands and the
//!   H21's rigid hand move no body (the H25 wrist's CoM is 3 mm off the WristYaw axis). They are
//!   still commanded, so they count for interpolation times (§Hands).
//! - Colliders: torso and limb boxes/capsules/spheres after B-Human's NAO scene
//!   (§Collision shapes), and per foot one sole box (0.150 × 0.080 × 0.020 m, bottom 45.2 mm
//!   below the ankle; §Sole). Robot colliders touch only the floor (a half-space, z = 0), never
//!   each other.
//!   Friction 0.8 (floor and robot), restitution 0. Gravity −Z, 9.81 m/s².
//! - Servos: rapier ForceBased position motors with velocity feed-forward, τ = kp(q* − q) +
//!   kd(q̇* − q̇) capped at the joint's torque limit (effort, §Joints): legs kp 100 N·m/rad,
//!   kd 2 N·m·s/rad; head and arms kp 40, kd 0.6. The one HipYawPitch motor is split over its
//!   two joints (each gets half the gains, torque limit and armature, and the same target) and a
//!   rapier DoF coupling holds q(RHipYawPitch) = q(LHipYawPitch) (within a few mrad while it
//!   moves). Joint damping 0.1 N·m·s/rad;
//!   reflected rotor inertia (armature) 0.02 kg·m² per leg motor, 0.005 per head/arm motor (our
//!   estimate: not published; §Servos, §Hip yaw-pitch).
//! - Floor contacts at 200 Hz natural frequency (rapier's default 60 Hz let a toe sink 6 mm);
//!   friction solved in the relaxation pass only, with 2 PGS iterations per substep (§Contacts:
//!   friction in the bias pass made the 100 Hz step dissipate a rocking robot's energy).
//!   Standing still, the soles creep under 1 mm in 10 s.
//! - Initial placement: joint angles set directly (`apply_displacement` + forward kinematics),
//!   then the robot is turned so the lower foot's sole is flat and facing +X, and lowered until
//!   it touches the floor.
//!
//! # Iterations (seeded perturbation, [`Perturbation`])
//! The seed drives a SplitMix64 generator; the same seed gives bit-identical traces on the
//! same build and machine. Defaults ([`Perturbation::PAPER`]): servo gains × U(0.9, 1.1) per
//! joint, friction × U(0.9, 1.1), initial joint angles + U(−0.01, 0.01) rad (the first move
//! starts from there), and white Gaussian IMU noise σ = 0.0005 rad on each angle sample.
//! [`Perturbation::WIDE`] adds the model's uncertainty (gains ±20 %, friction 0.6–1.0,
//! velocity fraction ±0.05, toe edge ±5 mm, joint damping ×0.5–2). [`Perturbation::NONE`]
//! disables all.
//!
//! # Speed
//! [`Settings::default`] is the fast setting (100 Hz steps, the rate of NAO's own DCM cycle, with
//! 2 solver substeps), [`Settings::high_fidelity`] the reference (1 kHz, 8 iterations) it is
//! checked against. The benchmark (`benches/simulation.rs`) runs 14 test motions and the 48
//! charades sequences, seeds 0–9, at both: the default gives the reference's outcome in 620 of
//! 620 runs and its majority outcome on all 62 motions, at 19–21 simulated seconds per CPU
//! second on one core of the development VM on 2026-12-17 (the setting before the contact fix,
//! measured back to back, 18–21). What makes it fast: 23 bodies instead of 27 (hands welded),
//! 200 substeps per simulated second, armature, stiff floor contacts and friction kept out of
//! the bias pass, which make the coarse step agree with the fine one (docs/simulation.md
//! §Speed and fidelity, and docs/nao-model.md §Rapier for the rapier settings).
#![warn(missing_docs)]

mod model;
mod motion;
mod noise;
mod robot;
#[cfg(test)]
mod tests;

use motion::{JointAngles, N, Timeline};
use noise::SplitMix64;
use profeasm_core::domain::{Axis, InterpolationProfile, Keyframe, Model};
pub use profeasm_core::domain::{Fidelity, PerturbationFamily};
use robot::{Variation, World};
use std::collections::BTreeMap;

/// The seed of one iteration of a seeded series (a job's iterations, an experiment's runs):
/// distinct per iteration, the same on every rerun of it, and non-negative so that it fits an
/// `i64` column.
pub fn iteration_seed(series_seed: i64, iteration: i64) -> u64 {
    // SplitMix64's mix of the pair, so neighbouring series seeds do not share iterations
    let z = (series_seed as u64) ^ (iteration as u64).wrapping_mul(noise::GOLDEN_GAMMA);
    noise::mix64(z) >> 1
}

/// Whether [`simulate`] can simulate robots of this model.
pub fn supports(model: Model) -> bool {
    model::links(model).is_some()
}

/// Where a pose's centre of mass lies over the soles when the robot stands still in it (the
/// lower foot flat on the floor, as a simulation starts): whether the pose can be held at all,
/// whatever the speed it is reached at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticBalance {
    /// Distance of the centre of mass behind the soles' front edge (m; negative: beyond it).
    pub toe_margin_m: f64,
    /// Distance of the centre of mass ahead of the soles' back edge (m; negative: behind it).
    pub heel_margin_m: f64,
}

/// The [`StaticBalance`] of a pose of `model` with the nominal sole; joints `joints` does not
/// name take their StandInit value.
///
/// # Errors
///
/// [`SimError`]: an unsupported model, or a joint it does not have.
pub fn static_balance(
    model: Model,
    joints: &BTreeMap<String, f64>,
) -> Result<StaticBalance, SimError> {
    let pose = motion::initial_pose(model, joints)?;
    let mut robot = World::new(model, &Settings::default(), &Variation::NOMINAL)?;
    robot.place(&pose);
    let (toe_margin_m, heel_margin_m) = robot.support_margins();
    Ok(StaticBalance {
        toe_margin_m,
        heel_margin_m,
    })
}

/// StandInit, every joint of `model` by name.
pub fn stand_init(model: Model) -> BTreeMap<String, f64> {
    model::STAND_INIT
        .iter()
        .filter(|(name, _)| profeasm_core::nao::find_joint(model, name).is_some())
        .map(|&(name, angle)| (name.to_string(), angle))
        .collect()
}

/// What is simulated: the robot's fields.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotSetup {
    /// The robot model; see [`supports`].
    pub model: Model,
    /// Initial pose; joints it does not name take their StandInit value.
    pub initial_pose: BTreeMap<String, f64>,
    /// Fraction of each joint's maximum velocity the interpolation may use (paper: 0.7 in
    /// simulation).
    pub velocity_fraction: f64,
    /// Body-angle samples per second (NAO: 100).
    pub sample_rate_hz: f64,
    /// How joint targets move between keyframes.
    pub profile: InterpolationProfile,
}

impl RobotSetup {
    /// A robot of this model in StandInit, velocity fraction 0.7, 100 Hz, linear profile.
    pub fn new(model: Model) -> RobotSetup {
        RobotSetup {
            model,
            initial_pose: BTreeMap::new(),
            velocity_fraction: 0.7,
            sample_rate_hz: 100.0,
            profile: InterpolationProfile::Linear,
        }
    }
}

/// The keyframes to execute (see the module docs).
#[derive(Debug, Clone)]
pub enum Execution<'a> {
    /// `single`: a primitive's keyframes from the initial pose.
    Single(&'a [Keyframe]),
    /// `start_single`: placed in the primitive's first keyframe, then the rest of it.
    StartSingle(&'a [Keyframe]),
    /// `interpolation`: placed in `from`'s last keyframe, then the move to `to`'s first.
    Interpolation {
        /// The primitive whose keyframes, all applied, give the start pose.
        from: &'a [Keyframe],
        /// The primitive whose first keyframe is the target.
        to: &'a [Keyframe],
    },
    /// A whole sequence from the initial pose, for a trial's true outcome.
    Sequence {
        /// The primitives in order.
        primitives: Vec<&'a [Keyframe]>,
        /// Time the last pose is held after the last keyframe (the service holds 1 s).
        hold_s: f64,
    },
}

/// Magnitudes of the per-iteration perturbation; each is drawn once per run from the seed,
/// except the IMU noise, which is drawn per sample. [`Perturbation::PAPER`] (the default) and
/// [`Perturbation::WIDE`] are the named families ([`PerturbationFamily`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Perturbation {
    /// Servo kp and kd of each joint scaled by U(1 − g, 1 + g).
    pub gain: f64,
    /// Friction coefficient scaled by U(1 − f, 1 + f).
    pub friction: f64,
    /// Initial angle of each joint offset by U(−a, a) rad (hands: open fraction).
    pub joint_rad: f64,
    /// Standard deviation of white noise on each body-angle sample (rad).
    pub imu_noise_rad: f64,
    /// The robot's velocity fraction offset by U(−v, v) (the result kept within [0.05, 1]).
    pub velocity_fraction: f64,
    /// Each sole's toe edge moved by U(−l, l) m (the sole longer or shorter at the front).
    pub sole_length_m: f64,
    /// Joint damping scaled by k^U(−1, 1), log-uniform between 1/k and k (1: unchanged).
    pub damping_factor: f64,
}

impl Perturbation {
    /// No perturbation at all: every seed gives the nominal run.
    pub const NONE: Perturbation = Perturbation {
        gain: 0.0,
        friction: 0.0,
        joint_rad: 0.0,
        imu_noise_rad: 0.0,
        velocity_fraction: 0.0,
        sole_length_m: 0.0,
        damping_factor: 1.0,
    };

    /// Run-to-run variation of one robot, as between the paper's repeated executions: servo
    /// gains and friction ±10 %, initial joint angles ±0.01 rad, IMU noise σ 0.0005 rad.
    pub const PAPER: Perturbation = Perturbation {
        gain: 0.1,
        friction: 0.1,
        joint_rad: 0.01,
        imu_noise_rad: 0.0005,
        ..Perturbation::NONE
    };

    /// The model's own uncertainty on top of that (docs/simulation.md §Perturbations): servo
    /// gains ±20 %, friction 0.6–1.0 (0.8 ± 25 %), velocity fraction ±0.05, toe edge ±5 mm,
    /// joint damping ×0.5–2, initial angles and IMU noise as in [`Perturbation::PAPER`].
    pub const WIDE: Perturbation = Perturbation {
        gain: 0.2,
        friction: 0.25,
        velocity_fraction: 0.05,
        sole_length_m: 0.005,
        damping_factor: 2.0,
        ..Perturbation::PAPER
    };
}

impl Default for Perturbation {
    fn default() -> Self {
        Perturbation::PAPER
    }
}

impl From<PerturbationFamily> for Perturbation {
    /// The family's magnitudes.
    fn from(family: PerturbationFamily) -> Self {
        match family {
            PerturbationFamily::Paper => Perturbation::PAPER,
            PerturbationFamily::Wide => Perturbation::WIDE,
        }
    }
}

/// How the simulation runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Physics steps per second.
    pub step_hz: f64,
    /// rapier solver iterations (TGS substeps) per step.
    pub solver_iterations: usize,
    /// The body angle whose magnitude decides a fall.
    pub fall_axis: Axis,
    /// |angle| above this (rad) is a fall.
    pub fallen_threshold: f64,
    /// Time the robot stands in its start pose before time 0.
    pub settle_s: f64,
    /// The recording stops this long after a fall (`f64::INFINITY`: never early).
    pub stop_after_fall_s: f64,
    /// How much each seeded iteration differs from the nominal robot.
    pub perturbation: Perturbation,
    /// `cancelled` is polled every this many physics steps.
    pub cancel_check_steps: usize,
}

impl Default for Settings {
    /// The fast setting, checked against [`Settings::high_fidelity`].
    fn default() -> Self {
        Settings {
            step_hz: 100.0,
            solver_iterations: 2,
            fall_axis: Axis::Y,
            fallen_threshold: 1.0,
            settle_s: 0.5,
            stop_after_fall_s: 0.25,
            perturbation: Perturbation::default(),
            cancel_check_steps: 50,
        }
    }
}

impl Settings {
    /// The reference setting: 1 kHz, 8 solver iterations.
    pub fn high_fidelity() -> Settings {
        Settings {
            step_hz: 1000.0,
            solver_iterations: 8,
            ..Settings::default()
        }
    }

    /// The setting a [`Fidelity`] names, with `perturbation`.
    pub fn of(fidelity: Fidelity, perturbation: PerturbationFamily) -> Settings {
        let steps = match fidelity {
            Fidelity::Default => Settings::default(),
            Fidelity::High => Settings::high_fidelity(),
        };
        Settings {
            perturbation: perturbation.into(),
            ..steps
        }
    }
}

/// The outcome of one simulated execution.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// AngleX (roll) samples, rad, the first at time 0.
    pub angle_x: Vec<f64>,
    /// AngleY (pitch) samples, rad.
    pub angle_y: Vec<f64>,
    /// Samples per second of both angles ([`RobotSetup::sample_rate_hz`]).
    pub sample_rate_hz: f64,
    /// Whether a sample passed [`Settings::fallen_threshold`] on [`Settings::fall_axis`].
    pub fell: bool,
    /// Time of the first sample beyond the threshold, from time 0.
    pub fall_time_s: Option<f64>,
    /// The axis that fell (X or Y; never `Both`).
    pub fall_axis: Option<Axis>,
    /// Nominal length of the execution d (s), including any hold.
    pub duration_s: f64,
    /// Start time of each part: `[0]` for single, start_single and interpolation; for a
    /// sequence, single P_1 at 0, then for each later P_l the interpolation into it and its
    /// start_single part, then the hold.
    pub boundaries_s: Vec<f64>,
    /// Physics time stepped (s), the settling before time 0 included: over the wall time the
    /// simulation took, its real-time factor.
    pub simulated_s: f64,
}

/// Why a simulation did not run to its end.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// [`supports`] is false for the robot's model.
    #[error("the simulator has no model of robot model {0}")]
    UnsupportedModel(Model),
    /// A primitive (or a sequence) without keyframes.
    #[error("a primitive of the execution has no keyframes")]
    NoKeyframes,
    /// A keyframe or the initial pose names a joint the model lacks.
    #[error("joint {0:?} is not a joint of this robot model")]
    UnknownJoint(String),
    /// A joint value that is not finite, or a duration or hold that is not a finite,
    /// non-negative number; the text names the joint or field.
    #[error("{0} is not a finite, non-negative value")]
    InvalidValue(String),
    /// [`RobotSetup`] or [`Settings`] out of range; the text says which.
    #[error("invalid settings: {0}")]
    InvalidSettings(&'static str),
    /// rapier refused the robot as built: a bug in the model, not in the input.
    #[error("model error: {0}")]
    Model(String),
    /// The physics blew up: what it would have recorded is not a robot's motion, so it is
    /// not returned as data. `at_s` is the simulated time (negative while settling).
    #[error("the simulation diverged {at_s:.3} s into the execution: {cause}")]
    Diverged {
        /// When it was noticed, from time 0.
        at_s: f64,
        /// What was out of bounds.
        cause: Divergence,
    },
    /// `cancelled` returned true.
    #[error("cancelled")]
    Cancelled,
}

/// How a simulation's state left what a NAO can do.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Divergence {
    /// A body's pose or a joint's velocity became infinite or NaN.
    #[error("a body's pose or velocity is not a finite number")]
    NonFinite,
    /// The torso turned faster than [`MAX_TORSO_SPEED`] (the speed, rad/s).
    #[error("the torso turns at {0:.1} rad/s, beyond the {MAX_TORSO_SPEED} rad/s a NAO can reach")]
    TooFast(f64),
}

/// The fastest the torso may turn (rad/s, world frame) before the simulation counts as
/// diverged. The torso turns relative to the floor by at most the rate of the six leg joints
/// between a sole and it plus the rate of the foot itself. At their motors' no-load speeds
/// (NAO V4 joint-side figures: AnkleRoll, HipRoll, HipYawPitch 4.318 rad/s; AnklePitch,
/// KneePitch, HipPitch 6.643 rad/s) the joints give 32.9 rad/s; a whole robot toppling over
/// a sole edge, a 0.573 m rod pivoting at one end, reaches √(3g/L) = 7.2 rad/s when it lies
/// flat. So a sound run stays under 40 rad/s; twice that leaves room for the short spikes of
/// a hard impact, while a solver that blows up passes it by orders of magnitude.
pub const MAX_TORSO_SPEED: f64 = 80.0;

/// Whether the state after a physics step is one a NAO can be in; see [`SimError::Diverged`].
fn check_state((torso_speed, finite): (f64, bool), at_s: f64) -> Result<(), SimError> {
    let cause = if !finite || !torso_speed.is_finite() {
        Divergence::NonFinite
    } else if torso_speed > MAX_TORSO_SPEED {
        Divergence::TooFast(torso_speed)
    } else {
        return Ok(());
    };
    Err(SimError::Diverged { at_s, cause })
}

/// `angle` wrapped to (−π, π], as the inertial unit reports angles.
pub(crate) fn wrap_angle(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let wrapped = angle - TAU * (angle / TAU).round();
    if wrapped <= -PI {
        wrapped + TAU
    } else {
        wrapped
    }
}

/// Draws of one run, in a fixed order so a seed always means the same perturbation.
struct Draws {
    variation: Variation,
    joint_offset: JointAngles,
    imu: SplitMix64,
    imu_sigma: f64,
    velocity_offset: f64,
}

/// The draws of a run from its seed: per-joint gain factors, the friction factor, per-joint
/// initial offsets, the IMU noise generator's seed, then the velocity offset, the toe offset
/// and the damping factor (last, so that a seed keeps the draws it had before they existed).
fn draws(seed: u64, p: &Perturbation) -> Draws {
    let mut g = SplitMix64::new(seed);
    let mut gain_scale = [1.0; N];
    for s in gain_scale.iter_mut() {
        *s = 1.0 + p.gain * g.symmetric();
    }
    let friction_scale = 1.0 + p.friction * g.symmetric();
    let mut joint_offset = [0.0; N];
    for o in joint_offset.iter_mut() {
        *o = p.joint_rad * g.symmetric();
    }
    // The shared HipYawPitch motor: one gain and one offset for both joints.
    let (l, r) = (
        motion::joint_index(Model::NaoH25, profeasm_core::nao::COUPLED_HIP_YAW_PITCH.0)
            .expect("joint"),
        motion::joint_index(Model::NaoH25, profeasm_core::nao::COUPLED_HIP_YAW_PITCH.1)
            .expect("joint"),
    );
    gain_scale[r] = gain_scale[l];
    joint_offset[r] = joint_offset[l];
    let imu = SplitMix64::new(g.next_u64());
    let velocity_offset = p.velocity_fraction * g.symmetric();
    let toe_offset_m = p.sole_length_m * g.symmetric();
    let damping_scale = p.damping_factor.powf(g.symmetric());
    Draws {
        variation: Variation {
            gain_scale,
            friction_scale,
            toe_offset_m,
            damping_scale,
        },
        joint_offset,
        imu,
        imu_sigma: p.imu_noise_rad,
        velocity_offset,
    }
}

/// Refuses a setup or settings the simulation cannot run with.
fn check(setup: &RobotSetup, settings: &Settings) -> Result<(), SimError> {
    if !supports(setup.model) {
        return Err(SimError::UnsupportedModel(setup.model));
    }
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !positive(setup.velocity_fraction) || setup.velocity_fraction > 1.0 {
        return Err(SimError::InvalidSettings(
            "velocity_fraction must be in (0, 1]",
        ));
    }
    if !positive(setup.sample_rate_hz) {
        return Err(SimError::InvalidSettings("sample_rate_hz must be positive"));
    }
    if !positive(settings.step_hz) || settings.solver_iterations == 0 {
        return Err(SimError::InvalidSettings(
            "step_hz must be positive and solver_iterations at least 1",
        ));
    }
    if !(settings.settle_s.is_finite() && settings.settle_s >= 0.0)
        || settings.stop_after_fall_s.is_nan()
        || settings.stop_after_fall_s < 0.0
    {
        return Err(SimError::InvalidSettings(
            "settle_s and stop_after_fall_s must be non-negative",
        ));
    }
    Ok(())
}

/// Simulates one execution (see the module docs). Deterministic for a given seed.
///
/// # Errors
///
/// [`SimError`]: an unsupported model, a bad setup, settings or keyframes, a run that
/// diverged, or cancellation.
pub fn simulate(
    setup: &RobotSetup,
    execution: &Execution<'_>,
    seed: u64,
    settings: &Settings,
    cancelled: &dyn Fn() -> bool,
) -> Result<Trace, SimError> {
    run(setup, execution, seed, settings, cancelled, &mut |_, _| {})
}

/// [`simulate`], calling `observe(t, robot)` after every physics step (t < 0 while settling).
pub(crate) fn run(
    setup: &RobotSetup,
    execution: &Execution<'_>,
    seed: u64,
    settings: &Settings,
    cancelled: &dyn Fn() -> bool,
    observe: &mut dyn FnMut(f64, &World),
) -> Result<Trace, SimError> {
    check(setup, settings)?;
    let model = setup.model;
    let initial = motion::initial_pose(model, &setup.initial_pose)?;
    let mut d = draws(seed, &settings.perturbation);
    let timeline = Timeline::new(
        model,
        &initial,
        execution,
        (setup.velocity_fraction + d.velocity_offset).clamp(0.05, 1.0),
        setup.profile,
    )?;

    let mut start = timeline.start;
    for (i, joint) in profeasm_core::nao::JOINTS.iter().enumerate() {
        start[i] = (start[i] + d.joint_offset[i]).clamp(joint.lower, joint.upper);
    }

    let mut robot = World::new(model, settings, &d.variation)?;
    robot.place(&start);

    let dt = 1.0 / settings.step_hz;
    let check_every = settings.cancel_check_steps.max(1);
    let mut steps: usize = 0;
    let tick = |steps: &mut usize| -> Result<(), SimError> {
        *steps += 1;
        if (*steps).is_multiple_of(check_every) && cancelled() {
            return Err(SimError::Cancelled);
        }
        Ok(())
    };

    let zero = [0.0; N];
    let settle_steps = (settings.settle_s * settings.step_hz).round() as usize;
    robot.command(&start, &zero);
    for s in 0..settle_steps {
        robot.step();
        tick(&mut steps)?;
        let t = (s + 1) as f64 * dt - settings.settle_s;
        check_state(robot.motion_state(), t)?;
        observe(t, &robot);
    }

    let f = setup.sample_rate_hz;
    let samples = (timeline.duration_s * f - 1e-9).ceil().max(0.0) as usize + 1;
    let mut trace = Trace {
        angle_x: Vec::with_capacity(samples),
        angle_y: Vec::with_capacity(samples),
        sample_rate_hz: f,
        fell: false,
        fall_time_s: None,
        fall_axis: None,
        duration_s: timeline.duration_s,
        boundaries_s: timeline.boundaries_s.clone(),
        simulated_s: 0.0,
    };
    let mut record = |trace: &mut Trace, t: f64, (x, y): (f64, f64)| {
        // Noise cannot carry a sample out of the inertial unit's range.
        let x = wrap_angle(x + d.imu_sigma * d.imu.normal());
        let y = wrap_angle(y + d.imu_sigma * d.imu.normal());
        trace.angle_x.push(x);
        trace.angle_y.push(y);
        if trace.fell {
            return;
        }
        let th = settings.fallen_threshold;
        let axis = match settings.fall_axis {
            Axis::X => (x.abs() > th).then_some(Axis::X),
            Axis::Y => (y.abs() > th).then_some(Axis::Y),
            Axis::Both => {
                if y.abs() > th {
                    Some(Axis::Y)
                } else {
                    (x.abs() > th).then_some(Axis::X)
                }
            }
        };
        if axis.is_some() {
            trace.fell = true;
            trace.fall_time_s = Some(t);
            trace.fall_axis = axis;
        }
    };

    let mut prev = robot.body_angles();
    record(&mut trace, 0.0, prev);
    let (mut pos, mut vel) = ([0.0; N], [0.0; N]);
    let mut k: u64 = 0;
    while trace.angle_x.len() < samples {
        let t1 = (k + 1) as f64 * dt;
        timeline.target(t1, &start, &mut pos, &mut vel);
        robot.command(&pos, &vel);
        robot.step();
        tick(&mut steps)?;
        check_state(robot.motion_state(), t1)?;
        observe(t1, &robot);
        let now = robot.body_angles();
        let t0 = k as f64 * dt;
        // Every sample time in (t0, t1], linearly between the two physics states.
        loop {
            let n = trace.angle_x.len();
            let ts = n as f64 / f;
            if n >= samples || ts > t1 + 1e-9 {
                break;
            }
            let w = ((ts - t0) / dt).clamp(0.0, 1.0);
            // The short way round: a roll through ±π between two steps stays near ±π.
            let between = |a: f64, b: f64| a + w * wrap_angle(b - a);
            let angles = (between(prev.0, now.0), between(prev.1, now.1));
            record(&mut trace, ts, angles);
        }
        prev = now;
        k += 1;
        if let Some(tf) = trace.fall_time_s
            && t1 >= tf + settings.stop_after_fall_s
        {
            break;
        }
    }
    trace.simulated_s = steps as f64 * dt;
    Ok(trace)
}
