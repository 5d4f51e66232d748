//! ProFeaSM's pure core (Tay, Chen & Veloso 2014): everything the service computes that
//! needs no I/O, so it is tested directly and reused by the simulator, the file formats and
//! the service alike.
//!
//! - [`domain`]: the vocabulary (names, recording keys, keyframes, the stored enums).
//! - [`nao`]: the NAO's joint table.
//! - [`algorithms`]: the paper's Algorithms 2–5 and sequence generation.
//! - [`batch`]: Algorithm 1 over a robot's keyed recordings, for a batch of sequences.
//! - [`ensemble`]: ProFeaSM over every recorded iteration, not only Process's choice.
//! - [`risk`]: the probability of falling from the ensemble, calibrated on trials.
//! - [`falls`]: where a recorded trace itself passes the fall threshold.
//! - [`scoring`]: precision and recall of predictions against trials (Fig. 3), the
//!   recommendation, the held-out calibration.
//! - [`fidelity`]: which trials to run again at the reference setting, and how the outcomes
//!   of both settings agree.
//! - [`figures`]: the paper's Fig. 2 and Fig. 3 as SVG.
#![warn(missing_docs)]

pub mod algorithms;
pub mod batch;
pub mod domain;
pub mod ensemble;
pub mod falls;
pub mod fidelity;
pub mod figures;
pub mod nao;
pub mod risk;
pub mod scoring;
