//! The web page: the robots, and per robot its coverage matrix, jobs (live), trials, the
//! paper's Fig. 2 and Fig. 3, and forms to predict a sequence or search for the safest ones.
//! Rendered here as HTML; the one script (`web/page.js`) follows the robot's job stream and
//! swaps in the parts of the page a change touches, fetched again from this server.
//!
//! `robots` renders the list of robots and a robot's page, section by section;
//! `sequences` the predict and search forms and their answers (a prediction with its risk,
//! its Fig. 2 and, when it falls, its repairs; the safest sequences found); `session` the login form and the session cookie.
//! The links every page shares are here.

mod robots;
mod sequences;
mod session;

pub use robots::{RobotQuery, robot, robots};
pub use sequences::{SearchFields, SequenceFields, search, sequence};
pub use session::{LoginFields, LoginQuery, login, login_form, logout};

use profeasm_core::domain::Name;

/// The robot's page.
fn robot_page(robot: &str) -> String {
    format!("/robots/{robot}")
}

fn percent(fraction: f64) -> String {
    format!("{:.0} %", fraction * 100.0)
}

fn arrows(sequence: &[Name]) -> String {
    sequence
        .iter()
        .map(Name::as_str)
        .collect::<Vec<_>>()
        .join(" → ")
}

/// The page of one sequence's prediction and Fig. 2.
fn sequence_page(robot: &str, sequence: &[Name], inertial_multiplier: Option<f64>) -> String {
    format!(
        "/robots/{robot}/sequence?{}",
        sequence_query(sequence, inertial_multiplier)
    )
}

/// `sequence=a,b,c` and the multiplier, as the sequence page and Fig. 2 take them.
fn sequence_query(sequence: &[Name], inertial_multiplier: Option<f64>) -> String {
    let names: Vec<&str> = sequence.iter().map(Name::as_str).collect();
    let mut query = url::form_urlencoded::Serializer::new(String::new());
    query.append_pair("sequence", &names.join(","));
    if let Some(m) = inertial_multiplier {
        query.append_pair("inertial_multiplier", &m.to_string());
    }
    query.finish()
}
