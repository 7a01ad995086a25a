//! Recovery of the fractional operators from bad input: a NaN or infinite sample is replaced
//! by the last finite input (the operator then behaves exactly like one fed the held value),
//! and so is a finite input beyond the operator's `input_limit` (the largest input for which
//! nothing in the cascade can overflow). In no case does the state hold a non-finite value.

// A test reports failure by panicking: unwrap/expect/panic are the point here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use foaic::{
    FractionalIntegral, FractionalIntegralConfig, FractionalIntegralState, GrunwaldLetnikov,
    GrunwaldState, IntegralRealization, Oustaloup, OustaloupConfig, OustaloupState,
};

fn signal(n: usize) -> f32 {
    libm::sinf(n as f32 * 0.01) + 0.5
}

fn bad(n: usize) -> Option<f32> {
    match n % 300 {
        50 => Some(f32::NAN),
        51 => Some(f32::INFINITY),
        52 => Some(f32::NEG_INFINITY),
        _ => None,
    }
}

#[test]
fn oustaloup_holds_the_last_input_over_nan_and_inf() {
    for alpha in [-1.0f32, -0.5, 0.5, 1.0] {
        let o = Oustaloup::<5>::new(&OustaloupConfig::new(alpha, 1e-3)).unwrap();
        let (mut hit, mut reference) = (OustaloupState::default(), OustaloupState::default());
        let mut held = 0.0;
        for n in 0..3_000 {
            let (a, b) = match bad(n) {
                Some(x) => (o.step(&mut hit, x), o.step(&mut reference, held)),
                None => {
                    held = signal(n);
                    (o.step(&mut hit, held), o.step(&mut reference, held))
                }
            };
            assert_eq!(a, b, "α={alpha}, sample {n}");
        }
        assert_eq!(hit, reference);
    }
}

#[test]
fn oustaloup_holds_the_last_input_over_an_input_beyond_its_limit() {
    for alpha in [-1.0f32, -0.5, 0.5, 1.0] {
        let o = Oustaloup::<5>::new(&OustaloupConfig::new(alpha, 1e-3)).unwrap();
        let limit = o.input_limit();
        // The limit is far above any physical input (documented: ≥ 1e20) and below f32::MAX.
        println!("α={alpha}: input limit {limit:e}");
        assert!(
            (1e20..f32::MAX).contains(&limit),
            "α={alpha}: limit {limit}"
        );
        let (mut hit, mut reference) = (OustaloupState::default(), OustaloupState::default());
        let mut held = 0.0;
        for n in 0..2_000 {
            let (a, b) = if n % 300 == 70 {
                // Just beyond the limit, and the largest finite value, of either sign.
                let x = match (n / 300) % 3 {
                    0 => limit * 1.0001,
                    1 => f32::MAX,
                    _ => -f32::MAX,
                };
                (o.step(&mut hit, x), o.step(&mut reference, held))
            } else {
                held = signal(n);
                (o.step(&mut hit, held), o.step(&mut reference, held))
            };
            assert_eq!(a, b, "α={alpha}, sample {n}");
            assert!(a.is_finite());
        }
        assert_eq!(hit, reference);
        // At the limit itself the input is accepted and nothing overflows, even when held
        // there long enough for the slowest state (1/ω_b = 1000 s) to grow: 2e6 samples.
        let mut st = OustaloupState::default();
        for n in 0..2_000_000 {
            let sign = if (n / 500_000) % 2 == 0 { 1.0 } else { -1.0 };
            let y = o.step(&mut st, sign * limit);
            assert!(y.is_finite(), "α={alpha}: output overflowed at sample {n}");
        }
    }
}

#[test]
fn split_and_literal_integrals_recover() {
    for r in [IntegralRealization::Split, IntegralRealization::Literal] {
        let op = FractionalIntegral::<5>::new(&FractionalIntegralConfig {
            realization: r,
            ..FractionalIntegralConfig::new(0.5, 1e-3)
        })
        .unwrap();
        let (mut hit, mut reference) = (
            FractionalIntegralState::default(),
            FractionalIntegralState::default(),
        );
        let mut held = 0.0;
        for n in 0..3_000 {
            let (a, b) = match bad(n) {
                Some(x) => (op.step(&mut hit, x), op.step(&mut reference, held)),
                None => {
                    held = signal(n);
                    (op.step(&mut hit, held), op.step(&mut reference, held))
                }
            };
            assert_eq!(a, b, "{r:?}, sample {n}");
        }
    }
}

#[test]
fn grunwald_letnikov_holds_the_newest_sample() {
    let gl = GrunwaldLetnikov::<64>::new(0.5, 1e-3).unwrap();
    let (mut hit, mut reference) = (GrunwaldState::default(), GrunwaldState::default());
    let mut held = 0.0;
    // A NaN as the very first sample: nothing to hold yet, 0 is used.
    assert_eq!(gl.step(&mut hit, f32::NAN), gl.step(&mut reference, 0.0));
    for n in 1..1_000 {
        let (a, b) = match bad(n) {
            Some(x) => (gl.step(&mut hit, x), gl.step(&mut reference, held)),
            None => {
                held = signal(n);
                (gl.step(&mut hit, held), gl.step(&mut reference, held))
            }
        };
        assert_eq!(a, b, "sample {n}");
        assert!(a.is_finite());
    }
    hit.reset();
    assert_eq!(gl.step(&mut hit, 1.0), gl.weights()[0]);
}
