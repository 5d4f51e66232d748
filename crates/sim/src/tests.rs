//! Behaviour tests of the simulator, at the default (fast) settings: what the crate docs promise
//! (standing, falling the right way, the hip coupling, sample counts, seeds, interpolation
//! times, the executions' start poses, refusals, cancellation, the H21 and the angle signs).

use super::motion::joint_index;
use super::*;
use profeasm_test_support::motions::{arm_wave, hip_whip, lean_back, pose};
use std::sync::atomic::{AtomicUsize, Ordering};

fn quiet() -> Settings {
    Settings {
        perturbation: Perturbation::NONE,
        ..Settings::default()
    }
}

fn never() -> bool {
    false
}

fn h25() -> RobotSetup {
    RobotSetup::new(Model::NaoH25)
}

/// Motions at full speed, recorded until 2 s after a fall: the robot ends on the floor.
fn to_the_floor() -> (RobotSetup, Settings) {
    let setup = RobotSetup {
        velocity_fraction: 1.0,
        ..h25()
    };
    let settings = Settings {
        stop_after_fall_s: 2.0,
        ..quiet()
    };
    (setup, settings)
}

#[test]
fn stands_in_stand_init_for_10_s_without_tilting_or_sliding() {
    let hold = [pose(10.0, &[])];
    let mut soles = Vec::new();
    let trace = run(
        &h25(),
        &Execution::Single(&hold),
        1,
        &quiet(),
        &never,
        &mut |t, robot| {
            if t >= 0.0 {
                soles.push(robot.sole_positions());
            }
        },
    )
    .unwrap();
    assert_eq!(trace.angle_y.len(), 1001);
    assert!(!trace.fell);
    let (x0, y0) = (trace.angle_x[0], trace.angle_y[0]);
    // StandInit leans the torso forward by about 0.10 rad (docs/nao-model.md §Postures).
    assert!((0.07..0.14).contains(&y0), "settled AngleY {y0}");
    for (x, y) in trace.angle_x.iter().zip(&trace.angle_y) {
        assert!((x - x0).abs() < 0.05 && (y - y0).abs() < 0.05, "{x} {y}");
    }
    let (first, last) = (soles[0], soles[soles.len() - 1]);
    for k in 0..2 {
        let slide = (last[k] - first[k]).truncate().length();
        assert!(slide < 0.001, "foot {k} slid {slide} m");
        assert!(first[k].z.abs() < 0.003, "sole {k} at z {}", first[k].z);
    }
}

#[test]
fn violent_hip_swing_falls_and_angle_y_points_where_it_fell() {
    let violent = hip_whip();
    let (setup, settings) = to_the_floor();
    let mut last = None;
    let trace = run(
        &setup,
        &Execution::Single(&violent),
        1,
        &settings,
        &never,
        &mut |_, robot| {
            let head = robot.world.bodies[robot.torso].position().translation;
            let feet = (robot.sole_positions()[0] + robot.sole_positions()[1]) * 0.5;
            last = Some((head - feet, head.z));
        },
    )
    .unwrap();
    assert!(trace.fell);
    let t = trace.fall_time_s.unwrap();
    assert!(t > 1.0 && t < 1.5, "fell at {t}");
    let (offset, torso_z) = last.unwrap();
    // Lying on the floor: the torso is down, and ahead of the feet where AngleY said so.
    assert!(torso_z < 0.2, "torso still at {torso_z} m");
    assert!(offset.x.abs() > 0.15, "torso only {offset:?} from the feet");
    let at_fall = trace.angle_y[(t * trace.sample_rate_hz).round() as usize];
    assert!(at_fall.abs() > 1.0);
    assert_eq!(
        at_fall > 0.0,
        offset.x > 0.0,
        "AngleY {at_fall}, torso {offset:?} from the feet"
    );
}

