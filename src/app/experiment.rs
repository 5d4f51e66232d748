//! The paper's charades experiment (Section 4), end to end in our simulator: record the
//! single, start_single and interpolation executions of the charades library, run all 48
//! sequences as seeded trials for the truth, sweep inertialMultiplier 10..100, and write the
//! report and the Fig. 2 and Fig. 3 analogues. Synchronous; simulations run on every core.

use profeasm_core::algorithms::{LabelOrder, Params, generate_sequences};
use profeasm_core::batch::{self, Iterations};
use profeasm_core::domain::{Axis, Keyframe, Model, Name, RecordingKey};
use profeasm_core::figures::{self, AngleFigure, PrPoint};
use profeasm_core::scoring::{PAPER_MULTIPLIERS, Point, Scores, majority_fell, recommend, sweep};
use profeasm_sim::{self, Execution, RobotSetup, Settings};
use serde::Deserialize;
use serde_json::json;
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// The library shipped with the project, in the shape `POST …/primitives` takes.
pub const CHARADES_LIBRARY: &str = include_str!("../../examples/charades/library.json");
const LABELS: [&str; 3] = ["angry", "sad", "surprised"];
/// Seeded runs per sequence for the truth, and per primitive for the stability check.
pub const TRIAL_RUNS: u64 = 10;

#[derive(Debug, Clone, Deserialize)]
pub struct LibraryPrimitive {
    pub name: Name,
    pub labels: Vec<String>,
    pub keyframes: Vec<Keyframe>,
}

/// One run of the experiment: the paper's simulation, or its real-robot run.
#[derive(Debug, Clone, Copy)]
pub struct Condition {
    pub name: &'static str,
    pub model: Model,
    pub velocity_fraction: f64,
    /// m, the iterations of every recording.
    pub iterations: u64,
}

/// The two conditions of the paper: Webots' H25 at 70 % speed with m = 10 (here m as asked),
/// and the real H21 at 40 % with m = 1.
pub fn conditions(iterations: u64) -> [Condition; 2] {
    [
        Condition {
            name: "simulation-h25",
            model: Model::NaoH25,
            velocity_fraction: 0.7,
            iterations,
        },
        Condition {
            name: "real-robot-analogue-h21",
            model: Model::NaoH21,
            velocity_fraction: 0.4,
            iterations: 1,
        },
    ]
}

/// The library's keyframes for a model: joints the model lacks (the H21's wrists and hands)
/// are dropped, as that robot cannot move them.
fn keyframes_for(model: Model, keyframes: &[Keyframe]) -> Vec<Keyframe> {
    keyframes
        .iter()
        .map(|k| Keyframe {
            duration_s: k.duration_s,
            joints: k
                .joints
                .iter()
                .filter(|(j, _)| profeasm_core::nao::find_joint(model, j).is_some())
                .map(|(j, v)| (j.clone(), *v))
                .collect(),
        })
        .collect()
}

/// Runs `count` simulations on every core; `task(i)` is the i-th.
fn parallel<T: Send>(
    count: usize,
    task: impl Fn(usize) -> T + Sync,
    progress: &(dyn Fn(usize) + Sync),
) -> Vec<T> {
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<T>>> = Mutex::new((0..count).map(|_| None).collect());
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get());
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= count {
                        break;
                    }
                    let result = task(i);
                    results.lock().expect("not poisoned")[i] = Some(result);
                    progress(done.fetch_add(1, Ordering::Relaxed) + 1);
                }
            });
        }
    });
    results
        .into_inner()
        .expect("not poisoned")
        .into_iter()
        .map(|r| r.expect("every task ran"))
        .collect()
}

/// The seed of a run: fixed per condition, kind of run, subject and iteration, so the same
/// command gives the same numbers.
fn seed(condition: usize, what: u64, subject: usize, run: u64) -> u64 {
    profeasm_sim::iteration_seed(
        ((condition as i64) << 40) ^ ((what as i64) << 32) ^ subject as i64,
        run as i64,
    )
}

