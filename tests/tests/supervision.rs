//! The guard's supervision in closed loop: the safety scenarios (`fault-overload`,
//! `fault-sensor-bias`, `fault-dropout`) and `force-step` with set-point shaping, on both
//! plants, for every strategy, with the required outcome checked on the true contact force.
//! The figures are measured by `foaic_sim::robustness::measure`, which also writes them into
//! the tables of `ROBUSTNESS.md` (`cargo run --release -p foaic-sim -- robustness`, checked by
//! CI's `git diff --exit-code`): the tables show what these tests assert.

#![allow(clippy::unwrap_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic::safety::Mode;
use foaic_sim::experiment::StrategyKind;
use foaic_sim::robustness::measure::{self, SensorBias, PLANTS, SENSOR_BIAS_VARIANTS};

#[test]
fn fault_overload_retracts_within_two_samples_and_releases_within_0_3_s() {
    for p in PLANTS {
        for k in StrategyKind::ALL {
            let m = measure::overload(k, p).unwrap();
            let what = format!("{} {}: {m:?}", k.name(), p.name());
            assert!(m.finite, "{what}");
            assert!(!m.protective_before, "{what}: protective before the jump");
            // The jump is held back one sample and confirmed by the next.
            assert!(m.retraction_sample <= 2, "{what}");
            assert!(m.below_half_newton <= 0.3, "{what}");
            assert_eq!(m.final_mode, Some(Mode::ReleasedHolding), "{what}");
            assert!(m.meets(), "{what}");
        }
    }
}

#[test]
fn fault_sensor_bias_with_tare_tracks_the_true_force_within_0_05_n() {
    for p in PLANTS {
        for k in StrategyKind::ALL {
            let variants: Vec<SensorBias> = SENSOR_BIAS_VARIANTS
                .iter()
                .map(|(_, ov)| measure::sensor_bias(k, p, ov).unwrap())
                .collect();
            for ((label, _), m) in SENSOR_BIAS_VARIANTS.iter().zip(&variants) {
                let what = format!("[{label}] {} {}: {m:?}", k.name(), p.name());
                assert!(m.finite && !m.protective, "{what}");
                if label.starts_with("tare") {
                    // The tare's own uncertainty is 0.2 N / √500 = 0.009 N; the goal is 0.05 N.
                    assert!(m.mean.abs() <= 0.05, "{what}");
                } else {
                    // Untared, the controllers track the reading: the bias shows as force.
                    assert!((m.mean + 1.0).abs() <= 0.05, "{what}");
                }
            }
            assert!(SensorBias::meet(&variants), "{} {}", k.name(), p.name());
        }
    }
}

#[test]
fn fault_dropout_holds_through_10_ms_and_retracts_on_100_ms() {
    for p in PLANTS {
        for k in StrategyKind::ALL {
            let m = measure::dropout(k, p).unwrap();
            let what = format!("{} {}: {m:?}", k.name(), p.name());
            assert!(m.finite, "{what}");
            // The first silence: 50 missed periods, none protective, tracking continues.
            assert!(m.held_10ms, "{what}");
            // The second: faulted on its 100th missed period (20 ms), then retracting.
            assert_eq!(m.faulted_on, 100, "{what}");
            assert_eq!(m.final_mode, Some(Mode::Faulted), "{what}");
            assert_eq!(m.final_force, 0.0, "{what}: retracted off the surface");
            assert!(m.meets(), "{what}");
        }
    }
}

#[test]
fn force_step_with_shaping_peaks_below_1_25_f_r_without_saturation() {
    for p in PLANTS {
        for k in StrategyKind::ALL {
            let m = measure::force_step(k, p, true).unwrap();
            let what = format!("{} {}: {m:?}", k.name(), p.name());
            assert!(m.finite, "{what}");
            assert!(m.peak_ratio <= 1.25, "{what}");
            assert_eq!(m.saturated, 0, "{what}");
            assert!(m.meets(), "{what}");
        }
    }
}
