//! The object types of the C API: one controller type and one state type per strategy
//! (CIC, AIC, VIC, FOAIC, FOAIC on the measurement), each plain, guarded, and as three
//! Cartesian axes. Each is an opaque `uint32_t` array; its size and alignment are literal
//! constants (`FOAIC_*_SIZE`, `FOAIC_*_ALIGN`) that the header checks with `_Static_assert`
//! and that the `const` assertions below check against the Rust value it holds (see
//! `storage.rs` for the layout). A change of the core that changes a size fails the build
//! here; update the constant (and regenerate the header).
#![allow(unsafe_code)]

use crate::coefficients::FOAIC_SECTIONS;
use crate::ops::AXES;
use crate::storage::{layout_matches, Object};
use crate::via_export::{
    FoaicAxisViaExport, FoaicAxisViaExportState, FoaicMeasAxisViaExport,
    FoaicMeasAxisViaExportState, FoaicMeasViaExport, FoaicMeasViaExportState, FoaicViaExport,
    FoaicViaExportState,
};
use foaic::cartesian::{Cartesian, CartesianState};
use foaic::guard::{Guarded, GuardedState};
use foaic::strategy::{
    Aic, AicState, Cic, CicState, Foaic, FoaicOnMeasurement, FoaicState, Vic, VicState,
};

/// Size of [`FoaicCic`] in bytes.
pub const FOAIC_CIC_SIZE: usize = 44;
/// Size of [`FoaicCic`] in 32-bit words: the length of its opaque array.
pub const FOAIC_CIC_WORDS: usize = 11;
/// Alignment of [`FoaicCic`] in bytes.
pub const FOAIC_CIC_ALIGN: usize = 4;
/// Controller: CIC, traditional impedance control (Section 3.1). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicCic {
    _opaque: [u32; FOAIC_CIC_WORDS],
}
impl Object for FoaicCic {
    type Value = Cic;
    const TAG: u32 = 0x41414141;
}
const _: () = assert!(
    layout_matches::<FoaicCic>(FOAIC_CIC_SIZE, FOAIC_CIC_ALIGN)
        && FOAIC_CIC_SIZE == 4 * FOAIC_CIC_WORDS
);

/// Size of [`FoaicCicState`] in bytes.
pub const FOAIC_CIC_STATE_SIZE: usize = 16;
/// Size of [`FoaicCicState`] in 32-bit words: the length of its opaque array.
pub const FOAIC_CIC_STATE_WORDS: usize = 4;
/// Alignment of [`FoaicCicState`] in bytes.
pub const FOAIC_CIC_STATE_ALIGN: usize = 4;
/// State of `FoaicCic`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicCicState {
    _opaque: [u32; FOAIC_CIC_STATE_WORDS],
}
impl Object for FoaicCicState {
    type Value = CicState;
    const TAG: u32 = 0x42424242;
}
const _: () = assert!(layout_matches::<FoaicCicState>(
    FOAIC_CIC_STATE_SIZE,
    FOAIC_CIC_STATE_ALIGN
));

/// Size of [`FoaicCicGuarded`] in bytes.
pub const FOAIC_CIC_GUARDED_SIZE: usize = 240;
/// Size of [`FoaicCicGuarded`] in 32-bit words: the length of its opaque array.
pub const FOAIC_CIC_GUARDED_WORDS: usize = 60;
/// Alignment of [`FoaicCicGuarded`] in bytes.
pub const FOAIC_CIC_GUARDED_ALIGN: usize = 4;
/// Controller: CIC, traditional impedance control (Section 3.1) behind the input guard. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicCicGuarded {
    _opaque: [u32; FOAIC_CIC_GUARDED_WORDS],
}
impl Object for FoaicCicGuarded {
    type Value = Guarded<Cic>;
    const TAG: u32 = 0x43434343;
}
const _: () = assert!(layout_matches::<FoaicCicGuarded>(
    FOAIC_CIC_GUARDED_SIZE,
    FOAIC_CIC_GUARDED_ALIGN
));

/// Size of [`FoaicCicGuardedState`] in bytes.
pub const FOAIC_CIC_GUARDED_STATE_SIZE: usize = 120;
/// Size of [`FoaicCicGuardedState`] in 32-bit words: the length of its opaque array.
pub const FOAIC_CIC_GUARDED_STATE_WORDS: usize = 30;
/// Alignment of [`FoaicCicGuardedState`] in bytes.
pub const FOAIC_CIC_GUARDED_STATE_ALIGN: usize = 4;
/// State of `FoaicCicGuarded`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicCicGuardedState {
    _opaque: [u32; FOAIC_CIC_GUARDED_STATE_WORDS],
}
impl Object for FoaicCicGuardedState {
    type Value = GuardedState<CicState>;
    const TAG: u32 = 0x44444444;
}
const _: () = assert!(layout_matches::<FoaicCicGuardedState>(
    FOAIC_CIC_GUARDED_STATE_SIZE,
    FOAIC_CIC_GUARDED_STATE_ALIGN
));

