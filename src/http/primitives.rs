use super::error::{ApiError, ApiResult, FieldError};
use super::extract::{
    PageBody, PageQuery, Path, Query, RawBody, is_json, media_type, no_query_with_json, parse_json,
    upload_query, upload_text,
};
use super::{AppState, find_robot};
use crate::domain::{Keyframe, Model, Name};
use crate::formats::fit::{Clamp, fit};
use crate::formats::{FormatError, Pose, choregraphe, webots, xar};
use crate::nao;
use crate::storage::{self, primitives::Primitive};
use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, StatusCode, Uri, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use sqlx::SqliteConnection;
use std::collections::BTreeMap;

/// Recordings grow with the square of the library (|P|(|P|+1) per iteration), so a library
/// past this size is a mistake rather than a plan.
pub const MAX_PRIMITIVES: i64 = 500;
const MAX_LABELS: usize = 32;
const MAX_LABEL_CHARS: usize = 64;
const MAX_KEYFRAMES: usize = 10_000;
/// Longest time between two keyframes a choreographer may ask for.
const MAX_KEYFRAME_DURATION_S: f64 = 600.0;

#[derive(Deserialize)]
#[serde(deny_unknown_fields, expecting = "a primitive object")]
pub struct NewPrimitive {
    name: Name,
    #[serde(default)]
    labels: Vec<String>,
    keyframes: Option<Vec<Keyframe>>,
}

/// The query parameters of a file import, which stand in for the JSON body's name and labels.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ImportQuery {
    name: Name,
    /// Comma-separated.
    #[serde(default)]
    labels: String,
}

/// The keyframe files a primitive can be imported from, by the media type they are sent as.
#[derive(Debug, Clone, Copy, Serialize)]
#[serde(rename_all = "snake_case")]
enum MotionFormat {
    WebotsMotion,
    ChoregraphePython,
    ChoregrapheXar,
}

impl MotionFormat {
    const MEDIA_TYPES: [(&str, MotionFormat); 3] = [
        ("text/x-webots-motion", MotionFormat::WebotsMotion),
        ("text/x-choregraphe-python", MotionFormat::ChoregraphePython),
        (
            "application/x-choregraphe-xar",
            MotionFormat::ChoregrapheXar,
        ),
    ];

    fn of(media_type: &str) -> Option<Self> {
        Self::MEDIA_TYPES
            .iter()
            .find(|(name, _)| *name == media_type)
            .map(|&(_, format)| format)
    }

    fn parse(self, text: &str) -> Result<Vec<Pose>, FormatError> {
        match self {
            MotionFormat::WebotsMotion => webots::parse(text),
            MotionFormat::ChoregraphePython => choregraphe::parse_python(text),
            MotionFormat::ChoregrapheXar => xar::parse(text),
        }
    }
}

pub(super) fn invalid_file(error: FormatError) -> ApiError {
    ApiError::invalid("", error.to_string())
}

/// What an import read and what it had to change to fit the robot's model.
#[derive(Serialize)]
struct ImportReport {
    format: MotionFormat,
    poses: usize,
    clamps: Vec<Clamp>,
    dropped_joints: Vec<String>,
}

#[derive(Serialize)]
pub struct PrimitiveView {
    name: Name,
    labels: Vec<String>,
    keyframes: Option<Vec<Keyframe>>,
    created_at: String,
    /// Only in the answer to a file import.
    #[serde(rename = "import", skip_serializing_if = "Option::is_none")]
    import_report: Option<ImportReport>,
}

impl From<Primitive> for PrimitiveView {
    fn from(p: Primitive) -> Self {
        PrimitiveView {
            name: p.name,
            labels: p.labels,
            keyframes: p.keyframes,
            created_at: p.created_at,
            import_report: None,
        }
    }
}

fn check_labels(labels: &[String], errors: &mut Vec<FieldError>) {
    let mut error = |pointer: String, detail: String| errors.push(FieldError { pointer, detail });
    if labels.len() > MAX_LABELS {
        error("/labels".into(), format!("at most {MAX_LABELS} labels"));
    }
    for (i, label) in labels.iter().enumerate() {
        if label.trim().is_empty()
            || label.trim() != label
            || label.chars().count() > MAX_LABEL_CHARS
        {
            error(
                format!("/labels/{i}"),
                format!(
                    "a label is 1-{MAX_LABEL_CHARS} characters without leading or trailing spaces"
                ),
            );
        } else if labels[..i].contains(label) {
            error(
                format!("/labels/{i}"),
                format!("label {label:?} is given twice"),
            );
        }
    }
}

