//! Binding set-point limits inside the contact loop and the anti-windup that answers them
//! (`foaic::strategy::conditioning`): the four strategies behind the guard with tight `x_d`
//! velocity and acceleration limits, on the paper's 1-D loop with ideal position control (the
//! tool is where the previous command put it) against the plane of Section 5.2.2
//! (`x_e = 0.3` m, `k_e = 5000` N/m, `f_r = 12` N), each with and without its conditioning.
//! The two tables of `ROBUSTNESS.md` ("Binding `x_d` limits, measured": this plane and one ten
//! times stiffer) are generated from the same loop and settings by
//! `cargo run --release -p foaic-sim -- robustness` (`host-sim/src/robustness/limits.rs`);
//! `table_of_binding_limits` prints them here too, with the final errors
//! (`cargo test -p foaic --release --test guard_limits -- --nocapture`).

#![allow(clippy::unwrap_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic::guard::{GuardConfig, Guarded, GuardedState};
use foaic::paper::{self, PaperSurface};
use foaic::safety::ShapingConfig;
use foaic::strategy::{Aic, Applied, Cic, Foaic, Vic};
use foaic::{Command, Sample, Strategy};
use std::cell::Cell;

const T: f64 = paper::SAMPLE_PERIOD as f64;
const X_E: f64 = 0.3;
/// The paper's plane, N/m.
const K_E: f64 = 5000.0;
/// A plane ten times stiffer (the stiffness of `fault-stiffness-jump` after its jump), N/m.
const K_STIFF: f64 = 50000.0;
const F_R: f64 = 12.0;
/// Length of each run, s: the contact transient of every strategy is over within 1 s, so the
/// last second shows what persists.
const DURATION: f64 = 5.0;

/// The binding settings measured, `(v_max m/s, a_max m/s²)`: the velocity limit of ISO
/// 10218-1's reduced speed (0.25 m/s) with a moderate and a low acceleration limit, and a slow
/// arm (0.05 m/s). The preset (1 m/s, 1000 m/s²) does not bind on this loop.
const BINDING: [(f32, f32); 3] = [(0.25, 50.0), (0.25, 2.5), (0.05, 2.5)];

/// A strategy with its conditioning switched off: `command_limited` is the trait's default,
/// which does nothing and says so, so that the guard follows the requests as it did before the
/// anti-windup (for comparison).
#[derive(Debug, Clone, Copy)]
struct Unconditioned<S>(S);

impl<S: Strategy> Strategy for Unconditioned<S> {
    type State = S::State;
    fn step(&self, state: &mut S::State, sample: Sample) -> Command {
        self.0.step(state, sample)
    }
    fn initial_command(&self, f_r: f32) -> Command {
        self.0.initial_command(f_r)
    }
}

/// A strategy that counts the guard's calls of `command_limited` before passing them on.
#[derive(Debug)]
struct Counting<'a, S>(S, &'a Cell<u32>);

impl<S: Strategy> Strategy for Counting<'_, S> {
    type State = S::State;
    fn step(&self, state: &mut S::State, sample: Sample) -> Command {
        self.0.step(state, sample)
    }
    fn initial_command(&self, f_r: f32) -> Command {
        self.0.initial_command(f_r)
    }
    fn command_limited(&self, state: &mut S::State, applied: &Applied) -> f32 {
        self.1.set(self.1.get() + 1);
        self.0.command_limited(state, applied)
    }
}

/// Figures of one run.
#[derive(Debug, Clone, Copy)]
struct Figures {
    /// Peak-to-peak of f_e over the last second, N.
    p2p: f64,
    /// Mean |f_e − f_r| over the run, N.
    mae: f64,
    /// Largest f_e − f_r, % of f_r (0 if f_e never exceeds f_r).
    overshoot: f64,
    /// Largest |f_e − f_r| over the last second, N.
    final_error: f64,
    /// Speed at the first sample in contact, `(x_k − x_{k−1}) / T`, m/s (0 if never).
    contact_speed: f64,
}

/// The guard of the paper's scenarios with shaping `(v_max, a_max)` on `x_d` (or off) and the
/// preset's `f_r` ramp; the retraction's limits brought inside the shaping ones (the guard
/// requires it).
fn guard(limits: Option<(f32, f32)>) -> GuardConfig {
    let mut g = paper::guard();
    if let Some((v, a)) = limits {
        g.shaping = Some(ShapingConfig {
            max_velocity: v,
            max_acceleration: a,
            ..paper::shaping()
        });
        g.retraction.speed = g.retraction.speed.min(v);
        g.retraction.acceleration = g.retraction.acceleration.min(a);
    }
    g
}

