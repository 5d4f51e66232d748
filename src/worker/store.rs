//! Storing a job's iterations under its claim, and trying a store again while it fails with an
//! error that may pass.

use super::{Stop, Workers};
use crate::storage::jobs::{Job, StorageWait};
use crate::storage::leases::Claim;
use crate::storage::recordings::NewRecording;
use crate::storage::robots::Robot;
use crate::storage::{self, trials};
use profeasm_core::domain::{Name, RecordingKey, Source};
use profeasm_sim::Trace;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant, SystemTime};

/// How long a job keeps trying to store an iteration that fails with an error that may pass,
/// from the first failure in a row, by default (`--storage-retry-seconds`).
pub const DEFAULT_STORAGE_RETRY: Duration = Duration::from_secs(60 * 60);

/// How long a job waits after its `in_row`-th failed store in a row: 1, 2, 4, 8 … s, at most
/// a minute.
fn retry_delay(in_row: u32) -> Duration {
    Duration::from_secs(1u64 << in_row.saturating_sub(1).min(6)).min(Duration::from_secs(60))
}

impl Workers {
    /// Stores one iteration with [`Workers::store`], trying again after a backoff while it
    /// fails with an error that may pass, the claim holds and the ceiling has not passed;
    /// `attempts` counts the job's failed stores.
    pub(super) async fn store_retrying(
        &self,
        iteration: &Iteration<'_>,
        flag: &AtomicBool,
        attempts: &mut i64,
    ) -> Result<(), Stop> {
        let mut failing_since: Option<(Instant, SystemTime)> = None;
        let mut in_row = 0;
        loop {
            let error = match self.store(iteration, *attempts).await {
                Err(Stop::Database(error)) => error,
                stored => return stored,
            };
            if !storage::is_transient(&error) {
                return Err(Stop::Failed(format!(
                    "storing an iteration failed: {error}"
                )));
            }
            let (first, first_at) =
                *failing_since.get_or_insert_with(|| (Instant::now(), SystemTime::now()));
            if first.elapsed() >= self.inner.storage_retry {
                return Err(Stop::Failed(format!(
                    "storing an iteration kept failing for {} s (the storage-retry ceiling): {error}",
                    first.elapsed().as_secs()
                )));
            }
            *attempts += 1;
            in_row += 1;
            let delay = retry_delay(in_row);
            self.inner.metrics.count_storage_retry();
            let wait = StorageWait {
                since: rfc3339(first_at),
                last_error: error.to_string(),
                next_attempt_at: rfc3339(SystemTime::now() + delay),
            };
            tracing::warn!(%error, attempts = *attempts, retry_in_s = delay.as_secs(), "could not store the iteration; trying again");
            let (id, claim) = (iteration.job.id, iteration.claim);
            self.inner
                .waiting
                .lock()
                .expect("not poisoned")
                .insert(id, (claim.token, *attempts, wait.clone()));
            // The row says so too, when the database takes it (it may not: it is failing).
            let shown = async {
                let mut conn = self.inner.db.acquire().await?;
                storage::jobs::wait_for_storage(&mut conn, id, claim, &wait, *attempts).await
            }
            .await;
            if let Ok(false) = shown {
                tracing::info!(
                    "the job no longer runs under this claim; its iteration is not stored"
                );
                return Err(Stop::Interrupted);
            }
            // The lease's heartbeat, a cancel or the shutdown raise the flag.
            let until = Instant::now() + delay;
            while Instant::now() < until {
                if flag.load(Ordering::Relaxed) {
                    return Err(Stop::Interrupted);
                }
                tokio::time::sleep(FLAG_POLL.min(until - Instant::now())).await;
            }
        }
    }

    /// Forgets the storage wait of the job under `claim`, if this process shows one.
    pub(super) fn stop_waiting(&self, id: i64, claim: &Claim) {
        let mut waiting = self.inner.waiting.lock().expect("not poisoned");
        if waiting
            .get(&id)
            .is_some_and(|(token, ..)| *token == claim.token)
        {
            waiting.remove(&id);
        }
    }

    /// Stores one iteration and counts it (with `attempts` failed stores in all), in one
    /// transaction; nothing is stored if the job no longer runs under the claim.
    async fn store(&self, iteration: &Iteration<'_>, attempts: i64) -> Result<(), Stop> {
        let Iteration {
            job,
            claim,
            robot,
            ids,
            seed,
            trace,
        } = *iteration;
        let mut tx = storage::begin_store(&self.inner.db).await?;
        let seed = Some(seed as i64);
        match job.kind.recording_kind() {
            Some(kind) => {
                let key = RecordingKey::of(kind, ids)
                    .expect("a job names as many primitives as its kind needs");
                let recording = NewRecording {
                    key,
                    sample_rate_hz: robot.sample_rate_hz,
                    angle_x: &trace.angle_x,
                    angle_y: &trace.angle_y,
                    source: Source::Simulated,
                    seed,
                };
                storage::recordings::insert(&mut tx, robot.id, &recording).await?;
            }
            None => {
                let sequence: &[Name] = &job.primitives;
                let trial = trials::NewTrial {
                    sequence,
                    fell: trace.fell,
                    fall_time_s: trace.fall_time_s,
                    source: Source::Simulated,
                    seed,
                    job_id: Some(job.id),
                    angles: Some(trials::NewAngles {
                        sample_rate_hz: trace.sample_rate_hz,
                        angle_x: &trace.angle_x,
                        angle_y: &trace.angle_y,
                    }),
                };
                trials::insert(&mut tx, robot.id, &trial).await?;
            }
        }
        if !storage::jobs::count_iteration(&mut tx, job.id, claim, attempts).await? {
            tracing::info!(
                claim = claim.token,
                "the job no longer runs under this claim (cancelled, or its lease passed to another); its iteration is not stored"
            );
            return Err(Stop::Interrupted); // dropping the transaction rolls the insert back
        }
        tx.commit().await?;
        self.stop_waiting(job.id, claim);
        Ok(())
    }
}

/// One simulated iteration of a job, to store under the job's claim.
#[derive(Clone, Copy)]
pub(super) struct Iteration<'a> {
    pub(super) job: &'a Job,
    pub(super) claim: &'a Claim,
    pub(super) robot: &'a Robot,
    pub(super) ids: &'a [i64],
    pub(super) seed: u64,
    pub(super) trace: &'a Trace,
}

/// How often a store waiting to be tried again looks at its job's flag.
const FLAG_POLL: Duration = Duration::from_millis(100);

/// A time as the schema's timestamps spell it: RFC 3339, UTC, milliseconds.
fn rfc3339(time: SystemTime) -> String {
    let since_epoch = time
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_default();
    let (days, secs) = (
        since_epoch.as_secs() / 86_400,
        since_epoch.as_secs() % 86_400,
    );
    // Days to a civil date (H. Hinnant's algorithm, for days since 1970-01-01 ≥ 0).
    let z = days as i64 + 719_468;
    let era = z / 146_097;
    let day_of_era = z - era * 146_097;
    let year_of_era =
        (day_of_era - day_of_era / 1460 + day_of_era / 36_524 - day_of_era / 146_096) / 365;
    let day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    let shifted_month = (5 * day_of_year + 2) / 153;
    let day = day_of_year - (153 * shifted_month + 2) / 5 + 1;
    let month = if shifted_month < 10 {
        shifted_month + 3
    } else {
        shifted_month - 9
    };
    let year = year_of_era + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}.{:03}Z",
        secs / 3600,
        secs / 60 % 60,
        secs % 60,
        since_epoch.subsec_millis()
    )
}
