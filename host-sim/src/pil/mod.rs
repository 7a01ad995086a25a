//! Processor-in-the-loop: the simulator's closed loop driving the firmware (`foaic-pil`, in
//! `tests/firmware`) over a serial link, with the wire protocol of the `foaic-link` crate.
//!
//! One concept per file: [`transport`] (the byte stream: a Unix or TCP socket to QEMU's serial
//! chardev, or a serial port), [`qemu`] (starts QEMU `mps2-an386` with the firmware image),
//! [`configure`] (a scenario's strategy as the wire configuration: the coefficients the core's
//! `coefficients()` makes from the same configurations as the in-process run), [`client`] (the
//! lock-step exchange with its timeout), [`bad_frames`] (garbage against the running firmware), [`check`] (runs a scenario through the link and
//! compares every command with the in-process run), [`command`] (`foaic-sim pil`), [`compare`] (`foaic-sim compare --controller pil`).

pub mod bad_frames;
pub mod check;
pub mod client;
pub mod command;
pub mod compare;
pub mod configure;
pub mod qemu;
pub mod transport;
