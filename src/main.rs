//! The `profeasm` command: `serve`, `worker`, `experiment charades`, `healthcheck` (see `server`).

use clap::Parser;
use profeasm::server::{Cli, Command, experiment, healthcheck, init_tracing, serve, work};

/// The exit status when the command line's flags contradict each other (clap uses it for
/// every other bad command line).
const USAGE: u8 = 2;
/// The exit status when the database was reached but refused: corrupt, not a database, not
/// ours, or migrated by a newer version (docs/operations.md lists every status).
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
            // A database refused at start-up is told apart from other failures; one that
            // could not be reached is not refused, and may answer on the next start.
            use profeasm::storage::OpenError;
            match error.downcast_ref::<OpenError>() {
                Some(OpenError::Unreachable { .. }) => std::process::ExitCode::FAILURE,
                Some(_) => std::process::ExitCode::from(DATABASE_REFUSED),
                None if error.is::<profeasm::server::Usage>() => {
                    std::process::ExitCode::from(USAGE)
                }
                None => std::process::ExitCode::FAILURE,
            }
        }
    }
}
