//! The messages of the protocol, host → device ([`HostMessage`]) and device → host
//! ([`DeviceMessage`]), and the [`Frame`] header (version, sequence number) every one travels
//! in. The exchange is lock-step: the host sends one frame and the device answers it with
//! exactly one frame carrying the same sequence number (or, for a frame it could not read, an
//! [`DeviceMessage::Error`]).

use crate::wire_guard::WireStatus;
use foaic::Command;
use serde::{Deserialize, Serialize};

/// The protocol version every frame carries; a device answers any other with
/// [`ErrorCode::WrongVersion`]. Version 2 is the frame of [`crate::frame`] (body and CRC
/// COBS-encoded directly); version 1 wrapped the body in a postcard byte slice (one length
/// byte more per frame).
pub const VERSION: u8 = 2;

/// Bytes of the serialized configuration in one [`HostMessage::ConfigureChunk`]: the largest
/// that keeps a chunk frame within [`crate::MAX_FRAME`] (see the crate docs for the budget).
pub const CHUNK: usize = 23;

/// A message with its header. Serialized by postcard as version (1 byte), sequence number
/// (2 bytes, little-endian), then the message (its variant index as one byte, then its fields).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Frame<M> {
    /// [`VERSION`] when sent by this crate.
    pub version: u8,
    /// Sequence number: the host counts its frames (wrapping at 2¹⁶), the device answers with
    /// the number of the frame it answers.
    #[serde(with = "crate::le16")]
    pub seq: u16,
    /// The message.
    pub message: M,
}

/// Host → device.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum HostMessage {
    /// Starts a configuration of `length` bytes (a serialized [`crate::Configuration`]), sent
    /// next in [`HostMessage::ConfigureChunk`]s. Drops the current configuration. Answer:
    /// [`DeviceMessage::Ack`].
    ConfigureBegin {
        /// Bytes of the serialized configuration.
        length: u16,
    },
    /// The `index`-th (from 0) [`CHUNK`] bytes of the configuration; the last chunk is
    /// zero-padded. Answer: [`DeviceMessage::Ack`]; after the last chunk the device builds the
    /// strategy from the coefficients and answers `Ack` only if they were accepted.
    ConfigureChunk {
        /// Position of the chunk, from 0.
        index: u8,
        /// The bytes.
        data: [u8; CHUNK],
    },
    /// The command before the first sample (`x_d = x_r(0)` for `f_r(0)`, eq. 24). Answer:
    /// [`DeviceMessage::Command`].
    Initial {
        /// Desired force `f_r(0)`, N.
        f_r: f32,
    },
    /// One sample: the strategy steps once. Answer: [`DeviceMessage::Command`].
    Sample {
        /// Measured contact force `f_e`, N.
        f_e: f32,
        /// Measured position `x` along the contact axis, m.
        x: f32,
        /// Desired force `f_r`, N.
        f_r: f32,
    },
    /// No new sample this period (the sensor was silent). The device holds its last command
    /// (the core has no missed-sample step yet). Answer: [`DeviceMessage::Command`].
    Missed,
    /// Back to t = 0: the strategy's state is reset, its configuration kept. Accepted with
    /// any sequence number (the re-synchronisation point). Answer: [`DeviceMessage::Ack`].
    Reset,
}

/// Device → host.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum DeviceMessage {
    /// The command for a sample (or the initial command, or the held one).
    Command(WireCommand),
    /// A configure or reset frame was accepted.
    Ack,
    /// The frame could not be served.
    Error {
        /// Why.
        code: ErrorCode,
        /// The sequence number the device expects next.
        #[serde(with = "crate::le16")]
        expected: u16,
    },
}

/// `foaic::Command` on the wire, with the cost of the step that produced it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WireCommand {
    /// Commanded position `x_d`, m.
    pub x_d: f32,
    /// Reference trajectory `x_r`, m.
    pub x_r: f32,
    /// Stiffness estimate `k̂_e`, N/m.
    pub k_e_hat: f32,
    /// Surface-position estimate `x̂_e`, m.
    pub x_e_hat: f32,
    /// Force input `u`, N.
    pub u: f32,
    /// The status flags.
    pub status: WireStatus,
    /// Core-clock cycles the strategy's step took, counted by the board's clock (SysTick on a
    /// Cortex-M), saturated at 65 535; 0 for a held command.
    #[serde(with = "crate::le16")]
    pub cycles: u16,
}

impl WireCommand {
    /// `cmd` with the cycle count of its step.
    pub fn new(cmd: &Command, cycles: u32) -> Self {
        Self {
            x_d: cmd.x_d,
            x_r: cmd.x_r,
            k_e_hat: cmd.k_e_hat,
            x_e_hat: cmd.x_e_hat,
            u: cmd.u,
            status: cmd.status.into(),
            cycles: u16::try_from(cycles).unwrap_or(u16::MAX),
        }
    }

    /// The command back; `None` if the status byte is not a valid status.
    pub fn command(&self) -> Option<Command> {
        Some(Command {
            x_d: self.x_d,
            x_r: self.x_r,
            k_e_hat: self.k_e_hat,
            x_e_hat: self.x_e_hat,
            u: self.u,
            status: self.status.status()?,
        })
    }
}

/// Why a device could not serve a frame ([`DeviceMessage::Error`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ErrorCode {
    /// The frame's CRC did not match its bytes.
    Corrupt,
    /// The bytes between two delimiters are not a frame (bad COBS, truncated, unknown
    /// message, bad field).
    Malformed,
    /// More than [`crate::MAX_FRAME`] bytes arrived without a delimiter.
    Oversized,
    /// The frame's version is not [`VERSION`].
    WrongVersion,
    /// The sequence number is not the expected one (the frame was not served).
    OutOfOrder,
    /// A sample, initial or missed frame before a configuration was accepted.
    NotConfigured,
    /// A chunk without a begin, out of order, or beyond the announced length; or a length
    /// above [`crate::MAX_CONFIGURATION`].
    ConfigureSequence,
    /// The configuration did not deserialize, or the core rejected its coefficients.
    ConfigurationRejected,
    /// A missed-sample frame before any command to hold.
    NoCommandYet,
}
