//! The exact reference of the fractional operators: Grünwald–Letnikov (paper eq. 31) with full
//! memory, in f64, at a fixed step.

/// Grünwald–Letnikov operator `D^α` (eq. 31) with full memory:
/// `D^α f(t_n) ≈ h^−α Σ_{j=0..n} w_j f(t_{n−j})`, `w_0 = 1`, `w_j = w_{j−1} (1 − (α+1)/j)`.
///
/// Negative `α` gives the fractional integral. The sum starts at `t = 0` with the signal
/// taken as zero before it (Riemann–Liouville lower terminal 0), which is what an Oustaloup
/// filter started from rest approximates. First-order accurate in `h`; cost `n` multiply-adds
/// at sample `n` (quadratic over a run).
#[derive(Debug, Clone)]
pub struct GrunwaldLetnikov {
    alpha: f64,
    scale: f64,
    weights: Vec<f64>,
    history: Vec<f64>,
}

impl GrunwaldLetnikov {
    /// An operator of order `alpha` at step `h` (s), with room for `capacity` samples.
    pub fn new(alpha: f64, h: f64, capacity: usize) -> Self {
        let mut weights = Vec::with_capacity(capacity.max(1));
        weights.push(1.0);
        Self {
            alpha,
            scale: h.powf(-alpha),
            weights,
            history: Vec::with_capacity(capacity),
        }
    }

    /// Order `α`.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// Pushes the sample `f(t_n)` and returns `D^α f(t_n)`.
    pub fn push(&mut self, value: f64) -> f64 {
        self.history.push(value);
        let n = self.history.len();
        while self.weights.len() < n {
            let j = self.weights.len() as f64;
            let prev = self.weights.last().copied().unwrap_or(1.0);
            self.weights.push(prev * (1.0 - (self.alpha + 1.0) / j));
        }
        let sum: f64 = self
            .weights
            .iter()
            .zip(self.history.iter().rev())
            .map(|(w, f)| w * f)
            .sum();
        self.scale * sum
    }

    /// `D^α f(t_n)` if the next sample were `value`, without storing it (used to evaluate the
    /// operator inside a step without committing it).
    pub fn peek(&mut self, value: f64) -> f64 {
        let y = self.push(value);
        self.history.pop();
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::f64ref::oracles;

    #[test]
    fn gl_matches_the_analytic_oracles() {
        // h = 1 ms over 2 s: GL is first order, the error at t >= 0.1 s stays below 1 %.
        let h = 1e-3;
        type Oracle = fn(f64, f64) -> f64;
        let cases: [(f64, bool, Oracle); 4] = [
            (-0.5, false, oracles::integral_of_step),
            (-0.5, true, oracles::integral_of_ramp),
            (0.8, true, oracles::derivative_of_ramp),
            (0.5, false, oracles::derivative_of_step),
        ];
        for (alpha, ramp, oracle) in cases {
            let order = alpha.abs();
            let mut op = GrunwaldLetnikov::new(alpha, h, 2001);
            for n in 0..=2000 {
                let t = n as f64 * h;
                let y = op.push(if ramp { t } else { 1.0 });
                if t >= 0.1 {
                    let want = oracle(order, t);
                    assert!(
                        (y - want).abs() <= 1e-2 * want.abs(),
                        "alpha {alpha} t {t}: {y} vs {want}"
                    );
                }
            }
        }
    }
}