/// Runs the whole experiment and writes `report.json` and the figures into `out`.
pub fn charades(
    out: &Path,
    iterations: u64,
    progress: &(dyn Fn(&str) + Sync),
) -> Result<serde_json::Value, Box<dyn std::error::Error>> {
    let library: Vec<LibraryPrimitive> = serde_json::from_str(CHARADES_LIBRARY)?;
    std::fs::create_dir_all(out)?;
    let started = Instant::now();
    let labels: Vec<String> = LABELS.map(String::from).into();
    let primitive_labels: Vec<Vec<String>> = library.iter().map(|p| p.labels.clone()).collect();
    let sequences = generate_sequences(&labels, &primitive_labels, LabelOrder::Any, 1000)?;
    let settings = Settings::default();
    let mut reports = Vec::new();
    for (c, condition) in conditions(iterations).into_iter().enumerate() {
        let condition_started = Instant::now();
        let keyframes: Vec<Vec<Keyframe>> = library
            .iter()
            .map(|p| keyframes_for(condition.model, &p.keyframes))
            .collect();
        let setup = RobotSetup {
            velocity_fraction: condition.velocity_fraction,
            ..RobotSetup::new(condition.model)
        };
        let simulate = |execution: Execution<'_>, seed: u64| {
            profeasm_sim::simulate(&setup, &execution, seed, &settings, &|| false)
        };
        let report = |stage: &'static str, total: usize| {
            move |done: usize| {
                if done == total || done.is_multiple_of(20) {
                    progress(&format!("{}: {stage} {done}/{total}", condition.name));
                }
            }
        };

        // 1. Each primitive alone, ten seeded runs: the library's premise.
        let n = library.len();
        let singles = parallel(
            n * TRIAL_RUNS as usize,
            |i| {
                simulate(
                    Execution::Single(&keyframes[i / TRIAL_RUNS as usize]),
                    seed(
                        c,
                        0,
                        i / TRIAL_RUNS as usize,
                        (i % TRIAL_RUNS as usize) as u64,
                    ),
                )
                .map(|t| t.fell)
            },
            &report("singles stability", n * TRIAL_RUNS as usize),
        );
        let singles_fell: Vec<usize> = (0..n)
            .map(|p| {
                singles[p * TRIAL_RUNS as usize..(p + 1) * TRIAL_RUNS as usize]
                    .iter()
                    .filter(|r| matches!(r, Ok(true)))
                    .count()
            })
            .collect();

        // 2. The recordings ProFeaSM needs: m iterations of each key the sequences use.
        let mut keys: Vec<RecordingKey<usize>> = sequences
            .iter()
            .flat_map(|s| batch::needed_keys(s))
            .collect();
        keys.sort();
        keys.dedup();
        let m = condition.iterations as usize;
        let recorded = parallel(
            keys.len() * m,
            |i| {
                let (key, run) = (keys[i / m], (i % m) as u64);
                let execution = match key {
                    RecordingKey::Single { primitive } => Execution::Single(&keyframes[primitive]),
                    RecordingKey::StartSingle { primitive } => {
                        Execution::StartSingle(&keyframes[primitive])
                    }
                    RecordingKey::Interpolation { from, to } => Execution::Interpolation {
                        from: &keyframes[from],
                        to: &keyframes[to],
                    },
                };
                simulate(execution, seed(c, 1, i / m, run))
            },
            &report("recordings", keys.len() * m),
        );
        let mut iterations = Iterations::default();
        for (i, trace) in recorded.into_iter().enumerate() {
            let trace = trace?;
            iterations.push(keys[i / m], trace.angle_x, trace.angle_y);
        }

        // 3. The truth: every sequence executed, ten seeded runs, falling when most fall.
        let runs = TRIAL_RUNS as usize;
        let trials = parallel(
            sequences.len() * runs,
            |i| {
                let primitives = sequences[i / runs]
                    .iter()
                    .map(|&p| keyframes[p].as_slice())
                    .collect();
                simulate(
                    Execution::Sequence {
                        primitives,
                        hold_s: 1.0,
                    },
                    seed(c, 2, i / runs, (i % runs) as u64),
                )
            },
            &report("sequence trials", sequences.len() * runs),
        );
        let trials: Vec<profeasm_sim::Trace> = trials.into_iter().collect::<Result<_, _>>()?;
        let runs_fell: Vec<usize> = (0..sequences.len())
            .map(|s| {
                trials[s * runs..(s + 1) * runs]
                    .iter()
                    .filter(|t| t.fell)
                    .count()
            })
            .collect();
        let actual: Vec<bool> = runs_fell.iter().map(|&f| majority_fell(runs, f)).collect();

        // 4. ProFeaSM over the sweep, and the stitch-only baseline (multiplier 0).
        let processed = iterations.processed(Axis::Y);
        let (points, stitch_only) = sweep(
            &processed,
            &sequences,
            &actual,
            &Params::default(),
            &PAPER_MULTIPLIERS,
        );

        // 5. Figures: Fig. 2 for one sequence that falls and one that stands, Fig. 3.
        let name = |p: usize| library[p].name.to_string();
        let label = |s: &[usize]| s.iter().map(|&p| name(p)).collect::<Vec<_>>().join(", ");
        let prefer = |wanted: &str, fell: bool| {
            let matching: Vec<usize> = (0..sequences.len())
                .filter(|&s| actual[s] == fell)
                .collect();
            matching
                .iter()
                .copied()
                .find(|&s| label(&sequences[s]) == wanted)
                .or(matching.first().copied())
        };
        let mut figures = Vec::new();
        for (kind, wanted, fell) in [
            ("falls", "Surprised1, Sad2, Angry2", true),
            ("stands", "Sad2, Angry2, Surprised1", false),
        ] {
            let Some(s) = prefer(wanted, fell) else {
                continue;
            };
            let batch = [sequences[s].clone()];
            let predicted = processed
                .predict(&batch, &Params::default(), true)
                .remove(0);
            let t = predicted.trajectories.expect("asked for trajectories");
            let rate = setup.sample_rate_hz;
            let boundaries: Vec<(f64, String)> = processed
                .part_starts(&sequences[s], name)
                .into_iter()
                .map(|(i, l)| (i as f64 / rate, l))
                .collect();
            let svg = figures::angle_figure(&AngleFigure {
                title: &format!(
                    "{} ({}): actual {} of {runs} runs fell",
                    label(&sequences[s]),
                    condition.name,
                    runs_fell[s]
                ),
                sample_rate_hz: rate,
                actual: Some(&trials[s * runs].angle_y),
                stitched: &t.stitched,
                predicted: &t.predicted,
                fallen_threshold: Params::default().fallen_threshold,
                boundaries: &boundaries,
            })?;
            let file = format!("fig2-{}-{kind}.svg", condition.name);
            std::fs::write(out.join(&file), svg)?;
            figures
                .push(json!({"file": file, "sequence": label(&sequences[s]), "fell": actual[s]}));
        }
        let pr: Vec<PrPoint> = points
            .iter()
            .filter_map(|&(m, c)| {
                Some(PrPoint {
                    inertial_multiplier: m,
                    precision: c.precision()?,
                    recall: c.recall()?,
                })
            })
            .collect();
        let fig3 = format!("fig3-{}.svg", condition.name);
        std::fs::write(
            out.join(&fig3),
            figures::precision_recall_figure(
                &format!("precision-recall, {}", condition.name),
                &pr,
            )?,
        )?;
        figures.push(json!({"file": fig3}));

        let falling = actual.iter().filter(|&&f| f).count();
        reports.push(json!({
            "name": condition.name,
            "model": condition.model,
            "velocity_fraction": condition.velocity_fraction,
            "iterations": condition.iterations,
            "trial_runs": runs,
            "rule": format!("a sequence falls when more than half of its {runs} seeded runs fall (|AngleY| > 1.0 rad)"),
            "singles": library.iter().zip(&singles_fell).map(|(p, &f)| json!({"primitive": p.name, "runs_fell": f, "runs": runs})).collect::<Vec<_>>(),
            "singles_stable": singles_fell.iter().all(|&f| f == 0) && singles.iter().all(Result::is_ok),
            "sequences": sequences.iter().enumerate().map(|(s, seq)| json!({
                "sequence": seq.iter().map(|&p| name(p)).collect::<Vec<_>>(),
                "fell": actual[s],
                "runs_fell": runs_fell[s],
            })).collect::<Vec<_>>(),
            "falling_sequences": falling,
            "falling_fraction": falling as f64 / sequences.len() as f64,
            "points": points.iter().map(Point::of).collect::<Vec<_>>(),
            "recommended_inertial_multiplier": recommend(&points, 1.0),
            "stitch_only": Scores::from(stitch_only),
            "figures": figures,
            "seconds": condition_started.elapsed().as_secs_f64(),
        }));
        progress(&format!(
            "{}: done, {falling} of {} sequences fall",
            condition.name,
            sequences.len()
        ));
    }
    let report = json!({
        "experiment": "charades",
        "settings": {"step_hz": settings.step_hz, "solver_iterations": settings.solver_iterations},
        "conditions": reports,
        "seconds": started.elapsed().as_secs_f64(),
    });
    std::fs::write(
        out.join("report.json"),
        serde_json::to_string_pretty(&report)?,
    )?;
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_library_is_the_charades_library() {
        let library: Vec<LibraryPrimitive> =
            serde_json::from_str(CHARADES_LIBRARY).expect("library.json parses");
        let names: Vec<&str> = library.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "Angry1",
                "Angry2",
                "Sad1",
                "Sad2",
                "Surprised1",
                "Surprised2"
            ]
        );
        for p in &library {
            assert_eq!(p.labels.len(), 1);
            assert!(
                LABELS.contains(&p.labels[0].as_str())
                    && p.name.as_str().to_lowercase().starts_with(&p.labels[0])
            );
            for k in &p.keyframes {
                for (joint, angle) in &k.joints {
                    let limits = profeasm_core::nao::find_joint(Model::NaoH25, joint)
                        .unwrap_or_else(|| panic!("{joint}"));
                    assert!(
                        (limits.lower..=limits.upper).contains(angle),
                        "{} {joint} {angle}",
                        p.name
                    );
                }
            }
        }
        let labels: Vec<String> = LABELS.map(String::from).into();
        let primitive_labels: Vec<Vec<String>> = library.iter().map(|p| p.labels.clone()).collect();
        assert_eq!(
            generate_sequences(&labels, &primitive_labels, LabelOrder::Any, 1000)
                .unwrap()
                .len(),
            48
        );
    }

    #[test]
    fn the_h21_drops_the_joints_it_lacks() {
        let keyframe = Keyframe {
            duration_s: 1.0,
            joints: [
                ("LWristYaw".to_string(), 0.5),
                ("HeadYaw".to_string(), 0.2),
                ("RHand".to_string(), 1.0),
            ]
            .into(),
        };
        let h21 = keyframes_for(Model::NaoH21, std::slice::from_ref(&keyframe));
        assert_eq!(h21[0].joints.keys().collect::<Vec<_>>(), ["HeadYaw"]);
        assert_eq!(keyframes_for(Model::NaoH25, &[keyframe])[0].joints.len(), 3);
    }
}
