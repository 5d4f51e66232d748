//! The paper's charades experiment (Section 4), end to end through the same use cases the
//! service runs: register a robot per condition, import its shipped library, check that each
//! primitive alone stands, queue the recordings ProFeaSM needs and the seeded trials that give
//! the truth as simulation jobs, let the worker pool run them into the database, re-run the
//! trials at the high-fidelity reference until each sequence's majority there is decided to
//! check the fast setting's outcomes, evaluate
//! inertialMultiplier 10..300 against the stored trials (with a held-out calibration), and
//! draw the Fig. 2 and Fig. 3 analogues. One function per stage; [`charades`] runs them in
//! order.

use super::error::{Error, Result};
use super::evaluations::{EvaluationReport, EvaluationRequest};
use super::figures::SequenceFigure;
use super::primitives::NewPrimitive;
use super::robots::RegisterRobot;
use super::simulations::SimulationRequest;
use super::{App, cores, evaluations, figures, jobs, primitives, robots, simulations, trials};
use crate::worker::Ran;
use profeasm_core::algorithms::{LabelOrder, Params, generate_sequences};
use profeasm_core::batch::keys_needed_by;
use profeasm_core::domain::{JobKind, JobStatus, Keyframe, Model, Name, RecordingKey};
use profeasm_core::nao;
use profeasm_core::scoring::{Confusion, majority_fell, recommend, runs_to_decide_majority};
use profeasm_sim::{Execution, Fidelity, PerturbationFamily, RobotSetup, Settings, iteration_seed};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// The library shipped with the project, in the shape `POST …/primitives` takes: the
/// simulation condition's.
pub const CHARADES_LIBRARY: &str = include_str!("../../examples/charades/library.json");
/// The real-robot-analogue condition's library (examples/charades/README.md): at 40 % speed
/// the shipped library's falls, which come from its motions' momentum, all vanish, so this
/// one's falls come from a transition whose middle the robot cannot hold at any speed.
pub const SLOW_LIBRARY: &str = include_str!("../../examples/charades/slow-library.json");
const LABELS: [&str; 3] = ["angry", "sad", "surprised"];
/// Seeded runs per sequence for the truth, and per primitive for the stability check, by
/// default.
pub const DEFAULT_RUNS: usize = 10;
/// The most sequences the labels may generate (the charades library gives 48).
const MAX_CHARADES_SEQUENCES: usize = 1000;
/// The sweep: 10, 20, …, 300. Its first ten points are the paper's 10–100.
const SWEEP: std::ops::RangeInclusive<u32> = 1..=30;
/// The paper's sweep within it.
const PAPER_SWEEP_POINTS: usize = 10;
/// Folds of the held-out calibration.
const HOLDOUT_FOLDS: usize = 4;

/// How the experiment runs (`profeasm experiment charades` flags).
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// m, the iterations of every recording in the simulation condition.
    pub iterations: u64,
    /// Seeded trials per sequence (and runs per primitive alone).
    pub runs: usize,
    /// The setting the jobs run at.
    pub fidelity: Fidelity,
    /// The perturbation of every run.
    pub perturbation: PerturbationFamily,
    /// Re-run the trials at the reference to check the setting's outcomes (nothing to check
    /// when the jobs run at the reference).
    pub fidelity_check: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            iterations: 10,
            runs: DEFAULT_RUNS,
            fidelity: Fidelity::Default,
            perturbation: PerturbationFamily::Wide,
            fidelity_check: true,
        }
    }
}

impl Options {
    /// The simulator settings the experiment's workers must run with.
    pub fn settings(&self) -> Settings {
        Settings::of(self.fidelity, self.perturbation)
    }
}

/// One primitive of the shipped library.
#[derive(Debug, Clone, Deserialize)]
pub struct LibraryPrimitive {
    /// Its name.
    pub name: Name,
    /// The emotion it expresses.
    pub labels: Vec<String>,
    /// Its motion, for the NAO H25.
    pub keyframes: Vec<Keyframe>,
}

