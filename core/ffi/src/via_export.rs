//! FOAIC inside the guarded and Cartesian objects, stepped through the library's one instance
//! of the C call's step.
//!
//! The core's FOAIC step is large, and the compiler inlines it into a caller only where it
//! has a single call site (with two, it is inlined into neither). So the library holds one
//! out-of-line instance per variant, the step after the C call's pointer and tag tests:
//! [`foaic_foaic_step_checked`] and [`foaic_foaic_meas_step_checked`], into which the core's
//! step is inlined. The exported `foaic_foaic_step` is those tests and a tail call to it
//! (`ops::step_shared`); the guarded and Cartesian objects call it for their FOAIC directly,
//! without the tests (their FOAIC is theirs, constructed with them). For that they hold each
//! FOAIC (and its state) in the layout of the C object (tag word, then the value). The command
//! comes back through uninitialised storage and is read as the core's `Command` without
//! mapping the status back (a bare strategy's command has no rejection and no mode:
//! [`unguarded`]). Every other method of `Strategy` (the initial command and state, both ways,
//! `missed`, the anti-windup `command_limited`, `FINITE_WHEN_X_D_IS`) is the wrapped FOAIC's:
//! a default method left unforwarded here would silently change what the guard does.
//!
//! The same holds one level up: `Guarded<FoaicViaExport>`'s step is inlined into
//! `foaic_foaic_guarded_step` only if that is its one caller, so the guarded Cartesian objects
//! hold their axes as `Guarded<FoaicAxisViaExport>`, the same FOAIC in the same layout under a
//! type of its own ([`FromAxis`] builds it from the single-axis object).
//!
//! Measured on the Cortex-M4F (BENCHMARKS.md): against the core's step inlined into
//! `foaic_foaic_step` and the guard calling that export, this costs the plain call 4
//! instructions (311 against 307, budget 312) and saves the guarded call 9 (482 against 491);
//! the guard calling the core's step directly (two callers: inlined nowhere) made the plain
//! call 354.
#![allow(unsafe_code)]

use crate::error::{FoaicCode, FoaicError};
use crate::objects::{FoaicFoaic, FoaicFoaicMeas, FoaicFoaicMeasState, FoaicFoaicState};
use crate::ops::{self, FromAxis};
use crate::sample::{FoaicCommand, FoaicSample};
use crate::status::{FoaicMode, FoaicRejection};
use crate::storage::{layout_matches, Object};
use core::mem::{align_of, size_of, MaybeUninit};
use foaic::guard::Guarded;
use foaic::strategy::{Applied, Foaic, FoaicOnMeasurement};
use foaic::{Command, Sample, Status, Strategy};

/// FOAIC's step after the pointer and tag tests of `foaic_foaic_step`: the library's one
/// instance of the core's `Foaic<5>` step (`ops::CheckedStep`). `foaic_foaic_step` is those
/// tests and a tail call to it; the guarded and Cartesian FOAIC objects call it for their
/// axes, without the tests. It tests `command` for NULL once more (`NULL_POINTER("command")`,
/// never the case from those callers): the verdict is then the return value from the first
/// line, which the compiler stores before the step, so that the return slot's pointer is not
/// held across it (one callee-saved register and a stack padding less on the M4F).
///
/// # Safety
/// As `ops::step_checked` (the two objects passed the tests of `ops::step`), except that
/// `command` may be NULL.
#[inline(never)]
pub(crate) unsafe extern "C" fn foaic_foaic_step_checked(
    controller: *const FoaicFoaic,
    state: *mut FoaicFoaicState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: forwarded contract.
    unsafe { checked(controller, state, sample, command) }
}

/// [`foaic_foaic_step_checked`] of FOAIC on the measurement (`foaic_foaic_meas_step`).
///
/// # Safety
/// As [`foaic_foaic_step_checked`].
#[inline(never)]
pub(crate) unsafe extern "C" fn foaic_foaic_meas_step_checked(
    controller: *const FoaicFoaicMeas,
    state: *mut FoaicFoaicMeasState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: forwarded contract.
    unsafe { checked(controller, state, sample, command) }
}

/// The body of both: the NULL test of `command`, then `ops::step_checked`.
///
/// # Safety
/// As [`foaic_foaic_step_checked`].
#[inline(always)]
unsafe fn checked<C: Object, St: Object>(
    controller: *const C,
    state: *mut St,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError
where
    C::Value: Strategy<State = St::Value>,
{
    let mut verdict = FoaicError::OK;
    if command.is_null() {
        verdict = FoaicError::new(FoaicCode::NullPointer, "command");
        return verdict;
    }
    // SAFETY: forwarded contract; `command` is not NULL.
    unsafe { ops::step_checked(controller, state, sample, command) };
    verdict
}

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

            fn init_state(&self, state: &mut $state, f_r: f32) {
                state.tag = <$state_obj as Object>::TAG;
                self.value.init_state(&mut state.value, f_r);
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
    foaic_foaic_step_checked,
    "A FOAIC in the layout of `FoaicFoaic`, stepped by `foaic_foaic_step`."
);
via_export!(
    FoaicMeasViaExport,
    FoaicMeasViaExportState,
    FoaicFoaicMeas,
    FoaicFoaicMeasState,
    foaic_foaic_meas_step_checked,
    "A FOAIC on the measurement in the layout of `FoaicFoaicMeas`, stepped by `foaic_foaic_meas_step`."
);

via_export!(
    FoaicAxisViaExport,
    FoaicAxisViaExportState,
    FoaicFoaic,
    FoaicFoaicState,
    foaic_foaic_step_checked,
    "`FoaicViaExport` as an axis of the guarded Cartesian object: the same FOAIC in the same \
     layout, a type of its own so that `Guarded<FoaicViaExport>`'s step has one caller, \
     `foaic_foaic_guarded_step`, and is inlined there."
);
via_export!(
    FoaicMeasAxisViaExport,
    FoaicMeasAxisViaExportState,
    FoaicFoaicMeas,
    FoaicFoaicMeasState,
    foaic_foaic_meas_step_checked,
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
