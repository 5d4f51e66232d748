//! Stage 4: the stored trials run again at the high-fidelity reference, compared with the
//! outcomes at the experiment's setting.

use super::campaign::{on_cpu_slots, stored_trials};
use super::{KeyframedPrimitives, Progress, Stage};
use crate::app::App;
use crate::app::error::{Error, Result};
use profeasm_core::domain::Name;
use profeasm_core::fidelity::{SequenceCounts, agreement, reference_round};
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
    /// Its runs at both settings.
    #[serde(flatten)]
    pub counts: SequenceCounts,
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
    let runs: Vec<usize> = stored.iter().map(Vec::len).collect();
    let total = runs.iter().sum::<usize>() as u64;
    let started = Instant::now();
    let (step_hz, solver_iterations) = (reference.step_hz, reference.solver_iterations);
    // The reference's outcome of each sequence's first runs, a round at a time (the reference
    // is 30–40 times slower than the default).
    let mut reference_fell: Vec<Vec<bool>> = vec![Vec::new(); sequences.len()];
    let keyframes = Arc::new(library.keyframes.clone());
    let sequences_of = Arc::new(sequences.to_vec());
    let mut done = 0;
    loop {
        progress.update(Stage::Fidelity, done, total).await?;
        let round = reference_round(&runs, &reference_fell);
        if round.is_empty() {
            break;
        }
        tracing::info!(runs = round.len(), "reference round");
        let seeds: Vec<(usize, u64)> = round.iter().map(|&(s, t)| (s, stored[s][t].0)).collect();
        let (keyframes, sequences_of) = (keyframes.clone(), sequences_of.clone());
        let (reference, setup) = (reference.clone(), library.setup.clone());
        let fell = on_cpu_slots(app, seeds.len(), move |i| {
            let (s, seed) = seeds[i];
            let execution = Execution::Sequence {
                primitives: sequences_of[s]
                    .iter()
                    .map(|&p| keyframes[p].as_slice())
                    .collect(),
                hold_s: crate::worker::SEQUENCE_HOLD_S,
            };
            profeasm_sim::simulate(&setup, &execution, seed, &reference, &|| false).map(|t| t.fell)
        })
        .await?
        .into_iter()
        .collect::<std::result::Result<Vec<bool>, _>>()
        .map_err(Error::internal)?;
        done += round.len() as u64;
        for ((s, _), f) in round.into_iter().zip(fell) {
            reference_fell[s].push(f);
        }
    }
    let reference_seconds = started.elapsed().as_secs_f64();
    let fell: Vec<Vec<bool>> = stored
        .iter()
        .map(|runs| runs.iter().map(|(_, fell)| *fell).collect())
        .collect();
    let counted = agreement(&fell, &reference_fell);
    let agreement = FidelityAgreement {
        reference_step_hz: step_hz,
        reference_solver_iterations: solver_iterations,
        runs: counted.runs,
        same_outcome_runs: counted.same_outcome_runs,
        same_outcome_fraction: counted.same_outcome_fraction(),
        sequences: counted.per_sequence.len(),
        same_majority_sequences: counted.same_majority_sequences(),
        per_sequence: sequences
            .iter()
            .zip(counted.per_sequence)
            .map(|(sequence, counts)| SequenceAgreement {
                sequence: library.sequence_names(sequence),
                counts,
            })
            .collect(),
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
