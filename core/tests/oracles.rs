//! Analytic oracles of fractional calculus against the realized f32 operators (default band
//! [1e-3, 1e3] rad/s, S = N = 5 sections, T = 1 ms and the paper's 0.2 ms):
//! D^−λ of a unit step is t^λ/Γ(1+λ), of a unit ramp t^(1+λ)/Γ(2+λ); D^μ of a ramp is
//! t^(1−μ)/Γ(2−μ). Also: literal vs split integral (the measured basis of the default), the
//! f32-vs-f64 drift of long runs, and the Grünwald–Letnikov operator on the same oracles.
//!
//! Documented accuracy (the bounds asserted below; measured maxima in parentheses, over
//! λ, μ in {0.2, 0.5, 0.8, 1.0}, both realizations, both T):
//! relative error ≤ 2.5 % on t in [0.1, 5] s (2.00 %) and ≤ 1.7 % on [1, 5] s (1.64 %).

// A test reports failure by panicking: unwrap/expect/panic are the point here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use foaic::{
    FractionalIntegral, FractionalIntegralConfig, FractionalIntegralState, GrunwaldLetnikov,
    GrunwaldState, IntegralRealization, Oustaloup, OustaloupConfig, OustaloupState,
};
use libm::{pow, tgamma};

/// Documented bound on [0.1, 5] s (measured max 2.00 %, λ = 1 literal ramp at 0.1 s).
const BOUND_EARLY: f64 = 0.025;
/// Documented bound on [1, 5] s (measured max 1.64 %, λ = 0.5 step).
const BOUND_LATE: f64 = 0.017;

/// Steps `f` on `input(t)` for t = nT up to 5 s and returns the worst relative errors
/// against `exact(t)` on [0.1, 5] s and on [1, 5] s.
fn worst(
    t: f32,
    mut f: impl FnMut(f32) -> f32,
    input: impl Fn(f64) -> f64,
    exact: impl Fn(f64) -> f64,
) -> (f64, f64) {
    let (mut early, mut late) = (0.0f64, 0.0f64);
    let n_end = (5.0 / f64::from(t)).round() as usize;
    for n in 0..=n_end {
        let tt = n as f64 * f64::from(t);
        let y = f64::from(f(input(tt) as f32));
        let rel = ((y - exact(tt)) / exact(tt)).abs();
        if tt >= 0.1 - 1e-9 {
            early = early.max(rel);
        }
        if tt >= 1.0 - 1e-9 {
            late = late.max(rel);
        }
    }
    (early, late)
}

fn integral(lambda: f32, t: f32, r: IntegralRealization) -> FractionalIntegral<5> {
    FractionalIntegral::new(&FractionalIntegralConfig {
        realization: r,
        ..FractionalIntegralConfig::new(lambda, t)
    })
    .expect("valid integral")
}

#[test]
fn fractional_integral_of_step_and_ramp() {
    for t in [1e-3f32, 2e-4] {
        for lambda in [0.2f32, 0.5, 0.8, 1.0] {
            let l = f64::from(lambda);
            for r in [IntegralRealization::Literal, IntegralRealization::Split] {
                let op = integral(lambda, t, r);
                let mut st = FractionalIntegralState::default();
                let step = worst(
                    t,
                    |u| op.step(&mut st, u),
                    |_| 1.0,
                    |x| pow(x, l) / tgamma(1.0 + l),
                );
                let mut st = FractionalIntegralState::default();
                let ramp = worst(
                    t,
                    |u| op.step(&mut st, u),
                    |x| x,
                    |x| pow(x, 1.0 + l) / tgamma(2.0 + l),
                );
                println!(
                    "T={t} λ={lambda} {r:?}: step {:.4}/{:.4}, ramp {:.4}/{:.4}",
                    step.0, step.1, ramp.0, ramp.1
                );
                for (e, late) in [step, ramp] {
                    assert!(
                        e <= BOUND_EARLY && late <= BOUND_LATE,
                        "T={t} λ={lambda} {r:?}: {e} {late}"
                    );
                }
            }
        }
    }
}

#[test]
fn fractional_derivative_of_ramp() {
    for t in [1e-3f32, 2e-4] {
        for mu in [0.2f32, 0.5, 0.8, 1.0] {
            let m = f64::from(mu);
            let op = Oustaloup::<5>::new(&OustaloupConfig::new(mu, t)).expect("valid");
            let mut st = OustaloupState::default();
            let (e, late) = worst(
                t,
                |u| op.step(&mut st, u),
                |x| x,
                |x| pow(x, 1.0 - m) / tgamma(2.0 - m),
            );
            println!("T={t} μ={mu}: ramp {e:.4}/{late:.4}");
            assert!(
                e <= BOUND_EARLY && late <= BOUND_LATE,
                "T={t} μ={mu}: {e} {late}"
            );
        }
    }
}

