//! The C mirror of `foaic::Status`, `foaic::Rejection`, the supervisor's
//! `foaic::safety::Mode` and `foaic::safety::Fault`, and of what `foaic::guard::GuardedState`
//! tells about the supervisor between samples (`FoaicSupervisor`): the only place in this crate
//! that knows their fields (extend it here when the core's status grows).

use foaic::guard::GuardedState;
use foaic::safety::{Fault, Mode};
use foaic::{Rejection, Status};

/// Why the input guard rejected a sample (`foaic::Rejection`; `FOAIC_REJECTION_NONE` when it
/// did not). Written by the library only.
#[repr(u8)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FoaicRejection {
    /// The sample was not rejected.
    #[default]
    None = 0,
    /// The measured force was NaN or infinite.
    ForceNotFinite = 1,
    /// The measured force was beyond the configured magnitude limit.
    ForceOutOfRange = 2,
    /// The measured force changed by more than a real contact can in one sample.
    ForceJump = 3,
    /// The measured position was NaN, infinite or outside the configured limits.
    PositionOutOfRange = 4,
    /// The desired force was NaN, infinite or outside the configured limits.
    ReferenceOutOfRange = 5,
    /// No sample arrived in this period (a `*_missed` call): the command coasted on the last
    /// accepted sample or held the last command.
    Missed = 6,
}

/// The supervisor's mode (`foaic::safety::Mode`; the state machine and its transitions are
/// listed in the core's `foaic::safety` docs). `FOAIC_MODE_UNGUARDED` from a controller
/// without the guard. Written by the library only.
#[repr(u8)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FoaicMode {
    /// The controller is not guarded: no supervisor.
    #[default]
    Unguarded = 0,
    /// Normal operation out of contact (including the tare before the first contact).
    Approach = 1,
    /// Normal operation in contact.
    Contact = 2,
    /// An overload started the protective retraction; the force is not yet below the release
    /// threshold.
    Overload = 3,
    /// Protective retraction with the force below the release threshold.
    Retracting = 4,
    /// Released: the clearance has been added and the command holds. Latched until reset.
    ReleasedHolding = 5,
    /// A sensor or controller fault: retracted by at most the maximum distance, holding.
    /// Latched until reset.
    Faulted = 6,
}

/// Why the supervisor faulted (`foaic::safety::Fault`); `FOAIC_FAULT_NONE` while it has not.
/// Written by the library only.
#[repr(u8)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FoaicFault {
    /// The supervisor has not faulted.
    #[default]
    None = 0,
    /// `max_rejected` samples in a row were rejected as implausible.
    RejectedSamples = 1,
    /// `missed.retract_after` periods in a row brought no sample.
    MissedSamples = 2,
    /// The wrapped strategy produced a non-finite command (defence in depth: with the input
    /// checks this cannot happen).
    NonFiniteCommand = 3,
    /// The tare's readings varied more than `tare.max_std` allows.
    TareRefused = 4,
    /// The protective retraction reached `retraction.max_distance` without a release.
    RetractionExhausted = 5,
}

/// The supervisor of a guarded controller as its state holds it between samples
/// (`foaic::guard::GuardedState`: `mode`, `fault`, `in_safe_state`, `bias`), for a firmware's
/// safety layer: read it with `*_guarded_supervisor`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicSupervisor {
    /// The supervisor's mode (the one the last command's `status.mode` reported;
    /// `FOAIC_MODE_APPROACH` after a reset).
    pub mode: FoaicMode,
    /// Why it faulted, once it has (`FOAIC_FAULT_NONE` otherwise). Latched until reset.
    pub fault: FoaicFault,
    /// In a protective mode (overload, retracting, released-holding, faulted): the strategy no
    /// longer drives the command. Latched until reset.
    pub safe_state: bool,
    /// The sensor bias the tare found and removes from every reading, N (0 before the tare
    /// completes or without one).
    pub bias: f32,
}

