//! The tuning engine on a small 1-D loop (the simulator's barest ideal loop,
//! `experiment::run_ideal_1d`: ideal position control x = x_d, the paper's FOAIC from the
//! core, a sinusoidal surface), standing in for the simulator so that the
//! search, the constraints and the bookkeeping are tested in isolation and in a few seconds.

#![allow(clippy::unwrap_used, clippy::indexing_slicing)] // a failing test is meant to panic

use anyhow::Result;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::Foaic;
use foaic_sim::experiment::{run_ideal_1d, Gains, LoopModel};
use foaic_sim::tune::objective::itae;
use foaic_sim::tune::{
    tune, Aggregate, Constraints, Evaluate, Objective, Outcome, OvershootScope, SearchBox,
    Settings, Violation,
};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Control period of the inline loop, s: 1 ms (5× the paper's) keeps a debug-build run at a few
/// milliseconds; the Oustaloup band edge 1e3 rad/s stays below the Nyquist limit π/T ≈ 3142.
const T: f32 = 1e-3;
/// Simulated time, s, and the MSE window (the paper's eq. 45 uses 1–5 s; 1–3 s here).
const DURATION: f64 = 3.0;
const WINDOW: [f64; 2] = [1.0, 3.0];

/// The 1-D loop: FOAIC with `g`, ideal plant, surface x_e = 0.3 + 0.01 sin(2πt/7), stiffness
/// `k_e`, f_r = 12 N, starting at rest at x_r(0).
fn run_inline(g: &Gains, k_e: f64) -> Outcome {
    let mut cfg = paper::foaic(PaperSurface::Sine);
    cfg.impedance.sample_period = T;
    cfg.estimator.sample_period = T;
    cfg.fopid.sample_period = T;
    (cfg.fopid.kp, cfg.fopid.ki, cfg.fopid.kd) = (g.kp as f32, g.ki as f32, g.kd as f32);
    (cfg.fopid.lambda, cfg.fopid.mu) = (g.lambda as f32, g.mu as f32);
    let Ok(ctl) = Foaic::<5>::new(&cfg) else {
        return Outcome {
            mse: f64::NAN,
            itae: f64::NAN,
            overshoot_pct: f64::NAN,
            contact_overshoot_pct: f64::NAN,
            saturated_fraction: 1.0,
        };
    };
    let f_r = 12.0_f64;
    let steps = (DURATION / f64::from(T)).round() as usize;
    let (mut ts, mut es) = (Vec::with_capacity(steps), Vec::with_capacity(steps));
    let mut saturated = 0usize;
    run_ideal_1d(
        &ctl,
        1.0 / f64::from(T),
        steps,
        |t| {
            (
                0.3 + 0.01 * (2.0 * std::f64::consts::PI * t / 7.0).sin(),
                k_e,
            )
        },
        |_| f_r,
        |s| {
            saturated += usize::from(s.command.status.saturated);
            ts.push(s.t);
            es.push(s.f_e - f_r);
        },
    );
    let win: Vec<f64> = ts
        .iter()
        .zip(&es)
        .filter(|(t, _)| **t >= WINDOW[0] && **t <= WINDOW[1])
        .map(|(_, e)| e * e)
        .collect();
    let mse = win.iter().sum::<f64>() / win.len() as f64;
    let overshoot_pct = es.iter().map(|e| 100.0 * e / f_r).fold(0.0, f64::max);
    let contact_overshoot_pct = ts
        .iter()
        .zip(&es)
        .take_while(|(t, _)| **t < WINDOW[0])
        .map(|(_, e)| 100.0 * e / f_r)
        .fold(0.0, f64::max);
    let saturated_fraction = saturated as f64 / ts.len() as f64;
    Outcome {
        mse,
        itae: itae(&ts, &es),
        overshoot_pct,
        contact_overshoot_pct,
        saturated_fraction,
    }
}

/// Cases of the inline loop at the given stiffnesses, all starting from `baseline`.
struct Inline {
    k_e: Vec<f64>,
    baseline: Gains,
    runs: AtomicUsize,
}

impl Inline {
    fn new(k_e: &[f64], baseline: Gains) -> Self {
        Self {
            k_e: k_e.to_vec(),
            baseline,
            runs: AtomicUsize::new(0),
        }
    }
}

impl Evaluate for Inline {
    fn cases(&self) -> usize {
        self.k_e.len()
    }
    fn case_name(&self, case: usize) -> String {
        format!("inline sine k_e = {}", self.k_e[case])
    }
    fn loop_model(&self, _case: usize) -> LoopModel {
        // run_inline's FOAIC: the paper's impedance and the preset's derivative roll-off.
        LoopModel {
            m: 0.15,
            b: 300.0,
            k: 80.0,
            derivative_rolloff: paper::foaic(PaperSurface::Sine)
                .fopid
                .derivative_rolloff
                .map(f64::from),
        }
    }
    fn stiffness(&self, case: usize) -> f64 {
        self.k_e[case]
    }
    fn baseline(&self, _case: usize) -> Gains {
        self.baseline
    }
    fn run(&self, case: usize, gains: &Gains) -> Result<Outcome> {
        self.runs.fetch_add(1, Ordering::Relaxed);
        Ok(run_inline(gains, self.k_e[case]))
    }
}

/// A deliberately weak gain set: a quarter of the paper's sine kp, a tenth of its ki and kd.
fn detuned() -> Gains {
    Gains {
        kp: 0.225,
        ki: 0.023,
        kd: 0.025,
        lambda: 0.8,
        mu: 0.8,
    }
}

/// A budget of about 60 runs (a second or two in a debug build). Overshoot bound 5 %: this
/// loop's 1 ms period gives more overshoot than the paper's 0.2 ms (the paper's sine gains
/// reach 1.7 % here at 5000 N/m), and the test is about the search, not about the paper's goal.
fn small_budget() -> Settings {
    Settings {
        particles: 8,
        iterations: 4,
        polish_iterations: 10,
        constraints: Constraints {
            max_overshoot_pct: Some(5.0),
            // The whole run: the assertions below bound the peak excess anywhere.
            overshoot_scope: OvershootScope::Run,
            ..Constraints::default()
        },
        ..Settings::default()
    }
}

#[test]
fn tuning_from_detuned_gains_reaches_the_papers_hand_tuning() {
    let eval = Inline::new(&[5000.0], detuned());
    let r = tune(&eval, &small_budget(), None).unwrap();
    let case = &r.cases[0];
    let paper = run_inline(&Gains::paper(PaperSurface::Sine), 5000.0);
    println!(
        "detuned MSE {:.3e}, paper {:.3e}, tuned {:.3e} ({}), overshoot {:.3} %, {} sims, {:?}",
        case.baseline.mse,
        paper.mse,
        case.tuned.mse,
        r.best,
        case.tuned.overshoot_pct,
        r.simulations,
        r.wall_time
    );
    // The bar is the paper's own hand-tuned set on the same loop: an automatic search from a
    // poor start should do at least as well as a human did.
    assert!(
        case.tuned.mse <= paper.mse,
        "tuned {} vs paper {}",
        case.tuned.mse,
        paper.mse
    );
    assert!(case.tuned.mse < case.baseline.mse);
    assert_eq!(case.tuned_violation, None);
    assert!(case.tuned.overshoot_pct <= 5.0 && case.tuned.saturated_fraction <= 0.01);
    // The cost is the MSE relative to the baseline's.
    // 1e-12: the same two runs, repeated (the loop is deterministic); only the division rounds.
    assert!((r.cost - case.tuned.mse / case.baseline.mse).abs() < 1e-12);
    // Bookkeeping: every simulation is counted (unstable candidates are never simulated).
    assert_eq!(r.simulations, eval.runs.load(Ordering::Relaxed));
}

#[test]
fn the_same_seed_gives_the_same_result() {
    let eval = Inline::new(&[5000.0], detuned());
    let s = Settings {
        particles: 4,
        iterations: 2,
        polish_iterations: 0,
        ..Settings::default()
    };
    let a = tune(&eval, &s, None).unwrap();
    let b = tune(&eval, &s, None).unwrap();
    assert_eq!(a.best, b.best);
    assert_eq!(a.cost, b.cost);
}

#[test]
fn several_starts_keep_the_best_swarm() {
    // Three swarms with seeds 1, 2, 3 against each alone: the multi-start result is the best of
    // the three single-seed results (no polish, so nothing else moves the best point).
    let eval = Inline::new(&[5000.0], detuned());
    let single = |seed: u64| Settings {
        particles: 4,
        iterations: 2,
        polish_iterations: 0,
        seed,
        ..Settings::default()
    };
    let alone: Vec<_> = (1..=3)
        .map(|seed| tune(&eval, &single(seed), None).unwrap())
        .collect();
    let multi = tune(
        &eval,
        &Settings {
            starts: 3,
            ..single(1)
        },
        None,
    )
    .unwrap();
    let best = alone.iter().map(|r| r.cost).fold(f64::INFINITY, f64::min);
    assert_eq!(multi.cost, best);
    assert!(alone.iter().any(|r| r.best == multi.best));
    // It ran all three swarms: more simulations than any one start, fewer than the three runs
    // (which each pay the baseline, the hand-tuned candidate and the final run again).
    let total: usize = alone.iter().map(|r| r.simulations).sum();
    assert!(alone.iter().all(|r| multi.simulations > r.simulations));
    assert!(multi.simulations < total);
}

#[test]
fn unstable_candidates_are_rejected_before_simulation() {
    // ki from 1e6 to 2e6: above the critical ki of every (kp, kd, λ, μ) in the box (with the
    // bare derivative the largest in the box is about 6e5, kp = kd = 1, λ = 0.8, μ = 1, see
    // stability_analysis.rs; this loop rolls the derivative off at 100 rad/s, which here lowers
    // the fractional boundaries, e.g. 4.6e4 → 8.0e3 for the paper's plane gains).
    let eval = Inline::new(&[5000.0], detuned());
    let s = Settings {
        search_box: SearchBox {
            ki: (1e6, 2e6),
            kp: (0.1, 1.0),
            kd: (0.01, 1.0),
            ..SearchBox::default()
        },
        particles: 4,
        iterations: 2,
        polish_iterations: 0,
        ..Settings::default()
    };
    let r = tune(&eval, &s, None).unwrap();
    // The baseline gains lie outside this box, so they are only simulated as the reference of
    // the normalization, not offered as a candidate; every candidate (4 particles × 3
    // generations) is rejected unstable without a simulation, and the result is the swarm's
    // best (rejected) point, inside the box.
    assert_eq!(r.found_by, "swarm");
    // Two simulations: the reference and the final re-run of the best gains.
    assert_eq!(eval.runs.load(Ordering::Relaxed), 2);
    assert!(s.search_box.contains(&r.best) && r.cost >= foaic_sim::tune::constraints::INFEASIBLE);
    assert_eq!(r.rejected_unstable, 4 * 3);
}

#[test]
fn robust_mode_worst_case_covers_every_stiffness() {
    let eval = Inline::new(&[2000.0, 20_000.0], detuned());
    // No overshoot bound: at 2000 N/m this 1 ms loop overshoots by 6–9 % at contact whatever
    // the gains in a small budget; this test is about the aggregation.
    let mut s = Settings {
        aggregate: Aggregate::Worst,
        ..small_budget()
    };
    s.constraints.max_overshoot_pct = None;
    let r = tune(&eval, &s, None).unwrap();
    let ratios: Vec<f64> = r.cases.iter().map(|c| c.ratio(Objective::Mse)).collect();
    println!("robust {}: ratios {ratios:?}", r.best);
    // Worst-case aggregate: the cost is the largest of the per-case ratios (1e-12: rounding).
    let worst = ratios.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!((r.cost - worst).abs() < 1e-12);
    assert!(r.cases.iter().all(|c| c.tuned_violation.is_none()));
}

#[test]
fn violations_order_the_penalties() {
    let o = Violation::Overshoot {
        pct: 1.5,
        max: 1.0,
        scope: OvershootScope::Contact,
    }
    .cost();
    let s = Violation::Saturated {
        fraction: 0.5,
        max: 0.01,
    }
    .cost();
    let d = Violation::Diverged.cost();
    let u = Violation::Unstable {
        k_e: 5000.0,
        margin: -0.01,
    }
    .cost();
    assert!(1.0 < o && o < s && s < d && d < u);
    let c = Constraints::default();
    assert_eq!(c.max_overshoot_pct, Some(1.0));
    assert_eq!(c.overshoot_scope, OvershootScope::Contact);
}

#[test]
fn objectives_aggregates_and_itae() {
    // e = 1 on [0, 2]: ITAE = ∫ t dt = 2; the trapezoid rule is exact for the linear t|e|
    // (1e-12: summation round-off of 201 terms).
    let t: Vec<f64> = (0..=200).map(|i| i as f64 * 0.01).collect();
    let e = vec![1.0; t.len()];
    assert!((itae(&t, &e) - 2.0).abs() < 1e-12);
    assert!(itae(&[0.0, 1.0], &[0.0, f64::NAN]).is_nan());
    assert_eq!(Aggregate::Worst.combine(&[0.5, 2.0, 1.0]), 2.0);
    assert_eq!(Aggregate::Mean.combine(&[0.5, 2.0, 0.5]), 1.0);
    assert!(Aggregate::Mean.combine(&[]).is_nan());
    assert_eq!("itae".parse::<Objective>().unwrap(), Objective::Itae);
    assert!("ise".parse::<Objective>().is_err());
}

#[test]
fn search_box_snaps_orders_and_clamps_gains() {
    let b = SearchBox::default();
    let g = b.decode(&[0.0, -1.0, -0.5, 0.537, 0.04]).unwrap();
    // 10^0 = 1, 10^-1 = 0.1; orders to the nearest tenth inside [0.1, 1].
    assert!((g.kp - 1.0).abs() < 1e-12 && (g.ki - 0.1).abs() < 1e-12);
    assert!((g.lambda - 0.5).abs() < 1e-12 && (g.mu - 0.1).abs() < 1e-12);
    let far = b.decode(&[9.0, -9.0, 0.0, 2.0, 0.5]).unwrap();
    assert_eq!((far.kp, far.ki, far.lambda), (b.kp.1, b.ki.0, 1.0));
    assert!(b.decode(&[0.0; 4]).is_none());
    assert!(b.decode(&[f64::NAN, 0.0, 0.0, 0.5, 0.5]).is_none());
    let p = Gains::paper(PaperSurface::Complex);
    let back = b.decode(&b.encode(&p)).unwrap();
    // f32 → f64 paper values survive log10/powf to 1e-6 relative (f32 precision of the preset).
    assert!(
        (back.kp / p.kp - 1.0).abs() < 1e-6 && back.lambda == 0.6000000000000001
            || (back.lambda - 0.6).abs() < 1e-6
    );
    assert!(SearchBox {
        mu: (0.42, 0.48),
        ..b
    }
    .validate()
    .is_err());
    assert!(SearchBox {
        kp: (0.0, 1.0),
        ..b
    }
    .validate()
    .unwrap_err()
    .contains("kp"));
}

/// Two groups of one stiffness each: with per-group (here per-case) optima as normalizers, every
/// tuned ratio is at least 1 up to the search's noise, and the cost is the worst ratio.
#[test]
fn per_case_optimum_normalization_measures_the_distance_to_each_optimum() {
    let eval = Inline::new(&[3000.0, 20_000.0], detuned());
    let mut s = Settings {
        normalization: foaic_sim::tune::Normalization::PerCaseOptimum,
        particles: 4,
        iterations: 2,
        polish_iterations: 4,
        ..small_budget()
    };
    s.constraints.max_overshoot_pct = None;
    let r = tune(&eval, &s, None).unwrap();
    let ratios: Vec<f64> = r
        .cases
        .iter()
        .zip(&r.normalizers)
        .map(|(c, n)| c.tuned.mse / n)
        .collect();
    println!("per-case optimum ratios {ratios:?}, cost {}", r.cost);
    // The robust set is one of the candidates, and each per-case optimum is itself a candidate:
    // no case can do better than its own optimum by more than the polish finds on top of it
    // (0.5: generous, the polish runs only 4 iterations).
    assert!(ratios.iter().all(|q| *q > 0.5));
    let worst = ratios.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    // 1e-12: the same runs repeated; only the division rounds.
    assert!((r.cost - worst).abs() < 1e-12);
    // The normalizers are the optima's scores, not the hand-tuned ones.
    assert!(r
        .cases
        .iter()
        .zip(&r.normalizers)
        .all(|(c, n)| (n / c.baseline.mse - 1.0).abs() > 1e-6));
}

#[test]
fn bounds_parse_and_name_the_key_and_the_problem() {
    let b = SearchBox::default()
        .with_bound("kp=0.05:100")
        .unwrap()
        .with_bound("kd=0.001:10")
        .unwrap()
        .with_bound("mu=1:1")
        .unwrap();
    assert_eq!(
        (b.kp, b.kd, b.mu),
        ((0.05, 100.0), (0.001, 10.0), (1.0, 1.0))
    );
    assert_eq!(b.ki, SearchBox::default().ki);
    assert_eq!(
        b.to_args(),
        "kp=0.05:100 ki=0.01:50 kd=0.001:10 lambda=0.1:1 mu=1:1"
    );
    let d = SearchBox::default();
    for (spec, needles) in [
        ("zeta=1:2", &["zeta", "unknown key"][..]),
        ("kp=5:1", &["kp", "LO must be below HI"][..]),
        ("ki=2:2", &["ki", "LO must be below HI"][..]),
        ("kd=0:1", &["kd", "> 0", "log scale"][..]),
        ("kp=-1:1", &["kp", "> 0"][..]),
        ("lambda=0:1", &["lambda", "(0, 1]"][..]),
        ("mu=0.5:1.5", &["mu", "(0, 1]"][..]),
        ("mu=0.9:0.5", &["mu", "LO must not exceed HI"][..]),
        ("mu=0.42:0.48", &["mu", "multiple of 0.1"][..]),
        ("kp=a:1", &["kp", "`a` is not a finite number"][..]),
        ("kp=inf:1", &["kp", "not a finite number"][..]),
        ("kp1:2", &["KEY=LO:HI"][..]),
        ("kp=1", &["KEY=LO:HI"][..]),
    ] {
        let e = d.with_bound(spec).unwrap_err();
        for n in needles {
            assert!(e.contains(n), "`{spec}`: `{e}` lacks `{n}`");
        }
    }
}

#[test]
fn the_search_stays_inside_a_custom_box() {
    // A box that excludes the baseline (`detuned`: kp 0.225, kd 0.025) and the
    // default box's corners: every candidate the swarm, the hand-tuned start points and the
    // polish could return must lie inside it.
    let eval = Inline::new(&[5000.0], detuned());
    let search_box = SearchBox::default()
        .with_bound("kp=2:4")
        .unwrap()
        .with_bound("kd=0.05:0.2")
        .unwrap()
        .with_bound("lambda=0.7:0.9")
        .unwrap();
    let s = Settings {
        search_box,
        particles: 4,
        iterations: 2,
        polish_iterations: 6,
        ..Settings::default()
    };
    assert!(!search_box.contains(&detuned()));
    let r = tune(&eval, &s, None).unwrap();
    assert!(
        search_box.contains(&r.best),
        "{} outside {search_box:?}",
        r.best
    );
    assert_ne!(r.found_by, "hand-tuned");
}
