//! The paper's parameter sets (Section 5.2), as ready-made configurations, and the values this
//! crate chose where the paper states none. Everything here is plain data: build the
//! strategies with their `new` constructors.
//!
//! Stated by the paper: T = 0.2 ms; m = 0.15, b = 300, k = 80; x̂_e(0) = 0.295 m,
//! k̂_e(0) = 4500 N/m, η1 = 75, η2 = 13; the FOAIC gains per surface ([`fopid`]); CIC with
//! `k_r = 0` on the plane (Section 5.2.2, Fig. 9a).
//!
//! Chosen here (not in the paper), each with its reason:
//! - Oustaloup band [1e-3, 1e3] rad/s, N = 5: FOMCON's defaults.
//! - Impedance safety bounds |Δx| ≤ 0.5 m, |Δẋ| ≤ 1 m/s: small enough to stop a runaway inside a
//!   1 m workspace. They do bind in the paper's scenarios (measured against the unbounded f64
//!   reference, `fixtures/tolerances.toml`): the velocity bound for FOAIC just after the Table 1
//!   steps (the law reaches 1.18 m/s after the position step; 1.17 % of f_r max deviation), and
//!   on the two-link arm in `force-step` it is what keeps FOAIC stable (without it the f64 law and
//!   the f32 core both diverge, 8500 N).
//! - Estimator projection k̂_e ∈ [100, 1e6] N/m, x̂_e ∈ [0, 1] m: the arm's reach along x.
//! - VIC's σ = [`VIC_SIGMA`]; FOPID output limits ±[`FOPID_OUTPUT_LIMIT`] N; a first-order
//!   roll-off of the FOPID's derivative term at [`FOAIC_DERIVATIVE_ROLLOFF`].
//! - Guard and supervision limits in [`guard`], [`overload`], [`retraction`], [`missed`],
//!   [`shaping`], [`tare`], [`FORCE_LOW_PASS`].

use crate::estimator::{EstimatorConfig, EstimatorLaw};
use crate::fopid::FopidConfig;
use crate::guard::GuardConfig;
use crate::impedance::ImpedanceConfig;
use crate::safety::{MissedConfig, OverloadConfig, RetractionConfig, ShapingConfig, TareConfig};
use crate::stability::LoopParameters;
use crate::strategy::{AicConfig, CicConfig, FoaicConfig, VicConfig};

/// Control period of every simulation in the paper, s.
pub const SAMPLE_PERIOD: f32 = 2e-4;

/// VIC damping-adaptation rate σ (per sample). Not stated by the paper. Chosen as the value whose
/// contact overshoot on the sine and complex surfaces (33 %, 33 %, ideal plant, start at x_r(0))
/// is closest to the VIC overshoots the paper quotes (33.4 %, 39.2 %). Measured: no σ ≥ 0
/// reproduces the paper's Table 2–3 VIC rows, which are *worse* than AIC; with σ → 0 VIC tends to
/// AIC with k = 0; once σ moves the MAE out of a 10 % band around σ = 0's, every larger settled
/// σ lowers it (below that, σ = 1e-4 on the complex surface gives 0.2587 N against 0.2577 N at
/// σ = 0; at σ = 1e-3 the sine MAE is 0.014 N against the paper's 0.0994). Must stay below
/// `b T / m` = 0.4.
pub const VIC_SIGMA: f32 = 1e-3;

/// Output limit of the FOPID force law, N: 20× the largest desired force in the paper (100 N
/// in the robustness tests), so it only binds on a fault.
pub const FOPID_OUTPUT_LIMIT: f32 = 2000.0;

