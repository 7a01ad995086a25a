//! Lane numbers: the arithmetic of the two-link plant (`crate::arm`, `crate::servo`,
//! `crate::plant`) is written once over the trait [`Lane`], whose instances are `f64` (one
//! run) and [`F64x2`], [`F64x4`] (2 or 4 runs side by side, structure of arrays: each value
//! holds the same quantity of the different runs, so that one operation on it is one packed
//! SSE2 instruction per two runs; over the `wide` crate's vectors, whose code LLVM emits
//! packed, where plain `[f64; L]` arithmetic was only partly vectorised).
//!
//! Every lane-wise operation is the f64 operation applied to each lane on its own, so a lane's
//! result is bit for bit what the same code computes on `f64` for that run alone. Branches
//! become masks: a comparison gives one truth value per lane, [`Lane::select`] picks per lane,
//! and code whose lanes may take another path tests [`Lane::all`] for the common case and
//! redoes the other lanes one by one with the `f64` instance ([`Lane::lanes`]).

use core::ops::{Add, Div, Mul, Neg, Sub};
use wide::{CmpGt, CmpLe, CmpLt};

/// A number of one or several lanes: the f64 arithmetic the plant needs, lane-wise.
pub trait Lane:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// One truth value per lane.
    type Mask: Copy;

    /// How many lanes.
    const WIDTH: usize;

    /// `v` in every lane.
    fn splat(v: f64) -> Self;

    /// |x| per lane.
    fn abs(self) -> Self;

    /// `self <= other` per lane (false for a NaN).
    fn le(self, other: Self) -> Self::Mask;

    /// `self < other` per lane (false for a NaN).
    fn lt(self, other: Self) -> Self::Mask;

    /// `self > other` per lane (false for a NaN).
    fn gt(self, other: Self) -> Self::Mask;

    /// Per lane `yes` where `mask` holds, `no` elsewhere.
    fn select(mask: Self::Mask, yes: Self, no: Self) -> Self;

    /// `v` in every lane of a mask.
    fn mask(v: bool) -> Self::Mask;

    /// Per lane `a && b`.
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;

    /// Per lane `a || b`.
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask;

    /// True when `mask` holds in every lane.
    fn all(mask: Self::Mask) -> bool;

    /// The lanes' values, lane 0 first.
    fn lanes(&self) -> &[f64];

    /// The lanes' values, writable.
    fn lanes_mut(&mut self) -> &mut [f64];

    /// Lane `i` of `mask` (false for a lane that does not exist).
    fn mask_lane(mask: Self::Mask, i: usize) -> bool;

    /// Lane `i` (NaN for a lane that does not exist).
    #[inline(always)]
    fn lane(&self, i: usize) -> f64 {
        self.lanes().get(i).copied().unwrap_or(f64::NAN)
    }

    /// Sets lane `i` to `v` (nothing for a lane that does not exist).
    #[inline(always)]
    fn set_lane(&mut self, i: usize, v: f64) {
        if let Some(x) = self.lanes_mut().get_mut(i) {
            *x = v;
        }
    }

    /// `value()` in the lanes where `mask` holds, `otherwise` in the others. On one lane a
    /// branch: `value` is computed only when needed (as an `Option`'s would be).
    #[inline(always)]
    fn where_else(
        mask: Self::Mask,
        value: impl FnOnce() -> [Self; 2],
        otherwise: [Self; 2],
    ) -> [Self; 2] {
        let v = value();
        if Self::all(mask) {
            return v;
        }
        let [o0, o1] = otherwise;
        [Self::select(mask, v[0], o0), Self::select(mask, v[1], o1)]
    }

    /// Lane `i` set to `f(i)`, for every lane.
    #[inline(always)]
    fn gather(f: impl Fn(usize) -> f64) -> Self {
        let mut out = Self::splat(f64::NAN);
        for i in 0..Self::WIDTH {
            out.set_lane(i, f(i));
        }
        out
    }
}

impl Lane for f64 {
    type Mask = bool;
    const WIDTH: usize = 1;

