//! Recordings: storing one iteration of a recording (given as JSON or read from a robot's
//! CSV log or ROS 2 bag), reading, listing and deleting them, and a robot's coverage of what its library
//! needs.

use super::error::{Error, FieldError, Result};
use super::primitives::{invalid_file, refused_import};
use super::{App, file_text, find_robot, present};
use crate::storage::Connection;
use crate::storage::primitives::Primitive;
use crate::storage::recordings::{NewRecording, Recording, Summary};
use crate::storage::robots::Robot;
use crate::storage::{self, Page};
use profeasm_core::algorithms::Params;
use profeasm_core::domain::{Axis, Name, RecordingKey, RecordingKind, Source};
use profeasm_core::falls::{RecordedFall, first_fall};
use profeasm_formats::imu::ImuTrace;
use profeasm_formats::{imu_csv, ros_bag};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};

/// The most samples one recording may hold (over two hours at 100 Hz).
pub const MAX_SAMPLES: usize = 1_000_000;

/// What a recording is of, given in the JSON body or, for log uploads, as query parameters.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Target {
    kind: RecordingKind,
    primitive: Option<Name>,
    from: Option<Name>,
    to: Option<Name>,
    sample_rate_hz: Option<f64>,
    /// A CSV log's separator; sniffed from its header when not given.
    delimiter: Option<CsvDelimiter>,
    /// A bag's IMU topic, by name or 1-based index, when it has several.
    topic: Option<String>,
}

/// A CSV log's separator, as `?delimiter=` names it.
#[derive(Debug, Clone, Copy, Deserialize)]
pub enum CsvDelimiter {
    /// `,`
    #[serde(rename = ",")]
    Comma,
    /// `;`, as spreadsheets in locales with decimal commas write.
    #[serde(rename = ";")]
    Semicolon,
    /// A tab, spelt `tab` (or sent as `%09`).
    #[serde(rename = "tab", alias = "\t")]
    Tab,
}

impl CsvDelimiter {
    fn byte(self) -> u8 {
        match self {
            CsvDelimiter::Comma => b',',
            CsvDelimiter::Semicolon => b';',
            CsvDelimiter::Tab => b'\t',
        }
    }
}

/// A recording given as JSON: its target and its samples.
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
    fn key(self) -> Result<RecordingKey> {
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
            _ => Err(Error::Invalid(errors)),
        }
    }
}

pub(super) fn check_samples(angle_x: &[f64], angle_y: &[f64]) -> Result<()> {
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
    Error::check(errors)
}

