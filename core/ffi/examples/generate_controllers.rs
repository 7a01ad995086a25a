//! Writes `core/ffi/src/controllers.rs`, the exported controller functions, to stdout.
//!
//! cbindgen reads the crate's source and cannot see the output of macros, so the ~120
//! exported functions (every object type × constructor, reset, step, initial command, missed
//! sample, supervisor query, and FOAIC's coefficients and retuning) must be written out in
//! the source for `include/foaic.h` to declare them. They are written here once, as one
//! template per kind of function over the table of strategies below, and generated:
//!
//! ```sh
//! cargo run -q -p foaic-ffi --example generate_controllers | rustfmt --edition 2021 > core/ffi/src/controllers.rs
//! ```
//!
//! `core/ffi/tests/run` regenerates the file the same way and fails when the committed one
//! differs. The shared bodies live in `src/ops.rs`; a function here is its doc comment (which
//! cbindgen copies into the header as the function's contract) and a one-line call.
use std::fmt::Write;

/// One strategy of the C API.
struct Strategy {
    /// The C name: `foaic_<fn>_*`, `Foaic<Ty>*`.
    func: &'static str,
    /// The C type prefix after `Foaic`.
    ty: &'static str,
    /// What it is, for the docs.
    what: &'static str,
    /// The Rust expression building the plain controller from `cfg`.
    build: &'static str,
    /// The wrapper of the guarded form's inner strategy (FOAIC steps through its export).
    via: Option<&'static str>,
    /// Has FOAIC's precomputed coefficients and retuning.
    foaic: bool,
}

const STRATEGIES: [Strategy; 5] = [
    Strategy {
        func: "cic",
        ty: "Cic",
        what: "CIC (traditional impedance control, Section 3.1)",
        build: "Cic::new(&cfg.into())?",
        via: None,
        foaic: false,
    },
    Strategy {
        func: "aic",
        ty: "Aic",
        what: "AIC (adaptive impedance control with plain impedance)",
        build: "Aic::new(&cfg.try_into()?)?",
        via: None,
        foaic: false,
    },
    Strategy {
        func: "vic",
        ty: "Vic",
        what: "VIC (adaptive variable-damping impedance control)",
        build: "Vic::new(&cfg.try_into()?)?",
        via: None,
        foaic: false,
    },
    Strategy {
        func: "foaic",
        ty: "Foaic",
        what: "FOAIC with N = 5 (the paper's controller)",
        build: "Foaic::<FOAIC_SECTIONS>::new(&cfg.try_into()?)?",
        via: Some("FoaicViaExport"),
        foaic: true,
    },
    Strategy {
        func: "foaic_meas",
        ty: "FoaicMeas",
        what: "FOAIC with N = 5 and the derivative on the measured force (not in the paper)",
        build: "FoaicOnMeasurement::<FOAIC_SECTIONS>::new(&cfg.try_into()?)?",
        via: Some("FoaicMeasViaExport"),
        foaic: true,
    },
];

/// The Rust type behind a strategy's plain controller, for `from_coefficients`.
fn core_type(s: &Strategy) -> &'static str {
    if s.func == "foaic" {
        "Foaic::<FOAIC_SECTIONS>"
    } else {
        "FoaicOnMeasurement::<FOAIC_SECTIONS>"
    }
}

/// `text` as `///` lines of at most 100 columns; paragraphs separated by blank doc lines.
fn doc(out: &mut String, paragraphs: &[&str]) {
    for (i, p) in paragraphs.iter().enumerate() {
        if i > 0 {
            out.push_str("///\n");
        }
        let mut line = String::from("///");
        for word in p.split_whitespace() {
            if line.len() + 1 + word.len() > 100 && line.len() > 3 {
                out.push_str(&line);
                out.push('\n');
                line = String::from("///");
            }
            line.push(' ');
            line.push_str(word);
        }
        out.push_str(&line);
        out.push('\n');
    }
}

