//! What the tests of the built binary share: run `foaic-sim` with arguments (with stdout
//! captured, or with stdout a pipe whose reader is gone) and read its output as text.
//!
//! A module of the test crates that declare `mod common;` (Cargo builds no test binary from a
//! folder's `mod.rs`), since one integration test cannot import another's items.

#![allow(dead_code, clippy::expect_used)] // not every test file uses every helper; a failing test is meant to panic

use std::ffi::OsStr;
use std::process::{Command, Output, Stdio};

/// Runs the built binary with `args`, stdout and stderr captured.
pub fn sim<I: IntoIterator<Item = S>, S: AsRef<OsStr>>(args: I) -> Output {
    Command::new(env!("CARGO_BIN_EXE_foaic-sim"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Runs the built binary with `args` and its stdout a pipe whose reader is already gone, so
/// every write to stdout gets EPIPE (`foaic-sim ... | head -0`).
pub fn sim_with_closed_stdout<I: IntoIterator<Item = S>, S: AsRef<OsStr>>(args: I) -> Output {
    let (reader, writer) = std::io::pipe().expect("a pipe");
    drop(reader); // the reader is gone before the child starts
    Command::new(env!("CARGO_BIN_EXE_foaic-sim"))
        .args(args)
        .stdout(writer)
        .stderr(Stdio::piped())
        .output()
        .expect("the binary runs")
}

/// The run's stdout as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The run's stderr as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}