/// One run of the experiment: the paper's simulation, or its real-robot run.
#[derive(Debug, Clone, Copy)]
pub struct Condition {
    /// Names the condition's robot and figures.
    pub name: &'static str,
    /// The robot model.
    pub model: Model,
    /// Share of each joint's maximum velocity.
    pub velocity_fraction: f64,
    /// m, the iterations of every recording.
    pub iterations: u64,
}

impl Condition {
    /// The robot as the service's jobs simulate it.
    fn setup(&self) -> RobotSetup {
        RobotSetup {
            velocity_fraction: self.velocity_fraction,
            ..RobotSetup::new(self.model)
        }
    }
}

/// The two conditions of the paper: Webots' H25 at 70 % speed with m = 10 (here m as asked),
/// and the real H21 at 40 % with m = 1; [`charades`] runs the first with
/// [`CHARADES_LIBRARY`], the second with [`SLOW_LIBRARY`].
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

/// The whole experiment's report, written as `report.json`.
#[derive(Debug, Serialize)]
pub struct ExperimentReport {
    /// `charades`.
    pub experiment: &'static str,
    /// The simulator's setting and perturbation.
    pub settings: SimulatorSettings,
    /// One report per condition.
    pub conditions: Vec<ConditionReport>,
    /// Wall time of the whole run.
    pub seconds: f64,
}

/// The simulator settings every job ran with.
#[derive(Debug, Serialize)]
pub struct SimulatorSettings {
    /// `default` or `high`.
    pub fidelity: &'static str,
    /// Physics steps per simulated second.
    pub step_hz: f64,
    /// Solver iterations per step.
    pub solver_iterations: usize,
    /// The perturbation family.
    pub perturbation: &'static str,
    /// Its magnitudes.
    pub perturbation_magnitudes: profeasm_sim::Perturbation,
}

impl SimulatorSettings {
    fn of(options: &Options, settings: &Settings) -> Self {
        SimulatorSettings {
            fidelity: options.fidelity.as_str(),
            step_hz: settings.step_hz,
            solver_iterations: settings.solver_iterations,
            perturbation: options.perturbation.as_str(),
            perturbation_magnitudes: settings.perturbation,
        }
    }
}

/// The fast setting's trials against the same runs (seeds, perturbation) at the reference.
#[derive(Debug, Serialize)]
pub struct FidelityAgreement {
    /// The reference: steps per second.
    pub reference_step_hz: f64,
    /// The reference: solver iterations per step.
    pub reference_solver_iterations: usize,
    /// Runs made again at the reference (each sequence's first ones, until its majority
    /// there was decided).
    pub runs: usize,
    /// Of those, the runs whose outcome (fell or not) is the reference's.
    pub same_outcome_runs: usize,
    /// Their share.
    pub same_outcome_fraction: f64,
    /// Sequences compared.
    pub sequences: usize,
    /// Sequences whose majority outcome is the reference's.
    pub same_majority_sequences: usize,
    /// Each sequence's falls at both settings, in the order the labels generate them.
    pub per_sequence: Vec<SequenceAgreement>,
    /// Wall seconds the reference runs took on every core.
    pub reference_seconds: f64,
}

/// One sequence at both settings.
#[derive(Debug, Serialize)]
pub struct SequenceAgreement {
    /// The sequence.
    pub sequence: Vec<Name>,
    /// Runs that fell at the experiment's setting.
    pub runs_fell: usize,
    /// Runs made at the experiment's setting.
    pub runs: usize,
    /// The first of the same runs (same seeds) made again at the reference: as many as it
    /// took to decide the reference's majority over all `runs`.
    pub reference_runs: usize,
    /// Those that fell.
    pub reference_runs_fell: usize,
    /// Whether the majority outcomes agree.
    pub same_majority: bool,
}

/// How one primitive alone fared over its seeded runs.
#[derive(Debug, Serialize)]
pub struct SingleRuns {
    /// The primitive.
    pub primitive: Name,
    /// Runs in which it fell.
    pub runs_fell: usize,
    /// Runs made.
    pub runs: usize,
}

/// A figure file the experiment wrote.
#[derive(Debug, Serialize)]
pub struct FigureFile {
    /// Its name in the output folder.
    pub file: String,
    /// The sequence a Fig. 2 shows.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sequence: Option<String>,
    /// Whether that sequence fell.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fell: Option<bool>,
}

