//! The `operator` command's engine against the exact fractional calculus: D^−0.5 of a unit step
//! is t^0.5/Γ(1.5), D^0.5 of a unit ramp is the same curve. Checks that the run-time N reaches
//! the right const-generic cascade (more sections, smaller error) and the sign of the order.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic_sim::operator::{
    bode_points, operator_response, BodeOptions, InputKind, OperatorOptions,
};

/// Γ(1.5) = √π / 2.
const GAMMA_1_5: f64 = 0.886_226_925_452_758;

fn worst_error(order: f32, input: InputKind, n: usize) -> f64 {
    let rows = operator_response(&OperatorOptions {
        order,
        input,
        dt: 1e-3,
        duration: 10.0,
        wb: 1e-3,
        wh: 1e3,
        n,
        out: None,
    })
    .unwrap();
    rows.iter()
        .filter(|r| (0.1..=10.0).contains(&r.0))
        .map(|&(t, _, y)| {
            let exact = t.sqrt() / GAMMA_1_5;
            (y - exact).abs() / exact
        })
        .fold(0.0, f64::max)
}

#[test]
fn half_integral_and_half_derivative_match_the_exact_responses() {
    let e5 = worst_error(-0.5, InputKind::Step, 5);
    let d5 = worst_error(0.5, InputKind::Ramp, 5);
    let e9 = worst_error(-0.5, InputKind::Step, 9);
    let e2 = worst_error(-0.5, InputKind::Step, 2);
    println!("worst relative error on [0.1, 10] s: N=5 step {e5:.4}, N=5 ramp {d5:.4}, N=9 {e9:.4}, N=2 {e2:.4}");
    // N = 5 over six decades has a magnitude ripple of 0.49 dB (bode, 0.01..100 rad/s), i.e.
    // 5.8 %; a response dominated by in-band frequencies stays inside that envelope (measured
    // 1.9 %).
    assert!(e5 < 0.058 && d5 < 0.058);
    // Nine sections ripple far less (measured 0.5 %): N reaches the const generic.
    assert!(e9 < e5 / 2.0);
    // Two sections over six decades are a poor fit (measured 39 %).
    assert!(e2 > 0.1);
}

#[test]
fn bode_follows_the_ideal_slope_inside_the_band() {
    let pts = bode_points(&BodeOptions {
        order: 0.8,
        dt: 2e-4,
        wb: 1e-3,
        wh: 1e3,
        n: 5,
        out: None,
        plot: None,
    })
    .unwrap();
    assert_eq!(pts.len(), 400);
    let inside: Vec<_> = pts
        .iter()
        .filter(|p| p.omega > 1e-2 && p.omega < 1e2)
        .collect();
    let mag = inside
        .iter()
        .map(|p| (p.mag_db - p.ideal_mag_db).abs())
        .fold(0.0, f64::max);
    let phase = inside
        .iter()
        .map(|p| (p.phase_deg - p.ideal_phase_deg).abs())
        .fold(0.0, f64::max);
    println!("s^0.8, N = 5, a decade inside the band: max |error| {mag:.3} dB, {phase:.2} deg");
    // The notes' figure for N = 5 over six decades: about 0.5 dB / 5 deg of ripple.
    assert!(mag < 0.5 && phase < 5.5, "{mag} dB, {phase} deg");
    // Outside the band the realization flattens: two decades above w_h it is far below the
    // ideal +16 dB/decade line.
    let top = pts.last().unwrap();
    assert!(top.ideal_mag_db - top.mag_db > 10.0);
}
