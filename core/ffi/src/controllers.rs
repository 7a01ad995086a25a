//! The exported controller functions: for every object type of `objects.rs`, its constructor,
//! `reset`, `step` and initial command; for the two FOAIC variants also construction from
//! precomputed coefficients, their extraction and bumpless retuning.
//!
//! Common contract (stated once in the header, repeated short per function): every pointer
//! parameter is NULL (an error code naming it, nothing written) or points to memory of its
//! type that is valid for the call and not written by anyone else during it; object pointers
//! must additionally hold an object built by that type's constructor (else
//! `FOAIC_CODE_NOT_CONSTRUCTED`). No function allocates, blocks, or keeps a pointer after
//! returning; none panics. Objects are not synchronised: one caller at a time per object.
#![allow(unsafe_code)]

use crate::coefficients::{FoaicFoaicCoefficients, FOAIC_SECTIONS};
use crate::config::{FoaicAicConfig, FoaicCicConfig, FoaicFoaicConfig, FoaicVicConfig};
use crate::error::{FoaicCode, FoaicError};
use crate::guard::FoaicGuardConfig;
use crate::objects::*;
use crate::ops;
use crate::sample::{FoaicCommand, FoaicSample};
use crate::storage;
use crate::via_export::{FoaicMeasViaExport, FoaicViaExport};
use foaic::guard::Guarded;
use foaic::strategy::{Aic, Cic, Foaic, FoaicOnMeasurement, Vic};

/// Builds a CIC controller into `out` from `config`, checking every field as
/// the Rust constructor does.
///
/// # Safety
///
/// `out` writable `FoaicCic` storage (NULL: `NULL_POINTER("out")`); `config` NULL or a
/// readable `FoaicCicConfig`. On error `out` is marked unconstructed and the error names the field.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_new(
    out: *mut FoaicCic,
    config: *const FoaicCicConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let cfg = storage::read(config, "config")?;
            Ok(Cic::new(&cfg.into())?)
        })
    }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicCicState` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_reset(state: *mut FoaicCicState) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample: `sample` in, `*command` out. Cannot fail once the pointers are valid
/// (every `FoaicSample` value is accepted); constant time, no allocation.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicCic`; `state` a writable constructed
/// `FoaicCicState`; `command` a writable `FoaicCommand`; none overlapping. On error nothing is
/// written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_step(
    controller: *const FoaicCic,
    state: *mut FoaicCicState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::step(controller, state, sample, command) }
}

/// The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite:
/// `NON_FINITE("f_r")` otherwise) before the first sample: where to start the arm.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicCic`; `command` a writable `FoaicCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_initial_command(
    controller: *const FoaicCic,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::initial_command(controller, f_r, command) }
}

/// Builds a CIC controller behind the input guard into `out` from `config`
/// and the guard's limits `guard`.
///
/// # Safety
///
/// `out` writable `FoaicCicGuarded` storage; `config` NULL or a readable `FoaicCicConfig`; `guard`
/// NULL or a readable `FoaicGuardConfig`. On error `out` is marked unconstructed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_guarded_new(
    out: *mut FoaicCicGuarded,
    config: *const FoaicCicConfig,
    guard: *const FoaicGuardConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let cfg = storage::read(config, "config")?;
            let guard = storage::read(guard, "guard")?;
            Ok(Guarded::new(Cic::new(&cfg.into())?, &guard.try_into()?)?)
        })
    }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest, guard out of its safe state. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicCicGuardedState` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_guarded_reset(state: *mut FoaicCicGuardedState) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample: `sample` in, `*command` out. Cannot fail once the pointers are valid
/// (every `FoaicSample` value is accepted; the guard rejects bad ones and says why in `command->status`); constant time, no allocation.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicCicGuarded`; `state` a writable constructed
/// `FoaicCicGuardedState`; `command` a writable `FoaicCommand`; none overlapping. On error nothing is
/// written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_guarded_step(
    controller: *const FoaicCicGuarded,
    state: *mut FoaicCicGuardedState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::step(controller, state, sample, command) }
}

/// The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite:
/// `NON_FINITE("f_r")` otherwise) before the first sample: where to start the arm.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicCicGuarded`; `command` a writable `FoaicCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_guarded_initial_command(
    controller: *const FoaicCicGuarded,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::initial_command(controller, f_r, command) }
}

/// No new sample arrived in this period: call this instead of `foaic_cic_guarded_step`.
/// The supervisor's missed-sample rule (`guard.missed`): the first `hold_after − 1` misses in
/// a row coast (the controller is stepped again on the last accepted sample), then the last
/// command holds, and at `retract_after` misses the supervisor faults and retracts; during a
/// protective retraction a miss continues it. `command->status.rejection` is
/// `FOAIC_REJECTION_MISSED` while not protective. Cannot fail once the pointers are valid;
/// constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicCicGuarded`; `state` a writable constructed
/// `FoaicCicGuardedState`; `command` a writable `FoaicCommand`; none overlapping. On error
/// nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_guarded_missed(
    controller: *const FoaicCicGuarded,
    state: *mut FoaicCicGuardedState,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::missed(controller, state, command) }
}

/// Groups three constructed `FoaicCic` controllers (copied) into the three-axis controller
/// `out`, in axis order x, y, z (each axis keeps its own coefficients).
///
/// # Safety
///
/// `out` writable `FoaicCicCartesian3` storage; each `axis_*` NULL or a readable constructed
/// `FoaicCic`. On error `out` is marked unconstructed and the error names the axis.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_cartesian3_new(
    out: *mut FoaicCicCartesian3,
    axis_x: *const FoaicCic,
    axis_y: *const FoaicCic,
    axis_z: *const FoaicCic,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_new(out, axis_x, axis_y, axis_z) }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicCicCartesian3State` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_cartesian3_reset(
    state: *mut FoaicCicCartesian3State,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
/// Cannot fail once the pointers are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicCicCartesian3`; `state` a writable constructed
/// `FoaicCicCartesian3State`; `samples` three readable `FoaicSample`s; `commands` three writable
/// `FoaicCommand`s; none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_cartesian3_step(
    controller: *const FoaicCicCartesian3,
    state: *mut FoaicCicCartesian3State,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_step(controller, state, samples, commands) }
}

