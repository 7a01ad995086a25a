//! Stability of the realized Oustaloup cascade over the whole valid design space: every
//! discrete pole strictly inside the unit circle (property test, several const `S`), and
//! bounded output for bounded input over 10^6-sample runs at the extremes of the space.

// A test reports failure by panicking: unwrap/expect/panic are the point here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{design_space, just_below_nyquist};
use foaic::{Oustaloup, OustaloupConfig, OustaloupState};
use proptest::prelude::*;

fn cfg(alpha: f32, t: f32, wb: f32, wh: f32) -> OustaloupConfig {
    OustaloupConfig {
        order: alpha,
        omega_b: wb,
        omega_h: wh,
        ..OustaloupConfig::new(alpha, t)
    }
}

/// Asserts every pole of an `S`-section design is strictly inside the unit circle, and that
/// the stored f32 pole distances are > 0 and < 2 (so the f32 recursion itself has |p| < 1).
fn poles_inside<const S: usize>(alpha: f32, t: f32, wb: f32, wh: f32) -> Result<(), TestCaseError> {
    let o = Oustaloup::<S>::new(&cfg(alpha, t, wb, wh))
        .map_err(|e| TestCaseError::fail(format!("valid design rejected: {e}")))?;
    for (p, d) in o.poles().iter().zip(o.pole_distances().iter()) {
        prop_assert!(
            p.abs() < 1.0,
            "pole {p} (S={S}, a={alpha}, T={t}, wb={wb}, wh={wh})"
        );
        prop_assert!(*d > 0.0 && *d < 2.0, "pole distance {d}");
    }
    prop_assert!(o.peak_gain_bound().is_finite());
    Ok(())
}

proptest! {
    #![proptest_config(common::persisted(512, "proptest-regressions/oustaloup_stability.txt"))]

    #[test]
    fn every_pole_strictly_inside_unit_circle((alpha, t, wb, wh) in design_space()) {
        poles_inside::<1>(alpha, t, wb, wh)?;
        poles_inside::<2>(alpha, t, wb, wh)?;
        poles_inside::<3>(alpha, t, wb, wh)?;
        poles_inside::<5>(alpha, t, wb, wh)?;
        poles_inside::<8>(alpha, t, wb, wh)?;
        poles_inside::<12>(alpha, t, wb, wh)?;
    }
}

/// Runs `n` samples of a bounded input (|u| ≤ 1) and returns max |y| / peak_gain_bound.
fn peak_ratio<const S: usize>(c: &OustaloupConfig, n: usize, input: impl Fn(usize) -> f32) -> f64 {
    let o = Oustaloup::<S>::new(c).expect("valid extreme design");
    let bound = o.peak_gain_bound();
    let mut st = OustaloupState::<S>::default();
    let mut peak = 0.0f64;
    for k in 0..n {
        let y = o.step(&mut st, input(k));
        assert!(y.is_finite(), "non-finite output at sample {k}");
        peak = peak.max(f64::from(y).abs());
    }
    peak / bound
}

/// Inputs that push a cascade towards its ℓ1 bound: a constant (reaches the DC gain, the
/// bound of monotone integrator-like responses), a Nyquist-rate alternation (reaches the
/// high-frequency gain of differentiators), and a slow square wave.
type NamedInput = (&'static str, fn(usize) -> f32);

fn inputs() -> [NamedInput; 3] {
    [
        ("constant", |_| 1.0),
        ("alternating", |k| if k % 2 == 0 { 1.0 } else { -1.0 }),
        (
            "square 2^17",
            |k| if (k >> 17) % 2 == 0 { 1.0 } else { -1.0 },
        ),
    ]
}

/// Bounded input, bounded output over 10^6 samples at the corners of the design space.
/// The bound is the exact-arithmetic ℓ1 bound of the stored coefficients; the f32 recursion
/// may exceed it only by rounding, for which 1e-3 relative is allowed (S ≤ 12 sections each
/// rounding at 6e-8 relative per sample; measured ratios are printed).
#[test]
fn bounded_output_for_bounded_input_at_the_extremes() {
    const N: usize = 1_000_000;
    let extremes = [
        // (alpha, T, wb, wh): slowest pole, fastest sampling, band up to Nyquist
        (1.0f32, 1e-5f32, 1e-4f32, just_below_nyquist(1e-5)),
        (-1.0, 1e-5, 1e-4, just_below_nyquist(1e-5)),
        (-1.0, 1e-2, 1e-4, just_below_nyquist(1e-2)),
        (1.0, 1e-2, 1.0, just_below_nyquist(1e-2)),
    ];
    for (a, t, wb, wh) in extremes {
        let c = cfg(a, t, wb, wh);
        for (name, u) in inputs() {
            let r12 = peak_ratio::<12>(&c, N, u);
            let r1 = peak_ratio::<1>(&c, N / 4, u);
            println!("a={a} T={t} wb={wb} wh={wh} {name}: peak/bound S=12 {r12:.4}, S=1 {r1:.4}");
            assert!(r12 <= 1.0 + 1e-3 && r1 <= 1.0 + 1e-3, "{name}: {r12} {r1}");
        }
    }
}