/// `DURATION` s of the ideal 1-D loop on a plane of stiffness `k_e` (N/m), from rest at the
/// initial command.
fn run<S: Strategy>(s: &S, k_e: f64) -> Figures {
    run_for(s, k_e, DURATION)
}

/// [`run`] for `duration` s.
fn run_for<S: Strategy>(s: &S, k_e: f64, duration: f64) -> Figures {
    let mut st = S::State::default();
    let mut x = f64::from(s.initial_command(F_R as f32).x_d);
    let (mut x_before, mut contact_speed) = (x, None);
    let n = (duration / T).round() as usize;
    let last_second = n - (1.0 / T).round() as usize;
    let (mut lo, mut hi, mut sum, mut peak, mut fin) = (f64::MAX, f64::MIN, 0.0, 0.0f64, 0.0f64);
    for i in 0..n {
        let f_e = (k_e * (x - X_E)).max(0.0);
        let c = s.step(
            &mut st,
            Sample {
                f_e: f_e as f32,
                x: x as f32,
                f_r: F_R as f32,
            },
        );
        if f_e > 0.0 && contact_speed.is_none() {
            contact_speed = Some((x - x_before) / T);
        }
        x_before = x;
        sum += (f_e - F_R).abs();
        peak = peak.max(f_e - F_R);
        if i >= last_second {
            lo = lo.min(f_e);
            hi = hi.max(f_e);
            fin = fin.max((f_e - F_R).abs());
        }
        x = f64::from(c.x_d);
    }
    Figures {
        p2p: hi - lo,
        mae: sum / n as f64,
        overshoot: 100.0 * peak / F_R,
        final_error: fin,
        contact_speed: contact_speed.unwrap_or(0.0),
    }
}

/// The strategy behind the guard with `limits` on the plane `k_e`, conditioned and not.
fn both<S: Strategy + Copy>(s: S, limits: Option<(f32, f32)>, k_e: f64) -> (Figures, Figures) {
    let g = guard(limits);
    (
        run(&Guarded::new(s, &g).unwrap(), k_e),
        run(&Guarded::new(Unconditioned(s), &g).unwrap(), k_e),
    )
}

/// Runs `check(name, limits, conditioned, unconditioned)` for every strategy and setting on
/// the plane `k_e` (N/m).
fn each(
    limits: &[Option<(f32, f32)>],
    k_e: f64,
    mut check: impl FnMut(&str, Option<(f32, f32)>, Figures, Figures),
) {
    let cic = Cic::new(&paper::cic()).unwrap();
    let aic = Aic::new(&paper::aic()).unwrap();
    let vic = Vic::new(&paper::vic()).unwrap();
    let fo = Foaic::<5>::new(&paper::foaic(PaperSurface::Plane)).unwrap();
    for &lim in limits {
        let (c, u) = both(cic, lim, k_e);
        check("CIC", lim, c, u);
        let (c, u) = both(aic, lim, k_e);
        check("AIC", lim, c, u);
        let (c, u) = both(vic, lim, k_e);
        check("VIC", lim, c, u);
        let (c, u) = both(fo, lim, k_e);
        check("FOAIC", lim, c, u);
    }
}

#[test]
fn table_of_binding_limits() {
    let mut settings = vec![None, Some((1.0, 1000.0))];
    settings.extend(BINDING.iter().copied().map(Some));
    for k_e in [K_E, K_STIFF] {
        println!("plane k_e = {k_e} N/m");
        println!(
            "| strategy | x_d limits | p-p of f_e, last s (N) | MAE (N) | overshoot (%) | \
             final |f_e − f_r| (N) |"
        );
        println!("|---|---|---|---|---|---|");
        each(&settings, k_e, |name, lim, c, u| {
            let l = match lim {
                None => "off".to_string(),
                Some((v, a)) => format!("{v} m/s, {a} m/s²"),
            };
            println!(
                "| {name} | {l} | {:.1e} ({:.2}) | {:.3} ({:.3}) | {:.1} ({:.1}) | {:.1e} ({:.1e}) |",
                c.p2p, u.p2p, c.mae, u.mae, c.overshoot, u.overshoot, c.final_error, u.final_error
            );
        });
    }
    println!("(in brackets: without the conditioning)");
}

