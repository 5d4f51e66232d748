//! The charades experiment end to end on a small library: the report's truth, fidelity check
//! and held-out calibration must be those of the stored trials and of the reference runs.
//! (The same protocol through the API is `experiments.rs`.)

use crate::helpers::TestDb;
use profeasm::app::experiment::{self, LibraryPrimitive, Options};
use profeasm::app::{App, Config};
use profeasm_sim::{Fidelity, PerturbationFamily};
use serde_json::{Value, json};

/// One short primitive per label: 6 sequences of 3.
fn library() -> Vec<LibraryPrimitive> {
    serde_json::from_value(library_json()).expect("the library parses")
}

/// [`library`] as `POST …/primitives` takes each of its primitives.
pub fn library_json() -> Value {
    json!([
        {"name": "Stomp", "labels": ["angry"], "keyframes": [
            {"duration_s": 0.3, "joints": {"LHipPitch": -0.7, "RHipPitch": -0.7, "LKneePitch": 0.9, "RKneePitch": 0.9}}]},
        {"name": "Droop", "labels": ["sad"], "keyframes": [
            {"duration_s": 0.3, "joints": {"HeadPitch": 0.4, "LShoulderPitch": 1.7, "RShoulderPitch": 1.7}}]},
        {"name": "Gasp", "labels": ["surprised"], "keyframes": [
            {"duration_s": 0.2, "joints": {"HeadPitch": -0.4, "LShoulderPitch": -1.0, "RShoulderPitch": -1.0}}]}
    ])
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_report_gives_fall_fractions_the_reference_check_and_a_held_out_calibration() {
    let db = TestDb::new("experiment").await;
    let pool = profeasm::storage::open(&db.location).await.expect("opens");
    let options = Options {
        iterations: 1,
        runs: 2,
        fidelity: Fidelity::Default,
        perturbation: PerturbationFamily::Wide,
        fidelity_check: true,
    };
    let app = App::new(
        pool.clone(),
        Config {
            simulation: options.settings(),
            ..Config::default()
        },
    );
    let out = std::env::temp_dir().join(format!("profeasm-experiment-{}", std::process::id()));
    let library = library();
    let report = experiment::run(&app, &out, [&library, &library], options)
        .await
        .expect("the experiment runs");
    let written: Value =
        serde_json::from_slice(&std::fs::read(out.join("report.json")).unwrap()).unwrap();
    std::fs::remove_dir_all(&out).unwrap();
    pool.close().await;
    assert_eq!(written["settings"]["perturbation"], "wide");
    assert_eq!(
        written["settings"]["perturbation_magnitudes"]["damping_factor"],
        2.0
    );
    assert_eq!(report.conditions.len(), 2);
    for condition in &written["conditions"].as_array().unwrap()[..] {
        let sequences = condition["sequences"].as_array().unwrap();
        assert_eq!(sequences.len(), 6);
        let mut knife_edge = Vec::new();
        for truth in sequences {
            let (runs, fell) = (
                truth["runs"].as_u64().unwrap(),
                truth["runs_fell"].as_u64().unwrap(),
            );
            assert_eq!(runs, 2);
            assert_eq!(truth["fall_fraction"], fell as f64 / 2.0);
            // With 2 runs only 1 of 2 is between 0.2 and 0.8.
            assert_eq!(truth["knife_edge"], fell == 1);
            if fell == 1 {
                knife_edge.push(truth["sequence"].clone());
            }
        }
        assert_eq!(condition["knife_edge_sequences"], Value::Array(knife_edge));

        // The reference re-ran each sequence's first trials until its majority over both
        // was decided: one run that stands decides, a fall needs a second.
        let fidelity = &condition["fidelity"];
        assert_eq!(
            (
                fidelity["reference_step_hz"].clone(),
                fidelity["reference_solver_iterations"].clone()
            ),
            (json!(1000.0), json!(8))
        );
        let per_sequence = fidelity["per_sequence"].as_array().unwrap();
        assert_eq!(per_sequence.len(), 6);
        let mut rerun = 0;
        for agreement in per_sequence {
            let truth = sequences
                .iter()
                .find(|s| s["sequence"] == agreement["sequence"])
                .unwrap();
            assert_eq!(agreement["runs_fell"], truth["runs_fell"]);
            assert_eq!(agreement["runs"], 2);
            let [mine, runs, fell] = ["runs_fell", "reference_runs", "reference_runs_fell"]
                .map(|key| agreement[key].as_u64().unwrap());
            let decided_by = if fell == 0 { 1 } else { 2 };
            assert_eq!(runs, decided_by, "{agreement}");
            assert_eq!(agreement["same_majority"], (mine == 2) == (fell == 2));
            rerun += runs;
        }
        assert_eq!(fidelity["runs"], rerun);
        let same = fidelity["same_outcome_runs"].as_u64().unwrap();
        assert!(same <= rerun && fidelity["same_outcome_fraction"] == same as f64 / rerun as f64);

        // 30 multipliers, 10 to 300; the paper's 10–100 are the first ten.
        let points = condition["points"].as_array().unwrap();
        assert_eq!(points.len(), 30);
        assert_eq!(
            (
                points[0]["inertial_multiplier"].clone(),
                points[29]["inertial_multiplier"].clone()
            ),
            (json!(10.0), json!(300.0))
        );
        assert_eq!(condition["robust_points"].as_array().unwrap().len(), 30);
        let folds = condition["holdout"]["folds"].as_array().unwrap();
        assert_eq!(folds.len(), 4);
        let held_out: usize = folds
            .iter()
            .map(|f| f["sequences"].as_array().unwrap().len())
            .sum();
        assert_eq!(held_out, 6, "every sequence held out once");
        for key in ["tp", "fp", "fn", "tn"] {
            let pooled: u64 = folds.iter().map(|f| f[key].as_u64().unwrap()).sum();
            assert_eq!(condition["holdout"]["scores"][key], pooled);
        }
    }

    // The command line's table: a column per condition, a row per finding, the same numbers.
    let summary = report.summary();
    let lines: Vec<&str> = summary.lines().collect();
    let header: Vec<&str> = lines[0].split_whitespace().collect();
    assert_eq!(
        header,
        ["finding", "simulation-h25", "real-robot-analogue-h21"]
    );
    let fell = lines
        .iter()
        .find_map(|l| l.strip_prefix("sequences that fell"))
        .expect("a row of falls");
    let expected: Vec<String> = written["conditions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| format!("{} of 6", c["falling_sequences"]))
        .collect();
    assert_eq!(
        fell.split("  ")
            .map(str::trim)
            .filter(|c| !c.is_empty())
            .collect::<Vec<_>>(),
        expected
    );
    let checked = lines
        .iter()
        .find(|l| l.starts_with("same majority at the reference"))
        .expect("a row of the fidelity check");
    assert!(checked.contains("of 6 sequences"), "{checked}");
}
