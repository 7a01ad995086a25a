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
}