#[test]
fn leaning_back_falls_backwards_with_negative_angle_y() {
    let lean = lean_back();
    let mut offset = None;
    let trace = run(
        &h25(),
        &Execution::Single(&lean),
        1,
        &quiet(),
        &never,
        &mut |_, robot| {
            let torso = robot.world.bodies[robot.torso].position().translation;
            offset = Some(torso - (robot.sole_positions()[0] + robot.sole_positions()[1]) * 0.5);
        },
    )
    .unwrap();
    assert!(trace.fell);
    assert!(*trace.angle_y.last().unwrap() < -1.0);
    assert!(offset.unwrap().x < 0.0);
}

#[test]
fn gentle_arm_wave_does_not_fall() {
    let wave = arm_wave();
    let trace = simulate(
        &h25(),
        &Execution::Single(&wave),
        3,
        &Settings::default(),
        &never,
    )
    .unwrap();
    assert!(!trace.fell);
    let y0 = trace.angle_y[0];
    assert!(trace.angle_y.iter().all(|y| (y - y0).abs() < 0.1));
    assert!(trace.angle_x.iter().all(|x| x.abs() < 0.1));
}

#[test]
fn hip_yaw_pitch_joints_stay_coupled() {
    // A keyframe naming only the right joint moves the shared motor.
    let keys = [
        pose(0.5, &[("RHipYawPitch", -0.4)]),
        pose(0.5, &[("LHipYawPitch", 0.0)]),
    ];
    let (l, r) = (
        joint_index(Model::NaoH25, "LHipYawPitch").unwrap(),
        joint_index(Model::NaoH25, "RHipYawPitch").unwrap(),
    );
    let mut worst = 0.0f64;
    let mut deepest = 0.0f64;
    run(
        &h25(),
        &Execution::Single(&keys),
        1,
        &Settings::default(),
        &never,
        &mut |_, robot| {
            let q = robot.joint_angles();
            worst = worst.max((q[l] - q[r]).abs());
            deepest = deepest.min(q[l]);
        },
    )
    .unwrap();
    assert!(deepest < -0.3, "the motor reached {deepest}");
    // The coupling is a stiff but soft constraint: a few milliradians while the motor moves
    // 0.4 rad in 0.5 s (NAO's own gear backlash is of that order).
    assert!(worst < 5e-3, "joints drifted apart by {worst} rad");
}

#[test]
fn a_recording_has_d_f_plus_1_samples() {
    let keys = [pose(1.5, &[("HeadYaw", 0.2)])];
    let exec = Execution::Single(&keys);
    for (rate, samples) in [(100.0, 151), (50.0, 76)] {
        let setup = RobotSetup {
            sample_rate_hz: rate,
            ..h25()
        };
        let trace = simulate(&setup, &exec, 1, &quiet(), &never).unwrap();
        assert_eq!(trace.duration_s, 1.5);
        assert_eq!(trace.angle_x.len(), samples);
        assert_eq!(trace.angle_y.len(), samples);
        let settings = quiet();
        let stepped = trace.simulated_s - settings.settle_s - 1.5;
        assert!(
            (-1e-9..1.0 / settings.step_hz + 1e-9).contains(&stepped),
            "settled and stepped to {} s",
            trace.simulated_s
        );
    }
    // A sequence: P1 (1.5 s), the interpolation into P2 (0.4 s), P2's rest (0.6 s), hold 1 s.
    let p2 = [
        pose(0.4, &[("HeadYaw", 0.0)]),
        pose(0.6, &[("HeadPitch", 0.1)]),
    ];
    let seq = Execution::Sequence {
        primitives: vec![&keys, &p2],
        hold_s: 1.0,
    };
    let trace = simulate(&h25(), &seq, 1, &quiet(), &never).unwrap();
    assert!((trace.duration_s - 3.5).abs() < 1e-12);
    assert_eq!(trace.angle_y.len(), 351);
    assert_eq!(trace.boundaries_s.len(), 4);
    for (got, want) in trace.boundaries_s.iter().zip([0.0, 1.5, 1.9, 2.5]) {
        assert!((got - want).abs() < 1e-12, "{:?}", trace.boundaries_s);
    }
}

