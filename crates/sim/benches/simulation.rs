//! Speed and fidelity of the NAO simulator (docs/simulation.md §Speed and fidelity).
//!
//! `cargo bench -p profeasm-sim --bench simulation` runs two suites at `Settings::default()` and
//! at `Settings::high_fidelity()`, seeds 0 (no perturbation) to 9:
//! - `test`: 14 test motions (standing, waves, squats, bows, kicks, sways and falls);
//! - `charades`: the 48 sequences of the shipped charades library (examples/charades/) on the
//!   H25 at velocity fraction 0.7, as the experiment's simulation condition runs them.
//!
//! For each motion it prints the reference's outcome per seed (`Y1.23`: fell on AngleY at
//! 1.23 s; `ok0.42`: stood, peak |angle| 0.42 rad) and where the candidate differs, then per
//! setting: runs with the reference's outcome, runs whose fall time is within 0.05 s too,
//! motions whose majority outcome over the seeds is the reference's, and simulated seconds per
//! CPU second (settling included; CPU time of the whole process, so it is a per-core figure
//! whatever the number of threads).
//! `… -- HZ ITERS [HZ ITERS …]` checks other settings. Environment: `SUITE=test|charades`,
//! `PERTURBATION=wide` the family of seeds 1 and up (default `paper`),
//! `SEEDS=0,1` the seeds, `ONLY=stand,squat` the motions (charades: `Sad1-Angry2-Surprised1`),
//! `MODEL=nao-h21` the test suite's model, `THREADS=1` the threads (default: every core),
//! `WALL=1` wall time instead of CPU time, `SPEED_ONLY=1` the speed alone (no reference runs).
use profeasm_core::domain::{Axis, Keyframe, Model};
use profeasm_sim::{
    self as sim, Execution, Perturbation, PerturbationFamily, RobotSetup, Settings,
};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use profeasm_test_support::motions::{arm_wave, hip_whip, lean_back, pose};

/// A motion to simulate: the primitives executed as one sequence with a 1 s hold.
struct Motion {
    name: String,
    model: Model,
    velocity_fraction: f64,
    primitives: Vec<Vec<Keyframe>>,
}

/// The test suite: (name, velocity fraction, primitives).
fn test_motions() -> Vec<(&'static str, f64, Vec<Vec<Keyframe>>)> {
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

/// One primitive of the shipped charades library.
#[derive(serde::Deserialize)]
struct LibraryPrimitive {
    name: String,
    labels: Vec<String>,
    keyframes: Vec<Keyframe>,
}

/// The 48 charades sequences: one primitive per label, the labels in every order.
fn charades_motions() -> Vec<Motion> {
    let library: Vec<LibraryPrimitive> =
        serde_json::from_str(include_str!("../../../examples/charades/library.json"))
            .expect("the charades library parses");
    let labels = ["angry", "sad", "surprised"];
    let with = |label: &str| -> Vec<&LibraryPrimitive> {
        library.iter().filter(|p| p.labels[0] == label).collect()
    };
    let orders = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let mut out = Vec::new();
    for order in orders {
        for a in with(labels[order[0]]) {
            for b in with(labels[order[1]]) {
                for c in with(labels[order[2]]) {
                    out.push(Motion {
                        name: format!("{}-{}-{}", a.name, b.name, c.name),
                        model: Model::NaoH25,
                        velocity_fraction: 0.7,
                        primitives: vec![
                            a.keyframes.clone(),
                            b.keyframes.clone(),
                            c.keyframes.clone(),
                        ],
                    });
                }
            }
        }
    }
    out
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

/// One run: the trace and the seconds it simulated (settling included).
fn run(
    motion: &Motion,
    settings: &Settings,
    seed: u64,
    family: PerturbationFamily,
) -> (sim::Trace, f64) {
    let setup = RobotSetup {
        velocity_fraction: motion.velocity_fraction,
        ..RobotSetup::new(motion.model)
    };
    let exec = Execution::Sequence {
        primitives: motion.primitives.iter().map(|p| p.as_slice()).collect(),
        hold_s: 1.0,
    };
    let perturbation = if seed == 0 {
        Perturbation::NONE
    } else {
        family.into()
    };
    let s = Settings {
        perturbation,
        fall_axis: Axis::Both,
        ..settings.clone()
    };
    let trace = sim::simulate(&setup, &exec, seed, &s, &|| false).expect("simulates");
    let simulated = s.settle_s + (trace.angle_y.len() - 1) as f64 / trace.sample_rate_hz;
    (trace, simulated)
}

/// Every (motion, seed) run of one setting, spread over `threads`; the traces in
/// motion-major order, the simulated seconds and the seconds it took.
fn run_all(
    motions: &[Motion],
    seeds: &[u64],
    settings: &Settings,
    threads: usize,
    family: PerturbationFamily,
) -> (Vec<sim::Trace>, f64, f64) {
    let count = motions.len() * seeds.len();
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<(sim::Trace, f64)>>> = Mutex::new(vec![None; count]);
    let wall = std::env::var("WALL").is_ok();
    let (t, c) = (Instant::now(), cpu_s());
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= count {
                        break;
                    }
                    let ran = run(
                        &motions[i / seeds.len()],
                        settings,
                        seeds[i % seeds.len()],
                        family,
                    );
                    results.lock().expect("not poisoned")[i] = Some(ran);
                }
            });
        }
    });
    let took = if wall {
        t.elapsed().as_secs_f64()
    } else {
        cpu_s() - c
    };
    let (traces, simulated): (Vec<_>, Vec<_>) = results
        .into_inner()
        .expect("not poisoned")
        .into_iter()
        .map(|r| r.expect("every run ran"))
        .unzip();
    (traces, simulated.iter().sum(), took)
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