/// One condition's findings: its setting, the library's stability, and the evaluation the
/// service stored (its `sequences` in the order the labels generate them).
#[derive(Debug, Serialize)]
pub struct ConditionReport {
    /// The condition's name, also its robot's.
    pub name: &'static str,
    /// The robot model.
    pub model: Model,
    /// Share of each joint's maximum velocity.
    pub velocity_fraction: f64,
    /// m, the iterations of every recording.
    pub iterations: u64,
    /// Seeded trials per sequence.
    pub trial_runs: usize,
    /// How the truth is decided.
    pub rule: String,
    /// The fast setting against the reference, when checked.
    pub fidelity: Option<FidelityAgreement>,
    /// The recommendation within the paper's 10–100 alone.
    pub paper_sweep_recommended_inertial_multiplier: Option<f64>,
    /// Each primitive alone.
    pub singles: Vec<SingleRuns>,
    /// No primitive fell alone in any run (the paper's premise).
    pub singles_stable: bool,
    /// How many of the sequences fell.
    pub falling_sequences: usize,
    /// Their share.
    pub falling_fraction: f64,
    /// The stored evaluation of this condition's robot.
    #[serde(flatten)]
    pub evaluation: EvaluationReport,
    /// What was drawn.
    pub figures: Vec<FigureFile>,
    /// Wall time of the condition.
    pub seconds: f64,
}

/// Runs the whole experiment on the shipped library against the database `app` stores in and
/// writes `report.json` and the figures into `out`. `app`'s workers must run with
/// [`Options::settings`].
pub async fn charades(app: &App, out: &Path, options: Options) -> Result<ExperimentReport> {
    let parse = |text| serde_json::from_str::<Vec<LibraryPrimitive>>(text);
    let fast = parse(CHARADES_LIBRARY).map_err(Error::internal)?;
    let slow = parse(SLOW_LIBRARY).map_err(Error::internal)?;
    run(app, out, [&fast, &slow], options).await
}

/// [`charades`] with other libraries, one per condition of [`conditions`], whose primitives
/// carry the labels angry, sad and surprised (one each).
#[tracing::instrument(skip(app, libraries))]
pub async fn run(
    app: &App,
    out: &Path,
    libraries: [&[LibraryPrimitive]; 2],
    options: Options,
) -> Result<ExperimentReport> {
    if options.iterations == 0 {
        return Err(Error::invalid("/iterations", "must be at least 1"));
    }
    if options.runs == 0 {
        return Err(Error::invalid("/runs", "must be at least 1"));
    }
    std::fs::create_dir_all(out).map_err(Error::internal)?;
    let started = Instant::now();
    let settings = app.workers().settings().clone();
    let mut reports = Vec::new();
    for (c, (condition, library)) in conditions(options.iterations)
        .into_iter()
        .zip(libraries)
        .enumerate()
    {
        let sequences = charades_sequences(library)?;
        reports.push(run_condition(app, out, library, &sequences, c, condition, &options).await?);
    }
    let report = ExperimentReport {
        experiment: "charades",
        settings: SimulatorSettings::of(&options, &settings),
        conditions: reports,
        seconds: started.elapsed().as_secs_f64(),
    };
    let text = serde_json::to_string_pretty(&report).map_err(Error::internal)?;
    std::fs::write(out.join("report.json"), text).map_err(Error::internal)?;
    Ok(report)
}

/// The 48 sequences: one primitive per label, labels in any order (library indices).
fn charades_sequences(library: &[LibraryPrimitive]) -> Result<Vec<Vec<usize>>> {
    let labels: Vec<String> = LABELS.map(String::from).into();
    let primitive_labels: Vec<Vec<String>> = library.iter().map(|p| p.labels.clone()).collect();
    generate_sequences(
        &labels,
        &primitive_labels,
        LabelOrder::Any,
        MAX_CHARADES_SEQUENCES,
    )
    .map_err(Error::internal)
}

