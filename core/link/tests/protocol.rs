//! The wire protocol end to end on the host: every message round-trips bit for bit within the
//! 32-byte frame limit, every configuration reaches the device and steps exactly like the
//! in-process strategy, and every bad-frame case gets its error frame with the next valid
//! frame served.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

mod support;

use foaic::paper::{self, PaperSurface};
use foaic::safety::Mode;
use foaic::strategy::{Foaic, FoaicState};
use foaic::{Command, Rejection, Sample, Status, Strategy};
use foaic_link::{
    encode, Decoder, DeviceMessage, ErrorCode, Frame, HostMessage, WireCommand, WireStatus, CHUNK,
    MAX_CONFIGURATION, MAX_FRAME, VERSION,
};
use support::{all_configurations, frame, Bench};

fn round_trip<M>(message: M) -> usize
where
    M: serde::Serialize + serde::de::DeserializeOwned + PartialEq + core::fmt::Debug + Copy,
{
    let sent = Frame {
        version: VERSION,
        seq: 0xBEEF,
        message,
    };
    let mut out = [0u8; MAX_FRAME];
    let bytes = encode(&sent, &mut out).unwrap().to_vec();
    let mut d = Decoder::<M>::new();
    let mut scratch = bytes.clone();
    let (event, rest) = d.feed(&mut scratch);
    assert!(rest.is_empty());
    // Bit for bit (NaN payloads included): the decoded frame encodes to the same bytes.
    let got = event.unwrap().unwrap();
    let mut again = [0u8; MAX_FRAME];
    assert_eq!(encode(&got, &mut again).unwrap(), bytes.as_slice());
    bytes.len()
}

/// The largest values each field can take on the wire (NaN payloads and infinities included):
/// postcard writes f32 as 4 bytes and the two u16 as 2, so these are the longest frames.
const EXTREMES: [f32; 6] = [
    0.0,
    -0.0,
    f32::MAX,
    f32::MIN_POSITIVE,
    f32::NAN,
    f32::INFINITY,
];

#[test]
fn every_message_round_trips_within_32_bytes() {
    let mut longest_host = 0;
    let mut longest_device = 0;
    for &v in &EXTREMES {
        for m in [
            HostMessage::ConfigureBegin { length: u16::MAX },
            HostMessage::ConfigureChunk {
                index: u8::MAX,
                data: [0xFF; CHUNK],
            },
            HostMessage::ConfigureChunk {
                index: 0,
                data: [0; CHUNK],
            },
            HostMessage::Initial { f_r: v },
            HostMessage::Sample {
                f_e: v,
                x: -v,
                f_r: v,
            },
            HostMessage::Missed,
            HostMessage::Reset,
        ] {
            longest_host = longest_host.max(round_trip(m));
        }
        for status in [0u8, 0x3F, 0xFF] {
            let m = DeviceMessage::Command(WireCommand {
                x_d: v,
                x_r: -v,
                k_e_hat: v,
                x_e_hat: v,
                u: v,
                status: WireStatus(status),
                cycles: u16::MAX,
            });
            longest_device = longest_device.max(round_trip(m));
        }
        for code in [ErrorCode::Corrupt, ErrorCode::NoCommandYet] {
            round_trip(DeviceMessage::Error {
                code,
                expected: u16::MAX,
            });
        }
        round_trip(DeviceMessage::Ack);
    }
    assert_eq!(longest_host, 32, "a full configure chunk fills the frame");
    assert_eq!(
        longest_device, 31,
        "a command: 27 body bytes + CRC, COBS, delimiter"
    );
    // The sample frame (the per-period host frame).
    let sample = frame(
        u16::MAX,
        HostMessage::Sample {
            f_e: 1.0,
            x: 2.0,
            f_r: 3.0,
        },
    );
    assert_eq!(sample.len(), 20);
}

#[test]
fn the_status_byte_carries_every_status() {
    let rejections = [
        None,
        Some(Rejection::ForceNotFinite),
        Some(Rejection::ForceOutOfRange),
        Some(Rejection::ForceJump),
        Some(Rejection::PositionOutOfRange),
        Some(Rejection::ReferenceOutOfRange),
        Some(Rejection::Missed),
    ];
    let modes = [
        None,
        Some(Mode::Approach),
        Some(Mode::Contact),
        Some(Mode::Overload),
        Some(Mode::Retracting),
        Some(Mode::ReleasedHolding),
        Some(Mode::Faulted),
    ];
    for rejected in rejections {
        for mode in modes {
            for bits in 0..4u8 {
                let s = Status {
                    in_contact: bits & 1 != 0,
                    saturated: bits & 2 != 0,
                    rejected,
                    mode,
                };
                assert_eq!(WireStatus::from(s).status(), Some(s));
            }
        }
    }
    // Bytes From<Status> never produces are refused, not guessed.
    assert_eq!(WireStatus(7 << 2).status(), None);
    assert_eq!(WireStatus(7 << 5).status(), None);
}