/// The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` (N,
/// finite: `NON_FINITE("f_r")` otherwise), before the first sample.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicCicCartesian3`; `f_r` three readable floats;
/// `commands` three writable `FoaicCommand`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_cartesian3_initial_command(
    controller: *const FoaicCicCartesian3,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_initial_command(controller, f_r, commands) }
}

/// Groups three constructed `FoaicCicGuarded` controllers (copied) into the three-axis controller
/// `out`, in axis order x, y, z (each axis keeps its own coefficients).
///
/// # Safety
///
/// `out` writable `FoaicCicGuardedCartesian3` storage; each `axis_*` NULL or a readable constructed
/// `FoaicCicGuarded`. On error `out` is marked unconstructed and the error names the axis.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_guarded_cartesian3_new(
    out: *mut FoaicCicGuardedCartesian3,
    axis_x: *const FoaicCicGuarded,
    axis_y: *const FoaicCicGuarded,
    axis_z: *const FoaicCicGuarded,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_new(out, axis_x, axis_y, axis_z) }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest, guard out of its safe state. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicCicGuardedCartesian3State` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_guarded_cartesian3_reset(
    state: *mut FoaicCicGuardedCartesian3State,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
/// Cannot fail once the pointers are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicCicGuardedCartesian3`; `state` a writable constructed
/// `FoaicCicGuardedCartesian3State`; `samples` three readable `FoaicSample`s; `commands` three writable
/// `FoaicCommand`s; none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_guarded_cartesian3_step(
    controller: *const FoaicCicGuardedCartesian3,
    state: *mut FoaicCicGuardedCartesian3State,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_step(controller, state, samples, commands) }
}

/// The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` (N,
/// finite: `NON_FINITE("f_r")` otherwise), before the first sample.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicCicGuardedCartesian3`; `f_r` three readable floats;
/// `commands` three writable `FoaicCommand`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_guarded_cartesian3_initial_command(
    controller: *const FoaicCicGuardedCartesian3,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_initial_command(controller, f_r, commands) }
}

/// No new sample arrived on any axis in this period: the missed-sample rule of
/// `foaic_cic_guarded_missed` on each axis, `commands[i]` out. Cannot fail once the pointers
/// are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicCicGuardedCartesian3`; `state` a writable
/// constructed `FoaicCicGuardedCartesian3State`; `commands` three writable `FoaicCommand`s;
/// none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_cic_guarded_cartesian3_missed(
    controller: *const FoaicCicGuardedCartesian3,
    state: *mut FoaicCicGuardedCartesian3State,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_missed(controller, state, commands) }
}

/// Builds a AIC controller into `out` from `config`, checking every field as
/// the Rust constructor does.
///
/// # Safety
///
/// `out` writable `FoaicAic` storage (NULL: `NULL_POINTER("out")`); `config` NULL or a
/// readable `FoaicAicConfig`. On error `out` is marked unconstructed and the error names the field.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_new(
    out: *mut FoaicAic,
    config: *const FoaicAicConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let cfg = storage::read(config, "config")?;
            Ok(Aic::new(&cfg.try_into()?)?)
        })
    }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicAicState` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_reset(state: *mut FoaicAicState) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample: `sample` in, `*command` out. Cannot fail once the pointers are valid
/// (every `FoaicSample` value is accepted); constant time, no allocation.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicAic`; `state` a writable constructed
/// `FoaicAicState`; `command` a writable `FoaicCommand`; none overlapping. On error nothing is
/// written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_step(
    controller: *const FoaicAic,
    state: *mut FoaicAicState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::step(controller, state, sample, command) }
}

/// The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite:
/// `NON_FINITE("f_r")` otherwise) before the first sample: where to start the arm.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicAic`; `command` a writable `FoaicCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_initial_command(
    controller: *const FoaicAic,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::initial_command(controller, f_r, command) }
}

/// Builds a AIC controller behind the input guard into `out` from `config`
/// and the guard's limits `guard`.
///
/// # Safety
///
/// `out` writable `FoaicAicGuarded` storage; `config` NULL or a readable `FoaicAicConfig`; `guard`
/// NULL or a readable `FoaicGuardConfig`. On error `out` is marked unconstructed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_guarded_new(
    out: *mut FoaicAicGuarded,
    config: *const FoaicAicConfig,
    guard: *const FoaicGuardConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let cfg = storage::read(config, "config")?;
            let guard = storage::read(guard, "guard")?;
            Ok(Guarded::new(
                Aic::new(&cfg.try_into()?)?,
                &guard.try_into()?,
            )?)
        })
    }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest, guard out of its safe state. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicAicGuardedState` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_guarded_reset(state: *mut FoaicAicGuardedState) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample: `sample` in, `*command` out. Cannot fail once the pointers are valid
/// (every `FoaicSample` value is accepted; the guard rejects bad ones and says why in `command->status`); constant time, no allocation.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicAicGuarded`; `state` a writable constructed
/// `FoaicAicGuardedState`; `command` a writable `FoaicCommand`; none overlapping. On error nothing is
/// written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_guarded_step(
    controller: *const FoaicAicGuarded,
    state: *mut FoaicAicGuardedState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::step(controller, state, sample, command) }
}

/// The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite:
/// `NON_FINITE("f_r")` otherwise) before the first sample: where to start the arm.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicAicGuarded`; `command` a writable `FoaicCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_guarded_initial_command(
    controller: *const FoaicAicGuarded,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::initial_command(controller, f_r, command) }
}

/// No new sample arrived in this period: call this instead of `foaic_aic_guarded_step`.
/// The supervisor's missed-sample rule (`guard.missed`): the first `hold_after − 1` misses in
/// a row coast (the controller is stepped again on the last accepted sample), then the last
/// command holds, and at `retract_after` misses the supervisor faults and retracts; during a
/// protective retraction a miss continues it. `command->status.rejection` is
/// `FOAIC_REJECTION_MISSED` while not protective. Cannot fail once the pointers are valid;
/// constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicAicGuarded`; `state` a writable constructed
/// `FoaicAicGuardedState`; `command` a writable `FoaicCommand`; none overlapping. On error
/// nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_guarded_missed(
    controller: *const FoaicAicGuarded,
    state: *mut FoaicAicGuardedState,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::missed(controller, state, command) }
}

