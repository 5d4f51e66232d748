//! The paper's charades experiment (Section 4), end to end through the same use cases the
//! service runs. [`run_on_robot`] runs the protocol on a robot already registered with its
//! primitives: check that each primitive alone stands, queue the recordings ProFeaSM needs
//! and the seeded trials that give the truth as simulation jobs and wait while they run into
//! the database, optionally re-run the trials at the high-fidelity reference until each
//! sequence's majority there is decided to check the fast setting's outcomes, and evaluate
//! inertialMultiplier 10..300 against the trials (with a held-out calibration). It reports
//! each stage's progress to a [`Progress`] sink, which can also stop it.
//!
//! The command line ([`charades`]) runs it once per condition on a robot it registers with a
//! shipped library, draining the job queue itself, and draws the Fig. 2 and Fig. 3 analogues
//! into a folder; `POST /v1/robots/{robot}/experiments` ([`super::experiments`]) runs it on a
//! robot's own library in the background, the service's worker pool running the jobs.

use super::error::{Error, Result};
use super::evaluations::{EvaluationReport, EvaluationRequest, SequenceTruth};
use super::figures::SequenceFigure;
use super::primitives::NewPrimitive;
use super::robots::RegisterRobot;
use super::sequences::{check_labels, no_candidates};
use super::simulations::SimulationRequest;
use super::{App, cores, evaluations, figures, find_robot, primitives, robots, simulations};
use crate::storage::{self, robots::Robot};
use crate::worker::Ran;
use profeasm_core::algorithms::{LabelOrder, Params, generate_sequences};
use profeasm_core::batch::keys_needed_by;
use profeasm_core::domain::{JobKind, JobStatus, Keyframe, Model, Name, RecordingKey};
use profeasm_core::nao;
use profeasm_core::scoring::{Confusion, majority_fell, recommend, runs_to_decide_majority};
use profeasm_sim::{Execution, Fidelity, PerturbationFamily, RobotSetup, Settings, iteration_seed};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeSet, HashMap};
use std::future::Future;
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
pub const MAX_CHARADES_SEQUENCES: usize = 1000;
/// The sweep: 10, 20, …, 300. Its first ten points are the paper's 10–100.
const SWEEP: std::ops::RangeInclusive<u32> = 1..=30;
/// The paper's sweep within it.
const PAPER_SWEEP_POINTS: usize = 10;
/// Folds of the held-out calibration (fewer when there are fewer sequences).
const HOLDOUT_FOLDS: usize = 4;
/// How often a stage waiting for its jobs reads their progress.
const JOBS_POLL: std::time::Duration = std::time::Duration::from_millis(250);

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

/// A stage of [`run_on_robot`], as progress names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// Each primitive alone, simulated directly (units: runs).
    Singles,
    /// The recordings' jobs (units: iterations).
    Recordings,
    /// The trials' jobs (units: iterations).
    Trials,
    /// The trials again at the reference setting (units: runs, of at most the trials').
    Fidelity,
    /// The sweep (one unit).
    Evaluation,
}

impl Stage {
    /// How the API spells it.
    pub fn as_str(self) -> &'static str {
        match self {
            Stage::Singles => "singles",
            Stage::Recordings => "recordings",
            Stage::Trials => "trials",
            Stage::Fidelity => "fidelity",
            Stage::Evaluation => "evaluation",
        }
    }
}

/// Where [`run_on_robot`] reports how far it is. An error from the sink stops the run with
/// that error (the service's sink does when the experiment was cancelled or deleted).
pub trait Progress: Sync {
    /// The run is at `stage`, `done` of `total` units.
    fn update(
        &self,
        stage: Stage,
        done: u64,
        total: u64,
    ) -> impl Future<Output = Result<()>> + Send;
    /// The run queued these simulation jobs, which it waits for next.
    fn queued(&self, jobs: &[i64]) -> impl Future<Output = Result<()>> + Send;
}

/// The command line's progress: log lines only.
pub struct Logged;

impl Progress for Logged {
    async fn update(&self, stage: Stage, done: u64, total: u64) -> Result<()> {
        tracing::debug!(stage = stage.as_str(), done, total, "progress");
        Ok(())
    }

