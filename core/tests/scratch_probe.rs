mod common;
#[test]
fn probe() {
    let bins = [0.5f64, 0.75, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5];
    let mut g = [0.0f64; 8];
    let mut p = [0.0f64; 8];
    for s in 2..=12usize {
        for di in 0..=60 {
            let d = 3.0 + di as f64 * 0.25; // decades
            let delta = d / s as f64;
            let Some(b) = bins.iter().position(|&x| delta <= x + 1e-12) else {
                continue;
            };
            let wb = 1e-3;
            let wh = wb * 10f64.powf(d);
            for ai in 0..=80 {
                let a = -1.0 + ai as f64 * 0.025;
                let lo = (10.0 * wb).log10();
                let hi = (wh / 10.0).log10();
                for i in 0..=600 {
                    let w = 10f64.powf(lo + (hi - lo) * i as f64 / 600.0);
                    let (m, ph) = common::analog_oustaloup(a, wb, wh, s, w);
                    g[b] = g[b].max((20.0 * (m / w.powf(a)).log10()).abs());
                    p[b] = p[b].max((ph - a * std::f64::consts::FRAC_PI_2).abs().to_degrees());
                }
            }
        }
    }
    for i in 0..8 {
        println!(
            "delta<={}: gain {:.4} dB phase {:.3} deg",
            bins[i], g[i], p[i]
        );
    }
    // default design
    for a in [0.5f64, 0.8, -0.5, -0.2, 0.2] {
        let (mut gm, mut pm) = (0.0f64, 0.0f64);
        for i in 0..=2000 {
            let w = 10f64.powf(-2.0 + 4.0 * i as f64 / 2000.0);
            let (m, ph) = common::analog_oustaloup(a, 1e-3, 1e3, 5, w);
            gm = gm.max((20.0 * (m / w.powf(a)).log10()).abs());
            pm = pm.max((ph - a * std::f64::consts::FRAC_PI_2).abs().to_degrees());
        }
        println!("default N=5 [1e-3,1e3] a={a}: gain {gm:.4} dB phase {pm:.3} deg in [1e-2,1e2]");
    }
}