/// What the speed is measured against.
fn clock_name() -> &'static str {
    if std::env::var("WALL").is_ok() {
        "wall"
    } else {
        "CPU"
    }
}

/// Whether more than half of the runs fell.
fn majority_falls(runs: &[sim::Trace]) -> bool {
    2 * runs.iter().filter(|t| t.fell).count() > runs.len()
}

/// How one setting compares with the reference.
#[derive(Default)]
struct Agreement {
    same_outcome: usize,
    same_fall_time: usize,
    runs: usize,
    same_majority: usize,
    motions: usize,
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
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
        .unwrap_or_else(|_| "0,1,2,3,4,5,6,7,8,9".into())
        .split(',')
        .map(|s| s.parse().expect("seed"))
        .collect();
    let threads = std::env::var("THREADS")
        .ok()
        .and_then(|t| t.parse().ok())
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let model = std::env::var("MODEL")
        .ok()
        .and_then(|m| Model::parse(&m))
        .unwrap_or(Model::NaoH25);
    let family: PerturbationFamily = std::env::var("PERTURBATION")
        .map_or(Ok(PerturbationFamily::Paper), |f| f.parse())
        .expect("PERTURBATION is paper or wide");
    let suite = std::env::var("SUITE").ok();
    let only = std::env::var("ONLY").ok();
    let mut motions: Vec<Motion> = Vec::new();
    if suite.as_deref().is_none_or(|s| s == "test") {
        motions.extend(
            test_motions()
                .into_iter()
                .map(|(name, vf, primitives)| Motion {
                    name: name.to_string(),
                    model,
                    velocity_fraction: vf,
                    primitives,
                }),
        );
    }
    if suite.as_deref().is_none_or(|s| s == "charades") {
        motions.extend(charades_motions());
    }
    motions.retain(|m| {
        only.as_ref()
            .is_none_or(|o| o.split(',').any(|n| n == m.name))
    });
    let ran: Vec<_> = candidates
        .iter()
        .map(|c| run_all(&motions, &seeds, c, threads, family))
        .collect();
    if std::env::var("SPEED_ONLY").is_ok() {
        for (c, (_, simulated, took)) in candidates.iter().zip(&ran) {
            println!(
                "{} Hz x {} iterations: {:.1} simulated s per {} s ({simulated:.0} s in {took:.1} s)",
                c.step_hz,
                c.solver_iterations,
                simulated / took,
                clock_name()
            );
        }
        return;
    }
    let reference = Settings::high_fidelity();
    let (refs, _, _) = run_all(&motions, &seeds, &reference, threads, family);

    let width = motions.iter().map(|m| m.name.len()).max().unwrap_or(0);
    print!("{:width$}  {:>11}", "motion", "setting");
    for seed in &seeds {
        print!(" {:>9}", format!("seed {seed}"));
    }
    println!();
    let mut totals: Vec<Agreement> = candidates.iter().map(|_| Agreement::default()).collect();
    for (m, motion) in motions.iter().enumerate() {
        let runs = m * seeds.len()..(m + 1) * seeds.len();
        let reference_runs = &refs[runs.clone()];
        print!(
            "{:width$}  {:>11}",
            motion.name,
            format!("{} x {}", reference.step_hz, reference.solver_iterations)
        );
        for r in reference_runs {
            print!(" {:>9}", outcome(r));
        }
        println!();
        for ((c, (traces, _, _)), total) in candidates.iter().zip(&ran).zip(totals.iter_mut()) {
            let candidate_runs = &traces[runs.clone()];
            let same_majority = majority_falls(candidate_runs) == majority_falls(reference_runs);
            print!(
                "{:width$}  {:>11}",
                if same_majority {
                    ""
                } else {
                    "  majority differs"
                },
                format!("{} x {}", c.step_hz, c.solver_iterations)
            );
            for (trace, r) in candidate_runs.iter().zip(reference_runs) {
                let same_outcome = trace.fell == r.fell;
                let same_time = same_outcome
                    && match (trace.fall_time_s, r.fall_time_s) {
                        (Some(a), Some(b)) => (a - b).abs() <= 0.05 + 1e-9,
                        _ => true,
                    };
                total.same_outcome += same_outcome as usize;
                total.same_fall_time += same_time as usize;
                total.runs += 1;
                let mark = if !same_outcome {
                    '!'
                } else if !same_time {
                    '~'
                } else {
                    ' '
                };
                print!(" {:>8}{mark}", outcome(trace));
            }
            println!();
            total.same_majority += same_majority as usize;
            total.motions += 1;
        }
    }
    for ((c, (_, simulated, took)), total) in candidates.iter().zip(&ran).zip(&totals) {
        println!(
            "{} Hz x {} iterations: the reference's outcome in {} of {} runs (fall time within 0.05 s in {}), its majority outcome on {} of {} motions; {:.1} simulated s per {} s ({simulated:.0} s in {took:.1} s)",
            c.step_hz,
            c.solver_iterations,
            total.same_outcome,
            total.runs,
            total.same_fall_time,
            total.same_majority,
            total.motions,
            simulated / took,
            if std::env::var("WALL").is_ok() {
                "wall"
            } else {
                "CPU"
            },
        );
    }
}
