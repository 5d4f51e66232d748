//! What the workspace's tests and benchmarks share, in one crate that is only ever a
//! dev-dependency: [`reference`](mod@reference), the paper's Algorithms 2–5 transcribed loop by loop (the
//! oracle of the core's property tests and of the API's prediction tests); `motions`, the
//! keyframes of the simulator's tests and benchmark; `postgres`, scratch databases for the API
//! tests and the scaling benchmark; [`serving`], the real binary's `serve` on a free port. `motions`
//! and `postgres` are features, so that a crate's tests pull in only what they use.

#[cfg(feature = "motions")]
pub mod motions;
#[cfg(feature = "postgres")]
pub mod postgres;
pub mod reference;
pub mod serving;
