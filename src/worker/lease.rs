//! Leases: how long a claim of a job or an experiment stays its holder's without a renewal,
//! and the loop that renews it, which jobs and experiments share.

use std::time::{Duration, Instant};

/// How long a claimed job stays this process's without being renewed, and how often the
/// heartbeat of each running job renews it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Lease {
    /// How long after the last renewal another process may take the job over.
    pub duration: Duration,
    /// How often a running job's lease is renewed; well below `duration`.
    pub heartbeat: Duration,
}

impl Lease {
    /// The lease `--lease-seconds` sets by default.
    pub const DEFAULT_SECONDS: u64 = 30;

    /// A lease of `duration`, renewed every third of it (so two renewals may fail in a row
    /// before it expires).
    ///
    /// # Panics
    /// If `duration` is zero.
    pub fn of(duration: Duration) -> Self {
        assert!(!duration.is_zero(), "a job lease must last some time");
        Lease {
            duration,
            heartbeat: duration / 3,
        }
    }
}

impl Default for Lease {
    /// 30 s, renewed every 10 s.
    fn default() -> Self {
        Lease::of(Duration::from_secs(Self::DEFAULT_SECONDS))
    }
}

/// How a lease held with [`Lease::hold`] was lost.
#[derive(Debug)]
pub enum LeaseLost {
    /// The row is no longer the claim's: it ended (cancelled, deleted) or, its lease having
    /// expired, went back to the queue and perhaps to another claim.
    Superseded,
    /// Renewals failed for a whole lease, so another claim may have taken the row over.
    Unrenewable(sqlx::Error),
}

impl Lease {
    /// Renews a lease every heartbeat with `renew` (which answers whether the claim still
    /// holds its row) until the claim is superseded or renewals have failed for a whole lease.
    /// Jobs and experiments hold their leases with it.
    pub async fn hold<F, Fut>(self, mut renew: F) -> LeaseLost
    where
        F: FnMut() -> Fut,
        Fut: Future<Output = Result<bool, sqlx::Error>>,
    {
        let mut ticks = tokio::time::interval(self.heartbeat);
        ticks.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        ticks.tick().await; // the first tick is at once, and the claim has just set the lease
        let mut renewed = Instant::now();
        loop {
            ticks.tick().await;
            let asked = Instant::now();
            match renew().await {
                Ok(true) => renewed = asked,
                Ok(false) => return LeaseLost::Superseded,
                Err(error) if renewed.elapsed() >= self.duration => {
                    return LeaseLost::Unrenewable(error);
                }
                Err(error) => tracing::warn!(%error, "could not renew the lease; retrying"),
            }
        }
    }
}
