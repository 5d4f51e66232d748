//! Primitives: creating one from JSON or importing it from a keyframe file (fitted to the
//! robot's model), reading, exporting as a Webots `.motion` file, listing and deleting.

use super::error::{Error, FieldError, OrConflict, Result};
use super::{App, file_text, find_robot};
use crate::storage::Connection;
use crate::storage::{self, Page, primitives::Primitive};
use profeasm_core::domain::{Keyframe, Model, Name};
use profeasm_core::nao;
use profeasm_formats::fit::{Clamp, fit};
use profeasm_formats::{FormatError, ImportError, Pose, choregraphe, webots, xar};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Recordings grow with the square of the library (|P|(|P|+1) per iteration), so a library
/// past this size is a mistake rather than a plan.
pub const MAX_PRIMITIVES: i64 = 500;
const MAX_LABELS: usize = 32;
const MAX_LABEL_CHARS: usize = 64;
const MAX_KEYFRAMES: usize = 10_000;
/// Longest time between two keyframes a choreographer may ask for.
const MAX_KEYFRAME_DURATION_S: f64 = 600.0;

/// A primitive given as JSON.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a primitive object")]
pub struct NewPrimitive {
    /// Its name, unique in the robot's library.
    pub name: Name,
    /// What it expresses, for generated sequences.
    #[serde(default)]
    pub labels: Vec<String>,
    /// Its motion; none for a primitive that is only recorded, never simulated.
    pub keyframes: Option<Vec<Keyframe>>,
}

/// The query parameters of a file import, which stand in for the JSON body's name and labels.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImportQuery {
    name: Name,
    /// Comma-separated.
    #[serde(default)]
    labels: String,
    /// Which timeline of a `.xar` with several: a 1-based index, a box name or a box path.
    timeline: Option<String>,
    /// Which export of a Python file with several: a 1-based index or a function's name.
    part: Option<String>,
}

/// The keyframe files a primitive can be imported from.
#[derive(Debug, Clone, Copy, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MotionFormat {
    /// A Webots `.motion` file.
    WebotsMotion,
    /// A Choregraphe timeline exported as Python.
    ChoregraphePython,
    /// A Choregraphe `.xar` or `.anim` timeline.
    ChoregrapheXar,
}

impl MotionFormat {
    /// The file's poses; `query` chooses among several timelines or exports.
    fn parse(self, text: &str, query: &ImportQuery) -> Result<Vec<Pose>> {
        let (timeline, part) = (query.timeline.as_deref(), query.part.as_deref());
        match self {
            MotionFormat::WebotsMotion => webots::parse(text).map_err(invalid_file),
            MotionFormat::ChoregraphePython => {
                choregraphe::parse_python(text, part).map_err(refused_import)
            }
            MotionFormat::ChoregrapheXar => xar::parse(text, timeline).map_err(refused_import),
        }
    }

    /// Refuses a selector the format has nothing to choose with.
    fn check_selectors(self, query: &ImportQuery) -> Result<()> {
        let mut errors = Vec::new();
        if query.timeline.is_some() && !matches!(self, MotionFormat::ChoregrapheXar) {
            errors.push(FieldError {
                pointer: "/timeline".into(),
                detail: "only a .xar file has timelines to choose from".into(),
            });
        }
        if query.part.is_some() && !matches!(self, MotionFormat::ChoregraphePython) {
            errors.push(FieldError {
                pointer: "/part".into(),
                detail: "only a Choregraphe Python file has exports to choose from".into(),
            });
        }
        Error::check(errors)
    }
}

/// A file the parser refused, as the input's problem.
pub(super) fn invalid_file(error: FormatError) -> Error {
    Error::invalid("", error.to_string())
}

/// A file with several motions (or IMU topics) that were not chosen among, or that did not
/// parse.
pub(super) fn refused_import<C: Serialize>(error: ImportError<C>) -> Error {
    match error {
        ImportError::Format(error) => invalid_file(error),
        ImportError::Choose(choose) => match serde_json::to_value(&choose.candidates) {
            Ok(candidates) => Error::Choose {
                detail: choose.message,
                candidates,
            },
            Err(error) => Error::internal(error),
        },
    }
}

/// What an import read and what it had to change to fit the robot's model.
#[derive(Debug, Serialize)]
struct ImportReport {
    format: MotionFormat,
    poses: usize,
    clamps: Vec<Clamp>,
    dropped_joints: Vec<String>,
}