/// Size of [`FoaicCicCartesian3`] in bytes.
pub const FOAIC_CIC_CARTESIAN3_SIZE: usize = 124;
/// Size of [`FoaicCicCartesian3`] in 32-bit words: the length of its opaque array.
pub const FOAIC_CIC_CARTESIAN3_WORDS: usize = 31;
/// Alignment of [`FoaicCicCartesian3`] in bytes.
pub const FOAIC_CIC_CARTESIAN3_ALIGN: usize = 4;
/// Controller: CIC, traditional impedance control (Section 3.1), three decoupled Cartesian axes (eq. 2 diagonal). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicCicCartesian3 {
    _opaque: [u32; FOAIC_CIC_CARTESIAN3_WORDS],
}
impl Object for FoaicCicCartesian3 {
    type Value = Cartesian<Cic, AXES>;
    const TAG: u32 = 0x45454545;
}
const _: () = assert!(layout_matches::<FoaicCicCartesian3>(
    FOAIC_CIC_CARTESIAN3_SIZE,
    FOAIC_CIC_CARTESIAN3_ALIGN
));

/// Size of [`FoaicCicCartesian3State`] in bytes.
pub const FOAIC_CIC_CARTESIAN3_STATE_SIZE: usize = 40;
/// Size of [`FoaicCicCartesian3State`] in 32-bit words: the length of its opaque array.
pub const FOAIC_CIC_CARTESIAN3_STATE_WORDS: usize = 10;
/// Alignment of [`FoaicCicCartesian3State`] in bytes.
pub const FOAIC_CIC_CARTESIAN3_STATE_ALIGN: usize = 4;
/// State of `FoaicCicCartesian3`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicCicCartesian3State {
    _opaque: [u32; FOAIC_CIC_CARTESIAN3_STATE_WORDS],
}
impl Object for FoaicCicCartesian3State {
    type Value = CartesianState<CicState, AXES>;
    const TAG: u32 = 0x46464646;
}
const _: () = assert!(layout_matches::<FoaicCicCartesian3State>(
    FOAIC_CIC_CARTESIAN3_STATE_SIZE,
    FOAIC_CIC_CARTESIAN3_STATE_ALIGN
));

/// Size of [`FoaicCicGuardedCartesian3`] in bytes.
pub const FOAIC_CIC_GUARDED_CARTESIAN3_SIZE: usize = 712;
/// Size of [`FoaicCicGuardedCartesian3`] in 32-bit words: the length of its opaque array.
pub const FOAIC_CIC_GUARDED_CARTESIAN3_WORDS: usize = 178;
/// Alignment of [`FoaicCicGuardedCartesian3`] in bytes.
pub const FOAIC_CIC_GUARDED_CARTESIAN3_ALIGN: usize = 4;
/// Controller: CIC, traditional impedance control (Section 3.1) behind the input guard, three decoupled Cartesian axes (eq. 2 diagonal). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicCicGuardedCartesian3 {
    _opaque: [u32; FOAIC_CIC_GUARDED_CARTESIAN3_WORDS],
}
impl Object for FoaicCicGuardedCartesian3 {
    type Value = Cartesian<Guarded<Cic>, AXES>;
    const TAG: u32 = 0x47474747;
}
const _: () = assert!(layout_matches::<FoaicCicGuardedCartesian3>(
    FOAIC_CIC_GUARDED_CARTESIAN3_SIZE,
    FOAIC_CIC_GUARDED_CARTESIAN3_ALIGN
));

/// Size of [`FoaicCicGuardedCartesian3State`] in bytes.
pub const FOAIC_CIC_GUARDED_CARTESIAN3_STATE_SIZE: usize = 352;
/// Size of [`FoaicCicGuardedCartesian3State`] in 32-bit words: the length of its opaque array.
pub const FOAIC_CIC_GUARDED_CARTESIAN3_STATE_WORDS: usize = 88;
/// Alignment of [`FoaicCicGuardedCartesian3State`] in bytes.
pub const FOAIC_CIC_GUARDED_CARTESIAN3_STATE_ALIGN: usize = 4;
/// State of `FoaicCicGuardedCartesian3`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicCicGuardedCartesian3State {
    _opaque: [u32; FOAIC_CIC_GUARDED_CARTESIAN3_STATE_WORDS],
}
impl Object for FoaicCicGuardedCartesian3State {
    type Value = CartesianState<GuardedState<CicState>, AXES>;
    const TAG: u32 = 0x48484848;
}
const _: () = assert!(layout_matches::<FoaicCicGuardedCartesian3State>(
    FOAIC_CIC_GUARDED_CARTESIAN3_STATE_SIZE,
    FOAIC_CIC_GUARDED_CARTESIAN3_STATE_ALIGN
));

/// Size of [`FoaicAic`] in bytes.
pub const FOAIC_AIC_SIZE: usize = 84;
/// Size of [`FoaicAic`] in 32-bit words: the length of its opaque array.
pub const FOAIC_AIC_WORDS: usize = 21;
/// Alignment of [`FoaicAic`] in bytes.
pub const FOAIC_AIC_ALIGN: usize = 4;
/// Controller: AIC, adaptive impedance control with plain impedance (reconstruction of the paper's ref. 20). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicAic {
    _opaque: [u32; FOAIC_AIC_WORDS],
}
impl Object for FoaicAic {
    type Value = Aic;
    const TAG: u32 = 0x49494949;
}
const _: () = assert!(
    layout_matches::<FoaicAic>(FOAIC_AIC_SIZE, FOAIC_AIC_ALIGN)
        && FOAIC_AIC_SIZE == 4 * FOAIC_AIC_WORDS
);

/// Size of [`FoaicAicState`] in bytes.
pub const FOAIC_AIC_STATE_SIZE: usize = 32;
/// Size of [`FoaicAicState`] in 32-bit words: the length of its opaque array.
pub const FOAIC_AIC_STATE_WORDS: usize = 8;
/// Alignment of [`FoaicAicState`] in bytes.
pub const FOAIC_AIC_STATE_ALIGN: usize = 4;
/// State of `FoaicAic`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicAicState {
    _opaque: [u32; FOAIC_AIC_STATE_WORDS],
}
impl Object for FoaicAicState {
    type Value = AicState;
    const TAG: u32 = 0x4a4a4a4a;
}
const _: () = assert!(layout_matches::<FoaicAicState>(
    FOAIC_AIC_STATE_SIZE,
    FOAIC_AIC_STATE_ALIGN
));

