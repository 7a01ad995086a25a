//! `foaic-sim`: the host harness of the `foaic` core — a two-link arm in f64, contact surfaces,
//! the paper's Section 5 scenarios, metrics, plots, and the command-line interface.
//!
//! One concept per module: [`arm`] (dynamics and kinematics of eq. 44), [`integrator`] (RK4, Kutta-3),
//! [`servo`] (inner computed-torque loop), [`plant`] (ideal or two-link), [`surface`] and
//! [`contact`] (environment), [`reference`](mod@reference) (desired force), [`sensor`] (noise, bias, delay,
//! dropouts, faults), [`scenario`] (TOML files), [`experiment`] (the built-in scenarios, the
//! `Controller` trait, the strategies from a scenario, the one closed loop → [`experiment::Trace`],
//! the FOPID gains), [`metrics`], [`plot`], [`compare`],
//! [`operator`] (fractional operators and Bode sweeps), [`pil`] (processor-in-the-loop: the
//! firmware as the controller over a serial link), [`stability`] (Section 4.2 checks over
//! stiffness ranges, boundaries, maps), [`tune`] (automatic FOPID tuning), [`report`]
//! (`REPRODUCTION.md`), [`robustness`] (the measured tables of `ROBUSTNESS.md`), [`cli`], [`f64ref`] (the f64 references independent of the core:
//! continuous-time strategies, exact fractional operators, fixtures).

// Library functions write to a caller's `std::io::Write` and return; only the command layer
// ([`cli`]) picks stdout (`cli::Stdout`). `print!`/`println!` panic on a closed pipe.
#![cfg_attr(not(test), deny(clippy::print_stdout))]

pub mod arm;
pub mod cli;
pub mod compare;
pub mod contact;
pub mod experiment;
pub mod f64ref;
pub mod integrator;
pub mod lanes;
pub mod metrics;
pub mod operator;
pub mod paper_results;
pub mod pil;
pub mod plant;
pub mod plot;
pub mod reference;
pub mod report;
pub mod robustness;
pub mod scenario;
pub mod sensor;
pub mod servo;
pub mod stability;
pub mod surface;
pub mod tune;
