//! The operations every controller type of the C API shares (construct, reset, step, initial
//! command; the same for the 3-axis Cartesian form), written once over [`Object`]s. The
//! exported functions of `controllers.rs` are one-line instances of these.
#![allow(unsafe_code)]

use crate::error::{FoaicCode, FoaicError};
use crate::sample::{FoaicCommand, FoaicSample};
use crate::status::FoaicSupervisor;
use crate::storage::{self, Object};
use foaic::cartesian::{Cartesian, CartesianState};
use foaic::guard::{Guarded, GuardedState};
use foaic::Strategy;

/// Axes of the Cartesian form of the C API.
pub(crate) const AXES: usize = 3;

/// A desired force `f_r` (N) for an initial command: finite, or `NON_FINITE("f_r")`.
fn finite_f_r(f_r: f32) -> Result<f32, FoaicError> {
    if f_r.is_finite() {
        Ok(f_r)
    } else {
        Err(FoaicError::new(FoaicCode::NonFinite, "f_r"))
    }
}

/// The error of a [`step`] whose pointers failed its combined test (see
/// [`storage::object_fault`]): the same tests one by one, so one of them fails (the fallback,
/// `NOT_CONSTRUCTED("controller")` as in `storage::get`, is never taken; never `OK`, which
/// would report a step that did not run).
///
/// # Safety
/// As [`step`].
#[inline(always)]
unsafe fn step_error<C: Object, St: Object>(
    controller: *const C,
    state: *mut St,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: forwarded contract.
    unsafe { storage::fault_of(controller, "controller") }
        .or_else(|| unsafe { storage::fault_of(state.cast_const(), "state") })
        .or_else(|| storage::check(command, "command").err())
        .unwrap_or(FoaicError::new(FoaicCode::NotConstructed, "controller"))
}

/// Resets (or initialises) the state object `state` to its t = 0 value.
///
/// # Safety
/// `state` is NULL or points to writable storage of its type.
pub(crate) unsafe fn reset<St: Object>(state: *mut St) -> FoaicError
where
    St::Value: Default,
{
    // SAFETY: forwarded contract.
    unsafe { storage::construct(state, "state", || Ok(St::Value::default())) }
}

/// Starts the state object `state` for the desired force `f_r` (N, finite): the strategy's
/// `Strategy::initial_state(f_r)`, the state at t = 0 with the first step's own work done (the
/// guard's initial command, follower at rest and ramp start), so that no step carries it. The
/// commands are those of a reset state whose first sample has this `f_r`. The controller and
/// `f_r` are checked before `state` is written: on error nothing is written.
///
/// # Safety
/// `controller` is NULL or readable storage of its type; `state` is NULL or writable storage
/// of its type; they do not overlap.
pub(crate) unsafe fn initial_state<C: Object, St: Object>(
    controller: *const C,
    f_r: f32,
    state: *mut St,
) -> FoaicError
where
    C::Value: Strategy<State = St::Value>,
{
    // SAFETY: forwarded contract.
    let c = match unsafe { storage::get(controller, "controller") } {
        Ok(c) => c,
        Err(e) => return e,
    };
    let f_r = match finite_f_r(f_r) {
        Ok(f_r) => f_r,
        Err(e) => return e,
    };
    // SAFETY: forwarded contract.
    unsafe { storage::construct(state, "state", || Ok(c.initial_state(f_r))) }
}

/// One sample of the controller object `controller` on the state object `state`.
///
/// # Safety
/// `controller` and `state` are NULL or point to readable (and for `state` writable) storage
/// of their types that do not overlap each other or `command`; `command` is NULL or writable.
#[inline(always)]
pub(crate) unsafe fn step<C: Object, St: Object>(
    controller: *const C,
    state: *mut St,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) -> FoaicError
