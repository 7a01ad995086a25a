//! FOAIC inside the guarded and Cartesian objects, stepped through the exported plain step.
//!
//! The core's FOAIC step is large, and the compiler inlines it into a caller only where it
//! has a single call site. The instruction budget of the C call (`foaic_foaic_step` at most
//! 5 % above the Rust firmware's step) needs it inlined there, so the guarded and Cartesian
//! objects do not call the core's step themselves: they hold each FOAIC (and its state) in the
//! layout of the C object (tag word, then the value) and step it by calling
//! `foaic_foaic_step` / `foaic_foaic_meas_step`, the one call site.
#![allow(unsafe_code)]

use crate::controllers::{foaic_foaic_meas_step, foaic_foaic_step};
use crate::objects::{FoaicFoaic, FoaicFoaicMeas, FoaicFoaicMeasState, FoaicFoaicState};
use crate::sample::FoaicCommand;
use crate::storage::{layout_matches, Object};
use core::mem::{align_of, size_of};
use foaic::{Command, Sample, Strategy};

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
                let mut out = FoaicCommand::default();
                // SAFETY: `self` and `state` have the layout of constructed C objects of the
                // step's types (const assertion above; tags set by `from` and `default`),
                // are valid and do not overlap `out`. The step cannot fail on them.
                let _ = unsafe {
                    $step(
                        core::ptr::from_ref(self).cast::<$obj>(),
                        core::ptr::from_mut(state).cast::<$state_obj>(),
                        sample.into(),
                        &mut out,
                    )
                };
                out.into()
            }

            fn initial_command(&self, f_r: f32) -> Command {
                self.value.initial_command(f_r)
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
