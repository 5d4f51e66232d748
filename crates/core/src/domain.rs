//! The service's vocabulary: validated names, recording keys, keyframes and the enums that
//! the wire format, the database and the simulator share. Pure data, no I/O.

use serde::{Deserialize, Serialize};
use std::fmt;

/// A robot or primitive name: 1–64 characters of `A-Za-z0-9_-`, so it is safe in URL paths,
/// CSV cells and log lines without escaping.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Name(String);

/// The rule a [`Name`] follows, in words, for error messages.
pub const NAME_RULE: &str = "a name is 1-64 characters of A-Z, a-z, 0-9, '_' and '-'";

impl Name {
    /// The name as text.
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl TryFrom<String> for Name {
    type Error = String;

    fn try_from(value: String) -> Result<Self, Self::Error> {
        let valid = (1..=64).contains(&value.len())
            && value
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-');
        if valid {
            Ok(Name(value))
        } else {
            Err(format!("invalid name {value:?}: {NAME_RULE}"))
        }
    }
}

impl From<Name> for String {
    fn from(name: Name) -> Self {
        name.0
    }
}

impl fmt::Display for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// Defines a string-valued enum whose wire and database spelling is given once.
macro_rules! wire_enum {
    ($(#[$meta:meta])* $name:ident { $($variant:ident => $text:literal),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
        pub enum $name {
            $(#[doc = concat!("`", $text, "`")] #[serde(rename = $text)] $variant),+
        }

        impl $name {
            /// Every variant, in declaration order.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// The wire and database spelling.
            pub fn as_str(self) -> &'static str {
                match self {
                    $($name::$variant => $text),+
                }
            }

            /// The variant a spelling names, if any.
            pub fn parse(text: &str) -> Option<Self> {
                match text {
                    $($text => Some($name::$variant),)+
                    _ => None,
                }
            }
        }

        /// Reads a stored spelling (storage decodes columns through this).
        impl TryFrom<String> for $name {
            type Error = String;

            fn try_from(text: String) -> Result<Self, Self::Error> {
                Self::parse(&text).ok_or_else(|| {
                    format!("{text:?} is not a {}", stringify!($name))
                })
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }

        /// Parses a spelling (command-line flags read through this).
        impl std::str::FromStr for $name {
            type Err = String;

            fn from_str(text: &str) -> Result<Self, Self::Err> {
                Self::try_from(text.to_string())
            }
        }
    };
}

wire_enum! {
    /// The robot models the service knows. `other` stores recordings and predicts, but has no
    /// joint table, so keyframes are not checked against limits.
    Model { NaoH25 => "nao-h25", NaoH21 => "nao-h21", Other => "other" }
}

wire_enum! {
    /// How much each simulated run differs from the nominal robot: `paper`, run-to-run
    /// variation of one robot, or `wide`, also the model's own uncertainty (the simulator
    /// holds the magnitudes).
    PerturbationFamily { Paper => "paper", Wide => "wide" }
}

wire_enum! {
    /// The simulator setting: `default`, the fast one, or `high`, the reference it is checked
    /// against.
    Fidelity { Default => "default", High => "high" }
}

wire_enum! {
    /// The three groups of executions ProFeaSM records (paper, Section 3.2).
    RecordingKind { Single => "single", StartSingle => "start_single", Interpolation => "interpolation" }
}

wire_enum! {
    /// Where a recording's or a trial's samples came from.
    Source { Uploaded => "uploaded", Simulated => "simulated" }
}

wire_enum! {
    /// How joints move between two keyframes: at constant speed, or with the smooth
    /// minimum-jerk profile (zero velocity and acceleration at both keyframes).
    InterpolationProfile { Linear => "linear", MinimumJerk => "minimum_jerk" }
}

wire_enum! {
    /// What a simulation job executes: one of the recording kinds, or a whole sequence.
    JobKind { Single => "single", StartSingle => "start_single", Interpolation => "interpolation", Sequence => "sequence" }
}

wire_enum! {
    /// A job's life: queued → running → succeeded | failed; queued or running → cancelled.
    JobStatus { Queued => "queued", Running => "running", Succeeded => "succeeded", Failed => "failed", Cancelled => "cancelled" }
}

impl From<RecordingKind> for JobKind {
    /// The job that records a recording of this kind.
    fn from(kind: RecordingKind) -> Self {
        match kind {
            RecordingKind::Single => JobKind::Single,
            RecordingKind::StartSingle => JobKind::StartSingle,
            RecordingKind::Interpolation => JobKind::Interpolation,
        }
    }
}

impl JobStatus {
    /// Whether the job has ended: succeeded, failed or cancelled.
    pub fn is_final(self) -> bool {
        matches!(
            self,
            JobStatus::Succeeded | JobStatus::Failed | JobStatus::Cancelled
        )
    }
}

impl JobKind {
    /// The recording kind a job of this kind fills; None for whole-sequence trials.
    pub fn recording_kind(self) -> Option<RecordingKind> {
        match self {
            JobKind::Single => Some(RecordingKind::Single),
            JobKind::StartSingle => Some(RecordingKind::StartSingle),
            JobKind::Interpolation => Some(RecordingKind::Interpolation),
            JobKind::Sequence => None,
        }
    }
}

/// A body angle, or both, as predictions and simulated falls watch them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    /// AngleX, roll.
    X,
    /// AngleY, pitch: the paper's choice, as its NAO fell only forwards or backwards.
    #[default]
    Y,
    /// Either axis.
    Both,
}

impl Axis {
    /// Whether angle X, then angle Y, is watched.
    #[must_use]
    pub fn watches(self) -> [bool; 2] {
        [
            matches!(self, Axis::X | Axis::Both),
            matches!(self, Axis::Y | Axis::Both),
        ]
    }
}

/// What one recording is a recording of: the primitive for `single`/`start_single`, the
/// ordered pair for `interpolation`. `P` names a primitive: its [`Name`] on the wire, its row
/// id in storage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RecordingKey<P = Name> {
    /// `single_P`: the primitive executed from the robot's initial pose.
    Single {
        /// The primitive executed.
        primitive: P,
    },
    /// `startSingle_P`: the primitive executed from its own first keyframe.
    StartSingle {
        /// The primitive executed.
        primitive: P,
    },
    /// `interpolation_{from,to}`: the move from the last keyframe of `from` to the first of `to`.
    Interpolation {
        /// The primitive whose last keyframe the move starts from.
        from: P,
        /// The primitive whose first keyframe the move goes to.
        to: P,
    },
}

impl<P> RecordingKey<P> {
    /// The kind of recording this key names.
    pub fn kind(&self) -> RecordingKind {
        match self {
            RecordingKey::Single { .. } => RecordingKind::Single,
            RecordingKey::StartSingle { .. } => RecordingKind::StartSingle,
            RecordingKey::Interpolation { .. } => RecordingKind::Interpolation,
        }
    }