#[test]
fn same_seed_is_bit_identical_and_other_seeds_differ_a_little() {
    let wave = arm_wave();
    let exec = Execution::Single(&wave);
    let s = Settings::default();
    let a = simulate(&h25(), &exec, 7, &s, &never).unwrap();
    let b = simulate(&h25(), &exec, 7, &s, &never).unwrap();
    let c = simulate(&h25(), &exec, 8, &s, &never).unwrap();
    let bits = |t: &Trace| -> Vec<u64> {
        t.angle_x
            .iter()
            .chain(&t.angle_y)
            .map(|v| v.to_bits())
            .collect()
    };
    assert_eq!(bits(&a), bits(&b));
    assert_ne!(bits(&a), bits(&c));
    assert_eq!(a.angle_y.len(), c.angle_y.len());
    let gap = a
        .angle_y
        .iter()
        .zip(&c.angle_y)
        .chain(a.angle_x.iter().zip(&c.angle_x))
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max);
    assert!(
        gap > 1e-4 && gap < 0.03,
        "seeds 7 and 8 differ by {gap} rad"
    );
}

#[test]
fn interpolation_time_is_the_longer_of_duration_and_speed_limit() {
    // From StandInit into one keyframe: the timeline's length is that move's time.
    let time = |k: &Keyframe, velocity_fraction, profile| {
        let single = [k.clone()];
        let start = motion::stand_init_pose();
        Timeline::new(
            Model::NaoH25,
            &start,
            &Execution::Single(&single),
            velocity_fraction,
            profile,
        )
        .unwrap()
        .duration_s
    };
    let hip = |d| pose(d, &[("LHipPitch", -0.45 - 0.7)]);
    // 0.7 rad at 0.7 × 6.40239 rad/s.
    let least = 0.7 / (0.7 * 6.40239);
    let t = |k: &Keyframe, p| time(k, 0.7, p);
    assert!((t(&hip(0.1), InterpolationProfile::Linear) - least).abs() < 1e-12);
    assert_eq!(t(&hip(1.0), InterpolationProfile::Linear), 1.0);
    assert!((t(&hip(0.1), InterpolationProfile::MinimumJerk) - least * 15.0 / 8.0).abs() < 1e-12);
    // The slowest joint decides; joints that do not move cost nothing.
    let both = pose(0.0, &[("HeadYaw", 0.5), ("LKneePitch", 0.7 + 0.2)]);
    let expected = (0.5f64 / (0.7 * 8.26797)).max(0.2 / (0.7 * 6.40239));
    assert!((t(&both, InterpolationProfile::Linear) - expected).abs() < 1e-12);
    assert_eq!(
        t(
            &pose(0.3, &[("HeadYaw", 0.0)]),
            InterpolationProfile::Linear
        ),
        0.3
    );
    // Velocity fraction 1.0 is faster.
    let full = time(&hip(0.0), 1.0, InterpolationProfile::Linear);
    assert!((full - 0.7 / 6.40239).abs() < 1e-12);
}

