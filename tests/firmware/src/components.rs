//! Cost breakdown: the core's building blocks (an Oustaloup cascade, the fractional integral,
//! the FOPID) stepped on their own through a non-inlined [`measured_component`], so the
//! instruction counter attributes a strategy's count to its parts.

use foaic::{
    Fopid, FopidConfig, FractionalIntegral, FractionalIntegralConfig, Oustaloup, OustaloupConfig,
};

/// Sections per operator, as in the strategies measured (`Foaic<5>`).
const S: usize = 5;
/// Sample period, s.
const T: f32 = foaic_loop1d::SAMPLE_PERIOD;
/// Steps per component: enough to reach every branch a smooth error signal takes.
const STEPS: u32 = 2_000;

/// A block with a scalar f32 step, for the measurement.
pub trait Component {
    /// Its state.
    type State: Default;
    /// Its output.
    type Output;
    /// One sample.
    fn step_once(&self, state: &mut Self::State, u: f32) -> Self::Output;
}

impl Component for Oustaloup<S> {
    type State = foaic::OustaloupState<S>;
    type Output = f32;
    fn step_once(&self, state: &mut Self::State, u: f32) -> f32 {
        self.step(state, u)
    }
}

impl Component for FractionalIntegral<S> {
    type State = foaic::FractionalIntegralState<S>;
    type Output = f32;
    fn step_once(&self, state: &mut Self::State, u: f32) -> f32 {
        self.step(state, u)
    }
}

impl Component for Fopid<S> {
    type State = foaic::FopidState<S>;
    type Output = foaic::FopidOutput;
    fn step_once(&self, state: &mut Self::State, u: f32) -> foaic::FopidOutput {
        self.step(state, u)
    }
}

/// One step of a component, kept out of line for the instruction counter.
#[inline(never)]
pub fn measured_component<C: Component>(c: &C, state: &mut C::State, u: f32) -> C::Output {
    c.step_once(state, u)
}

fn exercise<C: Component>(name: &str, c: &C) {
    crate::phase_marker();
    let c = core::hint::black_box(c);
    let mut state = C::State::default();
    // A decaying force error like the loop's: 12 N falling with a 50 ms time constant.
    let mut e = 12.0f32;
    let decay = 1.0 - T / 0.05;
    for _ in 0..STEPS {
        core::hint::black_box(measured_component(c, &mut state, e));
        e *= decay;
    }
    defmt::info!(
        "COMPONENT {=str} type={=str} size_of coefficients={=usize} B state={=usize} B steps={=u32}",
        name,
        core::any::type_name::<C>(),
        core::mem::size_of::<C>(),
        core::mem::size_of::<C::State>(),
        STEPS
    );
}

/// Builds and steps each component; returns false if one could not be built.
pub fn run_all() -> bool {
    let mut ok = true;
    match Oustaloup::<S>::new(&OustaloupConfig::new(0.8, T)) {
        Ok(c) => exercise("oustaloup", &c),
        Err(e) => {
            defmt::error!("FAIL component oustaloup: {}", e);
            ok = false;
        }
    }
    match FractionalIntegral::<S>::new(&FractionalIntegralConfig::new(0.5, T)) {
        Ok(c) => exercise("fractional-integral", &c),
        Err(e) => {
            defmt::error!("FAIL component fractional-integral: {}", e);
            ok = false;
        }
    }
    match Fopid::<S>::new(&FopidConfig::paper(0.85, 0.1, 0.3, 0.5, 0.8, T)) {
        Ok(c) => exercise("fopid", &c),
        Err(e) => {
            defmt::error!("FAIL component fopid: {}", e);
            ok = false;
        }
    }
    ok
}
