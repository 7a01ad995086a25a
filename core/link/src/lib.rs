//! # foaic-link — the processor-in-the-loop wire protocol of foaic
//!
//! One `no_std`, allocation-free crate used unchanged by both ends of a serial link: the host
//! simulator (`foaic-sim`'s `pil` module) and the firmware (`tests/firmware`, binary
//! `foaic-pil`). The host's simulated arm sends each sample, the firmware steps the configured
//! strategy once and answers with the command.
//!
//! **Why it lives under `core/`**: it ships on the target beside the core (the firmware links
//! it, the device state machine [`Device`] included), it depends on nothing but the core and
//! `no_std` crates, and the host only adds a transport around it. Keeping it out of
//! `host-sim` keeps the simulator's std dependencies off the target.
//!
//! ## Frames
//!
//! postcard serializes a [`Frame`] (version, sequence number, message); a CRC-16 protects it;
//! COBS (the `cobs` crate) delimits it with 0x00 ([`frame`] has the layout). Every frame is at
//! most [`MAX_FRAME`] = 32 bytes on the wire, delimiter included, whatever values it carries
//! (the sequence number and the cycle count have a fixed width; f32 are 4 bytes in postcard):
//!
//! | frame | body bytes | on the wire |
//! |---|---|---|
//! | `Sample` (host → device) | 1 + 2 + 1 + 12 = 16 | 20 |
//! | `Command` (device → host) | 1 + 2 + 1 + 20 + 1 + 2 = 27 | 31 |
//! | `ConfigureChunk` | 1 + 2 + 1 + 1 + 23 = 28 | 32 |
//! | `Error` | 1 + 2 + 1 + 1 + 2 = 7 | 11 |
//!
//! (body + 2 CRC bytes + 1 COBS overhead byte + the delimiter).
//!
//! **Baud rate for a 5 kHz loop.** One exchange moves 20 + 31 = 51 bytes, 510 bits on a UART at
//! 8N1 (10 bits per byte). The exchange is lock-step (the command of a sample is sent after the
//! whole sample arrived, and must be back within the period T = 200 µs, less the firmware's
//! few microseconds of work), so the link needs at least 510 / 200 µs = 2.55 Mbit/s: **3 Mbaud**
//! for 5 kHz (2.55 Mbit/s leaves no time for the firmware's work; at 3 Mbaud the bytes take
//! 170 µs of the 200). 921 600 baud carries 921 600 / 510 ≈ 1.8 kHz, 115 200 baud ≈ 226 Hz. A
//! USB-CDC port is not limited by its bit rate but by the host's polling latency (typically a
//! 1 ms frame on full-speed USB: ≤ 1 kHz lock-step; not measured here).
//!
//! ## Messages
//!
//! [`HostMessage`]: configure (begin + chunks of a [`Configuration`]: the strategy and its
//! coefficients from the core's `coefficients()`, the guard's limits if guarded), initial,
//! sample (f_e, x, f_r), missed (no new sample this period), reset. [`DeviceMessage`]: command
//! (x_d, x_r, k̂_e, x̂_e, u, status, cycles of the step), ack, error (an [`ErrorCode`]).
//! [`Device`] documents what the device answers to what.
#![cfg_attr(not(test), no_std)]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod configuration;
pub mod device;
pub mod frame;
mod le16;
pub mod message;
pub mod wire_guard;

pub use configuration::{Configuration, StrategyCoefficients, MAX_CONFIGURATION, SECTIONS};
pub use device::{CycleClock, Device, NoClock};
pub use frame::{decode, encode, Decoder, FrameError, MAX_FRAME};
pub use message::{DeviceMessage, ErrorCode, Frame, HostMessage, WireCommand, CHUNK, VERSION};
pub use wire_guard::{GuardLimits, WireStatus};
