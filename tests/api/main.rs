//! Integration tests: the whole service in-process through its router, every response checked
//! against `openapi.yaml`; plus the real binary over TCP.

mod backends;
mod claims;
mod compose;
mod contract;
mod ensemble;
mod errors;
mod evaluations;
mod experiment;
mod experiments;
mod fleet;
mod helpers;
mod idempotency;
mod imports;
mod leases;
mod library_cache;
mod predictions;
mod primitives;
mod process;
mod recordings;
mod repairs;
mod robots;
mod searches;
mod simulations;
mod stalls;
mod startup;
mod telemetry;
mod transport;
mod web;
