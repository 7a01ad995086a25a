//! `foaic-sim`: the host harness of the `foaic` core — a two-link arm in f64, contact surfaces,
//! the paper's Section 5 scenarios, metrics, plots, and f64 reference models.

pub mod stability;
pub mod tune;
