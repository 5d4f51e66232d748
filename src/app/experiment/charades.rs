//! The command line's experiment: the paper's two conditions, each on a robot registered
//! with a shipped library, the protocol run on it, its figures drawn, and `report.json`.

use super::figures::{FigureFile, draw};
use super::{Findings, JobRunner, Logged, Protocol, run_on_robot};
use crate::app::App;
use crate::app::error::{Error, Result};
use crate::app::primitives::{self, NewPrimitive};
use crate::app::robots::{self, RegisterRobot};
use profeasm_core::domain::{Keyframe, Model, Name};
use profeasm_core::nao;
use profeasm_core::scoring::Scores;
use profeasm_sim::{Fidelity, PerturbationFamily, RobotSetup, Settings};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::Instant;

/// The library shipped with the project, in the shape `POST …/primitives` takes: the
/// simulation condition's.
pub const CHARADES_LIBRARY: &str = include_str!("../../../examples/charades/library.json");

/// The real-robot-analogue condition's library (examples/charades/README.md): at 40 % speed
/// the shipped library's falls, which come from its motions' momentum, all vanish, so this
/// one's falls come from a transition whose middle the robot cannot hold at any speed.
pub const SLOW_LIBRARY: &str = include_str!("../../../examples/charades/slow-library.json");

const LABELS: [&str; 3] = ["angry", "sad", "surprised"];

/// Seeded runs per sequence for the truth, and per primitive for the stability check, by
/// default.
pub const DEFAULT_RUNS: usize = 10;

/// The most sequences the labels may generate (the charades library gives 48).
pub const MAX_CHARADES_SEQUENCES: usize = 1000;

/// How the experiment runs (`profeasm experiment charades` flags).
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// m, the iterations of every recording in the simulation condition.
    pub iterations: u64,
    /// Seeded trials per sequence (and runs per primitive alone).
    pub runs: usize,
    /// The setting the jobs run at.
    pub fidelity: Fidelity,
    /// The perturbation of every run.
    pub perturbation: PerturbationFamily,
    /// Re-run the trials at the reference to check the setting's outcomes (nothing to check
    /// when the jobs run at the reference).
    pub fidelity_check: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            iterations: 10,
            runs: DEFAULT_RUNS,
            fidelity: Fidelity::Default,
            perturbation: PerturbationFamily::Wide,
            fidelity_check: true,
        }
    }
}

impl Options {
    /// The simulator settings the experiment's workers must run with.
    pub fn settings(&self) -> Settings {
        Settings::of(self.fidelity, self.perturbation)
    }
}

/// One primitive of the shipped library.
#[derive(Debug, Clone, Deserialize)]
pub struct LibraryPrimitive {
    /// Its name.
    pub name: Name,
    /// The emotion it expresses.
    pub labels: Vec<String>,
    /// Its motion, for the NAO H25.
    pub keyframes: Vec<Keyframe>,
}

/// One run of the experiment: the paper's simulation, or its real-robot run.
#[derive(Debug, Clone, Copy)]
pub struct Condition {
    /// Names the condition's robot and figures.
    pub name: &'static str,
    /// The robot model.
    pub model: Model,
    /// Share of each joint's maximum velocity.
    pub velocity_fraction: f64,
    /// m, the iterations of every recording.
    pub iterations: u64,
}

/// The two conditions of the paper: Webots' H25 at 70 % speed with m = 10 (here m as asked),
/// and the real H21 at 40 % with m = 1; [`charades`] runs the first with
/// [`CHARADES_LIBRARY`], the second with [`SLOW_LIBRARY`].
pub fn conditions(iterations: u64) -> [Condition; 2] {
    [
        Condition {
            name: "simulation-h25",
            model: Model::NaoH25,
            velocity_fraction: 0.7,
            iterations,
        },
        Condition {
            name: "real-robot-analogue-h21",
            model: Model::NaoH21,
            velocity_fraction: 0.4,
            iterations: 1,
        },
    ]
}

/// The whole experiment's report, written as `report.json`.
#[derive(Debug, Serialize)]
pub struct ExperimentReport {
    /// `charades`.
    pub experiment: &'static str,
    /// The simulator's setting and perturbation.
    pub settings: SimulatorSettings,
    /// One report per condition.
    pub conditions: Vec<ConditionReport>,
    /// Wall time of the whole run.
    pub seconds: f64,
}

/// How the summary shows one finding of a condition.
type Cell = fn(&Findings) -> String;

