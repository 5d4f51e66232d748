//! Speed and fidelity of the NAO simulator (docs/simulation.md §Speed and fidelity).
//!
//! `cargo bench -p profeasm-sim --bench simulation` runs every test motion at `Settings::default()`
//! and at `Settings::high_fidelity()` for seeds 0 (no perturbation) to 3, and prints per motion
//! whether (and when) it fell, whether the default setting agrees (same outcome, fall time
//! within 0.05 s) and how many simulated seconds the default setting computes per CPU second
//! of this single-threaded process (settling included).
//! `cargo bench -p profeasm-sim --bench simulation -- HZ ITERS [HZ ITERS …]` checks other settings.
//! `SEEDS=0,1` picks the seeds, `ONLY=stand,squat` the motions, `MODEL=nao-h21` the model; `WALL=1` measures wall time
//! instead of CPU time.
use profeasm_core::domain::{Axis, Keyframe, Model};
use profeasm_sim::{self as sim, Execution, Perturbation, RobotSetup, Settings};
use std::time::Instant;

#[path = "../src/test_motions.rs"]
mod test_motions;
use test_motions::{arm_wave, hip_whip, lean_back, pose};

/// (name, velocity fraction, primitives executed as a sequence with a 1 s hold)
type Motion = (&'static str, f64, Vec<Vec<Keyframe>>);

fn motions() -> Vec<Motion> {
    vec![
        ("stand", 0.7, vec![vec![pose(3.0, &[])]]),
        (
            "violent_hips",
            1.0,
            vec![vec![
                pose(
                    1.0,
                    &[("HipPitch", -0.45), ("KneePitch", 0.0), ("AnklePitch", 0.0)],
                ),
                pose(0.0, &[("HipPitch", -1.5)]),
            ]],
        ),
        ("hip_whip", 1.0, vec![hip_whip()]),
        ("arm_wave", 0.7, vec![arm_wave()]),
        (
            "squat",
            0.7,
            vec![vec![
                pose(
                    0.8,
                    &[
                        ("HipPitch", -0.9),
                        ("KneePitch", 1.6),
                        ("AnklePitch", -0.75),
                    ],
                ),
                pose(
                    0.8,
                    &[
                        ("HipPitch", -0.45),
                        ("KneePitch", 0.7),
                        ("AnklePitch", -0.35),
                    ],
                ),
            ]],
        ),
        ("lean_back_fall", 0.7, vec![lean_back()]),
        (
            "lean_forward_fall",
            0.7,
            vec![vec![pose(
                0.3,
                &[("AnklePitch", -0.9), ("KneePitch", 0.3), ("HipPitch", -0.6)],
            )]],
        ),
        (
            "arms_fast_seq",
            1.0,
            vec![
                vec![
                    pose(0.2, &[("ShoulderPitch", -1.5)]),
                    pose(0.2, &[("ShoulderPitch", 1.5)]),
                ],
                vec![
                    pose(0.3, &[("HipPitch", -0.8)]),
                    pose(0.3, &[("HipPitch", -0.45)]),
                ],
            ],
        ),
        (
            "side_fall",
            0.7,
            vec![vec![pose(
                0.4,
                &[
                    ("LHipRoll", 0.5),
                    ("RHipRoll", 0.3),
                    ("LAnkleRoll", -0.1),
                    ("RAnkleRoll", 0.2),
                ],
            )]],
        ),
        (
            "deep_squat_fast",
            1.0,
            vec![vec![pose(
                0.0,
                &[
                    ("HipPitch", -1.4),
                    ("KneePitch", 2.1),
                    ("AnklePitch", -1.18),
                ],
            )]],
        ),
        (
            "bow",
            0.7,
            vec![vec![
                pose(
                    0.8,
                    &[
                        ("HipPitch", -1.0),
                        ("KneePitch", 0.7),
                        ("AnklePitch", -0.1),
                        ("ShoulderPitch", 1.6),
                    ],
                ),
                pose(
                    0.8,
                    &[
                        ("HipPitch", -0.45),
                        ("KneePitch", 0.7),
                        ("AnklePitch", -0.35),
                        ("ShoulderPitch", 1.4),
                    ],
                ),
            ]],
        ),
        (
            "head_and_arms",
            0.7,
            vec![
                vec![
                    pose(0.3, &[("HeadYaw", 1.0), ("HeadPitch", -0.5)]),
                    pose(0.3, &[("HeadYaw", -1.0), ("HeadPitch", 0.4)]),
                ],
                vec![
                    pose(
                        0.3,
                        &[
                            ("ShoulderRoll", 0.0),
                            ("LShoulderRoll", 1.2),
                            ("RShoulderRoll", -1.2),
                        ],
                    ),
                    pose(0.3, &[("ShoulderPitch", 0.0)]),
                ],
                vec![pose(
                    0.5,
                    &[
                        ("ShoulderPitch", 1.4),
                        ("LShoulderRoll", 0.3),
                        ("RShoulderRoll", -0.3),
                        ("HeadYaw", 0.0),
                        ("HeadPitch", 0.0),
                    ],
                )],
            ],
        ),
        (
            "kick_like",
            0.7,
            vec![vec![
                pose(
                    0.6,
                    &[
                        ("LHipRoll", -0.15),
                        ("RHipRoll", -0.15),
                        ("LAnkleRoll", 0.15),
                        ("RAnkleRoll", 0.15),
                    ],
                ),
                pose(
                    0.4,
                    &[
                        ("LHipPitch", -0.9),
                        ("LKneePitch", 1.3),
                        ("LAnklePitch", -0.4),
                    ],
                ),
                pose(
                    0.2,
                    &[
                        ("LHipPitch", -0.9),
                        ("LKneePitch", 0.2),
                        ("LAnklePitch", 0.1),
                    ],
                ),
                pose(
                    0.4,
                    &[
                        ("LHipPitch", -0.45),
                        ("LKneePitch", 0.7),
                        ("LAnklePitch", -0.35),
                    ],
                ),
                pose(
                    0.6,
                    &[
                        ("LHipRoll", 0.0),
                        ("RHipRoll", 0.0),
                        ("LAnkleRoll", 0.0),
                        ("RAnkleRoll", 0.0),
                    ],
                ),
            ]],
        ),
        (
            "side_sway",
            0.7,
            vec![vec![
                pose(
                    0.5,
                    &[
                        ("LHipRoll", 0.2),
                        ("RHipRoll", 0.2),
                        ("LAnkleRoll", -0.2),
                        ("RAnkleRoll", -0.2),
                    ],
                ),
                pose(
                    0.5,
                    &[
                        ("LHipRoll", -0.2),
                        ("RHipRoll", -0.2),
                        ("LAnkleRoll", 0.2),
                        ("RAnkleRoll", 0.2),
                    ],
                ),
                pose(
                    0.5,
                    &[
                        ("LHipRoll", 0.0),
                        ("RHipRoll", 0.0),
                        ("LAnkleRoll", 0.0),
                        ("RAnkleRoll", 0.0),
                    ],
                ),
            ]],
        ),
    ]
}

/// CPU time of this process (user + system), seconds, from /proc (Linux; 10 ms ticks).
fn cpu_s() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = stat.rsplit(')').next().unwrap_or("");
    let f: Vec<f64> = after
        .split_whitespace()
        .map(|v| v.parse().unwrap_or(0.0))
        .collect();
    if f.len() > 13 {
        (f[11] + f[12]) / 100.0
    } else {
        f64::NAN
    }
}