/// Size of [`FoaicAicGuarded`] in bytes.
pub const FOAIC_AIC_GUARDED_SIZE: usize = 280;
/// Size of [`FoaicAicGuarded`] in 32-bit words: the length of its opaque array.
pub const FOAIC_AIC_GUARDED_WORDS: usize = 70;
/// Alignment of [`FoaicAicGuarded`] in bytes.
pub const FOAIC_AIC_GUARDED_ALIGN: usize = 4;
/// Controller: AIC, adaptive impedance control with plain impedance (reconstruction of the paper's ref. 20) behind the input guard. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicAicGuarded {
    _opaque: [u32; FOAIC_AIC_GUARDED_WORDS],
}
impl Object for FoaicAicGuarded {
    type Value = Guarded<Aic>;
    const TAG: u32 = 0x4b4b4b4b;
}
const _: () = assert!(layout_matches::<FoaicAicGuarded>(
    FOAIC_AIC_GUARDED_SIZE,
    FOAIC_AIC_GUARDED_ALIGN
));

/// Size of [`FoaicAicGuardedState`] in bytes.
pub const FOAIC_AIC_GUARDED_STATE_SIZE: usize = 136;
/// Size of [`FoaicAicGuardedState`] in 32-bit words: the length of its opaque array.
pub const FOAIC_AIC_GUARDED_STATE_WORDS: usize = 34;
/// Alignment of [`FoaicAicGuardedState`] in bytes.
pub const FOAIC_AIC_GUARDED_STATE_ALIGN: usize = 4;
/// State of `FoaicAicGuarded`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicAicGuardedState {
    _opaque: [u32; FOAIC_AIC_GUARDED_STATE_WORDS],
}
impl Object for FoaicAicGuardedState {
    type Value = GuardedState<AicState>;
    const TAG: u32 = 0x4c4c4c4c;
}
const _: () = assert!(layout_matches::<FoaicAicGuardedState>(
    FOAIC_AIC_GUARDED_STATE_SIZE,
    FOAIC_AIC_GUARDED_STATE_ALIGN
));

/// Size of [`FoaicAicCartesian3`] in bytes.
pub const FOAIC_AIC_CARTESIAN3_SIZE: usize = 244;
/// Size of [`FoaicAicCartesian3`] in 32-bit words: the length of its opaque array.
pub const FOAIC_AIC_CARTESIAN3_WORDS: usize = 61;
/// Alignment of [`FoaicAicCartesian3`] in bytes.
pub const FOAIC_AIC_CARTESIAN3_ALIGN: usize = 4;
/// Controller: AIC, adaptive impedance control with plain impedance (reconstruction of the paper's ref. 20), three decoupled Cartesian axes (eq. 2 diagonal). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicAicCartesian3 {
    _opaque: [u32; FOAIC_AIC_CARTESIAN3_WORDS],
}
impl Object for FoaicAicCartesian3 {
    type Value = Cartesian<Aic, AXES>;
    const TAG: u32 = 0x4d4d4d4d;
}
const _: () = assert!(layout_matches::<FoaicAicCartesian3>(
    FOAIC_AIC_CARTESIAN3_SIZE,
    FOAIC_AIC_CARTESIAN3_ALIGN
));

/// Size of [`FoaicAicCartesian3State`] in bytes.
pub const FOAIC_AIC_CARTESIAN3_STATE_SIZE: usize = 88;
/// Size of [`FoaicAicCartesian3State`] in 32-bit words: the length of its opaque array.
pub const FOAIC_AIC_CARTESIAN3_STATE_WORDS: usize = 22;
/// Alignment of [`FoaicAicCartesian3State`] in bytes.
pub const FOAIC_AIC_CARTESIAN3_STATE_ALIGN: usize = 4;
/// State of `FoaicAicCartesian3`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicAicCartesian3State {
    _opaque: [u32; FOAIC_AIC_CARTESIAN3_STATE_WORDS],
}
impl Object for FoaicAicCartesian3State {
    type Value = CartesianState<AicState, AXES>;
    const TAG: u32 = 0x4e4e4e4e;
}
const _: () = assert!(layout_matches::<FoaicAicCartesian3State>(
    FOAIC_AIC_CARTESIAN3_STATE_SIZE,
    FOAIC_AIC_CARTESIAN3_STATE_ALIGN
));

/// Size of [`FoaicAicGuardedCartesian3`] in bytes.
pub const FOAIC_AIC_GUARDED_CARTESIAN3_SIZE: usize = 832;
/// Size of [`FoaicAicGuardedCartesian3`] in 32-bit words: the length of its opaque array.
pub const FOAIC_AIC_GUARDED_CARTESIAN3_WORDS: usize = 208;
/// Alignment of [`FoaicAicGuardedCartesian3`] in bytes.
pub const FOAIC_AIC_GUARDED_CARTESIAN3_ALIGN: usize = 4;
/// Controller: AIC, adaptive impedance control with plain impedance (reconstruction of the paper's ref. 20) behind the input guard, three decoupled Cartesian axes (eq. 2 diagonal). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicAicGuardedCartesian3 {
    _opaque: [u32; FOAIC_AIC_GUARDED_CARTESIAN3_WORDS],
}
impl Object for FoaicAicGuardedCartesian3 {
    type Value = Cartesian<Guarded<Aic>, AXES>;
    const TAG: u32 = 0x4f4f4f4f;
}
const _: () = assert!(layout_matches::<FoaicAicGuardedCartesian3>(
    FOAIC_AIC_GUARDED_CARTESIAN3_SIZE,
    FOAIC_AIC_GUARDED_CARTESIAN3_ALIGN
));