#[test]
fn executions_start_where_the_paper_says() {
    let model = Model::NaoH25;
    let initial = motion::stand_init_pose();
    let yaw = joint_index(model, "HeadYaw").unwrap();
    let pitch = joint_index(model, "HeadPitch").unwrap();
    let p = [
        pose(0.5, &[("HeadYaw", 0.4)]),
        pose(0.5, &[("HeadPitch", 0.2)]),
    ];
    let q = [
        pose(0.5, &[("HeadYaw", -0.3)]),
        pose(0.5, &[("HeadYaw", 0.0)]),
    ];
    let tl = |e: &Execution<'_>| {
        Timeline::new(model, &initial, e, 0.7, InterpolationProfile::Linear).unwrap()
    };

    let single = tl(&Execution::Single(&p));
    assert_eq!(single.start, initial);
    assert_eq!(single.segments.len(), 2);

    let start_single = tl(&Execution::StartSingle(&p));
    assert_eq!(start_single.start[yaw], 0.4);
    assert_eq!(start_single.start[pitch], 0.0);
    assert_eq!(start_single.segments.len(), 1);
    assert_eq!(start_single.end_pose()[pitch], 0.2);

    let interpolation = tl(&Execution::Interpolation { from: &p, to: &q });
    assert_eq!(
        (interpolation.start[yaw], interpolation.start[pitch]),
        (0.4, 0.2)
    );
    assert_eq!(interpolation.segments.len(), 1);
    // Joints q's first keyframe does not name keep P's last values.
    assert_eq!(interpolation.end_pose()[yaw], -0.3);
    assert_eq!(interpolation.end_pose()[pitch], 0.2);
    // 0.7 rad of head yaw at 0.7 × 8.26797 rad/s takes 0.12 s: the 0.5 s duration wins.
    assert_eq!(interpolation.duration_s, 0.5);

    let sequence = tl(&Execution::Sequence {
        primitives: vec![&p, &q],
        hold_s: 1.0,
    });
    assert_eq!(sequence.start, initial);
    assert_eq!(sequence.segments.len(), 4);
    assert!((sequence.duration_s - 3.0).abs() < 1e-12);

    // The targets move linearly between keyframes, with the matching velocity.
    let (mut pos, mut vel) = ([0.0; N], [0.0; N]);
    single.target(0.25, &initial, &mut pos, &mut vel);
    assert!((pos[yaw] - 0.2).abs() < 1e-12 && (vel[yaw] - 0.8).abs() < 1e-12);
    single.target(5.0, &initial, &mut pos, &mut vel);
    assert_eq!((pos[yaw], pos[pitch], vel[yaw]), (0.4, 0.2, 0.0));
}

#[test]
fn rejects_what_it_cannot_simulate() {
    let p = [pose(0.5, &[("LHand", 0.5)])];
    let none: [Keyframe; 0] = [];
    let s = quiet();
    assert!(supports(Model::NaoH25) && supports(Model::NaoH21) && !supports(Model::Other));
    let other = RobotSetup::new(Model::Other);
    assert_eq!(
        simulate(&other, &Execution::Single(&p), 1, &s, &never),
        Err(SimError::UnsupportedModel(Model::Other))
    );
    let h21 = RobotSetup::new(Model::NaoH21);
    assert_eq!(
        simulate(&h21, &Execution::Single(&p), 1, &s, &never),
        Err(SimError::UnknownJoint("LHand".into()))
    );
    assert_eq!(
        simulate(&h25(), &Execution::Single(&none), 1, &s, &never),
        Err(SimError::NoKeyframes)
    );
    let bad = [pose(0.5, &[("HeadYaw", f64::NAN)])];
    assert!(matches!(
        simulate(&h25(), &Execution::Single(&bad), 1, &s, &never),
        Err(SimError::InvalidValue(_))
    ));
}

#[test]
fn cancellation_stops_the_run() {
    let wave = arm_wave();
    let polls = AtomicUsize::new(0);
    let cancel_on_third = || polls.fetch_add(1, Ordering::Relaxed) >= 2;
    let result = simulate(
        &h25(),
        &Execution::Single(&wave),
        1,
        &Settings::default(),
        &cancel_on_third,
    );
    assert_eq!(result, Err(SimError::Cancelled));
    assert_eq!(polls.load(Ordering::Relaxed), 3);
}

#[test]
fn h21_stands_and_waves_too() {
    let wave = arm_wave();
    let setup = RobotSetup::new(Model::NaoH21);
    let trace = simulate(
        &setup,
        &Execution::Single(&wave),
        1,
        &Settings::default(),
        &never,
    )
    .unwrap();
    assert!(!trace.fell);
    assert!(
        (0.07..0.14).contains(&trace.angle_y[0]),
        "{}",
        trace.angle_y[0]
    );
}