/// With binding limits every strategy settles without a sustained oscillation on the paper's
/// plane, and CIC, AIC and VIC also on one ten times stiffer (FOAIC at the paper's gains does
/// not: it oscillates there with and without the conditioning; at gains scaled to the
/// stiffness it settles, `on_a_stiff_plane_foaic_at_scaled_gains_settles_at_binding_limits`); the
/// overshoot is no larger than without the conditioning. Bounds:
/// - peak-to-peak of f_e over the last second ≤ 0.01 N (1e-3 f_r). What is left there is
///   FOAIC's algebraic tail drifting in one direction on 5000 N/m (measured ≤ 3.7e-3 N) and
///   one to three f32 steps of the position (k_e · 2^−25 m: 1.5e-4 N on 5000 N/m, 1.5e-3 N
///   on 50 000 N/m) for the others; the limit cycles without the conditioning are 1.6 N
///   (FOAIC, 5000 N/m) to 47 N (CIC, 50 000 N/m) peak to peak;
/// - the final-second error inside the ±2 % settling band (0.24 N), the band of the settling
///   metric and of the firmware checks;
/// - unconditioned, FOAIC on 5000 N/m and CIC on 50 000 N/m do oscillate (> 1 N peak to
///   peak) at 2.5 m/s², so the comparison shows the conditioning at work, not a loop that
///   never cycles.
#[test]
fn binding_limits_make_no_limit_cycle() {
    let settings: Vec<_> = BINDING.iter().copied().map(Some).collect();
    for k_e in [K_E, K_STIFF] {
        each(&settings, k_e, |name, lim, c, u| {
            if name == "FOAIC" && k_e == K_STIFF {
                return;
            }
            assert!(c.p2p <= 0.01, "{name} {lim:?} {k_e}: {c:?}");
            assert!(c.final_error <= 0.02 * F_R, "{name} {lim:?} {k_e}: {c:?}");
            assert!(
                c.overshoot <= u.overshoot,
                "{name} {lim:?} {k_e}: {c:?} vs {u:?}"
            );
            let cycles = (name == "FOAIC" && k_e == K_E) || (name == "CIC" && k_e == K_STIFF);
            if cycles && lim.is_some_and(|(_, a)| a == 2.5) {
                assert!(u.p2p > 1.0, "{name} {lim:?} {k_e} unconditioned: {u:?}");
            }
        });
    }
}

/// The guard conditions the strategy only when the follower changed the command: never with
/// the preset's limits on this loop (they do not bind, and the traces are the unconditioned
/// ones bit for bit), on many samples with binding ones.
#[test]
fn the_strategy_is_told_only_when_the_command_was_limited() {
    let fo = Foaic::<5>::new(&paper::foaic(PaperSurface::Plane)).unwrap();
    for (lim, binds) in [((1.0, 1000.0), false), ((0.25, 2.5), true)] {
        let calls = Cell::new(0);
        let counted = Guarded::new(Counting(fo, &calls), &guard(Some(lim))).unwrap();
        let a = run(&counted, K_E);
        let b = run(
            &Guarded::new(Unconditioned(fo), &guard(Some(lim))).unwrap(),
            K_E,
        );
        if binds {
            assert!(calls.get() > 100, "{lim:?}: {} calls", calls.get());
        } else {
            assert_eq!(calls.get(), 0, "{lim:?}");
            assert_eq!(a.mae.to_bits(), b.mae.to_bits());
        }
    }
}

/// A sample in free space short of the plane (`f_e = 0`) with `f_r` = 30 N: the impedance
/// drives the command toward the surface at about `Δf/b` = 0.1 m/s.
const APPROACH: Sample = Sample {
    f_e: 0.0,
    x: 0.29,
    f_r: 30.0,
};