/// Size of [`FoaicAicGuardedCartesian3State`] in bytes.
pub const FOAIC_AIC_GUARDED_CARTESIAN3_STATE_SIZE: usize = 400;
/// Size of [`FoaicAicGuardedCartesian3State`] in 32-bit words: the length of its opaque array.
pub const FOAIC_AIC_GUARDED_CARTESIAN3_STATE_WORDS: usize = 100;
/// Alignment of [`FoaicAicGuardedCartesian3State`] in bytes.
pub const FOAIC_AIC_GUARDED_CARTESIAN3_STATE_ALIGN: usize = 4;
/// State of `FoaicAicGuardedCartesian3`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicAicGuardedCartesian3State {
    _opaque: [u32; FOAIC_AIC_GUARDED_CARTESIAN3_STATE_WORDS],
}
impl Object for FoaicAicGuardedCartesian3State {
    type Value = CartesianState<GuardedState<AicState>, AXES>;
    const TAG: u32 = 0x50505050;
}
const _: () = assert!(layout_matches::<FoaicAicGuardedCartesian3State>(
    FOAIC_AIC_GUARDED_CARTESIAN3_STATE_SIZE,
    FOAIC_AIC_GUARDED_CARTESIAN3_STATE_ALIGN
));

/// Size of [`FoaicVic`] in bytes.
pub const FOAIC_VIC_SIZE: usize = 92;
/// Size of [`FoaicVic`] in 32-bit words: the length of its opaque array.
pub const FOAIC_VIC_WORDS: usize = 23;
/// Alignment of [`FoaicVic`] in bytes.
pub const FOAIC_VIC_ALIGN: usize = 4;
/// Controller: VIC, adaptive variable-damping impedance control (reconstruction of the paper's ref. 22). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicVic {
    _opaque: [u32; FOAIC_VIC_WORDS],
}
impl Object for FoaicVic {
    type Value = Vic;
    const TAG: u32 = 0x51515151;
}
const _: () = assert!(
    layout_matches::<FoaicVic>(FOAIC_VIC_SIZE, FOAIC_VIC_ALIGN)
        && FOAIC_VIC_SIZE == 4 * FOAIC_VIC_WORDS
);

/// Size of [`FoaicVicState`] in bytes.
pub const FOAIC_VIC_STATE_SIZE: usize = 40;
/// Size of [`FoaicVicState`] in 32-bit words: the length of its opaque array.
pub const FOAIC_VIC_STATE_WORDS: usize = 10;
/// Alignment of [`FoaicVicState`] in bytes.
pub const FOAIC_VIC_STATE_ALIGN: usize = 4;
/// State of `FoaicVic`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicVicState {
    _opaque: [u32; FOAIC_VIC_STATE_WORDS],
}
impl Object for FoaicVicState {
    type Value = VicState;
    const TAG: u32 = 0x52525252;
}
const _: () = assert!(layout_matches::<FoaicVicState>(
    FOAIC_VIC_STATE_SIZE,
    FOAIC_VIC_STATE_ALIGN
));

/// Size of [`FoaicVicGuarded`] in bytes.
pub const FOAIC_VIC_GUARDED_SIZE: usize = 288;
/// Size of [`FoaicVicGuarded`] in 32-bit words: the length of its opaque array.
pub const FOAIC_VIC_GUARDED_WORDS: usize = 72;
/// Alignment of [`FoaicVicGuarded`] in bytes.
pub const FOAIC_VIC_GUARDED_ALIGN: usize = 4;
/// Controller: VIC, adaptive variable-damping impedance control (reconstruction of the paper's ref. 22) behind the input guard. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicVicGuarded {
    _opaque: [u32; FOAIC_VIC_GUARDED_WORDS],
}
impl Object for FoaicVicGuarded {
    type Value = Guarded<Vic>;
    const TAG: u32 = 0x53535353;
}
const _: () = assert!(layout_matches::<FoaicVicGuarded>(
    FOAIC_VIC_GUARDED_SIZE,
    FOAIC_VIC_GUARDED_ALIGN
));

/// Size of [`FoaicVicGuardedState`] in bytes.
pub const FOAIC_VIC_GUARDED_STATE_SIZE: usize = 144;
/// Size of [`FoaicVicGuardedState`] in 32-bit words: the length of its opaque array.
pub const FOAIC_VIC_GUARDED_STATE_WORDS: usize = 36;
/// Alignment of [`FoaicVicGuardedState`] in bytes.
pub const FOAIC_VIC_GUARDED_STATE_ALIGN: usize = 4;
/// State of `FoaicVicGuarded`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicVicGuardedState {
    _opaque: [u32; FOAIC_VIC_GUARDED_STATE_WORDS],
}
impl Object for FoaicVicGuardedState {
    type Value = GuardedState<VicState>;
    const TAG: u32 = 0x54545454;
}
const _: () = assert!(layout_matches::<FoaicVicGuardedState>(
    FOAIC_VIC_GUARDED_STATE_SIZE,
    FOAIC_VIC_GUARDED_STATE_ALIGN
));

