//! The host stability tools against the core's checks: the D-decomposition boundary in ki
//! against Matignon and against eq. 43's closed form, the exact worst case of eq. 43 over a
//! stiffness interval, and the maps.

#![allow(clippy::unwrap_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic::stability::{matignon, routh_hurwitz, LoopParameters};
use foaic_sim::experiment::StiffnessRange;
use foaic_sim::stability::map::parse_axes;
use foaic_sim::stability::{check_range, critical_ki, MapAxis, StabilityMap};

/// The paper's plane loop (Section 5.2.2) at k_e = 5000 N/m, bare derivative (eq. 40–43).
fn plane() -> LoopParameters {
    LoopParameters {
        derivative_rolloff: None,
        ..plane_rolled_off()
    }
}

/// The same with the simulator's default derivative roll-off (100 rad/s).
fn plane_rolled_off() -> LoopParameters {
    foaic::paper::loop_parameters(foaic::paper::PaperSurface::Plane, 5000.0)
}

/// The smallest ki at which Routh–Hurwitz says unstable, by bisection on [lo, hi], 1e-12
/// relative.
fn routh_hurwitz_boundary(p: &LoopParameters, (mut lo, mut hi): (f64, f64)) -> f64 {
    let stable = |ki: f64| routh_hurwitz(&LoopParameters { ki, ..*p }).unwrap().stable;
    assert!(stable(lo) && !stable(hi));
    while hi / lo - 1.0 > 1e-12 {
        let mid = (lo * hi).sqrt();
        if stable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

#[test]
fn integer_order_boundary_with_the_rolloff_is_the_quartics() {
    // λ = μ = 1, derivative rolled off at 100 rad/s: the D-decomposition's ki must be where the
    // quartic's Routh–Hurwitz conditions fail, for the paper's plane gains and for kp = 10,
    // kd = 0.05, at both ends of the paper's stiffness range.
    for (kp, kd) in [(0.85, 0.3), (10.0, 0.05)] {
        for k_e in [2000.0, 50_000.0] {
            let p = LoopParameters {
                lambda: 1.0,
                mu: 1.0,
                kp,
                kd,
                k_e,
                ..plane_rolled_off()
            };
            let c = critical_ki(&p).expect("a boundary exists");
            let ki_rh = routh_hurwitz_boundary(&p, (1.0, 1e9));
            let bare = critical_ki(&LoopParameters {
                derivative_rolloff: None,
                ..p
            })
            .unwrap();
            println!(
                "kp {kp} kd {kd} ke {k_e}: rolled off ki_c = {:.1} at {:.1} rad/s (quartic {ki_rh:.1}); bare {:.1} at {:.1} rad/s",
                c.ki, c.omega, bare.ki, bare.omega
            );
            // 1e-8: the ω bisection stops at 1e-12 relative width, the ki one at 1e-12; ki
            // depends on ω with a relative sensitivity of order 1 to 10 here.
            assert!((c.ki / ki_rh - 1.0).abs() < 1e-8, "{c:?} vs {ki_rh}");
        }
    }
}

#[test]
fn integer_order_boundary_is_eq_43_closed_form() {
    let p = LoopParameters {
        lambda: 1.0,
        mu: 1.0,
        ..plane()
    };
    let c = critical_ki(&p).expect("a boundary exists");
    // Eq. 42's cubic at the boundary: ki = (b + kd ke)(k + kp ke)/(m ke), ω² = (k + kp ke)/m.
    let ki = (p.b + p.kd * p.k_e) * (p.k + p.kp * p.k_e) / (p.m * p.k_e);
    let omega = ((p.k + p.kp * p.k_e) / p.m).sqrt();
    println!(
        "integer loop: ki_c = {} (closed form {ki}), omega = {} (closed form {omega})",
        c.ki, c.omega
    );
    // 1e-9: the bisection stops at 1e-12 relative width in ω; ki follows ω with a derivative
    // of order 1 in relative terms.
    assert!((c.ki / ki - 1.0).abs() < 1e-9);
    assert!((c.omega / omega - 1.0).abs() < 1e-9);
}

#[test]
fn fractional_boundary_agrees_with_matignon_for_all_four_paper_sets() {
    for (kp, ki, kd, lambda, mu) in [
        (0.85, 0.1, 0.3, 0.5, 0.8),
        (0.95, 0.15, 0.3, 0.5, 0.8),
        (0.9, 0.23, 0.25, 0.8, 0.8),
        (0.96, 0.3, 0.3, 0.6, 0.8),
    ] {
        for (k_e, derivative_rolloff) in [2000.0, 5000.0, 50_000.0]
            .into_iter()
            .flat_map(|k| [(k, None), (k, Some(100.0))])
        {
            let p = LoopParameters {
                kp,
                ki,
                kd,
                lambda,
                mu,
                k_e,
                derivative_rolloff,
                ..plane()
            };
            let c = critical_ki(&p).expect("a boundary exists");
            // ±1 %: far larger than both methods' numerical error (root finder 1e-14, bisection
            // 1e-12), small enough to pin the boundary.
            let below = matignon(&LoopParameters {
                ki: c.ki * 0.99,
                ..p
            })
            .unwrap();
            let above = matignon(&LoopParameters {
                ki: c.ki * 1.01,
                ..p
            })
            .unwrap();
            println!(
                "kp {kp} lambda {lambda} mu {mu} ke {k_e} roll-off {derivative_rolloff:?}: ki_c = {:.1} at {:.1} rad/s; margins {:+.2e} / {:+.2e}",
                c.ki, c.omega, below.margin, above.margin
            );
            assert!(below.stable && !above.stable, "{p:?}: {c:?}");
            assert!(
                c.ki > 100.0 * ki,
                "the paper's ki sits far inside the region"
            );
        }
    }
}

#[test]
fn exact_worst_case_of_eq_43_lies_at_the_vertex_inside_the_range() {
    let mut p = plane();
    // Relative margin 1 − m ki ke/((b + kd ke)(k + kp ke)) is smallest at ke* = sqrt(bk/(kd kp)).
    let vertex = (p.b * p.k / (p.kd * p.kp)).sqrt();
    let g = vertex / ((p.b + p.kd * vertex) * (p.k + p.kp * vertex));
    // ki just above the vertex's critical value: unstable at ke* only (a band around it).
    p.ki = 1.001 / (p.m * g);
    let range = StiffnessRange::new(vertex / 10.0, vertex * 10.0).unwrap();
    let r = check_range(&p, range, 6).unwrap();
    println!("vertex {vertex:.1} N/m, worst {:?}", r.routh_hurwitz_worst);
    assert!(!r.routh_hurwitz_stable());
    assert!((r.routh_hurwitz_worst.k_e / vertex - 1.0).abs() < 1e-12);
    // 6 log samples over two decades miss the narrow unstable band: the samples alone would
    // call the range stable, which is why the worst case is computed exactly.
    assert!(r.samples.iter().all(|s| s.routh_hurwitz.stable));
    for s in &r.samples {
        assert!(s.routh_hurwitz_relative >= r.routh_hurwitz_worst.routh_hurwitz_relative);
        let rh = routh_hurwitz(&LoopParameters { k_e: s.k_e, ..p }).unwrap();
        assert_eq!(rh, s.routh_hurwitz);
    }
}

#[test]
fn rolled_off_worst_case_matches_a_dense_scan() {
    // With the roll-off the worst case of Routh–Hurwitz over k_e is scanned and refined; a
    // brute-force scan 50× denser must not find a smaller relative margin (beyond 1e-6 of it: the
    // dense scan's own resolution is 0.016 % in k_e, near a smooth minimum a change of ~1e-8).
    let base = LoopParameters {
        lambda: 1.0,
        mu: 1.0,
        ..plane_rolled_off()
    };
    // From 100 N/m: the minimum then lies inside the range (at ~300 N/m, near the bare
    // derivative's vertex sqrt(b k / (kd kp)) = 307 N/m), not at an end.
    let range = StiffnessRange::new(100.0, 50_000.0).unwrap();
    for ki in [10.0, 1e4, 6e4] {
        let p = LoopParameters { ki, ..base };
        let r = check_range(&p, range, 5).unwrap();
        let worst = r.routh_hurwitz_worst.routh_hurwitz_relative;
        let dense = range
            .samples(20_000)
            .into_iter()
            .map(|k_e| {
                let q = LoopParameters { k_e, ..p };
                let [_, a1, a2, _, _] = foaic::stability::integer_order_polynomial(&q).unwrap();
                routh_hurwitz(&q).unwrap().margin / (a2 * a1)
            })
            .fold(f64::INFINITY, f64::min);
        println!(
            "ki {ki}: worst {worst:.9} at {:.1} N/m, dense {dense:.9}",
            r.routh_hurwitz_worst.k_e
        );
        assert!(worst <= dense + 1e-6, "{worst} vs {dense}");
        // 1e-12: the samples' k_e carry exp/ln round-off (1999.9999999999998 for 2000).
        assert!(r
            .samples
            .iter()
            .all(|s| s.routh_hurwitz_relative >= worst - 1e-12));
    }
}

#[test]
fn stiffness_range_parses_and_samples_in_log_scale() {
    let r: StiffnessRange = "2000:50000".parse().unwrap();
    let s = r.samples(3);
    assert_eq!(s.len(), 3);
    // Geometric midpoint sqrt(2000 · 50000) = 10000; 1e-9 covers exp/ln round-off.
    assert!((s[1] / 10_000.0 - 1.0).abs() < 1e-9);
    assert!((s[0] - 2000.0).abs() < 1e-9 && (s[2] - 50_000.0).abs() < 1e-6);
    assert!("5:1".parse::<StiffnessRange>().is_err());
    assert!("x:1"
        .parse::<StiffnessRange>()
        .unwrap_err()
        .contains("not a number"));
    assert!("-1".parse::<StiffnessRange>().is_err());
}

#[test]
fn kp_ki_map_boundary_matches_the_d_decomposition() {
    for base in [plane(), plane_rolled_off()] {
        kp_ki_map_boundary_matches(base);
    }
}

fn kp_ki_map_boundary_matches(base: LoopParameters) {
    let xs = MapAxis::Kp.grid((0.1, 10.0), 5);
    let ys = MapAxis::Ki.grid((1.0, 1e6), 61);
    let map = StabilityMap::compute(
        &base,
        (MapAxis::Kp, xs.clone()),
        (MapAxis::Ki, ys.clone()),
        &[5000.0],
    );
    let f = map.stable_fraction();
    assert!(f > 0.0 && f < 1.0, "both regions appear: {f}");
    for (i, &kp) in xs.iter().enumerate() {
        let c = critical_ki(&LoopParameters { kp, ..base }).unwrap();
        for (j, &ki) in ys.iter().enumerate() {
            let m = map.margin[j][i];
            // Cells within 2 % of the boundary are left out: the margin there is ~0 and its
            // sign is the root finder's call.
            if (ki / c.ki - 1.0).abs() > 0.02 {
                assert_eq!(
                    m > 0.0,
                    ki < c.ki,
                    "kp {kp} ki {ki}: margin {m}, ki_c {}",
                    c.ki
                );
            }
        }
    }
}

#[test]
fn order_axes_are_snapped_to_twentieths_and_parse() {
    let g = MapAxis::Lambda.grid((0.03, 1.0), 0);
    assert_eq!(g.len(), 10);
    assert!(g
        .iter()
        .all(|v| ((v / 0.1) - (v / 0.1).round()).abs() < 1e-12));
    assert_eq!(parse_axes("kp:kd").unwrap(), (MapAxis::Kp, MapAxis::Kd));
    assert_eq!(
        parse_axes("lambda:mu").unwrap(),
        (MapAxis::Lambda, MapAxis::Mu)
    );
    assert!(parse_axes("kp:kp").is_err());
    assert!(parse_axes("kp").is_err());
    assert!(parse_axes("kp:zeta").unwrap_err().contains("zeta"));
    let map = StabilityMap::compute(
        &plane(),
        (MapAxis::Lambda, g.clone()),
        (MapAxis::Mu, g),
        &[2000.0, 50_000.0],
    );
    for (j, row) in map.margin.iter().enumerate() {
        for (i, m) in row.iter().enumerate() {
            if *m <= 0.0 || m.is_nan() {
                println!("lambda {} mu {} margin {m}", map.xs[i], map.ys[j]);
            }
        }
    }
    // With the paper's small gains the whole (λ, μ) square is stable (Section 4.2's argument).
    assert!(map.margin.iter().flatten().all(|m| *m > 0.0));
}