/// Checks keyframe durations and each keyframe's joints (see [`check_joints`]).
fn check_keyframes(model: Model, keyframes: &[Keyframe], errors: &mut Vec<FieldError>) {
    let mut error = |pointer: &str, detail: String| {
        errors.push(FieldError {
            pointer: pointer.into(),
            detail,
        })
    };
    if keyframes.is_empty() {
        error(
            "/keyframes",
            "give at least one keyframe, or omit keyframes for a recording-only primitive".into(),
        );
    }
    if keyframes.len() > MAX_KEYFRAMES {
        error("/keyframes", format!("at most {MAX_KEYFRAMES} keyframes"));
    }
    for (k, keyframe) in keyframes.iter().enumerate() {
        // The first move may be "as fast as the robot's velocity fraction allows" (0), as a
        // Webots file whose first pose is at 0 ms asks; later ones need a duration to differ
        // from the keyframe before.
        let least = if k == 0 { "at least 0" } else { "above 0" };
        let shortest_ok = if k == 0 {
            keyframe.duration_s >= 0.0
        } else {
            keyframe.duration_s > 0.0
        };
        if !(shortest_ok && keyframe.duration_s <= MAX_KEYFRAME_DURATION_S) {
            errors.push(FieldError {
                pointer: format!("/keyframes/{k}/duration_s"),
                detail: format!("must be {least} and at most {MAX_KEYFRAME_DURATION_S} s"),
            });
        }
        check_joints(
            model,
            &keyframe.joints,
            &format!("/keyframes/{k}/joints"),
            errors,
        );
    }
}

/// Checks a pose against the model's joint table: every joint known, every angle within its
/// limits, and the coupled hip joints in agreement. Robots of model `other` have no table, so
/// only names and finiteness are checked there.
pub(super) fn check_joints(
    model: Model,
    joints: &BTreeMap<String, f64>,
    pointer: &str,
    errors: &mut Vec<FieldError>,
) {
    let mut error = |pointer: String, detail: String| errors.push(FieldError { pointer, detail });
    for (joint, &angle) in joints {
        let pointer = format!("{pointer}/{joint}");
        match (model, nao::find_joint(model, joint)) {
            (Model::Other, _) => {
                if Name::try_from(joint.clone()).is_err() {
                    error(pointer, format!("joint name {joint:?} is not a valid name"));
                } else if !angle.is_finite() {
                    error(pointer, "the angle must be a finite number".into());
                }
            }
            (_, None) => error(pointer, format!("{model} has no joint named {joint:?}")),
            (_, Some(limits)) if !(limits.lower..=limits.upper).contains(&angle) => error(
                pointer,
                format!(
                    "{angle} is outside {joint}'s limits [{}, {}] on {model}",
                    limits.lower, limits.upper
                ),
            ),
            _ => {}
        }
    }
    let (left, right) = nao::COUPLED_HIP_YAW_PITCH;
    if let (Some(l), Some(r)) = (joints.get(left), joints.get(right))
        && l != r
    {
        error(
            format!("{pointer}/{right}"),
            format!("{left} and {right} are one motor: give them the same angle or name only one"),
        );
    }
}