/// A primitive as clients see it.
#[derive(Debug, Serialize)]
pub struct PrimitiveView {
    /// Its name.
    pub name: Name,
    /// What it expresses.
    pub labels: Vec<String>,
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

/// Creates a primitive from its JSON description.
#[tracing::instrument(skip(app, new), fields(primitive = %new.name))]
pub async fn create(app: &App, robot: &str, new: NewPrimitive) -> Result<PrimitiveView> {
    store(app, robot, new, None).await
}

/// Imports a primitive from a keyframe file, fitted to the robot's model: angles past a limit
/// are set to it, joints the model lacks are dropped, and the answer reports both.
#[tracing::instrument(skip(app, query, file))]
pub async fn import<B: AsRef<[u8]> + Send + 'static>(
    app: &App,
    robot: &str,
    query: ImportQuery,
    format: MotionFormat,
    file: B,
) -> Result<PrimitiveView> {
    format.check_selectors(&query)?;
    // A 16 MiB file takes a while to parse: not on the executor.
    let (poses, query) = app
        .run_cpu(move || {
            let poses = format.parse(file_text(file.as_ref(), "motion file")?, &query);
            poses.map(|poses| (poses, query))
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
    store(app, robot, new, Some((format, poses))).await
}

/// Checks and stores a new primitive, fitting the poses of an imported file first.
async fn store(
    app: &App,
    robot: &str,
    mut new: NewPrimitive,
    file: Option<(MotionFormat, Vec<Pose>)>,
) -> Result<PrimitiveView> {
    let mut tx = storage::begin_write(&app.db).await?;
    let robot = find_robot(&mut tx, robot).await?;
    let import_report = match file {
        None => None,
        Some((format, poses)) => {
            let pose_count = poses.len();
            let fitted = fit(robot.model, poses).map_err(|unknown| {
                Error::Invalid(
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
    Error::check(errors)?;
    if storage::primitives::count(&mut tx, robot.id).await? >= MAX_PRIMITIVES {
        return Err(Error::Conflict(format!(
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
    .or_conflict(|| {
        format!(
            "robot {} has a primitive named {:?} already",
            robot.name,
            new.name.as_str()
        )
    })?;
    tx.commit().await?;
    Ok(PrimitiveView {
        import_report,
        ..primitive.into()
    })
}

/// A page of a robot's primitives, oldest first.
#[tracing::instrument(skip(app))]
pub async fn list(app: &App, robot: &str, after: i64, limit: u32) -> Result<Page<PrimitiveView>> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let page = storage::primitives::list(&mut conn, robot.id, after, limit).await?;
    Ok(page.map(PrimitiveView::from))
}

/// The primitive a robot and a name address, or [`Error::NotFound`].
async fn find_primitive(conn: &mut Connection, robot: &str, name: &str) -> Result<Primitive> {
    let robot = find_robot(conn, robot).await?;
    storage::primitives::find(conn, robot.id, name)
        .await?
        .ok_or_else(|| {
            Error::NotFound(format!(
                "robot {} has no primitive named {name:?}",
                robot.name
            ))
        })
}

/// One primitive.
#[tracing::instrument(skip(app))]
pub async fn get(app: &App, robot: &str, name: &str) -> Result<PrimitiveView> {
    let mut conn = app.db.acquire().await?;
    Ok(find_primitive(&mut conn, robot, name).await?.into())
}

/// A primitive written as a Webots motion file.
pub struct MotionFile {
    /// The file's name, `<primitive>.motion`.
    pub file_name: String,
    /// Its text.
    pub text: String,
}

/// A primitive as a Webots `.motion` file; [`Error::Conflict`] when it has no keyframes.
#[tracing::instrument(skip(app))]
pub async fn export_motion(app: &App, robot: &str, name: &str) -> Result<MotionFile> {
    let mut conn = app.db.acquire().await?;
    let primitive = find_primitive(&mut conn, robot, name).await?;
    let keyframes = primitive.keyframes.ok_or_else(|| {
        Error::Conflict(format!(
            "primitive {} has no keyframes to write as a motion file",
            primitive.name
        ))
    })?;
    Ok(MotionFile {
        file_name: format!("{}.motion", primitive.name),
        text: webots::write(&keyframes),
    })
}

/// Deletes the primitive and every recording that involves it.
#[tracing::instrument(skip(app))]
pub async fn delete(app: &App, robot: &str, name: &str) -> Result<()> {
    let mut tx = storage::begin_write(&app.db).await?;
    let primitive = find_primitive(&mut tx, robot, name).await?;
    storage::primitives::delete(&mut tx, primitive.id).await?;
    tx.commit().await?;
    Ok(())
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
