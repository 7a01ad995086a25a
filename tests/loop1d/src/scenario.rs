//! The two 1-D test environments of the firmware checks: a flat surface (`plane-constant`) and
//! a surface oscillating along the contact axis (`sine-constant`), both with a constant desired
//! force.

/// How the surface position `x_e` moves with time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Surface {
    /// `x_e(t) = x_e0`.
    Plane,
    /// `x_e(t) = x_e0 + amplitude · sin(2π t / period)`.
    Sine {
        /// Amplitude along the contact axis, m.
        amplitude: f32,
        /// Period, s.
        period: f32,
    },
}

/// One environment + task of the 1-D loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scenario {
    /// Name as used by the simulator (`plane-constant`, `sine-constant`).
    pub name: &'static str,
    /// Surface motion.
    pub surface: Surface,
    /// Rest position of the surface `x_e0`, m (x grows into the surface).
    pub x_e0: f32,
    /// Surface stiffness `k_e`, N/m.
    pub k_e: f32,
    /// Desired contact force `f_r`, N (constant).
    pub f_r: f32,
}

/// Flat surface at 0.3 m, k_e = 5000 N/m, f_r = 12 N (the paper's Section 4 plane case).
pub const PLANE_CONSTANT: Scenario = Scenario {
    name: "plane-constant",
    surface: Surface::Plane,
    x_e0: 0.3,
    k_e: 5000.0,
    f_r: 12.0,
};

/// Surface `x_e = 0.3 + 0.01 sin(2π t / 7)` m, k_e = 5000 N/m, f_r = 12 N.
pub const SINE_CONSTANT: Scenario = Scenario {
    name: "sine-constant",
    surface: Surface::Sine {
        amplitude: 0.01,
        period: 7.0,
    },
    x_e0: 0.3,
    k_e: 5000.0,
    f_r: 12.0,
};

/// Every scenario the firmware runs, in order.
pub const SCENARIOS: [Scenario; 2] = [PLANE_CONSTANT, SINE_CONSTANT];

impl Scenario {
    /// Surface position at sample `k` (t = k·T), m. Evaluated in f32 with `libm::sinf`, so the
    /// host and every target compute the same bits.
    pub fn x_e(&self, k: u32) -> f32 {
        match self.surface {
            Surface::Plane => self.x_e0,
            Surface::Sine { amplitude, period } => {
                // k < 2^24, so `k as f32` is exact.
                let t = k as f32 * crate::SAMPLE_PERIOD;
                let phase = 2.0 * core::f32::consts::PI / period * t;
                self.x_e0 + amplitude * libm::sinf(phase)
            }
        }
    }

    /// Measured contact force at sample `k` with the tool at `x`, N (eq. 6, unilateral).
    pub fn force(&self, k: u32, x: f32) -> f32 {
        let penetration = x - self.x_e(k);
        if penetration > 0.0 {
            self.k_e * penetration
        } else {
            0.0
        }
    }
}