/// Creates a primitive from a JSON body, or imports one from a keyframe file whose format the
/// media type names (name and labels then come from the query string).
pub async fn create(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    uri: Uri,
    headers: HeaderMap,
    RawBody(body): RawBody,
) -> ApiResult<impl IntoResponse> {
    let media = media_type(&headers);
    let (mut new, file) = match (
        media.as_deref(),
        media.as_deref().and_then(MotionFormat::of),
    ) {
        (Some(json), _) if is_json(json) => {
            no_query_with_json(&uri)?;
            (parse_json::<NewPrimitive>(&body)?, None)
        }
        (_, Some(format)) => {
            let query: ImportQuery = upload_query(&uri)?;
            // A 16 MiB file takes a while to parse: not on the executor.
            let poses = state
                .run_cpu(move || {
                    format
                        .parse(upload_text(&body, "motion file")?)
                        .map_err(invalid_file)
                })
                .await??;
            let labels = query
                .labels
                .split(',')
                .filter(|l| !l.is_empty())
                .map(str::to_owned)
                .collect();
            let new = NewPrimitive {
                name: query.name,
                labels,
                keyframes: None,
            };
            (new, Some((format, poses)))
        }
        (other, None) => {
            let accepted: Vec<&str> = std::iter::once("application/json")
                .chain(MotionFormat::MEDIA_TYPES.iter().map(|(name, _)| *name))
                .collect();
            return Err(ApiError::unsupported_media_type(format!(
                "send one of {}, not {}",
                accepted.join(", "),
                other.unwrap_or("a body without Content-Type")
            )));
        }
    };

    let mut tx = storage::begin_write(&state.db).await?;
    let robot = find_robot(&mut tx, &robot).await?;
    let import_report = match file {
        None => None,
        Some((format, poses)) => {
            let pose_count = poses.len();
            let fitted = fit(robot.model, poses).map_err(|unknown| {
                ApiError::Invalid(
                    unknown
                        .into_iter()
                        .map(|joint| FieldError {
                            pointer: String::new(),
                            detail: format!("{} has no joint named {joint:?}", robot.model),
                        })
                        .collect(),
                )
            })?;
            new.keyframes = Some(fitted.keyframes);
            Some(ImportReport {
                format,
                poses: pose_count,
                clamps: fitted.clamps,
                dropped_joints: fitted.dropped_joints,
            })
        }
    };
    let mut errors = Vec::new();
    check_labels(&new.labels, &mut errors);
    if let Some(keyframes) = &new.keyframes {
        check_keyframes(robot.model, keyframes, &mut errors);
    }
    if !errors.is_empty() {
        return Err(ApiError::Invalid(errors));
    }
    if storage::primitives::count(&mut tx, robot.id).await? >= MAX_PRIMITIVES {
        return Err(ApiError::conflict(format!(
            "robot {} has the maximum of {MAX_PRIMITIVES} primitives",
            robot.name
        )));
    }
    let primitive = storage::primitives::insert(
        &mut tx,
        robot.id,
        &new.name,
        &new.labels,
        new.keyframes.as_deref(),
    )
    .await
    .map_err(|e| {
        if storage::is_unique_violation(&e) {
            ApiError::conflict(format!(
                "robot {} has a primitive named {:?} already",
                robot.name,
                new.name.as_str()
            ))
        } else {
            e.into()
        }
    })?;
    tx.commit().await?;
    let location = format!("/v1/robots/{}/primitives/{}", robot.name, primitive.name);
    Ok((
        StatusCode::CREATED,
        [(header::LOCATION, location)],
        Json(PrimitiveView {
            import_report,
            ..primitive.into()
        }),
    ))
}

