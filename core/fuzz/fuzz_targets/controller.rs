//! Fuzz target: arbitrary configuration edits + an arbitrary measurement sequence through the
//! guarded FOAIC and AIC. Property: no panic, and every command finite and bounded.
#![no_main]

use foaic::guard::Guarded;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::{Aic, Foaic};
use foaic::{Sample, Strategy};
use libfuzzer_sys::fuzz_target;

fn f32_at(data: &[u8], i: usize) -> f32 {
    let mut b = [0u8; 4];
    for (k, slot) in b.iter_mut().enumerate() {
        *slot = data.get(i + k).copied().unwrap_or(0);
    }
    f32::from_le_bytes(b)
}

fuzz_target!(|data: &[u8]| {
    let Some((&edits, rest)) = data.split_first() else {
        return;
    };
    let mut cfg = paper::foaic(PaperSurface::Sine);
    let mut guard = paper::guard();
    // Up to 3 field edits of 5 bytes: selector + f32.
    let n_edits = usize::from(edits % 4);
    for e in 0..n_edits {
        let sel = rest.get(e * 5).copied().unwrap_or(0);
        let v = f32_at(rest, e * 5 + 1);
        match sel % 12 {
            0 => cfg.impedance.m = v,
            1 => cfg.impedance.b = v,
            2 => cfg.impedance.k = v,
            3 => cfg.estimator.eta1 = v,
            4 => cfg.estimator.k_e_bounds.0 = v,
            5 => cfg.fopid.kp = v,
            6 => cfg.fopid.ki = v,
            7 => cfg.fopid.lambda = v,
            8 => cfg.fopid.omega_h = v,
            9 => guard.max_force_step = v,
            10 => guard.position_bounds.0 = v,
            _ => cfg.fopid.output_limits.1 = v,
        }
    }
    let samples: Vec<Sample> = rest
        .get(n_edits * 5..)
        .unwrap_or(&[])
        .chunks_exact(12)
        .map(|c| Sample {
            f_e: f32_at(c, 0),
            x: f32_at(c, 4),
            f_r: f32_at(c, 8),
        })
        .collect();
    if let Ok(fo) = Foaic::<5>::new(&cfg).and_then(|f| Guarded::new(f, &guard)) {
        let mut st = Default::default();
        for s in &samples {
            let c = fo.step(&mut st, *s);
            assert!(c.x_d.is_finite() && c.x_d.abs() < 1.0e4, "{s:?} -> {c:?}");
        }
    }
    let aic = paper::aic();
    if let Ok(a) = Aic::new(&aic).and_then(|a| Guarded::new(a, &guard)) {
        let mut st = Default::default();
        for s in &samples {
            assert!(a.step(&mut st, *s).x_d.is_finite());
        }
    }
});
