//! Tests of the force-sensor model: seeded noise is reproducible and has the configured
//! statistics, bias adds, delay shifts by whole samples, dropouts repeat the previous reading,
//! NaN bursts and spikes land where the scenario says.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic_sim::sensor::{Fault, ForceSensor, SensorConfig};

const DT: f64 = 2e-4;

fn readings(cfg: SensorConfig, faults: &[Fault], n: usize, f: impl Fn(f64) -> f64) -> Vec<f64> {
    let mut s = ForceSensor::new(cfg, faults, DT).unwrap();
    (0..n)
        .map(|k| k as f64 * DT)
        .map(|t| s.read(t, f(t)))
        .collect()
}

#[test]
fn noise_is_seeded_with_the_configured_statistics() {
    let cfg = SensorConfig {
        noise_std: 0.5,
        bias: 2.0,
        ..SensorConfig::default()
    };
    let a = readings(cfg, &[], 50_000, |_| 10.0);
    let b = readings(cfg, &[], 50_000, |_| 10.0);
    assert_eq!(a, b, "same seed, same sequence");
    let c = readings(SensorConfig { seed: 2, ..cfg }, &[], 50_000, |_| 10.0);
    assert_ne!(a, c, "another seed, another sequence");
    let n = a.len() as f64;
    let mean = a.iter().sum::<f64>() / n;
    let sd = (a.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
    // Standard error of the mean 0.5/sqrt(5e4) = 2.2e-3 N: 0.01 N is 4.5 standard errors.
    assert!((mean - 12.0).abs() < 0.01, "mean {mean}");
    // Standard error of the sd ~ 0.5/sqrt(2 * 5e4) = 1.6e-3 N: 0.01 N is 6 of them.
    assert!((sd - 0.5).abs() < 0.01, "sd {sd}");
}

#[test]
fn delay_shifts_by_whole_samples() {
    let cfg = SensorConfig {
        delay: 1e-3,
        ..SensorConfig::default()
    };
    let r = readings(cfg, &[], 100, |t| t);
    // 1 ms = 5 samples: the reading at sample k is the force of sample k - 5 (the first value
    // before that).
    for (k, v) in r.iter().enumerate() {
        let want = (k.saturating_sub(5)) as f64 * DT;
        assert!((v - want).abs() < 1e-15, "sample {k}: {v} vs {want}");
    }
}

#[test]
fn dropouts_repeat_the_previous_reading() {
    let cfg = SensorConfig {
        dropout_probability: 0.3,
        ..SensorConfig::default()
    };
    let r = readings(cfg, &[], 20_000, |t| t);
    let repeats = r.windows(2).filter(|w| w[1] == w[0]).count();
    let frac = repeats as f64 / 19_999.0;
    // Binomial standard deviation sqrt(0.3 * 0.7 / 2e4) = 3.2e-3: 0.02 is 6 of them.
    assert!((frac - 0.3).abs() < 0.02, "dropout fraction {frac}");
    assert!(
        r.iter().enumerate().all(|(k, v)| *v <= k as f64 * DT),
        "never reads the future"
    );
}

#[test]
fn faults_land_at_their_times() {
    let faults = [
        Fault::NanBurst {
            start: 0.002,
            duration: 0.001,
        },
        Fault::Spike {
            start: 0.004,
            period: 0.002,
            factor: 10.0,
        },
    ];
    let r = readings(SensorConfig::default(), &faults, 50, |_| 3.0);
    for (k, v) in r.iter().enumerate() {
        match k {
            // [2 ms, 3 ms): samples 10..15.
            10..=14 => assert!(v.is_nan(), "sample {k}"),
            // 4 ms, 6 ms, 8 ms: samples 20, 30, 40.
            20 | 30 | 40 => assert_eq!(*v, 30.0, "sample {k}"),
            _ => assert_eq!(*v, 3.0, "sample {k}"),
        }
    }
    assert!(ForceSensor::new(
        SensorConfig {
            dropout_probability: 1.5,
            ..SensorConfig::default()
        },
        &[],
        DT
    )
    .is_err());
}
