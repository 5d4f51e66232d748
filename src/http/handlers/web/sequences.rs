//! `/robots/{robot}/sequence` and `/robots/{robot}/search`: the predict and search forms,
//! a sequence's prediction (its probability of falling, where it first falls) with its
//! Fig. 2 and, when it falls, its repairs; and the safest sequences a search found.

use super::{arrows, robot_page, sequence_page, sequence_query};
use crate::app::advice::{Advice, Repairs};
use crate::app::predictions::{ParamsInput, Risk};
use crate::app::repairs::RepairResponse;
use crate::app::searches::{SearchRequest, SearchResponse};
use crate::app::{self, App};
use crate::http::helpers::auth::Access;
use crate::http::helpers::error::ApiError;
use crate::http::helpers::extract::{Path, Query};
use crate::http::helpers::page::{Page, PageResult, explain, recording_name};
use crate::http::helpers::parse_sequence;
use axum::extract::State;
use axum::http::StatusCode;
use maud::{Markup, html};
use profeasm_core::algorithms::LabelOrder;
use profeasm_core::domain::{Axis, Name};
use serde::Deserialize;

pub(super) fn predict_form(robot: &str, sequence: &str, inertial_multiplier: &str) -> Markup {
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

pub(super) fn search_form(robot: &str, labels: &str, fields: SearchFields) -> Markup {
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

/// `/robots/{robot}/sequence`: a sequence's prediction, its Fig. 2 and, when it falls, its
/// repairs.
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
            let params = ParamsInput::with_inertial_multiplier(multiplier);
            let advice = app::advice::advise(&app, &robot, sequence.clone(), params).await?;
            Ok::<_, ApiError>((sequence, multiplier, advice))
        };
        match asked.await {
            Ok((sequence, multiplier, advice)) => (
                StatusCode::OK,
                prediction(&robot, &sequence, multiplier, &advice),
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

/// The heading of the repairs, and of the link to them.
const REPAIRS: &str = "Safer sequences of the same task";

/// Each sequence's prediction with its risk and Fig. 2, then its repairs when it falls.
fn prediction(
    robot: &str,
    sequence: &[Name],
    inertial_multiplier: Option<f64>,
    advice: &Advice,
) -> Markup {
    let response = &advice.prediction;
    let plot = format!(
        "/v1/robots/{robot}/predictions/plot.svg?{}",
        sequence_query(sequence, inertial_multiplier)
    );
    html! {
        @for result in &response.results {
            section #prediction {
                h2 { (arrows(&result.sequence)) }
                p class={ "verdict " (if result.falls { "fell" } else { "stood" }) } {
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
                @if let Some(risk) = &result.risk { (risk_of_falling(risk)) }
                @if let Some(segment) = &result.first_unsafe_segment {
                    p.unsafe-segment data-index=(segment.index) {
                        "First unsafe segment: " strong { (segment.name) }
                        " (part " (segment.index) " of the stitched trajectory, outlined in red in Fig. 2)."
                    }
                }
                @if let Some([first, last]) = result.risk.and_then(|r| r.fall_time_interval_s) {
                    @let (first, last) = (format!("{first:.2} s"), format!("{last:.2} s"));
                    p.fall-interval {
                        "The ensemble's falling lanes pass the threshold "
                        @if first == last { "at " (first) } @else { "between " (first) " and " (last) } "."
                    }
                }
                @if result.falls {
                    p { a.repairs-link href="#repairs" { (REPAIRS) " ↓" } }
                }
                p { "Peak |angle| " (format!("{:.3}", result.peak_abs_angle)) " rad with inertialMultiplier "
                    (response.params.core.inertial_multiplier) " and fall threshold "
                    (response.params.core.fallen_threshold) " rad." }
                figure {
                    img #fig2 src=(plot) alt={ "Fig. 2: body angle Y of " (arrows(&result.sequence)) };
                    figcaption { "Fig. 2: body angle Y measured (latest trial with angles), stitched and predicted"
                        @if result.falls { "; the part where the prediction first passes the threshold is outlined in red" } "." }
                }
            }
        }
        @match &advice.repairs {
            Repairs::NotSought => {},
            Repairs::Found(found) => (repairs(robot, inertial_multiplier, found)),
            Repairs::Untold(errors) => section #repairs {
                h2 { (REPAIRS) }
                p { "None can be sought: the sequence's task cannot be told from its primitives' labels." }
                ul.problem { @for e in errors { li { (e.detail) } } }
            },
        }
    }
}

/// A background from green (0) through amber to red (1) for a probability of falling.
fn risk_colour(p_fall: f64) -> String {
    format!(
        "background: hsl({:.0} 75% 82%)",
        120.0 * (1.0 - p_fall.clamp(0.0, 1.0))
    )
}

/// A probability of falling as shown, marked when it should not be trusted as a bit; two
/// decimals, but never rounded to certainty.
fn p_fall(p_fall: f64, unsure: bool) -> Markup {
    let shown = match p_fall {
        p if p > 0.0 && p < 0.005 => "< 0.01".to_string(),
        p if (0.995..1.0).contains(&p) => "> 0.99".to_string(),
        p => format!("{p:.2}"),
    };
    html! {
        strong { (shown) }
        @if unsure { " " span.unsure title="the ensemble disagrees, or the probability is near one half" { "unsure" } }
    }
}

/// The ensemble's probability that the sequence falls, on its colour.
fn risk_of_falling(risk: &Risk) -> Markup {
    html! {
        p.risk data-p-fall=(risk.p_fall) data-unsure=(risk.unsure) data-calibrated=(risk.calibrated) style=(risk_colour(risk.p_fall)) {
            "Probability of falling " (p_fall(risk.p_fall, risk.unsure))
            @if risk.calibrated { ", calibrated on the robot's trials." }
            @else { ", not calibrated: the robot has no trial (with its recordings) to calibrate on." }
        }
    }
}

/// The repairs of a falling sequence, each linked to its own prediction.
fn repairs(robot: &str, inertial_multiplier: Option<f64>, found: &RepairResponse) -> Markup {
    html! {
        section #repairs {
            h2 { (REPAIRS) }
            p { "Other sequences of " (found.labels.join(", ")) " predicted to stand, lowest probability of falling first"
                @if found.calibrated { " (calibrated on the robot's trials)" } "." }
            @if !found.repairs.is_empty() {
                table.results {
                    thead { tr { th { "Sequence" } th { "Probability of falling" } th { "Peak |angle| (rad)" } } }
                    tbody {
                        @for repair in &found.repairs {
                            tr data-sequence=(repair.sequence.iter().map(Name::as_str).collect::<Vec<_>>().join(",")) data-p-fall=(repair.p_fall) {
                                td { a href=(sequence_page(robot, &repair.sequence, inertial_multiplier)) { (arrows(&repair.sequence)) } }
                                td style=(risk_colour(repair.p_fall)) { (p_fall(repair.p_fall, repair.unsure)) }
                                td { (format!("{:.3}", repair.peak_abs_angle)) }
                            }
                        }
                    }
                }
            }
            @if let Some(reason) = &found.reason { p.reason { (reason) "." } }
            @if !found.missing.is_empty() {
                ul.problem { @for key in &found.missing { li { (recording_name(key)) } } }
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
