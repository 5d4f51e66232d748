use super::error::{ApiError, ApiResult, FieldError};
use super::extract::{
    PageBody, PageQuery, Path, Query, RawBody, is_json, media_type, no_query_with_json, parse_json,
    present, upload_query, upload_text,
};
use super::primitives::invalid_file;
use super::{AppState, find_robot};
use crate::domain::{Name, RecordingKey, RecordingKind, Source};
use crate::formats::imu_csv;
use crate::storage::recordings::{Filter, NewRecording, Recording, Summary};
use crate::storage::robots::Robot;
use crate::storage::{self};
use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, StatusCode, Uri, header};
use axum::response::IntoResponse;
use serde::{Deserialize, Serialize};
use sqlx::SqliteConnection;
use std::collections::{BTreeMap, HashMap};

/// The most samples one recording may hold (over two hours at 100 Hz).
pub const MAX_SAMPLES: usize = 1_000_000;

/// What a recording is of, given in the JSON body or, for CSV uploads, as query parameters.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Target {
    kind: RecordingKind,
    primitive: Option<Name>,
    from: Option<Name>,
    to: Option<Name>,
    sample_rate_hz: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a recording object")]
pub struct JsonUpload {
    kind: RecordingKind,
    #[serde(default, deserialize_with = "present")]
    primitive: Option<Name>,
    #[serde(default, deserialize_with = "present")]
    from: Option<Name>,
    #[serde(default, deserialize_with = "present")]
    to: Option<Name>,
    #[serde(default, deserialize_with = "present")]
    sample_rate_hz: Option<f64>,
    angle_x: Vec<f64>,
    angle_y: Vec<f64>,
}

impl Target {
    /// The recording key the target names, checking that exactly the fields its kind needs are given.
    fn key(self) -> ApiResult<RecordingKey> {
        let mut errors = Vec::new();
        let mut error = |field: &str, detail: String| {
            errors.push(FieldError {
                pointer: format!("/{field}"),
                detail,
            })
        };
        let kind = self.kind;
        let key = match kind {
            RecordingKind::Single | RecordingKind::StartSingle => {
                for (field, value) in [("from", &self.from), ("to", &self.to)] {
                    if value.is_some() {
                        error(
                            field,
                            format!("a {kind} recording names a primitive, not from/to"),
                        );
                    }
                }
                match self.primitive {
                    Some(primitive) if kind == RecordingKind::Single => {
                        Some(RecordingKey::Single { primitive })
                    }
                    Some(primitive) => Some(RecordingKey::StartSingle { primitive }),
                    None => {
                        error(
                            "primitive",
                            format!("a {kind} recording needs the primitive it records"),
                        );
                        None
                    }
                }
            }
            RecordingKind::Interpolation => {
                if self.primitive.is_some() {
                    error(
                        "primitive",
                        "an interpolation recording names from and to, not primitive".into(),
                    );
                }
                match (self.from, self.to) {
                    (Some(from), Some(to)) if from == to => {
                        error(
                            "to",
                            format!(
                                "an interpolation is between two different primitives, not {from} and itself"
                            ),
                        );
                        None
                    }
                    (Some(from), Some(to)) => Some(RecordingKey::Interpolation { from, to }),
                    (from, to) => {
                        if from.is_none() {
                            error(
                                "from",
                                "an interpolation recording needs from and to".into(),
                            );
                        }
                        if to.is_none() {
                            error("to", "an interpolation recording needs from and to".into());
                        }
                        None
                    }
                }
            }
        };
        match key {
            Some(key) if errors.is_empty() => Ok(key),
            _ => Err(ApiError::Invalid(errors)),
        }
    }
}

pub(super) fn check_samples(angle_x: &[f64], angle_y: &[f64]) -> ApiResult<()> {
    let mut errors = Vec::new();
    for (field, samples) in [("angle_x", angle_x), ("angle_y", angle_y)] {
        if samples.is_empty() {
            errors.push(FieldError {
                pointer: format!("/{field}"),
                detail: "needs at least one sample".into(),
            });
        }
        if samples.len() > MAX_SAMPLES {
            errors.push(FieldError {
                pointer: format!("/{field}"),
                detail: format!("at most {MAX_SAMPLES} samples"),
            });
        }
        if let Some(i) = samples.iter().position(|s| !s.is_finite()) {
            errors.push(FieldError {
                pointer: format!("/{field}/{i}"),
                detail: "must be a finite number".into(),
            });
        }
    }
    if angle_x.len() != angle_y.len() {
        errors.push(FieldError {
            pointer: "/angle_y".into(),
            detail: format!(
                "has {} samples but angle_x has {}",
                angle_y.len(),
                angle_x.len()
            ),
        });
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(ApiError::Invalid(errors))
    }
}