/// Groups three constructed `FoaicAic` controllers (copied) into the three-axis controller
/// `out`, in axis order x, y, z (each axis keeps its own coefficients).
///
/// # Safety
///
/// `out` writable `FoaicAicCartesian3` storage; each `axis_*` NULL or a readable constructed
/// `FoaicAic`. On error `out` is marked unconstructed and the error names the axis.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_cartesian3_new(
    out: *mut FoaicAicCartesian3,
    axis_x: *const FoaicAic,
    axis_y: *const FoaicAic,
    axis_z: *const FoaicAic,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_new(out, axis_x, axis_y, axis_z) }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicAicCartesian3State` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_cartesian3_reset(
    state: *mut FoaicAicCartesian3State,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
/// Cannot fail once the pointers are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicAicCartesian3`; `state` a writable constructed
/// `FoaicAicCartesian3State`; `samples` three readable `FoaicSample`s; `commands` three writable
/// `FoaicCommand`s; none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_cartesian3_step(
    controller: *const FoaicAicCartesian3,
    state: *mut FoaicAicCartesian3State,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_step(controller, state, samples, commands) }
}

/// The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` (N,
/// finite: `NON_FINITE("f_r")` otherwise), before the first sample.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicAicCartesian3`; `f_r` three readable floats;
/// `commands` three writable `FoaicCommand`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_cartesian3_initial_command(
    controller: *const FoaicAicCartesian3,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_initial_command(controller, f_r, commands) }
}

/// Groups three constructed `FoaicAicGuarded` controllers (copied) into the three-axis controller
/// `out`, in axis order x, y, z (each axis keeps its own coefficients).
///
/// # Safety
///
/// `out` writable `FoaicAicGuardedCartesian3` storage; each `axis_*` NULL or a readable constructed
/// `FoaicAicGuarded`. On error `out` is marked unconstructed and the error names the axis.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_guarded_cartesian3_new(
    out: *mut FoaicAicGuardedCartesian3,
    axis_x: *const FoaicAicGuarded,
    axis_y: *const FoaicAicGuarded,
    axis_z: *const FoaicAicGuarded,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_new(out, axis_x, axis_y, axis_z) }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest, guard out of its safe state. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicAicGuardedCartesian3State` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_guarded_cartesian3_reset(
    state: *mut FoaicAicGuardedCartesian3State,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
/// Cannot fail once the pointers are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicAicGuardedCartesian3`; `state` a writable constructed
/// `FoaicAicGuardedCartesian3State`; `samples` three readable `FoaicSample`s; `commands` three writable
/// `FoaicCommand`s; none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_guarded_cartesian3_step(
    controller: *const FoaicAicGuardedCartesian3,
    state: *mut FoaicAicGuardedCartesian3State,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_step(controller, state, samples, commands) }
}

/// The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` (N,
/// finite: `NON_FINITE("f_r")` otherwise), before the first sample.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicAicGuardedCartesian3`; `f_r` three readable floats;
/// `commands` three writable `FoaicCommand`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_guarded_cartesian3_initial_command(
    controller: *const FoaicAicGuardedCartesian3,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_initial_command(controller, f_r, commands) }
}

/// No new sample arrived on any axis in this period: the missed-sample rule of
/// `foaic_aic_guarded_missed` on each axis, `commands[i]` out. Cannot fail once the pointers
/// are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicAicGuardedCartesian3`; `state` a writable
/// constructed `FoaicAicGuardedCartesian3State`; `commands` three writable `FoaicCommand`s;
/// none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_aic_guarded_cartesian3_missed(
    controller: *const FoaicAicGuardedCartesian3,
    state: *mut FoaicAicGuardedCartesian3State,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_missed(controller, state, commands) }
}

/// Builds a VIC controller into `out` from `config`, checking every field as
/// the Rust constructor does.
///
/// # Safety
///
/// `out` writable `FoaicVic` storage (NULL: `NULL_POINTER("out")`); `config` NULL or a
/// readable `FoaicVicConfig`. On error `out` is marked unconstructed and the error names the field.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_new(
    out: *mut FoaicVic,
    config: *const FoaicVicConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let cfg = storage::read(config, "config")?;
            Ok(Vic::new(&cfg.try_into()?)?)
        })
    }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicVicState` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_reset(state: *mut FoaicVicState) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample: `sample` in, `*command` out. Cannot fail once the pointers are valid
/// (every `FoaicSample` value is accepted); constant time, no allocation.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicVic`; `state` a writable constructed
/// `FoaicVicState`; `command` a writable `FoaicCommand`; none overlapping. On error nothing is
/// written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_step(
    controller: *const FoaicVic,
    state: *mut FoaicVicState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::step(controller, state, sample, command) }
}

/// The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite:
/// `NON_FINITE("f_r")` otherwise) before the first sample: where to start the arm.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicVic`; `command` a writable `FoaicCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_initial_command(
    controller: *const FoaicVic,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::initial_command(controller, f_r, command) }
}

/// Builds a VIC controller behind the input guard into `out` from `config`
/// and the guard's limits `guard`.
///
/// # Safety
///
/// `out` writable `FoaicVicGuarded` storage; `config` NULL or a readable `FoaicVicConfig`; `guard`
/// NULL or a readable `FoaicGuardConfig`. On error `out` is marked unconstructed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_guarded_new(
    out: *mut FoaicVicGuarded,
    config: *const FoaicVicConfig,
    guard: *const FoaicGuardConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let cfg = storage::read(config, "config")?;
            let guard = storage::read(guard, "guard")?;
            Ok(Guarded::new(
                Vic::new(&cfg.try_into()?)?,
                &guard.try_into()?,
            )?)
        })
    }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest, guard out of its safe state. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicVicGuardedState` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_guarded_reset(state: *mut FoaicVicGuardedState) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample: `sample` in, `*command` out. Cannot fail once the pointers are valid
/// (every `FoaicSample` value is accepted; the guard rejects bad ones and says why in `command->status`); constant time, no allocation.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicVicGuarded`; `state` a writable constructed
/// `FoaicVicGuardedState`; `command` a writable `FoaicCommand`; none overlapping. On error nothing is
/// written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_guarded_step(
    controller: *const FoaicVicGuarded,
    state: *mut FoaicVicGuardedState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::step(controller, state, sample, command) }
}

