//! The continuous-time closed loop of one strategy on the ideal plant (`x = x_d`), as the
//! right-hand side of an ODE: impedance (eq. 4 / 37), estimator (Section 3.2, eq. 23's sign),
//! reference (eq. 24, or eq. 14 with fixed estimates for CIC), Oustaloup operators as
//! state-space cascades (eq. 32–33), VIC's variable-damping state, and the unilateral contact
//! (eq. 6) in a fixed mode per integration segment.

#![allow(
    clippy::indexing_slicing,
    reason = "state indices are the constants DX..ROLL, all below OPS <= ClosedLoop::dimension()"
)]

use anyhow::Result;
use ode_solvers::{DVector, System};

use super::oustaloup::OustaloupContinuous;
use super::problem::{IntegralRealization, Law, ReferenceProblem};

/// Index of `Δx` (m) in the state vector.
pub const DX: usize = 0;
/// Index of `Δẋ` (m/s).
pub const DV: usize = 1;
/// Index of `k̂_e` (N/m).
pub const KE: usize = 2;
/// Index of `x̂_e` (m).
pub const XE: usize = 3;
/// Index of the auxiliary integrator: VIC's `Φ` (m/s), or the split integral's pure integrator
/// (N·s^λ).
pub const AUX: usize = 4;
/// Index of time `τ` (s), integrated as a state (`τ' = 1`): ode_solvers 0.6.2's Dop853 lists
/// the node `c_12` of its 12th stage as 0 instead of 1, so it evaluates explicit time
/// dependence at the wrong instant (measured: `y' = cos 10t` over [0, 1] ends in a spurious
/// stiffness error, and time-varying surfaces ran at 3e-7 s steps). Autonomous, it is exact.
pub const TAU: usize = 5;
/// Index of the derivative roll-off's state (N), when FOAIC has one.
pub const ROLL: usize = 6;
/// First index of the integral operator's cascade states.
pub const OPS: usize = 7;

/// Which piece of each piecewise signal is active in a segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Pieces {
    /// Piece of `x_e`.
    pub x_e: usize,
    /// Piece of `k_e`.
    pub k_e: usize,
    /// Piece of `f_r`.
    pub f_r: usize,
}

/// Everything the loop exposes at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Observation {
    /// Desired force `f_r`, N.
    pub f_r: f64,
    /// Contact force `f_e`, N (with the segment's contact mode).
    pub f_e: f64,
    /// Commanded (= actual, ideal plant) position `x_d = x_r + Δx`, m.
    pub x_d: f64,
    /// Reference `x_r`, m.
    pub x_r: f64,
    /// Surface position `x_e(t)`, m.
    pub x_e: f64,
    /// `k̂_e`, N/m.
    pub k_e_hat: f64,
    /// `x̂_e`, m.
    pub x_e_hat: f64,
    /// Impedance input `u`, N.
    pub u: f64,
    /// Rate of the impedance correction `Δẋ`, m/s.
    pub dx_rate: f64,
}

/// The continuous closed loop of one [`ReferenceProblem`].
#[derive(Debug, Clone)]
pub struct ClosedLoop {
    problem: ReferenceProblem,
    /// Effective impedance stiffness (0 for VIC).
    k: f64,
    integral: Option<OustaloupContinuous>,
    derivative: Option<OustaloupContinuous>,
}

impl ClosedLoop {
    /// Builds the loop (designs the Oustaloup operators for FOAIC).
    ///
    /// # Errors
    /// An invalid Oustaloup design.
    pub fn new(problem: ReferenceProblem) -> Result<Self> {
        let (integral, derivative) = match problem.law {
            Law::Foaic {
                gains,
                band,
                integral,
                ..
            } => {
                let order = match integral {
                    IntegralRealization::Literal => -gains.lambda,
                    IntegralRealization::Split => 1.0 - gains.lambda,
                };
                (
                    Some(OustaloupContinuous::new(order, band)?),
                    Some(OustaloupContinuous::new(gains.mu, band)?),
                )
            }
            _ => (None, None),
        };
        let k = match problem.law {
            Law::Vic { .. } => 0.0,
            _ => problem.impedance.k,
        };
        Ok(Self {
            problem,
            k,
            integral,
            derivative,
        })
    }

