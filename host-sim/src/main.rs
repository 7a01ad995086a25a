//! `foaic-sim`: the host simulator's command-line entry point.

fn main() {
    println!("foaic-sim: not yet implemented");
}
