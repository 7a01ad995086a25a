//! The host's end of the protocol: one frame out, one frame back, each within the timeout.
//! [`PilClient`] offers what the simulator's loop asks of a controller — the initial command,
//! one command per sample, the command for a missed sample — over any [`Transport`].

use super::transport::Transport;
use crate::experiment::{Controller, ControllerError};
use foaic::{Command, Sample};
use foaic_link::{
    encode, Configuration, Decoder, DeviceMessage, ErrorCode, Frame, HostMessage, MAX_FRAME,
    VERSION,
};
use std::io::ErrorKind;
use std::time::{Duration, Instant};

/// Why an exchange with the firmware failed. Every variant names the exchange (the frame's
/// sequence number counted from the start of the session) and the last one the firmware
/// answered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PilError {
    /// No answer within the timeout.
    #[error("the firmware did not answer frame {seq} within {timeout_ms} ms (last answered: {})", last_answered(*.last))]
    Timeout {
        /// The frame sent.
        seq: u64,
        /// The last frame answered, if any.
        last: Option<u64>,
        /// The timeout, ms.
        timeout_ms: u64,
    },
    /// The firmware answered with an error frame.
    #[error("the firmware refused frame {seq}: {code:?} (it expects sequence number {expected}; last answered: {})", last_answered(*.last))]
    Refused {
        /// The frame sent.
        seq: u64,
        /// The reason code.
        code: ErrorCode,
        /// The sequence number (16 bits) the firmware expects next.
        expected: u16,
        /// The last frame answered, if any.
        last: Option<u64>,
    },
    /// The answer was not the one the protocol prescribes.
    #[error("frame {seq}: unexpected answer {answer} (last answered: {})", last_answered(*.last))]
    Unexpected {
        /// The frame sent.
        seq: u64,
        /// What came back.
        answer: String,
        /// The last frame answered, if any.
        last: Option<u64>,
    },
    /// The link failed.
    #[error("frame {seq}: the link failed: {message} (last answered: {})", last_answered(*.last))]
    Link {
        /// The frame being exchanged.
        seq: u64,
        /// The I/O error.
        message: String,
        /// The last frame answered, if any.
        last: Option<u64>,
    },
}

fn last_answered(last: Option<u64>) -> String {
    last.map_or_else(|| "none".to_owned(), |s| format!("frame {s}"))
}

impl PilError {
    /// The last sequence number the firmware answered, if any.
    pub fn last_answered(&self) -> Option<u64> {
        match self {
            Self::Timeout { last, .. }
            | Self::Refused { last, .. }
            | Self::Unexpected { last, .. }
            | Self::Link { last, .. } => *last,
        }
    }
}

/// A session with the firmware.
pub struct PilClient {
    link: Box<dyn Transport>,
    decoder: Decoder<DeviceMessage>,
    timeout: Duration,
    /// Frames sent in this session (the 16-bit wire sequence number is its low bits).
    sent: u64,
    last_answered: Option<u64>,
    /// Cycles each step took on the firmware, one per sample answered.
    pub cycles: Vec<u16>,
    resync: bool,
    /// Frames decoded but not yet consumed.
    pending: std::collections::VecDeque<Result<Frame<DeviceMessage>, foaic_link::FrameError>>,
}

impl PilClient {
    /// A session over `link`; every exchange must complete within `timeout`.
    pub fn new(link: Box<dyn Transport>, timeout: Duration) -> Self {
        Self {
            link,
            decoder: Decoder::new(),
            timeout,
            sent: 0,
            last_answered: None,
            cycles: Vec::new(),
            resync: true,
            pending: std::collections::VecDeque::new(),
        }
    }

    /// The wire sequence number of the next frame.
    pub fn next_seq(&self) -> u16 {
        self.sent as u16
    }

    /// The last frame the firmware answered (counted from 0 in this session).
    pub fn last_answered(&self) -> Option<u64> {
        self.last_answered
    }