/// Size of [`FoaicVicCartesian3`] in bytes.
pub const FOAIC_VIC_CARTESIAN3_SIZE: usize = 268;
/// Size of [`FoaicVicCartesian3`] in 32-bit words: the length of its opaque array.
pub const FOAIC_VIC_CARTESIAN3_WORDS: usize = 67;
/// Alignment of [`FoaicVicCartesian3`] in bytes.
pub const FOAIC_VIC_CARTESIAN3_ALIGN: usize = 4;
/// Controller: VIC, adaptive variable-damping impedance control (reconstruction of the paper's ref. 22), three decoupled Cartesian axes (eq. 2 diagonal). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicVicCartesian3 {
    _opaque: [u32; FOAIC_VIC_CARTESIAN3_WORDS],
}
impl Object for FoaicVicCartesian3 {
    type Value = Cartesian<Vic, AXES>;
    const TAG: u32 = 0x55555555;
}
const _: () = assert!(layout_matches::<FoaicVicCartesian3>(
    FOAIC_VIC_CARTESIAN3_SIZE,
    FOAIC_VIC_CARTESIAN3_ALIGN
));

/// Size of [`FoaicVicCartesian3State`] in bytes.
pub const FOAIC_VIC_CARTESIAN3_STATE_SIZE: usize = 112;
/// Size of [`FoaicVicCartesian3State`] in 32-bit words: the length of its opaque array.
pub const FOAIC_VIC_CARTESIAN3_STATE_WORDS: usize = 28;
/// Alignment of [`FoaicVicCartesian3State`] in bytes.
pub const FOAIC_VIC_CARTESIAN3_STATE_ALIGN: usize = 4;
/// State of `FoaicVicCartesian3`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicVicCartesian3State {
    _opaque: [u32; FOAIC_VIC_CARTESIAN3_STATE_WORDS],
}
impl Object for FoaicVicCartesian3State {
    type Value = CartesianState<VicState, AXES>;
    const TAG: u32 = 0x56565656;
}
const _: () = assert!(layout_matches::<FoaicVicCartesian3State>(
    FOAIC_VIC_CARTESIAN3_STATE_SIZE,
    FOAIC_VIC_CARTESIAN3_STATE_ALIGN
));

/// Size of [`FoaicVicGuardedCartesian3`] in bytes.
pub const FOAIC_VIC_GUARDED_CARTESIAN3_SIZE: usize = 856;
/// Size of [`FoaicVicGuardedCartesian3`] in 32-bit words: the length of its opaque array.
pub const FOAIC_VIC_GUARDED_CARTESIAN3_WORDS: usize = 214;
/// Alignment of [`FoaicVicGuardedCartesian3`] in bytes.
pub const FOAIC_VIC_GUARDED_CARTESIAN3_ALIGN: usize = 4;
/// Controller: VIC, adaptive variable-damping impedance control (reconstruction of the paper's ref. 22) behind the input guard, three decoupled Cartesian axes (eq. 2 diagonal). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicVicGuardedCartesian3 {
    _opaque: [u32; FOAIC_VIC_GUARDED_CARTESIAN3_WORDS],
}
impl Object for FoaicVicGuardedCartesian3 {
    type Value = Cartesian<Guarded<Vic>, AXES>;
    const TAG: u32 = 0x57575757;
}
const _: () = assert!(layout_matches::<FoaicVicGuardedCartesian3>(
    FOAIC_VIC_GUARDED_CARTESIAN3_SIZE,
    FOAIC_VIC_GUARDED_CARTESIAN3_ALIGN
));

/// Size of [`FoaicVicGuardedCartesian3State`] in bytes.
pub const FOAIC_VIC_GUARDED_CARTESIAN3_STATE_SIZE: usize = 424;
/// Size of [`FoaicVicGuardedCartesian3State`] in 32-bit words: the length of its opaque array.
pub const FOAIC_VIC_GUARDED_CARTESIAN3_STATE_WORDS: usize = 106;
/// Alignment of [`FoaicVicGuardedCartesian3State`] in bytes.
pub const FOAIC_VIC_GUARDED_CARTESIAN3_STATE_ALIGN: usize = 4;
/// State of `FoaicVicGuardedCartesian3`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicVicGuardedCartesian3State {
    _opaque: [u32; FOAIC_VIC_GUARDED_CARTESIAN3_STATE_WORDS],
}
impl Object for FoaicVicGuardedCartesian3State {
    type Value = CartesianState<GuardedState<VicState>, AXES>;
    const TAG: u32 = 0x58585858;
}
const _: () = assert!(layout_matches::<FoaicVicGuardedCartesian3State>(
    FOAIC_VIC_GUARDED_CARTESIAN3_STATE_SIZE,
    FOAIC_VIC_GUARDED_CARTESIAN3_STATE_ALIGN
));

/// Size of [`FoaicFoaic`] in bytes.
pub const FOAIC_FOAIC_SIZE: usize = 248;
/// Size of [`FoaicFoaic`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_WORDS: usize = 62;
/// Alignment of [`FoaicFoaic`] in bytes.
pub const FOAIC_FOAIC_ALIGN: usize = 4;
/// Controller: FOAIC with N = 5, the paper's controller (Section 4, eq. 37). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaic {
    _opaque: [u32; FOAIC_FOAIC_WORDS],
}
impl Object for FoaicFoaic {
    type Value = Foaic<FOAIC_SECTIONS>;
    const TAG: u32 = 0x59595959;
}
const _: () = assert!(layout_matches::<FoaicFoaic>(
    FOAIC_FOAIC_SIZE,
    FOAIC_FOAIC_ALIGN
));