/// Corner of the first-order low-pass on the FOPID's derivative term, rad/s. Not in the paper.
/// Measured reasons (ideal plant unless said, `foaic-sim run`):
/// - without it FOAIC diverges on the two-link arm when k_e jumps to 50 000 N/m (the D term's
///   high-frequency gain kd·ω_h^μ ≈ 75 meets the inner position loop's lag); with it the
///   two-link loop settles (steady-state error 0.007 N at 100 rad/s; 300 rad/s still diverges);
/// - it brings the FOAIC rows of Tables 2–3 within 7 % (sine MAE 0.0766 vs the paper's 0.0742;
///   without it 0.0837, 13 % off); complex within 1 % either way;
/// - cost: the contact overshoot on the plane rises from 1.2 % to 4.2 %.
///
/// Values from 50 to 150 rad/s give the same table figures to 0.5 %.
pub const FOAIC_DERIVATIVE_ROLLOFF: f32 = 100.0;

/// The surfaces of Section 5.2.2, each with its own FOAIC gain set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum PaperSurface {
    /// `x_e = 0.3` m (also used by the robustness tests of Table 1).
    Plane,
    /// `x_e = 0.3 + 0.05 t` m.
    Incline,
    /// `x_e = 0.3 + 0.01 sin(2πt/7)` m.
    Sine,
    /// `x_e = 0.3 + 0.015 t sin(πt/2) e^(−t/2)` m.
    Complex,
}

/// The impedance model of Section 5.2.2: m = 0.15, b = 300, k = 80, T = 0.2 ms.
pub fn impedance() -> ImpedanceConfig {
    ImpedanceConfig {
        m: 0.15,
        b: 300.0,
        k: 80.0,
        sample_period: SAMPLE_PERIOD,
        max_displacement: 0.5,
        max_velocity: 1.0,
    }
}

/// The estimator of Section 5.2.2 (η1 = 75, η2 = 13, k̂_e(0) = 4500 N/m, x̂_e(0) = 0.295 m),
/// eq. 23's sign, no contact gating.
pub fn estimator() -> EstimatorConfig {
    EstimatorConfig {
        eta1: 75.0,
        eta2: 13.0,
        k_e_hat0: 4500.0,
        x_e_hat0: 0.295,
        k_e_bounds: (100.0, 1.0e6),
        x_e_bounds: (0.0, 1.0),
        sample_period: SAMPLE_PERIOD,
        contact_threshold: None,
        law: EstimatorLaw::Eq23,
    }
}

/// The FOAIC gains `(kp, ki, kd, λ, μ)` the paper gives for `surface`.
pub fn fopid_gains(surface: PaperSurface) -> (f32, f32, f32, f32, f32) {
    match surface {
        PaperSurface::Plane => (0.85, 0.1, 0.3, 0.5, 0.8),
        PaperSurface::Incline => (0.95, 0.15, 0.3, 0.5, 0.8),
        PaperSurface::Sine => (0.9, 0.23, 0.25, 0.8, 0.8),
        PaperSurface::Complex => (0.96, 0.3, 0.3, 0.6, 0.8),
    }
}

/// The FOPID of `surface` with the crate's defaults for the unstated parts.
pub fn fopid(surface: PaperSurface) -> FopidConfig {
    let (kp, ki, kd, lambda, mu) = fopid_gains(surface);
    let mut c = FopidConfig::paper(kp, ki, kd, lambda, mu, SAMPLE_PERIOD);
    c.output_limits = (-FOPID_OUTPUT_LIMIT, FOPID_OUTPUT_LIMIT);
    c.derivative_rolloff = Some(FOAIC_DERIVATIVE_ROLLOFF);
    c
}

/// CIC: the paper's impedance with `k_r = 0` (Fig. 9a), fixed reference from the initial estimates.
pub fn cic() -> CicConfig {
    let e = estimator();
    CicConfig {
        impedance: ImpedanceConfig {
            k: 0.0,
            ..impedance()
        },
        k_e_hat: e.k_e_hat0,
        x_e_hat: e.x_e_hat0,
    }
}

/// AIC (reconstruction, see [`crate::strategy::Aic`]).
pub fn aic() -> AicConfig {
    AicConfig {
        impedance: impedance(),
        estimator: estimator(),
    }
}

