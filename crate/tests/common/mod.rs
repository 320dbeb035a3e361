//! What the command-line tests share (native only): running the built `railcar` binary.

use std::process::Command;

/// Runs `railcar ARGS`: its exit code (−1 if killed by a signal), stdout and stderr.
pub fn railcar(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_railcar"))
        .args(args)
        .output()
        .expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}
