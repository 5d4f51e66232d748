//! `compose.yaml` against the binary it deploys (no container engine runs here): every
//! service built from our image runs a command the CLI accepts, sets only environment
//! variables the CLI reads, and a worker, which has no HTTP listener, does not inherit the
//! image's HTTP health check.

use clap::{CommandFactory, Parser};
use profeasm::server::Cli;
use serde_norway::Value;
use std::collections::BTreeSet;

fn compose() -> Value {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/compose.yaml"))
        .expect("compose.yaml");
    let mut document: Value = serde_norway::from_str(&text).expect("compose.yaml parses");
    document.apply_merge().expect("its merge keys resolve");
    document
}

/// The environment variables the subcommand (and the global options) read.
fn variables_of(subcommand: &str) -> BTreeSet<String> {
    let cli = Cli::command();
    let command = cli
        .find_subcommand(subcommand)
        .unwrap_or_else(|| panic!("no subcommand {subcommand}"));
    command
        .get_arguments()
        .chain(cli.get_arguments())
        .filter_map(|arg| arg.get_env())
        .map(|env| env.to_string_lossy().into_owned())
        .collect()
}

#[test]
fn compose_runs_commands_and_variables_the_binary_knows() {
    let document = compose();
    let services = document["services"].as_mapping().expect("services");
    let mut ours = 0;
    for (name, service) in services {
        let name = name.as_str().unwrap();
        // Merge keys resolve one level; the nested environment merges separately.
        let mut service = service.clone();
        service.apply_merge().unwrap();
        if service["build"].as_str() != Some(".") {
            continue;
        }
        ours += 1;
        let command: Vec<&str> = service["command"]
            .as_sequence()
            .unwrap_or_else(|| panic!("{name}: a command list"))
            .iter()
            .map(|part| part.as_str().unwrap())
            .collect();
        Cli::try_parse_from(std::iter::once("profeasm").chain(command.iter().copied()))
            .unwrap_or_else(|e| panic!("{name}: `profeasm {}` is refused: {e}", command.join(" ")));
        let known = variables_of(command[0]);
        let environment = service["environment"].as_mapping().expect("an environment");
        for key in environment.keys() {
            let key = key.as_str().unwrap();
            assert!(
                known.contains(key),
                "{name}: `{}` does not read {key}",
                command[0]
            );
        }
        assert!(
            environment.contains_key("PROFEASM_DB"),
            "{name}: every process of the fleet names the database"
        );
        if command[0] == "worker" {
            assert_eq!(
                service["healthcheck"]["disable"].as_bool(),
                Some(true),
                "{name}: a worker has no HTTP listener for the image's health check"
            );
        }
    }
    assert_eq!(ours, 2, "the API replicas and the workers");
}