    /// The key of a recording of this kind of these primitives (`[P]` or `[from, to]`, as jobs
    /// list them); None when their number does not fit the kind.
    pub fn of(kind: RecordingKind, primitives: &[P]) -> Option<Self>
    where
        P: Clone,
    {
        Some(match (kind, primitives) {
            (RecordingKind::Single, [primitive]) => RecordingKey::Single {
                primitive: primitive.clone(),
            },
            (RecordingKind::StartSingle, [primitive]) => RecordingKey::StartSingle {
                primitive: primitive.clone(),
            },
            (RecordingKind::Interpolation, [from, to]) => RecordingKey::Interpolation {
                from: from.clone(),
                to: to.clone(),
            },
            _ => return None,
        })
    }

    /// Its primitives as jobs list them: `[P]`, or `[from, to]` (the inverse of [`Self::of`]).
    pub fn primitives(&self) -> Vec<&P> {
        match self {
            RecordingKey::Single { primitive } | RecordingKey::StartSingle { primitive } => {
                vec![primitive]
            }
            RecordingKey::Interpolation { from, to } => vec![from, to],
        }
    }

    /// The same key with its primitives renamed, e.g. from row ids to names.
    pub fn map<Q>(&self, mut f: impl FnMut(&P) -> Q) -> RecordingKey<Q> {
        match self {
            RecordingKey::Single { primitive } => RecordingKey::Single {
                primitive: f(primitive),
            },
            RecordingKey::StartSingle { primitive } => RecordingKey::StartSingle {
                primitive: f(primitive),
            },
            RecordingKey::Interpolation { from, to } => RecordingKey::Interpolation {
                from: f(from),
                to: f(to),
            },
        }
    }
}

/// One static pose of a motion primitive and the time to move into it from the previous one
/// (paper, Definition 1). Joints not named keep their previous value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a keyframe object with duration_s and joints"
)]
pub struct Keyframe {
    /// The time to move into this pose from the previous one (s); the simulator stretches it
    /// when a joint would exceed its allowed speed.
    pub duration_s: f64,
    /// Target of each named joint (rad; hands: open fraction), by NAOqi joint name.
    pub joints: std::collections::BTreeMap<String, f64>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_the_rule() {
        for good in ["a", "Sad2", "sim-nao", "A_b-9", &"x".repeat(64)] {
            assert!(Name::try_from(good.to_string()).is_ok(), "{good}");
        }
        for bad in ["", "with space", "ü", "a/b", &"x".repeat(65)] {
            assert!(Name::try_from(bad.to_string()).is_err(), "{bad}");
        }
    }

    #[test]
    fn wire_enums_round_trip() {
        for model in Model::ALL {
            assert_eq!(Model::parse(model.as_str()), Some(*model));
            let json = serde_json::to_string(model).unwrap();
            assert_eq!(json, format!("\"{}\"", model.as_str()));
        }
        assert_eq!(
            RecordingKind::parse("start_single"),
            Some(RecordingKind::StartSingle)
        );
        assert_eq!(RecordingKind::parse("double"), None);
    }
}