/// VIC (reconstruction of Duan et al. 2018, see [`crate::strategy::Vic`]): `k = 0`, σ = [`VIC_SIGMA`].
pub fn vic() -> VicConfig {
    VicConfig {
        impedance: ImpedanceConfig {
            k: 0.0,
            ..impedance()
        },
        estimator: estimator(),
        sigma: VIC_SIGMA,
        max_adaptive_force: FOPID_OUTPUT_LIMIT,
    }
}

/// FOAIC with the gains of `surface`.
pub fn foaic(surface: PaperSurface) -> FoaicConfig {
    FoaicConfig {
        impedance: impedance(),
        estimator: estimator(),
        fopid: fopid(surface),
    }
}

/// Guard limits for the paper's scenarios: |f_e| ≤ 1000 N; 10 N per sample (a 50 000 N/m
/// surface approached at 1 m/s changes the force by 10 N in 0.2 ms); x ∈ [0, 1] m;
/// f_r ∈ [0, 500] N; faulted after 100 rejected samples (20 ms: longer than the 10 ms NaN
/// burst of the fault tests, short enough that the arm is not driven blind for long); the
/// supervision of [`overload`], [`retraction`] and [`missed`]; shaping, tare and low-pass off,
/// so that the paper's scenarios run exactly as unguarded (`REPRODUCTION.md`). Turn them on
/// with [`shaping`], [`tare`] and [`FORCE_LOW_PASS`].
pub fn guard() -> GuardConfig {
    GuardConfig {
        force_limit: 1000.0,
        max_force_step: 10.0,
        position_bounds: (0.0, 1.0),
        force_ref_bounds: (0.0, 500.0),
        max_rejected: 100,
        sample_period: SAMPLE_PERIOD,
        overload: overload(),
        retraction: retraction(),
        missed: missed(),
        shaping: None,
        tare: None,
        force_low_pass: None,
    }
}

/// Overload threshold `min(400 N, 4 f_r + 100 N)`. Chosen, not in the paper:
/// - above every force of the paper's scenarios and of the fault scenarios that must keep
///   tracking (measured: the largest is the stiffness jump 5000 → 50 000 N/m at 12 N, 120 N
///   for a few samples, under a threshold of 148 N; `force-step` peaks at 156 N at f_r = 100 N
///   on the two-link arm, under 400 N);
/// - 400 N absolute: 40 % of the guard's `force_limit`, a force no task of the paper asks for
///   (its largest f_r is 100 N) and that the scenario `fault-overload` (the surface jumping
///   20 mm toward the tool, 20 000 N/m: 412 N) exceeds at once.
pub fn overload() -> OverloadConfig {
    OverloadConfig {
        absolute: 400.0,
        relative: 4.0,
        margin: 100.0,
    }
}

/// The protective retraction: 0.2 m/s, 2 m/s², released below 1 N held for 20 ms, then 5 mm
/// clearance, at most 50 mm. Chosen, not in the paper:
/// - 0.2 m/s: below the 0.25 m/s reduced speed of ISO 10218-1 for motion near a person;
///   2 m/s² reaches it in 0.1 s (10 mm), so 20 mm of overload depth is left in about 0.15 s;
/// - 1 N: five times the sensor noise (0.2 N rms) of the fault scenarios, so noise alone
///   neither fakes nor prevents a release; 20 ms (100 samples) of it rules out a bounce;
/// - 5 mm clearance: a surface that keeps moving toward the tool at the incline's 0.05 m/s is
///   met again only after 0.1 s;
/// - 50 mm: twice the deepest penetration seen in any run (the 20 mm overload jump plus the
///   force's own few mm), well inside the 1 m workspace.
pub fn retraction() -> RetractionConfig {
    RetractionConfig {
        speed: 0.2,
        acceleration: 2.0,
        release_force: 1.0,
        release_time: 0.02,
        clearance: 0.005,
        max_distance: 0.05,
    }
}