/// The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite:
/// `NON_FINITE("f_r")` otherwise) before the first sample: where to start the arm.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicVicGuarded`; `command` a writable `FoaicCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_guarded_initial_command(
    controller: *const FoaicVicGuarded,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::initial_command(controller, f_r, command) }
}

/// No new sample arrived in this period: call this instead of `foaic_vic_guarded_step`.
/// The supervisor's missed-sample rule (`guard.missed`): the first `hold_after − 1` misses in
/// a row coast (the controller is stepped again on the last accepted sample), then the last
/// command holds, and at `retract_after` misses the supervisor faults and retracts; during a
/// protective retraction a miss continues it. `command->status.rejection` is
/// `FOAIC_REJECTION_MISSED` while not protective. Cannot fail once the pointers are valid;
/// constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicVicGuarded`; `state` a writable constructed
/// `FoaicVicGuardedState`; `command` a writable `FoaicCommand`; none overlapping. On error
/// nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_guarded_missed(
    controller: *const FoaicVicGuarded,
    state: *mut FoaicVicGuardedState,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::missed(controller, state, command) }
}

/// Groups three constructed `FoaicVic` controllers (copied) into the three-axis controller
/// `out`, in axis order x, y, z (each axis keeps its own coefficients).
///
/// # Safety
///
/// `out` writable `FoaicVicCartesian3` storage; each `axis_*` NULL or a readable constructed
/// `FoaicVic`. On error `out` is marked unconstructed and the error names the axis.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_cartesian3_new(
    out: *mut FoaicVicCartesian3,
    axis_x: *const FoaicVic,
    axis_y: *const FoaicVic,
    axis_z: *const FoaicVic,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_new(out, axis_x, axis_y, axis_z) }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicVicCartesian3State` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_cartesian3_reset(
    state: *mut FoaicVicCartesian3State,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
/// Cannot fail once the pointers are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicVicCartesian3`; `state` a writable constructed
/// `FoaicVicCartesian3State`; `samples` three readable `FoaicSample`s; `commands` three writable
/// `FoaicCommand`s; none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_cartesian3_step(
    controller: *const FoaicVicCartesian3,
    state: *mut FoaicVicCartesian3State,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_step(controller, state, samples, commands) }
}

/// The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` (N,
/// finite: `NON_FINITE("f_r")` otherwise), before the first sample.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicVicCartesian3`; `f_r` three readable floats;
/// `commands` three writable `FoaicCommand`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_cartesian3_initial_command(
    controller: *const FoaicVicCartesian3,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_initial_command(controller, f_r, commands) }
}

/// Groups three constructed `FoaicVicGuarded` controllers (copied) into the three-axis controller
/// `out`, in axis order x, y, z (each axis keeps its own coefficients).
///
/// # Safety
///
/// `out` writable `FoaicVicGuardedCartesian3` storage; each `axis_*` NULL or a readable constructed
/// `FoaicVicGuarded`. On error `out` is marked unconstructed and the error names the axis.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_guarded_cartesian3_new(
    out: *mut FoaicVicGuardedCartesian3,
    axis_x: *const FoaicVicGuarded,
    axis_y: *const FoaicVicGuarded,
    axis_z: *const FoaicVicGuarded,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_new(out, axis_x, axis_y, axis_z) }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest, guard out of its safe state. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicVicGuardedCartesian3State` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_guarded_cartesian3_reset(
    state: *mut FoaicVicGuardedCartesian3State,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
/// Cannot fail once the pointers are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicVicGuardedCartesian3`; `state` a writable constructed
/// `FoaicVicGuardedCartesian3State`; `samples` three readable `FoaicSample`s; `commands` three writable
/// `FoaicCommand`s; none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_guarded_cartesian3_step(
    controller: *const FoaicVicGuardedCartesian3,
    state: *mut FoaicVicGuardedCartesian3State,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_step(controller, state, samples, commands) }
}

/// The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` (N,
/// finite: `NON_FINITE("f_r")` otherwise), before the first sample.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicVicGuardedCartesian3`; `f_r` three readable floats;
/// `commands` three writable `FoaicCommand`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_guarded_cartesian3_initial_command(
    controller: *const FoaicVicGuardedCartesian3,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_initial_command(controller, f_r, commands) }
}

/// No new sample arrived on any axis in this period: the missed-sample rule of
/// `foaic_vic_guarded_missed` on each axis, `commands[i]` out. Cannot fail once the pointers
/// are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicVicGuardedCartesian3`; `state` a writable
/// constructed `FoaicVicGuardedCartesian3State`; `commands` three writable `FoaicCommand`s;
/// none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_vic_guarded_cartesian3_missed(
    controller: *const FoaicVicGuardedCartesian3,
    state: *mut FoaicVicGuardedCartesian3State,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_missed(controller, state, commands) }
}

/// Builds a FOAIC with N = 5 controller into `out` from `config`, checking every field as
/// the Rust constructor does.
///
/// # Safety
///
/// `out` writable `FoaicFoaic` storage (NULL: `NULL_POINTER("out")`); `config` NULL or a
/// readable `FoaicFoaicConfig`. On error `out` is marked unconstructed and the error names the field.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_new(
    out: *mut FoaicFoaic,
    config: *const FoaicFoaicConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let cfg = storage::read(config, "config")?;
            Ok(Foaic::<FOAIC_SECTIONS>::new(&cfg.try_into()?)?)
        })
    }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicFoaicState` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_reset(state: *mut FoaicFoaicState) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample: `sample` in, `*command` out. Cannot fail once the pointers are valid
/// (every `FoaicSample` value is accepted); constant time, no allocation.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaic`; `state` a writable constructed
/// `FoaicFoaicState`; `command` a writable `FoaicCommand`; none overlapping. On error nothing is
/// written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_step(
    controller: *const FoaicFoaic,
    state: *mut FoaicFoaicState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::step(controller, state, sample, command) }
}

/// The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite:
/// `NON_FINITE("f_r")` otherwise) before the first sample: where to start the arm.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaic`; `command` a writable `FoaicCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_initial_command(
    controller: *const FoaicFoaic,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::initial_command(controller, f_r, command) }
}