fn check_rate(robot: &Robot, given: Option<f64>) -> ApiResult<()> {
    match given {
        Some(rate) if rate != robot.sample_rate_hz => Err(ApiError::invalid(
            "/sample_rate_hz",
            format!(
                "{rate} Hz differs from robot {}'s {} Hz; record at the robot's rate",
                robot.name, robot.sample_rate_hz
            ),
        )),
        _ => Ok(()),
    }
}

/// Maps a key's primitive names to row ids; unknown names are reported together.
async fn resolve_key(
    conn: &mut SqliteConnection,
    robot: &Robot,
    key: &RecordingKey,
) -> ApiResult<RecordingKey<i64>> {
    let mut ids = HashMap::new();
    let mut errors = Vec::new();
    let names: Vec<(&str, &Name)> = match key {
        RecordingKey::Single { primitive } | RecordingKey::StartSingle { primitive } => {
            vec![("primitive", primitive)]
        }
        RecordingKey::Interpolation { from, to } => vec![("from", from), ("to", to)],
    };
    for (field, name) in names {
        match storage::primitives::find(conn, robot.id, name.as_str()).await? {
            Some(primitive) => {
                ids.insert(name.clone(), primitive.id);
            }
            None => errors.push(FieldError {
                pointer: format!("/{field}"),
                detail: format!("robot {} has no primitive named {name}", robot.name),
            }),
        }
    }
    if !errors.is_empty() {
        return Err(ApiError::Invalid(errors));
    }
    Ok(key.map(|name| ids[name]))
}

#[derive(Serialize)]
pub struct SummaryView {
    id: i64,
    #[serde(flatten)]
    key: RecordingKey,
    iteration: i64,
    sample_rate_hz: f64,
    samples: i64,
    /// b = d·f + 1 samples span d seconds.
    duration_s: f64,
    source: Source,
    /// The simulation seed of a simulated recording; null for uploads.
    seed: Option<i64>,
    created_at: String,
}

impl From<Summary> for SummaryView {
    fn from(s: Summary) -> Self {
        SummaryView {
            id: s.id,
            key: s.key,
            iteration: s.iteration,
            sample_rate_hz: s.sample_rate_hz,
            samples: s.samples,
            duration_s: (s.samples - 1) as f64 / s.sample_rate_hz,
            source: s.source,
            seed: s.seed,
            created_at: s.created_at,
        }
    }
}

#[derive(Serialize)]
pub struct RecordingView {
    #[serde(flatten)]
    summary: SummaryView,
    angle_x: Vec<f64>,
    angle_y: Vec<f64>,
}

impl From<Recording> for RecordingView {
    fn from(r: Recording) -> Self {
        RecordingView {
            summary: r.summary.into(),
            angle_x: r.angle_x,
            angle_y: r.angle_y,
        }
    }
}

/// The samples of an upload: given in JSON, or a robot's log still to parse.
enum Samples {
    Given {
        angle_x: Vec<f64>,
        angle_y: Vec<f64>,
    },
    Log(axum::body::Bytes),
}

