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
//!
//! One module per stage: `campaign` runs the simulations (each primitive alone, the
//! recordings' and the trials' jobs), `fidelity` re-runs the trials at the reference,
//! `scoring` evaluates the sweep, `figures` draws, and `charades` is the command line's
//! experiment over its two conditions and `report.json`.

mod assessment;
mod campaign;
mod charades;
mod fidelity;
mod figures;
mod scoring;

pub use assessment::{RepairRuns, RiskReport, SequenceRisk, Tally};
pub use charades::{
    CHARADES_LIBRARY, Condition, ConditionReport, DEFAULT_RUNS, ExperimentReport, LibraryPrimitive,
    MAX_CHARADES_SEQUENCES, Options, SLOW_LIBRARY, SimulatorSettings, charades, conditions, run,
};
pub use fidelity::{FidelityAgreement, SequenceAgreement};
pub use figures::FigureFile;
pub(crate) use figures::fig2_sequences;

use super::error::{Error, Result};
use super::evaluations::EvaluationReport;
use super::sequences::{check_labels, no_candidates};
use super::{App, find_robot};
use crate::storage::{self, robots::Robot};
use assessment::assess_held_out;
use campaign::{check_singles, record, run_trials, wait_for_jobs};
use fidelity::check_fidelity;
use profeasm_core::algorithms::{LabelOrder, generate_sequences};
use profeasm_core::domain::{Keyframe, Model, Name};
use profeasm_core::scoring::{Confusion, recommend};
use profeasm_sim::{RobotSetup, Settings};
use scoring::{PAPER_SWEEP_POINTS, evaluate};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::future::Future;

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

/// How often the command line logs a stage that is still running.
const LOG_EVERY: std::time::Duration = std::time::Duration::from_secs(15);

/// The command line's progress: a log line (stderr) when a stage starts, every 15 s
/// while it runs, and when it is done, each with done/total.
#[derive(Default)]
pub struct Logged {
    /// The stage and count last logged, and when.
    last: std::sync::Mutex<Option<(Stage, u64, std::time::Instant)>>,
}

impl Progress for Logged {
    async fn update(&self, stage: Stage, done: u64, total: u64) -> Result<()> {
        let mut last = self.last.lock().expect("not poisoned");
        let due = match *last {
            Some((s, d, at)) if s == stage => {
                d != done && (done == total || at.elapsed() >= LOG_EVERY)
            }
            _ => true,
        };
        if due {
            tracing::info!(stage = stage.as_str(), done, total, "progress");
            *last = Some((stage, done, std::time::Instant::now()));
        }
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
pub(crate) struct KeyframedPrimitives {
    robot: Robot,
    setup: RobotSetup,
    names: Vec<Name>,
    labels: Vec<Vec<String>>,
    keyframes: Vec<Vec<Keyframe>>,
}

impl KeyframedPrimitives {
    /// The robot's library, read now.
    pub(crate) async fn load(app: &App, robot: &str) -> Result<KeyframedPrimitives> {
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
        Ok(KeyframedPrimitives {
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

    /// A named sequence as indices into this library.
    fn indices(&self, sequence: &[Name]) -> Result<Vec<usize>> {
        sequence
            .iter()
            .map(|name| {
                self.names.iter().position(|n| n == name).ok_or_else(|| {
                    Error::Conflict(format!("primitive {name} has no keyframes to execute"))
                })
            })
            .collect()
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
    /// The held-out probabilities, scored against the trials.
    pub risk: RiskReport,
    /// The id of the stored evaluation.
    pub evaluation_id: i64,
    /// The stored evaluation of the robot over the run's own trials.
    #[serde(flatten)]
    pub evaluation: EvaluationReport,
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
    let library = KeyframedPrimitives::load(app, robot).await?;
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
    let risk = assess_held_out(app, &library, &evaluation, protocol).await?;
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
        risk,
        evaluation_id,
        evaluation,
    })
}
