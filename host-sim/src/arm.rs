//! The two-link planar arm of the paper's eq. 44 in a vertical plane with gravity: closed-form
//! inertia M0(q), Coriolis/centrifugal C0(q, q̇) q̇, gravity G0(q), Jacobian, forward and inverse
//! kinematics, and kinetic energy. All f64, SI units.
//!
//! Frame: the shoulder joint sits at the origin, x is horizontal (the contact axis of the paper,
//! growing into the surface), y points up, gravity acts along −y. q1 is the angle of link 1 from
//! +x, q2 the angle of link 2 relative to link 1 (both counter-clockwise, rad).
//!
//! Model (Spong, Hutchinson & Vidyasagar, *Robot Modeling and Control*, the planar elbow arm):
//! link i has mass m_i, length l_i, centre of mass at l_ci from its joint, inertia I_i about it.
//! ```text
//! M11 = m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 cos q2) + I1 + I2
//! M12 = M21 = m2 (lc2² + l1 lc2 cos q2) + I2,   M22 = m2 lc2² + I2
//! C0 q̇ = [ −h (2 q̇1 q̇2 + q̇2²),  h q̇1² ],      h = m2 l1 lc2 sin q2
//! G0 = [ (m1 lc1 + m2 l1) g cos q1 + m2 lc2 g cos(q1+q2),  m2 lc2 g cos(q1+q2) ]
//! ```
//! The default values ([`ArmParams::lewis`]) are the point-mass two-link arm of Lewis, Dawson &
//! Abdallah, *Robot Manipulator Control: Theory and Practice* (2nd ed., 2004), used in its
//! computed-torque examples: masses m1 = m2 = 1 kg concentrated at the link tips
//! (lc_i = l_i, I_i = 0), a1 = a2 = 1 m, g = 9.8 m/s². Its reach (0 to 2 m) covers the paper's
//! contact axis x ∈ [0.25, 0.6] m on the line y = −1 m used by the simulator, with the elbow
//! between 105° and 120°, far from both singularities (q2 = 0, π).
//!
//! The terms the plant evaluates at every integrator stage (the `_t` methods, [`Trig::near`],
//! [`mul2`]) are generic over [`Lane`]: on `f64` they are the arm of one run, on
//! [`crate::lanes::F64x2`] the same arithmetic for several runs side by side.

use crate::lanes::Lane;

/// Mass and geometry of the arm (SI units: kg, m, kg·m², m/s²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmParams {
    /// Length of link 1, m.
    pub l1: f64,
    /// Length of link 2, m.
    pub l2: f64,
    /// Distance from joint 1 to the centre of mass of link 1, m.
    pub lc1: f64,
    /// Distance from joint 2 to the centre of mass of link 2, m.
    pub lc2: f64,
    /// Mass of link 1, kg.
    pub m1: f64,
    /// Mass of link 2 (with the tool), kg.
    pub m2: f64,
    /// Inertia of link 1 about its centre of mass, kg·m².
    pub i1: f64,
    /// Inertia of link 2 about its centre of mass, kg·m².
    pub i2: f64,
    /// Gravitational acceleration along −y, m/s² (0 disables gravity).
    pub g: f64,
}

impl ArmParams {
    /// The point-mass arm of Lewis, Dawson & Abdallah (2004): m1 = m2 = 1 kg at the tips of
    /// links of 1 m, g = 9.8 m/s².
    pub const fn lewis() -> Self {
        Self {
            l1: 1.0,
            l2: 1.0,
            lc1: 1.0,
            lc2: 1.0,
            m1: 1.0,
            m2: 1.0,
            i1: 0.0,
            i2: 0.0,
            g: 9.8,
        }
    }
}

impl Default for ArmParams {
    fn default() -> Self {
        Self::lewis()
    }
}

/// A 2-vector (joint or Cartesian).
pub type Vec2 = [f64; 2];
/// A 2×2 matrix, row-major.
pub type Mat2 = [[f64; 2]; 2];

/// Solves `a · x = b` for a 2×2 matrix by Cramer's rule; `None` if `a` is singular
/// (|det| below 1e-12 of the squared matrix norm). The reciprocal of the determinant is taken
/// first and multiplied in: in the integrator `a` (the inertia matrix) is known long before `b`
/// (the torques, after the contact force), so the division leaves the dependency chain (one
/// more rounding than dividing each entry: ≤ 1 ulp).
#[inline(always)]
pub fn solve2(a: &Mat2, b: Vec2) -> Option<Vec2> {
    solvable(a).1.then(|| solve2_lanes(a, b, f64::NAN))
}