    #[inline(always)]
    fn splat(v: f64) -> Self {
        v
    }

    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }

    #[inline(always)]
    fn le(self, other: Self) -> bool {
        self <= other
    }

    #[inline(always)]
    fn lt(self, other: Self) -> bool {
        self < other
    }

    #[inline(always)]
    fn gt(self, other: Self) -> bool {
        self > other
    }

    #[inline(always)]
    fn select(mask: bool, yes: Self, no: Self) -> Self {
        if mask {
            yes
        } else {
            no
        }
    }

    #[inline(always)]
    fn mask(v: bool) -> bool {
        v
    }

    #[inline(always)]
    fn and(a: bool, b: bool) -> bool {
        a && b
    }

    #[inline(always)]
    fn or(a: bool, b: bool) -> bool {
        a || b
    }

    #[inline(always)]
    fn all(mask: bool) -> bool {
        mask
    }

    #[inline(always)]
    fn lanes(&self) -> &[f64] {
        core::slice::from_ref(self)
    }

    #[inline(always)]
    fn lanes_mut(&mut self) -> &mut [f64] {
        core::slice::from_mut(self)
    }

    #[inline(always)]
    fn mask_lane(mask: bool, i: usize) -> bool {
        mask && i == 0
    }

    #[inline(always)]
    fn where_else(
        mask: bool,
        value: impl FnOnce() -> [Self; 2],
        otherwise: [Self; 2],
    ) -> [Self; 2] {
        if mask {
            value()
        } else {
            otherwise
        }
    }
}

/// Lane-number types of `$n` lanes over the `wide` vector `$w`, for the lane counts the plant
/// computes side by side. `wide`'s own negation is `0 − x`, which differs from IEEE negation
/// for ±0 and NaN; here it flips the sign bit, as `-x` on f64 does.
macro_rules! lanes_over_wide {
    ($(#[$doc:meta])* $name:ident, $w:ty, $n:literal) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct $name(pub $w);

        impl Add for $name {
            type Output = Self;
            #[inline(always)]
            fn add(self, rhs: Self) -> Self {
                Self(self.0 + rhs.0)
            }
        }

        impl Sub for $name {
            type Output = Self;
            #[inline(always)]
            fn sub(self, rhs: Self) -> Self {
                Self(self.0 - rhs.0)
            }
        }

        impl Mul for $name {
            type Output = Self;
            #[inline(always)]
            fn mul(self, rhs: Self) -> Self {
                Self(self.0 * rhs.0)
            }
        }

        impl Div for $name {
            type Output = Self;
            #[inline(always)]
            fn div(self, rhs: Self) -> Self {
                Self(self.0 / rhs.0)
            }
        }

        impl Neg for $name {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                Self(self.0 ^ <$w>::splat(-0.0))
            }
        }

        impl Lane for $name {
            /// All bits set in a true lane, none in a false one (SSE2's packed comparisons).
            type Mask = $w;
            const WIDTH: usize = $n;

            #[inline(always)]
            fn splat(v: f64) -> Self {
                Self(<$w>::splat(v))
            }

            #[inline(always)]
            fn abs(self) -> Self {
                Self(self.0.abs())
            }

            #[inline(always)]
            fn le(self, other: Self) -> $w {
                self.0.cmp_le(other.0)
            }

            #[inline(always)]
            fn lt(self, other: Self) -> $w {
                self.0.cmp_lt(other.0)
            }

            #[inline(always)]
            fn gt(self, other: Self) -> $w {
                self.0.cmp_gt(other.0)
            }

            #[inline(always)]
            fn select(mask: $w, yes: Self, no: Self) -> Self {
                Self(mask.blend(yes.0, no.0))
            }

            #[inline(always)]
            fn mask(v: bool) -> $w {
                <$w>::splat(if v { f64::from_bits(u64::MAX) } else { 0.0 })
            }

            #[inline(always)]
            fn and(a: $w, b: $w) -> $w {
                a & b
            }

            #[inline(always)]
            fn or(a: $w, b: $w) -> $w {
                a | b
            }

            #[inline(always)]
            fn all(mask: $w) -> bool {
                mask.all()
            }

            #[inline(always)]
            fn lanes(&self) -> &[f64] {
                self.0.as_array_ref()
            }

            #[inline(always)]
            fn lanes_mut(&mut self) -> &mut [f64] {
                self.0.as_array_mut()
            }

            #[inline(always)]
            fn mask_lane(mask: $w, i: usize) -> bool {
                mask.move_mask() & (1 << i) != 0
            }
        }
    };
}

lanes_over_wide!(
    /// Two runs side by side: one SSE2 register per value.
    F64x2,
    wide::f64x2,
    2
);

lanes_over_wide!(
    /// Four runs side by side: two SSE2 registers per value (one with AVX).
    F64x4,
    wide::f64x4,
    4
);
