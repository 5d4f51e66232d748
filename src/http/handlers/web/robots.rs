//! `/` and `/robots/{robot}`: the robots, and one robot at a glance (its library, coverage
//! matrix, jobs, trials, evaluations with Fig. 3, experiments and the forms).

use super::sequences::{SearchFields, predict_form, search_form};
use super::{arrows, percent, robot_page, sequence_page};
use crate::app::jobs::JobView;
use crate::app::overview::{LATEST, RobotOverview};
use crate::app::{self, App};
use crate::http::helpers::auth::Access;
use crate::http::helpers::extract::{PageQuery, Path, Query};
use crate::http::helpers::page::{Page, PageResult, recording_name};
use axum::extract::State;
use maud::{Markup, html};
use profeasm_core::domain::{Name, RecordingKey};
use serde::Deserialize;
use std::collections::{BTreeMap, HashSet};

/// `/`: every robot, a page at a time.
pub async fn robots(
    State(app): State<App>,
    State(access): State<Access>,
    Query(query): Query<PageQuery>,
) -> PageResult {
    let (after, limit) = query.resolve()?;
    let page = app::robots::list(&app, after, limit).await?;
    let main = html! {
        h1 { "Robots" }
        @if page.items.is_empty() && after == 0 {
            p { "No robot is registered yet. Register one with "
                code { "POST /v1/robots" } " (see the " a href="/docs" { "API reference" } ")." }
        } @else {
            table #robots {
                thead { tr { th { "Name" } th { "Model" } th { "Speed" } th { "Sample rate" } th { "Registered" } } }
                tbody {
                    @for robot in &page.items {
                        tr {
                            td { a href=(robot_page(robot.name.as_str())) { (robot.name) } }
                            td { (robot.model.as_str()) }
                            td { (percent(robot.velocity_fraction)) " of joint velocity" }
                            td { (robot.sample_rate_hz) " Hz" }
                            td { (robot.created_at) }
                        }
                    }
                }
            }
            @if let Some(next) = page.next_after {
                p { a href={ "/?cursor=" (next) "&limit=" (limit) } { "Next robots" } }
            }
        }
    };
    Ok(Page::new("Robots", access.needs_token(), main))
}

/// Which evaluation the robot page draws.
#[derive(Debug, Deserialize)]
pub struct RobotQuery {
    evaluation: Option<i64>,
}

/// `/robots/{robot}`: one robot at a glance.
pub async fn robot(
    State(app): State<App>,
    State(access): State<Access>,
    Path(robot): Path<String>,
    Query(query): Query<RobotQuery>,
) -> PageResult {
    let overview = app::overview::robot(&app, &robot).await?;
    let name = &overview.robot.name;
    let labels: Vec<&str> = distinct_labels(&overview);
    let main = html! {
        h1 { "Robot " (name) }
        p.summary {
            (overview.robot.model.as_str()) ", motions at " (percent(overview.robot.velocity_fraction))
            " of joint velocity, recordings at " (overview.robot.sample_rate_hz) " Hz. "
            span #live-status { "Live updates start with the page's script." }
        }
        section #library {
            h2 { "Library" }
            @if overview.primitives.is_empty() {
                p { "No primitive yet: import motions with " code { "POST /v1/robots/" (name) "/primitives" } "." }
            } @else {
                ul.primitives {
                    @for p in &overview.primitives {
                        li { strong { (p.name) } @if !p.labels.is_empty() { " — " (p.labels.join(", ")) } }
                    }
                }
            }
        }
        (coverage_section(&overview))
        (jobs_section(&overview))
        (trials_section(&overview))
        (evaluations_section(&overview, query.evaluation))
        (experiments_section(&overview))
        section #forms {
            h2 { "Predict or search" }
            (predict_form(name.as_str(), "", ""))
            (search_form(name.as_str(), &labels.join(", "), SearchFields::default()))
        }
    };
    Ok(Page::new(
        &format!("Robot {name}"),
        access.needs_token(),
        main,
    ))
}

fn distinct_labels(overview: &RobotOverview) -> Vec<&str> {
    let mut seen = HashSet::new();
    overview
        .primitives
        .iter()
        .flat_map(|p| &p.labels)
        .map(String::as_str)
        .filter(|label| seen.insert(*label))
        .collect()
}

/// How one recording key stands: its iterations, and whether a job is adding to it.
fn cell(key: RecordingKey, iterations: i64, queued: &HashSet<RecordingKey>) -> Markup {
    let is_queued = queued.contains(&key);
    let state = match (iterations, is_queued) {
        (0, false) => "missing",
        (0, true) => "queued",
        _ => "recorded",
    };
    let name = recording_name(&key);
    let title = match (iterations, is_queued) {
        (0, false) => format!("{name}: not recorded"),
        (0, true) => format!("{name}: queued"),
        (n, false) => format!("{name}: {n} iterations"),
        (n, true) => format!("{name}: {n} iterations, more queued"),
    };
    html! {
        td class=(state) data-key=(name) title=(title) {
            @if iterations > 0 { (iterations) } @else { (state) }
            @if iterations > 0 && is_queued { " +" }
        }
    }
}

