//! The overload rule: which force is a physical overload (start the protective retraction at
//! once) rather than an implausible reading (reject the sample and hold).
//!
//! | reading `f_e` (after the tare) | verdict |
//! |---|---|
//! | NaN or ±∞ | implausible: [`Rejection::ForceNotFinite`](crate::Rejection) |
//! | jumps by more than `max_force_step` from the last accepted reading, not yet confirmed by the next one | implausible: `ForceJump` (a one-sample spike) |
//! | finite, confirmed, `f_e > threshold(f_r)` | **overload**: retraction starts in this sample |
//! | finite, confirmed, `f_e < −force_limit` | implausible: `ForceOutOfRange` (a contact cannot pull) |
//!
//! `threshold(f_r) = min(absolute, relative · max(f_r, 0) + margin)` with `f_r` the desired
//! force the strategy is given (after the ramp of the set-point shaping). The absolute limit
//! protects the arm and the surface whatever the task; the relative one catches a force many
//! times the one asked for (a surface that moved toward the tool, a person in the way). A
//! reading above `force_limit` that is confirmed is an overload, never a rejection: holding the
//! command would keep pressing. The jump confirmation costs one sample, so an overload that
//! arrives as a jump starts the retraction on the second sample, one that builds up on the
//! first sample above the threshold.

use crate::error::{non_negative, positive, ConfigError};

/// Overload thresholds, N and dimensionless.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct OverloadConfig {
    /// Absolute overload threshold, N (> 0, ≤ the guard's `force_limit`).
    pub absolute: f32,
    /// Threshold relative to the desired force, multiples of `f_r` (≥ 0).
    pub relative: f32,
    /// Margin added to the relative threshold, N (≥ 0), so that a small `f_r` does not make
    /// every contact an overload.
    pub margin: f32,
}

impl OverloadConfig {
    /// Checks the fields (`absolute > 0` and `≤ force_limit`, `relative ≥ 0`, `margin ≥ 0`),
    /// naming the bad one as `overload.absolute`, `overload.relative` or `overload.margin`.
    pub fn validate(&self, force_limit: f32) -> Result<(), ConfigError> {
        let a = positive(self.absolute.into(), "overload.absolute")?;
        if a > f64::from(force_limit) {
            return Err(ConfigError::OutOfRange("overload.absolute"));
        }
        non_negative(self.relative.into(), "overload.relative")?;
        non_negative(self.margin.into(), "overload.margin")?;
        Ok(())
    }

    /// The overload threshold for the desired force `f_r`, N.
    #[inline]
    pub fn threshold(&self, f_r: f32) -> f32 {
        super::smaller(
            self.absolute,
            self.relative * super::larger(f_r, 0.0) + self.margin,
        )
    }

    /// `f > self.threshold(f_r)` (the reading `f`, N, above the threshold for `f_r`), for a
    /// validated configuration, with the relative part selected instead of `max(f_r, 0)`:
    /// for `f_r > 0` the same sum; otherwise `margin` in place of `relative · 0 + margin`,
    /// which equals it (`relative` is finite) but for the sign of a zero margin, and the
    /// compare does not see a zero's sign. The guard's step uses it (one compare-select and
    /// a constant load fewer on the Cortex-M4F).
    #[inline(always)]
    pub(crate) fn exceeded(&self, f: f32, f_r: f32) -> bool {
        let relative = if f_r > 0.0 {
            self.relative * f_r + self.margin
        } else {
            self.margin
        };
        f > super::smaller(self.absolute, relative)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `exceeded` is `f > threshold` for every sign of zero and every side of each bound.
    #[test]
    fn exceeded_is_the_threshold_compare() {
        let zeros_and_more = [0.0, -0.0, 1e-30, 0.5, 4.0, 100.0];
        let forces = [
            f32::NEG_INFINITY,
            -1e30,
            -1.0,
            -0.0,
            0.0,
            1e-30,
            1.0,
            99.999,
            100.0,
            100.001,
            147.9,
            148.0,
            148.1,
            399.9,
            400.0,
            400.1,
            1e30,
            f32::INFINITY,
        ];
        for &relative in &zeros_and_more {
            for &margin in &zeros_and_more {
                let c = OverloadConfig {
                    absolute: 400.0,
                    relative,
                    margin,
                };
                assert!(c.validate(1000.0).is_ok());
                for &f_r in &forces {
                    for &f in &forces {
                        assert_eq!(
                            c.exceeded(f, f_r),
                            f > c.threshold(f_r),
                            "{c:?}, f = {f}, f_r = {f_r}"
                        );
                    }
                }
            }
        }
    }
}