#[test]
fn every_configuration_fits_and_reaches_the_device() {
    for config in all_configurations() {
        let s = config.serialize().unwrap();
        assert!(s.len() <= MAX_CONFIGURATION);
        assert!(s.messages().count() <= 1 + MAX_CONFIGURATION.div_ceil(CHUNK));
        let mut bench = Bench::new();
        bench.configure(&config, 7);
        assert!(bench.device.is_configured(), "{config:?}");
    }
    let largest = all_configurations()
        .iter()
        .map(|c| c.serialize().unwrap().len())
        .max()
        .unwrap();
    // The figure quoted in MAX_CONFIGURATION's docs.
    assert_eq!(largest, 302);
}

/// The device's commands for FOAIC on a synthetic contact are bit-identical to the in-process
/// strategy's, from the initial command on.
#[test]
fn the_device_steps_exactly_like_the_core() {
    let config = paper::foaic(PaperSurface::Plane);
    let foaic = Foaic::<5>::new(&config).unwrap();
    let mut bench = Bench::new();
    let mut seq = bench.configure(
        &foaic_link::Configuration {
            strategy: foaic_link::StrategyCoefficients::Foaic(foaic.coefficients()),
            guard: None,
        },
        0,
    );
    let initial = bench.send(&frame(seq, HostMessage::Initial { f_r: 12.0 }));
    assert_eq!(
        initial[0].message,
        DeviceMessage::Command(WireCommand::new(&foaic.initial_command(12.0), 0))
    );
    seq += 1;
    let mut state = FoaicState::<5>::default();
    let mut last_command = None;
    for n in 0..2_000 {
        let sample = Sample {
            f_e: 12.0 * (n as f32 * 1e-3).sin().abs(),
            x: 0.3 + 1e-3 * (n as f32 * 3e-3).sin(),
            f_r: 12.0,
        };
        let expected = foaic.step(&mut state, sample);
        let replies = bench.send(&frame(
            seq,
            HostMessage::Sample {
                f_e: sample.f_e,
                x: sample.x,
                f_r: sample.f_r,
            },
        ));
        assert_eq!(replies.len(), 1);
        assert_eq!(replies[0].seq, seq);
        let DeviceMessage::Command(c) = replies[0].message else {
            panic!("{:?}", replies[0].message)
        };
        let got: Command = c.command().unwrap();
        assert_eq!(got.x_d.to_bits(), expected.x_d.to_bits());
        assert_eq!(got, expected);
        last_command = Some(got);
        seq = seq.wrapping_add(1);
    }
    // Missed: the last command is held, with 0 cycles.
    let held = bench.send(&frame(seq, HostMessage::Missed));
    let DeviceMessage::Command(c) = held[0].message else {
        panic!("{:?}", held[0].message)
    };
    assert_eq!(c.cycles, 0);
    assert_eq!(Some(c.command().unwrap()), last_command);
}

/// `replies` is one error with `code`; then the next valid frame (a sample with `next_seq`)
/// is answered with a command.
fn assert_error_then_served(
    bench: &mut Bench,
    replies: Vec<Frame<DeviceMessage>>,
    code: ErrorCode,
    next_seq: u16,
) {
    assert_eq!(replies.len(), 1, "{code:?}: {replies:?}");
    match replies[0].message {
        DeviceMessage::Error { code: c, .. } => assert_eq!(c, code),
        m => panic!("expected {code:?}, got {m:?}"),
    }
    let ok = bench.send(&sample_frame(next_seq));
    assert_eq!(ok.len(), 1);
    assert_eq!(ok[0].seq, next_seq);
    assert!(
        matches!(ok[0].message, DeviceMessage::Command(_)),
        "after {code:?}: {:?}",
        ok[0].message
    );
}