/// One condition, stage by stage.
#[tracing::instrument(skip(app, out, library, sequences, condition, options), fields(condition = condition.name))]
async fn run_condition(
    app: &App,
    out: &Path,
    library: &[LibraryPrimitive],
    sequences: &[Vec<usize>],
    c: usize,
    condition: Condition,
    options: &Options,
) -> Result<ConditionReport> {
    let started = Instant::now();
    let runs = options.runs;
    let keyframes: Vec<Vec<Keyframe>> = library
        .iter()
        .map(|p| keyframes_for(condition.model, &p.keyframes))
        .collect();
    let robot = register(app, condition, library, &keyframes).await?;
    let (singles, singles_stable) =
        check_singles(app, library, &keyframes, c, condition, runs).await?;
    record(app, &robot, library, sequences, c, condition).await?;
    run_trials(app, &robot, library, sequences, c, runs).await?;
    let reference = Settings {
        perturbation: app.workers().settings().perturbation,
        ..Settings::high_fidelity()
    };
    let fidelity = if options.fidelity_check && *app.workers().settings() != reference {
        Some(
            check_fidelity(
                app, &robot, library, &keyframes, sequences, condition, reference,
            )
            .await?,
        )
    } else {
        None
    };
    let (evaluation_id, evaluation) = evaluate(app, &robot, library, sequences).await?;
    let figures = draw(app, out, &robot, condition, &evaluation, evaluation_id).await?;
    let falling = evaluation.sequences.iter().filter(|s| s.fell).count();
    tracing::info!(falling, sequences = sequences.len(), "condition done");
    let paper_points: Vec<(f64, Confusion)> = evaluation.points[..PAPER_SWEEP_POINTS]
        .iter()
        .map(|p| (p.inertial_multiplier, p.scores.counts))
        .collect();
    Ok(ConditionReport {
        name: condition.name,
        model: condition.model,
        velocity_fraction: condition.velocity_fraction,
        iterations: condition.iterations,
        trial_runs: runs,
        rule: format!(
            "a sequence falls when more than half of its {runs} seeded runs fall (|AngleY| > 1.0 rad); knife-edge when 20–80 % of them fall"
        ),
        fidelity,
        paper_sweep_recommended_inertial_multiplier: recommend(
            &paper_points,
            evaluation.target_recall,
        ),
        singles,
        singles_stable,
        falling_sequences: falling,
        falling_fraction: falling as f64 / sequences.len() as f64,
        evaluation,
        figures,
        seconds: started.elapsed().as_secs_f64(),
    })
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
                .filter(|(j, _)| nao::find_joint(model, j).is_some())
                .map(|(j, v)| (j.clone(), *v))
                .collect(),
        })
        .collect()
}

/// The seed of a series of runs (a job's seed, its runs the job's iterations): fixed per
/// condition, kind of run and subject, so the same command gives the same numbers.
fn series_seed(condition: usize, what: i64, subject: usize) -> i64 {
    ((condition as i64) << 40) ^ (what << 32) ^ subject as i64
}

/// Stage 1: the condition's robot, with the library fitted to its model.
async fn register(
    app: &App,
    condition: Condition,
    library: &[LibraryPrimitive],
    keyframes: &[Vec<Keyframe>],
) -> Result<String> {
    let robot = robots::register(
        app,
        RegisterRobot {
            name: Name::try_from(condition.name.to_string()).map_err(Error::internal)?,
            model: condition.model,
            sample_rate_hz: RobotSetup::new(condition.model).sample_rate_hz,
            initial_pose: None,
            velocity_fraction: Some(condition.velocity_fraction),
            interpolation: None,
        },
    )
    .await?;
    for (primitive, keyframes) in library.iter().zip(keyframes) {
        let new = NewPrimitive {
            name: primitive.name.clone(),
            labels: primitive.labels.clone(),
            keyframes: Some(keyframes.clone()),
        };
        primitives::create(app, robot.name.as_str(), new).await?;
    }
    Ok(robot.name.to_string())
}

