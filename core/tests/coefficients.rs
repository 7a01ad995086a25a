//! The design-off-target path: every coefficient type rebuilt from its precomputed
//! coefficients (`from_coefficients(&x.coefficients())`) equals the designed one, steps
//! identically, and bad coefficient data is rejected with an error naming the field.

// A test reports failure by panicking: unwrap/expect are the point here.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use foaic::estimator::EnvironmentEstimator;
use foaic::impedance::ImpedanceModel;
use foaic::paper::{self, PaperSurface};
use foaic::strategy::{Foaic, FoaicCoefficients};
use foaic::{
    ConfigError, Fopid, FopidConfig, IntegralRealization, Oustaloup, OustaloupConfig, Sample,
    Strategy,
};

fn paper_foaic(surface: PaperSurface) -> Foaic<5> {
    Foaic::<5>::new(&paper::foaic(surface)).unwrap()
}

#[test]
fn foaic_round_trips_and_steps_bit_identically() {
    for surface in [PaperSurface::Plane, PaperSurface::Sine] {
        let designed = paper_foaic(surface);
        let rebuilt = Foaic::<5>::from_coefficients(&designed.coefficients()).unwrap();
        assert_eq!(rebuilt, designed);
        let (mut a, mut b) = (Default::default(), Default::default());
        for n in 0..5_000 {
            let sample = Sample {
                f_e: 12.0 * libm::sinf(n as f32 * 1e-3).abs(),
                x: 0.3 + 1e-3 * libm::sinf(n as f32 * 3e-3),
                f_r: 12.0,
            };
            assert_eq!(designed.step(&mut a, sample), rebuilt.step(&mut b, sample));
        }
    }
}

#[test]
fn every_block_round_trips() {
    for alpha in [-1.0f32, -0.3, 0.0, 0.5, 1.0] {
        let o = Oustaloup::<5>::new(&OustaloupConfig::new(alpha, 2e-4)).unwrap();
        assert_eq!(Oustaloup::from_coefficients(&o.coefficients()).unwrap(), o);
    }
    // The literal integral (non-zero offset decay) and a derivative roll-off.
    let f = Fopid::<5>::new(&FopidConfig {
        integral: IntegralRealization::Literal,
        derivative_rolloff: Some(500.0),
        ..FopidConfig::paper(0.85, 0.1, 0.3, 0.5, 0.8, 2e-4)
    })
    .unwrap();
    assert_eq!(Fopid::from_coefficients(&f.coefficients()).unwrap(), f);
    let imp = ImpedanceModel::new(&paper::impedance()).unwrap();
    assert_eq!(
        ImpedanceModel::from_coefficients(&imp.coefficients()).unwrap(),
        imp
    );
    let est = EnvironmentEstimator::new(&paper::estimator()).unwrap();
    assert_eq!(
        EnvironmentEstimator::from_coefficients(&est.coefficients()).unwrap(),
        est
    );
}

fn rejected(edit: impl Fn(&mut FoaicCoefficients<5>)) -> Option<ConfigError> {
    let mut c = paper_foaic(PaperSurface::Plane).coefficients();
    edit(&mut c);
    Foaic::<5>::from_coefficients(&c).err()
}

