//! Prints `size_of` (and `align_of`) of every coefficient and state type of the core as the
//! Markdown table of BENCHMARKS.md ("Memory"). Not a timing bench: it runs in milliseconds.
//! Run: `cargo bench -p foaic --bench sizes`.
//!
//! These are the host (x86_64) sizes; every field is f32/u16/bool/enum, so the layouts are the
//! same on thumbv7em/thumbv6m (4-byte alignment) except for padding of `Option`s, which the
//! firmware section measures on the target.

use foaic::estimator::{EnvironmentEstimator, EstimatorConfig, EstimatorState};
use foaic::guard::{GuardConfig, Guarded, GuardedState};
use foaic::impedance::{ImpedanceConfig, ImpedanceModel, ImpedanceState};
use foaic::strategy::{
    Aic, AicConfig, AicState, Cic, CicConfig, CicState, Foaic, FoaicConfig, FoaicState, Vic,
    VicConfig, VicState,
};
use foaic::{
    Command, Fopid, FopidConfig, FopidOutput, FopidState, FractionalIntegral,
    FractionalIntegralConfig, FractionalIntegralState, GrunwaldLetnikov, GrunwaldState, Oustaloup,
    OustaloupConfig, OustaloupState, Sample,
};
use std::mem::{align_of, size_of};

macro_rules! rows {
    ($($what:literal: $coef:ty, $state:ty;)+) => {{
        println!("| block | coefficients (type) | bytes | state (type) | bytes |");
        println!("|---|---|---:|---|---:|");
        $(println!(
            "| {} | `{}` | {} (align {}) | `{}` | {} (align {}) |",
            $what,
            stringify!($coef),
            size_of::<$coef>(),
            align_of::<$coef>(),
            stringify!($state),
            size_of::<$state>(),
            align_of::<$state>(),
        );)+
    }};
}

macro_rules! plain {
    ($($t:ty),+) => {{
        println!("| type | bytes |");
        println!("|---|---:|");
        $(println!("| `{}` | {} |", stringify!($t), size_of::<$t>());)+
    }};
}

fn main() {
    rows! {
        "Oustaloup cascade, S = 5": Oustaloup<5>, OustaloupState<5>;
        "Oustaloup cascade, S = 12": Oustaloup<12>, OustaloupState<12>;
        "split/literal D^-λ, S = 5": FractionalIntegral<5>, FractionalIntegralState<5>;
        "Grünwald–Letnikov, L = 100": GrunwaldLetnikov<100>, GrunwaldState<100>;
        "Grünwald–Letnikov, L = 500": GrunwaldLetnikov<500>, GrunwaldState<500>;
        "Grünwald–Letnikov, L = 2000": GrunwaldLetnikov<2000>, GrunwaldState<2000>;
        "FOPID, S = 5": Fopid<5>, FopidState<5>;
        "FOPID, S = 12": Fopid<12>, FopidState<12>;
        "environment estimator": EnvironmentEstimator, EstimatorState;
        "impedance model": ImpedanceModel, ImpedanceState;
        "CIC": Cic, CicState;
        "AIC": Aic, AicState;
        "VIC": Vic, VicState;
        "FOAIC, S = 1": Foaic<1>, FoaicState<1>;
        "FOAIC, S = 5": Foaic<5>, FoaicState<5>;
        "FOAIC, S = 12": Foaic<12>, FoaicState<12>;
        "guarded FOAIC, S = 5": Guarded<Foaic<5>>, GuardedState<FoaicState<5>>;
    }
    println!();
    plain!(
        OustaloupConfig,
        FractionalIntegralConfig,
        FopidConfig,
        FopidOutput,
        EstimatorConfig,
        ImpedanceConfig,
        CicConfig,
        AicConfig,
        VicConfig,
        FoaicConfig,
        GuardConfig,
        Sample,
        Command
    );
}
