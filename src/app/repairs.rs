//! Repairs: for a sequence, up to `k` other sequences that express the same task (the same
//! labels, one primitive per label) and are predicted to stand, lowest probability of falling
//! first, then lowest peak. Found by the exact best-first search of `/searches`, ranking by the
//! calibrated ensemble probability, which never decreases as a prefix grows.

use super::calibration::Tried;
use super::error::{Error, FieldError, Result};
use super::library;
use super::predictions::{EffectiveParams, ParamsInput};
use super::searches::checked_limits;
use super::sequences::{check_labels, resolve_sequences};
use super::{App, find_robot, present};
use crate::storage;
use profeasm_core::algorithms::{LabelOrder, SearchLimits};
use profeasm_core::batch;
use profeasm_core::domain::{Axis, Name, RecordingKey};
use profeasm_core::ensemble::LaneOutcome;
use profeasm_core::risk::{self, Features};
use serde::{Deserialize, Serialize};

/// How many repairs a request answers by default.
pub const DEFAULT_K: i64 = 3;
/// The most repairs a request may ask for.
pub const MAX_K: i64 = 100;
/// How many prefixes a repair search predicts at most by default. A prefix keeps the state of
/// every lane of the ensemble (about 0.7 KB with ten members on one axis), so the budget is a
/// tenth of a search's.
pub const DEFAULT_MAX_PREFIXES: i64 = 100_000;
/// The largest prefix budget a repair request may set.
pub const MAX_PREFIXES: i64 = 400_000;
/// The most lane states (prefixes × lanes × watched axes, 64 bytes each) a repair search may
/// keep: about 280 MB. A budget beyond it for a large ensemble is lowered to it.
pub const MAX_LANE_STATES: u64 = 4_400_000;

/// A sequence to repair, how many alternatives, and how far they may move from it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a repair request object")]
pub struct RepairRequest {
    sequence: Vec<Name>,
    /// The task's label at each position; by default each primitive's only label.
    #[serde(default, deserialize_with = "present")]
    labels: Option<Vec<String>>,
    /// `fixed` keeps the labels' order, `any` may permute them.
    #[serde(default)]
    order: LabelOrder,
    #[serde(default, deserialize_with = "present")]
    k: Option<i64>,
    #[serde(default)]
    params: ParamsInput,
    #[serde(default, deserialize_with = "present")]
    max_prefixes: Option<i64>,
}

impl RepairRequest {
    /// The `k` best repairs of `sequence` (3 by default), its labels in any order.
    pub fn of(sequence: Vec<Name>, k: Option<i64>, params: ParamsInput) -> Self {
        RepairRequest {
            sequence,
            labels: None,
            order: LabelOrder::Any,
            k,
            params,
            max_prefixes: None,
        }
    }
}

/// One repair: predicted to stand.
#[derive(Debug, Clone, Serialize)]
pub struct Repair {
    /// The sequence.
    pub sequence: Vec<Name>,
    /// Its probability of falling.
    pub p_fall: f64,
    /// Largest |angle| of its predicted trajectories, over the watched axes.
    pub peak_abs_angle: f64,
    /// The threshold minus the peak.
    pub margin_rad: f64,
    /// Whether its answer should not be trusted as a bit.
    pub unsure: bool,
}

/// The repairs of a sequence.
#[derive(Debug, Serialize)]
pub struct RepairResponse {
    /// Best first: lowest `p_fall`, then lowest peak, then the robot's primitive order.
    pub repairs: Vec<Repair>,
    /// Why there are fewer than `k`, when there are.
    pub reason: Option<String>,
    /// The recordings the task's candidates need that the robot lacks (the search then
    /// does not run).
    pub missing: Vec<RecordingKey>,
    /// The task: its labels, in the sequence's order.
    pub labels: Vec<String>,
    /// Whether `p_fall` was calibrated on the robot's trials.
    pub calibrated: bool,
    /// How many candidates the task has, the sequence itself included (saturating).
    pub candidates: u64,
    /// How many prefixes the search predicted.
    pub explored: u64,
    /// Whether the search finished (the repairs are then exactly the best).
    pub exhausted: bool,
    /// The parameters it predicted with.
    pub params: EffectiveParams,
}

/// The task a sequence expresses: its labels, one per position.
fn task(request: &RepairRequest, labels_of: &[&[String]]) -> Result<Vec<String>> {
    let mut errors = Vec::new();
    let labels: Vec<String> = match &request.labels {
        Some(labels) if labels.len() != labels_of.len() => {
            return Err(Error::invalid(
                "/labels",
                format!(
                    "give one label per primitive of the sequence ({}), not {}",
                    labels_of.len(),
                    labels.len()
                ),
            ));
        }
        Some(labels) => {
            for (i, (label, carried)) in labels.iter().zip(labels_of).enumerate() {
                if !carried.contains(label) {
                    errors.push(FieldError {
                        pointer: format!("/labels/{i}"),
                        detail: format!(
                            "{} does not carry label {label:?} (it carries {carried:?})",
                            request.sequence[i]
                        ),
                    });
                }
            }
            labels.clone()
        }
        None => labels_of
            .iter()
            .enumerate()
            .map(|(i, carried)| match carried {
                [only] => only.clone(),
                _ => {
                    errors.push(FieldError {
                        pointer: format!("/sequence/{i}"),
                        detail: format!(
                            "{} carries {} labels ({carried:?}): say which it expresses in `labels`",
                            request.sequence[i],
                            carried.len()
                        ),
                    });
                    String::new()
                }
            })
            .collect(),
    };
    Error::check(errors)?;
    Ok(labels)
}

