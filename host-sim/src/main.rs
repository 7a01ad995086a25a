//! `foaic-sim`: the host simulator's command-line entry point (see `foaic_sim::cli`).

fn main() -> std::process::ExitCode {
    foaic_sim::cli::main()
}
