//! What a configure sequence carries: the strategy with its precomputed coefficients (made on
//! the host by the core's `coefficients()`), and the guard's limits if it is guarded. The
//! serialized [`Configuration`] is longer than a frame, so it travels as a
//! [`HostMessage::ConfigureBegin`] and [`CHUNK`]-byte [`HostMessage::ConfigureChunk`]s, and the
//! device's [`Assembler`] puts it back together.

use crate::message::{ErrorCode, HostMessage, CHUNK};
use crate::wire_guard::GuardLimits;
use foaic::strategy::{AicCoefficients, CicCoefficients, FoaicCoefficients, VicCoefficients};
use serde::{Deserialize, Serialize};

/// Oustaloup sections per fractional operator of the FOAIC the protocol carries (the
/// simulator's and the firmware's `Foaic<5>`, the paper's order N = 5 of eq. 32).
pub const SECTIONS: usize = 5;

/// Largest serialized configuration, bytes (FOAIC behind the guard with shaping, tare and the
/// force low-pass takes 302 with the parallel-form Oustaloup coefficients; see the tests).
pub const MAX_CONFIGURATION: usize = 512;

/// A strategy and its precomputed coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum StrategyCoefficients {
    /// CIC (Section 3.1).
    Cic(CicCoefficients),
    /// AIC (Section 3.2 with the plain impedance).
    Aic(AicCoefficients),
    /// VIC (variable damping).
    Vic(VicCoefficients),
    /// FOAIC (Section 4, eq. 37).
    Foaic(FoaicCoefficients<SECTIONS>),
    /// FOAIC with the derivative on the measured force (not in the paper).
    FoaicOnMeasurement(FoaicCoefficients<SECTIONS>),
}

/// Everything the device needs to run a strategy.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Configuration {
    /// The strategy.
    pub strategy: StrategyCoefficients,
    /// The guard's limits, if the strategy runs behind the input guard.
    pub guard: Option<GuardLimits>,
}

/// A serialized [`Configuration`], ready to be sent as configure messages.
pub struct Serialized {
    buf: [u8; MAX_CONFIGURATION],
    len: usize,
}

impl Configuration {
    /// Serializes the configuration. `None` if it exceeds [`MAX_CONFIGURATION`] (no strategy of
    /// this protocol does).
    pub fn serialize(&self) -> Option<Serialized> {
        let mut buf = [0u8; MAX_CONFIGURATION];
        let len = postcard::to_slice(self, &mut buf).ok()?.len();
        Some(Serialized { buf, len })
    }
}

impl Serialized {
    /// Bytes of the serialized configuration.
    pub fn len(&self) -> usize {
        self.len
    }

    /// `true` for an empty serialization (never, for a [`Configuration`]).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The messages that send it: one begin, then the chunks in order.
    pub fn messages(&self) -> impl Iterator<Item = HostMessage> + '_ {
        let bytes = self.buf.get(..self.len).unwrap_or(&[]);
        let begin = HostMessage::ConfigureBegin {
            length: self.len as u16, // ≤ MAX_CONFIGURATION
        };
        core::iter::once(begin).chain(bytes.chunks(CHUNK).enumerate().map(|(i, c)| {
            let mut data = [0u8; CHUNK];
            for (d, s) in data.iter_mut().zip(c) {
                *d = *s;
            }
            HostMessage::ConfigureChunk {
                index: i as u8, // ≤ MAX_CONFIGURATION / CHUNK < 256
                data,
            }
        }))
    }
}

/// The device's side: collects chunks and deserializes the configuration once complete.
pub struct Assembler {
    buf: [u8; MAX_CONFIGURATION],
    /// Announced length, if a configuration is being received.
    length: Option<usize>,
    received: usize,
}

impl Default for Assembler {
    fn default() -> Self {
        Self::new()
    }
}

impl Assembler {
    /// Idle, nothing received.
    pub const fn new() -> Self {
        Self {
            buf: [0; MAX_CONFIGURATION],
            length: None,
            received: 0,
        }
    }

    /// Starts a configuration of `length` bytes.
    pub fn begin(&mut self, length: u16) -> Result<(), ErrorCode> {
        let length = usize::from(length);
        self.received = 0;
        if length == 0 || length > MAX_CONFIGURATION {
            self.length = None;
            return Err(ErrorCode::ConfigureSequence);
        }
        self.length = Some(length);
        Ok(())
    }

    /// Adds chunk `index`; `Ok(Some(_))` when it was the last one and the configuration
    /// deserialized. Any error drops the configuration being received.
    pub fn chunk(
        &mut self,
        index: u8,
        data: &[u8; CHUNK],
    ) -> Result<Option<Configuration>, ErrorCode> {
        let result = self.add(index, data);
        if !matches!(result, Ok(None)) {
            self.length = None;
        }
        result
    }

    fn add(&mut self, index: u8, data: &[u8; CHUNK]) -> Result<Option<Configuration>, ErrorCode> {
        let length = self.length.ok_or(ErrorCode::ConfigureSequence)?;
        if usize::from(index) * CHUNK != self.received {
            return Err(ErrorCode::ConfigureSequence);
        }
        let take = (length - self.received).min(CHUNK);
        let dst = self
            .buf
            .get_mut(self.received..self.received + take)
            .ok_or(ErrorCode::ConfigureSequence)?;
        dst.copy_from_slice(data.get(..take).ok_or(ErrorCode::ConfigureSequence)?);
        self.received += take;
        if self.received < length {
            return Ok(None);
        }
        let bytes = self.buf.get(..length).ok_or(ErrorCode::ConfigureSequence)?;
        match postcard::take_from_bytes::<Configuration>(bytes) {
            Ok((c, [])) => Ok(Some(c)),
            _ => Err(ErrorCode::ConfigurationRejected),
        }
    }
}