fn limits(request: &RepairRequest) -> Result<SearchLimits> {
    let mut limits = checked_limits(
        (request.k.unwrap_or(DEFAULT_K), MAX_K),
        (
            request.max_prefixes.unwrap_or(DEFAULT_MAX_PREFIXES),
            MAX_PREFIXES,
        ),
    )?;
    // One more: the sequence itself may be among the best.
    limits.k += 1;
    Ok(limits)
}

/// Repairs a sequence of the robot's.
#[tracing::instrument(skip(app, request))]
pub async fn repair(app: &App, robot: &str, request: RepairRequest) -> Result<RepairResponse> {
    let params = request.params.resolve()?;
    let limits = limits(&request)?;
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    let sequence = resolve_sequences(std::slice::from_ref(&request.sequence), &primitives)
        .map_err(|e| match e {
            // One sequence, addressed as the body's `sequence`.
            Error::Invalid(errors) => Error::Invalid(
                errors
                    .into_iter()
                    .map(|e| FieldError {
                        pointer: e.pointer.replacen("/sequences/0", "/sequence", 1),
                        detail: e.detail,
                    })
                    .collect(),
            ),
            other => other,
        })?
        .remove(0);
    let carried: Vec<&[String]> = sequence
        .iter()
        .map(|&i| primitives[i].labels.as_slice())
        .collect();
    let labels = task(&request, &carried)?;
    let labels_of: Vec<Vec<String>> = primitives.iter().map(|p| p.labels.clone()).collect();
    check_labels(&labels, &labels_of, "/labels")?;
    let keys = batch::search_keys(&labels, &labels_of, request.order)
        .map_err(|e| Error::invalid("/labels", e.to_string()))?;
    let tried = Tried::load(&mut conn, robot.id, &primitives).await?;

    drop(conn);
    let slot = app.cpu_slot().await?;
    let mut conn = app.db.acquire().await?;
    let mut needed = keys.clone();
    needed.extend(tried.keys(primitives.len()));
    let loaded = library::load(app, &mut conn, &robot, &primitives, needed, params.axis).await?;
    drop(conn);
    let missing: Vec<RecordingKey<usize>> = loaded
        .missing()
        .iter()
        .filter(|key| keys.contains(key))
        .copied()
        .collect();
    let tried = tried.recorded(loaded.missing());
    let name = |key: &RecordingKey<usize>| key.map(|&i| primitives[i].name.clone());
    let answer = |reason: String, missing: Vec<RecordingKey>| RepairResponse {
        repairs: Vec::new(),
        reason: Some(reason),
        missing,
        labels: labels.clone(),
        calibrated: false,
        candidates: 0,
        explored: 0,
        exhausted: true,
        params,
    };
    if !missing.is_empty() {
        return Ok(answer(
            format!(
                "the task's candidates need {} recordings the robot lacks; record them (POST …/simulations, or a prediction with missing: simulate) and ask again",
                missing.len()
            ),
            missing.iter().map(name).collect(),
        ));
    }
    let names: Vec<String> = primitives.iter().map(|p| p.name.to_string()).collect();
    let order = request.order;
    let search_labels = labels.clone();
    let (found, calibration) = slot
        .run(move || {
            let library = loaded.process();
            let ensemble = library.ensemble(true);
            let mut tables = library.tables(params.core, ensemble.lanes.len());
            let name = |i: usize| names[i].clone();
            let calibration = tried.calibration(&ensemble, &params.core, &mut tables, &name);
            // A standing prefix's probability: it crosses nowhere.
            let p_fall = |lanes: &[LaneOutcome]| {
                let features = Features::of(lanes, params.core.fallen_threshold, None);
                risk::p_fall(&features, calibration.as_ref()).0
            };
            let axes = if params.axis == Axis::Both { 2 } else { 1 };
            let states = (ensemble.lanes.len() * axes) as u64;
            let limits = SearchLimits {
                max_prefixes: limits.max_prefixes.min(MAX_LANE_STATES / states),
                ..limits
            };
            let found = ensemble
                .search(
                    &search_labels,
                    &labels_of,
                    order,
                    &mut tables,
                    limits,
                    &p_fall,
                )
                .expect("search_keys accepted the labels");
            library.keep_tables(tables);
            (found, calibration.is_some())
        })
        .await?;
    let (outcome, found) = found;
    let threshold = params.core.fallen_threshold;
    let repairs: Vec<Repair> = found
        .into_iter()
        .filter(|f| f.sequence != sequence)
        .take(limits.k - 1)
        .map(|f| {
            let features = Features::of(&f.lanes, threshold, None);
            let peak = f.lanes[0].peak_abs_angle;
            Repair {
                sequence: f
                    .sequence
                    .iter()
                    .map(|&i| primitives[i].name.clone())
                    .collect(),
                p_fall: f.cost,
                peak_abs_angle: peak,
                margin_rad: threshold - peak,
                unsure: risk::unsure(f.cost, &features),
            }
        })
        .collect();
    let reason = (repairs.len() < limits.k - 1).then(|| {
        if outcome.exhausted {
            format!(
                "only {} other sequences of the task are predicted to stand",
                repairs.len()
            )
        } else {
            "max_prefixes stopped the search first: raise it for more".to_string()
        }
    });
    Ok(RepairResponse {
        repairs,
        reason,
        missing: Vec::new(),
        labels,
        calibrated: calibration,
        candidates: u64::try_from(outcome.candidates).unwrap_or(u64::MAX),
        explored: outcome.explored,
        exhausted: outcome.exhausted,
        params,
    })
}
