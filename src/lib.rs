//! ProFeaSM as a service: predicts whether a humanoid robot falls while executing a new
//! sequence of motion primitives, from body angles recorded while executing each primitive
//! and each interpolation between two (Tay, Chen & Veloso, 2014).
//!
//! Pure, synchronous modules: [`profeasm`] (the paper's Algorithms 2–5), [`prediction`]
//! (Algorithm 1 over a robot's keyed recordings), [`sim`] (the NAO in rapier3d),
//! [`evaluation`] and [`plot`] (scoring and figures), [`formats`] (Webots, Choregraphe and
//! robot-log files), [`nao`] (the robot's joint table) and [`domain`] (the vocabulary).
//! Around them the I/O layers: [`storage`] (SQLite), [`worker`] (the simulation job queue),
//! [`http`] (the REST API), [`server`] (process, signals) and [`experiment`] (the paper's
//! experiment from the command line).

pub mod domain;
pub mod evaluation;
pub mod experiment;
pub mod formats;
pub mod http;
pub mod nao;
pub mod plot;
pub mod prediction;
pub mod profeasm;
pub mod server;
pub mod sim;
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