/// Size of [`FoaicFoaicState`] in bytes.
pub const FOAIC_FOAIC_STATE_SIZE: usize = 136;
/// Size of [`FoaicFoaicState`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_STATE_WORDS: usize = 34;
/// Alignment of [`FoaicFoaicState`] in bytes.
pub const FOAIC_FOAIC_STATE_ALIGN: usize = 4;
/// State of `FoaicFoaic`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicState {
    _opaque: [u32; FOAIC_FOAIC_STATE_WORDS],
}
impl Object for FoaicFoaicState {
    type Value = FoaicState<FOAIC_SECTIONS>;
    const TAG: u32 = 0x5a5a5a5a;
}
const _: () = assert!(layout_matches::<FoaicFoaicState>(
    FOAIC_FOAIC_STATE_SIZE,
    FOAIC_FOAIC_STATE_ALIGN
));

/// Size of [`FoaicFoaicGuarded`] in bytes.
pub const FOAIC_FOAIC_GUARDED_SIZE: usize = 448;
/// Size of [`FoaicFoaicGuarded`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_GUARDED_WORDS: usize = 112;
/// Alignment of [`FoaicFoaicGuarded`] in bytes.
pub const FOAIC_FOAIC_GUARDED_ALIGN: usize = 4;
/// Controller: FOAIC with N = 5, the paper's controller (Section 4, eq. 37) behind the input guard. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicGuarded {
    _opaque: [u32; FOAIC_FOAIC_GUARDED_WORDS],
}
impl Object for FoaicFoaicGuarded {
    type Value = Guarded<FoaicViaExport>;
    const TAG: u32 = 0x5b5b5b5b;
}
const _: () = assert!(layout_matches::<FoaicFoaicGuarded>(
    FOAIC_FOAIC_GUARDED_SIZE,
    FOAIC_FOAIC_GUARDED_ALIGN
));

/// Size of [`FoaicFoaicGuardedState`] in bytes.
pub const FOAIC_FOAIC_GUARDED_STATE_SIZE: usize = 244;
/// Size of [`FoaicFoaicGuardedState`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_GUARDED_STATE_WORDS: usize = 61;
/// Alignment of [`FoaicFoaicGuardedState`] in bytes.
pub const FOAIC_FOAIC_GUARDED_STATE_ALIGN: usize = 4;
/// State of `FoaicFoaicGuarded`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicGuardedState {
    _opaque: [u32; FOAIC_FOAIC_GUARDED_STATE_WORDS],
}
impl Object for FoaicFoaicGuardedState {
    type Value = GuardedState<FoaicViaExportState>;
    const TAG: u32 = 0x5c5c5c5c;
}
const _: () = assert!(layout_matches::<FoaicFoaicGuardedState>(
    FOAIC_FOAIC_GUARDED_STATE_SIZE,
    FOAIC_FOAIC_GUARDED_STATE_ALIGN
));

/// Size of [`FoaicFoaicCartesian3`] in bytes.
pub const FOAIC_FOAIC_CARTESIAN3_SIZE: usize = 748;
/// Size of [`FoaicFoaicCartesian3`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_CARTESIAN3_WORDS: usize = 187;
/// Alignment of [`FoaicFoaicCartesian3`] in bytes.
pub const FOAIC_FOAIC_CARTESIAN3_ALIGN: usize = 4;
/// Controller: FOAIC with N = 5, the paper's controller (Section 4, eq. 37), three decoupled Cartesian axes (eq. 2 diagonal). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicCartesian3 {
    _opaque: [u32; FOAIC_FOAIC_CARTESIAN3_WORDS],
}
impl Object for FoaicFoaicCartesian3 {
    type Value = Cartesian<FoaicViaExport, AXES>;
    const TAG: u32 = 0x5d5d5d5d;
}
const _: () = assert!(layout_matches::<FoaicFoaicCartesian3>(
    FOAIC_FOAIC_CARTESIAN3_SIZE,
    FOAIC_FOAIC_CARTESIAN3_ALIGN
));

/// Size of [`FoaicFoaicCartesian3State`] in bytes.
pub const FOAIC_FOAIC_CARTESIAN3_STATE_SIZE: usize = 412;
/// Size of [`FoaicFoaicCartesian3State`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_CARTESIAN3_STATE_WORDS: usize = 103;
/// Alignment of [`FoaicFoaicCartesian3State`] in bytes.
pub const FOAIC_FOAIC_CARTESIAN3_STATE_ALIGN: usize = 4;
/// State of `FoaicFoaicCartesian3`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicCartesian3State {
    _opaque: [u32; FOAIC_FOAIC_CARTESIAN3_STATE_WORDS],
}
impl Object for FoaicFoaicCartesian3State {
    type Value = CartesianState<FoaicViaExportState, AXES>;
    const TAG: u32 = 0x5e5e5e5e;
}
const _: () = assert!(layout_matches::<FoaicFoaicCartesian3State>(
    FOAIC_FOAIC_CARTESIAN3_STATE_SIZE,
    FOAIC_FOAIC_CARTESIAN3_STATE_ALIGN
));

