//! Force-tracking metrics, defined once here and used by `run`, `compare` and the tests.
//!
//! With the tracking error e(t) = f_e(t) − f_r(t) (true contact force minus desired force):
//! - **overshoot %** = max over the run of 100·e(t)/|f_r(t)|, floored at 0 (samples with
//!   f_r = 0 skipped): the peak excess over the desired force, relative to it. With stepped or
//!   varying f_r it is the worst relative excess anywhere, including after each step.
//! - **contact overshoot %** = the same maximum over the samples before the error window opens
//!   (t < t0 of eq. 45's window, 1 s in the paper's scenarios): the overshoot of the contact
//!   transient, which is what the paper calls overshoot ("AIC and VIC exhibit approximately 30 %
//!   to 45 % overshoot during interactions with the environment"; FOAIC "virtually eliminates
//!   overshoot" while its complex-surface MAE is 1.6 % of f_r). Tracking errors inside the
//!   window are what MAE/RMSE/MSE measure. NaN-free: 0 when the window opens at t = 0.
//! - **settling time** = the time after which |e(t)| ≤ 2 % of |f_r(t)| holds to the end of the run
//!   (the last entry into the ±2 % band, python-control's `step_info` convention), measured from
//!   t = 0; NaN if the last sample is outside the band.
//! - **steady-state error** = mean of e(t) over the last 10 % of the run.
//! - **MAE, RMSE, MSE** of e(t) over the error window (default 1–5 s, both ends included), the
//!   paper's eq. 45.
//! - **peak force** = max f_e(t).
//! - **time to first contact** = the first t with f_e(t) > 0; NaN if the tool never touches.
//!
//! Any NaN in f_e makes every metric NaN: a diverged run never looks good.

/// The metrics of one run (see the module documentation for the definitions).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Metrics {
    /// Peak relative excess of f_e over f_r anywhere in the run, %.
    pub overshoot_pct: f64,
    /// Peak relative excess of f_e over f_r before the error window (the contact transient), %.
    pub contact_overshoot_pct: f64,
    /// Last entry into the ±2 % band, s (NaN: not settled).
    pub settling_time_s: f64,
    /// Mean f_e − f_r over the last 10 % of the run, N.
    pub steady_state_error: f64,
    /// Mean absolute error over the window, N (eq. 45).
    pub mae: f64,
    /// Root-mean-square error over the window, N (eq. 45).
    pub rmse: f64,
    /// Mean square error over the window, N² (eq. 45).
    pub mse: f64,
    /// Maximum contact force, N.
    pub peak_force: f64,
    /// First time with f_e > 0, s (NaN: never).
    pub time_to_first_contact_s: f64,
}

/// Relative half-width of the settling band (2 %).
pub const SETTLING_BAND: f64 = 0.02;
/// Fraction of the run, at its end, over which the steady-state error is averaged.
pub const STEADY_STATE_FRACTION: f64 = 0.1;

/// Computes the metrics from equally long slices of time (s, increasing), true contact force
/// f_e (N) and desired force f_r (N), with the eq. 45 window `[t0, t1]` (s).
pub fn compute(t: &[f64], f_e: &[f64], f_r: &[f64], window: [f64; 2]) -> Metrics {
    // (t, f_e, f_r) triples; the shortest slice sets the length. Every pass below re-walks the
    // slices: no copies of a 25 000-sample run are made.
    let samples = || t.iter().zip(f_e).zip(f_r).map(|((&t, &e), &r)| (t, e, r));
    let (Some(first), Some(last)) = (samples().next(), samples().next_back()) else {
        return Metrics::diverged();
    };
    if samples().any(|s| !s.1.is_finite()) {
        return Metrics::diverged();
    }

    let excess = |(_, e, r): (f64, f64, f64)| 100.0 * (e - r) / r.abs();
    let overshoot_pct = samples()
        .filter(|s| s.2 != 0.0)
        .map(excess)
        .fold(0.0_f64, f64::max);
    let contact_overshoot_pct = samples()
        .take_while(|s| s.0 < window[0])
        .filter(|s| s.2 != 0.0)
        .map(excess)
        .fold(0.0_f64, f64::max);

    // The last sample outside the band, then the time of the sample after it.
    let outside = |&(_, e, r): &(f64, f64, f64)| (e - r).abs() > SETTLING_BAND * r.abs();
    let settling_time_s = match samples().rposition(|s| outside(&s)) {
        None => first.0,
        Some(i) => samples().nth(i + 1).map_or(f64::NAN, |s| s.0),
    };

    let ss_from = last.0 - STEADY_STATE_FRACTION * (last.0 - first.0);
    let steady_state_error = mean(samples().filter(|s| s.0 >= ss_from).map(|s| s.1 - s.2));

    let in_window = || {
        samples()
            .filter(|s| s.0 >= window[0] && s.0 <= window[1])
            .map(|s| s.1 - s.2)
    };
    let mae = mean(in_window().map(f64::abs));
    let mse = mean(in_window().map(|e| e * e));
    let rmse = mse.sqrt();

    let peak_force = samples().map(|s| s.1).fold(f64::NEG_INFINITY, f64::max);
    let time_to_first_contact_s = samples().find(|s| s.1 > 0.0).map_or(f64::NAN, |s| s.0);

    Metrics {
        overshoot_pct,
        contact_overshoot_pct,
        settling_time_s,
        steady_state_error,
        mae,
        rmse,
        mse,
        peak_force,
        time_to_first_contact_s,
    }
}

impl Metrics {
    /// The metrics of `summary.csv`, in its column order (`compare::SUMMARY_HEADER` after
    /// plant, scenario and strategy): overshoot %, contact overshoot %, settling time s,
    /// steady-state error N, MAE N, RMSE N, MSE N², peak force N.
    pub fn summary_values(&self) -> [f64; 8] {
        [
            self.overshoot_pct,
            self.contact_overshoot_pct,
            self.settling_time_s,
            self.steady_state_error,
            self.mae,
            self.rmse,
            self.mse,
            self.peak_force,
        ]
    }

    /// Every metric NaN: the run diverged (or was empty).
    const fn diverged() -> Self {
        Self {
            overshoot_pct: f64::NAN,
            contact_overshoot_pct: f64::NAN,
            settling_time_s: f64::NAN,
            steady_state_error: f64::NAN,
            mae: f64::NAN,
            rmse: f64::NAN,
            mse: f64::NAN,
            peak_force: f64::NAN,
            time_to_first_contact_s: f64::NAN,
        }
    }
}

/// Arithmetic mean (summed in order); NaN when there are no values.
fn mean(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = values.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    if n == 0 {
        f64::NAN
    } else {
        sum / n as f64
    }
}