pub async fn list(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<PrimitiveView>>> {
    let (after, limit) = page.resolve()?;
    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let page = storage::primitives::list(&mut conn, robot.id, after, limit).await?;
    Ok(Json(PageBody::from_page(page, PrimitiveView::from)))
}

/// The primitive a path names, or 404.
pub(super) async fn find_primitive(
    conn: &mut SqliteConnection,
    robot: &str,
    name: &str,
) -> ApiResult<(i64, Primitive)> {
    let robot = find_robot(conn, robot).await?;
    let primitive = storage::primitives::find(conn, robot.id, name)
        .await?
        .ok_or_else(|| {
            ApiError::not_found(format!(
                "robot {} has no primitive named {name:?}",
                robot.name
            ))
        })?;
    Ok((robot.id, primitive))
}

/// A primitive as JSON, or as a Webots `.motion` file when the last segment is
/// `<name>.motion` (names cannot contain dots, and the router has no suffix matching).
pub async fn get(
    State(state): State<AppState>,
    Path((robot, name)): Path<(String, String)>,
) -> ApiResult<Response> {
    let mut conn = state.db.acquire().await?;
    if let Some(name) = name.strip_suffix(MOTION_SUFFIX) {
        let (_, primitive) = find_primitive(&mut conn, &robot, name).await?;
        return export_motion(primitive);
    }
    let (_, primitive) = find_primitive(&mut conn, &robot, &name).await?;
    Ok(Json(PrimitiveView::from(primitive)).into_response())
}

pub const ROUTE: &str = "/v1/robots/{robot}/primitives/{primitive}";
/// Served by [`ROUTE`]'s pattern: the router has no suffix matching.
pub const MOTION_ROUTE: &str = "/v1/robots/{robot}/primitives/{primitive}.motion";
pub const MOTION_SUFFIX: &str = ".motion";

/// Whether a request that matched `route` at `path` is for the `.motion` export.
pub fn is_motion_export(route: &str, path: &str) -> bool {
    route == ROUTE && path.ends_with(MOTION_SUFFIX)
}
/// What `<name>.motion` serves, for the Allow header of its 405s.
pub const MOTION_METHODS: &str = "GET,HEAD";

fn export_motion(primitive: Primitive) -> ApiResult<Response> {
    let keyframes = primitive.keyframes.ok_or_else(|| {
        ApiError::conflict(format!(
            "primitive {} has no keyframes to write as a motion file",
            primitive.name
        ))
    })?;
    Ok((
        [
            (header::CONTENT_TYPE, "text/x-webots-motion".to_owned()),
            (
                header::CONTENT_DISPOSITION,
                format!("attachment; filename=\"{}{MOTION_SUFFIX}\"", primitive.name),
            ),
        ],
        webots::write(&keyframes),
    )
        .into_response())
}

/// Deletes the primitive and every recording that involves it.
pub async fn delete(
    State(state): State<AppState>,
    Path((robot, name)): Path<(String, String)>,
) -> ApiResult<StatusCode> {
    if name.ends_with(MOTION_SUFFIX) {
        return Err(ApiError::MethodNotAllowed {
            allow: MOTION_METHODS,
        });
    }
    let mut tx = storage::begin_write(&state.db).await?;
    let (_, primitive) = find_primitive(&mut tx, &robot, &name).await?;
    storage::primitives::delete(&mut tx, primitive.id).await?;
    tx.commit().await?;
    Ok(StatusCode::NO_CONTENT)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn keyframe(joints: &[(&str, f64)]) -> Keyframe {
        Keyframe {
            duration_s: 1.0,
            joints: joints.iter().map(|(j, a)| (j.to_string(), *a)).collect(),
        }
    }

    fn errors_of(model: Model, keyframes: &[Keyframe]) -> Vec<FieldError> {
        let mut errors = Vec::new();
        check_keyframes(model, keyframes, &mut errors);
        errors
    }

    #[test]
    fn limits_are_checked_per_model() {
        assert!(
            errors_of(
                Model::NaoH25,
                &[keyframe(&[("HeadPitch", 0.5), ("LHand", 1.0)])]
            )
            .is_empty()
        );
        let errors = errors_of(Model::NaoH25, &[keyframe(&[("HeadPitch", 0.6)])]);
        assert_eq!(errors.len(), 1);
        assert!(
            errors[0].detail.contains("HeadPitch") && errors[0].detail.contains("0.514872"),
            "{errors:?}"
        );
        assert_eq!(errors[0].pointer, "/keyframes/0/joints/HeadPitch");
        assert_eq!(
            errors_of(Model::NaoH21, &[keyframe(&[("LHand", 0.5)])]).len(),
            1
        );
        assert!(errors_of(Model::Other, &[keyframe(&[("Whatever", 9.0)])]).is_empty());
    }

    #[test]
    fn the_coupled_hips_must_agree() {
        assert!(
            errors_of(
                Model::NaoH25,
                &[keyframe(&[("LHipYawPitch", -0.2), ("RHipYawPitch", -0.2)])]
            )
            .is_empty()
        );
        assert_eq!(
            errors_of(
                Model::NaoH25,
                &[keyframe(&[("LHipYawPitch", -0.2), ("RHipYawPitch", 0.1)])]
            )
            .len(),
            1
        );
    }

    #[test]
    fn labels_are_checked() {
        let mut errors = Vec::new();
        check_labels(
            &["sad".into(), "sad".into(), " x".into(), "".into()],
            &mut errors,
        );
        assert_eq!(errors.len(), 3);
    }
}