/// Stage 2: each primitive alone, `runs` seeded runs: the library's premise. These runs are
/// a check, not data ProFeaSM uses, so they are simulated here and not stored.
async fn check_singles(
    app: &App,
    library: &[LibraryPrimitive],
    keyframes: &[Vec<Keyframe>],
    c: usize,
    condition: Condition,
    runs: usize,
) -> Result<(Vec<SingleRuns>, bool)> {
    let keyframes = keyframes.to_vec();
    let n = keyframes.len();
    let settings = app.workers().settings().clone();
    // One CPU slot for the whole check, which spreads over every core itself.
    let outcomes = app
        .run_cpu(move || {
            let setup = condition.setup();
            on_every_core(n * runs, |i| {
                let (p, run) = (i / runs, i % runs);
                let seed = iteration_seed(series_seed(c, 0, p), run as i64);
                let execution = Execution::Single(&keyframes[p]);
                profeasm_sim::simulate(&setup, &execution, seed, &settings, &|| false)
                    .map(|t| t.fell)
            })
        })
        .await?;
    let singles: Vec<SingleRuns> = library
        .iter()
        .zip(outcomes.chunks(runs))
        .map(|(p, outcomes)| SingleRuns {
            primitive: p.name.clone(),
            runs_fell: outcomes.iter().filter(|r| matches!(r, Ok(true))).count(),
            runs,
        })
        .collect();
    let stable = singles.iter().all(|s| s.runs_fell == 0) && outcomes.iter().all(|r| r.is_ok());
    tracing::info!(stable, "singles checked");
    Ok((singles, stable))
}

