//! The device's side of the protocol, as a state machine independent of the transport: bytes
//! in ([`Device::receive`]), one reply frame out per frame received. The firmware binds it to
//! its UART; the host tests fuzz it directly. It never panics: every byte sequence gets either
//! no answer (an incomplete frame, a lone delimiter) or exactly one reply frame per delimiter.
//!
//! | received | answer |
//! |---|---|
//! | bytes up to a delimiter that are not a frame | `Error` `Malformed` / `Corrupt` / `Oversized` / `WrongVersion` |
//! | a frame whose sequence number is not the expected one (except `Reset`) | `Error` `OutOfOrder` (not served) |
//! | `ConfigureBegin`, `ConfigureChunk` | `Ack`, or `Error` `ConfigureSequence` / `ConfigurationRejected` |
//! | `Initial`, `Sample`, `Missed` before a configuration | `Error` `NotConfigured` |
//! | `Initial`, `Sample` | `Command` (the strategy stepped once for a sample) |
//! | `Missed` | the strategy's missed-sample rule (`Strategy::missed`: the guard's coast, hold, fault), else the last `Command` again with cycles 0 (or `Error` `NoCommandYet`) |
//! | `Reset` (any sequence number) | `Ack`; the strategy back at t = 0 |
//!
//! The first frame after power-up sets the expected sequence number; after that each served or
//! refused-in-order frame advances it by one (wrapping). A frame that could not be read does
//! not advance it.

use crate::configuration::{Assembler, Configuration, StrategyCoefficients};
use crate::frame::{decode, encode, Decoder, FrameError, MAX_FRAME};
use crate::message::{DeviceMessage, ErrorCode, Frame, HostMessage, WireCommand, VERSION};
use foaic::guard::{GuardConfig, Guarded, GuardedState};
use foaic::strategy::{Aic, Cic, Foaic, FoaicOnMeasurement, Vic};
use foaic::{Command, ConfigError, Sample, Strategy};

/// The board's cycle counter (SysTick on a Cortex-M; anything that counts up in core clock
/// cycles and wraps).
pub trait CycleClock {
    /// The counter now.
    fn now(&self) -> u32;
    /// Cycles since `start` (a value of [`CycleClock::now`]).
    fn since(&self, start: u32) -> u32;
}

/// A clock that counts nothing (host tests): every step reports 0 cycles.
pub struct NoClock;

impl CycleClock for NoClock {
    fn now(&self) -> u32 {
        0
    }
    fn since(&self, _start: u32) -> u32 {
        0
    }
}

use crate::configuration::SECTIONS;

/// The configured strategy and its state.
#[allow(clippy::large_enum_variant)] // one value per device, never moved in a hot path
enum Running {
    Cic(Cic, <Cic as Strategy>::State),
    Aic(Aic, <Aic as Strategy>::State),
    Vic(Vic, <Vic as Strategy>::State),
    Foaic(Foaic<SECTIONS>, <Foaic<SECTIONS> as Strategy>::State),
    FoaicM(
        FoaicOnMeasurement<SECTIONS>,
        <FoaicOnMeasurement<SECTIONS> as Strategy>::State,
    ),
    GCic(Guarded<Cic>, GuardedState<<Cic as Strategy>::State>),
    GAic(Guarded<Aic>, GuardedState<<Aic as Strategy>::State>),
    GVic(Guarded<Vic>, GuardedState<<Vic as Strategy>::State>),
    GFoaic(
        Guarded<Foaic<SECTIONS>>,
        GuardedState<<Foaic<SECTIONS> as Strategy>::State>,
    ),
    GFoaicM(
        Guarded<FoaicOnMeasurement<SECTIONS>>,
        GuardedState<<FoaicOnMeasurement<SECTIONS> as Strategy>::State>,
    ),
}

/// Applies `$body` to the strategy `$s` and its state `$st` of every variant.
macro_rules! each {
    ($running:expr, |$s:ident, $st:ident| $body:expr) => {
        match $running {
            Running::Cic($s, $st) => $body,
            Running::Aic($s, $st) => $body,
            Running::Vic($s, $st) => $body,
            Running::Foaic($s, $st) => $body,
            Running::FoaicM($s, $st) => $body,
            Running::GCic($s, $st) => $body,
            Running::GAic($s, $st) => $body,
            Running::GVic($s, $st) => $body,
            Running::GFoaic($s, $st) => $body,
            Running::GFoaicM($s, $st) => $body,
        }
    };
}