where
    C::Value: Strategy<State = St::Value>,
{
    // The tests of the success path: the three NULL tests one by one, each with an error path
    // of its own (three `cbz` on the M4F; merged into one test they took five instructions),
    // then one combined test (the three pointers aligned, both tags); each error path finds
    // the first fault in the order controller, state, command (as `step_error` does, out of
    // line, for the combined test). `verdict` is the return value, set before the tests and
    // overwritten only by an error, which returns at once: the compiler writes it to the
    // caller's return slot first, so neither that slot's pointer nor the sample is held
    // across the step or the error call (one callee-saved register less, no stack padding,
    // no copy of `f_r`: 3 instructions per call on the M4F).
    let mut verdict = FoaicError::OK;
    if controller.is_null() {
        verdict = FoaicError::new(FoaicCode::NullPointer, "controller");
        return verdict;
    }
    if state.is_null() {
        // SAFETY: forwarded contract.
        verdict = unsafe { storage::inline_fault(controller, "controller") }
            .unwrap_or(FoaicError::new(FoaicCode::NullPointer, "state"));
        return verdict;
    }
    if command.is_null() {
        // SAFETY: forwarded contract.
        verdict = unsafe {
            storage::inline_fault(controller, "controller")
                .or_else(|| storage::inline_fault(state.cast_const(), "state"))
        }
        .unwrap_or(FoaicError::new(FoaicCode::NullPointer, "command"));
        return verdict;
    }
    // SAFETY: the tags are read only once the pointers are non-null (above) and aligned
    // (short-circuit); readable by the forwarded contract.
    if !(storage::aligned3(controller, state, command)
        && unsafe { storage::tagged(controller) && storage::tagged(state.cast_const()) })
    {
        // SAFETY: forwarded contract.
        verdict = unsafe { step_error(controller, state, command) };
        return verdict;
    }
    // SAFETY: the three pointers checked just above; the rest is the forwarded contract.
    unsafe { step_checked(controller, state, sample, command) };
    verdict
}

/// [`step`] through a shared instance of the step after the tests: the same tests (and the
/// same errors), then `checked` (the library's one out-of-line instance of that step, which
/// the guarded and Cartesian objects call too: `via_export.rs`) as a tail call, its verdict
/// (`OK`) the call's.
///
/// # Safety
/// As [`step`]; `checked` has the contract of [`step_checked`] for these types.
#[inline(always)]
pub(crate) unsafe fn step_shared<C: Object, St: Object>(
    controller: *const C,
    state: *mut St,
    sample: FoaicSample,
    command: *mut FoaicCommand,
    checked: CheckedStep<C, St>,
) -> FoaicError {
    // The tests of `step`, written out again: factored into one function shared by both, the
    // plain call took one instruction more (measured).
    if controller.is_null() {
        return FoaicError::new(FoaicCode::NullPointer, "controller");
    }
    if state.is_null() {
        // SAFETY: forwarded contract.
        return unsafe { storage::inline_fault(controller, "controller") }
            .unwrap_or(FoaicError::new(FoaicCode::NullPointer, "state"));
    }
    if command.is_null() {
        // SAFETY: forwarded contract.
        return unsafe {
            storage::inline_fault(controller, "controller")
                .or_else(|| storage::inline_fault(state.cast_const(), "state"))
        }
        .unwrap_or(FoaicError::new(FoaicCode::NullPointer, "command"));
    }
    // SAFETY: the tags are read only once the pointers are non-null (above) and aligned
    // (short-circuit); readable by the forwarded contract.
    if !(storage::aligned3(controller, state, command)
        && unsafe { storage::tagged(controller) && storage::tagged(state.cast_const()) })
    {
        // SAFETY: forwarded contract.
        return unsafe { shared_step_error(controller, state, command) };
    }
    // SAFETY: the three pointers checked just above; the rest is the forwarded contract.
    unsafe { checked(controller, state, sample, command) }
}

/// A shared, out-of-line instance of [`step_checked`] (`via_export.rs`): `OK` on the pointers
/// [`step`]'s tests accept.
pub(crate) type CheckedStep<C, St> =
    unsafe extern "C" fn(*const C, *mut St, FoaicSample, *mut FoaicCommand) -> FoaicError;