/// [`solve2`] lane by lane, `singular` in both entries of the lanes where `a` is singular.
#[inline(always)]
pub fn solve2_lanes<T: Lane>(a: &[[T; 2]; 2], b: [T; 2], singular: f64) -> [T; 2] {
    let [[a11, a12], [a21, a22]] = *a;
    let (det, solvable) = solvable(a);
    T::where_else(
        solvable,
        || {
            let inv = T::splat(1.0) / det;
            [
                (b[0] * a22 - a12 * b[1]) * inv,
                (a11 * b[1] - b[0] * a21) * inv,
            ]
        },
        [T::splat(singular); 2],
    )
}

/// The determinant of `a` and, per lane, whether [`solve2`] solves with it.
#[inline(always)]
fn solvable<T: Lane>(a: &[[T; 2]; 2]) -> (T, T::Mask) {
    let [[a11, a12], [a21, a22]] = *a;
    let det = a11 * a22 - a12 * a21;
    // A NaN or infinite entry makes `det` non-finite, so the scale matters only for finite
    // entries, whose magnitudes a plain comparison orders (no NaN handling needed).
    let larger = |x: T, y: T| T::select(x.gt(y), x, y);
    let scale = larger(larger(a11.abs(), a12.abs()), larger(a21.abs(), a22.abs()));
    // Finite and above the bound, in two comparisons (each false for a NaN).
    let size = det.abs();
    let solvable = T::and(
        size.gt(T::splat(1e-12) * scale * scale),
        size.lt(T::splat(f64::INFINITY)),
    );
    (det, solvable)
}

/// `a · v` for a 2×2 matrix.
#[inline(always)]
pub fn mul2<T: Lane>(a: &[[T; 2]; 2], v: [T; 2]) -> [T; 2] {
    [
        a[0][0] * v[0] + a[0][1] * v[1],
        a[1][0] * v[0] + a[1][1] * v[1],
    ]
}

/// `aᵀ · v` for a 2×2 matrix.
pub fn mul2_t(a: &Mat2, v: Vec2) -> Vec2 {
    [
        a[0][0] * v[0] + a[1][0] * v[1],
        a[0][1] * v[0] + a[1][1] * v[1],
    ]
}

/// Sines and cosines of q1, q2 and q1 + q2, computed once per configuration and shared by the
/// kinematics and dynamics terms (the simulator's hot loop evaluates all of them together).
/// The sines of both joints come first, then their cosines: [`Trig::near`] rotates both
/// joints alike, and with this order the compiler loads each pair as one.
/// Generic over [`Lane`] (default `f64`, one configuration).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trig<T = f64> {
    /// sin q1.
    pub s1: T,
    /// sin q2.
    pub s2: T,
    /// cos q1.
    pub c1: T,
    /// cos q2.
    pub c2: T,
    /// sin(q1 + q2).
    pub s12: T,
    /// cos(q1 + q2).
    pub c12: T,
}

impl Trig {
    /// The sines and cosines of configuration `q`.
    pub fn new(q: Vec2) -> Self {
        let (s1, c1) = q[0].sin_cos();
        let (s2, c2) = q[1].sin_cos();
        Self::from_joints(s1, c1, s2, c2)
    }

    /// [`Trig::near`] for the increments the short series do not cover (the lanes of a
    /// multi-lane `near` redone one by one: for those, the short series as well).
    #[inline(always)]
    fn near_lane(&self, base: Vec2, q: Vec2) -> Self {
        let (d1, d2) = (q[0] - base[0], q[1] - base[1]);
        let (a1, a2) = (d1.abs(), d2.abs());
        if (if a1 > a2 { a1 } else { a2 }) <= TINY_ANGLE {
            return self.rotated(tiny_sin_cos(d1), tiny_sin_cos(d2));
        }
        if !(a1 <= SMALL_ANGLE && a2 <= SMALL_ANGLE) {
            return Self::new(q);
        }
        self.rotated(small_sin_cos(d1), small_sin_cos(d2))
    }
}

impl<T: Lane> Trig<T> {
    /// [`Trig::new`] lane by lane.
    #[inline(always)]
    pub fn exact(q: [T; 2]) -> Self {
        let mut out = Self::splat(f64::NAN);
        for i in 0..T::WIDTH {
            out.set_lane(i, Trig::new([q[0].lane(i), q[1].lane(i)]));
        }
        out
    }