    /// The problem this loop solves.
    pub fn problem(&self) -> &ReferenceProblem {
        &self.problem
    }

    /// Length of the state vector.
    pub fn dimension(&self) -> usize {
        OPS + self
            .integral
            .as_ref()
            .map_or(0, OustaloupContinuous::states)
            + self
                .derivative
                .as_ref()
                .map_or(0, OustaloupContinuous::states)
    }

    /// The state at t = 0: at rest at `x(0)` (default `x_r(0)`), estimates at their initial
    /// values, operators from rest.
    pub fn initial_state(&self) -> DVector<f64> {
        let mut y = DVector::zeros(self.dimension());
        let est = self.problem.estimator;
        y[KE] = est.k_e0;
        y[XE] = est.x_e0;
        if let Some(x0) = self.problem.x0 {
            let x_r0 = est.x_e0 + self.problem.f_r.at(0.0) / est.k_e0;
            y[DX] = x0 - x_r0;
        }
        y
    }

    /// The pieces of the signals active at `t` (right-continuous).
    pub fn pieces_at(&self, t: f64) -> Pieces {
        Pieces {
            x_e: self.problem.x_e.piece(t),
            k_e: self.problem.k_e.piece(t),
            f_r: self.problem.f_r.piece(t),
        }
    }

    /// Signed distance into the surface `x − x_e(t)`, m: contact while > 0.
    pub fn penetration(&self, t: f64, y: &DVector<f64>, pieces: Pieces) -> f64 {
        let f_r = self.problem.f_r.on_piece(pieces.f_r, t);
        let x = y[XE] + f_r / y[KE] + y[DX];
        x - self.problem.x_e.on_piece(pieces.x_e, t)
    }

    /// Evaluates the loop at `(t, y)` with contact mode `contact`; writes `dy` if given. With
    /// `held`, the controller alone: the measured `f_e`, `x` and the desired `f_r` are the held
    /// sample values instead of the ideal plant's (then `contact` is unused).
    pub fn evaluate(
        &self,
        t: f64,
        y: &DVector<f64>,
        pieces: Pieces,
        contact: bool,
        held: Option<Held>,
        dy: Option<&mut DVector<f64>>,
    ) -> Observation {
        let p = &self.problem;
        let x_e = p.x_e.on_piece(pieces.x_e, t);
        let (k_hat, x_hat) = (y[KE], y[XE]);
        let (f_r, x, f_e) = match held {
            Some(h) => (h.f_r, h.x, h.f_e),
            None => {
                let f_r = p.f_r.on_piece(pieces.f_r, t);
                let k_e = p.k_e.on_piece(pieces.k_e, t);
                let x = x_hat + f_r / k_hat + y[DX];
                (f_r, x, if contact { k_e * (x - x_e) } else { 0.0 })
            }
        };
        let x_r = x_hat + f_r / k_hat;
        let df = f_r - f_e;
        let imp = p.impedance;

        let mut scratch = [0.0; 64];
        let mut roll_rate = 0.0;
        let (u, aux_rate) = match p.law {
            Law::Cic | Law::Aic => (df, 0.0),
            Law::Vic { sigma, period } => (df + imp.b * y[AUX], sigma * df / (imp.b * period)),
            Law::Foaic {
                gains,
                integral,
                derivative_rolloff,
                derivative_on_measurement,
                ..
            } => {
                let ni = self
                    .integral
                    .as_ref()
                    .map_or(0, OustaloupContinuous::states);
                let nd = self
                    .derivative
                    .as_ref()
                    .map_or(0, OustaloupContinuous::states);
                let ys = y.as_slice();
                let wi = ys.get(OPS..OPS + ni).unwrap_or(&[]);
                let wd = ys.get(OPS + ni..OPS + ni + nd).unwrap_or(&[]);
                let (dwi, rest) = scratch.split_at_mut(ni);
                let dwd = rest.get_mut(..nd).unwrap_or(&mut []);
                let op_i = self
                    .integral
                    .as_ref()
                    .map_or(0.0, |op| op.derivative(df, wi, dwi));
                let op_d = self.derivative.as_ref().map_or(0.0, |op| {
                    let d_in = if derivative_on_measurement { -f_e } else { df };
                    op.derivative(d_in, wd, dwd)
                });
                let (int_term, aux_rate) = match integral {
                    IntegralRealization::Literal => (op_i, 0.0),
                    IntegralRealization::Split => (y[AUX], op_i),
                };
                let d_term = match derivative_rolloff {
                    Some(w) => {
                        roll_rate = w * (op_d - y[ROLL]);
                        y[ROLL]
                    }
                    None => op_d,
                };
                (
                    gains.kp * df + gains.ki * int_term + gains.kd * d_term,
                    aux_rate,
                )
            }
        };

        if let Some(dy) = dy {
            dy.fill(0.0);
            dy[DX] = y[DV];
            dy[DV] = (u - imp.b * y[DV] - self.k * y[DX]) / imp.m;
            if p.law.adaptive() {
                let est = p.estimator;
                let err = k_hat * (x - x_hat) - f_e;
                dy[KE] = -est.eta1 * x * err;
                dy[XE] = err / k_hat * (est.eta1 * x * x_hat + est.eta2);
            }
            dy[AUX] = aux_rate;
            dy[TAU] = 1.0;
            dy[ROLL] = roll_rate;
            let n_ops = self.dimension() - OPS;
            for (d, s) in dy
                .as_mut_slice()
                .iter_mut()
                .skip(OPS)
                .zip(scratch.iter().take(n_ops))
            {
                *d = *s;
            }
        }
        Observation {
            f_r,
            f_e,
            x_d: x_r + y[DX],
            x_r,
            x_e,
            k_e_hat: k_hat,
            x_e_hat: x_hat,
            u,
            dx_rate: y[DV],
        }
    }
}