/// Size of [`FoaicFoaicGuardedCartesian3`] in bytes.
pub const FOAIC_FOAIC_GUARDED_CARTESIAN3_SIZE: usize = 1336;
/// Size of [`FoaicFoaicGuardedCartesian3`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_GUARDED_CARTESIAN3_WORDS: usize = 334;
/// Alignment of [`FoaicFoaicGuardedCartesian3`] in bytes.
pub const FOAIC_FOAIC_GUARDED_CARTESIAN3_ALIGN: usize = 4;
/// Controller: FOAIC with N = 5, the paper's controller (Section 4, eq. 37) behind the input guard, three decoupled Cartesian axes (eq. 2 diagonal). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicGuardedCartesian3 {
    _opaque: [u32; FOAIC_FOAIC_GUARDED_CARTESIAN3_WORDS],
}
impl Object for FoaicFoaicGuardedCartesian3 {
    type Value = Cartesian<Guarded<FoaicAxisViaExport>, AXES>;
    const TAG: u32 = 0x5f5f5f5f;
}
const _: () = assert!(layout_matches::<FoaicFoaicGuardedCartesian3>(
    FOAIC_FOAIC_GUARDED_CARTESIAN3_SIZE,
    FOAIC_FOAIC_GUARDED_CARTESIAN3_ALIGN
));

/// Size of [`FoaicFoaicGuardedCartesian3State`] in bytes.
pub const FOAIC_FOAIC_GUARDED_CARTESIAN3_STATE_SIZE: usize = 724;
/// Size of [`FoaicFoaicGuardedCartesian3State`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_GUARDED_CARTESIAN3_STATE_WORDS: usize = 181;
/// Alignment of [`FoaicFoaicGuardedCartesian3State`] in bytes.
pub const FOAIC_FOAIC_GUARDED_CARTESIAN3_STATE_ALIGN: usize = 4;
/// State of `FoaicFoaicGuardedCartesian3`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicGuardedCartesian3State {
    _opaque: [u32; FOAIC_FOAIC_GUARDED_CARTESIAN3_STATE_WORDS],
}
impl Object for FoaicFoaicGuardedCartesian3State {
    type Value = CartesianState<GuardedState<FoaicAxisViaExportState>, AXES>;
    const TAG: u32 = 0x60606060;
}
const _: () = assert!(layout_matches::<FoaicFoaicGuardedCartesian3State>(
    FOAIC_FOAIC_GUARDED_CARTESIAN3_STATE_SIZE,
    FOAIC_FOAIC_GUARDED_CARTESIAN3_STATE_ALIGN
));

/// Size of [`FoaicFoaicMeas`] in bytes.
pub const FOAIC_FOAIC_MEAS_SIZE: usize = 248;
/// Size of [`FoaicFoaicMeas`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_MEAS_WORDS: usize = 62;
/// Alignment of [`FoaicFoaicMeas`] in bytes.
pub const FOAIC_FOAIC_MEAS_ALIGN: usize = 4;
/// Controller: FOAIC with N = 5 and the derivative on the measured force (not in the paper). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicMeas {
    _opaque: [u32; FOAIC_FOAIC_MEAS_WORDS],
}
impl Object for FoaicFoaicMeas {
    type Value = FoaicOnMeasurement<FOAIC_SECTIONS>;
    const TAG: u32 = 0x61616161;
}
const _: () = assert!(layout_matches::<FoaicFoaicMeas>(
    FOAIC_FOAIC_MEAS_SIZE,
    FOAIC_FOAIC_MEAS_ALIGN
));

/// Size of [`FoaicFoaicMeasState`] in bytes.
pub const FOAIC_FOAIC_MEAS_STATE_SIZE: usize = 136;
/// Size of [`FoaicFoaicMeasState`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_MEAS_STATE_WORDS: usize = 34;
/// Alignment of [`FoaicFoaicMeasState`] in bytes.
pub const FOAIC_FOAIC_MEAS_STATE_ALIGN: usize = 4;
/// State of `FoaicFoaicMeas`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicMeasState {
    _opaque: [u32; FOAIC_FOAIC_MEAS_STATE_WORDS],
}
impl Object for FoaicFoaicMeasState {
    type Value = FoaicState<FOAIC_SECTIONS>;
    const TAG: u32 = 0x62626262;
}
const _: () = assert!(layout_matches::<FoaicFoaicMeasState>(
    FOAIC_FOAIC_MEAS_STATE_SIZE,
    FOAIC_FOAIC_MEAS_STATE_ALIGN
));

/// Size of [`FoaicFoaicMeasGuarded`] in bytes.
pub const FOAIC_FOAIC_MEAS_GUARDED_SIZE: usize = 448;
/// Size of [`FoaicFoaicMeasGuarded`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_MEAS_GUARDED_WORDS: usize = 112;
/// Alignment of [`FoaicFoaicMeasGuarded`] in bytes.
pub const FOAIC_FOAIC_MEAS_GUARDED_ALIGN: usize = 4;
/// Controller: FOAIC with N = 5 and the derivative on the measured force (not in the paper) behind the input guard. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicMeasGuarded {
    _opaque: [u32; FOAIC_FOAIC_MEAS_GUARDED_WORDS],
}
impl Object for FoaicFoaicMeasGuarded {
    type Value = Guarded<FoaicMeasViaExport>;
    const TAG: u32 = 0x63636363;
}
const _: () = assert!(layout_matches::<FoaicFoaicMeasGuarded>(
    FOAIC_FOAIC_MEAS_GUARDED_SIZE,
    FOAIC_FOAIC_MEAS_GUARDED_ALIGN
));

