//! One module per resource. Each handler extracts, calls one use case, and shapes the answer
//! (status, headers, body); none imports another (`.ci/check-layers.py` checks it).

pub mod docs;
pub mod evaluations;
pub mod experiments;
pub mod figures;
pub mod jobs;
pub mod meta;
pub mod predictions;
pub mod primitives;
pub mod recordings;
pub mod repairs;
pub mod robots;
pub mod searches;
pub mod simulations;
pub mod trials;
pub mod web;