fn check_rate(robot: &Robot, given: Option<f64>) -> Result<()> {
    match given {
        Some(rate) if rate != robot.sample_rate_hz => Err(Error::invalid(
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
    conn: &mut Connection,
    robot: &Robot,
    key: &RecordingKey,
) -> Result<RecordingKey<i64>> {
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
        return Err(Error::Invalid(errors));
    }
    Ok(key.map(|name| ids[name]))
}

/// A recording without its samples, as lists show it.
#[derive(Debug, Serialize)]
pub struct SummaryView {
    /// Its id, in the robot's list.
    pub id: i64,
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

/// A recording with its samples.
#[derive(Debug, Serialize)]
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
pub enum Samples<B> {
    /// Angles as given, at the robot's rate.
    Given {
        /// AngleX, roll (rad).
        angle_x: Vec<f64>,
        /// AngleY, pitch (rad).
        angle_y: Vec<f64>,
    },
    /// A log with timestamps, resampled to the robot's rate.
    Log {
        /// What the log is.
        format: LogFormat,
        /// Its bytes.
        body: B,
    },
}

/// The timestamped logs a recording can be read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogFormat {
    /// Body angles as CSV (docs/formats.md §CSV body-angle logs).
    Csv,
    /// A ROS 2 bag in MCAP with a `sensor_msgs/msg/Imu` topic.
    RosBag,
}

impl Target {
    /// Refuses a query parameter the log's format has no use for.
    fn check_options(&self, format: LogFormat) -> Result<()> {
        let mut errors = Vec::new();
        if self.delimiter.is_some() && format != LogFormat::Csv {
            errors.push(FieldError {
                pointer: "/delimiter".into(),
                detail: "only a CSV log has a separator".into(),
            });
        }
        if self.topic.is_some() && format != LogFormat::RosBag {
            errors.push(FieldError {
                pointer: "/topic".into(),
                detail: "only a ROS 2 bag has topics to choose from".into(),
            });
        }
        Error::check(errors)
    }
}

impl LogFormat {
    /// The trace in `log`, at `rate`; `delimiter` and `topic` as [`Target`] has them.
    fn parse(
        self,
        log: &[u8],
        rate: f64,
        delimiter: Option<u8>,
        topic: Option<&str>,
    ) -> Result<ImuTrace> {
        match self {
            LogFormat::Csv => {
                imu_csv::parse(file_text(log, "CSV file")?, rate, delimiter).map_err(invalid_file)
            }
            LogFormat::RosBag => ros_bag::parse(log, rate, topic).map_err(refused_import),
        }
    }
}

impl JsonUpload {
    /// The upload's target and its samples.
    pub fn into_parts<B>(self) -> (Target, Samples<B>) {
        let JsonUpload {
            kind,
            primitive,
            from,
            to,
            sample_rate_hz,
            angle_x,
            angle_y,
        } = self;
        let target = Target {
            kind,
            primitive,
            from,
            to,
            sample_rate_hz,
            delimiter: None,
            topic: None,
        };
        (target, Samples::Given { angle_x, angle_y })
    }
}

/// A stored recording as its upload answers it: the summary, and what the caller should know
/// about the samples.
#[derive(Debug, Serialize)]
pub struct Uploaded {
    /// The recording.
    #[serde(flatten)]
    pub summary: SummaryView,
    /// Sentences about the samples; empty when there is nothing to say.
    pub warnings: Vec<String>,
}

/// The fall threshold and axis a recording is checked against: a prediction's defaults
/// (`fallen_threshold` 1 rad on angle Y, the paper's), as a robot has no threshold of its own.
fn default_fall_check() -> (f64, Axis) {
    (Params::default().fallen_threshold, Axis::default())
}

/// Whether a recording of `kind` is of a primitive alone, which the paper takes to be stable.
fn of_a_primitive_alone(kind: RecordingKind) -> bool {
    matches!(kind, RecordingKind::Single | RecordingKind::StartSingle)
}

/// The warning for a recording of a primitive alone whose angle passes the fall threshold.
fn falls_alone_warning(key: &RecordingKey, fall: &RecordedFall, rate: f64) -> String {
    let (threshold, _) = default_fall_check();
    let (kind, primitive) = match key {
        RecordingKey::Single { primitive } => ("single", primitive),
        RecordingKey::StartSingle { primitive } => ("start_single", primitive),
        RecordingKey::Interpolation { from, .. } => ("interpolation", from),
    };
    format!(
        "this {kind} recording of {primitive} falls on its own: angle {} reaches {:.3} rad at {:.2} s, \
         beyond the {threshold} rad fall threshold predictions use by default; the primitive alone \
         should stand (the paper records only primitives that do), and every sequence through it \
         will be predicted to fall",
        if fall.axis == Axis::X { "X" } else { "Y" },
        fall.angle,
        fall.sample as f64 / rate,
    )
}

/// Stores one iteration of a recording at the robot's rate; a recording of a primitive alone
/// that falls is stored too (it may be what the robot does), with a warning.
#[tracing::instrument(skip(app, target, samples))]
pub async fn upload<B: AsRef<[u8]> + Send + 'static>(
    app: &App,
    robot: &str,
    target: Target,
    samples: Samples<B>,
) -> Result<Uploaded> {
    let given_rate = target.sample_rate_hz;
    let delimiter = target.delimiter.map(CsvDelimiter::byte);
    let topic = target.topic.clone();
    if let Samples::Log { format, .. } = &samples {
        target.check_options(*format)?;
    }
    let key = target.key()?;
    let (angle_x, angle_y) = match samples {
        Samples::Given { angle_x, angle_y } => (angle_x, angle_y),
        Samples::Log { format, body } => {
            // The log is resampled to the robot's rate, so read that first, outside the write
            // transaction; parsing a large log is CPU work, off the executor.
            let mut conn = app.db.acquire().await?;
            let rate = find_robot(&mut conn, robot).await?.sample_rate_hz;
            drop(conn);
            let log = app
                .run_cpu(move || format.parse(body.as_ref(), rate, delimiter, topic.as_deref()))
                .await??;
            tracing::info!(
                ?format,
                rows = log.rows,
                samples = log.angle_x.len(),
                resampled = log.resampled,
                "read a body-angle log"
            );
            (log.angle_x, log.angle_y)
        }
    };
    check_samples(&angle_x, &angle_y)?;

    let mut tx = storage::begin_write(&app.db).await?;
    let robot = find_robot(&mut tx, robot).await?;
    check_rate(&robot, given_rate)?;
    let ids = resolve_key(&mut tx, &robot, &key).await?;
    let recorded = storage::recordings::counts(&mut tx, robot.id)
        .await?
        .into_iter()
        .find_map(|(stored, n)| (stored == ids).then_some(n))
        .unwrap_or(0);
    app.check_room(&key, recorded, 1)?;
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
    let (threshold, axis) = default_fall_check();
    let warnings = of_a_primitive_alone(key.kind())
        .then(|| first_fall(&angle_x, &angle_y, axis, threshold))
        .flatten()
        .map(|fall| falls_alone_warning(&key, &fall, robot.sample_rate_hz))
        .into_iter()
        .collect();
    Ok(Uploaded {
        summary: stored.summary.into(),
        warnings,
    })
}

/// Which recordings a list shows; every filter given must match.
#[derive(Debug, Default)]
pub struct RecordingFilter {
    /// Only this kind.
    pub kind: Option<RecordingKind>,
    /// Only recordings of this primitive alone.
    pub primitive: Option<String>,
    /// Only interpolations from this primitive.
    pub from: Option<String>,
    /// Only interpolations into this primitive.
    pub to: Option<String>,
}

/// A page of a robot's recordings, oldest first.
#[tracing::instrument(skip(app))]
pub async fn list(
    app: &App,
    robot: &str,
    filter: &RecordingFilter,
    after: i64,
    limit: u32,
) -> Result<Page<SummaryView>> {
    let filter = storage::recordings::Filter {
        kind: filter.kind,
        primitive: filter.primitive.as_deref(),
        from: filter.from.as_deref(),
        to: filter.to.as_deref(),
    };
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let page = storage::recordings::list(&mut conn, robot.id, &filter, after, limit).await?;
    Ok(page.map(SummaryView::from))
}

/// One recording with its samples.
#[tracing::instrument(skip(app))]
pub async fn get(app: &App, robot: &str, id: i64) -> Result<RecordingView> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let recording = storage::recordings::find(&mut conn, robot.id, id)
        .await?
        .ok_or_else(|| Error::NotFound(format!("robot {} has no recording {id}", robot.name)))?;
    Ok(recording.into())
}