impl<St: Default> From<&GuardedState<St>> for FoaicSupervisor {
    fn from(s: &GuardedState<St>) -> Self {
        FoaicSupervisor {
            mode: mode_to(s.mode()),
            fault: match s.fault() {
                None => FoaicFault::None,
                Some(Fault::RejectedSamples) => FoaicFault::RejectedSamples,
                Some(Fault::MissedSamples) => FoaicFault::MissedSamples,
                Some(Fault::NonFiniteCommand) => FoaicFault::NonFiniteCommand,
                Some(Fault::TareRefused) => FoaicFault::TareRefused,
                Some(Fault::RetractionExhausted) => FoaicFault::RetractionExhausted,
            },
            safe_state: s.in_safe_state(),
            bias: s.bias(),
        }
    }
}

#[inline(always)]
fn mode_to(m: Mode) -> FoaicMode {
    match m {
        Mode::Approach => FoaicMode::Approach,
        Mode::Contact => FoaicMode::Contact,
        Mode::Overload => FoaicMode::Overload,
        Mode::Retracting => FoaicMode::Retracting,
        Mode::ReleasedHolding => FoaicMode::ReleasedHolding,
        Mode::Faulted => FoaicMode::Faulted,
    }
}

/// Flags of one sample (`foaic::Status`). All zero is a normal sample out of contact.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FoaicStatus {
    /// The measured force exceeded the contact threshold (or is positive without gating).
    pub in_contact: bool,
    /// A displacement, velocity, output or estimator bound was active in this sample.
    pub saturated: bool,
    /// The supervisor is in a protective mode (overload, retracting, released-holding,
    /// faulted): the strategy no longer drives the command. Latched until reset.
    pub safe_state: bool,
    /// Why the guard rejected this sample (the last good command was held), if it did.
    pub rejection: FoaicRejection,
    /// The supervisor's mode (`FOAIC_MODE_UNGUARDED` without the guard).
    pub mode: FoaicMode,
}

impl From<Status> for FoaicStatus {
    #[inline(always)]
    fn from(s: Status) -> Self {
        FoaicStatus {
            in_contact: s.in_contact,
            saturated: s.saturated,
            safe_state: s.safe_state(),
            rejection: match s.rejected {
                None => FoaicRejection::None,
                Some(Rejection::ForceNotFinite) => FoaicRejection::ForceNotFinite,
                Some(Rejection::ForceOutOfRange) => FoaicRejection::ForceOutOfRange,
                Some(Rejection::ForceJump) => FoaicRejection::ForceJump,
                Some(Rejection::PositionOutOfRange) => FoaicRejection::PositionOutOfRange,
                Some(Rejection::ReferenceOutOfRange) => FoaicRejection::ReferenceOutOfRange,
                Some(Rejection::Missed) => FoaicRejection::Missed,
            },
            mode: s.mode.map_or(FoaicMode::Unguarded, mode_to),
        }
    }
}

impl From<FoaicStatus> for Status {
    #[inline(always)]
    fn from(s: FoaicStatus) -> Self {
        Status {
            in_contact: s.in_contact,
            saturated: s.saturated,
            rejected: match s.rejection {
                FoaicRejection::None => None,
                FoaicRejection::ForceNotFinite => Some(Rejection::ForceNotFinite),
                FoaicRejection::ForceOutOfRange => Some(Rejection::ForceOutOfRange),
                FoaicRejection::ForceJump => Some(Rejection::ForceJump),
                FoaicRejection::PositionOutOfRange => Some(Rejection::PositionOutOfRange),
                FoaicRejection::ReferenceOutOfRange => Some(Rejection::ReferenceOutOfRange),
                FoaicRejection::Missed => Some(Rejection::Missed),
            },
            mode: match s.mode {
                FoaicMode::Unguarded => None,
                FoaicMode::Approach => Some(Mode::Approach),
                FoaicMode::Contact => Some(Mode::Contact),
                FoaicMode::Overload => Some(Mode::Overload),
                FoaicMode::Retracting => Some(Mode::Retracting),
                FoaicMode::ReleasedHolding => Some(Mode::ReleasedHolding),
                FoaicMode::Faulted => Some(Mode::Faulted),
            },
        }
    }
}