    /// `message` framed with the next sequence number (its low 16 bits travel) into `out`.
    fn encode_next<'a>(
        &self,
        message: HostMessage,
        out: &'a mut [u8; MAX_FRAME],
    ) -> Result<&'a [u8], PilError> {
        let frame = Frame {
            version: VERSION,
            seq: self.sent as u16,
            message,
        };
        encode(&frame, out).map_err(|_| PilError::Unexpected {
            seq: self.sent,
            answer: "a host frame over the size limit".into(),
            last: self.last_answered,
        })
    }

    /// The link error of the exchange about to be sent (its sequence number and the last one
    /// answered).
    fn link_error(&self) -> impl Fn(std::io::Error) -> PilError + Copy {
        let (seq, last) = (self.sent, self.last_answered);
        move |e| PilError::Link {
            seq,
            message: e.to_string(),
            last,
        }
    }

    /// Sends `message` and waits for its answer.
    pub fn exchange(&mut self, message: HostMessage) -> Result<DeviceMessage, PilError> {
        let seq = self.sent;
        let wire_seq = seq as u16; // the low 16 bits travel
        let last = self.last_answered;
        let link_err = self.link_error();
        let mut out = [0u8; MAX_FRAME];
        let bytes = self.encode_next(message, &mut out)?;
        // After an error or at the start, a lone delimiter ends whatever the firmware may have
        // half-received.
        if self.resync {
            self.link.write_all(&[0]).map_err(link_err)?;
            self.resync = false;
        }
        self.link.write_all(bytes).map_err(link_err)?;
        self.link.flush().map_err(link_err)?;
        self.sent += 1;
        let deadline = Instant::now() + self.timeout;
        loop {
            match self.read_frame(deadline).map_err(link_err)? {
                None => {
                    self.resync = true;
                    return Err(PilError::Timeout {
                        seq,
                        last,
                        timeout_ms: self.timeout.as_millis() as u64,
                    });
                }
                Some(Err(e)) => {
                    self.resync = true;
                    return Err(PilError::Unexpected {
                        seq,
                        answer: format!("a damaged frame ({e:?})"),
                        last,
                    });
                }
                Some(Ok(frame)) if frame.seq != wire_seq => {} // a stale answer
                Some(Ok(frame)) => {
                    self.last_answered = Some(seq);
                    if let DeviceMessage::Error { code, expected } = frame.message {
                        self.resync = true;
                        return Err(PilError::Refused {
                            seq,
                            code,
                            expected,
                            last: Some(seq),
                        });
                    }
                    return Ok(frame.message);
                }
            }
        }
    }

    /// Reads the next frame from the firmware, or `None` at `deadline`.
    fn read_frame(
        &mut self,
        deadline: Instant,
    ) -> std::io::Result<Option<Result<Frame<DeviceMessage>, foaic_link::FrameError>>> {
        loop {
            if let Some(event) = self.pending.pop_front() {
                return Ok(Some(event));
            }
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Ok(None);
            }
            self.link.set_read_timeout(left)?;
            let mut buf = [0u8; 64];
            let n = match self.link.read(&mut buf) {
                Ok(0) => {
                    return Err(std::io::Error::new(
                        ErrorKind::UnexpectedEof,
                        "the firmware closed the link",
                    ))
                }
                Ok(n) => n,
                Err(e)
                    if matches!(
                        e.kind(),
                        ErrorKind::WouldBlock | ErrorKind::TimedOut | ErrorKind::Interrupted
                    ) =>
                {
                    continue
                }
                Err(e) => return Err(e),
            };
            let mut input = buf.get_mut(..n).unwrap_or_default();
            while !input.is_empty() {
                let (event, rest) = self.decoder.feed(input);
                input = rest;
                if let Some(e) = event {
                    self.pending.push_back(e);
                }
            }
        }
    }

    /// Sends `garbage` and a delimiter, then a valid sample frame; returns the error codes the
    /// firmware answered the garbage with and its answer to the sample (which must be a
    /// command: the valid frame after the garbage is never lost).
    pub fn probe(
        &mut self,
        garbage: &[u8],
        sample: Sample,
    ) -> Result<(Vec<ErrorCode>, Command), PilError> {
        let seq = self.sent;
        let last = self.last_answered;
        let link_err = self.link_error();
        let mut out = [0u8; MAX_FRAME];
        let frame = self.encode_next(
            HostMessage::Sample {
                f_e: sample.f_e,
                x: sample.x,
                f_r: sample.f_r,
            },
            &mut out,
        )?;
        self.link.write_all(garbage).map_err(link_err)?;
        self.link.write_all(&[0]).map_err(link_err)?;
        self.link.write_all(frame).map_err(link_err)?;
        self.sent += 1;
        let deadline = Instant::now() + self.timeout;
        let mut codes = Vec::new();
        loop {
            match self.read_frame(deadline).map_err(link_err)? {
                None => {
                    return Err(PilError::Timeout {
                        seq,
                        last,
                        timeout_ms: self.timeout.as_millis() as u64,
                    })
                }
                Some(Ok(Frame {
                    message: DeviceMessage::Error { code, .. },
                    ..
                })) => codes.push(code),
                Some(Ok(Frame {
                    seq: s,
                    message: DeviceMessage::Command(c),
                    ..
                })) if s == seq as u16 => {
                    self.last_answered = Some(seq);
                    let cmd = c.command().ok_or_else(|| PilError::Unexpected {
                        seq,
                        answer: format!("{c:?}"),
                        last,
                    })?;
                    return Ok((codes, cmd));
                }
                Some(other) => {
                    return Err(PilError::Unexpected {
                        seq,
                        answer: format!("{other:?}"),
                        last,
                    })
                }
            }
        }
    }

    fn ack(&mut self, message: HostMessage) -> Result<(), PilError> {
        match self.exchange(message)? {
            DeviceMessage::Ack => Ok(()),
            other => Err(self.unexpected(other)),
        }
    }

    fn unexpected(&self, answer: DeviceMessage) -> PilError {
        PilError::Unexpected {
            seq: self.sent.saturating_sub(1),
            answer: format!("{answer:?}"),
            last: self.last_answered,
        }
    }

    fn command(&mut self, message: HostMessage) -> Result<Command, PilError> {
        match self.exchange(message)? {
            DeviceMessage::Command(c) => {
                let cmd = c
                    .command()
                    .ok_or_else(|| self.unexpected(DeviceMessage::Command(c)))?;
                self.cycles.push(c.cycles);
                Ok(cmd)
            }
            other => Err(self.unexpected(other)),
        }
    }

    /// Resets the firmware's strategy to t = 0 (and re-synchronises the sequence numbers).
    pub fn reset(&mut self) -> Result<(), PilError> {
        self.ack(HostMessage::Reset)
    }

    /// Sends a configuration (begin and chunks), each frame acknowledged.
    pub fn configure(&mut self, config: &Configuration) -> Result<(), PilError> {
        let serialized = config.serialize().ok_or_else(|| PilError::Unexpected {
            seq: self.sent,
            answer: "a configuration over the protocol's limit".into(),
            last: self.last_answered,
        })?;
        for m in serialized.messages() {
            self.ack(m)?;
        }
        Ok(())
    }

    /// The command before the first sample, x_d = x_r(0) for f_r(0) (eq. 24).
    pub fn initial_command(&mut self, f_r: f32) -> Result<Command, PilError> {
        let cmd = self.command(HostMessage::Initial { f_r });
        self.cycles.clear(); // only the steps' cycles are kept
        cmd
    }

    /// One sample in, one command out.
    pub fn step(&mut self, sample: Sample) -> Result<Command, PilError> {
        self.command(HostMessage::Sample {
            f_e: sample.f_e,
            x: sample.x,
            f_r: sample.f_r,
        })
    }

    /// No new sample this period: the firmware applies the strategy's missed-sample rule (the
    /// guard's), or holds its last command.
    pub fn missed(&mut self) -> Result<Command, PilError> {
        self.command(HostMessage::Missed)
    }
}

impl From<PilError> for ControllerError {
    fn from(e: PilError) -> Self {
        let message = e.to_string();
        match e.last_answered() {
            Some(s) => {
                Self::new(message).with_last_acknowledged(u32::try_from(s).unwrap_or(u32::MAX))
            }
            None => Self::new(message),
        }
    }
}

/// The firmware as the closed loop's controller ([`crate::experiment::run()`]): each call is
/// one exchange; a link error ends the run with a [`ControllerError`] naming the last frame the
/// firmware acknowledged.
impl Controller for PilClient {
    fn initial_command(&mut self, f_r: f32) -> Result<Command, ControllerError> {
        Ok(PilClient::initial_command(self, f_r)?)
    }

    fn step(&mut self, sample: Sample) -> Result<Command, ControllerError> {
        Ok(PilClient::step(self, sample)?)
    }

    fn missed(&mut self) -> Result<Command, ControllerError> {
        Ok(PilClient::missed(self)?)
    }
}
