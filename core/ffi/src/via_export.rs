//! FOAIC inside the guarded and Cartesian objects, stepped through the exported plain step.
//!
//! The core's FOAIC step is large, and the compiler inlines it into a caller only where it
//! has a single call site. The instruction budget of the C call (`foaic_foaic_step` at most
//! 5 % above the Rust firmware's step) needs it inlined there, so the guarded and Cartesian
//! objects do not call the core's step themselves: they hold each FOAIC (and its state) in the
//! layout of the C object (tag word, then the value) and step it by calling
//! `foaic_foaic_step` / `foaic_foaic_meas_step`, the one call site. The command comes back
//! through uninitialised storage and is read as the core's `Command` without mapping the
//! status back (a bare strategy's command has no rejection and no mode: [`unguarded`]). Every
//! other method of `Strategy` (the initial command and state, `missed`, the anti-windup
//! `command_limited`, `FINITE_WHEN_X_D_IS`) is the wrapped FOAIC's: a default method left
//! unforwarded here would silently change what the guard does.
//!
//! The same holds one level up: `Guarded<FoaicViaExport>`'s step is inlined into
//! `foaic_foaic_guarded_step` only if that is its one caller, so the guarded Cartesian objects
//! hold their axes as `Guarded<FoaicAxisViaExport>`, the same FOAIC in the same layout under a
//! type of its own ([`FromAxis`] builds it from the single-axis object).
//!
//! Measured on the Cortex-M4F and not kept (BENCHMARKS.md): one out-of-line instance of the
//! step after the C call's tests, tail-called by `foaic_foaic_step` and called by the guard
//! without the tests (the guarded step 15 instructions cheaper, the plain one 1 over its
//! budget); the core's step called directly by the guard (not inlined anywhere then: the
//! plain step 354).
#![allow(unsafe_code)]

use crate::controllers::{foaic_foaic_meas_step, foaic_foaic_step};
use crate::error::FoaicError;
use crate::objects::{FoaicFoaic, FoaicFoaicMeas, FoaicFoaicMeasState, FoaicFoaicState};
use crate::ops::FromAxis;
use crate::sample::FoaicCommand;
use crate::status::{FoaicMode, FoaicRejection};
use crate::storage::{layout_matches, Object};
use core::mem::{align_of, size_of, MaybeUninit};
use foaic::guard::Guarded;
use foaic::strategy::{Applied, Foaic, FoaicOnMeasurement};
use foaic::{Command, Sample, Status, Strategy};

/// The command of a plain FOAIC step as the core's type: the five values and the two flags.
/// A bare strategy's status never holds a rejection or a supervisor mode (only the guard sets
/// them, on its own command), so those are `None` without being read back.
#[inline(always)]
fn unguarded(c: &FoaicCommand) -> Command {
    debug_assert!(
        c.status.rejection == FoaicRejection::None && c.status.mode == FoaicMode::Unguarded
    );
    Command {
        x_d: c.x_d,
        x_r: c.x_r,
        k_e_hat: c.k_e_hat,
        x_e_hat: c.x_e_hat,
        u: c.u,
        status: Status {
            in_contact: c.status.in_contact,
            saturated: c.status.saturated,
            rejected: None,
            mode: None,
        },
    }
}