/// Builds the controller into `out` from precomputed coefficients (the design-off-target
/// path: no f64 design maths is linked), checked in f32 as `Foaic::from_coefficients` does;
/// errors name the field. `foaic_foaic_from_coefficients` of `foaic_foaic_coefficients` of a controller
/// rebuilds it exactly.
///
/// # Safety
///
/// `out` writable `FoaicFoaic` storage; `coefficients` NULL or a readable
/// `FoaicFoaicCoefficients`. On error `out` is marked unconstructed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_from_coefficients(
    out: *mut FoaicFoaic,
    coefficients: *const FoaicFoaicCoefficients,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let c = storage::read(coefficients, "coefficients")?;
            Ok(Foaic::<FOAIC_SECTIONS>::from_coefficients(c.as_core()?)?)
        })
    }
}

/// Writes the precomputed coefficients of `controller` to `*out` (run on the host, embed the
/// result in the firmware, build there with `foaic_foaic_from_coefficients`).
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaic`; `out` a writable
/// `FoaicFoaicCoefficients`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_coefficients(
    controller: *const FoaicFoaic,
    out: *mut FoaicFoaicCoefficients,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        match storage::get(controller, "controller") {
            Ok(c) => storage::write(out, "out", (&c.coefficients()).into()),
            Err(e) => e,
        }
    }
}

/// Bumpless retuning: switches `state` from `current`'s coefficients to `next`'s so that the
/// next command does not jump; step with `next` from then on. `last_df` is the last force
/// error f_r − f_e, N (finite: `NON_FINITE("last_df")` otherwise). Impedance and estimator
/// states carry over; the FOPID state is adjusted (`Foaic::retune`).
///
/// # Safety
///
/// `current`, `next` readable constructed `FoaicFoaic`s; `state` a writable
/// constructed `FoaicFoaicState`. On error the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_retune(
    current: *const FoaicFoaic,
    next: *const FoaicFoaic,
    state: *mut FoaicFoaicState,
    last_df: f32,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        let (c, n, s) = match (
            storage::get(current, "current"),
            storage::get(next, "next"),
            storage::get_mut(state, "state"),
        ) {
            (Ok(c), Ok(n), Ok(s)) => (c, n, s),
            (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return e,
        };
        if !last_df.is_finite() {
            return FoaicError::new(FoaicCode::NonFinite, "last_df");
        }
        c.retune(n, s, last_df);
        FoaicError::OK
    }
}

/// Builds a FOAIC with N = 5 controller behind the input guard into `out` from `config`
/// and the guard's limits `guard`.
///
/// # Safety
///
/// `out` writable `FoaicFoaicGuarded` storage; `config` NULL or a readable `FoaicFoaicConfig`; `guard`
/// NULL or a readable `FoaicGuardConfig`. On error `out` is marked unconstructed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_new(
    out: *mut FoaicFoaicGuarded,
    config: *const FoaicFoaicConfig,
    guard: *const FoaicGuardConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let cfg = storage::read(config, "config")?;
            let guard = storage::read(guard, "guard")?;
            Ok(Guarded::new(
                FoaicViaExport::from(Foaic::<FOAIC_SECTIONS>::new(&cfg.try_into()?)?),
                &guard.try_into()?,
            )?)
        })
    }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest, guard out of its safe state. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicFoaicGuardedState` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_reset(
    state: *mut FoaicFoaicGuardedState,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample: `sample` in, `*command` out. Cannot fail once the pointers are valid
/// (every `FoaicSample` value is accepted; the guard rejects bad ones and says why in `command->status`); constant time, no allocation.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicGuarded`; `state` a writable constructed
/// `FoaicFoaicGuardedState`; `command` a writable `FoaicCommand`; none overlapping. On error nothing is
/// written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_step(
    controller: *const FoaicFoaicGuarded,
    state: *mut FoaicFoaicGuardedState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::step(controller, state, sample, command) }
}

/// The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite:
/// `NON_FINITE("f_r")` otherwise) before the first sample: where to start the arm.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicGuarded`; `command` a writable `FoaicCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_initial_command(
    controller: *const FoaicFoaicGuarded,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::initial_command(controller, f_r, command) }
}

/// No new sample arrived in this period: call this instead of `foaic_foaic_guarded_step`.
/// The supervisor's missed-sample rule (`guard.missed`): the first `hold_after − 1` misses in
/// a row coast (the controller is stepped again on the last accepted sample), then the last
/// command holds, and at `retract_after` misses the supervisor faults and retracts; during a
/// protective retraction a miss continues it. `command->status.rejection` is
/// `FOAIC_REJECTION_MISSED` while not protective. Cannot fail once the pointers are valid;
/// constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicGuarded`; `state` a writable constructed
/// `FoaicFoaicGuardedState`; `command` a writable `FoaicCommand`; none overlapping. On error
/// nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_missed(
    controller: *const FoaicFoaicGuarded,
    state: *mut FoaicFoaicGuardedState,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::missed(controller, state, command) }
}

/// Builds the guarded controller into `out` from precomputed coefficients and the guard's
/// limits (see `foaic_foaic_from_coefficients`).
///
/// # Safety
///
/// `out` writable `FoaicFoaicGuarded` storage; `coefficients` NULL or a readable
/// `FoaicFoaicCoefficients`; `guard` NULL or a readable `FoaicGuardConfig`. On error `out`
/// is marked unconstructed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_from_coefficients(
    out: *mut FoaicFoaicGuarded,
    coefficients: *const FoaicFoaicCoefficients,
    guard: *const FoaicGuardConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let c = storage::read(coefficients, "coefficients")?;
            let guard = storage::read(guard, "guard")?;
            Ok(Guarded::new(
                FoaicViaExport::from(Foaic::<FOAIC_SECTIONS>::from_coefficients(c.as_core()?)?),
                &guard.try_into()?,
            )?)
        })
    }
}

