//! What every use case over sequences shares: the shape a sequence must have, resolving
//! primitive names against a robot's library, and loading the recordings a batch needs.

use super::error::{Error, FieldError, Result};
use crate::storage::Connection;
use crate::storage::{self, primitives::Primitive};
use profeasm_core::domain::{Axis, Name, RecordingKey};
use profeasm_core::ensemble::Iterations;
use std::collections::{BTreeSet, HashMap};

/// The most sequences one batch may hold.
pub const MAX_SEQUENCES: usize = 100_000;
/// The most primitives one sequence may hold.
pub const MAX_SEQUENCE_LENGTH: usize = 1_000;

/// The shape every sequence must have, wherever it is given: 1 to [`MAX_SEQUENCE_LENGTH`]
/// primitives, none following itself (the paper interpolates only between different ones).
pub fn check_sequence(sequence: &[Name], pointer: &str, errors: &mut Vec<FieldError>) {
    if sequence.is_empty() || sequence.len() > MAX_SEQUENCE_LENGTH {
        errors.push(FieldError {
            pointer: pointer.into(),
            detail: format!("a sequence has 1 to {MAX_SEQUENCE_LENGTH} primitives"),
        });
    }
    for (j, pair) in sequence.windows(2).enumerate() {
        if pair[0] == pair[1] {
            errors.push(FieldError {
                pointer: format!("{pointer}/{}", j + 1),
                detail: format!(
                    "{} follows itself; ProFeaSM interpolates only between different primitives",
                    pair[1]
                ),
            });
        }
    }
}

/// Named sequences as indices into `primitives`, checking each sequence's shape and that
/// every name exists; every problem is reported at once.
pub fn resolve_sequences(
    request_sequences: &[Vec<Name>],
    primitives: &[Primitive],
) -> Result<Vec<Vec<usize>>> {
    let index_of: HashMap<&Name, usize> = primitives
        .iter()
        .enumerate()
        .map(|(i, p)| (&p.name, i))
        .collect();
    let mut errors = Vec::new();
    if request_sequences.is_empty() {
        errors.push(FieldError {
            pointer: "/sequences".into(),
            detail: "give at least one sequence".into(),
        });
    }
    if request_sequences.len() > MAX_SEQUENCES {
        errors.push(FieldError {
            pointer: "/sequences".into(),
            detail: format!("at most {MAX_SEQUENCES} sequences a batch"),
        });
    }
    let mut resolved = Vec::with_capacity(request_sequences.len());
    for (i, sequence) in request_sequences.iter().enumerate() {
        let pointer = format!("/sequences/{i}");
        check_sequence(sequence, &pointer, &mut errors);
        let mut indices = Vec::with_capacity(sequence.len());
        for (j, name) in sequence.iter().enumerate() {
            match index_of.get(name) {
                Some(&index) => indices.push(index),
                None => errors.push(FieldError {
                    pointer: format!("{pointer}/{j}"),
                    detail: format!("no primitive named {name}"),
                }),
            }
        }
        resolved.push(indices);
    }
    Error::check(errors)?;
    Ok(resolved)
}

/// The problem of a batch that lacks recordings, naming every missing key.
pub fn missing_recordings(missing: &[RecordingKey<usize>], primitives: &[Primitive]) -> Error {
    Error::MissingRecordings(
        missing
            .iter()
            .map(|key| key.map(|&i| primitives[i].name.clone()))
            .collect(),
    )
}

/// The labels of a task (to generate or search its candidates) checked against the
/// library: at least one, none twice, each carried by some primitive. `pointer` addresses
/// the list.
pub fn check_labels(labels: &[String], labels_of: &[Vec<String>], pointer: &str) -> Result<()> {
    let mut errors = Vec::new();
    if labels.is_empty() {
        errors.push(FieldError {
            pointer: pointer.into(),
            detail: "give at least one label".into(),
        });
    }
    for (i, label) in labels.iter().enumerate() {
        if labels[..i].contains(label) {
            errors.push(FieldError {
                pointer: format!("{pointer}/{i}"),
                detail: format!("label {label:?} is given twice"),
            });
        } else if !labels_of.iter().any(|labels| labels.contains(label)) {
            errors.push(FieldError {
                pointer: format!("{pointer}/{i}"),
                detail: format!("no primitive is labelled {label:?}"),
            });
        }
    }
    Error::check(errors)
}

/// The problem of a task whose labels no sequence can express (`pointer`: the task).
pub fn no_candidates(pointer: &str) -> Error {
    Error::invalid(
        pointer,
        "no sequence satisfies the labels without two primitives sharing a label side by side",
    )
}

/// Every iteration of each of the `needed` keys (primitives by index into `primitives`), on
/// the axes `axis` watches (the other axis is left empty), and the needed keys that have none.
pub async fn load_keys(
    conn: &mut Connection,
    robot_id: i64,
    primitives: &[Primitive],
    needed: BTreeSet<RecordingKey<usize>>,
    axis: Axis,
) -> Result<(Iterations, Vec<RecordingKey<usize>>)> {
    let index_of_id: HashMap<i64, usize> = primitives
        .iter()
        .enumerate()
        .map(|(i, p)| (p.id, i))
        .collect();
    let needed_ids: Vec<RecordingKey<i64>> = needed
        .iter()
        .map(|key| key.map(|&i| primitives[i].id))
        .collect();
    let mut iterations = Iterations::default();
    for recorded in
        storage::recordings::samples_of(conn, robot_id, &needed_ids, axis.into()).await?
    {
        iterations.push(
            recorded.key.map(|id| index_of_id[id]),
            recorded.angle_x,
            recorded.angle_y,
        );
    }
    let missing = needed
        .into_iter()
        .filter(|key| !iterations.contains(key))
        .collect();
    Ok((iterations, missing))
}
