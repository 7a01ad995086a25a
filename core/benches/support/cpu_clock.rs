//! A criterion measurement that reads the benchmark thread's CPU time
//! (`CLOCK_THREAD_CPUTIME_ID`, via the `cpu-time` crate) instead of the wall clock.
//!
//! Why: the benches run on a 2-core machine shared with other builds (load average 8–10 while
//! these figures were taken). With the wall clock, every sample includes the time the thread
//! spent descheduled, and the medians came out 3–4× the fastest sample. The thread's CPU time
//! counts only the time it actually ran, so it measures the step, not the neighbours. It still
//! includes cache and TLB pollution by them (and any hypervisor steal, which `/proc/stat`
//! showed to be < 1 % here). Set `FOAIC_BENCH_CLOCK=wall` to measure wall time instead.

use cpu_time::ThreadTime;
use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use std::time::Duration;

/// CPU time of the calling thread, in the same units and formatting as criterion's `WallTime`.
pub struct ThreadCpuTime {
    wall: WallTime,
}

impl Default for ThreadCpuTime {
    fn default() -> Self {
        Self { wall: WallTime }
    }
}

impl Measurement for ThreadCpuTime {
    type Intermediate = ThreadTime;
    type Value = Duration;

    fn start(&self) -> ThreadTime {
        ThreadTime::now()
    }

    fn end(&self, start: ThreadTime) -> Duration {
        start.elapsed()
    }

    fn add(&self, a: &Duration, b: &Duration) -> Duration {
        *a + *b
    }

    fn zero(&self) -> Duration {
        Duration::ZERO
    }

    fn to_f64(&self, v: &Duration) -> f64 {
        v.as_nanos() as f64
    }

    fn formatter(&self) -> &dyn ValueFormatter {
        self.wall.formatter()
    }
}

/// `true` when `FOAIC_BENCH_CLOCK=wall` asks for wall-clock time.
pub fn wall_clock() -> bool {
    std::env::var("FOAIC_BENCH_CLOCK").is_ok_and(|v| v == "wall")
}