/// Bumpless retuning of the guarded controller's inner FOAIC (see `foaic_foaic_retune`); the
/// guard's own state (mode, shaping follower, ramp, tare) is kept, and `next`'s guard limits
/// apply from the next step. `last_df` (N, finite) is the force error the inner FOAIC last
/// saw: `f_r − f_e` of the last accepted sample, with `f_r` after the shaping's ramp and
/// `f_e` after the tare and the low-pass when those are on (the core's `Guarded::retune`
/// takes it from the guard's state, which the C objects do not expose).
///
/// # Safety
///
/// `current`, `next` readable constructed `FoaicFoaicGuarded`s; `state` a writable
/// constructed `FoaicFoaicGuardedState`. On error the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_retune(
    current: *const FoaicFoaicGuarded,
    next: *const FoaicFoaicGuarded,
    state: *mut FoaicFoaicGuardedState,
    last_df: f32,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        let (c, n, s) = match (
            storage::get(current, "current"),
            storage::get(next, "next"),
            storage::get_mut(state, "state"),
        ) {
            (Ok(c), Ok(n), Ok(s)) => (c, n, s),
            (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return e,
        };
        if !last_df.is_finite() {
            return FoaicError::new(FoaicCode::NonFinite, "last_df");
        }
        c.inner()
            .value
            .retune(&n.inner().value, &mut s.inner.value, last_df);
        FoaicError::OK
    }
}

/// Groups three constructed `FoaicFoaic` controllers (copied) into the three-axis controller
/// `out`, in axis order x, y, z (each axis keeps its own coefficients).
///
/// # Safety
///
/// `out` writable `FoaicFoaicCartesian3` storage; each `axis_*` NULL or a readable constructed
/// `FoaicFoaic`. On error `out` is marked unconstructed and the error names the axis.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_cartesian3_new(
    out: *mut FoaicFoaicCartesian3,
    axis_x: *const FoaicFoaic,
    axis_y: *const FoaicFoaic,
    axis_z: *const FoaicFoaic,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_new(out, axis_x, axis_y, axis_z) }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicFoaicCartesian3State` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_cartesian3_reset(
    state: *mut FoaicFoaicCartesian3State,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
/// Cannot fail once the pointers are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicCartesian3`; `state` a writable constructed
/// `FoaicFoaicCartesian3State`; `samples` three readable `FoaicSample`s; `commands` three writable
/// `FoaicCommand`s; none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_cartesian3_step(
    controller: *const FoaicFoaicCartesian3,
    state: *mut FoaicFoaicCartesian3State,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_step(controller, state, samples, commands) }
}

/// The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` (N,
/// finite: `NON_FINITE("f_r")` otherwise), before the first sample.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicCartesian3`; `f_r` three readable floats;
/// `commands` three writable `FoaicCommand`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_cartesian3_initial_command(
    controller: *const FoaicFoaicCartesian3,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_initial_command(controller, f_r, commands) }
}

/// Groups three constructed `FoaicFoaicGuarded` controllers (copied) into the three-axis controller
/// `out`, in axis order x, y, z (each axis keeps its own coefficients).
///
/// # Safety
///
/// `out` writable `FoaicFoaicGuardedCartesian3` storage; each `axis_*` NULL or a readable constructed
/// `FoaicFoaicGuarded`. On error `out` is marked unconstructed and the error names the axis.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_cartesian3_new(
    out: *mut FoaicFoaicGuardedCartesian3,
    axis_x: *const FoaicFoaicGuarded,
    axis_y: *const FoaicFoaicGuarded,
    axis_z: *const FoaicFoaicGuarded,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_new(out, axis_x, axis_y, axis_z) }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest, guard out of its safe state. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicFoaicGuardedCartesian3State` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_cartesian3_reset(
    state: *mut FoaicFoaicGuardedCartesian3State,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
/// Cannot fail once the pointers are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicGuardedCartesian3`; `state` a writable constructed
/// `FoaicFoaicGuardedCartesian3State`; `samples` three readable `FoaicSample`s; `commands` three writable
/// `FoaicCommand`s; none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_cartesian3_step(
    controller: *const FoaicFoaicGuardedCartesian3,
    state: *mut FoaicFoaicGuardedCartesian3State,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_step(controller, state, samples, commands) }
}

/// The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` (N,
/// finite: `NON_FINITE("f_r")` otherwise), before the first sample.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicGuardedCartesian3`; `f_r` three readable floats;
/// `commands` three writable `FoaicCommand`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_cartesian3_initial_command(
    controller: *const FoaicFoaicGuardedCartesian3,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_initial_command(controller, f_r, commands) }
}

/// No new sample arrived on any axis in this period: the missed-sample rule of
/// `foaic_foaic_guarded_missed` on each axis, `commands[i]` out. Cannot fail once the pointers
/// are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicGuardedCartesian3`; `state` a writable
/// constructed `FoaicFoaicGuardedCartesian3State`; `commands` three writable `FoaicCommand`s;
/// none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_guarded_cartesian3_missed(
    controller: *const FoaicFoaicGuardedCartesian3,
    state: *mut FoaicFoaicGuardedCartesian3State,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_missed(controller, state, commands) }
}

/// Builds a FOAIC with N = 5 and the derivative on the measured force (not in the paper) controller into `out` from `config`, checking every field as
/// the Rust constructor does.
///
/// # Safety
///
/// `out` writable `FoaicFoaicMeas` storage (NULL: `NULL_POINTER("out")`); `config` NULL or a
/// readable `FoaicFoaicConfig`. On error `out` is marked unconstructed and the error names the field.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_new(
    out: *mut FoaicFoaicMeas,
    config: *const FoaicFoaicConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let cfg = storage::read(config, "config")?;
            Ok(FoaicOnMeasurement::<FOAIC_SECTIONS>::new(&cfg.try_into()?)?)
        })
    }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicFoaicMeasState` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_reset(state: *mut FoaicFoaicMeasState) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample: `sample` in, `*command` out. Cannot fail once the pointers are valid
/// (every `FoaicSample` value is accepted); constant time, no allocation.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeas`; `state` a writable constructed
/// `FoaicFoaicMeasState`; `command` a writable `FoaicCommand`; none overlapping. On error nothing is
/// written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_step(
    controller: *const FoaicFoaicMeas,
    state: *mut FoaicFoaicMeasState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::step(controller, state, sample, command) }
}

