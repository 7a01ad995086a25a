//! Shared by the protocol's tests: the paper's configurations as wire configurations, a
//! host-side helper that frames messages, and a device driven through bytes.
#![allow(
    dead_code,
    missing_docs,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic
)]

use foaic::paper::{self, PaperSurface};
use foaic::strategy::{Aic, Cic, Foaic, FoaicOnMeasurement, Vic};
use foaic_link::{
    encode, Configuration, Decoder, Device, DeviceMessage, Frame, GuardLimits, HostMessage,
    NoClock, StrategyCoefficients, MAX_FRAME, VERSION,
};

/// Every strategy of the protocol, unguarded and guarded, with the paper's plane values.
pub fn all_configurations() -> Vec<Configuration> {
    let strategies = [
        StrategyCoefficients::Cic(Cic::new(&paper::cic()).unwrap().coefficients()),
        StrategyCoefficients::Aic(Aic::new(&paper::aic()).unwrap().coefficients()),
        StrategyCoefficients::Vic(Vic::new(&paper::vic()).unwrap().coefficients()),
        StrategyCoefficients::Foaic(
            Foaic::<5>::new(&paper::foaic(PaperSurface::Plane))
                .unwrap()
                .coefficients(),
        ),
        StrategyCoefficients::FoaicOnMeasurement(
            FoaicOnMeasurement::<5>::new(&paper::foaic(PaperSurface::Plane))
                .unwrap()
                .coefficients(),
        ),
    ];
    let guard = GuardLimits::from(paper::guard());
    // Every optional part of the guard on: shaping, tare and the force low-pass (the largest).
    let supervised = GuardLimits::from(foaic::guard::GuardConfig {
        shaping: Some(paper::shaping()),
        tare: Some(paper::tare()),
        force_low_pass: Some(200.0),
        ..paper::guard()
    });
    strategies
        .iter()
        .flat_map(|&s| {
            [None, Some(guard), Some(supervised)].map(|guard| Configuration { strategy: s, guard })
        })
        .collect()
}

/// The encoded frame of `message` with sequence number `seq`.
pub fn frame(seq: u16, message: HostMessage) -> Vec<u8> {
    let mut out = [0u8; MAX_FRAME];
    encode(
        &Frame {
            version: VERSION,
            seq,
            message,
        },
        &mut out,
    )
    .unwrap()
    .to_vec()
}

/// A device and a host-side decoder of its replies, and a second device fed the same bytes
/// the way the firmware's receive loop feeds them (cut after each delimiter, through
/// `Device::receive_delimited`), whose replies must be the same bytes.
pub struct Bench {
    pub device: Device<NoClock>,
    delimited: Device<NoClock>,
    decoder: Decoder<DeviceMessage>,
}

impl Bench {
    pub fn new() -> Self {
        Self {
            device: Device::new(NoClock),
            delimited: Device::new(NoClock),
            decoder: Decoder::new(),
        }
    }

    /// Feeds `bytes` to the device; returns the decoded replies (every reply must decode).
    pub fn send(&mut self, bytes: &[u8]) -> Vec<Frame<DeviceMessage>> {
        let mut raw = Vec::new();
        self.device.receive(&mut bytes.to_vec(), |reply| {
            assert!(reply.len() <= MAX_FRAME, "reply of {} bytes", reply.len());
            raw.extend_from_slice(reply);
        });
        let mut raw_delimited = Vec::new();
        for piece in bytes.split_inclusive(|&b| b == 0) {
            self.delimited
                .receive_delimited(&mut piece.to_vec(), |reply| {
                    raw_delimited.extend_from_slice(reply)
                });
        }
        assert_eq!(raw, raw_delimited, "receive and receive_delimited disagree");
        let mut replies = Vec::new();
        let mut input = raw.as_mut_slice();
        loop {
            let (event, rest) = self.decoder.feed(input);
            input = rest;
            match event {
                Some(Ok(f)) => replies.push(f),
                Some(Err(e)) => panic!("the device sent a bad frame: {e:?}"),
                None if input.is_empty() => break,
                None => {}
            }
        }
        replies
    }

    /// Sends `config` as configure frames from `seq` on; returns the next sequence number.
    pub fn configure(&mut self, config: &Configuration, mut seq: u16) -> u16 {
        let serialized = config.serialize().unwrap();
        for m in serialized.messages() {
            let replies = self.send(&frame(seq, m));
            assert_eq!(replies.len(), 1);
            assert_eq!(replies[0].seq, seq);
            assert_eq!(
                replies[0].message,
                DeviceMessage::Ack,
                "configure frame {m:?}"
            );
            seq = seq.wrapping_add(1);
        }
        seq
    }
}