fn configured() -> (Bench, u16) {
    let mut bench = Bench::new();
    let config = all_configurations()[6]; // FOAIC, unguarded
    let seq = bench.configure(&config, 100);
    (bench, seq)
}

fn sample_frame(seq: u16) -> Vec<u8> {
    frame(
        seq,
        HostMessage::Sample {
            f_e: 2.0,
            x: 0.3,
            f_r: 12.0,
        },
    )
}

#[test]
fn a_corrupt_frame_gets_an_error_and_the_next_is_served() {
    let (mut bench, seq) = configured();
    for byte in 0..sample_frame(seq).len() - 1 {
        for bit in 0..8 {
            let mut bad = sample_frame(seq);
            bad[byte] ^= 1 << bit;
            if bad[byte] == 0 {
                continue; // a new delimiter: a truncated frame (next test)
            }
            let replies = bench.send(&bad);
            assert_eq!(replies.len(), 1);
            let DeviceMessage::Error { code, expected } = replies[0].message else {
                panic!("byte {byte} bit {bit}: {:?}", replies[0].message)
            };
            assert!(
                matches!(code, ErrorCode::Corrupt | ErrorCode::Malformed),
                "byte {byte} bit {bit}: {code:?}"
            );
            assert_eq!(expected, seq);
        }
    }
    let mut bad = sample_frame(seq);
    bad[1] ^= 0x10; // the version byte (byte 0 is COBS's first code byte)
    let replies = bench.send(&bad);
    assert_error_then_served(&mut bench, replies, ErrorCode::Corrupt, seq);
}

#[test]
fn a_truncated_frame_gets_an_error_and_the_next_is_served() {
    let (mut bench, seq) = configured();
    let good = sample_frame(seq);
    for keep in 1..good.len() - 1 {
        let mut bad = good[..keep].to_vec();
        bad.push(0);
        let replies = bench.send(&bad);
        assert_eq!(replies.len(), 1, "{keep} bytes kept");
        assert!(matches!(
            replies[0].message,
            DeviceMessage::Error {
                code: ErrorCode::Malformed | ErrorCode::Corrupt,
                ..
            }
        ));
    }
    // Too short for a header and a CRC: malformed whatever the bytes (a longer piece may
    // COBS-decode and then fail its CRC: Corrupt, accepted above).
    let mut bad = good[..4].to_vec();
    bad.push(0);
    let replies = bench.send(&bad);
    assert_error_then_served(&mut bench, replies, ErrorCode::Malformed, seq);
}

#[test]
fn an_oversized_frame_gets_one_error_and_the_next_is_served() {
    let mut bad = vec![0x55; 3 * MAX_FRAME];
    bad.push(0);
    let (mut bench, seq) = configured();
    let replies = bench.send(&bad);
    assert_error_then_served(&mut bench, replies, ErrorCode::Oversized, seq);
    // The same bytes arriving one at a time.
    let (mut bench, seq) = configured();
    let mut replies = Vec::new();
    for b in &bad {
        replies.extend(bench.send(std::slice::from_ref(b)));
    }
    assert_error_then_served(&mut bench, replies, ErrorCode::Oversized, seq);
    // Exactly one byte too many.
    let (mut bench, seq) = configured();
    let mut bad = vec![0x55; MAX_FRAME];
    bad.push(0);
    let replies = bench.send(&bad);
    assert_error_then_served(&mut bench, replies, ErrorCode::Oversized, seq);
}

#[test]
fn a_wrong_version_gets_an_error_and_the_next_is_served() {
    let (mut bench, seq) = configured();
    let mut out = [0u8; MAX_FRAME];
    let bad = encode(
        &Frame {
            version: VERSION + 1,
            seq,
            message: HostMessage::Missed,
        },
        &mut out,
    )
    .unwrap()
    .to_vec();
    let replies = bench.send(&bad);
    assert_error_then_served(&mut bench, replies, ErrorCode::WrongVersion, seq);
}

#[test]
fn an_out_of_order_frame_gets_an_error_and_the_next_is_served() {
    let (mut bench, seq) = configured();
    for wrong in [seq.wrapping_sub(1), seq.wrapping_add(1), seq ^ 0x8000] {
        let replies = bench.send(&sample_frame(wrong));
        assert_eq!(replies.len(), 1);
        assert_eq!(replies[0].seq, wrong);
        assert_eq!(
            replies[0].message,
            DeviceMessage::Error {
                code: ErrorCode::OutOfOrder,
                expected: seq
            }
        );
    }
    let replies = bench.send(&sample_frame(seq ^ 0x8000));
    assert_error_then_served(&mut bench, replies, ErrorCode::OutOfOrder, seq);
}