/// The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite:
/// `NON_FINITE("f_r")` otherwise) before the first sample: where to start the arm.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeas`; `command` a writable `FoaicCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_initial_command(
    controller: *const FoaicFoaicMeas,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::initial_command(controller, f_r, command) }
}

/// Builds the controller into `out` from precomputed coefficients (the design-off-target
/// path: no f64 design maths is linked), checked in f32 as `Foaic::from_coefficients` does;
/// errors name the field. `foaic_foaic_meas_from_coefficients` of `foaic_foaic_meas_coefficients` of a controller
/// rebuilds it exactly.
///
/// # Safety
///
/// `out` writable `FoaicFoaicMeas` storage; `coefficients` NULL or a readable
/// `FoaicFoaicCoefficients`. On error `out` is marked unconstructed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_from_coefficients(
    out: *mut FoaicFoaicMeas,
    coefficients: *const FoaicFoaicCoefficients,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let c = storage::read(coefficients, "coefficients")?;
            Ok(FoaicOnMeasurement::<FOAIC_SECTIONS>::from_coefficients(
                c.as_core()?,
            )?)
        })
    }
}

/// Writes the precomputed coefficients of `controller` to `*out` (run on the host, embed the
/// result in the firmware, build there with `foaic_foaic_meas_from_coefficients`).
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeas`; `out` a writable
/// `FoaicFoaicCoefficients`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_coefficients(
    controller: *const FoaicFoaicMeas,
    out: *mut FoaicFoaicCoefficients,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        match storage::get(controller, "controller") {
            Ok(c) => storage::write(out, "out", (&c.coefficients()).into()),
            Err(e) => e,
        }
    }
}

/// Bumpless retuning: switches `state` from `current`'s coefficients to `next`'s so that the
/// next command does not jump; step with `next` from then on. `last_df` is the last force
/// error f_r − f_e, N (finite: `NON_FINITE("last_df")` otherwise). Impedance and estimator
/// states carry over; the FOPID state is adjusted (`Foaic::retune`).
///
/// # Safety
///
/// `current`, `next` readable constructed `FoaicFoaicMeas`s; `state` a writable
/// constructed `FoaicFoaicMeasState`. On error the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_retune(
    current: *const FoaicFoaicMeas,
    next: *const FoaicFoaicMeas,
    state: *mut FoaicFoaicMeasState,
    last_df: f32,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        let (c, n, s) = match (
            storage::get(current, "current"),
            storage::get(next, "next"),
            storage::get_mut(state, "state"),
        ) {
            (Ok(c), Ok(n), Ok(s)) => (c, n, s),
            (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return e,
        };
        if !last_df.is_finite() {
            return FoaicError::new(FoaicCode::NonFinite, "last_df");
        }
        c.retune(n, s, last_df);
        FoaicError::OK
    }
}

/// Builds a FOAIC with N = 5 and the derivative on the measured force (not in the paper) controller behind the input guard into `out` from `config`
/// and the guard's limits `guard`.
///
/// # Safety
///
/// `out` writable `FoaicFoaicMeasGuarded` storage; `config` NULL or a readable `FoaicFoaicConfig`; `guard`
/// NULL or a readable `FoaicGuardConfig`. On error `out` is marked unconstructed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_new(
    out: *mut FoaicFoaicMeasGuarded,
    config: *const FoaicFoaicConfig,
    guard: *const FoaicGuardConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let cfg = storage::read(config, "config")?;
            let guard = storage::read(guard, "guard")?;
            Ok(Guarded::new(
                FoaicMeasViaExport::from(FoaicOnMeasurement::<FOAIC_SECTIONS>::new(
                    &cfg.try_into()?,
                )?),
                &guard.try_into()?,
            )?)
        })
    }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest, guard out of its safe state. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicFoaicMeasGuardedState` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_reset(
    state: *mut FoaicFoaicMeasGuardedState,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample: `sample` in, `*command` out. Cannot fail once the pointers are valid
/// (every `FoaicSample` value is accepted; the guard rejects bad ones and says why in `command->status`); constant time, no allocation.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeasGuarded`; `state` a writable constructed
/// `FoaicFoaicMeasGuardedState`; `command` a writable `FoaicCommand`; none overlapping. On error nothing is
/// written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_step(
    controller: *const FoaicFoaicMeasGuarded,
    state: *mut FoaicFoaicMeasGuardedState,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::step(controller, state, sample, command) }
}

/// The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite:
/// `NON_FINITE("f_r")` otherwise) before the first sample: where to start the arm.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeasGuarded`; `command` a writable `FoaicCommand`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_initial_command(
    controller: *const FoaicFoaicMeasGuarded,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::initial_command(controller, f_r, command) }
}

/// No new sample arrived in this period: call this instead of `foaic_foaic_meas_guarded_step`.
/// The supervisor's missed-sample rule (`guard.missed`): the first `hold_after − 1` misses in
/// a row coast (the controller is stepped again on the last accepted sample), then the last
/// command holds, and at `retract_after` misses the supervisor faults and retracts; during a
/// protective retraction a miss continues it. `command->status.rejection` is
/// `FOAIC_REJECTION_MISSED` while not protective. Cannot fail once the pointers are valid;
/// constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeasGuarded`; `state` a writable constructed
/// `FoaicFoaicMeasGuardedState`; `command` a writable `FoaicCommand`; none overlapping. On error
/// nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_missed(
    controller: *const FoaicFoaicMeasGuarded,
    state: *mut FoaicFoaicMeasGuardedState,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::missed(controller, state, command) }
}

/// Builds the guarded controller into `out` from precomputed coefficients and the guard's
/// limits (see `foaic_foaic_meas_from_coefficients`).
///
/// # Safety
///
/// `out` writable `FoaicFoaicMeasGuarded` storage; `coefficients` NULL or a readable
/// `FoaicFoaicCoefficients`; `guard` NULL or a readable `FoaicGuardConfig`. On error `out`
/// is marked unconstructed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_from_coefficients(
    out: *mut FoaicFoaicMeasGuarded,
    coefficients: *const FoaicFoaicCoefficients,
    guard: *const FoaicGuardConfig,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        storage::construct(out, "out", || {
            let c = storage::read(coefficients, "coefficients")?;
            let guard = storage::read(guard, "guard")?;
            Ok(Guarded::new(
                FoaicMeasViaExport::from(FoaicOnMeasurement::<FOAIC_SECTIONS>::from_coefficients(
                    c.as_core()?,
                )?),
                &guard.try_into()?,
            )?)
        })
    }
}

