//! Shared pieces of the core benches: the 1-D closed loop every strategy step runs in, the
//! peers' full-memory Grünwald–Letnikov operator, the analytic oracles and the input signals.
// Each bench binary uses a different subset of these helpers.
#![allow(dead_code)]

pub mod closed_loop;
pub mod cpu_clock;
pub mod estimates;
pub mod full_memory;
pub mod oracle;
pub mod signal;

use criterion::measurement::Measurement;
use criterion::Criterion;
use std::time::Duration;

/// The criterion settings of every core bench, on measurement `m`: 1 s warm-up, 3 s of
/// measurement, 50 samples. Shorter than criterion's defaults (3 s, 5 s, 100) so the whole
/// suite fits a few minutes on a shared machine; the estimates still come from 50 samples of
/// many iterations each.
pub fn criterion<M: Measurement>(m: M) -> Criterion<M> {
    Criterion::default()
        .with_measurement(m)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .sample_size(50)
        .configure_from_args()
}

/// Runs `$benches` (a function generic over the measurement) with the thread-CPU-time clock,
/// or with the wall clock when `FOAIC_BENCH_CLOCK=wall` (see [`cpu_clock`]).
#[macro_export]
macro_rules! run_benches {
    ($($benches:ident),+) => {{
        if support::cpu_clock::wall_clock() {
            let mut c = support::criterion(criterion::measurement::WallTime);
            $($benches(&mut c);)+
            c.final_summary();
        } else {
            let mut c = support::criterion(support::cpu_clock::ThreadCpuTime::default());
            $($benches(&mut c);)+
            c.final_summary();
        }
    }};
}
