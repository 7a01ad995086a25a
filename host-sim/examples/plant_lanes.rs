//! The two-link plants of L runs advanced side by side (`Plant::advance_lanes`, the tuner's
//! lockstep runs) against one by one (`Plant::advance`), for BENCHMARKS.md:
//! `cargo run --release -p foaic-sim --example plant_lanes -- MODE L [PERIODS [SCENARIO]]`,
//! MODE `lanes` or `alone` (one pass, for callgrind's instruction counts), or `time` (both,
//! alternately, 15 rounds each; prints the medians of the thread's CPU time and their ratio).
//! L is 1, 2 or 4; PERIODS defaults to 25 000 (a 5 s run at 0.2 ms). Each lane runs the
//! surface of the built-in SCENARIO (default `plane-constant`) with its own command pressing
//! into it and out again (contact and free motion).

use cpu_time::ThreadTime;
use foaic_sim::contact::Environment;
use foaic_sim::plant::{Plant, PlantKind};
use foaic_sim::scenario::Scenario;
use foaic_sim::servo::ServoGains;
use std::process::ExitCode;

const DT: f64 = 2e-4;

/// Lane `i`'s command at `t`.
fn x_d(i: usize, t: f64) -> f64 {
    0.302 + 0.004 * (20.0 * t + i as f64).sin()
}

/// `periods` periods of `L` fresh plants, side by side or one by one; a sum of the final tip
/// positions (so that nothing is optimised away).
fn run<const L: usize>(env: &Environment, periods: usize, lanes: bool) -> Result<f64, String> {
    let mut fresh = Vec::with_capacity(L);
    for _ in 0..L {
        fresh.push(Plant::new(
            PlantKind::TwoLink,
            0.299,
            ServoGains::default(),
        )?);
    }
    let mut plants: [Plant; L] = fresh.try_into().map_err(|_| "L plants".to_string())?;
    let envs = [env; L];
    for k in 0..periods {
        let t = k as f64 * DT;
        let commands: [f64; L] = std::array::from_fn(|i| x_d(i, t));
        if lanes {
            Plant::advance_lanes(plants.each_mut(), [t; L], DT, commands, envs);
        } else {
            for (p, x_d) in plants.iter_mut().zip(commands) {
                p.advance(t, DT, x_d, env);
            }
        }
    }
    Ok(plants.iter().map(Plant::x).sum())
}

fn run_l(l: usize, env: &Environment, periods: usize, lanes: bool) -> Result<f64, String> {
    match l {
        1 => run::<1>(env, periods, lanes),
        2 => run::<2>(env, periods, lanes),
        4 => run::<4>(env, periods, lanes),
        _ => Err(format!("L = {l}: 1, 2 or 4")),
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = (|| -> Result<(), String> {
        let mode = args.first().map_or("time", String::as_str);
        let l: usize = args
            .get(1)
            .map_or(Ok(2), |s| s.parse())
            .map_err(|e| format!("L: {e}"))?;
        let periods: usize = args
            .get(2)
            .map_or(Ok(25_000), |s| s.parse())
            .map_err(|e| format!("PERIODS: {e}"))?;
        let scenario = args.get(3).map_or("plane-constant", String::as_str);
        let env = Scenario::load(scenario)
            .map_err(|e| e.to_string())?
            .environment;
        match mode {
            "lanes" | "alone" => {
                let sum = run_l(l, &env, periods, mode == "lanes")?;
                println!("{mode}, L = {l}, {periods} periods of {scenario}: sum of x = {sum}");
            }
            "time" => {
                let (mut lanes, mut alone) = (Vec::new(), Vec::new());
                for _ in 0..15 {
                    for (side_by_side, out) in [(true, &mut lanes), (false, &mut alone)] {
                        let start = ThreadTime::now();
                        run_l(l, &env, periods, side_by_side)?;
                        out.push(start.elapsed().as_secs_f64() * 1e3);
                    }
                }
                let (a, b) = (median(lanes), median(alone));
                println!(
                    "L = {l}, {periods} periods of {scenario}, thread CPU time, medians of 15: \
                     side by side {a:.2} ms, one by one {b:.2} ms, ratio {:.3}",
                    a / b
                );
            }
            _ => return Err(format!("mode `{mode}`: lanes, alone or time")),
        }
        Ok(())
    })();
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("plant_lanes: {e}");
            ExitCode::FAILURE
        }
    }
}