/// One exported function: its docs (summary, then the safety contract), its signature
/// (`name(params) -> FoaicError`) and its body.
fn function(out: &mut String, summary: &str, safety: &str, name: &str, params: &str, body: &str) {
    out.push('\n');
    doc(out, &[summary, "# Safety", safety]);
    let _ = write!(
        out,
        "#[unsafe(no_mangle)]\npub unsafe extern \"C\" fn {name}({params}) -> FoaicError {{\n    \
         // SAFETY: the contract above.\n    unsafe {{ {body} }}\n}}\n"
    );
}

/// The functions of one object type: `f` its C prefix, `t` its C type, `guarded` behind the
/// guard, `cartesian` three axes.
fn object(out: &mut String, s: &Strategy, guarded: bool, cartesian: bool) {
    let g = if guarded { "_guarded" } else { "" };
    let gt = if guarded { "Guarded" } else { "" };
    let (f, t) = if cartesian {
        (
            format!("foaic_{}{g}_cartesian3", s.func),
            format!("Foaic{}{gt}Cartesian3", s.ty),
        )
    } else {
        (format!("foaic_{}{g}", s.func), format!("Foaic{}{gt}", s.ty))
    };
    let axis = format!("Foaic{}{gt}", s.ty);
    let what = format!(
        "{}{}{}",
        s.what,
        if guarded {
            " behind the input guard"
        } else {
            ""
        },
        if cartesian {
            ", as three decoupled Cartesian axes (eq. 2 diagonal)"
        } else {
            ""
        }
    );
    let rest = if guarded {
        "estimates at their initial values, at rest, the supervisor out of its protective modes \
         and its tare forgotten"
    } else {
        "estimates at their initial values, at rest"
    };

    // Construction.
    if cartesian {
        function(
            out,
            &format!(
                "Builds {what} into `out` from three constructed `{axis}` controllers (copied), \
                 in axis order x, y, z; each axis keeps its own coefficients."
            ),
            &format!(
                "`out` writable `{t}` storage; each `axis_*` NULL or a readable constructed \
                 `{axis}`. On error `out` is marked unconstructed and the error names the axis."
            ),
            &format!("{f}_new"),
            &format!(
                "out: *mut {t}, axis_x: *const {axis}, axis_y: *const {axis}, \
                 axis_z: *const {axis},"
            ),
            "ops::cartesian_new(out, axis_x, axis_y, axis_z)",
        );
    } else if guarded {
        let inner = match s.via {
            Some(via) => format!("{via}::from({})", s.build),
            None => s.build.to_string(),
        };
        function(
            out,
            &format!(
                "Builds {what} into `out` from `config` and the guard's configuration `guard`, \
                 checking every field as `Guarded::new` does (errors name it, e.g. \
                 `\"retraction.speed\"`)."
            ),
            &format!(
                "`out` writable `{t}` storage; `config` NULL or a readable `Foaic{}Config`; \
                 `guard` NULL or a readable `FoaicGuardConfig`. On error `out` is marked \
                 unconstructed.",
                config_type(s)
            ),
            &format!("{f}_new"),
            &format!(
                "out: *mut {t}, config: *const Foaic{}Config, guard: *const FoaicGuardConfig,",
                config_type(s)
            ),
            &format!(
                "storage::construct(out, \"out\", || {{ let cfg = storage::read(config, \
                 \"config\")?; let guard = storage::read(guard, \"guard\")?; \
                 Ok(Guarded::new({inner}, &guard.try_into()?)?) }})"
            ),
        );
    } else {
        function(
            out,
            &format!(
                "Builds {what} into `out` from `config`, checking every field as the Rust \
                 constructor does."
            ),
            &format!(
                "`out` writable `{t}` storage (NULL: `NULL_POINTER(\"out\")`); `config` NULL or \
                 a readable `Foaic{}Config`. On error `out` is marked unconstructed and the \
                 error names the field.",
                config_type(s)
            ),
            &format!("{f}_new"),
            &format!(
                "out: *mut {t}, config: *const Foaic{}Config,",
                config_type(s)
            ),
            &format!(
                "storage::construct(out, \"out\", || {{ let cfg = storage::read(config, \
                 \"config\")?; Ok({}) }})",
                s.build
            ),
        );
    }

    // Reset.
    function(
        out,
        &format!(
            "Resets (or first initialises) `state` to t = 0: {rest}. Needed once before the \
             first step, or `{f}_initial_state` instead."
        ),
        &format!("`state` writable `{t}State` storage (NULL: `NULL_POINTER(\"state\")`)."),
        &format!("{f}_reset"),
        &format!("state: *mut {t}State,"),
        "ops::reset(state)",
    );

    // Start at a desired force.
    let started = if guarded {
        "the guard's first-step work done here (its initial command, the position follower at \
         rest there, the force ramp at `f_r`; `Strategy::initial_state`), so that no step \
         carries it"
    } else {
        "for this strategy the same state as the reset (`Strategy::initial_state`)"
    };
    if cartesian {
        function(
            out,
            &format!(
                "Starts `state` at t = 0 with axis i at the desired force `f_r[i]` (N, finite: \
                 `NON_FINITE(\"f_r\")` otherwise): {started}, per axis. The commands are those of \
                 `{f}_reset` when the first samples' `f_r` are these. Call it once when the \
                 axes start, instead of `{f}_reset`."
            ),
            &format!(
                "`controller` a readable constructed `{t}`; `f_r` three readable floats; \
                 `state` writable `{t}State` storage. On error nothing is written."
            ),
            &format!("{f}_initial_state"),
            &format!("controller: *const {t}, f_r: *const f32, state: *mut {t}State,"),
            "ops::cartesian_initial_state(controller, f_r, state)",
        );
    } else {
        function(
            out,
            &format!(
                "Starts `state` at t = 0 for the desired force `f_r` (N, finite: \
                 `NON_FINITE(\"f_r\")` otherwise): {started}. The commands are those of \
                 `{f}_reset` when the first sample's `f_r` is this one. Call it once when the \
                 axis starts, instead of `{f}_reset`."
            ),
            &format!(
                "`controller` a readable constructed `{t}`; `state` writable `{t}State` \
                 storage. On error nothing is written."
            ),
            &format!("{f}_initial_state"),
            &format!("controller: *const {t}, f_r: f32, state: *mut {t}State,"),
            "ops::initial_state(controller, f_r, state)",
        );
    }

    // Step and initial command.
    if cartesian {
        function(
            out,
            "One control sample on each axis: `samples[i]` (f_e, x, f_r along axis i) → \
             `commands[i]`. Cannot fail once the pointers are valid; constant time.",
            &format!(
                "`controller` a readable constructed `{t}`; `state` a writable constructed \
                 `{t}State`; `samples` three readable `FoaicSample`s; `commands` three writable \
                 `FoaicCommand`s; none overlapping. On error nothing is written and the state \
                 is unchanged."
            ),
            &format!("{f}_step"),
            &format!(
                "controller: *const {t}, state: *mut {t}State, samples: *const FoaicSample, \
                 commands: *mut FoaicCommand,"
            ),
            "ops::cartesian_step(controller, state, samples, commands)",
        );
        function(
            out,
            "The at-rest commands (x_d = x_r(0) on each axis) for the desired forces `f_r[i]` \
             (N, finite: `NON_FINITE(\"f_r\")` otherwise), before the first sample.",
            &format!(
                "`controller` a readable constructed `{t}`; `f_r` three readable floats; \
                 `commands` three writable `FoaicCommand`s."
            ),
            &format!("{f}_initial_command"),
            &format!("controller: *const {t}, f_r: *const f32, commands: *mut FoaicCommand,"),
            "ops::cartesian_initial_command(controller, f_r, commands)",
        );
    } else {
        let accepted = if guarded {
            "every `FoaicSample` value is accepted; the guard rejects bad ones and says why in \
             `command->status`"
        } else {
            "every `FoaicSample` value is accepted"
        };
        function(
            out,
            &format!(
                "One control sample: `sample` in, `*command` out. Cannot fail once the pointers \
                 are valid ({accepted}); constant time, no allocation."
            ),
            &format!(
                "`controller` a readable constructed `{t}`; `state` a writable constructed \
                 `{t}State`; `command` a writable `FoaicCommand`; none overlapping. On error \
                 nothing is written and the state is unchanged."
            ),
            &format!("{f}_step"),
            &format!(
                "controller: *const {t}, state: *mut {t}State, sample: FoaicSample, \
                 command: *mut FoaicCommand,"
            ),
            &if s.via.is_some() && !guarded {
                // FOAIC's step: the tests, then the library's one instance of the core's step.
                format!(
                    "ops::step_shared(controller, state, sample, command, \
                     via_export::foaic_{}_step_checked)",
                    s.func
                )
            } else {
                "ops::step(controller, state, sample, command)".to_string()
            },
        );
        function(
            out,
            "The at-rest command (x_d = x_r(0)) for the desired force `f_r` (N, finite: \
             `NON_FINITE(\"f_r\")` otherwise) before the first sample: where to start the arm.",
            &format!(
                "`controller` a readable constructed `{t}`; `command` a writable `FoaicCommand`."
            ),
            &format!("{f}_initial_command"),
            &format!("controller: *const {t}, f_r: f32, command: *mut FoaicCommand,"),
            "ops::initial_command(controller, f_r, command)",
        );
    }

    // FOAIC's precomputed coefficients and retuning (single axis).
    if s.foaic && !cartesian {
        coefficients_and_retune(out, s, guarded, &f, &t);
    }

    // The supervision: missed samples and the supervisor query.
    if guarded {
        if cartesian {
            function(
                out,
                &format!(
                    "No new sample arrived on any axis in this period: the missed-sample rule \
                     of `foaic_{}_guarded_missed` on each axis, `commands[i]` out. Cannot fail \
                     once the pointers are valid; constant time.",
                    s.func
                ),
                &format!(
                    "`controller` a readable constructed `{t}`; `state` a writable constructed \
                     `{t}State`; `commands` three writable `FoaicCommand`s; none overlapping. \
                     On error nothing is written and the state is unchanged."
                ),
                &format!("{f}_missed"),
                &format!(
                    "controller: *const {t}, state: *mut {t}State, commands: *mut FoaicCommand,"
                ),
                "ops::cartesian_missed(controller, state, commands)",
            );
            function(
                out,
                &format!(
                    "The supervisor of each axis of `state` into `out[0..3]` (x, y, z; see \
                     `foaic_{}_guarded_supervisor`). Cannot fail once the pointers are valid; \
                     reads only.",
                    s.func
                ),
                &format!(
                    "`state` a readable constructed `{t}State`; `out` three writable \
                     `FoaicSupervisor`s. On error nothing is written."
                ),
                &format!("{f}_supervisor"),
                &format!("state: *const {t}State, out: *mut FoaicSupervisor,"),
                "ops::cartesian_supervisor(state, out)",
            );
        } else {
            function(
                out,
                &format!(
                    "No new sample arrived in this period: call this instead of `{f}_step`. The \
                     supervisor's missed-sample rule (`guard.missed`): the first `hold_after − 1` \
                     misses in a row coast (the controller is stepped again on the last accepted \
                     sample), then the last command holds, and at `retract_after` misses the \
                     supervisor faults and retracts; during a protective retraction a miss \
                     continues it. `command->status.rejection` is `FOAIC_REJECTION_MISSED` while \
                     not protective. Cannot fail once the pointers are valid; constant time."
                ),
                &format!(
                    "`controller` a readable constructed `{t}`; `state` a writable constructed \
                     `{t}State`; `command` a writable `FoaicCommand`; none overlapping. On error \
                     nothing is written and the state is unchanged."
                ),
                &format!("{f}_missed"),
                &format!(
                    "controller: *const {t}, state: *mut {t}State, command: *mut FoaicCommand,"
                ),
                "ops::missed(controller, state, command)",
            );
            function(
                out,
                "The supervisor of `state` into `*out`: its mode, why it faulted \
                 (`FOAIC_FAULT_NONE` until it has), whether it is in a protective mode, and the \
                 sensor bias the tare found (N, 0 before the tare or without one): what a \
                 firmware's safety layer needs between samples. Cannot fail once the pointers \
                 are valid; reads only.",
                &format!(
                    "`state` a readable constructed `{t}State`; `out` a writable \
                     `FoaicSupervisor`. On error nothing is written."
                ),
                &format!("{f}_supervisor"),
                &format!("state: *const {t}State, out: *mut FoaicSupervisor,"),
                "ops::supervisor(state, out)",
            );
        }
    }
}

