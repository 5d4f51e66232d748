//! `POST /v1/robots/{robot}/predictions`.

use crate::app::predictions::{Prediction, PredictionRequest};
use crate::app::{self, App};
use crate::http::helpers::error::{ApiError, ApiResult};
use crate::http::helpers::extract::{JsonBody, Path};
use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};

/// Predicts a batch (200), or answers 202 with the jobs that simulate what it lacks; 400 for
/// a `fields` name no result has.
pub async fn predict(
    State(app): State<App>,
    Path(robot): Path<String>,
    JsonBody(request): JsonBody<PredictionRequest>,
) -> ApiResult<Response> {
    if let Some(unknown) = request.unknown_field() {
        return Err(ApiError::bad_request(unknown));
    }
    Ok(
        match app::predictions::predict(&app, &robot, request).await? {
            Prediction::Predicted(predicted) => {
                app.metrics().count_predictions(predicted.results.len());
                Json(predicted).into_response()
            }
            Prediction::Queued(queued) => (StatusCode::ACCEPTED, Json(queued)).into_response(),
        },
    )
}
