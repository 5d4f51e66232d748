//! ProFeaSM as a service: predicts whether a humanoid robot falls while executing a new
//! sequence of motion primitives, from body angles recorded while executing each primitive
//! and each interpolation between two (Tay, Chen & Veloso, 2014).
//!
//! The pure work lives in the workspace's member crates: `profeasm_core` (vocabulary,
//! Algorithms 1–5, scoring, figures), `profeasm_sim` (the NAO in rapier3d) and
//! `profeasm_formats` (NAO users' files). This crate is the service around them
//! (ARCHITECTURE.md): [`app`] (one function per use case), [`storage`] (SQLite or PostgreSQL),
//! [`worker`] (the simulation job queue), [`http`] (the REST API), [`metrics`] (what they record
//! for operators) and [`server`] (process, signals, command line).

pub mod app;
pub mod http;
pub mod metrics;
pub mod server;
pub mod storage;
pub mod worker;

/// The message a panic carried, for logs and failed jobs.
pub fn panic_message(panic: &(dyn std::any::Any + Send)) -> &str {
    panic
        .downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| panic.downcast_ref::<&str>().copied())
        .unwrap_or("no message")
}