/// Missed samples: coast for the first 4 (0.8 ms: a lost frame or two of a 5 kHz link moves
/// nothing measurable), hold from the 5th, fault at 100 (20 ms, as `max_rejected`). Chosen.
pub fn missed() -> MissedConfig {
    MissedConfig {
        hold_after: 5,
        retract_after: 100,
    }
}

/// Set-point shaping: |ẋ_d| ≤ 1 m/s, |ẍ_d| ≤ 1000 m/s², |ḟ_r| ≤ 100 N/s. Chosen, not in the
/// paper, each measured:
/// - 100 N/s turns the Table 1 step of 50 N into a 0.5 s ramp, which keeps the two-link arm's
///   torques unsaturated and the peak within 1.25 f_r for every strategy on both plants (the
///   generated force-step table of `ROBUSTNESS.md`, checked by `tests/tests/supervision.rs`);
/// - the limits on `x_d` are a guard rail against discontinuous commands, set above what the
///   strategies' commands do in the paper's scenarios (FOAIC at first contact: 0.42 m/s,
///   176 m/s², `tests/loop1d` plane; 1000 m/s² binds only for a few samples at the steps of
///   `stiffness-step` and `position-step`); 1 m/s is the impedance's own velocity bound.
///   Tighter limits are handled: the guard hands a limited command back to the strategy,
///   which conditions its state on it ([`crate::strategy::conditioning`]), so that binding
///   limits slow the loop down instead of making the follower's lag a limit cycle (measured
///   on the ideal 1-D loop and in the paper's scenarios at 0.25 m/s, 2.5 m/s², with and
///   without it: the generated binding-limits tables of `ROBUSTNESS.md`; the bound on the
///   remaining oscillation is asserted by `core/tests/guard_limits.rs`). They
///   are not the preset: with the paper's FOAIC gains a 50 000 N/m contact still oscillates at
///   such limits (gains scaled by 5000 / k_e settle, `ROBUSTNESS.md`), and the paper's
///   metrics were not measured with them;
/// - both must be at least the retraction's (0.2 m/s, 2 m/s²).
pub fn shaping() -> ShapingConfig {
    ShapingConfig {
        max_velocity: 1.0,
        max_acceleration: 1000.0,
        force_rate: 100.0,
    }
}

/// Tare over 500 samples (0.1 s), refused above 0.5 N standard deviation. Chosen: the bias of
/// 500 readings with the fault scenarios' 0.2 N noise is known to 0.2/√500 = 0.009 N (the
/// mean-error goal is 0.05 N); 0.5 N is 2.5 × that noise, well below what a moving contact
/// gives.
pub fn tare() -> TareConfig {
    TareConfig {
        samples: 500,
        max_std: 0.5,
    }
}

/// Corner of the optional force low-pass, rad/s. Chosen: see `ROBUSTNESS.md` for its measured
/// effect with the sensor model's noise.
pub const FORCE_LOW_PASS: f32 = 200.0;

/// The FOAIC loop of `surface` against a surface of stiffness `k_e` (N/m), as the stability
/// checks of eqs. 40–43 take it: the paper's impedance (m, b, k), that surface's FOPID gains and
/// the derivative roll-off of [`fopid`] ([`FOAIC_DERIVATIVE_ROLLOFF`]; set
/// `derivative_rolloff: None` for the paper's bare derivative).
pub fn loop_parameters(surface: PaperSurface, k_e: f64) -> LoopParameters {
    let imp = impedance();
    let (kp, ki, kd, lambda, mu) = fopid_gains(surface);
    LoopParameters {
        m: imp.m.into(),
        b: imp.b.into(),
        k: imp.k.into(),
        k_e,
        kp: kp.into(),
        ki: ki.into(),
        kd: kd.into(),
        lambda: lambda.into(),
        mu: mu.into(),
        derivative_rolloff: Some(FOAIC_DERIVATIVE_ROLLOFF.into()),
    }
}
