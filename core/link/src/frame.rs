//! Framing: a [`Frame`] is serialized once by postcard (the body), a CRC-16 over the body is
//! appended, and the whole is COBS-encoded (the `cobs` crate) with its 0x00 delimiter. The
//! receiver collects the bytes up to a delimiter (from any split of the stream; when the whole
//! frame arrived in one piece, without copying it), COBS-decodes them in place (the `corncobs`
//! crate), checks the CRC over the body, then the version, then deserializes the message with
//! postcard.
//!
//! On the wire: `COBS( body ‖ crc16_le(body) ) ‖ 0x00`, where `body = version ‖ seq_le ‖
//! message`: body + 2 CRC bytes + 1 COBS overhead byte (one per 254 bytes, so one here) + the
//! delimiter. The CRC is CRC-16/IBM-3740 (polynomial 0x1021, init 0xFFFF) from the `crc` crate
//! ([`CRC`]): every 1-, 2- and 3-bit error and every burst of ≤ 16 bits in a frame this short
//! is detected.
//!
//! Why this layout and these crates, measured on the Cortex-M4F with the instruction counter
//! (BENCHMARKS.md has the figures): protocol version 1 serialized the body, then serialized it
//! again inside a postcard envelope through postcard's COBS flavor, and fed the receiver's
//! accumulator byte by byte. Here the body is serialized once, the CRC runs once per direction
//! over a contiguous slice, and COBS runs once per direction over a slice. Per direction the
//! faster of two well-kept COBS crates: to encode, `cobs` 0.5 (`try_encode`, byte by byte
//! straight into the output) takes 72 instructions per exchange fewer than `corncobs`'
//! `encode_buf`, whose library `memcpy` per run of non-zero bytes costs ~80 instructions for a
//! few bytes; to decode, `corncobs`' `decode_in_place` (a `memmove` per run) takes 172 fewer
//! than `cobs` 0.5's `decode_in_place` (a bounds-checked loop per byte after a scan for the
//! delimiter). Both produce and accept the same bytes: COBS is canonical.
//!
//! Re-synchronisation: a frame starts after a delimiter. Garbage before a delimiter costs at
//! most one error frame; the first valid frame after the delimiter is always decoded (a lone
//! 0x00 is an empty frame and is skipped, so a sender may emit one to re-synchronise).

use crate::message::{Frame, VERSION};
use serde::de::DeserializeOwned;
use serde::Serialize;

/// Largest encoded frame, delimiter included, bytes (both directions).
pub const MAX_FRAME: usize = 32;

/// Largest body (version, sequence number, message), bytes: [`MAX_FRAME`] less the delimiter,
/// the COBS overhead byte and the two CRC bytes.
pub const MAX_BODY: usize = MAX_FRAME - 4;

/// Bytes of a frame's header in the body: the version and the two-byte sequence number.
const HEADER: usize = 3;

/// The CRC of every frame: CRC-16/IBM-3740 with the `crc` crate's byte-wise table (256
/// entries, 512 B of flash). Its 16-lane table (`crc::Table<16>`, 8 KiB) saved 41 instructions
/// per exchange on the Cortex-M4F (253 instead of 294 for the 43 bytes of a sample and a
/// command body) for 7.5 KiB more flash: not worth it on a small board (BENCHMARKS.md).
pub static CRC: crc::Crc<u16> = crc::Crc::<u16>::new(&crc::CRC_16_IBM_3740);

/// Why a frame could not be encoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TooLarge;

/// Encodes `frame` into `out`; returns the bytes to send (delimiter included, at most
/// [`MAX_FRAME`]). `Err` only if the message does not fit the size limit, which the crate's
/// tests show for no message of this protocol.
pub fn encode<'o, M: Serialize>(
    frame: &Frame<M>,
    out: &'o mut [u8; MAX_FRAME],
) -> Result<&'o [u8], TooLarge> {
    let mut raw = [0u8; MAX_BODY + 2];
    let body = raw.get_mut(..MAX_BODY).ok_or(TooLarge)?;
    let len = postcard::to_slice(frame, body).map_err(|_| TooLarge)?.len();
    let crc = CRC.checksum(raw.get(..len).ok_or(TooLarge)?).to_le_bytes();
    raw.get_mut(len..len + 2)
        .ok_or(TooLarge)?
        .copy_from_slice(&crc);
    let payload = raw.get(..len + 2).ok_or(TooLarge)?;
    // The `cobs` crate's encoder writes byte by byte straight into `out` (bounds-checked, no
    // call per run); the delimiter follows.
    let n = cobs::try_encode(payload, out).map_err(|_| TooLarge)?;
    *out.get_mut(n).ok_or(TooLarge)? = 0;
    out.get(..n + 1).ok_or(TooLarge)
}

/// Why the bytes up to a delimiter were not a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameError {
    /// More than [`MAX_FRAME`] − 1 bytes without a delimiter (they are dropped up to the next
    /// one).
    Oversized,
    /// Not COBS, too short for a header and a CRC, or a body that is not a message of this
    /// protocol.
    Malformed,
    /// The CRC does not match the body.
    Corrupt,
    /// The body's version is not [`VERSION`] (carried here).
    WrongVersion(u8),
}