    async fn queued(&self, jobs: &[i64]) -> Result<()> {
        tracing::debug!(jobs = jobs.len(), "queued");
        Ok(())
    }
}

/// Who runs the simulation jobs a run queues.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JobRunner {
    /// The run drains the job queue itself, one worker per core (the command line, whose
    /// process starts no pool).
    Here,
    /// The service's worker pool, in this process or any other on the database.
    Pool,
}

/// What [`run_on_robot`] runs.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Protocol {
    /// The sequences: one primitive per label, the labels in any order.
    pub labels: Vec<String>,
    /// The most sequences the labels may generate.
    pub max_sequences: usize,
    /// m: each recording key the sequences need gets iterations up to this many.
    pub iterations: u64,
    /// Seeded trials per sequence, and runs per primitive alone.
    pub runs: usize,
    /// Re-run the trials at the reference setting to check their outcomes.
    pub fidelity_check: bool,
    /// Every run's seed derives from this one.
    pub seed: i64,
}

/// The robot's library as the protocol runs it: its primitives that have keyframes, in
/// creation order (sequences index into it).
pub(crate) struct Library {
    robot: Robot,
    setup: RobotSetup,
    names: Vec<Name>,
    labels: Vec<Vec<String>>,
    keyframes: Vec<Vec<Keyframe>>,
}

impl Library {
    /// The robot's library, read now.
    pub(crate) async fn load(app: &App, robot: &str) -> Result<Library> {
        let mut conn = app.db.acquire().await?;
        let robot = find_robot(&mut conn, robot).await?;
        let primitives = storage::primitives::all(&mut conn, robot.id).await?;
        let (mut names, mut labels, mut keyframes) = (Vec::new(), Vec::new(), Vec::new());
        for primitive in primitives {
            if let Some(k) = primitive.keyframes {
                names.push(primitive.name);
                labels.push(primitive.labels);
                keyframes.push(k);
            }
        }
        Ok(Library {
            setup: crate::worker::setup_of(&robot),
            robot,
            names,
            labels,
            keyframes,
        })
    }

    /// The robot.
    pub(crate) fn robot(&self) -> &Robot {
        &self.robot
    }

    /// Every label of the library, each once, sorted.
    pub(crate) fn distinct_labels(&self) -> Vec<String> {
        let labels: BTreeSet<&String> = self.labels.iter().flatten().collect();
        labels.into_iter().cloned().collect()
    }

    /// The sequences of the protocol's labels (library indices); errors point into
    /// `/labels` and at `/max_sequences`.
    pub(crate) fn sequences(&self, labels: &[String], max: usize) -> Result<Vec<Vec<usize>>> {
        sequences_of(labels, &self.labels, max)
    }

    fn sequence_names(&self, sequence: &[usize]) -> Vec<Name> {
        sequence.iter().map(|&p| self.names[p].clone()).collect()
    }
}

