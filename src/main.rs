//! The `profeasm` command: `serve`, `experiment charades`, `healthcheck` (see `server`).

use clap::Parser;
use profeasm::server::{Cli, Command, experiment, healthcheck, init_tracing, serve};

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    init_tracing(cli.log_format);
    let result = match cli.command {
        Command::Serve(args) => serve(args).await,
        Command::Experiment(which) => experiment(which).await,
        Command::Healthcheck { url } => healthcheck(&url),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            tracing::error!(%error, "profeasm failed");
            std::process::ExitCode::FAILURE
        }
    }
}