#[test]
fn a_sample_before_a_configuration_gets_an_error_and_the_next_is_served() {
    let mut bench = Bench::new();
    for (seq, m) in [
        (
            3,
            HostMessage::Sample {
                f_e: 0.0,
                x: 0.0,
                f_r: 1.0,
            },
        ),
        (4, HostMessage::Initial { f_r: 1.0 }),
        (5, HostMessage::Missed),
    ] {
        let replies = bench.send(&frame(seq, m));
        assert_eq!(
            replies[0].message,
            DeviceMessage::Error {
                code: ErrorCode::NotConfigured,
                expected: seq + 1
            }
        );
    }
    let seq = bench.configure(&all_configurations()[0], 6);
    let replies = bench.send(&frame(seq, HostMessage::Missed));
    assert!(matches!(
        replies[0].message,
        DeviceMessage::Error {
            code: ErrorCode::NoCommandYet,
            ..
        }
    ));
    let replies = bench.send(&sample_frame(seq + 1));
    assert!(matches!(replies[0].message, DeviceMessage::Command(_)));
}

#[test]
fn bad_configure_sequences_are_refused() {
    let mut bench = Bench::new();
    let chunk = HostMessage::ConfigureChunk {
        index: 0,
        data: [0; CHUNK],
    };
    let code = |r: &[Frame<DeviceMessage>]| match r[0].message {
        DeviceMessage::Error { code, .. } => Some(code),
        _ => None,
    };
    // A chunk without a begin; a begin beyond the limit; a chunk out of order.
    assert_eq!(
        code(&bench.send(&frame(0, chunk))),
        Some(ErrorCode::ConfigureSequence)
    );
    let too_long = HostMessage::ConfigureBegin {
        length: MAX_CONFIGURATION as u16 + 1,
    };
    assert_eq!(
        code(&bench.send(&frame(1, too_long))),
        Some(ErrorCode::ConfigureSequence)
    );
    let begin = HostMessage::ConfigureBegin { length: 40 };
    assert_eq!(code(&bench.send(&frame(2, begin))), None);
    let second = HostMessage::ConfigureChunk {
        index: 1,
        data: [0; CHUNK],
    };
    assert_eq!(
        code(&bench.send(&frame(3, second))),
        Some(ErrorCode::ConfigureSequence)
    );
    // Complete but not a configuration: rejected, and the device stays unconfigured.
    assert_eq!(
        code(&bench.send(&frame(4, HostMessage::ConfigureBegin { length: 2 }))),
        None
    );
    let junk = HostMessage::ConfigureChunk {
        index: 0,
        data: [0xFF; CHUNK],
    };
    assert_eq!(
        code(&bench.send(&frame(5, junk))),
        Some(ErrorCode::ConfigurationRejected)
    );
    assert!(!bench.device.is_configured());
    // Coefficients the core refuses (an unstable impedance): rejected on the device too.
    let mut config = all_configurations()[0];
    if let foaic_link::StrategyCoefficients::Cic(c) = &mut config.strategy {
        c.impedance.phi_minus_i = [[1.0, 0.0], [0.0, 1.0]];
    }
    let serialized = config.serialize().unwrap();
    let messages: Vec<_> = serialized.messages().collect();
    let mut last = None;
    for (seq, m) in (6..).zip(messages) {
        last = code(&bench.send(&frame(seq, m)));
    }
    assert_eq!(last, Some(ErrorCode::ConfigurationRejected));
    assert!(!bench.device.is_configured());
}

#[test]
fn reset_resynchronises_and_restarts_the_strategy() {
    let (mut bench, seq) = configured();
    let first = bench.send(&sample_frame(seq));
    bench.send(&sample_frame(seq + 1));
    // Reset with any sequence number is accepted and sets the next expected one.
    let replies = bench.send(&frame(9000, HostMessage::Reset));
    assert_eq!(replies[0].message, DeviceMessage::Ack);
    let again = bench.send(&sample_frame(9001));
    assert_eq!(
        again[0].message, first[0].message,
        "the state restarted at t = 0"
    );
    // A lone delimiter (re-synchronisation) is not a frame and gets no answer.
    assert!(bench.send(&[0, 0, 0]).is_empty());
}
