//! Tests of the metrics module on hand-made signals whose metrics are known in closed form.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic_sim::metrics::compute;

fn time(dt: f64, end: f64) -> Vec<f64> {
    (0..=((end / dt).round() as usize))
        .map(|k| k as f64 * dt)
        .collect()
}

#[test]
fn first_order_step_settles_at_tau_ln_50() {
    let dt = 1e-4;
    let t = time(dt, 5.0);
    let tau = 0.2;
    let f_r = vec![10.0; t.len()];
    let f_e: Vec<f64> = t.iter().map(|t| 10.0 * (1.0 - (-t / tau).exp())).collect();
    let m = compute(&t, &f_e, &f_r, [1.0, 5.0]);
    // |e| = 10 e^(-t/tau) <= 0.2 from t = tau ln 50 on; the metric reports the first sample
    // inside the band, so it lies within one sample period after the exact time.
    let exact = tau * 50f64.ln();
    assert!(
        m.settling_time_s >= exact && m.settling_time_s <= exact + dt,
        "{}",
        m.settling_time_s
    );
    assert_eq!(m.overshoot_pct, 0.0, "a monotone approach has no overshoot");
    assert_eq!(
        m.time_to_first_contact_s, dt,
        "f_e > 0 from the first sample after t = 0"
    );
    assert!(m.peak_force < 10.0);
}

#[test]
fn contact_overshoot_counts_only_the_samples_before_the_error_window() {
    let dt = 1e-3;
    let t = time(dt, 2.0);
    let f_r = vec![10.0; t.len()];
    // A 4 N bump at t = 0.3 s (the contact transient) and a 1 N bump at t = 1.5 s (a tracking
    // peak inside the window [1, 2] s): contact overshoot 40 %, overshoot anywhere 40 %; with
    // the bumps swapped in size, 10 % and 40 %.
    let bump = |t: f64, at: f64, h: f64| h * (1.0 - ((t - at).abs() / 0.05)).max(0.0);
    let f_e: Vec<f64> = t
        .iter()
        .map(|&t| 10.0 + bump(t, 0.3, 4.0) + bump(t, 1.5, 1.0))
        .collect();
    let m = compute(&t, &f_e, &f_r, [1.0, 2.0]);
    // Both apexes fall on samples: only rounding separates them from the exact values.
    assert!(
        (m.contact_overshoot_pct - 40.0).abs() < 1e-9,
        "{}",
        m.contact_overshoot_pct
    );
    assert!((m.overshoot_pct - 40.0).abs() < 1e-9);
    let f_e: Vec<f64> = t
        .iter()
        .map(|&t| 10.0 + bump(t, 0.3, 1.0) + bump(t, 1.5, 4.0))
        .collect();
    let m = compute(&t, &f_e, &f_r, [1.0, 2.0]);
    assert!(
        (m.contact_overshoot_pct - 10.0).abs() < 1e-9,
        "{}",
        m.contact_overshoot_pct
    );
    assert!((m.overshoot_pct - 40.0).abs() < 1e-9);
    // A window opening at t = 0 leaves no transient: 0, not NaN.
    assert_eq!(
        compute(&t, &f_e, &f_r, [0.0, 2.0]).contact_overshoot_pct,
        0.0
    );
}

#[test]
fn overshoot_and_peak_of_a_known_bump() {
    let dt = 1e-3;
    let t = time(dt, 2.0);
    let f_r = vec![20.0; t.len()];
    // 20 N with a triangular bump to 27 N at t = 0.5 s: overshoot 35 %, peak 27 N.
    let f_e: Vec<f64> = t
        .iter()
        .map(|&t| 20.0 + 7.0 * (1.0 - ((t - 0.5).abs() / 0.1)).max(0.0))
        .collect();
    let m = compute(&t, &f_e, &f_r, [0.0, 2.0]);
    // The bump's apex falls exactly on a sample (t = 0.5 s), so only rounding separates them.
    assert!((m.overshoot_pct - 35.0).abs() < 1e-9, "{}", m.overshoot_pct);
    assert!((m.peak_force - 27.0).abs() < 1e-9);
    // Last sample outside +-0.4 N is where the bump's height drops below 0.4 N:
    // 7 (1 - |t - 0.5|/0.1) = 0.4 at t = 0.5 + 0.1 (1 - 0.4/7) = 0.594286 s.
    assert!(
        (m.settling_time_s - 0.595).abs() < 1.5 * dt,
        "{}",
        m.settling_time_s
    );
}

#[test]
fn error_statistics_of_a_sine_error_match_eq_45() {
    let dt = 1e-4;
    let t = time(dt, 5.0);
    let a = 0.3;
    let f_r = vec![12.0; t.len()];
    // Error a sin(2 pi t) over the window [1, 5] s: four whole periods.
    let f_e: Vec<f64> = t
        .iter()
        .map(|&t| 12.0 + a * (2.0 * std::f64::consts::PI * t).sin())
        .collect();
    let m = compute(&t, &f_e, &f_r, [1.0, 5.0]);
    // Mean |a sin| = 2a/pi, RMS = a/sqrt 2; the sampled sums differ from the integrals by
    // O(dt) relative (end points counted once each): 1e-3 relative is 10x that.
    assert!(
        (m.mae - 2.0 * a / std::f64::consts::PI).abs() < 1e-3 * a,
        "{}",
        m.mae
    );
    assert!((m.rmse - a / 2f64.sqrt()).abs() < 1e-3 * a, "{}", m.rmse);
    assert!((m.mse - a * a / 2.0).abs() < 1e-3 * a * a, "{}", m.mse);
    // The steady-state error is the mean over [4.5, 5] s, the negative half period of the sine:
    // -2a/pi (sampled: same O(dt) argument, 1e-2 relative for the shorter window).
    assert!((m.steady_state_error + 2.0 * a / std::f64::consts::PI).abs() < 1e-2 * a);
    // |e| <= 0.24 N (2 % of 12 N) once |sin| <= 0.8 for good: t = 5 - asin(0.8)/(2 pi);
    // the metric reports the first sample inside, within one sample period of that.
    let last_entry = 5.0 - 0.8f64.asin() / (2.0 * std::f64::consts::PI);
    assert!(
        (m.settling_time_s - last_entry).abs() <= dt,
        "{}",
        m.settling_time_s
    );
}

#[test]
fn unsettled_and_diverged_runs_are_flagged() {
    let t = time(1e-3, 1.0);
    let f_r = vec![10.0; t.len()];
    let f_e = vec![5.0; t.len()];
    let m = compute(&t, &f_e, &f_r, [0.0, 1.0]);
    assert!(m.settling_time_s.is_nan(), "never within the band");
    assert!(m.time_to_first_contact_s == 0.0);
    assert_eq!(m.mae, 5.0);
    assert_eq!(m.steady_state_error, -5.0);
    let mut bad = f_e.clone();
    bad[500] = f64::NAN;
    let m = compute(&t, &bad, &f_r, [0.0, 1.0]);
    assert!(m.mae.is_nan() && m.peak_force.is_nan() && m.overshoot_pct.is_nan());
    let zero = vec![0.0; t.len()];
    assert!(compute(&t, &zero, &f_r, [0.0, 1.0])
        .time_to_first_contact_s
        .is_nan());
}
