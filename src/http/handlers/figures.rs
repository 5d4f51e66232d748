//! The paper's figures for a robot's data, as SVG.

use crate::app::figures::SequenceFigure;
use crate::app::predictions::MAX_INERTIAL_MULTIPLIER;
use crate::app::{self, App};
use crate::http::helpers::error::{ApiError, ApiResult};
use crate::http::helpers::etag;
use crate::http::helpers::extract::{Path, Query};
use crate::http::helpers::parse_sequence;
use axum::extract::State;
use axum::http::HeaderMap;
use axum::response::Response;
use profeasm_core::algorithms::Params;
use serde::Deserialize;

/// The media type of the figures.
pub const SVG: &str = "image/svg+xml";

/// The query of a Fig. 2.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SequencePlot {
    /// Comma-separated primitive names.
    sequence: String,
    inertial_multiplier: Option<f64>,
}

/// Fig. 2 of a sequence: measured, stitched and predicted body angle Y, with its ETag.
pub async fn sequence(
    State(app): State<App>,
    Path(robot): Path<String>,
    Query(query): Query<SequencePlot>,
    headers: HeaderMap,
) -> ApiResult<Response> {
    let sequence = parse_sequence(&query.sequence)?;
    let inertial_multiplier = query
        .inertial_multiplier
        .unwrap_or(Params::default().inertial_multiplier);
    if !(0.0..=MAX_INERTIAL_MULTIPLIER).contains(&inertial_multiplier) {
        return Err(ApiError::bad_request(format!(
            "inertial_multiplier must be between 0 and {MAX_INERTIAL_MULTIPLIER}"
        )));
    }
    let figure = SequenceFigure {
        sequence,
        inertial_multiplier,
        title: None,
    };
    let figure = app::figures::sequence(&app, &robot, figure).await?;
    Ok(etag::tagged(&headers, SVG, figure))
}

/// Fig. 3 of an evaluation: its precision–recall curve, with its ETag.
pub async fn evaluation(
    State(app): State<App>,
    Path((robot, id)): Path<(String, i64)>,
    headers: HeaderMap,
) -> ApiResult<Response> {
    let figure = app::figures::evaluation(&app, &robot, id, None).await?;
    Ok(etag::tagged(&headers, SVG, figure))
}