/// [`step_error`] out of line, for [`step_shared`]: only its error paths then need the frame
/// of a call, the path through `checked` none.
///
/// # Safety
/// As [`step`].
#[cold]
#[inline(never)]
unsafe fn shared_step_error<C: Object, St: Object>(
    controller: *const C,
    state: *mut St,
    command: *mut FoaicCommand,
) -> FoaicError {
    // SAFETY: forwarded contract.
    unsafe { step_error(controller, state, command) }
}

/// The step once [`step`]'s tests passed: the strategy's step on the two objects' values, the
/// command written to `command`.
///
/// # Safety
/// `controller` and `state` are non-null, aligned and constructed objects of their types
/// (their tags checked), readable (and for `state` exclusively writable), not overlapping each
/// other or `command`; `command` is non-null, aligned and writable.
#[inline(always)]
pub(crate) unsafe fn step_checked<C: Object, St: Object>(
    controller: *const C,
    state: *mut St,
    sample: FoaicSample,
    command: *mut FoaicCommand,
) where
    C::Value: Strategy<State = St::Value>,
{
    // SAFETY: the contract: both objects constructed, `state` exclusively writable.
    let (c, s) = unsafe { (storage::value(controller), storage::value_mut(state)) };
    let out = FoaicCommand::from(c.step(s, sample.into()));
    // SAFETY: `command` non-null, aligned and writable by the contract.
    unsafe { out.write_to(command) };
}

/// No new sample arrived in this period: the guarded controller's missed-sample rule
/// (`Guarded::step_missed`: coast, hold, then the faulted retraction; a retraction continues).
///
/// # Safety
/// As [`step`].
pub(crate) unsafe fn missed<C, St, S>(
    controller: *const C,
    state: *mut St,
    command: *mut FoaicCommand,
) -> FoaicError
where
    S: Strategy,
    C: Object<Value = Guarded<S>>,
    St: Object<Value = GuardedState<S::State>>,
{
    // SAFETY: forwarded contract.
    let (c, s) = match unsafe {
        (
            storage::get(controller, "controller"),
            storage::get_mut(state, "state"),
        )
    } {
        (Ok(c), Ok(s)) => (c, s),
        (Err(e), _) | (_, Err(e)) => return e,
    };
    if let Err(e) = storage::check(command, "command") {
        return e;
    }
    let out = c.step_missed(s).into();
    // SAFETY: `command` checked non-null and aligned, writable by the contract.
    unsafe { command.write(out) };
    FoaicError::OK
}

/// The at-rest command for the desired force `f_r` (N, finite) before the first sample.
///
/// # Safety
/// `controller` is NULL or readable storage of its type; `command` is NULL or writable.
pub(crate) unsafe fn initial_command<C: Object>(
    controller: *const C,
    f_r: f32,
    command: *mut FoaicCommand,
) -> FoaicError
where
    C::Value: Strategy,
{
    // SAFETY: forwarded contract.
    let c = match unsafe { storage::get(controller, "controller") } {
        Ok(c) => c,
        Err(e) => return e,
    };
    match finite_f_r(f_r) {
        // SAFETY: forwarded contract.
        Ok(f_r) => unsafe { storage::write(command, "command", c.initial_command(f_r).into()) },
        Err(e) => e,
    }
}

/// Groups three constructed single-axis controllers into the Cartesian object `out`.
///
/// # Safety
/// `out` is NULL or writable storage of its type; each axis NULL or readable storage of its.
pub(crate) unsafe fn cartesian_new<C, A, W>(
    out: *mut C,
    axis_x: *const A,
    axis_y: *const A,
    axis_z: *const A,
) -> FoaicError
where
    A: Object,
    W: Strategy + FromAxis<A::Value>,
    C: Object<Value = Cartesian<W, AXES>>,
{
    // SAFETY: forwarded contract.
    unsafe {
        storage::construct(out, "out", || {
            Ok(Cartesian::new([
                W::from_axis(storage::get(axis_x, "axis_x")?)?,
                W::from_axis(storage::get(axis_y, "axis_y")?)?,
                W::from_axis(storage::get(axis_z, "axis_z")?)?,
            ]))
        })
    }
}