macro_rules! via_export {
    ($name:ident, $state:ident, $obj:ty, $state_obj:ty, $step:ident, $doc:literal) => {
        #[doc = $doc]
        #[repr(C)]
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct $name {
            tag: u32,
            /// The controller.
            pub(crate) value: <$obj as Object>::Value,
        }

        /// State of the controller of the same name, in the layout of its C state object.
        #[repr(C)]
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct $state {
            tag: u32,
            /// The state.
            pub(crate) value: <$state_obj as Object>::Value,
        }

        // The layouts are those of the C objects, which the exported step checks.
        const _: () = assert!(
            size_of::<$name>() == size_of::<$obj>()
                && align_of::<$name>() <= align_of::<$obj>()
                && size_of::<$state>() == size_of::<$state_obj>()
                && align_of::<$state>() <= align_of::<$state_obj>()
                && layout_matches::<$obj>(size_of::<$obj>(), align_of::<$obj>())
        );

        impl Default for $state {
            fn default() -> Self {
                Self {
                    tag: <$state_obj as Object>::TAG,
                    value: Default::default(),
                }
            }
        }

        impl From<<$obj as Object>::Value> for $name {
            fn from(value: <$obj as Object>::Value) -> Self {
                Self {
                    tag: <$obj as Object>::TAG,
                    value,
                }
            }
        }

        impl Strategy for $name {
            type State = $state;

            // The command is the wrapped FOAIC's (a failed call, impossible on these objects,
            // leaves the all-zero default command, finite too).
            const FINITE_WHEN_X_D_IS: bool =
                <<$obj as Object>::Value as Strategy>::FINITE_WHEN_X_D_IS;

            #[inline(always)]
            fn step(&self, state: &mut $state, sample: Sample) -> Command {
                let mut out = MaybeUninit::<FoaicCommand>::uninit();
                // SAFETY: `self` and `state` have the layout of constructed C objects of the
                // step's types (const assertion above; tags set by `from` and `default`),
                // are valid, aligned and do not overlap `out`, which is writable: the tests
                // of the exported step pass on them, so it returns `OK` (not read).
                let _ = unsafe {
                    $step(
                        core::ptr::from_ref(self).cast::<$obj>(),
                        core::ptr::from_mut(state).cast::<$state_obj>(),
                        sample.into(),
                        out.as_mut_ptr(),
                    )
                };
                // SAFETY: the step wrote every field (`FoaicCommand::write_to`: the floats,
                // the status's flag bytes as one word of valid `bool`/enum bytes, the mode).
                unguarded(unsafe { out.assume_init_ref() })
            }

            fn initial_command(&self, f_r: f32) -> Command {
                self.value.initial_command(f_r)
            }

            fn initial_state(&self, f_r: f32) -> $state {
                $state {
                    tag: <$state_obj as Object>::TAG,
                    value: self.value.initial_state(f_r),
                }
            }

            fn missed(&self, state: &mut $state) -> Option<Command> {
                self.value.missed(&mut state.value)
            }

            // The guard's set-point shaping limited the last command: the wrapped FOAIC
            // re-bases its state on the applied one (anti-windup, the core's
            // `strategy::conditioning`). Out of the step's path, so called directly.
            fn command_limited(&self, state: &mut $state, applied: &Applied) -> f32 {
                self.value.command_limited(&mut state.value, applied)
            }
        }
    };
}

via_export!(
    FoaicViaExport,
    FoaicViaExportState,
    FoaicFoaic,
    FoaicFoaicState,
    foaic_foaic_step,
    "A FOAIC in the layout of `FoaicFoaic`, stepped by `foaic_foaic_step`."
);
via_export!(
    FoaicMeasViaExport,
    FoaicMeasViaExportState,
    FoaicFoaicMeas,
    FoaicFoaicMeasState,
    foaic_foaic_meas_step,
    "A FOAIC on the measurement in the layout of `FoaicFoaicMeas`, stepped by `foaic_foaic_meas_step`."
);

via_export!(
    FoaicAxisViaExport,
    FoaicAxisViaExportState,
    FoaicFoaic,
    FoaicFoaicState,
    foaic_foaic_step,
    "`FoaicViaExport` as an axis of the guarded Cartesian object: the same FOAIC in the same \
     layout, a type of its own so that `Guarded<FoaicViaExport>`'s step has one caller, \
     `foaic_foaic_guarded_step`, and is inlined there."
);
via_export!(
    FoaicMeasAxisViaExport,
    FoaicMeasAxisViaExportState,
    FoaicFoaicMeas,
    FoaicFoaicMeasState,
    foaic_foaic_meas_step,
    "`FoaicMeasViaExport` as an axis of the guarded Cartesian object (see `FoaicAxisViaExport`)."
);

impl FromAxis<Foaic<5>> for FoaicViaExport {
    fn from_axis(axis: &Foaic<5>) -> Result<Self, FoaicError> {
        Ok(Self::from(*axis))
    }
}

impl FromAxis<FoaicOnMeasurement<5>> for FoaicMeasViaExport {
    fn from_axis(axis: &FoaicOnMeasurement<5>) -> Result<Self, FoaicError> {
        Ok(Self::from(*axis))
    }
}

// The guarded axis rebuilt around the same FOAIC with the same configuration: `Guarded::new`
// accepted it for the single-axis object, and derives the same values from it again.
impl FromAxis<Guarded<FoaicViaExport>> for Guarded<FoaicAxisViaExport> {
    fn from_axis(axis: &Guarded<FoaicViaExport>) -> Result<Self, FoaicError> {
        Ok(Guarded::new(
            FoaicAxisViaExport::from(axis.inner().value),
            axis.config(),
        )?)
    }
}

impl FromAxis<Guarded<FoaicMeasViaExport>> for Guarded<FoaicMeasAxisViaExport> {
    fn from_axis(axis: &Guarded<FoaicMeasViaExport>) -> Result<Self, FoaicError> {
        Ok(Guarded::new(
            FoaicMeasAxisViaExport::from(axis.inner().value),
            axis.config(),
        )?)
    }
}