/// Why the split realization is the default: with a constant input the literal form settles
/// at its finite DC gain ω_b^−λ (no integral action below ω_b), the split form keeps
/// integrating (slope ω_b^(1−λ) per second once t ≫ 1/ω_b). Band [0.1, 1e3] rad/s so that
/// 1/ω_b = 10 s and 100 s (10 time constants) of simulation show the asymptote.
#[test]
fn literal_settles_split_keeps_integrating() {
    let t = 1e-3f32;
    let lambda = 0.5f32;
    let make = |r| {
        FractionalIntegral::<5>::new(&FractionalIntegralConfig {
            omega_b: 0.1,
            realization: r,
            ..FractionalIntegralConfig::new(lambda, t)
        })
        .expect("valid")
    };
    let lit = make(IntegralRealization::Literal);
    let spl = make(IntegralRealization::Split);
    let (mut sl, mut ss) = (
        FractionalIntegralState::default(),
        FractionalIntegralState::default(),
    );
    let (mut y_lit, mut y_spl, mut y_spl_50) = (0.0f32, 0.0f32, 0.0f32);
    for n in 1..=100_000 {
        y_lit = lit.step(&mut sl, 1.0);
        y_spl = spl.step(&mut ss, 1.0);
        if n == 50_000 {
            y_spl_50 = y_spl;
        }
    }
    let dc = lit.filter().dc_gain();
    println!("literal {y_lit} (DC gain {dc}), split {y_spl} (at 50 s: {y_spl_50})");
    // Literal: at its DC gain after 100 s. Its slowest pole sits at
    // ω_b (ω_h/ω_b)^((1 − λ)/(2N)) = 0.1·10^0.2 = 0.158 rad/s, so 100 s are 16 time constants
    // (e^−16 ≈ 1e-7 of the transient left); 1e-4 allows for f32 rounding of the states.
    assert!(
        (f64::from(y_lit) / dc - 1.0).abs() < 1e-4,
        "{y_lit} vs {dc}"
    );
    // Split: over the last 50 s the s^0.5 filter sat at its DC gain ω_b^0.5 (slowest pole
    // 0.1·10^0.6 = 0.4 rad/s, settled), so the integrator rose by exactly that per second;
    // 1e-3 allows for the f32 accumulator (Kahan-compensated) over 5e4 samples.
    let slope = f64::from(y_spl - y_spl_50) / 50.0;
    let dc_split = spl.filter().dc_gain();
    assert!(
        (slope / dc_split - 1.0).abs() < 1e-3,
        "slope {slope} vs {dc_split}"
    );
    assert!(y_spl > 3.0 * y_lit);
}

/// Long run in f32 against the same operator in f64 (same coefficients), 10^6 samples of a
/// unit step at T = 1 ms (1000 s). Documented drift: ≤ 3e-3 relative (measured 8.4e-8
/// literal, 6.8e-7 split with the parallel realization; 1.5e-3 and 8e-7 with the cascade it
/// replaced; the split accumulator is Kahan-compensated, without it the drift
/// measured 1.6e-2 here). The 2× margin covers platform differences in libm's last bits,
/// which change the stored coefficients and with them the systematic rounding.
#[test]
fn long_run_f32_tracks_f64() {
    for r in [IntegralRealization::Literal, IntegralRealization::Split] {
        let op = integral(0.5, 1e-3, r);
        let mut st = FractionalIntegralState::default();
        let (mut x, mut pa) = (foaic::OustaloupStateF64::<5>::default(), (0.0f64, 0.0f64));
        let (mut y32, mut y64) = (0.0f64, 0.0f64);
        for _ in 0..1_000_000 {
            y32 = f64::from(op.step(&mut st, 1.0));
            y64 = op.step_f64(&mut x, &mut pa, 1.0);
        }
        let drift = (y32 / y64 - 1.0).abs();
        println!("{r:?}: f32 {y32}, f64 {y64}, drift {drift:.2e}");
        assert!(drift <= 3e-3, "{r:?}: {drift}");
    }
}

/// Grünwald–Letnikov with a memory covering the whole horizon (L T = 5 s) is accurate on
/// the step oracle (measured ≤ 0.37 % for λ = 0.5, 0.72 % for λ = 0.8; bound 1 %, the
/// O(T) truncation of the GL sum at T = 1 ms); with a memory of 1 s it forgets: the error
/// at 5 s exceeds 20 % (measured 55 % for λ = 0.5).
#[test]
fn grunwald_letnikov_on_the_step_oracle() {
    let t = 1e-3f32;
    for lambda in [0.5f64, 0.8] {
        let exact = |x: f64| pow(x, lambda) / tgamma(1.0 + lambda);
        let full = GrunwaldLetnikov::<5001>::new(-lambda as f32, t).expect("valid");
        let mut st = GrunwaldState::default();
        let (e, _) = worst(t, |u| full.step(&mut st, u), |_| 1.0, exact);
        let short = GrunwaldLetnikov::<1000>::new(-lambda as f32, t).expect("valid");
        let mut st = GrunwaldState::default();
        let mut y = 0.0;
        for _ in 0..=5000 {
            y = f64::from(short.step(&mut st, 1.0));
        }
        let forgot = (y / exact(5.0) - 1.0).abs();
        println!("GL λ={lambda}: L T = 5 s max rel err {e:.4}; L T = 1 s error at 5 s {forgot:.3}");
        assert!(e <= 0.01, "{e}");
        assert!(forgot > 0.2, "{forgot}");
    }
}