impl ExperimentReport {
    /// The findings side by side, one row each and one column per condition, as the command
    /// line prints them at the end.
    pub fn summary(&self) -> String {
        let rows: [(&str, Cell); 13] = [
            ("sequences that fell", |f| {
                format!(
                    "{} of {}",
                    f.falling_sequences,
                    f.evaluation.sequences.len()
                )
            }),
            ("knife-edge sequences", |f| {
                f.evaluation.knife_edge_sequences.len().to_string()
            }),
            ("primitives alone all stood", |f| {
                if f.singles_stable { "yes" } else { "no" }.into()
            }),
            ("recommended inertialMultiplier, 10–300", |f| {
                multiplier(f.evaluation.recommended_inertial_multiplier)
            }),
            ("recommended within the paper's 10–100", |f| {
                multiplier(f.paper_sweep_recommended_inertial_multiplier)
            }),
            ("precision / recall at the recommended", |f| {
                f.evaluation
                    .points
                    .iter()
                    .find(|p| {
                        Some(p.inertial_multiplier) == f.evaluation.recommended_inertial_multiplier
                    })
                    .map_or("–".into(), |p| scores(&p.scores))
            }),
            ("held-out precision / recall", |f| {
                f.evaluation
                    .holdout
                    .as_ref()
                    .map_or("–".into(), |h| scores(&h.scores))
            }),
            ("stitch-only precision / recall", |f| {
                scores(&f.evaluation.stitch_only)
            }),
            ("held-out p_fall: Brier score", |f| {
                f.risk.brier.map_or("–".into(), |b| format!("{b:.4}"))
            }),
            ("held-out p_fall > 0.5: precision / recall", |f| {
                scores(&f.risk.scores)
            }),
            ("unsure: knife-edge / firm sequences", |f| {
                format!(
                    "{} of {} / {} of {}",
                    f.risk.knife_edge.count,
                    f.risk.knife_edge.of,
                    f.risk.firm.count,
                    f.risk.firm.of
                )
            }),
            ("falling sequences' repairs standing 90 %", |f| {
                format!(
                    "{} of {}",
                    f.risk.repairs_standing.count, f.risk.repairs_standing.of
                )
            }),
            ("same majority at the reference", |f| {
                f.fidelity.as_ref().map_or("not checked".into(), |a| {
                    format!("{} of {} sequences", a.same_majority_sequences, a.sequences)
                })
            }),
        ];
        let mut table: Vec<Vec<String>> = vec![
            std::iter::once("finding".to_string())
                .chain(self.conditions.iter().map(|c| c.name.to_string()))
                .collect(),
        ];
        for (label, cell) in rows {
            table.push(
                std::iter::once(label.to_string())
                    .chain(self.conditions.iter().map(|c| cell(&c.findings)))
                    .collect(),
            );
        }
        table.push(
            std::iter::once("seconds".to_string())
                .chain(self.conditions.iter().map(|c| format!("{:.0}", c.seconds)))
                .collect(),
        );
        let widths: Vec<usize> = (0..table[0].len())
            .map(|c| {
                table
                    .iter()
                    .map(|row| row[c].chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        table
            .iter()
            .map(|row| {
                let cells: Vec<String> = row
                    .iter()
                    .zip(&widths)
                    .map(|(cell, &width)| format!("{cell:<width$}"))
                    .collect();
                cells.join("  ").trim_end().to_string() + "\n"
            })
            .collect()
    }
}

/// Precision / recall as the summary prints them: two decimals, `–` when undefined.
fn scores(scores: &Scores) -> String {
    let ratio = |value: Option<f64>| value.map_or("–".into(), |v| format!("{v:.2}"));
    format!("{} / {}", ratio(scores.precision), ratio(scores.recall))
}

/// A recommended multiplier as the summary prints it.
fn multiplier(recommended: Option<f64>) -> String {
    recommended.map_or("none".into(), |m| m.to_string())
}

/// The simulator settings every job ran with.
#[derive(Debug, Serialize)]
pub struct SimulatorSettings {
    /// `default` or `high`.
    pub fidelity: &'static str,
    /// Physics steps per simulated second.
    pub step_hz: f64,
    /// Solver iterations per step.
    pub solver_iterations: usize,
    /// The perturbation family.
    pub perturbation: &'static str,
    /// Its magnitudes.
    pub perturbation_magnitudes: profeasm_sim::Perturbation,
}

impl SimulatorSettings {
    fn of(options: &Options, settings: &Settings) -> Self {
        SimulatorSettings {
            fidelity: options.fidelity.as_str(),
            step_hz: settings.step_hz,
            solver_iterations: settings.solver_iterations,
            perturbation: options.perturbation.as_str(),
            perturbation_magnitudes: settings.perturbation,
        }
    }
}

/// One condition's findings, as `report.json` lists them: its name, what the run found, and
/// the figures drawn.
#[derive(Debug, Serialize)]
pub struct ConditionReport {
    /// The condition's name, also its robot's.
    pub name: &'static str,
    /// What the run found.
    #[serde(flatten)]
    pub findings: Findings,
    /// What was drawn.
    pub figures: Vec<FigureFile>,
    /// Wall time of the condition.
    pub seconds: f64,
}

/// Runs the whole experiment on the shipped library against the database `app` stores in and
/// writes `report.json` and the figures into `out`. `app`'s workers must run with
/// [`Options::settings`].
pub async fn charades(app: &App, out: &Path, options: Options) -> Result<ExperimentReport> {
    let parse = |text| serde_json::from_str::<Vec<LibraryPrimitive>>(text);
    let fast = parse(CHARADES_LIBRARY).map_err(Error::internal)?;
    let slow = parse(SLOW_LIBRARY).map_err(Error::internal)?;
    run(app, out, [&fast, &slow], options).await
}

/// [`charades`] with other libraries, one per condition of [`conditions`], whose primitives
/// carry the labels angry, sad and surprised (one each).
#[tracing::instrument(skip(app, libraries))]
pub async fn run(
    app: &App,
    out: &Path,
    libraries: [&[LibraryPrimitive]; 2],
    options: Options,
) -> Result<ExperimentReport> {
    if options.iterations == 0 {
        return Err(Error::invalid("/iterations", "must be at least 1"));
    }
    if options.runs == 0 {
        return Err(Error::invalid("/runs", "must be at least 1"));
    }
    std::fs::create_dir_all(out).map_err(Error::internal)?;
    let started = Instant::now();
    let settings = app.workers().settings().clone();
    let mut reports = Vec::new();
    for (c, (condition, library)) in conditions(options.iterations)
        .into_iter()
        .zip(libraries)
        .enumerate()
    {
        reports.push(run_condition(app, out, library, c, condition, &options).await?);
    }
    let report = ExperimentReport {
        experiment: "charades",
        settings: SimulatorSettings::of(&options, &settings),
        conditions: reports,
        seconds: started.elapsed().as_secs_f64(),
    };
    let text = serde_json::to_string_pretty(&report).map_err(Error::internal)?;
    std::fs::write(out.join("report.json"), text).map_err(Error::internal)?;
    Ok(report)
}

/// One condition of the command line: its robot registered with the library, the protocol
/// run on it, and its figures drawn.
#[tracing::instrument(skip(app, out, library, condition, options), fields(condition = condition.name))]
async fn run_condition(
    app: &App,
    out: &Path,
    library: &[LibraryPrimitive],
    c: usize,
    condition: Condition,
    options: &Options,
) -> Result<ConditionReport> {
    let started = Instant::now();
    let robot = register(app, condition, library).await?;
    let protocol = Protocol {
        labels: LABELS.map(String::from).into(),
        max_sequences: MAX_CHARADES_SEQUENCES,
        iterations: condition.iterations,
        runs: options.runs,
        fidelity_check: options.fidelity_check,
        seed: c as i64,
    };
    let findings =
        run_on_robot(app, &robot, &protocol, JobRunner::Here, &Logged::default()).await?;
    let figures = draw(app, out, &robot, condition, &findings).await?;
    Ok(ConditionReport {
        name: condition.name,
        findings,
        figures,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// The library's keyframes for a model: joints the model lacks (the H21's wrists and hands)
/// are dropped, as that robot cannot move them.
fn keyframes_for(model: Model, keyframes: &[Keyframe]) -> Vec<Keyframe> {
    keyframes
        .iter()
        .map(|k| Keyframe {
            duration_s: k.duration_s,
            joints: k
                .joints
                .iter()
                .filter(|(j, _)| nao::find_joint(model, j).is_some())
                .map(|(j, v)| (j.clone(), *v))
                .collect(),
        })
        .collect()
}

/// The command line's stage 0: the condition's robot, with the library fitted to its model.
async fn register(app: &App, condition: Condition, library: &[LibraryPrimitive]) -> Result<String> {
    let robot = robots::register(
        app,
        RegisterRobot {
            name: Name::try_from(condition.name.to_string()).map_err(Error::internal)?,
            model: condition.model,
            sample_rate_hz: RobotSetup::new(condition.model).sample_rate_hz,
            initial_pose: None,
            velocity_fraction: Some(condition.velocity_fraction),
            interpolation: None,
        },
    )
    .await?;
    for primitive in library {
        let new = NewPrimitive {
            name: primitive.name.clone(),
            labels: primitive.labels.clone(),
            keyframes: Some(keyframes_for(condition.model, &primitive.keyframes)),
        };
        primitives::create(app, robot.name.as_str(), new).await?;
    }
    Ok(robot.name.to_string())
}

#[cfg(test)]
mod tests {
    use super::super::sequences_of;
    use super::*;
    use std::collections::BTreeMap;

    /// Each shipped library with the model of the condition that runs it.
    fn shipped() -> [(Vec<LibraryPrimitive>, Model); 2] {
        let parse = |text| serde_json::from_str(text).expect("the library parses");
        [
            (parse(CHARADES_LIBRARY), Model::NaoH25),
            (parse(SLOW_LIBRARY), Model::NaoH21),
        ]
    }

    #[test]
    fn the_shipped_libraries_are_charades_libraries() {
        for (library, model) in shipped() {
            let names: Vec<&str> = library.iter().map(|p| p.name.as_str()).collect();
            assert_eq!(
                names,
                [
                    "Angry1",
                    "Angry2",
                    "Sad1",
                    "Sad2",
                    "Surprised1",
                    "Surprised2"
                ]
            );
            for p in &library {
                assert_eq!(p.labels.len(), 1);
                assert!(
                    LABELS.contains(&p.labels[0].as_str())
                        && p.name.as_str().to_lowercase().starts_with(&p.labels[0])
                );
                for k in &p.keyframes {
                    for (joint, angle) in &k.joints {
                        let limits =
                            nao::find_joint(model, joint).unwrap_or_else(|| panic!("{joint}"));
                        assert!(
                            (limits.lower..=limits.upper).contains(angle),
                            "{} {joint} {angle}",
                            p.name
                        );
                    }
                }
            }
            let labels: Vec<Vec<String>> = library.iter().map(|p| p.labels.clone()).collect();
            let sequences =
                sequences_of(&LABELS.map(String::from), &labels, MAX_CHARADES_SEQUENCES);
            assert_eq!(sequences.unwrap().len(), 48);
        }
    }

    /// The smallest (toe, heel) margin of the static centre of mass along the straight joint
    /// path from `from` to `to` (full poses), in mm.
    fn least_margins(model: Model, from: &Pose, to: &Pose) -> (f64, f64) {
        (0..=20)
            .map(|i| {
                let t = f64::from(i) / 20.0;
                let pose: Pose = from
                    .iter()
                    .map(|(joint, a)| (joint.clone(), a + t * (to[joint] - a)))
                    .collect();
                let balance = profeasm_sim::static_balance(model, &pose).expect("a pose");
                (1e3 * balance.toe_margin_m, 1e3 * balance.heel_margin_m)
            })
            .fold((f64::MAX, f64::MAX), |(t, h), (toe, heel)| {
                (t.min(toe), h.min(heel))
            })
    }

    type Pose = BTreeMap<String, f64>;

    /// `pose` with a keyframe's joints applied.
    fn after(pose: &Pose, keyframe: &Keyframe) -> Pose {
        let mut next = pose.clone();
        next.extend(keyframe.joints.clone());
        next
    }

    /// The slow library's design (examples/charades/README.md), statically: every primitive
    /// and every transition keeps the centre of mass well inside the soles, except those from
    /// the end of a `…2` primitive (a lean) to the start of another (a reach), whose middle
    /// has it beyond the toes. The simulated runs of the experiment check that they fall.
    #[test]
    fn only_lean_to_reach_transitions_of_the_slow_library_leave_the_soles() {
        let [_, (library, model)] = shipped();
        let stand = profeasm_sim::stand_init(model);
        let inside = 15.0;
        let mut ends = Vec::new();
        for p in &library {
            let mut pose = stand.clone();
            for k in &p.keyframes {
                let next = after(&pose, k);
                let (toe, heel) = least_margins(model, &pose, &next);
                assert!(toe > inside && heel > inside, "{}: {toe} {heel}", p.name);
                pose = next;
            }
            ends.push(pose);
        }
        for (a, end) in library.iter().zip(&ends) {
            for b in library.iter().filter(|b| b.labels != a.labels) {
                let (toe, heel) = least_margins(model, end, &after(end, &b.keyframes[0]));
                let lean_to_reach =
                    a.name.as_str().ends_with('2') && b.name.as_str().ends_with('2');
                let beyond = 8.0;
                assert!(
                    if lean_to_reach {
                        toe < -beyond
                    } else {
                        toe > inside && heel > inside
                    },
                    "{} → {}: {toe} {heel}",
                    a.name,
                    b.name
                );
            }
        }
    }

    #[test]
    fn the_h21_drops_the_joints_it_lacks() {
        let keyframe = Keyframe {
            duration_s: 1.0,
            joints: [
                ("LWristYaw".to_string(), 0.5),
                ("HeadYaw".to_string(), 0.2),
                ("RHand".to_string(), 1.0),
            ]
            .into(),
        };
        let h21 = keyframes_for(Model::NaoH21, std::slice::from_ref(&keyframe));
        assert_eq!(h21[0].joints.keys().collect::<Vec<_>>(), ["HeadYaw"]);
        assert_eq!(keyframes_for(Model::NaoH25, &[keyframe])[0].joints.len(), 3);
    }
}
