//! Shared pieces of the core benches: the 1-D closed loop every strategy step runs in, the
//! peers' full-memory Grünwald–Letnikov operator, the analytic oracles and the input signals.
// Each bench binary uses a different subset of these helpers.
#![allow(dead_code)]

pub mod closed_loop;
pub mod estimates;
pub mod full_memory;
pub mod oracle;
pub mod signal;

use criterion::Criterion;
use std::time::Duration;

/// The criterion settings of every core bench: 1 s warm-up, 3 s of measurement, 50 samples.
/// Shorter than criterion's defaults (3 s, 5 s, 100) so the whole suite fits a few minutes on
/// a shared machine; the estimates still come from ≥ 50 samples of many iterations each.
pub fn criterion() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .sample_size(50)
        .configure_from_args()
}