/// How a Cartesian object takes a copy of a constructed single-axis controller `A` as one of
/// its axes: the value itself, or the same controller in the type the Cartesian object holds
/// (`via_export.rs`).
pub(crate) trait FromAxis<A>: Sized {
    /// The axis from the single-axis controller `axis`.
    fn from_axis(axis: &A) -> Result<Self, FoaicError>;
}

impl<T: Copy> FromAxis<T> for T {
    fn from_axis(axis: &T) -> Result<T, FoaicError> {
        Ok(*axis)
    }
}

/// One sample on each of the three axes: `samples[i]` → `commands[i]`.
///
/// # Safety
/// As [`step`]; `samples` is NULL or three readable samples, `commands` NULL or three
/// writable commands.
pub(crate) unsafe fn cartesian_step<C, St, A>(
    controller: *const C,
    state: *mut St,
    samples: *const FoaicSample,
    commands: *mut FoaicCommand,
) -> FoaicError
where
    A: Strategy,
    C: Object<Value = Cartesian<A, AXES>>,
    St: Object<Value = CartesianState<A::State, AXES>>,
{
    // SAFETY: forwarded contract.
    let (c, s, samples) = match unsafe {
        (
            storage::get(controller, "controller"),
            storage::get_mut(state, "state"),
            storage::read_array::<FoaicSample, AXES>(samples, "samples"),
        )
    } {
        (Ok(c), Ok(s), Ok(samples)) => (c, s, samples),
        (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return e,
    };
    if let Err(e) = storage::check(commands, "commands") {
        return e;
    }
    let out = c.step(s, samples.map(Into::into)).map(Into::into);
    // SAFETY: `commands` checked non-null and aligned, three writable commands by contract.
    unsafe { storage::write(commands.cast::<[FoaicCommand; AXES]>(), "commands", out) }
}

/// The Cartesian controller and its three desired forces (N, each finite), as the calls that
/// start at a desired force read them: the first error in the order controller, `f_r`, then
/// the first non-finite axis.
///
/// # Safety
/// `controller` NULL or readable storage of its type; `f_r` NULL or three readable floats.
unsafe fn cartesian_references<'a, C, A>(
    controller: *const C,
    f_r: *const f32,
) -> Result<(&'a Cartesian<A, AXES>, [f32; AXES]), FoaicError>
where
    A: Strategy,
    C: Object<Value = Cartesian<A, AXES>>,
{
    // SAFETY: forwarded contract.
    let (c, f_r) = match unsafe {
        (
            storage::get(controller, "controller"),
            storage::read_array::<f32, AXES>(f_r, "f_r"),
        )
    } {
        (Ok(c), Ok(f)) => (c, *f),
        (Err(e), _) | (_, Err(e)) => return Err(e),
    };
    for f in f_r {
        finite_f_r(f)?;
    }
    Ok((c, f_r))
}

/// The at-rest commands of the three axes for the desired forces `f_r[i]` (N, finite).
///
/// # Safety
/// `controller` NULL or readable storage of its type; `f_r` NULL or three readable floats;
/// `commands` NULL or three writable commands.
pub(crate) unsafe fn cartesian_initial_command<C, A>(
    controller: *const C,
    f_r: *const f32,
    commands: *mut FoaicCommand,
) -> FoaicError
where
    A: Strategy,
    C: Object<Value = Cartesian<A, AXES>>,
{
    // SAFETY: forwarded contract.
    let (c, f_r) = match unsafe { cartesian_references::<C, A>(controller, f_r) } {
        Ok(v) => v,
        Err(e) => return e,
    };
    let out = c.initial_command(f_r).map(Into::into);
    // SAFETY: forwarded contract.
    unsafe { storage::write(commands.cast::<[FoaicCommand; AXES]>(), "commands", out) }
}

/// Starts the Cartesian state object `state` with axis `i` at the desired force `f_r[i]` (N,
/// finite): [`initial_state`] per axis. On error nothing is written.
///
/// # Safety
/// `controller` NULL or readable storage of its type; `f_r` NULL or three readable floats;
/// `state` NULL or writable storage of its type; none overlapping.
pub(crate) unsafe fn cartesian_initial_state<C, St, A>(
    controller: *const C,
    f_r: *const f32,
    state: *mut St,
) -> FoaicError
where
    A: Strategy,
    C: Object<Value = Cartesian<A, AXES>>,
    St: Object<Value = CartesianState<A::State, AXES>>,
{
    // SAFETY: forwarded contract.
    let (c, f_r) = match unsafe { cartesian_references::<C, A>(controller, f_r) } {
        Ok(v) => v,
        Err(e) => return e,
    };
    // SAFETY: forwarded contract.
    unsafe {
        storage::construct(state, "state", || {
            let mut out = CartesianState::<A::State, AXES>::default();
            for ((st, axis), f) in out.axes.iter_mut().zip(c.axes()).zip(f_r) {
                *st = axis.initial_state(f);
            }
            Ok(out)
        })
    }
}

/// No new sample arrived on any axis in this period: the missed-sample rule on each axis,
/// `commands[i]` out.
///
/// # Safety
/// As [`cartesian_step`], without `samples`.
pub(crate) unsafe fn cartesian_missed<C, St, S>(
    controller: *const C,
    state: *mut St,
    commands: *mut FoaicCommand,
) -> FoaicError
where
    S: Strategy,
    C: Object<Value = Cartesian<Guarded<S>, AXES>>,
    St: Object<Value = CartesianState<GuardedState<S::State>, AXES>>,
{
    // SAFETY: forwarded contract.
    let (c, s) = match unsafe {
        (
            storage::get(controller, "controller"),
            storage::get_mut(state, "state"),
        )
    } {
        (Ok(c), Ok(s)) => (c, s),
        (Err(e), _) | (_, Err(e)) => return e,
    };
    if let Err(e) = storage::check(commands, "commands") {
        return e;
    }
    let mut out = [FoaicCommand::default(); AXES];
    for ((axis, st), cmd) in c.axes().iter().zip(s.axes.iter_mut()).zip(out.iter_mut()) {
        *cmd = axis.step_missed(st).into();
    }
    // SAFETY: forwarded contract.
    unsafe { storage::write(commands.cast::<[FoaicCommand; AXES]>(), "commands", out) }
}

/// The supervisor of the guarded state object `state` into `*out`.
///
/// # Safety
/// `state` NULL or readable storage of its type; `out` NULL or a writable `FoaicSupervisor`.
pub(crate) unsafe fn supervisor<St, I>(state: *const St, out: *mut FoaicSupervisor) -> FoaicError
where
    I: Default,
    St: Object<Value = GuardedState<I>>,
{
    // SAFETY: forwarded contract.
    match unsafe { storage::get(state, "state") } {
        // SAFETY: forwarded contract.
        Ok(s) => unsafe { storage::write(out, "out", s.into()) },
        Err(e) => e,
    }
}

/// The supervisors of the three axes of the guarded Cartesian state object `state` into
/// `out[0..3]`.
///
/// # Safety
/// `state` NULL or readable storage of its type; `out` NULL or three writable
/// `FoaicSupervisor`s.
pub(crate) unsafe fn cartesian_supervisor<St, I>(
    state: *const St,
    out: *mut FoaicSupervisor,
) -> FoaicError
where
    I: Default,
    St: Object<Value = CartesianState<GuardedState<I>, AXES>>,
{
    // SAFETY: forwarded contract.
    match unsafe { storage::get(state, "state") } {
        // SAFETY: forwarded contract.
        Ok(s) => unsafe {
            storage::write(
                out.cast::<[FoaicSupervisor; AXES]>(),
                "out",
                s.axes.each_ref().map(FoaicSupervisor::from),
            )
        },
        Err(e) => e,
    }
}