/// One run: the trace, the seconds it took, and the seconds it simulated (settling included).
fn run(model: Model, motion: &Motion, settings: &Settings, seed: u64) -> (sim::Trace, f64, f64) {
    let (_, vf, prims) = motion;
    let setup = RobotSetup {
        velocity_fraction: *vf,
        ..RobotSetup::new(model)
    };
    let exec = Execution::Sequence {
        primitives: prims.iter().map(|p| p.as_slice()).collect(),
        hold_s: 1.0,
    };
    let perturbation = if seed == 0 {
        Perturbation::NONE
    } else {
        Perturbation::default()
    };
    let s = Settings {
        perturbation,
        fall_axis: Axis::Both,
        ..settings.clone()
    };
    let wall = std::env::var("WALL").is_ok();
    let (t, c) = (Instant::now(), cpu_s());
    let trace = sim::simulate(&setup, &exec, seed, &s, &|| false).expect("simulates");
    let took = if wall {
        t.elapsed().as_secs_f64()
    } else {
        cpu_s() - c
    };
    let simulated = s.settle_s + (trace.angle_y.len() - 1) as f64 / trace.sample_rate_hz;
    (trace, took, simulated)
}

fn outcome(t: &sim::Trace) -> String {
    match (t.fall_time_s, t.fall_axis) {
        (Some(time), Some(axis)) => format!("{axis:?}{time:.2}"),
        _ => {
            let peak = t
                .angle_y
                .iter()
                .chain(&t.angle_x)
                .fold(0.0f64, |a, b| a.max(b.abs()));
            format!("ok{peak:.2}")
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut candidates: Vec<Settings> = args
        .chunks(2)
        .filter(|c| c.len() == 2)
        .map(|c| Settings {
            step_hz: c[0].parse().expect("HZ"),
            solver_iterations: c[1].parse().expect("ITERS"),
            ..Settings::default()
        })
        .collect();
    if candidates.is_empty() {
        candidates.push(Settings::default());
    }
    let seeds: Vec<u64> = std::env::var("SEEDS")
        .unwrap_or_else(|_| "0,1,2,3".into())
        .split(',')
        .map(|s| s.parse().expect("seed"))
        .collect();
    let reference = Settings::high_fidelity();
    let model = std::env::var("MODEL")
        .ok()
        .and_then(|m| Model::parse(&m))
        .unwrap_or(Model::NaoH25);
    let only = std::env::var("ONLY").ok();
    let motions: Vec<Motion> = motions()
        .into_iter()
        .filter(|m| only.as_ref().is_none_or(|o| o.split(',').any(|n| n == m.0)))
        .collect();
    print!("{:>6}", "seed");
    for (name, _, _) in &motions {
        print!(" {:>10}", &name[..name.len().min(10)]);
    }
    println!();
    let mut totals = vec![(0.0, 0.0, 0usize, 0usize); candidates.len()];
    for &seed in &seeds {
        let refs: Vec<_> = motions
            .iter()
            .map(|m| run(model, m, &reference, seed).0)
            .collect();
        print!("{seed:>6}");
        for r in &refs {
            print!(" {:>10}", outcome(r));
        }
        println!(
            "   reference {} Hz x {}",
            reference.step_hz, reference.solver_iterations
        );
        for (c, total) in candidates.iter().zip(totals.iter_mut()) {
            print!("{:>6}", "");
            for (m, r) in motions.iter().zip(&refs) {
                let (trace, took, simulated) = run(model, m, c, seed);
                total.0 += simulated;
                total.1 += took;
                let agrees = trace.fell == r.fell
                    && match (trace.fall_time_s, r.fall_time_s) {
                        (Some(a), Some(b)) => (a - b).abs() <= 0.05 + 1e-9,
                        _ => true,
                    };
                total.2 += agrees as usize;
                total.3 += 1;
                print!(" {:>9}{}", outcome(&trace), if agrees { ' ' } else { '!' });
            }
            println!("   {} Hz x {}", c.step_hz, c.solver_iterations);
        }
    }
    for (c, (simulated, took, agree, all)) in candidates.iter().zip(totals) {
        println!(
            "{model} at {} Hz x {} iterations: {:.1} simulated s per {} s ({simulated:.0} s in {took:.1} s); agrees with the reference on {agree} of {all} runs",
            c.step_hz,
            c.solver_iterations,
            simulated / took,
            if std::env::var("WALL").is_ok() {
                "wall"
            } else {
                "CPU"
            },
        );
    }
}