/// Deletes one recording.
#[tracing::instrument(skip(app))]
pub async fn delete(app: &App, robot: &str, id: i64) -> Result<()> {
    let mut tx = storage::begin_write(&app.db).await?;
    let robot = find_robot(&mut tx, robot).await?;
    if !storage::recordings::delete(&mut tx, robot.id, id).await? {
        return Err(Error::NotFound(format!(
            "robot {} has no recording {id}",
            robot.name
        )));
    }
    tx.commit().await?;
    Ok(())
}

/// How many iterations a primitive's own recordings have, and how many of them fall.
#[derive(Debug, Serialize)]
pub struct PrimitiveCoverage {
    /// The primitive.
    pub name: Name,
    /// Iterations of single_P.
    pub single: i64,
    /// Iterations of start_single_P.
    pub start_single: i64,
    /// Iterations of single_P whose angle passes the default fall threshold.
    pub single_falling: i64,
    /// Iterations of start_single_P whose angle passes the default fall threshold.
    pub start_single_falling: i64,
}

/// How many iterations an ordered pair's interpolation has.
#[derive(Debug, Serialize)]
pub struct PairCoverage {
    /// The primitive interpolated from.
    pub from: Name,
    /// The primitive interpolated to.
    pub to: Name,
    /// Iterations of the interpolation.
    pub interpolation: i64,
}