/// Bumpless retuning of the guarded controller's inner FOAIC (see `foaic_foaic_meas_retune`); the
/// guard's own state (mode, shaping follower, ramp, tare) is kept, and `next`'s guard limits
/// apply from the next step. `last_df` (N, finite) is the force error the inner FOAIC last
/// saw: `f_r − f_e` of the last accepted sample, with `f_r` after the shaping's ramp and
/// `f_e` after the tare and the low-pass when those are on (the core's `Guarded::retune`
/// takes it from the guard's state, which the C objects do not expose).
///
/// # Safety
///
/// `current`, `next` readable constructed `FoaicFoaicMeasGuarded`s; `state` a writable
/// constructed `FoaicFoaicMeasGuardedState`. On error the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_retune(
    current: *const FoaicFoaicMeasGuarded,
    next: *const FoaicFoaicMeasGuarded,
    state: *mut FoaicFoaicMeasGuardedState,
    last_df: f32,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe {
        let (c, n, s) = match (
            storage::get(current, "current"),
            storage::get(next, "next"),
            storage::get_mut(state, "state"),
        ) {
            (Ok(c), Ok(n), Ok(s)) => (c, n, s),
            (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return e,
        };
        if !last_df.is_finite() {
            return FoaicError::new(FoaicCode::NonFinite, "last_df");
        }
        c.inner()
            .value
            .retune(&n.inner().value, &mut s.inner.value, last_df);
        FoaicError::OK
    }
}

/// Groups three constructed `FoaicFoaicMeas` controllers (copied) into the three-axis controller
/// `out`, in axis order x, y, z (each axis keeps its own coefficients).
///
/// # Safety
///
/// `out` writable `FoaicFoaicMeasCartesian3` storage; each `axis_*` NULL or a readable constructed
/// `FoaicFoaicMeas`. On error `out` is marked unconstructed and the error names the axis.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_cartesian3_new(
    out: *mut FoaicFoaicMeasCartesian3,
    axis_x: *const FoaicFoaicMeas,
    axis_y: *const FoaicFoaicMeas,
    axis_z: *const FoaicFoaicMeas,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_new(out, axis_x, axis_y, axis_z) }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicFoaicMeasCartesian3State` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_cartesian3_reset(
    state: *mut FoaicFoaicMeasCartesian3State,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
/// Cannot fail once the pointers are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeasCartesian3`; `state` a writable constructed
/// `FoaicFoaicMeasCartesian3State`; `samples` three readable `FoaicSample`s; `commands` three writable
/// `FoaicCommand`s; none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_cartesian3_step(
    controller: *const FoaicFoaicMeasCartesian3,
    state: *mut FoaicFoaicMeasCartesian3State,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_step(controller, state, samples, commands) }
}

/// The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` (N,
/// finite: `NON_FINITE("f_r")` otherwise), before the first sample.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeasCartesian3`; `f_r` three readable floats;
/// `commands` three writable `FoaicCommand`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_cartesian3_initial_command(
    controller: *const FoaicFoaicMeasCartesian3,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_initial_command(controller, f_r, commands) }
}

/// Groups three constructed `FoaicFoaicMeasGuarded` controllers (copied) into the three-axis controller
/// `out`, in axis order x, y, z (each axis keeps its own coefficients).
///
/// # Safety
///
/// `out` writable `FoaicFoaicMeasGuardedCartesian3` storage; each `axis_*` NULL or a readable constructed
/// `FoaicFoaicMeasGuarded`. On error `out` is marked unconstructed and the error names the axis.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_cartesian3_new(
    out: *mut FoaicFoaicMeasGuardedCartesian3,
    axis_x: *const FoaicFoaicMeasGuarded,
    axis_y: *const FoaicFoaicMeasGuarded,
    axis_z: *const FoaicFoaicMeasGuarded,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_new(out, axis_x, axis_y, axis_z) }
}

/// Resets (or first initialises) `state` to t = 0: estimates at their initial values, at
/// rest, guard out of its safe state. Needed once before the first step.
///
/// # Safety
///
/// `state` writable `FoaicFoaicMeasGuardedCartesian3State` storage (NULL: `NULL_POINTER("state")`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_cartesian3_reset(
    state: *mut FoaicFoaicMeasGuardedCartesian3State,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::reset(state) }
}

/// One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → `commands[i]`.
/// Cannot fail once the pointers are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeasGuardedCartesian3`; `state` a writable constructed
/// `FoaicFoaicMeasGuardedCartesian3State`; `samples` three readable `FoaicSample`s; `commands` three writable
/// `FoaicCommand`s; none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_cartesian3_step(
    controller: *const FoaicFoaicMeasGuardedCartesian3,
    state: *mut FoaicFoaicMeasGuardedCartesian3State,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_step(controller, state, samples, commands) }
}

/// The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` (N,
/// finite: `NON_FINITE("f_r")` otherwise), before the first sample.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeasGuardedCartesian3`; `f_r` three readable floats;
/// `commands` three writable `FoaicCommand`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_cartesian3_initial_command(
    controller: *const FoaicFoaicMeasGuardedCartesian3,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_initial_command(controller, f_r, commands) }
}

/// No new sample arrived on any axis in this period: the missed-sample rule of
/// `foaic_foaic_meas_guarded_missed` on each axis, `commands[i]` out. Cannot fail once the pointers
/// are valid; constant time.
///
/// # Safety
///
/// `controller` a readable constructed `FoaicFoaicMeasGuardedCartesian3`; `state` a writable
/// constructed `FoaicFoaicMeasGuardedCartesian3State`; `commands` three writable `FoaicCommand`s;
/// none overlapping. On error nothing is written and the state is unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn foaic_foaic_meas_guarded_cartesian3_missed(
    controller: *const FoaicFoaicMeasGuardedCartesian3,
    state: *mut FoaicFoaicMeasGuardedCartesian3State,
    commands: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: the contract above.
    unsafe { ops::cartesian_missed(controller, state, commands) }
}