/// The recording a job adds iterations to; `None` for trials.
fn recording_of(job: &JobView) -> Option<RecordingKey> {
    RecordingKey::of(job.kind.recording_kind()?, &job.primitives)
}

/// The |P|(|P|+1) recordings ProFeaSM needs, as a matrix: the row of the initial pose holds
/// each single_P, the diagonal each startSingle_P, and row P, column Q interpolation_{P,Q}.
fn coverage_section(overview: &RobotOverview) -> Markup {
    let coverage = &overview.coverage;
    let queued: HashSet<RecordingKey> = overview
        .unfinished_jobs
        .iter()
        .filter_map(recording_of)
        .collect();
    let pairs: BTreeMap<(&Name, &Name), i64> = coverage
        .interpolations
        .iter()
        .map(|pair| ((&pair.from, &pair.to), pair.interpolation))
        .collect();
    let p = coverage.primitives.len();
    let needed = p * (p + 1);
    let missing = coverage.missing.len();
    let waiting = coverage
        .missing
        .iter()
        .filter(|k| queued.contains(k))
        .count();
    html! {
        section #coverage data-live {
            h2 { "Coverage" }
            p {
                (needed - missing) " of the " (needed) " recordings exist"
                @if missing > 0 { ", " (waiting) " more are queued, " (missing - waiting) " are missing" }
                ". Each cell counts a recording's iterations."
            }
            @if p > 0 {
                table.coverage {
                    thead {
                        tr {
                            th { "from \\ to" }
                            @for to in &coverage.primitives { th scope="col" { (to.name) } }
                        }
                    }
                    tbody {
                        tr {
                            th scope="row" { "initial pose" }
                            @for to in &coverage.primitives {
                                (cell(RecordingKey::Single { primitive: to.name.clone() }, to.single, &queued))
                            }
                        }
                        @for from in &coverage.primitives {
                            tr {
                                th scope="row" { (from.name) }
                                @for to in &coverage.primitives {
                                    @if to.name == from.name {
                                        (cell(RecordingKey::StartSingle { primitive: to.name.clone() }, to.start_single, &queued))
                                    } @else {
                                        (cell(
                                            RecordingKey::Interpolation { from: from.name.clone(), to: to.name.clone() },
                                            pairs.get(&(&from.name, &to.name)).copied().unwrap_or(0),
                                            &queued,
                                        ))
                                    }
                                }
                            }
                        }
                    }
                }
                p.legend {
                    span.recorded { "recorded" } " " span.queued { "queued" } " " span.missing { "missing" }
                    " — the initial pose's row is single_P, the diagonal startSingle_P."
                }
            }
        }
    }
}

fn jobs_section(overview: &RobotOverview) -> Markup {
    let unfinished: HashSet<i64> = overview.unfinished_jobs.iter().map(|j| j.id).collect();
    let finished = overview
        .latest_jobs
        .iter()
        .filter(|j| !unfinished.contains(&j.id));
    let jobs: Vec<&JobView> = overview
        .unfinished_jobs
        .iter()
        .rev()
        .chain(finished)
        .collect();
    let stream = format!("/v1/robots/{}/jobs/events", overview.robot.name);
    html! {
        section #jobs data-live data-job-stream=(stream) {
            h2 { "Jobs" }
            @if jobs.is_empty() {
                p { "No simulation job yet." }
            } @else {
                p { "Every unfinished job and the latest " (LATEST) " others, newest first." }
                table.jobs {
                    thead { tr { th { "Job" } th { "Kind" } th { "Primitives" } th { "Status" } th { "Progress" } th { "Queued" } } }
                    tbody {
                        @for job in jobs {
                            tr id={ "job-" (job.id) } data-status=(job.status.as_str()) {
                                td { a href={ "/v1/jobs/" (job.id) } { (job.id) } }
                                td { (job.kind.as_str()) }
                                td { (arrows(&job.primitives)) }
                                td {
                                    (job.status.as_str())
                                    @if let Some(error) = &job.error { br; small.problem { (error) } }
                                }
                                td {
                                    progress value=(job.completed) max=(job.iterations) {}
                                    " " (job.completed) "/" (job.iterations)
                                }
                                td { (job.created_at) }
                            }
                        }
                    }
                }
            }
        }
    }
}

