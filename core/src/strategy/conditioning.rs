//! Anti-windup against binding set-point limits: how a strategy learns the command the guard's
//! shaping actually applied ([`Applied`], [`Strategy::command_limited`](super::Strategy)) and
//! how the four strategies condition their state on it, with the derivation. Not in the paper
//! (it has no limits on `x_d`).
//!
//! # The windup
//!
//! With shaping on, the strategy requests `x_d^req = x_r + Δx` (eq. 3) and the follower of
//! [`crate::safety::motion`] applies `x_d` with `|ẋ_d| ≤ v_max`, `|ẍ_d| ≤ a_max`; the arm
//! follows `x_d`. The impedance model `m Δẍ + b Δẋ + k Δx = u` (eq. 4 / 37) integrates the
//! force error: its slow pole is at `−k/b` (−0.27 rad/s for the paper's k = 80, b = 300; 0 for
//! CIC and VIC, k = 0), its fast one at `−b/m` (−2000 rad/s), so beyond a millisecond
//! `Δẋ ≈ (u − k Δx)/b` and `Δx ≈ ∫ u / b`. While the follower lags, the force lags what the
//! model expects, `Δf = f_r − f_e` stays large, and `Δx` keeps growing past the applied
//! command: `x_d^req − x_d` winds up. When `f_e` reaches `f_r` the stored lead still commands
//! deeper (overshoot), then the same happens the other way: a limit cycle, as measured
//! (`ROBUSTNESS.md`, "Set-point shaping"). FOAIC's fractional integral and VIC's adaptive
//! force `bΦ` wind up alongside.
//!
//! # Conditioning (Hanus, Kinnaert and Henrotte, "Conditioning technique, a general
//! anti-windup and bumpless transfer method", Automatica 23(6), 1987)
//!
//! The controller's state is modified so that its output would have been the applied one.
//! When the follower changed the command (and only then), right after that sample's step:
//!
//! - **C1** `Δx ← Δx + (x_d − x_d^req)`, so that `x_r + Δx = x_d`: eq. 3 holds for the applied
//!   command ([`ImpedanceModel::condition`](crate::impedance::ImpedanceModel::condition)).
//!   The whole cut is taken, also the part that the reference's own motion caused (`x_r`
//!   jumps by millimetres in a few samples when the estimator adapts at a contact). Taking
//!   only the model's own step of that sample and leaving the reference's motion to the
//!   follower was tried and measured worse where it matters: on a 50 000 N/m plane at
//!   0.25 m/s, 2.5 m/s², AIC and VIC then oscillated (71 and 75 N peak to peak) where with
//!   C1 as stated they settle (3e-3 N); on 5000 N/m it gained little (FOAIC at 0.25 m/s,
//!   2.5 m/s²: final error 2.6e-4 against 4.2e-3 N, MAE 0.176 against 0.194 N);
//! - **C2** `Δẋ` is kept. It is the model's velocity *relative to* `x_r`, and the applied
//!   `ẋ_d` fixes only `ẋ_r + Δẋ`; `ẋ_r` over one sample is no guide (at a contact the
//!   estimator moves `x_r` by millimetres in a sample, and C1 has already absorbed that
//!   jump). Setting `Δẋ ← ẋ_d` (the reference taken as still) was tried first and measured
//!   to count the reference's motion twice: in free space, where `x_r` moves at `ẋ_r` while
//!   the estimator adapts, the request became `ẋ_r + (1 − p) ẋ_d + p u/b` with `p =
//!   1 − e^{−bT/m}` = 0.33, whose fixed point `(ẋ_r + p u/b)/p` is three times the model's;
//!   it ran the approach into the velocity limit (AIC at 0.25 m/s, 50 m/s²: overshoot 203 %,
//!   against 23.6 % with C2 as stated and 23.9 % without shaping). Within `m/b` = 0.5 ms the
//!   model's `Δẋ` is `(u − k Δx)/b` whatever it started from;
//! - **C3** FOAIC: conditional integration of the FOPID's fractional integral
//!   ([`crate::fopid::Fopid::command_limited`]): if the integral's last input `ki Δf_n`
//!   pushed `x_d` further the way it was cut (`ki Δf_n · (x_d − x_d^req) < 0`; a positive
//!   `u` raises `x_d`), that input is taken back as if it had been 0. The Oustaloup operator
//!   is linear, so this is exact (its states lose the input's contribution, the split
//!   form's accumulator the output change times `T/2`): the operator then integrates the
//!   error with the limited samples gated out, `D^−λ (ki Δf · [not limited])`, the
//!   fractional form of conditional integration. Gating the split form's *integrand* (the
//!   `s^(1−λ)` filter's output, a half-derivative of the error) instead was tried first and
//!   measured wrong: it keeps the negative half-derivative of a falling error and drops the
//!   positive one of the approach, so the integral went negative while `Δf > 0` (FOAIC at
//!   0.05 m/s, 2.5 m/s²: still 0.22 N below `f_r` after 10 s). An input that pulls back out
//!   of the limit is kept;
//! - **C4** VIC: conditional integration of `bΦ[n+1] = bΦ[n] + σ Δf[n]`: `Δf[n] ← 0` under the
//!   same sign rule;
//! - **C5** the guard takes `x_d^req + s` as the strategy's command, `s` the shift the
//!   strategy returns (the whole cut for the four built-in ones): the follower's last target
//!   and the last good command that a rejected sample holds ([`crate::guard`]; a strategy
//!   that keeps the trait's default returns `s = 0` and is shaped as before).
//!
//! CIC and AIC have no integrator but the impedance model: C1–C2 are all they need.
//!
//! # Why the limit cycle goes
//!
//! After C1 and C5 the next request is `x_d^req = x_d + w T`, `w` the velocity the model
//! commands from the applied state (plus the reference's motion), and the follower's target
//! velocity (its rule, step 1–3) is then exactly `w`: it lands when `|w − ẋ_d| ≤ a_max T` and `|w| ≤ v_max`, otherwise it
//! applies `ẋ_d ← clamp(w, ẋ_d ± a_max T, ±v_max)`. The shaped loop is the unshaped one with
//! its velocity rate- and magnitude-limited, not a loop with a lagging element inside. For
//! AIC in contact, quasi-statically (`t ≫ m/b`), `w ≈ −K e` with `e = x − x*` the distance
//! from the equilibrium and `K = k_e/b` (16.7 s⁻¹ on the plane): a binding acceleration limit
//! gives `ë = −a_max sgn(ė + K e)`, the double integrator under relay feedback of a switching
//! line of positive slope. Its trajectories reach the line and slide along it to `e = 0`
//! once `K² |e| ≤ a_max` (the acceleration the line asks for); it has no periodic orbit. A
//! binding velocity limit only caps `|ė|`. The argument needs the sliding segment to be
//! reached before the loop's other dynamics (the estimator's `x_r`, the one-sample delay of
//! the position loop, FOAIC's FOPID with its lead and fractional memory) matter: with `K`
//! ten times larger on a stiff surface the segment `|e| ≤ a_max/K²` is a hundred times
//! shorter. Measured (`core/tests/guard_limits.rs`, ideal 1-D loop, `f_r` = 12 N): on the
//! paper's 5000 N/m plane no sustained oscillation for any of the four strategies at any of
//! the settings of `ROBUSTNESS.md`; on a 50 000 N/m plane CIC, AIC and VIC settle too, but
//! FOAIC at the paper's gains still oscillates (59 N peak to peak at 0.25 m/s, 50 m/s²; 6 N
//! at 2.5 m/s²). Its force loop's gain is k_e times the FOPID's, ten times the one the paper
//! tuned: with the FOPID gains scaled by 5000 / 50 000 it settles at every setting
//! (≤ 4.5e-3 N peak to peak), and it still needs the conditioning: unconditioned, it cycles
//! at 32–34 N peak to peak at 2.5 m/s².
//!
//! # Bumpless, and what it costs
//!
//! C1 and C5 make the next request start from the applied command, so `x_d` stays
//! continuous with or without limits. A retune keeps the impedance state and folds the
//! FOPID's output difference into its integral ([`crate::strategy::Foaic::retune`]): after a
//! limited sample the next `u` is again the last one applied. The guard calls
//! [`Strategy::command_limited`](super::Strategy::command_limited) out of line and only when
//! the follower did not land on the request
//! ([`Follower::step_landed`](crate::safety::motion::Follower::step_landed)): a step whose
//! limits do not bind tests one flag (measured on the Cortex-M4F: the supervised FOAIC's
//! worst step 585 → 592 instructions, from the register allocation around the call). No
//! state is added; with shaping off, or limits that do not bind, every trace is unchanged
//! bit for bit.

use super::Command;

/// What the guard applied in place of a limited command
/// ([`Strategy::command_limited`](super::Strategy::command_limited)).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Applied {
    /// The strategy's command of that sample as it returned it: `x_d^req = x_r + Δx` (eq. 3),
    /// its `x_r` and its impedance input `u`.
    pub requested: Command,
    /// The position applied in its place (the follower's output), m.
    pub x_d: f32,
}

impl Applied {
    /// `x_d − x_d^req`, m: negative when motion into the surface (growing `x`) was cut.
    #[inline(always)]
    pub fn cut(&self) -> f32 {
        self.x_d - self.requested.x_d
    }
}