    /// `v` in every term and lane.
    #[inline(always)]
    fn splat(v: f64) -> Self {
        let v = T::splat(v);
        Self {
            s1: v,
            s2: v,
            c1: v,
            c2: v,
            s12: v,
            c12: v,
        }
    }

    /// Lane `i`'s terms (NaN for a lane that does not exist).
    #[inline(always)]
    pub fn lane(&self, i: usize) -> Trig {
        Trig {
            s1: self.s1.lane(i),
            s2: self.s2.lane(i),
            c1: self.c1.lane(i),
            c2: self.c2.lane(i),
            s12: self.s12.lane(i),
            c12: self.c12.lane(i),
        }
    }

    /// Sets lane `i`'s terms to `tr`'s.
    #[inline(always)]
    fn set_lane(&mut self, i: usize, tr: Trig) {
        self.s1.set_lane(i, tr.s1);
        self.s2.set_lane(i, tr.s2);
        self.c1.set_lane(i, tr.c1);
        self.c2.set_lane(i, tr.c2);
        self.s12.set_lane(i, tr.s12);
        self.c12.set_lane(i, tr.c12);
    }

    /// Both joints rotated by the sines and cosines of their increments.
    #[inline(always)]
    fn rotated(&self, (sd1, cd1): (T, T), (sd2, cd2): (T, T)) -> Self {
        let rotate = |s: T, c: T, sd: T, cd: T| (s * cd + c * sd, c * cd - s * sd);
        let (s1, c1) = rotate(self.s1, self.c1, sd1, cd1);
        let (s2, c2) = rotate(self.s2, self.c2, sd2, cd2);
        Self::from_joints(s1, c1, s2, c2)
    }

    /// The sines and cosines of configuration `q` from those of a nearby configuration `base`
    /// (this `Trig` is `Trig::new(base)`): each joint is rotated by δ = q − base with sin δ and
    /// cos δ from their Taylor series, exact to rounding for |δ| ≤ [`SMALL_ANGLE`]; farther away
    /// it falls back to [`Trig::new`]. The integrator's stages of one servo sub-step move the joints by
    /// h·q̇ ≈ 1e-4 rad, so they need no `sincos` of their own (the simulator's hottest call).
    /// Agrees with `Trig::new(q)` within a few ulps (test `rotated_trig_matches_sincos`).
    ///
    /// Lane-wise, the common case (every lane's increments within the short series' range,
    /// 1e-4 rad) is computed for all lanes at once; otherwise each lane on its own, as `f64`.
    #[inline(always)]
    pub fn near(&self, base: [T; 2], q: [T; 2]) -> Self {
        let (d1, d2) = (q[0] - base[0], q[1] - base[1]);
        // The integrator's usual case first: both increments below TINY_ANGLE, one test and
        // the short series for both joints (what `small_sin_cos` computes for each of them),
        // straight-line code the compiler pairs across the joints.
        let (a1, a2) = (d1.abs(), d2.abs());
        // The larger magnitude by one comparison. (With a NaN increment the other joint's may
        // pass: that joint's terms are then rotated instead of taken from `sincos`, the NaN
        // joint's are NaN either way, and so are the kinematics and dynamics built on them.)
        if T::all(T::select(a1.gt(a2), a1, a2).le(T::splat(TINY_ANGLE))) {
            return self.rotated(tiny_sin_cos(d1), tiny_sin_cos(d2));
        }
        let mut out = *self;
        for i in 0..T::WIDTH {
            let lane = self.lane(i).near_lane(
                [base[0].lane(i), base[1].lane(i)],
                [q[0].lane(i), q[1].lane(i)],
            );
            out.set_lane(i, lane);
        }
        out
    }

    /// Completes the joint sines and cosines with those of q1 + q2 (angle-sum identities: one
    /// `sincos` fewer).
    #[inline(always)]
    fn from_joints(s1: T, c1: T, s2: T, c2: T) -> Self {
        Self {
            s1,
            c1,
            s2,
            c2,
            s12: s1 * c2 + c1 * s2,
            c12: c1 * c2 - s1 * s2,
        }
    }
}

/// Largest joint increment, rad, that [`Trig::near`] rotates by series instead of calling
/// `sincos`: at 1e-2 the first omitted terms of the long series, δ⁹/9! and δ⁸/8!, are 3e-24 and
/// 2.5e-21, below half an ulp of sin δ and cos δ.
pub const SMALL_ANGLE: f64 = 1e-2;

