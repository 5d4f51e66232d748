//! The `profeasm` command: `serve`, `worker`, `experiment charades`, `healthcheck` (see `server`).

use clap::Parser;
use profeasm::server::{Cli, Command, experiment, healthcheck, init_tracing, serve, work};

/// The exit status when the database could not be opened, was corrupt or not ours.
const DATABASE_REFUSED: u8 = 3;

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    init_tracing(cli.log_format);
    let result = match cli.command {
        Command::Serve(args) => serve(args).await,
        Command::Worker(args) => work(args).await,
        Command::Experiment(which) => experiment(which).await,
        Command::Healthcheck { url } => healthcheck(&url),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            tracing::error!(%error, "profeasm failed");
            // A database refused at start-up is told apart from other failures.
            if error
                .downcast_ref::<profeasm::storage::OpenError>()
                .is_some()
            {
                std::process::ExitCode::from(DATABASE_REFUSED)
            } else {
                std::process::ExitCode::FAILURE
            }
        }
    }
}
