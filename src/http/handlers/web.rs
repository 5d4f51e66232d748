//! The web page: the robots, and per robot its coverage matrix, jobs (live), trials, the
//! paper's Fig. 2 and Fig. 3, and forms to predict a sequence or search for the safest ones.
//! Rendered here as HTML; the one script (`web/page.js`) follows the robot's job stream and
//! swaps in the parts of the page a change touches, fetched again from this server.

use crate::app::jobs::JobView;
use crate::app::overview::{LATEST, RobotOverview};
use crate::app::predictions::{ParamsInput, Prediction, PredictionRequest, PredictionResponse};
use crate::app::searches::{SearchRequest, SearchResponse};
use crate::app::{self, App};
use crate::http::helpers::auth::Access;
use crate::http::helpers::error::ApiError;
use crate::http::helpers::extract::{Form, PageQuery, Path, Query};
use crate::http::helpers::page::{Page, PageResult, explain, recording_name};
use crate::http::helpers::parse_sequence;
use axum::extract::State;
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Redirect, Response};
use maud::{Markup, html};
use profeasm_core::algorithms::LabelOrder;
use profeasm_core::domain::{Axis, Name, RecordingKey};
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

/// The robot's page.
fn robot_page(robot: &str) -> String {
    format!("/robots/{robot}")
}