/// Below this |δ| (rad) the short series suffice: the first omitted terms, δ⁵/120 relative to
/// δ⁴/120 ≤ 8.4e-19 of sin δ and δ⁶/720 ≤ 1.4e-27 of cos δ, are below half an ulp. The
/// integrator's stages of one servo sub-step (h = 50 µs) move the joints by about 1e-4 rad at 2 rad/s.
const TINY_ANGLE: f64 = 1e-4;

const S3: f64 = 1.0 / 6.0;
const S5: f64 = 1.0 / 20.0;
const S7: f64 = 1.0 / 42.0;
const C2: f64 = 0.5;
const C4: f64 = 1.0 / 12.0;
const C6: f64 = 1.0 / 30.0;

/// The short series of [`small_sin_cos`], for |δ| ≤ [`TINY_ANGLE`].
#[inline(always)]
fn tiny_sin_cos<T: Lane>(d: T) -> (T, T) {
    let d2 = d * d;
    let one = T::splat(1.0);
    (
        d * (one - d2 * T::splat(S3)),
        one - d2 * T::splat(C2) * (one - d2 * T::splat(C4)),
    )
}

/// sin δ and cos δ for |δ| ≤ [`SMALL_ANGLE`] by their Taylor series (through δ³ and δ⁴ below
/// [`TINY_ANGLE`], through δ⁷ and δ⁶ above), in Horner form with multiplications by the rounded
/// reciprocals: a division's latency is about three multiplications', and these terms sit on
/// the integrator's dependency chain; rounding 1/6 etc. changes the result by less than an ulp,
/// as the correction terms are below δ²/2 ≤ 5e-5.
#[inline(always)]
fn small_sin_cos(d: f64) -> (f64, f64) {
    if d.abs() <= TINY_ANGLE {
        return tiny_sin_cos(d);
    }
    let d2 = d * d;
    let s = d * (1.0 - d2 * S3 * (1.0 - d2 * S5 * (1.0 - d2 * S7)));
    let c = 1.0 - d2 * C2 * (1.0 - d2 * C4 * (1.0 - d2 * C6));
    (s, c)
}

/// The determinant of the inertia matrix `m` and, per lane, whether it counts as regular: above
/// 1e-12 of the product of the diagonal (one comparison, false for a NaN as well).
#[inline(always)]
fn regular<T: Lane>(m: &[[T; 2]; 2]) -> (T, T::Mask) {
    let [[m11, m12], [_, m22]] = *m;
    let det = m11 * m22 - m12 * m12;
    (det, det.gt(T::splat(1e-12) * m11 * m22))
}

/// The two-link arm: its dynamics (eq. 44) and kinematics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoLinkArm {
    params: ArmParams,
    /// The constant parts of M0, C0 and G0, formed once from `params`.
    dynamics: Dynamics,
}

/// The parameter products of the dynamics terms, formed once by [`TwoLinkArm::new`] instead
/// of at every evaluation (the integrator evaluates M0, C0 q̇ and G0 at every stage).
/// ```text
/// M11 = a + 2 b cos q2,   M12 = d + b cos q2,   M22 = d,   C0 q̇ = b sin q2 · [−(2 q̇1 q̇2 + q̇2²), q̇1²]
/// a = m1 lc1² + m2 (l1² + lc2²) + I1 + I2,   b = m2 l1 lc2,   d = m2 lc2² + I2
/// G0 = [g1 cos q1 + g2 cos(q1+q2), g2 cos(q1+q2)],   g1 = (m1 lc1 + m2 l1) g,   g2 = m2 lc2 g
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
struct Dynamics {
    a: f64,
    b: f64,
    two_b: f64,
    d: f64,
    g1: f64,
    g2: f64,
}

impl Default for TwoLinkArm {
    fn default() -> Self {
        Self::new(ArmParams::default())
    }
}