#[test]
fn bad_coefficients_are_rejected_naming_the_field() {
    assert_eq!(rejected(|_| ()), None);
    // An unstable branch (pole at z = 1 or outside the unit circle), a non-finite weight and
    // a non-finite direct term.
    assert_eq!(
        rejected(|c| c.fopid.derivative.branches[2].pole_distance = 0.0),
        Some(ConfigError::OutOfRange("branches"))
    );
    assert_eq!(
        rejected(|c| c.fopid.integral.filter.branches[0].pole_distance = 2.0),
        Some(ConfigError::OutOfRange("branches"))
    );
    assert_eq!(
        rejected(|c| c.fopid.derivative.branches[4].weight = f32::NAN),
        Some(ConfigError::NonFinite("branches"))
    );
    assert_eq!(
        rejected(|c| c.fopid.derivative.direct = f32::INFINITY),
        Some(ConfigError::NonFinite("direct"))
    );
    assert_eq!(
        rejected(|c| c.fopid.derivative.identity = true),
        Some(ConfigError::OutOfRange("identity"))
    );
    assert_eq!(
        rejected(|c| c.fopid.integral.half_period *= 2.0),
        Some(ConfigError::OutOfRange("half_period"))
    );
    assert_eq!(
        rejected(|c| c.fopid.derivative.sample_period *= 2.0),
        Some(ConfigError::OutOfRange("derivative"))
    );
    // The derivative s^μ (μ > 0) must be in the differentiating form: its state has no room
    // for the integrating form's compensation words.
    assert_eq!(
        rejected(|c| c.fopid.derivative.differentiating = false),
        Some(ConfigError::OutOfRange("derivative"))
    );
    assert_eq!(
        rejected(|c| c.fopid.kd = -0.1),
        Some(ConfigError::Negative("kd"))
    );
    assert_eq!(
        rejected(|c| c.fopid.output_limits = (5.0, -5.0)),
        Some(ConfigError::InvertedRange("output_limits"))
    );
    assert_eq!(
        rejected(|c| c.fopid.offset_decay = 2.0),
        Some(ConfigError::OutOfRange("offset_decay"))
    );
    assert_eq!(
        rejected(|c| c.fopid.rolloff = Some(foaic::SectionCoefficients {
            a: 0.1,
            b: 1.8,
            pole_distance: -0.1,
        })),
        Some(ConfigError::OutOfRange("rolloff"))
    );
    // The impedance: Φ with a pole outside the unit circle (Δẋ' = 1.5 Δẋ), a bad bound.
    assert_eq!(
        rejected(|c| c.impedance.phi_minus_i[1][1] = 0.5),
        Some(ConfigError::OutOfRange("phi_minus_i"))
    );
    assert_eq!(
        rejected(|c| c.impedance.gamma[0] = f32::INFINITY),
        Some(ConfigError::NonFinite("gamma"))
    );
    assert_eq!(
        rejected(|c| c.impedance.max_velocity = 0.0),
        Some(ConfigError::NotPositive("max_velocity"))
    );
    // The estimator: its rates and its configuration.
    assert_eq!(
        rejected(|c| c.estimator.t_eta1 = 0.0),
        Some(ConfigError::NotPositive("t_eta1"))
    );
    assert_eq!(
        rejected(|c| c.estimator.k_e_bounds = (0.5, 1e6)),
        Some(ConfigError::OutOfRange("k_e_bounds"))
    );
}

/// Steps two controllers side by side over 5 000 samples of a contact and asserts every
/// command is bit-identical.
fn steps_identically<S: Strategy>(a: &S, b: &S) {
    let (mut sa, mut sb) = (S::State::default(), S::State::default());
    for n in 0..5_000 {
        let sample = Sample {
            f_e: 12.0 * libm::sinf(n as f32 * 1e-3).abs(),
            x: 0.3 + 1e-3 * libm::sinf(n as f32 * 3e-3),
            f_r: 12.0,
        };
        assert_eq!(a.step(&mut sa, sample), b.step(&mut sb, sample));
    }
}

#[test]
fn cic_aic_vic_round_trip_and_step_bit_identically() {
    use foaic::strategy::{Aic, Cic, Vic};
    let cic = Cic::new(&paper::cic()).unwrap();
    let rebuilt = Cic::from_coefficients(&cic.coefficients()).unwrap();
    assert_eq!(rebuilt, cic);
    steps_identically(&cic, &rebuilt);
    let aic = Aic::new(&paper::aic()).unwrap();
    let rebuilt = Aic::from_coefficients(&aic.coefficients()).unwrap();
    assert_eq!(rebuilt, aic);
    steps_identically(&aic, &rebuilt);
    let vic = Vic::new(&paper::vic()).unwrap();
    let rebuilt = Vic::from_coefficients(&vic.coefficients()).unwrap();
    assert_eq!(rebuilt, vic);
    steps_identically(&vic, &rebuilt);
}

#[test]
fn bad_cic_aic_vic_coefficients_name_the_field() {
    use foaic::strategy::{Aic, Cic, Vic};
    let mut c = Cic::new(&paper::cic()).unwrap().coefficients();
    c.k_e_hat = 0.5;
    assert_eq!(
        Cic::from_coefficients(&c),
        Err(ConfigError::OutOfRange("k_e_hat"))
    );
    c.k_e_hat = f32::NAN;
    assert_eq!(
        Cic::from_coefficients(&c),
        Err(ConfigError::NonFinite("k_e_hat"))
    );
    let mut c = Cic::new(&paper::cic()).unwrap().coefficients();
    c.x_e_hat = f32::INFINITY;
    assert_eq!(
        Cic::from_coefficients(&c),
        Err(ConfigError::NonFinite("x_e_hat"))
    );
    let mut a = Aic::new(&paper::aic()).unwrap().coefficients();
    a.estimator.t_eta1 = -1.0;
    assert_eq!(
        Aic::from_coefficients(&a),
        Err(ConfigError::NotPositive("t_eta1"))
    );
    let mut v = Vic::new(&paper::vic()).unwrap().coefficients();
    v.sigma = -0.1;
    assert_eq!(
        Vic::from_coefficients(&v),
        Err(ConfigError::Negative("sigma"))
    );
    let mut v = Vic::new(&paper::vic()).unwrap().coefficients();
    v.max_adaptive_force = 0.0;
    assert_eq!(
        Vic::from_coefficients(&v),
        Err(ConfigError::NotPositive("max_adaptive_force"))
    );
}