#[test]
fn body_angles_follow_the_nao_signs() {
    use rapier3d::glamx::{Quat, Vec3};
    // Pitching the top forward (+X) is a rotation about +Y: AngleY > 0.
    let (x, y) = robot::body_angles(Quat::from_axis_angle(Vec3::Y, 0.3));
    assert!(x.abs() < 1e-6 && (y - 0.3).abs() < 1e-6);
    // Leaning right (left side up) is a rotation about +X: AngleX > 0.
    let (x, y) = robot::body_angles(Quat::from_axis_angle(Vec3::X, 0.2));
    assert!((x - 0.2).abs() < 1e-6 && y.abs() < 1e-6);
    // Yaw does not change either.
    let q = Quat::from_axis_angle(Vec3::Z, 1.0) * Quat::from_axis_angle(Vec3::Y, 0.3);
    assert!((robot::body_angles(q).1 - 0.3).abs() < 1e-6);
}

/// A rigid block of the NAO's mass and about its size (0.15 × 0.10 × 0.50 m, 5.2 kg) on the
/// simulator's floor with its solver settings, released at rest tilted 0.2 rad onto its front
/// edge: (pitch, energy above rest) after every step for 2 s.
fn rocking_block(settings: &Settings) -> Vec<(f64, f64)> {
    use rapier3d::glamx::{Quat, Vec3};
    use rapier3d::prelude::*;
    let (half_x, half_z) = (BLOCK_HALF_WIDTH as f32, BLOCK_HALF_HEIGHT as f32);
    let mut world = PhysicsWorld::new();
    world.gravity = Vec3::new(0.0, 0.0, -9.81);
    robot::configure_solver(&mut world.integration_parameters, settings);
    let floor = world.insert_body(RigidBodyBuilder::fixed());
    world.insert_collider(
        ColliderBuilder::new(SharedShape::halfspace(Vec3::Z)).friction(robot::FRICTION as f32),
        Some(floor),
    );
    let tilt = Quat::from_rotation_y(BLOCK_TILT as f32);
    // The front bottom edge on the floor at the origin.
    let centre = -(tilt * Vec3::new(half_x, 0.0, -half_z));
    let body = world.insert_body(
        RigidBodyBuilder::dynamic()
            .translation(centre)
            .rotation(tilt.to_scaled_axis())
            .can_sleep(false),
    );
    world.insert_collider(
        ColliderBuilder::cuboid(half_x, 0.05, half_z)
            .mass(BLOCK_MASS as f32)
            .friction(robot::FRICTION as f32)
            .restitution(0.0),
        Some(body),
    );
    let rest = BLOCK_MASS * 9.81 * BLOCK_HALF_HEIGHT;
    (0..(2.0 * settings.step_hz) as usize)
        .map(|_| {
            world.step();
            let b = &world.bodies[body];
            let energy = b.kinetic_energy() as f64 + BLOCK_MASS * 9.81 * b.translation().z as f64;
            (robot::body_angles(*b.rotation()).1, energy - rest)
        })
        .collect()
}

const BLOCK_HALF_WIDTH: f64 = 0.075;
const BLOCK_HALF_HEIGHT: f64 = 0.25;
const BLOCK_MASS: f64 = 5.2;
const BLOCK_TILT: f64 = 0.2;

/// The rocking energy of a block at rest tilted `theta` onto an edge.
fn rocking_energy(theta: f64) -> f64 {
    let radius = BLOCK_HALF_WIDTH.hypot(BLOCK_HALF_HEIGHT);
    let alpha = (BLOCK_HALF_WIDTH / BLOCK_HALF_HEIGHT).atan();
    BLOCK_MASS * 9.81 * radius * ((alpha - theta.abs()).cos() - alpha.cos())
}