/// After `command_limited` the strategy's next command continues from the applied one: the
/// next request moves from the applied `x_d` as the unconditioned twin's moves from its own
/// request, for a cut of half the command's last step and one of 1 mm. Tolerance 1.2e-7 m,
/// four f32 steps of the position at 0.3 m (2^−25 m each): the roundings of `x_r + Δx` in the
/// two requests compared and of the re-based `Δx`; the input that C3/C4 drop changes `u` by
/// ki·Δf·T-sized amounts (FOAIC: 0.1 · 30 N · 2e-4 s), which move `x_d` by under 1e-10 m
/// through `Γ₁` (≈ 1.2e-7 m/N).
fn conditioning_keeps_the_command_continuous<S: Strategy>(name: &str, s: &S) {
    for big in [false, true] {
        let mut st = S::State::default();
        let mut last = s.initial_command(APPROACH.f_r);
        for _ in 0..200 {
            last = s.step(&mut st, APPROACH);
        }
        let c = s.step(&mut st, APPROACH);
        let step = c.x_d - last.x_d;
        assert!(
            step > 1e-6,
            "{name}: the command moves ({step:e} m per sample)"
        );
        let applied = Applied {
            requested: c,
            x_d: c.x_d + if big { -1e-3 } else { -0.5 * step },
        };
        // The cut as the strategy sees it, after the rounding of `x_d` (an f32 at 0.29 m).
        let cut = applied.cut();
        let mut twin = st.clone();
        let shift = s.command_limited(&mut st, &applied);
        assert_eq!(shift, cut, "{name}: the whole cut is taken");
        let next = s.step(&mut st, APPROACH);
        let next_twin = s.step(&mut twin, APPROACH);
        let moved = f64::from(next.x_d) - (f64::from(c.x_d) + f64::from(shift));
        let moved_twin = f64::from(next_twin.x_d) - f64::from(c.x_d);
        assert!(
            (moved - moved_twin).abs() <= 1.2e-7,
            "{name}, cut {cut:e} m: conditioned moved {moved:e} m, twin {moved_twin:e} m"
        );
    }
}

#[test]
fn conditioning_keeps_x_d_continuous() {
    conditioning_keeps_the_command_continuous("CIC", &Cic::new(&paper::cic()).unwrap());
    conditioning_keeps_the_command_continuous("AIC", &Aic::new(&paper::aic()).unwrap());
    conditioning_keeps_the_command_continuous("VIC", &Vic::new(&paper::vic()).unwrap());
    let fo = Foaic::<5>::new(&paper::foaic(PaperSurface::Plane)).unwrap();
    conditioning_keeps_the_command_continuous("FOAIC", &fo);
}

/// A retune right after a limited sample is bumpless: FOAIC behind a guard whose limits bind
/// (0.25 m/s, 2.5 m/s²), retuned from the plane's gains to the sine's at a sample where the
/// follower limited the command (at the first contact, where the error changes fast). Bounds:
/// the retuned `u` moves from the last applied one by no more than the unretuned step's own
/// change plus the 0.05 N that `supervision.rs`'s retune test allows on a calm sample (the
/// FOPID folds the output difference into its integral, so the retune itself adds no jump;
/// what is left is each controller's response to one sample's change of the error); `x_d`
/// within 1e-6 m of the unretuned next command (the impedance state is kept).
#[test]
fn retune_after_a_limited_sample_is_bumpless() {
    let g = guard(Some((0.25, 2.5)));
    let plane = Guarded::new(
        Foaic::<5>::new(&paper::foaic(PaperSurface::Plane)).unwrap(),
        &g,
    )
    .unwrap();
    let sine = Guarded::new(
        Foaic::<5>::new(&paper::foaic(PaperSurface::Sine)).unwrap(),
        &g,
    )
    .unwrap();
    let calls = Cell::new(0);
    let counted = Guarded::new(
        Counting(
            Foaic::<5>::new(&paper::foaic(PaperSurface::Plane)).unwrap(),
            &calls,
        ),
        &g,
    )
    .unwrap();
    let mut st = GuardedState::default();
    let mut counted_st = GuardedState::default();
    let mut x = plane.initial_command(F_R as f32).x_d;
    let mut last = Command::default();
    let mut limited_at = None;
    let sample = |x: f32| Sample {
        f_e: ((K_E * (f64::from(x) - X_E)).max(0.0)) as f32,
        x,
        f_r: F_R as f32,
    };
    // Step until a sample in contact that the follower limited (the counting twin runs the
    // same arithmetic and says which).
    for k in 0..10_000 {
        let before = calls.get();
        last = plane.step(&mut st, sample(x));
        counted.step(&mut counted_st, sample(x));
        x = last.x_d;
        if calls.get() > before && last.status.in_contact && k > 100 {
            limited_at = Some(k);
            break;
        }
    }
    assert!(limited_at.is_some(), "no limited sample in contact");
    let mut kept = st.clone();
    plane.retune(&sine, &mut st);
    let retuned = sine.step(&mut st, sample(x));
    let unchanged = plane.step(&mut kept, sample(x));
    println!(
        "retune at sample {limited_at:?}: u {} -> {} (unretuned {}), x_d {} vs {}",
        last.u, retuned.u, unchanged.u, retuned.x_d, unchanged.x_d
    );
    assert!(
        (retuned.u - last.u).abs() <= (unchanged.u - last.u).abs() + 0.05,
        "{} vs {} (unretuned {})",
        retuned.u,
        last.u,
        unchanged.u
    );
    assert!((retuned.x_d - unchanged.x_d).abs() < 1e-6);
}

