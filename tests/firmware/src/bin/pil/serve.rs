//! The board-independent firmware loop: bytes from the link into the protocol's device state
//! machine, its replies back out. Runs forever.

use embedded_io::{Read, Write};
use foaic_link::{CycleClock, Device};

/// Bytes read from the link before they are handed to the device: up to a delimiter or this
/// many (a frame is at most 32; longer garbage is cut into pieces the decoder drops).
const READ_BUFFER: usize = 64;

/// Serves the protocol on `link` for ever. A read error (a UART overrun, a break) drops the
/// bytes of that read: the decoder sees a damaged frame and answers it with an error frame.
pub fn serve<L: Read + Write, C: CycleClock>(link: &mut L, clock: C) -> ! {
    let mut device = Device::new(clock);
    let mut buf = [0u8; READ_BUFFER];
    loop {
        let (n, end) = read_frame(link, &mut buf);
        let (frame, rest) = buf.split_at_mut(end.map_or(n, |e| e + 1).min(n));
        let mut send = |reply: &[u8]| {
            // A write error cannot be reported over the link it failed on; the host's timeout
            // names the exchange.
            let _ = link.write_all(reply);
            let _ = link.flush();
        };
        // The frame up to the delimiter this loop found (not scanned again), then whatever
        // the last read brought after it (the start of the next frame, or garbage).
        device.receive_delimited(frame, &mut send);
        device.receive(
            rest.get_mut(..n - frame.len()).unwrap_or_default(),
            &mut send,
        );
    }
}

/// Reads until a delimiter (0x00) or until `buf` is full; returns the bytes read and the
/// position of the first delimiter among them.
fn read_frame<L: Read>(link: &mut L, buf: &mut [u8]) -> (usize, Option<usize>) {
    let mut n = 0;
    while let Some(rest) = buf.get_mut(n..) {
        if rest.is_empty() {
            break;
        }
        match link.read(rest) {
            Ok(got) => {
                let got = got.min(rest.len());
                let delimiter = rest.get(..got).and_then(|r| r.iter().position(|&b| b == 0));
                if let Some(d) = delimiter {
                    return (n + got, Some(n + d));
                }
                n += got;
            }
            Err(_) => return (n, None),
        }
    }
    (n, None)
}