/// (share of the rocking energy lost while pivoting towards the first impact, the energy kept
/// by each of the first three impacts, from the amplitudes either side of it).
fn rocking_losses(settings: &Settings) -> (f64, Vec<f64>) {
    let run = rocking_block(settings);
    let e0 = rocking_energy(BLOCK_TILT);
    // Pivoting down to 0.03 rad, when the other edge is 4.5 mm above the floor: before any
    // step can reach it.
    let pivoted = run
        .iter()
        .position(|(pitch, _)| *pitch < 0.03)
        .expect("it rocks back");
    let pivot_loss = (e0 - run[pivoted - 1].1) / e0;
    let mut amplitudes = vec![BLOCK_TILT];
    for w in run.windows(3) {
        let (before, peak, after) = (w[0].0.abs(), w[1].0.abs(), w[2].0.abs());
        if peak >= before && peak > after && peak > 0.005 {
            amplitudes.push(peak);
        }
    }
    let kept = amplitudes
        .windows(2)
        .take(3)
        .map(|a| rocking_energy(a[1]) / rocking_energy(a[0]))
        .collect();
    (pivot_loss, kept)
}

#[test]
fn a_rocking_block_keeps_its_energy_while_pivoting_and_loses_it_at_housners_rate() {
    // Housner (1963): an impact onto the other edge keeps (1 − 3/2 sin²α)² of a rectangular
    // block's rocking energy, α its slenderness angle; rigid pivoting loses none.
    let alpha = (BLOCK_HALF_WIDTH / BLOCK_HALF_HEIGHT).atan();
    let housner = (1.0 - 1.5 * alpha.sin().powi(2)).powi(2);
    // The reference is rigid-body physics within 1 %. The 100 Hz step loses about 3 % while
    // pivoting and keeps 0.55–0.68 instead of 0.77 at an impact (docs/simulation.md §Speed and
    // fidelity): bounded here so that a change making it worse fails.
    for (settings, pivot_tolerance, impact_tolerance) in [
        (Settings::high_fidelity(), 0.005, 0.02),
        (Settings::default(), 0.04, 0.25),
    ] {
        let (pivot_loss, kept) = rocking_losses(&settings);
        println!(
            "{} Hz x {}: pivot loss {pivot_loss:.4}, kept per impact {kept:.3?} (Housner {housner:.3})",
            settings.step_hz, settings.solver_iterations
        );
        assert!(pivot_loss.abs() < pivot_tolerance, "{pivot_loss}");
        assert_eq!(kept.len(), 3);
        for k in kept {
            assert!((k - housner).abs() < impact_tolerance, "{k} vs {housner}");
        }
    }
}

#[test]
fn a_free_flying_limp_robot_loses_energy_only_to_joint_damping() {
    // No gravity, no contact, servos off: all the kinetic energy the joints lose must be the
    // work of the joint damping, ∫ Σ c·q̇² dt, at either setting.
    for settings in [Settings::high_fidelity(), Settings::default()] {
        let variation = Variation {
            gain_scale: [0.0; N],
            ..Variation::NOMINAL
        };
        let mut robot = World::new(Model::NaoH25, &settings, &variation).unwrap();
        robot.place(&motion::initial_pose(Model::NaoH25, &Default::default()).unwrap());
        robot.set_free_flight(1.0);
        robot.step();
        let (start, mut power) = robot.energy();
        let dt = 1.0 / settings.step_hz;
        let mut dissipated = 0.0;
        for _ in 0..(0.3 * settings.step_hz) as usize {
            robot.step();
            let (_, now) = robot.energy();
            dissipated += 0.5 * (power + now) * dt;
            power = now;
        }
        let (end, _) = robot.energy();
        let unexplained = (start - end - dissipated) / start;
        println!(
            "{} Hz x {}: kinetic {start:.4} J -> {end:.4} J, damping {dissipated:.4} J, unexplained {unexplained:.4}",
            settings.step_hz, settings.solver_iterations
        );
        assert!(dissipated > 0.05 * start, "{dissipated}");
        assert!(unexplained.abs() < 0.02, "{unexplained}");
    }
}