fn percent(fraction: f64) -> String {
    format!("{:.0} %", fraction * 100.0)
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

fn arrows(sequence: &[Name]) -> String {
    sequence
        .iter()
        .map(Name::as_str)
        .collect::<Vec<_>>()
        .join(" → ")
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

/// The page of one sequence's prediction and Fig. 2.
fn sequence_page(robot: &str, sequence: &[Name], inertial_multiplier: Option<f64>) -> String {
    format!(
        "/robots/{robot}/sequence?{}",
        sequence_query(sequence, inertial_multiplier)
    )
}

/// `sequence=a,b,c` and the multiplier, as the sequence page and Fig. 2 take them.
fn sequence_query(sequence: &[Name], inertial_multiplier: Option<f64>) -> String {
    let names: Vec<&str> = sequence.iter().map(Name::as_str).collect();
    let mut query = url::form_urlencoded::Serializer::new(String::new());
    query.append_pair("sequence", &names.join(","));
    if let Some(m) = inertial_multiplier {
        query.append_pair("inertial_multiplier", &m.to_string());
    }
    query.finish()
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

fn predict_form(robot: &str, sequence: &str, inertial_multiplier: &str) -> Markup {
    html! {
        form.predict method="get" action={ (robot_page(robot)) "/sequence" } {
            h3 { "Predict a sequence" }
            label { "Sequence (primitive names, comma-separated) "
                input type="text" name="sequence" value=(sequence) required; }
            label { "inertialMultiplier "
                input type="number" name="inertial_multiplier" min="0" step="any" value=(inertial_multiplier) placeholder="paper's"; }
            button type="submit" { "Predict" }
        }
    }
}

/// The search form's fields as the user left them.
#[derive(Debug, Default, Deserialize)]
pub struct SearchFields {
    labels: Option<String>,
    order: Option<String>,
    k: Option<String>,
    inertial_multiplier: Option<String>,
}

fn search_form(robot: &str, labels: &str, fields: SearchFields) -> Markup {
    let fixed = fields.order.as_deref() == Some("fixed");
    html! {
        form.search method="get" action={ (robot_page(robot)) "/search" } {
            h3 { "Search for the safest sequences" }
            label { "Labels (comma-separated) " input type="text" name="labels" value=(labels) required; }
            label { "Order "
                select name="order" {
                    option value="any" selected[!fixed] { "any order" }
                    option value="fixed" selected[fixed] { "as given" }
                }
            }
            label { "How many " input type="number" name="k" min="1" value=[fields.k.as_deref()] placeholder="10"; }
            label { "inertialMultiplier "
                input type="number" name="inertial_multiplier" min="0" step="any" value=[fields.inertial_multiplier.as_deref()] placeholder="paper's"; }
            button type="submit" { "Search" }
        }
    }
}

/// An optional number from a form field: empty is absent.
fn number<T: std::str::FromStr>(field: &str, text: Option<&str>) -> Result<Option<T>, ApiError> {
    match text.map(str::trim) {
        None | Some("") => Ok(None),
        Some(text) => text
            .parse()
            .map(Some)
            .map_err(|_| ApiError::bad_request(format!("{field}: {text:?} is not a number"))),
    }
}

/// The sequence page's query, as the form sends it.
#[derive(Debug, Deserialize)]
pub struct SequenceFields {
    sequence: Option<String>,
    inertial_multiplier: Option<String>,
}

/// `/robots/{robot}/sequence`: a sequence's prediction and its Fig. 2.
pub async fn sequence(
    State(app): State<App>,
    State(access): State<Access>,
    Path(robot): Path<String>,
    Query(fields): Query<SequenceFields>,
) -> PageResult {
    let text = fields.sequence.unwrap_or_default();
    let multiplier_text = fields.inertial_multiplier.unwrap_or_default();
    let (status, answer) = if text.trim().is_empty() {
        app::robots::get(&app, &robot).await?;
        (StatusCode::OK, html! {})
    } else {
        let asked = async {
            let sequence = parse_sequence(&text)?;
            let multiplier = number::<f64>("inertial_multiplier", Some(&multiplier_text))?;
            let request = PredictionRequest::listed(
                vec![sequence.clone()],
                ParamsInput::with_inertial_multiplier(multiplier),
            );
            match app::predictions::predict(&app, &robot, request).await? {
                Prediction::Predicted(response) => Ok((sequence, multiplier, response)),
                Prediction::Queued(_) => Err(ApiError::internal(
                    "a prediction that refuses missing recordings queued jobs",
                )),
            }
        };
        match asked.await {
            Ok((sequence, multiplier, response)) => (
                StatusCode::OK,
                prediction(&robot, &sequence, multiplier, &response),
            ),
            Err(error) => (error.status(), explain(&error)),
        }
    };
    let main = html! {
        p { a href=(robot_page(&robot)) { "← Robot " (robot) } }
        h1 { "Prediction for " (robot) }
        (predict_form(&robot, &text, &multiplier_text))
        (answer)
    };
    Ok(Page::with_status(
        status,
        &format!("Predict for {robot}"),
        access.needs_token(),
        main,
    ))
}

fn prediction(
    robot: &str,
    sequence: &[Name],
    inertial_multiplier: Option<f64>,
    response: &PredictionResponse,
) -> Markup {
    let plot = format!(
        "/v1/robots/{robot}/predictions/plot.svg?{}",
        sequence_query(sequence, inertial_multiplier)
    );
    html! {
        @for result in &response.results {
            section #prediction {
                h2 { (arrows(&result.sequence)) }
                p.verdict class=(if result.falls { "fell" } else { "stood" }) {
                    @if result.falls {
                        "Predicted to fall"
                        @if let Some(t) = result.first_fall_time_s { " at " (format!("{t:.2}")) " s" }
                        @match result.fall_axis {
                            Some(Axis::X) => " (AngleX, roll)",
                            Some(Axis::Y) => " (AngleY, pitch)",
                            _ => "",
                        }
                        "."
                    } @else { "Predicted to stand." }
                }
                p { "Peak |angle| " (format!("{:.3}", result.peak_abs_angle)) " rad with inertialMultiplier "
                    (response.params.core.inertial_multiplier) " and fall threshold "
                    (response.params.core.fallen_threshold) " rad." }
                figure {
                    img #fig2 src=(plot) alt={ "Fig. 2: body angle Y of " (arrows(&result.sequence)) };
                    figcaption { "Fig. 2: body angle Y measured (latest trial with angles), stitched and predicted." }
                }
            }
        }
    }
}

/// `/robots/{robot}/search`: the safest sequences of a task.
pub async fn search(
    State(app): State<App>,
    State(access): State<Access>,
    Path(robot): Path<String>,
    Query(fields): Query<SearchFields>,
) -> PageResult {
    let labels_text = fields.labels.clone().unwrap_or_default();
    let (status, answer) = if labels_text.trim().is_empty() {
        app::robots::get(&app, &robot).await?;
        (StatusCode::OK, html! {})
    } else {
        let asked = async {
            let labels: Vec<String> = labels_text
                .split(',')
                .map(|label| label.trim().to_string())
                .collect();
            let order = match fields.order.as_deref() {
                Some("fixed") => LabelOrder::Fixed,
                _ => LabelOrder::Any,
            };
            let k = number::<i64>("k", fields.k.as_deref())?;
            let multiplier =
                number::<f64>("inertial_multiplier", fields.inertial_multiplier.as_deref())?;
            let request = SearchRequest::for_labels(
                labels,
                order,
                k,
                ParamsInput::with_inertial_multiplier(multiplier),
            );
            Ok::<_, ApiError>((
                multiplier,
                app::searches::search(&app, &robot, request).await?,
            ))
        };
        match asked.await {
            Ok((multiplier, response)) => (StatusCode::OK, found(&robot, multiplier, &response)),
            Err(error) => (error.status(), explain(&error)),
        }
    };
    let main = html! {
        p { a href=(robot_page(&robot)) { "← Robot " (robot) } }
        h1 { "Search for " (robot) }
        (search_form(&robot, &labels_text, fields))
        (answer)
    };
    Ok(Page::with_status(
        status,
        &format!("Search for {robot}"),
        access.needs_token(),
        main,
    ))
}

fn found(robot: &str, inertial_multiplier: Option<f64>, response: &SearchResponse) -> Markup {
    html! {
        section #search-results {
            p {
                (response.results.len()) " sequences stand, lowest peak first, of "
                (response.candidates) " candidates ("
                (response.explored) " prefixes predicted"
                @if !response.exhausted { "; the budget ran out, so these are the best met" }
                ")."
            }
            @if !response.results.is_empty() {
                table.results {
                    thead { tr { th { "Sequence" } th { "Peak |angle| (rad)" } } }
                    tbody {
                        @for result in &response.results {
                            tr {
                                td { a href=(sequence_page(robot, &result.sequence, inertial_multiplier)) { (arrows(&result.sequence)) } }
                                td { (format!("{:.3}", result.peak_abs_angle)) }
                            }
                        }
                    }
                }
            }
        }
    }
}

/// Where to go after logging in: a path of this site, or `/`.
fn local_path(next: Option<&str>) -> &str {
    next.filter(|path| path.starts_with('/') && !path.starts_with("//") && !path.contains('\\'))
        .unwrap_or("/")
}

/// The login form's query.
#[derive(Debug, Deserialize)]
pub struct LoginQuery {
    next: Option<String>,
}

fn login_page(access: &Access, next: &str, status: StatusCode, problem: Option<&str>) -> Page {
    let main = html! {
        h1 { "Log in" }
        @if access.needs_token() {
            p { "This service needs its token. It is kept for this browser session only, as a cookie the page's own reads carry." }
            @if let Some(problem) = problem { p.problem { (problem) } }
            form.login method="post" action="/login" {
                input type="hidden" name="next" value=(next);
                label { "Token " input type="password" name="token" autocomplete="current-password" required autofocus; }
                button type="submit" { "Log in" }
            }
        } @else {
            p { "This service needs no token. " a href=(next) { "Go on" } }
        }
    };
    Page::with_status(status, "Log in", false, main)
}

/// `GET /login`: the token field.
pub async fn login_form(State(access): State<Access>, Query(query): Query<LoginQuery>) -> Page {
    login_page(
        &access,
        local_path(query.next.as_deref()),
        StatusCode::OK,
        None,
    )
}

/// The login form's fields.
#[derive(Debug, Deserialize)]
pub struct LoginFields {
    token: String,
    next: Option<String>,
}

/// `POST /login`: the token for a session cookie, then back where the browser was going.
pub async fn login(State(access): State<Access>, Form(fields): Form<LoginFields>) -> Response {
    let next = local_path(fields.next.as_deref());
    if !access.needs_token() {
        return Redirect::to(next).into_response();
    }
    match access.sign_in(&fields.token) {
        Some(cookie) => ([(header::SET_COOKIE, cookie)], Redirect::to(next)).into_response(),
        None => login_page(
            &access,
            next,
            StatusCode::UNAUTHORIZED,
            Some("That is not this service's token."),
        )
        .into_response(),
    }
}

/// `POST /logout`: ends the browser's session.
pub async fn logout() -> Response {
    (
        [(header::SET_COOKIE, Access::sign_out())],
        Redirect::to("/login"),
    )
        .into_response()
}