/// Size of [`FoaicFoaicMeasGuardedState`] in bytes.
pub const FOAIC_FOAIC_MEAS_GUARDED_STATE_SIZE: usize = 244;
/// Size of [`FoaicFoaicMeasGuardedState`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_MEAS_GUARDED_STATE_WORDS: usize = 61;
/// Alignment of [`FoaicFoaicMeasGuardedState`] in bytes.
pub const FOAIC_FOAIC_MEAS_GUARDED_STATE_ALIGN: usize = 4;
/// State of `FoaicFoaicMeasGuarded`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicMeasGuardedState {
    _opaque: [u32; FOAIC_FOAIC_MEAS_GUARDED_STATE_WORDS],
}
impl Object for FoaicFoaicMeasGuardedState {
    type Value = GuardedState<FoaicMeasViaExportState>;
    const TAG: u32 = 0x64646464;
}
const _: () = assert!(layout_matches::<FoaicFoaicMeasGuardedState>(
    FOAIC_FOAIC_MEAS_GUARDED_STATE_SIZE,
    FOAIC_FOAIC_MEAS_GUARDED_STATE_ALIGN
));

/// Size of [`FoaicFoaicMeasCartesian3`] in bytes.
pub const FOAIC_FOAIC_MEAS_CARTESIAN3_SIZE: usize = 748;
/// Size of [`FoaicFoaicMeasCartesian3`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_MEAS_CARTESIAN3_WORDS: usize = 187;
/// Alignment of [`FoaicFoaicMeasCartesian3`] in bytes.
pub const FOAIC_FOAIC_MEAS_CARTESIAN3_ALIGN: usize = 4;
/// Controller: FOAIC with N = 5 and the derivative on the measured force (not in the paper), three decoupled Cartesian axes (eq. 2 diagonal). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicMeasCartesian3 {
    _opaque: [u32; FOAIC_FOAIC_MEAS_CARTESIAN3_WORDS],
}
impl Object for FoaicFoaicMeasCartesian3 {
    type Value = Cartesian<FoaicMeasViaExport, AXES>;
    const TAG: u32 = 0x65656565;
}
const _: () = assert!(layout_matches::<FoaicFoaicMeasCartesian3>(
    FOAIC_FOAIC_MEAS_CARTESIAN3_SIZE,
    FOAIC_FOAIC_MEAS_CARTESIAN3_ALIGN
));

/// Size of [`FoaicFoaicMeasCartesian3State`] in bytes.
pub const FOAIC_FOAIC_MEAS_CARTESIAN3_STATE_SIZE: usize = 412;
/// Size of [`FoaicFoaicMeasCartesian3State`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_MEAS_CARTESIAN3_STATE_WORDS: usize = 103;
/// Alignment of [`FoaicFoaicMeasCartesian3State`] in bytes.
pub const FOAIC_FOAIC_MEAS_CARTESIAN3_STATE_ALIGN: usize = 4;
/// State of `FoaicFoaicMeasCartesian3`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicMeasCartesian3State {
    _opaque: [u32; FOAIC_FOAIC_MEAS_CARTESIAN3_STATE_WORDS],
}
impl Object for FoaicFoaicMeasCartesian3State {
    type Value = CartesianState<FoaicMeasViaExportState, AXES>;
    const TAG: u32 = 0x66666666;
}
const _: () = assert!(layout_matches::<FoaicFoaicMeasCartesian3State>(
    FOAIC_FOAIC_MEAS_CARTESIAN3_STATE_SIZE,
    FOAIC_FOAIC_MEAS_CARTESIAN3_STATE_ALIGN
));

/// Size of [`FoaicFoaicMeasGuardedCartesian3`] in bytes.
pub const FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_SIZE: usize = 1336;
/// Size of [`FoaicFoaicMeasGuardedCartesian3`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_WORDS: usize = 334;
/// Alignment of [`FoaicFoaicMeasGuardedCartesian3`] in bytes.
pub const FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_ALIGN: usize = 4;
/// Controller: FOAIC with N = 5 and the derivative on the measured force (not in the paper) behind the input guard, three decoupled Cartesian axes (eq. 2 diagonal). Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicMeasGuardedCartesian3 {
    _opaque: [u32; FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_WORDS],
}
impl Object for FoaicFoaicMeasGuardedCartesian3 {
    type Value = Cartesian<Guarded<FoaicMeasAxisViaExport>, AXES>;
    const TAG: u32 = 0x67676767;
}
const _: () = assert!(layout_matches::<FoaicFoaicMeasGuardedCartesian3>(
    FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_SIZE,
    FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_ALIGN
));

/// Size of [`FoaicFoaicMeasGuardedCartesian3State`] in bytes.
pub const FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_STATE_SIZE: usize = 724;
/// Size of [`FoaicFoaicMeasGuardedCartesian3State`] in 32-bit words: the length of its opaque array.
pub const FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_STATE_WORDS: usize = 181;
/// Alignment of [`FoaicFoaicMeasGuardedCartesian3State`] in bytes.
pub const FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_STATE_ALIGN: usize = 4;
/// State of `FoaicFoaicMeasGuardedCartesian3`. Opaque caller-owned storage: declare it zero-initialised, build it with its
/// constructor, never copy it by hand into a differently aligned buffer.
#[repr(C)]
pub struct FoaicFoaicMeasGuardedCartesian3State {
    _opaque: [u32; FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_STATE_WORDS],
}
impl Object for FoaicFoaicMeasGuardedCartesian3State {
    type Value = CartesianState<GuardedState<FoaicMeasAxisViaExportState>, AXES>;
    const TAG: u32 = 0x68686868;
}
const _: () = assert!(layout_matches::<FoaicFoaicMeasGuardedCartesian3State>(
    FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_STATE_SIZE,
    FOAIC_FOAIC_MEAS_GUARDED_CARTESIAN3_STATE_ALIGN
));
