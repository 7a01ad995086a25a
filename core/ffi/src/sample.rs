//! The per-sample exchange with the position loop: [`FoaicSample`] in, [`FoaicCommand`] out
//! (the C mirrors of `foaic::Sample` and `foaic::Command`, same fields, same units).

use crate::status::{FoaicMode, FoaicStatus};
use core::mem::{align_of, offset_of, size_of};
use foaic::{Command, Sample};

/// One control sample (`foaic::Sample`): what the controller reads from the sensors and the
/// task. Any values are accepted; what an unguarded strategy does with non-finite ones is the
/// core's documented safe behaviour, a guarded one rejects them.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicSample {
    /// Measured contact force `f_e` along the contact axis, N (positive while pressing, eq. 6).
    pub f_e: f32,
    /// Measured end-effector position `x` along the contact axis, m (grows into the surface).
    pub x: f32,
    /// Desired contact force `f_r`, N.
    pub f_r: f32,
}

/// What the controller commands for one sample (`foaic::Command`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FoaicCommand {
    /// Commanded position `x_d = x_r + Δx` for the inner position loop, m (eq. 3).
    pub x_d: f32,
    /// Reference trajectory `x_r`, m (eq. 14 with fixed estimates for CIC, eq. 24 otherwise).
    pub x_r: f32,
    /// Current stiffness estimate `k̂_e`, N/m.
    pub k_e_hat: f32,
    /// Current surface-position estimate `x̂_e`, m.
    pub x_e_hat: f32,
    /// Force input `u` of the impedance model (eq. 4 / 37), N.
    pub u: f32,
    /// Flags of this sample.
    pub status: FoaicStatus,
}

// `FoaicCommand::write_to` stores the status's first four bytes as one aligned word.
const _: () = assert!(
    offset_of!(FoaicCommand, status) % align_of::<u32>() == 0
        && align_of::<FoaicCommand>() >= align_of::<u32>()
        && offset_of!(FoaicStatus, in_contact) == 0
        && offset_of!(FoaicStatus, saturated) == 1
        && offset_of!(FoaicStatus, safe_state) == 2
        && offset_of!(FoaicStatus, rejection) == 3
        && offset_of!(FoaicStatus, mode) == 4
        && size_of::<FoaicMode>() == 1
);

// The one raw write of this crate outside `storage.rs`: a command through a checked pointer.
#[allow(unsafe_code)]
impl FoaicCommand {
    /// Writes the command to `out`: the five floats, then the status as one 32-bit word of its
    /// first four bytes (`in_contact`, `saturated`, `safe_state`, `rejection`, in memory order
    /// on either endianness) and the `mode` byte. The same bytes as `out.write(self)`, in two
    /// stores for the status instead of the compiler's one per flag: the plain step's budget
    /// (`tests/run`) counts every instruction.
    ///
    /// # Safety
    /// `out` is non-null, aligned and writable for a `FoaicCommand`.
    #[inline(always)]
    pub(crate) unsafe fn write_to(self, out: *mut FoaicCommand) {
        let s = self.status;
        let flags = u32::from_ne_bytes([
            u8::from(s.in_contact),
            u8::from(s.saturated),
            u8::from(s.safe_state),
            s.rejection as u8,
        ]);
        // SAFETY: `out` is valid for writes (the contract); every place is a field of it,
        // the status word at an offset aligned for a `u32` (the assertion above) and
        // covering exactly the status's first four fields, each a byte.
        unsafe {
            (&raw mut (*out).x_d).write(self.x_d);
            (&raw mut (*out).x_r).write(self.x_r);
            (&raw mut (*out).k_e_hat).write(self.k_e_hat);
            (&raw mut (*out).x_e_hat).write(self.x_e_hat);
            (&raw mut (*out).u).write(self.u);
            (&raw mut (*out).status).cast::<u32>().write(flags);
            (&raw mut (*out).status.mode).write(s.mode);
        }
    }
}

impl From<FoaicSample> for Sample {
    #[inline(always)]
    fn from(s: FoaicSample) -> Self {
        Sample {
            f_e: s.f_e,
            x: s.x,
            f_r: s.f_r,
        }
    }
}

impl From<Sample> for FoaicSample {
    #[inline(always)]
    fn from(s: Sample) -> Self {
        FoaicSample {
            f_e: s.f_e,
            x: s.x,
            f_r: s.f_r,
        }
    }
}

impl From<FoaicCommand> for Command {
    #[inline(always)]
    fn from(c: FoaicCommand) -> Self {
        Command {
            x_d: c.x_d,
            x_r: c.x_r,
            k_e_hat: c.k_e_hat,
            x_e_hat: c.x_e_hat,
            u: c.u,
            status: c.status.into(),
        }
    }
}

impl From<Command> for FoaicCommand {
    #[inline(always)]
    fn from(c: Command) -> Self {
        FoaicCommand {
            x_d: c.x_d,
            x_r: c.x_r,
            k_e_hat: c.k_e_hat,
            x_e_hat: c.x_e_hat,
            u: c.u,
            status: c.status.into(),
        }
    }
}
