//! `foaic-sim`: the host harness of the `foaic` core — a two-link arm in f64, contact surfaces,
//! the paper's Section 5 scenarios, metrics, plots, and the command-line interface.
//!
//! One concept per module: [`arm`] (dynamics and kinematics of eq. 44), [`integrator`] (RK4),
//! [`servo`] (inner computed-torque loop), [`plant`] (ideal or two-link), [`surface`] and
//! [`contact`] (environment), [`reference`](mod@reference) (desired force), [`sensor`] (noise, bias, delay,
//! dropouts, faults), [`scenario`] (TOML files, built-ins), [`sim`] (closed loop → [`sim::Trace`]),
//! [`metrics`], [`controllers`] (the four strategies from a scenario), [`plot`], [`compare`],
//! [`operator`] (fractional operators and Bode sweeps), [`cli`].

pub mod arm;
pub mod cli;
pub mod compare;
pub mod contact;
pub mod controllers;
pub mod integrator;
pub mod metrics;
pub mod operator;
pub mod plant;
pub mod plot;
pub mod reference;
pub mod scenario;
pub mod sensor;
pub mod servo;
pub mod sim;
pub mod surface;