fn trials_section(overview: &RobotOverview) -> Markup {
    let robot = overview.robot.name.as_str();
    html! {
        section #trials data-live {
            h2 { "Trials" }
            @if overview.trials == 0 {
                p { "No trial yet: simulate sequences or report real ones." }
            } @else {
                p { (overview.trials) " trials, " (overview.trials_fell) " fell. The latest " (LATEST) ":" }
                table.trials {
                    thead { tr { th { "Trial" } th { "Sequence" } th { "Outcome" } th { "Source" } th { "Stored" } } }
                    tbody {
                        @for trial in &overview.latest_trials {
                            tr {
                                td { a href={ "/v1/robots/" (robot) "/trials/" (trial.id) } { (trial.id) } }
                                td { a href=(sequence_page(robot, &trial.sequence, None)) { (arrows(&trial.sequence)) } }
                                td class=(if trial.fell { "fell" } else { "stood" }) {
                                    @if trial.fell {
                                        "fell" @if let Some(t) = trial.fall_time_s { " at " (format!("{t:.2}")) " s" }
                                    } @else { "stood" }
                                }
                                td { (trial.source.as_str()) }
                                td { (trial.created_at) }
                            }
                        }
                    }
                }
            }
        }
    }
}

fn evaluations_section(overview: &RobotOverview, chosen: Option<i64>) -> Markup {
    let robot = overview.robot.name.as_str();
    let shown = chosen.or(overview.latest_evaluations.first().map(|e| e.id));
    html! {
        section #evaluations data-live {
            h2 { "Evaluations" }
            @if overview.latest_evaluations.is_empty() {
                p { "No evaluation yet: " code { "POST /v1/robots/" (robot) "/evaluations" } " sweeps inertialMultiplier against the trials." }
            } @else {
                table.evaluations {
                    thead { tr { th { "Evaluation" } th { "Sequences" } th { "Recommended inertialMultiplier" } th { "Stored" } th {} } }
                    tbody {
                        @for e in &overview.latest_evaluations {
                            tr {
                                td { a href={ "/v1/robots/" (robot) "/evaluations/" (e.id) } { (e.id) } }
                                td { (e.report.sequences.len()) }
                                td {
                                    @match e.report.recommended_inertial_multiplier {
                                        Some(m) => (m),
                                        None => { "none reaches recall " (e.report.target_recall) }
                                    }
                                }
                                td { (e.created_at) }
                                td {
                                    @if Some(e.id) == shown { "shown below" }
                                    @else { a href={ (robot_page(robot)) "?evaluation=" (e.id) "#evaluations" } { "show Fig. 3" } }
                                }
                            }
                        }
                    }
                }
            }
            @if let Some(id) = shown {
                figure {
                    img #fig3 src={ "/v1/robots/" (robot) "/evaluations/" (id) "/plot.svg" }
                        alt={ "Fig. 3: precision and recall of evaluation " (id) " over inertialMultiplier" };
                    figcaption { "Fig. 3 of evaluation " (id) ": precision and recall against the trials as inertialMultiplier grows." }
                }
            }
        }
    }
}

/// The charades experiments run on the robot's library: where each is, and what it found.
fn experiments_section(overview: &RobotOverview) -> Markup {
    let robot = overview.robot.name.as_str();
    html! {
        section #experiments data-live {
            h2 { "Experiments" }
            @if overview.latest_experiments.is_empty() {
                p { "No experiment yet: " code { "POST /v1/robots/" (robot) "/experiments" }
                    " runs the paper's charades protocol on this library." }
            } @else {
                table.experiments {
                    thead { tr { th { "Experiment" } th { "Status" } th { "Stage" } th { "Progress" } th { "Found" } th { "Posted" } } }
                    tbody {
                        @for e in &overview.latest_experiments {
                            tr id={ "experiment-" (e.id) } data-status=(e.status.as_str()) {
                                td { a href={ "/v1/robots/" (robot) "/experiments/" (e.id) } { (e.id) } }
                                td {
                                    (e.status.as_str())
                                    @if let Some(error) = &e.error { br; small.problem { (error) } }
                                }
                                td { (e.stage.as_deref().unwrap_or("not started")) }
                                td {
                                    progress value=(e.progress.done) max=(e.progress.total.max(1)) {}
                                    " " (e.progress.done) "/" (e.progress.total)
                                }
                                td { @if let Some(report) = &e.report { (findings(robot, report)) } }
                                td { (e.created_at) }
                            }
                        }
                    }
                }
            }
        }
    }
}

/// An experiment report's headline: how many sequences fell, and the multiplier it recommends.
fn findings(robot: &str, report: &serde_json::Value) -> Markup {
    let sequences = report["sequences"].as_array().map_or(0, Vec::len);
    html! {
        (report["falling_sequences"]) " of " (sequences) " sequences fell; "
        @match report["recommended_inertial_multiplier"].as_f64() {
            Some(m) => { "inertialMultiplier " (m) " recommended" },
            None => "no multiplier reaches the target recall",
        }
        @if let Some(id) = report["evaluation_id"].as_i64() {
            " (" a href={ (robot_page(robot)) "?evaluation=" (id) "#evaluations" } { "Fig. 3" } ")"
        }
    }
}
