//! Stage 4: the stored trials run again at the high-fidelity reference, compared with the
//! outcomes at the experiment's setting.

use super::campaign::{on_every_core, stored_trials};
use super::{KeyframedPrimitives, Progress, Stage};
use crate::app::App;
use crate::app::error::{Error, Result};
use profeasm_core::domain::Name;
use profeasm_core::scoring::{majority_fell, runs_to_decide_majority};
use profeasm_sim::{Execution, Settings};
use serde::Serialize;
use std::sync::Arc;
use std::time::Instant;

/// The fast setting's trials against the same runs (seeds, perturbation) at the reference.
#[derive(Debug, Serialize)]
pub struct FidelityAgreement {
    /// The reference: steps per second.
    pub reference_step_hz: f64,
    /// The reference: solver iterations per step.
    pub reference_solver_iterations: usize,
    /// Runs made again at the reference (each sequence's first ones, until its majority
    /// there was decided).
    pub runs: usize,
    /// Of those, the runs whose outcome (fell or not) is the reference's.
    pub same_outcome_runs: usize,
    /// Their share.
    pub same_outcome_fraction: f64,
    /// Sequences compared.
    pub sequences: usize,
    /// Sequences whose majority outcome is the reference's.
    pub same_majority_sequences: usize,
    /// Each sequence's falls at both settings, in the order the labels generate them.
    pub per_sequence: Vec<SequenceAgreement>,
    /// Wall seconds the reference runs took on every core.
    pub reference_seconds: f64,
}

/// One sequence at both settings.
#[derive(Debug, Serialize)]
pub struct SequenceAgreement {
    /// The sequence.
    pub sequence: Vec<Name>,
    /// Runs that fell at the experiment's setting.
    pub runs_fell: usize,
    /// Runs made at the experiment's setting.
    pub runs: usize,
    /// The first of the same runs (same seeds) made again at the reference: as many as it
    /// took to decide the reference's majority over all `runs`.
    pub reference_runs: usize,
    /// Those that fell.
    pub reference_runs_fell: usize,
    /// Whether the majority outcomes agree.
    pub same_majority: bool,
}

/// Stage 4: the stored trials run again, same seed and perturbation, at the reference
/// setting, each sequence's first ones until the reference's majority over all of them is
/// decided; the outcomes compared run by run and by majority.
pub(super) async fn check_fidelity(
    app: &App,
    library: &KeyframedPrimitives,
    sequences: &[Vec<usize>],
    trials: &[i64],
    reference: Settings,
    progress: &impl Progress,
) -> Result<FidelityAgreement> {
    let stored = stored_trials(app, library, trials).await?;
    let total: u64 = stored.iter().map(|runs| runs.len() as u64).sum();
    let started = Instant::now();
    let (step_hz, solver_iterations) = (reference.step_hz, reference.solver_iterations);
    // The reference's outcome of each sequence's first runs: rounds add to each undecided
    // sequence the fewest runs that could decide its majority, so most sequences need about
    // half of their runs (the reference is 30–40 times slower than the default).
    let mut reference_fell: Vec<Vec<bool>> = vec![Vec::new(); sequences.len()];
    let keyframes = Arc::new(library.keyframes.clone());
    let sequences_of = Arc::new(sequences.to_vec());
    let mut done = 0;
    loop {
        progress.update(Stage::Fidelity, done, total).await?;
        let mut batch: Vec<(usize, u64)> = Vec::new();
        for (s, runs) in stored.iter().enumerate() {
            let n = runs.len();
            let done = &reference_fell[s];
            let fell = done.iter().filter(|f| **f).count();
            let more = runs_to_decide_majority(n, fell, done.len() - fell);
            batch.extend(
                runs[done.len()..done.len() + more]
                    .iter()
                    .map(|(seed, _)| (s, *seed)),
            );
        }
        if batch.is_empty() {
            break;
        }
        tracing::info!(runs = batch.len(), "reference round");
        let (keyframes, sequences_of, jobs) =
            (keyframes.clone(), sequences_of.clone(), batch.clone());
        let reference = reference.clone();
        let setup = library.setup.clone();
        let fell = app
            .run_cpu(move || {
                on_every_core(jobs.len(), |i| {
                    let (s, seed) = jobs[i];
                    let execution = Execution::Sequence {
                        primitives: sequences_of[s]
                            .iter()
                            .map(|&p| keyframes[p].as_slice())
                            .collect(),
                        hold_s: crate::worker::SEQUENCE_HOLD_S,
                    };
                    profeasm_sim::simulate(&setup, &execution, seed, &reference, &|| false)
                        .map(|t| t.fell)
                })
            })
            .await?
            .into_iter()
            .collect::<std::result::Result<Vec<bool>, _>>()
            .map_err(Error::internal)?;
        done += batch.len() as u64;
        for ((s, _), f) in batch.into_iter().zip(fell) {
            reference_fell[s].push(f);
        }
    }
    let reference_seconds = started.elapsed().as_secs_f64();
    let per_sequence: Vec<SequenceAgreement> = sequences
        .iter()
        .zip(stored.iter().zip(&reference_fell))
        .map(|(sequence, (runs, reference))| {
            let n = runs.len();
            let fell = runs.iter().filter(|(_, f)| *f).count();
            let reference_runs_fell = reference.iter().filter(|f| **f).count();
            SequenceAgreement {
                sequence: library.sequence_names(sequence),
                runs_fell: fell,
                runs: n,
                reference_runs: reference.len(),
                reference_runs_fell,
                same_majority: majority_fell(n, fell) == majority_fell(n, reference_runs_fell),
            }
        })
        .collect();
    let compared: Vec<(bool, bool)> = stored
        .iter()
        .zip(&reference_fell)
        .flat_map(|(runs, reference)| runs.iter().zip(reference).map(|((_, f), r)| (*f, *r)))
        .collect();
    let same_outcome_runs = compared.iter().filter(|(f, r)| f == r).count();
    let agreement = FidelityAgreement {
        reference_step_hz: step_hz,
        reference_solver_iterations: solver_iterations,
        runs: compared.len(),
        same_outcome_runs,
        same_outcome_fraction: same_outcome_runs as f64 / compared.len().max(1) as f64,
        sequences: per_sequence.len(),
        same_majority_sequences: per_sequence.iter().filter(|s| s.same_majority).count(),
        per_sequence,
        reference_seconds,
    };
    tracing::info!(
        same_outcome_runs = agreement.same_outcome_runs,
        runs = agreement.runs,
        same_majority = agreement.same_majority_sequences,
        "fidelity checked"
    );
    Ok(agreement)
}
