//! What the web page shows of one robot at a glance: its library, what is recorded of it, its
//! jobs, its trials, its evaluations and its experiments, read together.

use super::error::Result;
use super::evaluations::EvaluationView;
use super::experiments::ExperimentView;
use super::jobs::JobView;
use super::primitives::PrimitiveView;
use super::recordings::{Coverage, coverage_of};
use super::robots::RobotView;
use super::trials::TrialView;
use super::{App, experiments, find_robot};
use crate::storage;

/// How many finished jobs, trials, evaluations and experiments an overview lists (the API
/// lists them all).
pub const LATEST: u32 = 20;

/// One robot at a glance.
#[derive(Debug)]
pub struct RobotOverview {
    /// The robot.
    pub robot: RobotView,
    /// Its library, in creation order.
    pub primitives: Vec<PrimitiveView>,
    /// What is recorded of every key its library could need.
    pub coverage: Coverage,
    /// Every job still to run or running, oldest first.
    pub unfinished_jobs: Vec<JobView>,
    /// The latest [`LATEST`] jobs of any status, newest first.
    pub latest_jobs: Vec<JobView>,
    /// How many trials it has.
    pub trials: i64,
    /// How many of them fell.
    pub trials_fell: i64,
    /// The latest [`LATEST`] trials, newest first.
    pub latest_trials: Vec<TrialView>,
    /// The latest [`LATEST`] evaluations, newest first.
    pub latest_evaluations: Vec<EvaluationView>,
    /// The latest [`LATEST`] experiments, newest first.
    pub latest_experiments: Vec<ExperimentView>,
}

/// The overview of the robot named `robot`.
#[tracing::instrument(skip(app))]
pub async fn robot(app: &App, robot: &str) -> Result<RobotOverview> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    let coverage = coverage_of(&mut conn, robot.id, &primitives).await?;
    let job_view = |job| JobView::new(job, &robot.name);
    let unfinished_jobs = storage::jobs::pending(&mut conn, robot.id).await?;
    let latest_jobs = storage::jobs::latest(&mut conn, robot.id, LATEST).await?;
    let (trials, trials_fell) = storage::trials::tally(&mut conn, robot.id).await?;
    let latest_trials = storage::trials::latest(&mut conn, robot.id, LATEST).await?;
    let latest_evaluations = storage::evaluations::latest(&mut conn, robot.id, LATEST).await?;
    drop(conn);
    let latest_experiments = experiments::latest(app, &robot, LATEST).await?;
    Ok(RobotOverview {
        unfinished_jobs: unfinished_jobs.into_iter().map(job_view).collect(),
        latest_jobs: latest_jobs.into_iter().map(job_view).collect(),
        trials,
        trials_fell,
        latest_trials: latest_trials.into_iter().map(TrialView::from).collect(),
        latest_evaluations: latest_evaluations
            .into_iter()
            .map(EvaluationView::try_from)
            .collect::<Result<_>>()?,
        latest_experiments,
        primitives: primitives.into_iter().map(PrimitiveView::from).collect(),
        coverage,
        robot: robot.into(),
    })
}
