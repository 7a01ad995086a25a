//! Stack measurement by painting: fill unused stack below the stack pointer with a pattern,
//! run code, then find the lowest word that no longer holds the pattern.
//!
//! The painting loop is inline assembly that reads `sp` itself and touches no stack, so it can
//! paint right up to the stack pointer. The lowest address ever reached is kept across
//! repaintings so that [`high_water_mark`] covers the whole run.

use core::arch::asm;
use core::sync::atomic::{AtomicUsize, Ordering};

/// The paint pattern.
const PAINT: u32 = 0xDEAD_BEEF;
/// How far below the current stack pointer [`depth_of`] paints, bytes (bounded so that a
/// measurement on the 4 MiB mps2-an386 RAM stays quick; a depth that reaches it is reported as
/// an overflow of the measurement).
const WINDOW: usize = 32 * 1024;

extern "C" {
    /// End of .bss/.uninit: the lowest address the stack may grow to (cortex-m-rt).
    static __sheap: u32;
    /// Initial stack pointer, the top of RAM (cortex-m-rt).
    static _stack_start: u32;
}

/// Lowest stack address seen in use so far.
static LOWEST: AtomicUsize = AtomicUsize::new(usize::MAX);
/// Set when a measurement reached the bottom of its painted region.
static OVERFLOWED: AtomicUsize = AtomicUsize::new(0);

fn stack_bottom() -> usize {
    // Only the address of the linker symbol is taken (safe since Rust 1.82), never its value.
    let bottom = core::ptr::addr_of!(__sheap) as usize;
    (bottom + 3) & !3
}

fn stack_top() -> usize {
    core::ptr::addr_of!(_stack_start) as usize
}

fn current_sp() -> usize {
    let sp: usize;
    // SAFETY: reads the stack pointer only.
    unsafe { asm!("mov {}, sp", out(reg) sp, options(nomem, nostack, preserves_flags)) };
    sp
}

/// Paints every word from `bottom` up to the current stack pointer; returns that pointer.
#[inline(always)]
fn paint_from(bottom: usize) -> usize {
    let sp: usize;
    // SAFETY: writes only words in [bottom, sp), which hold no live data: the stack grows
    // down, nothing below sp is in use, and no interrupt is enabled in this firmware.
    unsafe {
        asm!(
            "mov {end}, sp",
            "2:",
            "cmp {p}, {end}",
            "bhs 3f",
            "str {pat}, [{p}]",
            "adds {p}, #4",
            "b 2b",
            "3:",
            p = inout(reg) bottom => _,
            end = out(reg) sp,
            pat = in(reg) PAINT,
            options(nostack),
        );
    }
    sp
}

/// The lowest address in `[bottom, top)` no longer holding the pattern (`top` if none).
fn lowest_touched(bottom: usize, top: usize) -> usize {
    let mut p = bottom;
    while p < top {
        // SAFETY: p is word aligned and inside RAM between the end of .bss and the stack pointer.
        let word = unsafe { core::ptr::read_volatile(p as *const u32) };
        if word != PAINT {
            return p;
        }
        p += 4;
    }
    top
}

fn record(low: usize, bottom: usize) {
    if low < LOWEST.load(Ordering::Relaxed) {
        LOWEST.store(low, Ordering::Relaxed);
    }
    if low <= bottom {
        OVERFLOWED.store(1, Ordering::Relaxed);
    }
}

/// Paints all free stack, from the end of .bss to the stack pointer. Call first in `main`.
pub fn paint_all() {
    let bottom = stack_bottom();
    let sp = paint_from(bottom);
    record(sp, bottom);
}

/// Runs `f` and returns how many bytes of stack it used below the caller's stack pointer.
#[inline(always)]
pub fn depth_of(f: impl FnOnce()) -> usize {
    let heap = stack_bottom();
    // Keep what the previous painting saw before this one overwrites it.
    record(lowest_touched(heap, current_sp()), heap);
    let bottom = current_sp().saturating_sub(WINDOW).max(heap);
    let sp = paint_from(bottom);
    f();
    let low = lowest_touched(bottom, sp);
    record(low, bottom);
    sp - low
}

/// The stack high-water mark of the whole run so far.
pub struct HighWater {
    /// Bytes of stack used at the deepest point, counted from the initial stack pointer.
    pub used: usize,
    /// Bytes of RAM available to the stack (initial stack pointer minus end of .bss).
    pub painted: usize,
    /// A measurement reached the bottom of its painted region: the figures are lower bounds.
    pub overflowed: bool,
}

/// The deepest stack use seen so far, over the whole run.
pub fn high_water_mark() -> HighWater {
    let heap = stack_bottom();
    record(lowest_touched(heap, current_sp()), heap);
    HighWater {
        used: stack_top() - LOWEST.load(Ordering::Relaxed),
        painted: stack_top() - heap,
        overflowed: OVERFLOWED.load(Ordering::Relaxed) != 0,
    }
}