#[test]
fn the_wide_family_spans_its_ranges_and_the_paper_family_leaves_the_rest_nominal() {
    let spread = |values: &[f64], low: f64, high: f64| {
        let (min, max) = values
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
        assert!(
            min >= low && max <= high,
            "{min} {max} outside {low} {high}"
        );
        assert!(
            max - min > 0.8 * (high - low),
            "{min} {max} cover too little of {low} {high}"
        );
    };
    let wide: Vec<Draws> = (1..300)
        .map(|seed| draws(seed, &Perturbation::WIDE))
        .collect();
    let pick = |f: fn(&Draws) -> f64| wide.iter().map(f).collect::<Vec<f64>>();
    spread(&pick(|d| d.variation.gain_scale[0]), 0.8, 1.2);
    spread(
        &pick(|d| robot::FRICTION * d.variation.friction_scale),
        0.6,
        1.0,
    );
    spread(&pick(|d| d.velocity_offset), -0.05, 0.05);
    spread(&pick(|d| d.variation.toe_offset_m), -0.005, 0.005);
    spread(&pick(|d| d.variation.damping_scale.log2()), -1.0, 1.0);
    for seed in 1..50 {
        let (paper, wide) = (
            draws(seed, &Perturbation::PAPER),
            draws(seed, &Perturbation::WIDE),
        );
        assert_eq!(paper.velocity_offset, 0.0);
        assert_eq!(paper.variation.toe_offset_m, 0.0);
        assert_eq!(paper.variation.damping_scale, 1.0);
        // The families share the order of the draws: the wide one scales the same numbers.
        let paper_gain = paper.variation.gain_scale[3] - 1.0;
        let wide_gain = wide.variation.gain_scale[3] - 1.0;
        assert!((wide_gain - 2.0 * paper_gain).abs() < 1e-12);
    }
}

#[test]
fn a_wide_run_moves_at_its_own_speed_on_its_own_soles() {
    // A velocity-limited move: its time follows the drawn velocity fraction.
    let squat = [pose(
        0.0,
        &[
            ("HipPitch", -0.9),
            ("KneePitch", 1.6),
            ("AnklePitch", -0.75),
        ],
    )];
    let settings = Settings {
        perturbation: Perturbation::WIDE,
        ..Settings::default()
    };
    let nominal = simulate(&h25(), &Execution::Single(&squat), 0, &quiet(), &never).unwrap();
    let mut durations = Vec::new();
    for seed in 1..4 {
        let run = simulate(&h25(), &Execution::Single(&squat), seed, &settings, &never).unwrap();
        let expected =
            nominal.duration_s * 0.7 / (0.7 + draws(seed, &Perturbation::WIDE).velocity_offset);
        assert!(
            (run.duration_s - expected).abs() < 1e-9,
            "{} vs {expected}",
            run.duration_s
        );
        assert!(!run.fell);
        durations.push(run.duration_s);
    }
    assert!(durations.windows(2).all(|w| w[0] != w[1]), "{durations:?}");
}

#[test]
fn static_balance_of_stand_init_matches_the_kinematic_derivation() {
    // docs/nao-model.md §Postures: StandInit's centre of mass is 23.3 mm ahead of the ankles
    // (the kinematics and masses give it independently of rapier); the sole box runs from 55 mm
    // behind them to 95 mm ahead.
    for model in [Model::NaoH25, Model::NaoH21] {
        let balance = static_balance(model, &stand_init(model)).unwrap();
        assert!(
            (balance.toe_margin_m - 0.0717).abs() < 0.002
                && (balance.heel_margin_m - 0.0783).abs() < 0.002,
            "{model:?}: {balance:?}"
        );
    }
    // Leaning on the ankles moves it forward by about the CoM height times the lean.
    let mut leaning = stand_init(Model::NaoH25);
    for ankle in ["LAnklePitch", "RAnklePitch"] {
        *leaning.get_mut(ankle).unwrap() -= 0.1;
    }
    let lean = static_balance(Model::NaoH25, &leaning).unwrap();
    let moved = 0.0717 - lean.toe_margin_m;
    assert!((0.02..0.035).contains(&moved), "{lean:?}");
}