/// Runs `count` tasks on every core; `task(i)` is the i-th.
fn on_every_core<T: Send>(count: usize, task: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<T>>> = Mutex::new((0..count).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..cores() {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= count {
                        break;
                    }
                    let result = task(i);
                    results.lock().expect("not poisoned")[i] = Some(result);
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

/// Stage 3: the recordings ProFeaSM needs, m iterations of each key the sequences use, as
/// one simulation job per key.
async fn record(
    app: &App,
    robot: &str,
    library: &[LibraryPrimitive],
    sequences: &[Vec<usize>],
    c: usize,
    condition: Condition,
) -> Result<()> {
    let keys = keys_needed_by(sequences, library.len());
    let name = |p: &usize| library[*p].name.clone();
    for (k, key) in keys.iter().enumerate() {
        let mut request = SimulationRequest {
            kind: Some(key.kind().into()),
            iterations: Some(condition.iterations as i64),
            seed: Some(series_seed(c, 1, k)),
            ..SimulationRequest::default()
        };
        match key.map(name) {
            RecordingKey::Single { primitive } | RecordingKey::StartSingle { primitive } => {
                request.primitive = Some(primitive);
            }
            RecordingKey::Interpolation { from, to } => {
                request.from = Some(from);
                request.to = Some(to);
            }
        }
        simulations::simulate(app, robot, request).await?;
    }
    run_jobs(app, robot, "recordings").await
}

/// Stage 4: the truth, every sequence executed `runs` times as one sequence job.
async fn run_trials(
    app: &App,
    robot: &str,
    library: &[LibraryPrimitive],
    sequences: &[Vec<usize>],
    c: usize,
    runs: usize,
) -> Result<()> {
    for (s, sequence) in sequences.iter().enumerate() {
        let request = SimulationRequest {
            kind: Some(JobKind::Sequence),
            sequence: Some(sequence.iter().map(|&p| library[p].name.clone()).collect()),
            iterations: Some(runs as i64),
            seed: Some(series_seed(c, 2, s)),
            ..SimulationRequest::default()
        };
        simulations::simulate(app, robot, request).await?;
    }
    run_jobs(app, robot, "trials").await
}

/// Runs the queue dry with one worker per core, then checks that every job of the robot
/// succeeded.
async fn run_jobs(app: &App, robot: &str, stage: &str) -> Result<()> {
    let mut drains = tokio::task::JoinSet::new();
    for _ in 0..cores() {
        let workers = app.workers().clone();
        drains.spawn(async move {
            while let Ran::Job(_) = workers.run_next().await? {}
            Ok::<_, sqlx::Error>(())
        });
    }
    while let Some(drained) = drains.join_next().await {
        drained??;
    }
    let mut after = 0;
    let mut ran = 0;
    loop {
        let page = jobs::list(app, robot, after, 1000).await?;
        for job in &page.items {
            if job.status != JobStatus::Succeeded {
                return Err(Error::internal(format!(
                    "{stage}: job {} ended {}: {}",
                    job.id,
                    job.status,
                    job.error.as_deref().unwrap_or("no error recorded")
                )));
            }
        }
        ran += page.items.len();
        match page.next_after {
            Some(next) => after = next,
            None => break,
        }
    }
    tracing::info!(stage, jobs = ran, "jobs done");
    Ok(())
}

/// Stage 5: the stored trials run again, same seed and perturbation, at the reference
/// setting, each sequence's first ones until the reference's majority over all of them is
/// decided; the outcomes compared run by run and by majority.
async fn check_fidelity(
    app: &App,
    robot: &str,
    library: &[LibraryPrimitive],
    keyframes: &[Vec<Keyframe>],
    sequences: &[Vec<usize>],
    condition: Condition,
    reference: Settings,
) -> Result<FidelityAgreement> {
    // Sequences by their primitives' names, as trials name them.
    let position: BTreeMap<Vec<&Name>, usize> = sequences
        .iter()
        .enumerate()
        .map(|(s, sequence)| (sequence.iter().map(|&p| &library[p].name).collect(), s))
        .collect();
    // Each sequence's stored runs, as (seed, fell), in the order they were made.
    let mut stored: Vec<Vec<(u64, bool)>> = vec![Vec::new(); sequences.len()];
    let mut after = 0;
    loop {
        let page = trials::list(app, robot, after, 1000).await?;
        for trial in page.items {
            let seed = trial
                .seed
                .ok_or_else(|| Error::internal("a simulated trial without a seed"))?;
            let s = *position
                .get(&trial.sequence.iter().collect::<Vec<_>>())
                .ok_or_else(|| Error::internal("a trial of no charades sequence"))?;
            stored[s].push((seed as u64, trial.fell));
        }
        match page.next_after {
            Some(next) => after = next,
            None => break,
        }
    }
    let started = Instant::now();
    let (step_hz, solver_iterations) = (reference.step_hz, reference.solver_iterations);
    // The reference's outcome of each sequence's first runs: rounds add to each undecided
    // sequence the fewest runs that could decide its majority, so most sequences need about
    // half of their runs (the reference is 30–40 times slower than the default).
    let mut reference_fell: Vec<Vec<bool>> = vec![Vec::new(); sequences.len()];
    let keyframes = Arc::new(keyframes.to_vec());
    let sequences_of = Arc::new(sequences.to_vec());
    loop {
        let mut batch: Vec<(usize, u64)> = Vec::new();
        for (s, runs) in stored.iter().enumerate() {
            let n = runs.len();
            let done = &reference_fell[s];
            let fell = done.iter().filter(|f| **f).count();
            let more = runs_to_decide_majority(n, fell, done.len() - fell);
            batch.extend(
                runs[done.len()..done.len() + more]
                    .iter()
                    .map(|(seed, _)| (s, *seed)),
            );
        }
        if batch.is_empty() {
            break;
        }
        tracing::info!(runs = batch.len(), "reference round");
        let (keyframes, sequences_of, jobs) =
            (keyframes.clone(), sequences_of.clone(), batch.clone());
        let reference = reference.clone();
        let fell = app
            .run_cpu(move || {
                let setup = condition.setup();
                on_every_core(jobs.len(), |i| {
                    let (s, seed) = jobs[i];
                    let execution = Execution::Sequence {
                        primitives: sequences_of[s]
                            .iter()
                            .map(|&p| keyframes[p].as_slice())
                            .collect(),
                        hold_s: crate::worker::SEQUENCE_HOLD_S,
                    };
                    profeasm_sim::simulate(&setup, &execution, seed, &reference, &|| false)
                        .map(|t| t.fell)
                })
            })
            .await?
            .into_iter()
            .collect::<std::result::Result<Vec<bool>, _>>()
            .map_err(Error::internal)?;
        for ((s, _), f) in batch.into_iter().zip(fell) {
            reference_fell[s].push(f);
        }
    }
    let reference_seconds = started.elapsed().as_secs_f64();
    let per_sequence: Vec<SequenceAgreement> = sequences
        .iter()
        .zip(stored.iter().zip(&reference_fell))
        .map(|(sequence, (runs, reference))| {
            let n = runs.len();
            let fell = runs.iter().filter(|(_, f)| *f).count();
            let reference_runs_fell = reference.iter().filter(|f| **f).count();
            SequenceAgreement {
                sequence: sequence.iter().map(|&p| library[p].name.clone()).collect(),
                runs_fell: fell,
                runs: n,
                reference_runs: reference.len(),
                reference_runs_fell,
                same_majority: majority_fell(n, fell) == majority_fell(n, reference_runs_fell),
            }
        })
        .collect();
    let compared: Vec<(bool, bool)> = stored
        .iter()
        .zip(&reference_fell)
        .flat_map(|(runs, reference)| runs.iter().zip(reference).map(|((_, f), r)| (*f, *r)))
        .collect();
    let same_outcome_runs = compared.iter().filter(|(f, r)| f == r).count();
    let agreement = FidelityAgreement {
        reference_step_hz: step_hz,
        reference_solver_iterations: solver_iterations,
        runs: compared.len(),
        same_outcome_runs,
        same_outcome_fraction: same_outcome_runs as f64 / compared.len().max(1) as f64,
        sequences: per_sequence.len(),
        same_majority_sequences: per_sequence.iter().filter(|s| s.same_majority).count(),
        per_sequence,
        reference_seconds,
    };
    tracing::info!(
        same_outcome_runs = agreement.same_outcome_runs,
        runs = agreement.runs,
        same_majority = agreement.same_majority_sequences,
        "fidelity checked"
    );
    Ok(agreement)
}

/// Stage 6: ProFeaSM over 10..300 against the stored trials, as `POST …/evaluations` runs
/// it, with a stratified 4-fold held-out calibration; its id and its report, with the
/// sequences in the order the labels generated them (the evaluation lists them by name).
async fn evaluate(
    app: &App,
    robot: &str,
    library: &[LibraryPrimitive],
    sequences: &[Vec<usize>],
) -> Result<(i64, EvaluationReport)> {
    let request = EvaluationRequest {
        inertial_multipliers: Some(SWEEP.map(|k| 10.0 * k as f64).collect()),
        holdout_folds: Some(HOLDOUT_FOLDS),
        ..EvaluationRequest::default()
    };
    let stored = evaluations::evaluate(app, robot, request).await?;
    let mut evaluation = stored.report;
    let generated: Vec<Vec<&Name>> = sequences
        .iter()
        .map(|s| s.iter().map(|&p| &library[p].name).collect())
        .collect();
    evaluation.sequences.sort_by_key(|truth| {
        let names: Vec<&Name> = truth.sequence.iter().collect();
        generated.iter().position(|g| *g == names)
    });
    Ok((stored.id, evaluation))
}

/// Stage 7: Fig. 2 for one sequence that falls and one that stands, and Fig. 3.
async fn draw(
    app: &App,
    out: &Path,
    robot: &str,
    condition: Condition,
    evaluation: &EvaluationReport,
    evaluation_id: i64,
) -> Result<Vec<FigureFile>> {
    let label = |s: &[Name]| s.iter().map(Name::as_str).collect::<Vec<_>>().join(", ");
    let write =
        |file: &str, svg: String| std::fs::write(out.join(file), svg).map_err(Error::internal);
    let mut files = Vec::new();
    for (kind, wanted, fell) in [
        ("falls", "Surprised1, Sad2, Angry2", true),
        ("stands", "Sad2, Angry2, Surprised1", false),
    ] {
        let matching: Vec<_> = evaluation
            .sequences
            .iter()
            .filter(|s| s.fell == fell)
            .collect();
        let Some(truth) = matching
            .iter()
            .find(|s| label(&s.sequence) == wanted)
            .or(matching.first())
        else {
            continue;
        };
        let figure = SequenceFigure {
            sequence: truth.sequence.clone(),
            inertial_multiplier: Params::default().inertial_multiplier,
            title: Some(format!(
                "{} ({}): actual {} of {} runs fell",
                label(&truth.sequence),
                condition.name,
                truth.runs_fell,
                truth.runs
            )),
        };
        let file = format!("fig2-{}-{kind}.svg", condition.name);
        write(&file, figures::sequence(app, robot, figure).await?)?;
        files.push(FigureFile {
            file,
            sequence: Some(label(&truth.sequence)),
            fell: Some(truth.fell),
        });
    }
    let title = format!("precision-recall, {}", condition.name);
    let file = format!("fig3-{}.svg", condition.name);
    write(
        &file,
        figures::evaluation(app, robot, evaluation_id, Some(title)).await?,
    )?;
    files.push(FigureFile {
        file,
        sequence: None,
        fell: None,
    });
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each shipped library with the model of the condition that runs it.
    fn shipped() -> [(Vec<LibraryPrimitive>, Model); 2] {
        let parse = |text| serde_json::from_str(text).expect("the library parses");
        [
            (parse(CHARADES_LIBRARY), Model::NaoH25),
            (parse(SLOW_LIBRARY), Model::NaoH21),
        ]
    }

    #[test]
    fn the_shipped_libraries_are_charades_libraries() {
        for (library, model) in shipped() {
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
                        let limits =
                            nao::find_joint(model, joint).unwrap_or_else(|| panic!("{joint}"));
                        assert!(
                            (limits.lower..=limits.upper).contains(angle),
                            "{} {joint} {angle}",
                            p.name
                        );
                    }
                }
            }
            assert_eq!(charades_sequences(&library).unwrap().len(), 48);
        }
    }

    /// The smallest (toe, heel) margin of the static centre of mass along the straight joint
    /// path from `from` to `to` (full poses), in mm.
    fn least_margins(model: Model, from: &Pose, to: &Pose) -> (f64, f64) {
        (0..=20)
            .map(|i| {
                let t = f64::from(i) / 20.0;
                let pose: Pose = from
                    .iter()
                    .map(|(joint, a)| (joint.clone(), a + t * (to[joint] - a)))
                    .collect();
                let balance = profeasm_sim::static_balance(model, &pose).expect("a pose");
                (1e3 * balance.toe_margin_m, 1e3 * balance.heel_margin_m)
            })
            .fold((f64::MAX, f64::MAX), |(t, h), (toe, heel)| {
                (t.min(toe), h.min(heel))
            })
    }

    type Pose = BTreeMap<String, f64>;

    /// `pose` with a keyframe's joints applied.
    fn after(pose: &Pose, keyframe: &Keyframe) -> Pose {
        let mut next = pose.clone();
        next.extend(keyframe.joints.clone());
        next
    }

    /// The slow library's design (examples/charades/README.md), statically: every primitive
    /// and every transition keeps the centre of mass well inside the soles, except those from
    /// the end of a `…2` primitive (a lean) to the start of another (a reach), whose middle
    /// has it beyond the toes. The simulated runs of the experiment check that they fall.
    #[test]
    fn only_lean_to_reach_transitions_of_the_slow_library_leave_the_soles() {
        let [_, (library, model)] = shipped();
        let stand = profeasm_sim::stand_init(model);
        let inside = 15.0;
        let mut ends = Vec::new();
        for p in &library {
            let mut pose = stand.clone();
            for k in &p.keyframes {
                let next = after(&pose, k);
                let (toe, heel) = least_margins(model, &pose, &next);
                assert!(toe > inside && heel > inside, "{}: {toe} {heel}", p.name);
                pose = next;
            }
            ends.push(pose);
        }
        for (a, end) in library.iter().zip(&ends) {
            for b in library.iter().filter(|b| b.labels != a.labels) {
                let (toe, heel) = least_margins(model, end, &after(end, &b.keyframes[0]));
                let lean_to_reach =
                    a.name.as_str().ends_with('2') && b.name.as_str().ends_with('2');
                let beyond = 8.0;
                assert!(
                    if lean_to_reach {
                        toe < -beyond
                    } else {
                        toe > inside && heel > inside
                    },
                    "{} → {}: {toe} {heel}",
                    a.name,
                    b.name
                );
            }
        }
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