/// GL of order 1 is the backward difference and of order −1 the rectangle sum, exactly.
#[test]
fn grunwald_letnikov_integer_orders() {
    let t = 0.01f32;
    let d = GrunwaldLetnikov::<8>::new(1.0, t).expect("valid");
    assert_eq!(d.weights()[0], 100.0);
    assert_eq!(d.weights()[1], -100.0);
    assert!(d.weights()[2..].iter().all(|w| *w == 0.0));
    let i = GrunwaldLetnikov::<8>::new(-1.0, t).expect("valid");
    assert!(i.weights().iter().all(|w| *w == 0.01));
}

/// Grünwald–Letnikov at positive fractional orders (the derivative it would replace in a FOPID)
/// against the ramp oracle `D^α t = t^(1−α)/Γ(2−α)`, with a memory covering the horizon
/// (L T = 5 s at T = 1 ms), in three links from the oracle to the f32 operator:
///
/// 1. the GL formula itself (f64 weights, exact inputs) against the oracle: first-order
///    accurate, relative error `α (1 − α) T / (2 t)` to leading order (1.25e-3 at 0.1 s for
///    α = ½; 8.0e-4 for α = 0.8). Bound: 1.05× that term (the next term is O((T/t)²), below 1 %
///    of it for t ≥ 0.1 s);
/// 2. the same sum on the operator's stored data (its f32 weights, the f32 inputs) against
///    the formula: each term `w_j u_j` carries at most two f32 roundings, so the relative error
///    is at most `2⁻²³ Σ|w_j u_j| / |y|` (2u per term, u = 2⁻²⁴). The sum cancels: Σ|w_j u_j| is
///    several hundred times |y|, so this link is ~1e-5, not 1e-7;
/// 3. the operator's f32 step against that sum: the rounding of the products and of the
///    running f32 sum, in the operator's order (newest sample first). First-order bound
///    (Higham, the recursive sum): `u (Σ_k |s_k| + Σ_j |w_j u_j|) / |y|`, `s_k` the partial
///    sums, u = 2⁻²⁴.
#[test]
fn grunwald_letnikov_positive_orders_on_the_ramp_oracle() {
    let t32 = 1e-3f32;
    let t = f64::from(t32);
    for alpha in [0.5f64, 0.8] {
        let gl = GrunwaldLetnikov::<5001>::new(alpha as f32, t32).expect("valid");
        let stored: Vec<f64> = gl.weights().iter().map(|w| f64::from(*w)).collect();
        // The operator's f64 design recursion, kept in f64.
        let scale = pow(t, -alpha);
        let mut exact_w = Vec::with_capacity(5001);
        let mut w = 1.0f64;
        for j in 0..5001usize {
            if j > 0 {
                w *= 1.0 - (alpha + 1.0) / j as f64;
            }
            exact_w.push(scale * w);
        }
        let mut st = GrunwaldState::default();
        let mut worst = [0.0f64; 3];
        for n in 0..=5000usize {
            let tt = n as f64 * t;
            let y32 = f64::from(gl.step(&mut st, tt as f32));
            if tt < 0.1 - 1e-9 || n % 25 != 0 {
                continue;
            }
            let input = |j: usize| (n - j) as f64 * t;
            let formula: f64 = exact_w
                .iter()
                .take(n + 1)
                .enumerate()
                .map(|(j, w)| w * input(j))
                .sum();
            let terms = stored
                .iter()
                .take(n + 1)
                .enumerate()
                .map(|(j, w)| (w, f64::from(input(j) as f32)));
            // The sum, Σ|w_j u_j| and Σ_k |s_k| in the operator's order.
            let (data, magnitude, partials) = terms
                .fold((0.0f64, 0.0f64, 0.0f64), |(s, m, p), (w, u)| {
                    (s + w * u, m + (w * u).abs(), p + (s + w * u).abs())
                });
            let oracle = pow(tt, 1.0 - alpha) / tgamma(2.0 - alpha);
            let leading = alpha * (1.0 - alpha) * t / (2.0 * tt);
            let errors = [
                (formula / oracle - 1.0).abs(),
                ((data - formula) / formula).abs(),
                ((y32 - data) / data).abs(),
            ];
            let u = 0.5 * f64::from(f32::EPSILON);
            let bounds = [
                1.05 * leading,
                2.0 * u * magnitude / formula.abs(),
                u * (partials + magnitude) / data.abs(),
            ];
            for (k, (e, b)) in errors.iter().zip(bounds).enumerate() {
                worst[k] = worst[k].max(e / b);
                assert!(*e <= b, "α={alpha} t={tt}: link {}: {e:e} > {b:e}", k + 1);
            }
        }
        println!(
            "GL D^{alpha} ramp, worst error / bound per link: formula {:.3}, stored data {:.3}, \
             f32 sum {:.3}",
            worst[0], worst[1], worst[2]
        );
    }
}
