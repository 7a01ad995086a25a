//! f64 references of the controller, independent of the f32 core: the continuous-time closed
//! loop of each strategy (CIC, AIC, VIC, FOAIC) integrated by an adaptive Dormand–Prince solver,
//! the exact Grünwald–Letnikov operators and their analytic oracles, the paper's scenarios in
//! this module's own types, and the fixtures (`bless`) with their tolerance file.

pub mod adapter;
pub mod bless;
pub mod controller;
pub mod deviation;
pub mod fixture;
pub mod gl;
pub mod gl_loop;
pub mod model;
pub mod oracles;
pub mod oustaloup;
pub mod problem;
pub mod scenarios;
pub mod signal;
pub mod solve;
pub mod tolerance;
pub mod two_link;

pub use deviation::{deviation, Deviation};
pub use oustaloup::{OustaloupBand, OustaloupContinuous};
pub use problem::{Estimator, FopidGains, Impedance, IntegralRealization, Law, ReferenceProblem};
pub use signal::Signal;
pub use solve::{solve, SolverSettings, Trace};
pub use tolerance::Tolerances;