/// One sample's held controller inputs (zero-order hold), for the sampled f64 reference
/// controller of [`crate::f64ref::controller`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Held {
    /// Desired force, N.
    pub f_r: f64,
    /// Measured position, m.
    pub x: f64,
    /// Measured contact force, N.
    pub f_e: f64,
}

/// The controller alone with held inputs, as an `ode_solvers` system.
#[derive(Debug, Clone, Copy)]
pub struct HeldSegment<'a> {
    /// The loop (its controller part is used).
    pub lp: &'a ClosedLoop,
    /// The held inputs.
    pub held: Held,
}

impl System<f64, DVector<f64>> for HeldSegment<'_> {
    fn system(&self, _t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        self.lp.evaluate(
            y[TAU],
            y,
            Pieces::default(),
            false,
            Some(self.held),
            Some(dy),
        );
    }
}

/// One integration segment: the loop with frozen pieces and contact mode, as an
/// `ode_solvers` system. `solout` stops the integrator at the first accepted step whose
/// penetration sign disagrees with the frozen mode (a contact event inside that step).
#[derive(Debug, Clone, Copy)]
pub struct Segment<'a> {
    /// The loop.
    pub lp: &'a ClosedLoop,
    /// Active pieces.
    pub pieces: Pieces,
    /// Frozen contact mode.
    pub contact: bool,
    /// Whether `solout` should stop at a contact event.
    pub stop_at_event: bool,
}

impl Segment<'_> {
    /// Whether the state `(t, y)` is in contact.
    pub fn in_contact(&self, t: f64, y: &DVector<f64>) -> bool {
        self.lp.penetration(t, y, self.pieces) > 0.0
    }
}

impl System<f64, DVector<f64>> for Segment<'_> {
    fn system(&self, _t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        self.lp
            .evaluate(y[TAU], y, self.pieces, self.contact, None, Some(dy));
    }

    fn solout(&mut self, _t: f64, y: &DVector<f64>, _dy: &DVector<f64>) -> bool {
        self.stop_at_event && self.in_contact(y[TAU], y) != self.contact
    }
}
