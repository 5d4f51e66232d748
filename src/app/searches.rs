//! Searching a task's candidates for the safest: the `k` sequences that express the labels
//! (as `generate` defines them) and do not fall, lowest peak |angle| first, without listing
//! the candidates (there may be 10^11 of them).

use super::error::{Error, FieldError, Result};
use super::library;
use super::predictions::{EffectiveParams, ParamsInput};
use super::sequences::{check_labels, missing_recordings, no_candidates};
use super::{App, find_robot, present};
use crate::storage;
use profeasm_core::algorithms::{LabelOrder, SearchLimits};
use profeasm_core::batch;
use profeasm_core::domain::Name;
use serde::{Deserialize, Serialize};

/// How many sequences a search returns by default.
pub const DEFAULT_K: i64 = 10;
/// The most sequences a search may return.
pub const MAX_K: i64 = 1_000;
/// How many prefixes a search predicts at most by default: well under a second of one core,
/// about 170 MB at most (a prefix's state is kept until the search ends).
pub const DEFAULT_MAX_PREFIXES: i64 = 1_000_000;
/// The largest prefix budget a request may set.
pub const MAX_PREFIXES: i64 = 4_000_000;

/// A search: the task, how many answers, the prediction parameters and a work budget.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a search request object")]
pub struct SearchRequest {
    labels: Vec<String>,
    #[serde(default)]
    order: LabelOrder,
    #[serde(default, deserialize_with = "present")]
    k: Option<i64>,
    #[serde(default)]
    params: ParamsInput,
    /// Primitives the candidates must not use.
    #[serde(default)]
    exclude_primitives: Vec<Name>,
    #[serde(default, deserialize_with = "present")]
    max_prefixes: Option<i64>,
}

impl SearchRequest {
    /// The `k` safest sequences (or the default number) of a task, predicted with these
    /// parameters, within the default budget.
    pub fn for_labels(
        labels: Vec<String>,
        order: LabelOrder,
        k: Option<i64>,
        params: ParamsInput,
    ) -> Self {
        SearchRequest {
            labels,
            order,
            k,
            params,
            exclude_primitives: Vec::new(),
            max_prefixes: None,
        }
    }
}

/// One sequence a search found: it does not fall.
#[derive(Debug, Serialize)]
pub struct SearchResult {
    /// The sequence.
    pub sequence: Vec<Name>,
    /// Largest |angle| of its predicted trajectories, over the watched axes.
    pub peak_abs_angle: f64,
    /// Always false: a search answers only sequences predicted to stand.
    pub falls: bool,
}

/// What a search found.
#[derive(Debug, Serialize)]
pub struct SearchResponse {
    /// Best first: lowest peak, then the robot's primitive order position by position.
    pub results: Vec<SearchResult>,
    /// How many candidates the task has (saturating at 2^64 − 1).
    pub candidates: u64,
    /// How many prefixes the search predicted.
    pub explored: u64,
    /// Whether the search finished, so that the results are exact; `false` when
    /// `max_prefixes` stopped it first, the results then being the best it met.
    pub exhausted: bool,
    max_prefixes: u64,
    /// The parameters it predicted with.
    pub params: EffectiveParams,
}

/// `k` and `max_prefixes` as given or by default, each checked against its range.
fn limits(request: &SearchRequest) -> Result<SearchLimits> {
    checked_limits(
        (request.k.unwrap_or(DEFAULT_K), MAX_K),
        (
            request.max_prefixes.unwrap_or(DEFAULT_MAX_PREFIXES),
            MAX_PREFIXES,
        ),
    )
}

/// `k` and `max_prefixes`, each with the largest it may be, checked (both at least 1).
pub(super) fn checked_limits(
    (k, max_k): (i64, i64),
    (max_prefixes, most_prefixes): (i64, i64),
) -> Result<SearchLimits> {
    let mut errors = Vec::new();
    if !(1..=max_k).contains(&k) {
        errors.push(FieldError {
            pointer: "/k".into(),
            detail: format!("{k} is not between 1 and {max_k}"),
        });
    }
    if !(1..=most_prefixes).contains(&max_prefixes) {
        errors.push(FieldError {
            pointer: "/max_prefixes".into(),
            detail: format!("{max_prefixes} is not between 1 and {most_prefixes}"),
        });
    }
    Error::check(errors)?;
    Ok(SearchLimits {
        k: k.try_into().expect("k is checked"),
        max_prefixes: max_prefixes.try_into().expect("max_prefixes is checked"),
    })
}

/// Searches the robot's library for the safest sequences of a task.
#[tracing::instrument(skip(app, request))]
pub async fn search(app: &App, robot: &str, request: SearchRequest) -> Result<SearchResponse> {
    let params = request.params.resolve()?;
    let limits = limits(&request)?;
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;

    let mut errors = Vec::new();
    let mut labels_of: Vec<Vec<String>> = primitives.iter().map(|p| p.labels.clone()).collect();
    for (i, name) in request.exclude_primitives.iter().enumerate() {
        match primitives.iter().position(|p| &p.name == name) {
            // An excluded primitive carries no label, so no candidate can use it.
            Some(index) => labels_of[index].clear(),
            None => errors.push(FieldError {
                pointer: format!("/exclude_primitives/{i}"),
                detail: format!("no primitive named {name}"),
            }),
        }
    }
    Error::check(errors)?;
    check_labels(&request.labels, &labels_of, "/labels")?;
    let keys = batch::search_keys(&request.labels, &labels_of, request.order)
        .map_err(|e| Error::invalid("/labels", e.to_string()))?;
    if keys.is_empty() {
        return Err(no_candidates(""));
    }

    // As for predictions: the slot before the recordings, and no connection while waiting.
    drop(conn);
    let slot = app.cpu_slot().await?;
    let mut conn = app.db.acquire().await?;
    let loaded = library::load(app, &mut conn, &robot, &primitives, keys, params.axis).await?;
    drop(conn);
    if !loaded.missing().is_empty() {
        return Err(missing_recordings(loaded.missing(), &primitives));
    }

    let SearchRequest { labels, order, .. } = request;
    let found = slot
        .run(move || {
            let library = loaded.process();
            let mut tables = library.tables(params.core, 1);
            let found = library
                .processed
                .search(&labels, &labels_of, order, &mut tables[0], limits)
                .expect("search_keys accepted the labels");
            library.keep_tables(tables);
            found
        })
        .await?;
    Ok(SearchResponse {
        results: found
            .results
            .into_iter()
            .map(|found| SearchResult {
                sequence: found
                    .sequence
                    .iter()
                    .map(|&i| primitives[i].name.clone())
                    .collect(),
                peak_abs_angle: found.outcome.peak_abs_angle,
                falls: found.outcome.falls,
            })
            .collect(),
        candidates: u64::try_from(found.candidates).unwrap_or(u64::MAX),
        explored: found.explored,
        exhausted: found.exhausted,
        max_prefixes: limits.max_prefixes,
        params,
    })
}
