//! Prints the host's result line for every firmware check case, in the firmware's format
//! (`RESULT <strategy> <scenario> checksum=0x.. ...`), for `tests/firmware/run` to compare
//! against the target's lines.

use foaic::Strategy;
use foaic_loop1d::{for_each_case, run, Case, CaseVisitor};
use std::process::ExitCode;

struct Printer;

impl CaseVisitor for Printer {
    fn visit<S: Strategy>(&mut self, case: &Case, strategy: &S) {
        let outcome = run(strategy, &case.scenario, |s, st, sample| s.step(st, sample));
        println!(
            "RESULT {} {} checksum={:#018x} steps={} final_f_e={:e} final_max_error={:e} peak_f_e={:e} converged={}",
            case.strategy,
            case.scenario.name,
            outcome.checksum.value(),
            outcome.steps,
            outcome.final_f_e,
            outcome.final_max_error,
            outcome.peak_f_e,
            outcome.converged(case.tolerance),
        );
    }
}

fn main() -> ExitCode {
    match for_each_case(&mut Printer) {
        Ok(()) => ExitCode::SUCCESS,
        Err((strategy, error)) => {
            eprintln!("trace_checksums: cannot build strategy `{strategy}`: {error}");
            ExitCode::FAILURE
        }
    }
}