impl Running {
    fn build(c: &Configuration) -> Result<Self, ConfigError> {
        let guard = c.guard.map(GuardConfig::from);
        Ok(match (c.strategy, guard) {
            (StrategyCoefficients::Cic(k), None) => {
                Self::Cic(Cic::from_coefficients(&k)?, Default::default())
            }
            (StrategyCoefficients::Aic(k), None) => {
                Self::Aic(Aic::from_coefficients(&k)?, Default::default())
            }
            (StrategyCoefficients::Vic(k), None) => {
                Self::Vic(Vic::from_coefficients(&k)?, Default::default())
            }
            (StrategyCoefficients::Foaic(k), None) => {
                Self::Foaic(Foaic::from_coefficients(&k)?, Default::default())
            }
            (StrategyCoefficients::FoaicOnMeasurement(k), None) => Self::FoaicM(
                FoaicOnMeasurement::from_coefficients(&k)?,
                Default::default(),
            ),
            (StrategyCoefficients::Cic(k), Some(g)) => Self::GCic(
                Guarded::new(Cic::from_coefficients(&k)?, &g)?,
                Default::default(),
            ),
            (StrategyCoefficients::Aic(k), Some(g)) => Self::GAic(
                Guarded::new(Aic::from_coefficients(&k)?, &g)?,
                Default::default(),
            ),
            (StrategyCoefficients::Vic(k), Some(g)) => Self::GVic(
                Guarded::new(Vic::from_coefficients(&k)?, &g)?,
                Default::default(),
            ),
            (StrategyCoefficients::Foaic(k), Some(g)) => Self::GFoaic(
                Guarded::new(Foaic::from_coefficients(&k)?, &g)?,
                Default::default(),
            ),
            (StrategyCoefficients::FoaicOnMeasurement(k), Some(g)) => Self::GFoaicM(
                Guarded::new(FoaicOnMeasurement::from_coefficients(&k)?, &g)?,
                Default::default(),
            ),
        })
    }

    fn reset(&mut self) {
        each!(self, |_s, st| *st = Default::default())
    }

    fn step(&mut self, sample: Sample, clock: &impl CycleClock) -> (Command, u32) {
        each!(self, |s, st| {
            let start = clock.now();
            let cmd = strategy_step(s, st, sample);
            (cmd, clock.since(start))
        })
    }

    /// The strategy's missed-sample rule (`None`: it has none, the caller holds).
    fn missed(&mut self, clock: &impl CycleClock) -> (Option<Command>, u32) {
        each!(self, |s, st| {
            let start = clock.now();
            let cmd = s.missed(st);
            (cmd, clock.since(start))
        })
    }

    fn initial(&self, f_r: f32, clock: &impl CycleClock) -> (Command, u32) {
        each!(self, |s, _st| {
            let start = clock.now();
            let cmd = s.initial_command(f_r);
            (cmd, clock.since(start))
        })
    }
}

/// One step of the configured strategy: a function of its own (never inlined) so that an
/// instruction counter can tell the step from the protocol's work around it.
#[inline(never)]
pub fn strategy_step<S: Strategy>(s: &S, state: &mut S::State, sample: Sample) -> Command {
    s.step(state, sample)
}

/// The device: the decoder, and the server behind it.
pub struct Device<C> {
    decoder: Decoder<HostMessage>,
    server: Server<C>,
}

/// What answers the frames: configuration assembler, the configured strategy, the sequence
/// numbers, the clock.
struct Server<C> {
    assembler: Assembler,
    running: Option<Running>,
    last: Option<Command>,
    expected: Option<u16>,
    clock: C,
}

impl<C: CycleClock> Device<C> {
    /// A device that has received nothing, with the board's cycle counter.
    pub fn new(clock: C) -> Self {
        Self {
            decoder: Decoder::new(),
            server: Server {
                assembler: Assembler::new(),
                running: None,
                last: None,
                expected: None,
                clock,
            },
        }
    }

    /// `true` once a configuration has been accepted.
    pub fn is_configured(&self) -> bool {
        self.server.running.is_some()
    }

    /// Feeds received bytes; calls `send` with each reply frame (at most [`MAX_FRAME`] bytes)
    /// as the frames complete. The bytes of a frame are decoded in place (`input` is scratch).
    pub fn receive(&mut self, mut input: &mut [u8], mut send: impl FnMut(&[u8])) {
        while !input.is_empty() {
            let mut out = [0u8; MAX_FRAME];
            let end = input.iter().position(|&b| b == 0);
            let (reply, taken) = self.next_frame(input, end, &mut out);
            if let Some(n) = reply {
                send(out.get(..n).unwrap_or(&[]));
            }
            input = core::mem::take(&mut input)
                .get_mut(taken..)
                .unwrap_or_default();
        }
    }

    /// [`Device::receive`] for a receive loop that has already found the delimiter: `frame`
    /// holds bytes up to and including their first and only 0x00, its last byte (or no
    /// delimiter at all, when the loop's buffer filled first). The bytes are not scanned
    /// again; a 0x00 before the last byte is the caller's error (that frame is answered as
    /// damaged, see [`Decoder::take_to`]).
    pub fn receive_delimited(&mut self, frame: &mut [u8], mut send: impl FnMut(&[u8])) {
        let mut out = [0u8; MAX_FRAME];
        let end = frame
            .len()
            .checked_sub(1)
            .filter(|&e| frame.get(e) == Some(&0));
        let (reply, _) = self.next_frame(frame, end, &mut out);
        if let Some(n) = reply {
            send(out.get(..n).unwrap_or(&[]));
        }
    }