/// Stores one iteration of a recording, from a JSON body or a `text/csv` log with the
/// target in the query string.
pub async fn create(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    uri: Uri,
    headers: HeaderMap,
    RawBody(body): RawBody,
) -> ApiResult<impl IntoResponse> {
    let (target, samples) = match media_type(&headers).as_deref() {
        Some(json) if is_json(json) => {
            no_query_with_json(&uri)?;
            let JsonUpload {
                kind,
                primitive,
                from,
                to,
                sample_rate_hz,
                angle_x,
                angle_y,
            } = parse_json::<JsonUpload>(&body)?;
            let target = Target {
                kind,
                primitive,
                from,
                to,
                sample_rate_hz,
            };
            (target, Samples::Given { angle_x, angle_y })
        }
        Some("text/csv") => (upload_query::<Target>(&uri)?, Samples::Log(body)),
        other => {
            return Err(ApiError::unsupported_media_type(format!(
                "send application/json or text/csv, not {}",
                other.unwrap_or("a body without Content-Type")
            )));
        }
    };
    let given_rate = target.sample_rate_hz;
    let key = target.key()?;
    let (angle_x, angle_y) = match samples {
        Samples::Given { angle_x, angle_y } => (angle_x, angle_y),
        Samples::Log(body) => {
            // The log is resampled to the robot's rate, so read that first, outside the write
            // transaction; parsing a large log is CPU work, off the executor.
            let mut conn = state.db.acquire().await?;
            let rate = find_robot(&mut conn, &robot).await?.sample_rate_hz;
            drop(conn);
            let trace = state
                .run_cpu(move || {
                    imu_csv::parse(upload_text(&body, "CSV file")?, rate).map_err(invalid_file)
                })
                .await??;
            tracing::info!(
                rows = trace.rows,
                samples = trace.angle_x.len(),
                resampled = trace.resampled,
                "read a body-angle log"
            );
            (trace.angle_x, trace.angle_y)
        }
    };
    check_samples(&angle_x, &angle_y)?;

    let mut tx = storage::begin_write(&state.db).await?;
    let robot = find_robot(&mut tx, &robot).await?;
    check_rate(&robot, given_rate)?;
    let ids = resolve_key(&mut tx, &robot, &key).await?;
    let recording = NewRecording {
        key: ids,
        sample_rate_hz: robot.sample_rate_hz,
        angle_x: &angle_x,
        angle_y: &angle_y,
        source: Source::Uploaded,
        seed: None,
    };
    let (id, _) = storage::recordings::insert(&mut tx, robot.id, &recording).await?;
    let stored = storage::recordings::find(&mut tx, robot.id, id)
        .await?
        .expect("inserted in this transaction");
    tx.commit().await?;
    let location = format!("/v1/robots/{}/recordings/{id}", robot.name);
    Ok((
        StatusCode::CREATED,
        [(header::LOCATION, location)],
        Json(SummaryView::from(stored.summary)),
    ))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListQuery {
    kind: Option<RecordingKind>,
    primitive: Option<String>,
    from: Option<String>,
    to: Option<String>,
    limit: Option<u32>,
    cursor: Option<String>,
}

pub async fn list(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    Query(query): Query<ListQuery>,
) -> ApiResult<Json<PageBody<SummaryView>>> {
    let (after, limit) = PageQuery {
        limit: query.limit,
        cursor: query.cursor.clone(),
    }
    .resolve()?;
    let filter = Filter {
        kind: query.kind,
        primitive: query.primitive.as_deref(),
        from: query.from.as_deref(),
        to: query.to.as_deref(),
    };
    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let page = storage::recordings::list(&mut conn, robot.id, &filter, after, limit).await?;
    Ok(Json(PageBody::from_page(page, SummaryView::from)))
}

pub async fn get(
    State(state): State<AppState>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<Json<RecordingView>> {
    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let recording = storage::recordings::find(&mut conn, robot.id, id)
        .await?
        .ok_or_else(|| {
            ApiError::not_found(format!("robot {} has no recording {id}", robot.name))
        })?;
    Ok(Json(recording.into()))
}

pub async fn delete(
    State(state): State<AppState>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<StatusCode> {
    let mut tx = storage::begin_write(&state.db).await?;
    let robot = find_robot(&mut tx, &robot).await?;
    if !storage::recordings::delete(&mut tx, robot.id, id).await? {
        return Err(ApiError::not_found(format!(
            "robot {} has no recording {id}",
            robot.name
        )));
    }
    tx.commit().await?;
    Ok(StatusCode::NO_CONTENT)
}

#[derive(Serialize)]
pub struct PrimitiveCoverage {
    name: Name,
    single: i64,
    start_single: i64,
}

#[derive(Serialize)]
pub struct PairCoverage {
    from: Name,
    to: Name,
    interpolation: i64,
}

#[derive(Serialize)]
pub struct Coverage {
    primitives: Vec<PrimitiveCoverage>,
    interpolations: Vec<PairCoverage>,
    /// Every key without a single recording.
    missing: Vec<RecordingKey>,
    complete: bool,
}

/// Iteration counts per recording key, over every primitive and ordered pair of distinct primitives.
pub async fn coverage(
    State(state): State<AppState>,
    Path(robot): Path<String>,
) -> ApiResult<Json<Coverage>> {
    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    let counts: BTreeMap<RecordingKey<i64>, i64> = storage::recordings::counts(&mut conn, robot.id)
        .await?
        .into_iter()
        .collect();
    let count = |key: RecordingKey<i64>| counts.get(&key).copied().unwrap_or(0);
    let name_of: HashMap<i64, &Name> = primitives.iter().map(|p| (p.id, &p.name)).collect();
    let mut missing = Vec::new();
    let mut note_missing = |key: RecordingKey<i64>, n: i64| {
        if n == 0 {
            missing.push(key.map(|id| name_of[id].clone()));
        }
    };
    let mut per_primitive = Vec::new();
    for p in &primitives {
        let single = count(RecordingKey::Single { primitive: p.id });
        let start_single = count(RecordingKey::StartSingle { primitive: p.id });
        note_missing(RecordingKey::Single { primitive: p.id }, single);
        note_missing(RecordingKey::StartSingle { primitive: p.id }, start_single);
        per_primitive.push(PrimitiveCoverage {
            name: p.name.clone(),
            single,
            start_single,
        });
    }
    let mut pairs = Vec::new();
    for from in &primitives {
        for to in primitives.iter().filter(|to| to.id != from.id) {
            let key = RecordingKey::Interpolation {
                from: from.id,
                to: to.id,
            };
            let interpolation = count(key);
            note_missing(key, interpolation);
            pairs.push(PairCoverage {
                from: from.name.clone(),
                to: to.name.clone(),
                interpolation,
            });
        }
    }
    let complete = missing.is_empty();
    Ok(Json(Coverage {
        primitives: per_primitive,
        interpolations: pairs,
        missing,
        complete,
    }))
}