impl TwoLinkArm {
    /// An arm with the given parameters.
    pub const fn new(params: ArmParams) -> Self {
        let p = &params;
        let b = p.m2 * p.l1 * p.lc2;
        let dynamics = Dynamics {
            a: p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2) + p.i1 + p.i2,
            b,
            two_b: 2.0 * b,
            d: p.m2 * p.lc2 * p.lc2 + p.i2,
            g1: (p.m1 * p.lc1 + p.m2 * p.l1) * p.g,
            g2: p.m2 * p.lc2 * p.g,
        };
        Self { params, dynamics }
    }

    /// Mass and geometry.
    pub const fn params(&self) -> &ArmParams {
        &self.params
    }

    /// True when `other` has the same parameters bit for bit (then every term of the two
    /// arms is the same arithmetic on the same numbers; `TwoLinkArm::new` is the only way
    /// to build one). Cheaper than `==`, which compares the derived products too.
    #[inline]
    pub fn same_bits(&self, other: &Self) -> bool {
        let bits = |p: &ArmParams| {
            [p.l1, p.l2, p.lc1, p.lc2, p.m1, p.m2, p.i1, p.i2, p.g].map(f64::to_bits)
        };
        // Or-ed differences: one test, no early exit (the arms are almost always the same).
        bits(&self.params)
            .into_iter()
            .zip(bits(&other.params))
            .fold(0, |acc, (a, b)| acc | (a ^ b))
            == 0
    }

    /// Inertia matrix M0(q), kg·m².
    pub fn inertia(&self, q: Vec2) -> Mat2 {
        self.inertia_t(&Trig::new(q))
    }

    /// [`Self::inertia`] from precomputed trigonometry.
    #[inline(always)]
    pub fn inertia_t<T: Lane>(&self, tr: &Trig<T>) -> [[T; 2]; 2] {
        let k = &self.dynamics;
        let d = T::splat(k.d);
        let m12 = d + T::splat(k.b) * tr.c2;
        [[T::splat(k.a) + T::splat(k.two_b) * tr.c2, m12], [m12, d]]
    }

    /// Coriolis and centrifugal torques C0(q, q̇) q̇, N·m.
    pub fn coriolis(&self, q: Vec2, qd: Vec2) -> Vec2 {
        self.coriolis_t(&Trig::new(q), qd)
    }

    /// [`Self::coriolis`] from precomputed trigonometry.
    #[inline(always)]
    pub fn coriolis_t<T: Lane>(&self, tr: &Trig<T>, qd: [T; 2]) -> [T; 2] {
        let h = T::splat(self.dynamics.b) * tr.s2;
        [
            -h * (T::splat(2.0) * qd[0] * qd[1] + qd[1] * qd[1]),
            h * qd[0] * qd[0],
        ]
    }

    /// Gravity torques G0(q), N·m.
    pub fn gravity(&self, q: Vec2) -> Vec2 {
        self.gravity_t(&Trig::new(q))
    }

    /// [`Self::gravity`] from precomputed trigonometry.
    #[inline(always)]
    pub fn gravity_t<T: Lane>(&self, tr: &Trig<T>) -> [T; 2] {
        let k = &self.dynamics;
        let g2 = T::splat(k.g2) * tr.c12;
        [T::splat(k.g1) * tr.c1 + g2, g2]
    }

    /// Tool-tip position (x, y), m.
    pub fn forward(&self, q: Vec2) -> Vec2 {
        self.forward_t(&Trig::new(q))
    }

    /// [`Self::forward`] from precomputed trigonometry.
    #[inline(always)]
    pub fn forward_t<T: Lane>(&self, tr: &Trig<T>) -> [T; 2] {
        let (l1, l2) = (T::splat(self.params.l1), T::splat(self.params.l2));
        [l1 * tr.c1 + l2 * tr.c12, l1 * tr.s1 + l2 * tr.s12]
    }

    /// Jacobian ∂(x, y)/∂q, m/rad.
    pub fn jacobian(&self, q: Vec2) -> Mat2 {
        self.jacobian_t(&Trig::new(q))
    }

    /// [`Self::jacobian`] from precomputed trigonometry.
    #[inline(always)]
    pub fn jacobian_t<T: Lane>(&self, tr: &Trig<T>) -> [[T; 2]; 2] {
        let (l1, l2) = (T::splat(self.params.l1), T::splat(self.params.l2));
        [
            self.jacobian_row_x_t(tr),
            [l1 * tr.c1 + l2 * tr.c12, l2 * tr.c12],
        ]
    }

    /// The first row of [`Self::jacobian_t`], ∂x/∂q, m/rad: the one the contact force along x
    /// acts through.
    #[inline(always)]
    pub fn jacobian_row_x_t<T: Lane>(&self, tr: &Trig<T>) -> [T; 2] {
        let p = &self.params;
        let (minus_l1, minus_l2) = (T::splat(-p.l1), T::splat(-p.l2));
        [
            minus_l1 * tr.s1 - T::splat(p.l2) * tr.s12,
            minus_l2 * tr.s12,
        ]
    }

    /// The velocity product J̇(q, q̇) q̇, m/s² (the part of the tip acceleration not due to q̈).
    pub fn jacobian_dot_qd(&self, q: Vec2, qd: Vec2) -> Vec2 {
        self.jacobian_dot_qd_t(&Trig::new(q), qd)
    }

    /// [`Self::jacobian_dot_qd`] from precomputed trigonometry.
    #[inline(always)]
    pub fn jacobian_dot_qd_t<T: Lane>(&self, tr: &Trig<T>, qd: [T; 2]) -> [T; 2] {
        let p = &self.params;
        let (minus_l1, l2) = (T::splat(-p.l1), T::splat(p.l2));
        let (s1, c1, s12, c12) = (tr.s1, tr.c1, tr.s12, tr.c12);
        let w1 = qd[0] * qd[0];
        let w12 = (qd[0] + qd[1]) * (qd[0] + qd[1]);
        [
            minus_l1 * c1 * w1 - l2 * c12 * w12,
            minus_l1 * s1 * w1 - l2 * s12 * w12,
        ]
    }

    /// Inverse kinematics of the tip position `p`: the branch with q2 > 0 when `positive_elbow`,
    /// q2 < 0 otherwise. `None` when `p` is out of reach.
    pub fn inverse(&self, p: Vec2, positive_elbow: bool) -> Option<Vec2> {
        let a = &self.params;
        let r2 = p[0] * p[0] + p[1] * p[1];
        let c2 = (r2 - a.l1 * a.l1 - a.l2 * a.l2) / (2.0 * a.l1 * a.l2);
        if !(-1.0..=1.0).contains(&c2) {
            return None;
        }
        let s2 = (1.0 - c2 * c2).sqrt() * if positive_elbow { 1.0 } else { -1.0 };
        let q2 = s2.atan2(c2);
        let q1 = p[1].atan2(p[0]) - (a.l2 * s2).atan2(a.l1 + a.l2 * c2);
        Some([q1, q2])
    }

    /// Kinetic energy ½ q̇ᵀ M0(q) q̇, J.
    pub fn kinetic_energy(&self, q: Vec2, qd: Vec2) -> f64 {
        let mq = mul2(&self.inertia(q), qd);
        0.5 * (qd[0] * mq[0] + qd[1] * mq[1])
    }

    /// Potential energy of gravity relative to y = 0, J.
    pub fn potential_energy(&self, q: Vec2) -> f64 {
        let p = &self.params;
        let y1 = p.lc1 * q[0].sin();
        let y2 = p.l1 * q[0].sin() + p.lc2 * (q[0] + q[1]).sin();
        p.g * (p.m1 * y1 + p.m2 * y2)
    }

    /// Joint accelerations q̈ = M0⁻¹ (τ − C0 q̇ − G0) for the joint torques `tau` (control plus
    /// the external torque Jᵀ F of the contact), rad/s². `None` if M0 is singular (only for
    /// degenerate parameters).
    pub fn forward_dynamics(&self, q: Vec2, qd: Vec2, tau: Vec2) -> Option<Vec2> {
        self.forward_dynamics_t(&Trig::new(q), qd, tau)
    }

    /// [`Self::forward_dynamics`] from precomputed trigonometry. M0 is symmetric and, for
    /// positive masses, positive definite: `None` when its determinant is not above 1e-12 of the
    /// product of its diagonal (degenerate parameters) or not a number.
    #[inline(always)]
    pub fn forward_dynamics_t(&self, tr: &Trig, qd: Vec2, tau: Vec2) -> Option<Vec2> {
        regular(&self.inertia_t(tr))
            .1
            .then(|| self.forward_dynamics_lanes(tr, qd, tau))
    }

    /// [`Self::forward_dynamics_t`] lane by lane, NaN in the lanes where M0 is singular.
    #[inline(always)]
    pub fn forward_dynamics_lanes<T: Lane>(&self, tr: &Trig<T>, qd: [T; 2], tau: [T; 2]) -> [T; 2] {
        let c = self.coriolis_t(tr, qd);
        let g = self.gravity_t(tr);
        let m = self.inertia_t(tr);
        let [[m11, m12], [_, m22]] = m;
        let (det, regular) = regular(&m);
        T::where_else(
            regular,
            || {
                let inv = T::splat(1.0) / det;
                let (b0, b1) = (tau[0] - c[0] - g[0], tau[1] - c[1] - g[1]);
                [(b0 * m22 - m12 * b1) * inv, (m11 * b1 - b0 * m12) * inv]
            },
            [T::splat(f64::NAN); 2],
        )
    }
}
