//! `railcar`: the command line over the numerical core, for scripting and batch studies.
//! Car flags are in the paper's US units; left out, they take the paper's values.
//! The arguments, parsers, commands and error type live in [`cli`].

mod cli;

use clap::Parser;
use cli::{args::Cli, commands::run, error::CliError};
use std::process::ExitCode;

fn main() -> ExitCode {
    let outcome = match Cli::try_parse() {
        // --help and --version are clap's "errors" on stdout.
        Err(e) if !e.use_stderr() => Ok(e.to_string()),
        Err(e) => Err(CliError::from(e)),
        Ok(cli) => run(&cli),
    };
    match outcome {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("{}", e.line());
            ExitCode::from(2)
        }
    }
}