/// FOAIC at its plane preset with the FOPID gains k_p, k_i, k_d scaled by `scale`.
fn foaic_scaled(scale: f32) -> Foaic<5> {
    let mut c = paper::foaic(PaperSurface::Plane);
    c.fopid.kp *= scale;
    c.fopid.ki *= scale;
    c.fopid.kd *= scale;
    Foaic::<5>::new(&c).unwrap()
}

/// Length of a run on the stiff plane, s: at 2.5 m/s² FOAIC at scaled gains is still settling
/// at 5 s (0.04 N peak to peak over the last second, measured); at 20 s what is left is f32
/// steps of the position.
const STIFF_DURATION: f64 = 20.0;

/// On the plane ten times stiffer, FOAIC at gains scaled by `K_E / K_STIFF` (the force loop's
/// gain the paper tuned on 5000 N/m) settles at every binding setting, where the paper's gains
/// keep a limit cycle. Bounds, as in `binding_limits_make_no_limit_cycle`: ≤ 0.01 N peak to
/// peak over the last second (measured ≤ 4.5e-3 N, three f32 steps of the position, k_e ·
/// 2^−25 m each) and the final-second error inside the ±2 % band; the paper's gains > 1 N peak
/// to peak (measured 6.1 to 59 N), so the comparison shows the scaling at work.
#[test]
fn on_a_stiff_plane_foaic_at_scaled_gains_settles_at_binding_limits() {
    for &lim in &BINDING {
        let g = guard(Some(lim));
        let scaled = run_for(
            &Guarded::new(foaic_scaled((K_E / K_STIFF) as f32), &g).unwrap(),
            K_STIFF,
            STIFF_DURATION,
        );
        assert!(scaled.p2p <= 0.01, "{lim:?}: {scaled:?}");
        assert!(scaled.final_error <= 0.02 * F_R, "{lim:?}: {scaled:?}");
        let paper = run_for(
            &Guarded::new(foaic_scaled(1.0), &g).unwrap(),
            K_STIFF,
            STIFF_DURATION,
        );
        assert!(paper.p2p > 1.0, "{lim:?}: {paper:?}");
    }
}

/// At a binding acceleration limit the contact overshoot is at least the stopping distance's:
/// the follower changes the commanded speed by at most `a_max T` per period T, so a tool that
/// first touches at `v_c` goes on at least `v_c²/(2 a_max) − v_c T` into the surface (the
/// second term is the discrete sum's slack) and f_e peaks at no less than `k_e` times that.
/// Every strategy (and FOAIC at scaled gains) at both 2.5 m/s² settings on 5000 and 50 000
/// N/m, with the anti-windup; the floor itself must be reached (above f_r) on the stiff plane,
/// so that the check is not empty.
#[test]
fn a_binding_acceleration_limit_costs_at_least_the_stopping_distance() {
    let lims: Vec<_> = BINDING
        .iter()
        .copied()
        .filter(|&(_, a)| a == 2.5)
        .map(Some)
        .collect();
    for k_e in [K_E, K_STIFF] {
        let check = |name: &str, lim: Option<(f32, f32)>, c: Figures| {
            let a = f64::from(lim.unwrap().1);
            let v = c.contact_speed;
            let floor = k_e * (v * v / (2.0 * a) - v * T);
            let peak = F_R * (1.0 + c.overshoot / 100.0);
            assert!(
                peak >= floor,
                "{name} {lim:?} {k_e}: peak {peak} N < {floor} N"
            );
            if k_e == K_STIFF {
                assert!(floor > F_R, "{name} {lim:?}: floor {floor} N");
            }
        };
        each(&lims, k_e, |name, lim, c, _| check(name, lim, c));
        for &lim in &lims {
            let g = guard(lim);
            let s = Guarded::new(foaic_scaled((K_E / k_e) as f32), &g).unwrap();
            check("FOAIC scaled", lim, run(&s, k_e));
        }
    }
}