/// What a robot has recorded of everything its library could need.
#[derive(Debug, Serialize)]
pub struct Coverage {
    /// Per primitive, in the library's order.
    pub primitives: Vec<PrimitiveCoverage>,
    /// Per ordered pair of distinct primitives, by their first and then second primitive.
    pub interpolations: Vec<PairCoverage>,
    /// Every key without a single recording.
    pub missing: Vec<RecordingKey>,
    /// Every recording of a primitive alone (single, start_single) that passes the default
    /// fall threshold, which the paper takes never to happen.
    pub falls_alone: Vec<FallingRecording>,
    /// Whether nothing is missing.
    pub complete: bool,
}

/// A recording of a primitive alone that falls.
#[derive(Debug, Serialize)]
pub struct FallingRecording {
    /// Its id.
    pub id: i64,
    /// What it records.
    #[serde(flatten)]
    pub key: RecordingKey,
    /// The sentence its upload answered with.
    pub warning: String,
}

/// Iteration counts per recording key, over every primitive and ordered pair of distinct primitives.
#[tracing::instrument(skip(app))]
pub async fn coverage(app: &App, robot: &str) -> Result<Coverage> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    coverage_of(&mut conn, robot.id, &primitives).await
}

/// [`coverage`] of the robot with this id and these primitives.
pub(super) async fn coverage_of(
    conn: &mut Connection,
    robot_id: i64,
    primitives: &[Primitive],
) -> Result<Coverage> {
    let counts: BTreeMap<RecordingKey<i64>, i64> = storage::recordings::counts(conn, robot_id)
        .await?
        .into_iter()
        .collect();
    let count = |key: RecordingKey<i64>| counts.get(&key).copied().unwrap_or(0);
    let name_of: HashMap<i64, &Name> = primitives.iter().map(|p| (p.id, &p.name)).collect();
    let falls_alone = falling_alone(conn, robot_id, primitives, &name_of).await?;
    let falling = |key: RecordingKey<i64>| {
        let key = key.map(|id| name_of[id].clone());
        falls_alone.iter().filter(|f| f.key == key).count() as i64
    };
    let mut missing = Vec::new();
    let mut note_missing = |key: RecordingKey<i64>, n: i64| {
        if n == 0 {
            missing.push(key.map(|id| name_of[id].clone()));
        }
    };
    let mut per_primitive = Vec::new();
    for p in primitives {
        let single = count(RecordingKey::Single { primitive: p.id });
        let start_single = count(RecordingKey::StartSingle { primitive: p.id });
        note_missing(RecordingKey::Single { primitive: p.id }, single);
        note_missing(RecordingKey::StartSingle { primitive: p.id }, start_single);
        per_primitive.push(PrimitiveCoverage {
            name: p.name.clone(),
            single,
            start_single,
            single_falling: falling(RecordingKey::Single { primitive: p.id }),
            start_single_falling: falling(RecordingKey::StartSingle { primitive: p.id }),
        });
    }
    let mut pairs = Vec::new();
    for from in primitives {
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
    Ok(Coverage {
        primitives: per_primitive,
        interpolations: pairs,
        missing,
        falls_alone,
        complete,
    })
}

/// The recordings of primitives alone that pass the default fall threshold, in the order of
/// the library and then of iterations. Reads only those recordings, and only the watched axis.
async fn falling_alone(
    conn: &mut Connection,
    robot_id: i64,
    primitives: &[Primitive],
    name_of: &HashMap<i64, &Name>,
) -> Result<Vec<FallingRecording>> {
    let (threshold, axis) = default_fall_check();
    let keys: Vec<RecordingKey<i64>> = primitives
        .iter()
        .flat_map(|p| {
            [
                RecordingKey::Single { primitive: p.id },
                RecordingKey::StartSingle { primitive: p.id },
            ]
        })
        .collect();
    let rate = storage::robots::get(conn, robot_id)
        .await?
        .map_or(1.0, |robot| robot.sample_rate_hz);
    let mut recordings =
        storage::recordings::samples_of(conn, robot_id, &keys, axis.into()).await?;
    recordings.sort_by_key(|r| keys.iter().position(|k| *k == r.key));
    Ok(recordings
        .into_iter()
        .filter_map(|r| {
            let fall = first_fall(&r.angle_x, &r.angle_y, axis, threshold)?;
            let key = r.key.map(|id| name_of[id].clone());
            let warning = falls_alone_warning(&key, &fall, rate);
            Some(FallingRecording {
                id: r.id,
                key,
                warning,
            })
        })
        .collect())
}