/// One primitive per label, the labels in any order, over the primitives' labels.
fn sequences_of(
    labels: &[String],
    primitive_labels: &[Vec<String>],
    max: usize,
) -> Result<Vec<Vec<usize>>> {
    check_labels(labels, primitive_labels, "/labels")?;
    let sequences = generate_sequences(labels, primitive_labels, LabelOrder::Any, max)
        .map_err(|e| Error::invalid("/max_sequences", e.to_string()))?;
    if sequences.is_empty() {
        return Err(no_candidates("/labels"));
    }
    Ok(sequences)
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

/// What [`run_on_robot`] found on one robot: its setting, the library's stability, and the
/// evaluation the service stored (its `sequences` in the order the labels generate them).
#[derive(Debug, Serialize)]
pub struct Findings {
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
    /// The id of the stored evaluation.
    pub evaluation_id: i64,
    /// The stored evaluation of the robot over the run's own trials.
    #[serde(flatten)]
    pub evaluation: EvaluationReport,
}

/// One condition's findings, as `report.json` lists them: its name, what the run found, and
/// the figures drawn.
#[derive(Debug, Serialize)]
pub struct ConditionReport {
    /// The condition's name, also its robot's.
    pub name: &'static str,
    /// What the run found.
    #[serde(flatten)]
    pub findings: Findings,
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
        reports.push(run_condition(app, out, library, c, condition, &options).await?);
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

/// One condition of the command line: its robot registered with the library, the protocol
/// run on it, and its figures drawn.
#[tracing::instrument(skip(app, out, library, condition, options), fields(condition = condition.name))]
async fn run_condition(
    app: &App,
    out: &Path,
    library: &[LibraryPrimitive],
    c: usize,
    condition: Condition,
    options: &Options,
) -> Result<ConditionReport> {
    let started = Instant::now();
    let robot = register(app, condition, library).await?;
    let protocol = Protocol {
        labels: LABELS.map(String::from).into(),
        max_sequences: MAX_CHARADES_SEQUENCES,
        iterations: condition.iterations,
        runs: options.runs,
        fidelity_check: options.fidelity_check,
        seed: c as i64,
    };
    let findings = run_on_robot(app, &robot, &protocol, JobRunner::Here, &Logged).await?;
    let figures = draw(app, out, &robot, condition, &findings).await?;
    Ok(ConditionReport {
        name: condition.name,
        findings,
        figures,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// The protocol on the robot's own primitives (those with keyframes) and its model, pose,
/// speed and profile as registered, stage by stage, each reporting to `progress`. The jobs it
/// queues are run by `runner`; it waits for them. The evaluation counts only the trials this
/// run made, against every recording the keys have (topped up to `iterations`).
#[tracing::instrument(skip(app, protocol, progress))]
pub async fn run_on_robot(
    app: &App,
    robot: &str,
    protocol: &Protocol,
    runner: JobRunner,
    progress: &impl Progress,
) -> Result<Findings> {
    let library = Library::load(app, robot).await?;
    let sequences = library.sequences(&protocol.labels, protocol.max_sequences)?;
    let runs = protocol.runs;
    let (singles, singles_stable) = check_singles(app, &library, protocol, progress).await?;
    let recordings = record(app, &library, &sequences, protocol).await?;
    wait_for_jobs(app, &recordings, Stage::Recordings, runner, progress).await?;
    let trials = run_trials(app, &library, &sequences, protocol).await?;
    wait_for_jobs(app, &trials, Stage::Trials, runner, progress).await?;
    let reference = Settings {
        perturbation: app.workers().settings().perturbation,
        ..Settings::high_fidelity()
    };
    let fidelity = if protocol.fidelity_check && *app.workers().settings() != reference {
        Some(check_fidelity(app, &library, &sequences, &trials, reference, progress).await?)
    } else {
        None
    };
    progress.update(Stage::Evaluation, 0, 1).await?;
    let (evaluation_id, evaluation) = evaluate(app, &library, &sequences, &trials).await?;
    progress.update(Stage::Evaluation, 1, 1).await?;
    let falling = evaluation.sequences.iter().filter(|s| s.fell).count();
    tracing::info!(falling, sequences = sequences.len(), "protocol done");
    let paper_points: Vec<(f64, Confusion)> = evaluation.points[..PAPER_SWEEP_POINTS]
        .iter()
        .map(|p| (p.inertial_multiplier, p.scores.counts))
        .collect();
    Ok(Findings {
        model: library.robot.model,
        velocity_fraction: library.robot.velocity_fraction,
        iterations: protocol.iterations,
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
        evaluation_id,
        evaluation,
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
/// protocol seed, kind of run and subject, so the same command gives the same numbers.
fn series_seed(seed: i64, what: i64, subject: usize) -> i64 {
    (seed << 40) ^ (what << 32) ^ subject as i64
}

/// The command line's stage 0: the condition's robot, with the library fitted to its model.
async fn register(app: &App, condition: Condition, library: &[LibraryPrimitive]) -> Result<String> {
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
    for primitive in library {
        let new = NewPrimitive {
            name: primitive.name.clone(),
            labels: primitive.labels.clone(),
            keyframes: Some(keyframes_for(condition.model, &primitive.keyframes)),
        };
        primitives::create(app, robot.name.as_str(), new).await?;
    }
    Ok(robot.name.to_string())
}

/// Stage 1: each primitive alone, `runs` seeded runs: the library's premise. These runs are
/// a check, not data ProFeaSM uses, so they are simulated here and not stored.
async fn check_singles(
    app: &App,
    library: &Library,
    protocol: &Protocol,
    progress: &impl Progress,
) -> Result<(Vec<SingleRuns>, bool)> {
    let (runs, seed) = (protocol.runs, protocol.seed);
    let keyframes = library.keyframes.clone();
    let n = keyframes.len();
    let total = (n * runs) as u64;
    progress.update(Stage::Singles, 0, total).await?;
    let settings = app.workers().settings().clone();
    let setup = library.setup.clone();
    // One CPU slot for the whole check, which spreads over every core itself.
    let outcomes = app
        .run_cpu(move || {
            on_every_core(n * runs, |i| {
                let (p, run) = (i / runs, i % runs);
                let seed = iteration_seed(series_seed(seed, 0, p), run as i64);
                let execution = Execution::Single(&keyframes[p]);
                profeasm_sim::simulate(&setup, &execution, seed, &settings, &|| false)
                    .map(|t| t.fell)
            })
        })
        .await?;
    progress.update(Stage::Singles, total, total).await?;
    let singles: Vec<SingleRuns> = library
        .names
        .iter()
        .zip(outcomes.chunks(runs))
        .map(|(name, outcomes)| SingleRuns {
            primitive: name.clone(),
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

/// Stage 2: the recordings ProFeaSM needs, each key the sequences use topped up to m
/// iterations, as one simulation job per key that has fewer; the jobs' ids.
async fn record(
    app: &App,
    library: &Library,
    sequences: &[Vec<usize>],
    protocol: &Protocol,
) -> Result<Vec<i64>> {
    let keys = keys_needed_by(sequences, library.names.len());
    let recorded: HashMap<RecordingKey<Name>, i64> = {
        let mut conn = app.db.acquire().await?;
        let primitives = storage::primitives::all(&mut conn, library.robot.id).await?;
        let name_of: HashMap<i64, &Name> = primitives.iter().map(|p| (p.id, &p.name)).collect();
        storage::recordings::counts(&mut conn, library.robot.id)
            .await?
            .into_iter()
            .map(|(key, n)| (key.map(|id| name_of[id].clone()), n))
            .collect()
    };
    let mut jobs = Vec::new();
    for (k, key) in keys.iter().enumerate() {
        let key = key.map(|&p| library.names[p].clone());
        let have = recorded.get(&key).copied().unwrap_or(0);
        let missing = protocol.iterations as i64 - have;
        if missing <= 0 {
            continue;
        }
        let mut request = SimulationRequest {
            kind: Some(key.kind().into()),
            iterations: Some(missing),
            seed: Some(series_seed(protocol.seed, 1, k)),
            ..SimulationRequest::default()
        };
        match key {
            RecordingKey::Single { primitive } | RecordingKey::StartSingle { primitive } => {
                request.primitive = Some(primitive);
            }
            RecordingKey::Interpolation { from, to } => {
                request.from = Some(from);
                request.to = Some(to);
            }
        }
        let queued = simulations::simulate(app, library.robot.name.as_str(), request).await?;
        jobs.extend(queued.jobs.iter().map(|job| job.id));
    }
    Ok(jobs)
}

/// Stage 3: the truth, every sequence executed `runs` times as one sequence job; the jobs'
/// ids, one per sequence in order.
async fn run_trials(
    app: &App,
    library: &Library,
    sequences: &[Vec<usize>],
    protocol: &Protocol,
) -> Result<Vec<i64>> {
    let mut jobs = Vec::new();
    for (s, sequence) in sequences.iter().enumerate() {
        let request = SimulationRequest {
            kind: Some(JobKind::Sequence),
            sequence: Some(library.sequence_names(sequence)),
            iterations: Some(protocol.runs as i64),
            seed: Some(series_seed(protocol.seed, 2, s)),
            ..SimulationRequest::default()
        };
        let queued = simulations::simulate(app, library.robot.name.as_str(), request).await?;
        jobs.extend(queued.jobs.iter().map(|job| job.id));
    }
    Ok(jobs)
}

/// Waits until every one of `jobs` has ended, reporting their stored iterations as the
/// stage's progress, and checks that each succeeded. With [`JobRunner::Here`] it runs the
/// queue dry itself meanwhile, one worker per core.
async fn wait_for_jobs(
    app: &App,
    jobs: &[i64],
    stage: Stage,
    runner: JobRunner,
    progress: &impl Progress,
) -> Result<()> {
    progress.queued(jobs).await?;
    let mut drains = tokio::task::JoinSet::new();
    if runner == JobRunner::Here {
        for _ in 0..cores() {
            let workers = app.workers().clone();
            drains.spawn(async move {
                while let Ran::Job(_) = workers.run_next().await? {}
                Ok::<_, sqlx::Error>(())
            });
        }
    }
    let ended = loop {
        let mut conn = app.db.acquire().await?;
        let mut rows = Vec::with_capacity(jobs.len());
        for &id in jobs {
            rows.push((id, storage::jobs::get(&mut conn, id).await?));
        }
        drop(conn);
        let (done, total) = rows
            .iter()
            .flat_map(|(_, job)| job)
            .fold((0, 0), |(d, t), j| {
                (d + j.completed as u64, t + j.iterations as u64)
            });
        progress.update(stage, done, total).await?;
        let drained = runner == JobRunner::Here && drains.is_empty();
        if drained
            || rows
                .iter()
                .all(|(_, j)| j.as_ref().is_none_or(|j| j.status.is_final()))
        {
            break rows;
        }
        tokio::select! {
            Some(drain) = drains.join_next(), if !drains.is_empty() => drain??,
            () = tokio::time::sleep(JOBS_POLL) => {}
        }
    };
    for (id, job) in ended {
        let Some(job) = job else {
            return Err(Error::Conflict(format!(
                "{}: job {id} was deleted",
                stage.as_str()
            )));
        };
        if job.status != JobStatus::Succeeded {
            return Err(Error::Conflict(format!(
                "{}: job {id} ended {}: {}",
                stage.as_str(),
                job.status,
                job.error.as_deref().unwrap_or("no error recorded")
            )));
        }
    }
    tracing::info!(stage = stage.as_str(), jobs = jobs.len(), "jobs done");
    Ok(())
}

/// Each sequence's trials that the trial jobs (one per sequence, in order) stored, as
/// (seed, fell), in the order they were made.
async fn stored_trials(
    app: &App,
    library: &Library,
    trials: &[i64],
) -> Result<Vec<Vec<(u64, bool)>>> {
    let position: HashMap<i64, usize> = trials.iter().enumerate().map(|(s, &j)| (j, s)).collect();
    let mut stored: Vec<Vec<(u64, bool)>> = vec![Vec::new(); trials.len()];
    let mut conn = app.db.acquire().await?;
    for trial in storage::trials::all(&mut conn, library.robot.id).await? {
        let Some(&s) = trial.job_id.and_then(|j| position.get(&j)) else {
            continue;
        };
        let seed = trial
            .seed
            .ok_or_else(|| Error::internal("a simulated trial without a seed"))?;
        stored[s].push((seed as u64, trial.fell));
    }
    Ok(stored)
}

/// Stage 4: the stored trials run again, same seed and perturbation, at the reference
/// setting, each sequence's first ones until the reference's majority over all of them is
/// decided; the outcomes compared run by run and by majority.
async fn check_fidelity(
    app: &App,
    library: &Library,
    sequences: &[Vec<usize>],
    trials: &[i64],
    reference: Settings,
    progress: &impl Progress,
) -> Result<FidelityAgreement> {
    let stored = stored_trials(app, library, trials).await?;
    let total: u64 = stored.iter().map(|runs| runs.len() as u64).sum();
    let started = Instant::now();
    let (step_hz, solver_iterations) = (reference.step_hz, reference.solver_iterations);
    // The reference's outcome of each sequence's first runs: rounds add to each undecided
    // sequence the fewest runs that could decide its majority, so most sequences need about
    // half of their runs (the reference is 30–40 times slower than the default).
    let mut reference_fell: Vec<Vec<bool>> = vec![Vec::new(); sequences.len()];
    let keyframes = Arc::new(library.keyframes.clone());
    let sequences_of = Arc::new(sequences.to_vec());
    let mut done = 0;
    loop {
        progress.update(Stage::Fidelity, done, total).await?;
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
        let setup = library.setup.clone();
        let fell = app
            .run_cpu(move || {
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
        done += batch.len() as u64;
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
                sequence: library.sequence_names(sequence),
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

/// Stage 5: ProFeaSM over 10..300 against the trials the trial jobs stored, as
/// `POST …/evaluations` runs it, with a stratified held-out calibration (4 folds, fewer for
/// fewer sequences); its id and its report, with the sequences in the order the labels
/// generated them (the evaluation lists them by name).
async fn evaluate(
    app: &App,
    library: &Library,
    sequences: &[Vec<usize>],
    trials: &[i64],
) -> Result<(i64, EvaluationReport)> {
    let request = EvaluationRequest {
        inertial_multipliers: Some(SWEEP.map(|k| 10.0 * k as f64).collect()),
        holdout_folds: (sequences.len() >= 2).then_some(HOLDOUT_FOLDS.min(sequences.len())),
        of_jobs: Some(trials.iter().copied().collect()),
        ..EvaluationRequest::default()
    };
    let stored = evaluations::evaluate(app, library.robot.name.as_str(), request).await?;
    let mut evaluation = stored.report;
    let generated: Vec<Vec<Name>> = sequences
        .iter()
        .map(|s| library.sequence_names(s))
        .collect();
    evaluation
        .sequences
        .sort_by_key(|truth| generated.iter().position(|g| *g == truth.sequence));
    Ok((stored.id, evaluation))
}

/// The sequences a Fig. 2 shows: one that falls and one that stands, `preferred` ones when
/// they are of that kind, otherwise the first of it; with `falls` or `stands`.
pub(crate) fn fig2_sequences<'e>(
    evaluation: &'e EvaluationReport,
    preferred: [&str; 2],
) -> Vec<(&'static str, &'e SequenceTruth)> {
    let mut chosen = Vec::new();
    for ((kind, fell), wanted) in [("falls", true), ("stands", false)]
        .into_iter()
        .zip(preferred)
    {
        let matching: Vec<&SequenceTruth> = evaluation
            .sequences
            .iter()
            .filter(|s| s.fell == fell)
            .collect();
        if let Some(truth) = matching
            .iter()
            .find(|s| sequence_label(&s.sequence) == wanted)
            .or(matching.first())
        {
            chosen.push((kind, *truth));
        }
    }
    chosen
}

/// A sequence as figures and the command line name it: `A, B, C`.
pub(crate) fn sequence_label(sequence: &[Name]) -> String {
    sequence
        .iter()
        .map(Name::as_str)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The command line's last stage: Fig. 2 for one sequence that falls and one that stands,
/// and Fig. 3.
async fn draw(
    app: &App,
    out: &Path,
    robot: &str,
    condition: Condition,
    findings: &Findings,
) -> Result<Vec<FigureFile>> {
    let write =
        |file: &str, svg: String| std::fs::write(out.join(file), svg).map_err(Error::internal);
    let mut files = Vec::new();
    let preferred = ["Surprised1, Sad2, Angry2", "Sad2, Angry2, Surprised1"];
    for (kind, truth) in fig2_sequences(&findings.evaluation, preferred) {
        let label = sequence_label(&truth.sequence);
        let figure = SequenceFigure {
            sequence: truth.sequence.clone(),
            inertial_multiplier: Params::default().inertial_multiplier,
            title: Some(format!(
                "{label} ({}): actual {} of {} runs fell",
                condition.name, truth.runs_fell, truth.runs
            )),
        };
        let file = format!("fig2-{}-{kind}.svg", condition.name);
        write(&file, figures::sequence(app, robot, figure).await?)?;
        files.push(FigureFile {
            file,
            sequence: Some(label),
            fell: Some(truth.fell),
        });
    }
    let title = format!("precision-recall, {}", condition.name);
    let file = format!("fig3-{}.svg", condition.name);
    write(
        &file,
        figures::evaluation(app, robot, findings.evaluation_id, Some(title)).await?,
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
    use std::collections::BTreeMap;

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
            let labels: Vec<Vec<String>> = library.iter().map(|p| p.labels.clone()).collect();
            let sequences =
                sequences_of(&LABELS.map(String::from), &labels, MAX_CHARADES_SEQUENCES);
            assert_eq!(sequences.unwrap().len(), 48);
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