    /// The per-frame work of the firmware, the protocol's whole cost: takes `input` up to its
    /// first delimiter, at `end` (found by the caller's receive loop; `None`: there is none),
    /// decodes the frame it completes (if any), serves it and encodes the reply into `out`;
    /// returns the reply's length and the bytes taken. Never inlined, so that an instruction
    /// counter can measure it (the strategy's step inside it is [`strategy_step`], counted on
    /// its own).
    #[inline(never)]
    pub fn next_frame(
        &mut self,
        input: &mut [u8],
        end: Option<usize>,
        out: &mut [u8; MAX_FRAME],
    ) -> (Option<usize>, usize) {
        let (event, taken) = self.decoder.take_to(input, end);
        let reply = event.and_then(|e| self.server.answer(e.and_then(decode::<HostMessage>), out));
        (reply, taken)
    }
}

impl<C: CycleClock> Server<C> {
    /// Serves one event and encodes the reply into `out`; returns its length.
    #[inline]
    fn answer(
        &mut self,
        event: Result<Frame<HostMessage>, FrameError>,
        out: &mut [u8; MAX_FRAME],
    ) -> Option<usize> {
        let (seq, message) = match event {
            Ok(frame) => self.serve(frame),
            Err(e) => {
                let code = match e {
                    FrameError::Oversized => ErrorCode::Oversized,
                    FrameError::Malformed => ErrorCode::Malformed,
                    FrameError::Corrupt => ErrorCode::Corrupt,
                    FrameError::WrongVersion(_) => ErrorCode::WrongVersion,
                };
                let expected = self.expected.unwrap_or(0);
                (expected, self.error(code))
            }
        };
        let frame = Frame {
            version: VERSION,
            seq,
            message,
        };
        encode(&frame, out).ok().map(<[u8]>::len)
    }

    fn error(&self, code: ErrorCode) -> DeviceMessage {
        DeviceMessage::Error {
            code,
            expected: self.expected.unwrap_or(0),
        }
    }

    fn serve(&mut self, frame: Frame<HostMessage>) -> (u16, DeviceMessage) {
        let seq = frame.seq;
        let in_order = self.expected.is_none_or(|e| e == seq);
        if matches!(frame.message, HostMessage::Reset) {
            self.expected = Some(seq.wrapping_add(1));
            self.last = None;
            if let Some(r) = &mut self.running {
                r.reset();
            }
            return (seq, DeviceMessage::Ack);
        }
        if !in_order {
            return (seq, self.error(ErrorCode::OutOfOrder));
        }
        self.expected = Some(seq.wrapping_add(1));
        let reply = match frame.message {
            HostMessage::ConfigureBegin { length } => {
                self.running = None;
                self.last = None;
                match self.assembler.begin(length) {
                    Ok(()) => DeviceMessage::Ack,
                    Err(code) => self.error(code),
                }
            }
            HostMessage::ConfigureChunk { index, data } => match self.assembler.chunk(index, &data)
            {
                Ok(None) => DeviceMessage::Ack,
                Ok(Some(config)) => match Running::build(&config) {
                    Ok(r) => {
                        self.running = Some(r);
                        DeviceMessage::Ack
                    }
                    Err(_) => self.error(ErrorCode::ConfigurationRejected),
                },
                Err(code) => self.error(code),
            },
            HostMessage::Initial { f_r } => match &self.running {
                None => self.error(ErrorCode::NotConfigured),
                Some(r) => {
                    let (cmd, cycles) = r.initial(f_r, &self.clock);
                    self.last = Some(cmd);
                    DeviceMessage::Command(WireCommand::new(&cmd, cycles))
                }
            },
            HostMessage::Sample { f_e, x, f_r } => match &mut self.running {
                None => self.error(ErrorCode::NotConfigured),
                Some(r) => {
                    let (cmd, cycles) = r.step(Sample { f_e, x, f_r }, &self.clock);
                    self.last = Some(cmd);
                    DeviceMessage::Command(WireCommand::new(&cmd, cycles))
                }
            },
            HostMessage::Missed => match &mut self.running {
                None => self.error(ErrorCode::NotConfigured),
                Some(r) => match (r.missed(&self.clock), self.last) {
                    ((Some(cmd), cycles), _) => {
                        self.last = Some(cmd);
                        DeviceMessage::Command(WireCommand::new(&cmd, cycles))
                    }
                    ((None, _), Some(cmd)) => DeviceMessage::Command(WireCommand::new(&cmd, 0)),
                    ((None, _), None) => self.error(ErrorCode::NoCommandYet),
                },
            },
            HostMessage::Reset => DeviceMessage::Ack, // handled above
        };
        (seq, reply)
    }
}
