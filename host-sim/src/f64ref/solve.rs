//! The driver of the continuous reference: Dormand–Prince 8(5,3) (`ode_solvers::Dop853`) at a
//! tight tolerance, restarted at every output instant, at every discontinuity of the
//! environment or task, and at every contact switch, which it locates by bisection.

#![allow(
    clippy::indexing_slicing,
    reason = "state indices are the constants DX..ROLL, all below OPS <= ClosedLoop::dimension()"
)]

use anyhow::{anyhow, bail, Result};
use ode_solvers::{DVector, Dop853, OutputType};

use super::model::{ClosedLoop, Observation, Segment, TAU};
use super::problem::ReferenceProblem;

/// Integrator settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// Relative tolerance of Dop853.
    pub rtol: f64,
    /// Absolute tolerance of Dop853 (same units as each state; the states are metres, m/s,
    /// N/m and operator states of order 1e-3…1e3, so this is well below every one's scale).
    pub atol: f64,
    /// Output grid step, s.
    pub output_step: f64,
    /// Width below which the bisection of a contact instant stops, s.
    pub event_resolution: f64,
}

impl Default for SolverSettings {
    /// rtol 1e-10, atol 1e-12, 1 ms grid, events to 1e-12 s. Tightening both tolerances by
    /// two decades changes the force by at most 3e-11 N (measured on sine-constant, AIC and
    /// FOAIC; test `tolerance_is_converged`).
    fn default() -> Self {
        Self {
            rtol: 1e-10,
            atol: 1e-12,
            output_step: 1e-3,
            event_resolution: 1e-12,
        }
    }
}

/// The reference trace on the output grid.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trace {
    /// Time, s.
    pub t: Vec<f64>,
    /// The loop's signals at each time.
    pub samples: Vec<Observation>,
    /// Instants at which the contact mode switched, s.
    pub contact_events: Vec<f64>,
    /// Integrator work over the run.
    pub work: Work,
}

/// Integrator work counters.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Work {
    /// Accepted Dop853 steps.
    pub steps: u64,
    /// Right-hand-side evaluations.
    pub evaluations: u64,
}

impl Trace {
    /// The largest |f_e − f_e'| between this trace and `other` sample by sample, N (over the
    /// shorter of the two).
    pub fn max_force_distance(&self, other: &Self) -> f64 {
        self.samples
            .iter()
            .zip(&other.samples)
            .map(|(a, b)| (a.f_e - b.f_e).abs())
            .fold(0.0, f64::max)
    }

    /// The contact force column, N.
    pub fn f_e(&self) -> Vec<f64> {
        self.samples.iter().map(|s| s.f_e).collect()
    }

    /// The commanded-position column, m.
    pub fn x_d(&self) -> Vec<f64> {
        self.samples.iter().map(|s| s.x_d).collect()
    }
}

/// Solves `problem` with `settings`.
///
/// # Errors
/// An invalid problem (operator design) or an integrator failure (step-size underflow, too
/// many steps, a contact mode chattering more than 1000 times in one output step).
pub fn solve(problem: &ReferenceProblem, settings: SolverSettings) -> Result<Trace> {
    let lp = ClosedLoop::new(problem.clone())?;
    let h = settings.output_step;
    let n_out = (problem.duration / h).round() as usize;
    let breaks = problem.breakpoints();
    let mut y = lp.initial_state();
    y[TAU] = 0.0;
    let mut trace = Trace::default();
    let record = |t: f64, y: &DVector<f64>, trace: &mut Trace| {
        let pieces = lp.pieces_at(t);
        let contact = lp.penetration(t, y, pieces) > 0.0;
        trace.t.push(t);
        trace
            .samples
            .push(lp.evaluate(t, y, pieces, contact, None, None));
    };
    record(0.0, &y, &mut trace);
    for k in 0..n_out {
        let t0 = k as f64 * h;
        let t1 = (k + 1) as f64 * h;
        // Sub-intervals split at the discontinuities inside (t0, t1].
        let mut cuts: Vec<f64> = breaks
            .iter()
            .copied()
            .filter(|b| *b > t0 && *b < t1)
            .collect();
        cuts.push(t1);
        let mut a = t0;
        for b in cuts {
            y = integrate_smooth(&lp, a, b, y, settings, &mut trace)?;
            a = b;
        }
        record(t1, &y, &mut trace);
    }
    Ok(trace)
}