#[test]
fn angles_wrap_into_minus_pi_to_pi_keeping_their_direction() {
    use std::f64::consts::{PI, TAU};
    assert_eq!(wrap_angle(PI), PI);
    assert_eq!(wrap_angle(-PI), PI, "−π is π: the range is half-open at −π");
    assert_eq!(wrap_angle(0.25), 0.25);
    // A sweep over ±5,100 rad (the reported 5,093 rad included), steps not commensurate with π.
    for k in -200_000..=200_000 {
        let angle = k as f64 * 0.025_5;
        let wrapped = wrap_angle(angle);
        assert!(-PI < wrapped && wrapped <= PI, "{angle} -> {wrapped}");
        let turns = (angle - wrapped) / TAU;
        assert!((turns - turns.round()).abs() < 1e-9, "{angle} -> {wrapped}");
    }
}

#[test]
fn falls_report_angles_in_range_and_turn_the_torso_well_under_the_divergence_bound() {
    let (setup, settings) = to_the_floor();
    for (motion, name) in [(hip_whip(), "hip whip"), (lean_back(), "lean back")] {
        let mut fastest: f64 = 0.0;
        let trace = run(
            &setup,
            &Execution::Single(&motion),
            1,
            &settings,
            &never,
            &mut |_, robot| fastest = fastest.max(robot.motion_state().0),
        )
        .unwrap();
        assert!(trace.fell, "{name}");
        for angle in trace.angle_x.iter().chain(&trace.angle_y) {
            assert!(
                -std::f64::consts::PI < *angle && *angle <= std::f64::consts::PI,
                "{name}: {angle}"
            );
        }
        // The fall and the impact stay within the 40 rad/s MAX_TORSO_SPEED's comment argues.
        println!("{name}: the torso turned at up to {fastest:.1} rad/s");
        assert!(fastest < MAX_TORSO_SPEED / 2.0, "{name}: {fastest} rad/s");
    }
}

#[test]
fn a_state_beyond_what_a_nao_can_do_is_an_error_naming_its_cause() {
    assert_eq!(check_state((MAX_TORSO_SPEED, true), 0.5), Ok(()));
    let too_fast = check_state((MAX_TORSO_SPEED * 3.0, true), 0.5).unwrap_err();
    assert_eq!(
        too_fast,
        SimError::Diverged {
            at_s: 0.5,
            cause: Divergence::TooFast(MAX_TORSO_SPEED * 3.0)
        }
    );
    assert_eq!(
        too_fast.to_string(),
        "the simulation diverged 0.500 s into the execution: the torso turns at 240.0 rad/s, \
         beyond the 80 rad/s a NAO can reach"
    );
    for state in [(f64::NAN, true), (f64::INFINITY, true), (1.0, false)] {
        assert_eq!(
            check_state(state, -0.1),
            Err(SimError::Diverged {
                at_s: -0.1,
                cause: Divergence::NonFinite
            }),
            "{state:?}"
        );
    }
    assert!(
        check_state((1.0, false), 2.0)
            .unwrap_err()
            .to_string()
            .contains("not a finite number")
    );

    // A robot set spinning shows it after the next step: the state check reads the solver's.
    let settings = quiet();
    let mut robot = World::new(Model::NaoH25, &settings, &Variation::NOMINAL).unwrap();
    robot.place(&motion::initial_pose(Model::NaoH25, &Default::default()).unwrap());
    robot.step();
    assert_eq!(check_state(robot.motion_state(), 0.0), Ok(()));
    robot.spin_torso(rapier3d::glamx::Vec3::new(0.0, 500.0, 0.0));
    robot.step();
    let (speed, finite) = robot.motion_state();
    assert!(finite && speed > MAX_TORSO_SPEED, "{speed} rad/s");
    assert!(matches!(
        check_state((speed, finite), 0.01),
        Err(SimError::Diverged {
            cause: Divergence::TooFast(_),
            ..
        })
    ));
}
