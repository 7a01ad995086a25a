//! Regenerates the fixtures under `fixtures/`: `cargo run --release -p foaic-sim --example bless`
//! (an optional argument names another output folder). Deterministic: run it twice, same bytes.

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let dir = std::env::args()
        .nth(1)
        .map_or_else(foaic_sim::f64ref::fixture::fixtures_dir, PathBuf::from);
    let start = std::time::Instant::now();
    match foaic_sim::f64ref::adapter::bless::bless(&dir) {
        Ok(summary) => {
            print!("{summary}");
            println!(
                "fixtures written to {} in {:.1} s",
                dir.display(),
                start.elapsed().as_secs_f64()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("bless failed: {e:#}");
            ExitCode::FAILURE
        }
    }
}