/// Integrates from `t0` to `t1` where every signal is smooth, locating contact switches.
fn integrate_smooth(
    lp: &ClosedLoop,
    t0: f64,
    t1: f64,
    y0: DVector<f64>,
    settings: SolverSettings,
    trace: &mut Trace,
) -> Result<DVector<f64>> {
    let pieces = lp.pieces_at(t0);
    let mut seg = Segment {
        lp,
        pieces,
        contact: false,
        stop_at_event: true,
    };
    let (mut t, mut y) = (t0, y0);
    seg.contact = seg.in_contact(t, &y);
    for _ in 0..1000 {
        if t1 - t <= settings.event_resolution {
            return Ok(y);
        }
        let (ts, ys) = run(seg, t, t1, y.clone(), settings, &mut trace.work)?;
        let (tb, yb) = ts
            .last()
            .copied()
            .zip(ys.last().cloned())
            .ok_or_else(|| anyhow!("integrator returned no point on [{t}, {t1}]"))?;
        if seg.in_contact(tb, &yb) == seg.contact {
            let mut yb = yb;
            yb[TAU] = t1;
            return Ok(yb);
        }
        // The switch lies inside the last accepted step: bisect it with the mode frozen.
        let n = ts.len();
        let (mut ta, mut ya) = match (ts.get(n.wrapping_sub(2)), ys.get(n.wrapping_sub(2))) {
            (Some(ta), Some(ya)) => (*ta, ya.clone()),
            _ => bail!("contact switch at the first point of a segment at t = {t}"),
        };
        let (mut tb, mut yb) = (tb, yb);
        let frozen = Segment {
            stop_at_event: false,
            ..seg
        };
        while tb - ta > settings.event_resolution {
            let tm = 0.5 * (ta + tb);
            let (_, ym) = run(frozen, ta, tm, ya.clone(), settings, &mut trace.work)?;
            let ym = ym
                .last()
                .cloned()
                .ok_or_else(|| anyhow!("integrator returned no point at {tm}"))?;
            if seg.in_contact(tm, &ym) == seg.contact {
                (ta, ya) = (tm, ym);
            } else {
                (tb, yb) = (tm, ym);
            }
        }
        trace.contact_events.push(tb);
        t = tb;
        y = yb;
        seg.contact = !seg.contact;
    }
    bail!("contact mode chattered more than 1000 times in [{t0}, {t1}]")
}

/// One Dop853 run from `(t0, y0)` to `t1`, every accepted step kept.
fn run(
    seg: Segment<'_>,
    t0: f64,
    t1: f64,
    y0: DVector<f64>,
    settings: SolverSettings,
    work: &mut Work,
) -> Result<(Vec<f64>, Vec<DVector<f64>>)> {
    // Stiffness detection is switched off (n_stiff = u32::MAX): FOAIC's derivative
    // feedthrough puts closed-loop eigenvalues near |λ| ≈ 2e3 rad/s, which caps the step of an
    // explicit method near 3 ms once the solution is smooth. That is a cost, not an accuracy
    // problem: the error control still rejects every step that is too large.
    let mut solver = Dop853::from_param(
        seg,
        t0,
        t1,
        t1 - t0,
        y0,
        settings.rtol,
        settings.atol,
        0.9,
        0.0,
        0.333,
        6.0,
        t1 - t0,
        0.0,
        100_000,
        u32::MAX,
        OutputType::Sparse,
    );
    let stats = solver
        .integrate()
        .map_err(|e| anyhow!("Dop853 on [{t0}, {t1}]: {e}"))?;
    work.steps += u64::from(stats.accepted_steps);
    work.evaluations += u64::from(stats.num_eval);
    Ok((solver.x_out().clone(), solver.y_out().clone()))
}
