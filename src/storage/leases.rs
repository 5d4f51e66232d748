//! What jobs and experiments share as leased rows: the [`Claim`] a process holds on one, and
//! a lease's length as the SQL adds it to the database's clock.
//!
//! A leased row records its `owner` (the claiming process's instance id), `lease_token`
//! (which each claim of the row increments) and `lease_expires_at` (unix milliseconds, the
//! database's clock). Every write a holder makes names both owner and token, so a claim that
//! was superseded, even by a sibling runner of the same process after a pause longer than the
//! lease, matches no row and writes nothing.

use std::time::Duration;

/// One claim of a leased row: who claimed it and which claim of the row it was.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Claim {
    /// The instance id of the claiming process.
    pub owner: String,
    /// The row's `lease_token` as this claim set it.
    pub token: i64,
}

/// A lease's length in the milliseconds the SQL adds to `NOW_MS`.
pub(crate) fn millis(lease: Duration) -> i64 {
    i64::try_from(lease.as_millis()).unwrap_or(i64::MAX)
}