/// Collects the bytes of frames of messages `M` from a byte stream split anyhow, and decodes
/// them in place.
pub struct Decoder<M> {
    /// The encoded bytes of a frame whose delimiter has not arrived yet.
    buf: [u8; MAX_FRAME],
    /// Bytes in `buf`.
    len: usize,
    /// Dropping bytes up to the next delimiter after an oversized frame.
    discarding: bool,
    _message: core::marker::PhantomData<M>,
}

impl<M> Default for Decoder<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M> Decoder<M> {
    /// An empty decoder.
    pub const fn new() -> Self {
        Self {
            buf: [0; MAX_FRAME],
            len: 0,
            discarding: false,
            _message: core::marker::PhantomData,
        }
    }

    /// Takes the bytes of `input` up to and including its first delimiter (all of them if it
    /// has none); returns the encoded bytes of the frame they complete — a slice of `input`
    /// when the whole frame is in it (the common case: no copy), else of the decoder's buffer —
    /// or [`FrameError::Oversized`], and how many bytes of `input` were taken. `None`: no frame
    /// completed (bytes kept for later, an empty frame, the end of an oversized one).
    pub fn take<'a>(
        &'a mut self,
        input: &'a mut [u8],
    ) -> (Option<Result<&'a mut [u8], FrameError>>, usize) {
        let end = input.iter().position(|&b| b == 0);
        self.take_to(input, end)
    }

    /// [`Decoder::take`] when the caller's receive loop has already found the first delimiter
    /// of `input` (at `end`, `None`: there is none), so that the bytes are not scanned twice.
    /// An `end` that is not the first 0x00 of `input` is the caller's error; it cannot make
    /// the decoder panic, but the frame it cuts is answered as damaged (the COBS or CRC check
    /// fails) and the bytes it skips are lost.
    pub fn take_to<'a>(
        &'a mut self,
        input: &'a mut [u8],
        end: Option<usize>,
    ) -> (Option<Result<&'a mut [u8], FrameError>>, usize) {
        let Some(end) = end.filter(|&e| e < input.len()) else {
            // No delimiter: keep the bytes (or drop them, if the frame is already too long).
            let n = input.len();
            if self.discarding {
                return (None, n);
            }
            match self.buf.get_mut(self.len..self.len + n) {
                // Room for them and a delimiter still to come.
                Some(dst) if self.len + n < MAX_FRAME => {
                    dst.copy_from_slice(input);
                    self.len += n;
                    return (None, n);
                }
                _ => {
                    self.len = 0;
                    self.discarding = true;
                    return (Some(Err(FrameError::Oversized)), n);
                }
            }
        };
        let taken = end + 1;
        if self.discarding {
            // The rest of an oversized frame, up to and including its delimiter.
            self.discarding = false;
            return (None, taken);
        }
        let pending = self.len;
        self.len = 0;
        let total = pending + end;
        if total >= MAX_FRAME {
            return (Some(Err(FrameError::Oversized)), taken);
        }
        if total == 0 {
            return (None, taken); // an empty frame: a re-synchronising delimiter
        }
        let (Some(frame), Some(dst)) = (input.get_mut(..end), self.buf.get_mut(pending..total))
        else {
            return (Some(Err(FrameError::Oversized)), taken);
        };
        if pending == 0 {
            return (Some(Ok(frame)), taken);
        }
        dst.copy_from_slice(frame);
        (self.buf.get_mut(..total).map(Ok), taken)
    }
}

impl<M: DeserializeOwned> Decoder<M> {
    /// Feeds bytes; returns the first event they complete (a frame or why the bytes up to a
    /// delimiter were not one) and the bytes not yet consumed, to feed again. `None`: every
    /// byte was consumed without completing a frame. The bytes of a frame are decoded in place
    /// (`input` is scratch).
    pub fn feed<'a>(
        &mut self,
        input: &'a mut [u8],
    ) -> (Option<Result<Frame<M>, FrameError>>, &'a mut [u8]) {
        let end = input
            .iter()
            .position(|&b| b == 0)
            .map_or(input.len(), |e| e + 1);
        let (head, rest) = input.split_at_mut(end);
        let (event, _) = self.take(head);
        (event.map(|e| e.and_then(decode::<M>)), rest)
    }
}

/// The encoded bytes of one frame (between two delimiters, none included) as a frame: COBS
/// decoded in place, then the CRC, the version and the message checked in this order.
#[inline]
pub fn decode<M: DeserializeOwned>(encoded: &mut [u8]) -> Result<Frame<M>, FrameError> {
    let n = corncobs::decode_in_place(encoded).map_err(|_| FrameError::Malformed)?;
    let decoded = encoded.get(..n).ok_or(FrameError::Malformed)?;
    let Some(split) = decoded.len().checked_sub(2).filter(|&b| b > HEADER) else {
        return Err(FrameError::Malformed);
    };
    let (body, crc) = decoded.split_at(split);
    if CRC.checksum(body).to_le_bytes() != *crc {
        return Err(FrameError::Corrupt);
    }
    match body.first() {
        Some(&VERSION) => {}
        Some(&v) => return Err(FrameError::WrongVersion(v)),
        None => return Err(FrameError::Malformed),
    }
    match postcard::take_from_bytes::<Frame<M>>(body) {
        Ok((frame, [])) => Ok(frame),
        _ => Err(FrameError::Malformed),
    }
}