/// The `Foaic*Config` type suffix of a strategy (both FOAICs share `FoaicFoaicConfig`).
fn config_type(s: &Strategy) -> &'static str {
    match s.func {
        "cic" => "Cic",
        "aic" => "Aic",
        "vic" => "Vic",
        _ => "Foaic",
    }
}

/// `*_from_coefficients`, `*_coefficients` (plain only) and `*_retune` of a FOAIC object.
fn coefficients_and_retune(out: &mut String, s: &Strategy, guarded: bool, f: &str, t: &str) {
    let plain = format!("foaic_{}", s.func);
    let core = core_type(s);
    if guarded {
        let via = s.via.unwrap_or("");
        function(
            out,
            &format!(
                "Builds the guarded controller into `out` from precomputed coefficients and the \
                 guard's configuration (see `{plain}_from_coefficients`)."
            ),
            &format!(
                "`out` writable `{t}` storage; `coefficients` NULL or a readable \
                 `FoaicFoaicCoefficients`; `guard` NULL or a readable `FoaicGuardConfig`. On \
                 error `out` is marked unconstructed."
            ),
            &format!("{f}_from_coefficients"),
            &format!(
                "out: *mut {t}, coefficients: *const FoaicFoaicCoefficients, \
                 guard: *const FoaicGuardConfig,"
            ),
            &format!(
                "storage::construct(out, \"out\", || {{ let c = storage::read(coefficients, \
                 \"coefficients\")?; let guard = storage::read(guard, \"guard\")?; \
                 Ok(Guarded::new({via}::from({core}::from_coefficients(c.as_core()?)?), \
                 &guard.try_into()?)?) }})"
            ),
        );
        function(
            out,
            &format!(
                "Bumpless retuning of the guarded controller's inner FOAIC (see \
                 `{plain}_retune`), as the core's `Guarded::retune`: the force error the inner \
                 FOAIC last saw (`f_r − f_e` of the last accepted sample, `f_r` after the \
                 shaping's ramp, `f_e` after the tare and the low-pass; 0 before the first) \
                 comes from the guard's state, not from the caller. The guard's own state \
                 (mode, shaping follower, ramp, tare) is kept, and `next`'s guard limits apply \
                 from the next step."
            ),
            &format!(
                "`current`, `next` readable constructed `{t}`s; `state` a writable constructed \
                 `{t}State`. On error the state is unchanged."
            ),
            &format!("{f}_retune"),
            &format!("current: *const {t}, next: *const {t}, state: *mut {t}State,"),
            "let (c, n, s) = match (storage::get(current, \"current\"), storage::get(next, \
             \"next\"), storage::get_mut(state, \"state\")) { (Ok(c), Ok(n), Ok(s)) => (c, n, \
             s), (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return e, }; let last_df \
             = c.last_force_error(s); c.inner().value.retune(&n.inner().value, &mut \
             s.inner.value, last_df); FoaicError::OK",
        );
    } else {
        function(
            out,
            &format!(
                "Builds the controller into `out` from precomputed coefficients (the \
                 design-off-target path: no f64 design maths is linked). The struct is read in \
                 place as the core's type: its flag and tag bytes are checked here \
                 (`OUT_OF_RANGE` naming the field), every number as `Foaic::from_coefficients` \
                 checks it. `{f}_from_coefficients` of `{f}_coefficients` of a controller \
                 rebuilds it exactly."
            ),
            &format!(
                "`out` writable `{t}` storage; `coefficients` NULL or a readable \
                 `FoaicFoaicCoefficients`, not written during the call. On error `out` is \
                 marked unconstructed."
            ),
            &format!("{f}_from_coefficients"),
            &format!("out: *mut {t}, coefficients: *const FoaicFoaicCoefficients,"),
            &format!(
                "storage::construct(out, \"out\", || {{ let c = storage::read(coefficients, \
                 \"coefficients\")?; Ok({core}::from_coefficients(c.as_core()?)?) }})"
            ),
        );
        function(
            out,
            &format!(
                "Writes the precomputed coefficients of `controller` to `*out` (run on the \
                 host, embed the result in the firmware, build there with \
                 `{f}_from_coefficients`)."
            ),
            &format!(
                "`controller` a readable constructed `{t}`; `out` a writable \
                 `FoaicFoaicCoefficients`."
            ),
            &format!("{f}_coefficients"),
            &format!("controller: *const {t}, out: *mut FoaicFoaicCoefficients,"),
            "match storage::get(controller, \"controller\") { Ok(c) => storage::write(out, \
             \"out\", (&c.coefficients()).into()), Err(e) => e, }",
        );
        function(
            out,
            "Bumpless retuning: switches `state` from `current`'s coefficients to `next`'s so \
             that the next command does not jump; step with `next` from then on. `last_df` is \
             the last force error f_r − f_e, N (finite: `NON_FINITE(\"last_df\")` otherwise). \
             Impedance and estimator states carry over; the FOPID state is adjusted \
             (`Foaic::retune`).",
            &format!(
                "`current`, `next` readable constructed `{t}`s; `state` a writable constructed \
                 `{t}State`. On error the state is unchanged."
            ),
            &format!("{f}_retune"),
            &format!("current: *const {t}, next: *const {t}, state: *mut {t}State, last_df: f32,"),
            "let (c, n, s) = match (storage::get(current, \"current\"), storage::get(next, \
             \"next\"), storage::get_mut(state, \"state\")) { (Ok(c), Ok(n), Ok(s)) => (c, n, \
             s), (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => return e, }; if \
             !last_df.is_finite() { return FoaicError::new(FoaicCode::NonFinite, \"last_df\"); \
             } c.retune(n, s, last_df); FoaicError::OK",
        );
    }
}

