//! The checksum of an f32 trace: 64-bit FNV-1a over the little-endian bytes of each sample's
//! IEEE-754 bit pattern, so two traces match only if every sample is bit-identical.

/// FNV-1a 64-bit offset basis.
const OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;
/// FNV-1a 64-bit prime.
const PRIME: u64 = 0x0000_0100_0000_01b3;

/// Running FNV-1a 64 checksum over the bit patterns of f32 samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TraceChecksum(u64);

impl TraceChecksum {
    /// The checksum of the empty trace.
    pub const fn new() -> Self {
        Self(OFFSET_BASIS)
    }

    /// Appends one sample (its exact bits: `-0.0` and `0.0` differ, every NaN payload differs).
    pub fn push(&mut self, sample: f32) {
        for byte in sample.to_bits().to_le_bytes() {
            self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(PRIME);
        }
    }

    /// The checksum value.
    pub const fn value(&self) -> u64 {
        self.0
    }
}

impl Default for TraceChecksum {
    fn default() -> Self {
        Self::new()
    }
}