const HEADER: &str = "\
//! The exported controller functions: for every object type of `objects.rs`, its constructor,
//! `reset`, `initial_state` (the start at a desired force), `step` and initial command; behind the guard also the missed-sample call and the
//! supervisor query; for the two FOAIC variants also construction from precomputed
//! coefficients, their extraction and bumpless retuning.
//!
//! GENERATED by `examples/generate_controllers.rs` (one template per kind of function; cbindgen
//! cannot see macro output): do not edit, regenerate with
//! `cargo run -q -p foaic-ffi --example generate_controllers | rustfmt --edition 2021 >
//! core/ffi/src/controllers.rs` (`tests/run` fails when this file is stale).
//!
//! Common contract (stated once in the header, repeated short per function): every pointer
//! parameter is NULL (an error code naming it, nothing written) or points to memory of its
//! type that is valid for the call and not written by anyone else during it; object pointers
//! must additionally hold an object built by that type's constructor (else
//! `FOAIC_CODE_NOT_CONSTRUCTED`). No function allocates, blocks, or keeps a pointer after
//! returning; none panics. Objects are not synchronised: one caller at a time per object.
#![allow(unsafe_code)]

use crate::coefficients::{FoaicFoaicCoefficients, FOAIC_SECTIONS};
use crate::config::{FoaicAicConfig, FoaicCicConfig, FoaicFoaicConfig, FoaicVicConfig};
use crate::error::{FoaicCode, FoaicError};
use crate::guard::FoaicGuardConfig;
use crate::objects::*;
use crate::ops;
use crate::sample::{FoaicCommand, FoaicSample};
use crate::status::FoaicSupervisor;
use crate::storage;
use crate::via_export::{self, FoaicMeasViaExport, FoaicViaExport};
use foaic::guard::Guarded;
use foaic::strategy::{Aic, Cic, Foaic, FoaicOnMeasurement, Vic};
";

fn main() {
    let mut out = String::from(HEADER);
    for s in &STRATEGIES {
        object(&mut out, s, false, false);
        object(&mut out, s, true, false);
        object(&mut out, s, false, true);
        object(&mut out, s, true, true);
    }
    print!("{out}");
}
