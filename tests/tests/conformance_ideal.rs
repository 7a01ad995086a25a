//! The f32 core (`foaic::paper` configurations, T = 0.2 ms) in the sampled-data loop on the
//! ideal plant against the continuous f64 reference fixtures, per scenario × strategy: max and
//! rms deviation of f_e and x_d printed as a table, failing beyond `fixtures/tolerances.toml`.

use anyhow::{anyhow, Result};
use foaic::strategy::Foaic;
use foaic_sim::experiment::BuiltinScenario;
use foaic_sim::experiment::StrategyKind;
use foaic_sim::f64ref::adapter::catalog;
use foaic_sim::f64ref::IntegralRealization;
use foaic_tests::{
    compare, foaic_unbounded, ideal_fixture, judged_runs, loose_regressions, run_core, run_ideal,
    run_ideal_at, run_name, tolerances, variant, violations, Sampled,
};

/// Runs every scenario for `kinds` with `runner`, prints the table, returns the violations.
fn table(
    plant: &str,
    kinds: &[StrategyKind],
    runner: impl Fn(StrategyKind, BuiltinScenario) -> Result<Sampled>,
) -> Result<Vec<String>> {
    let tol = tolerances()?;
    let f_tol = tol.signal("f_e")?;
    let mut failures = Vec::new();
    let mut results = Vec::new();
    // One string, printed at once: the tests run in parallel.
    let mut out = format!(
        "\n{plant}: f32 core at T = 0.2 ms vs continuous f64 reference (% of max f_r; x in um)\n\
         {:<18} {:<6} {:>9} {:>9} {:>9} {:>10} {:>10}\n",
        "scenario", "strat", "f rms %", "f max %", "t max s", "x rms um", "x max um"
    );
    for scenario in BuiltinScenario::paper() {
        for kind in kinds {
            let problem = catalog::problem(scenario, *kind, IntegralRealization::Split)?;
            let rows = ideal_fixture(scenario.name(), variant(*kind))?;
            let run = runner(*kind, scenario)?;
            let c = compare(&run, &rows, &problem, f_tol.settle, f_tol.switch_skip)?;
            out.push_str(&format!(
                "{:<18} {:<6} {:>9.4} {:>9.4} {:>9.3} {:>10.3} {:>10.3}\n",
                scenario.name(),
                kind.name(),
                c.f_rms_pct(),
                c.f_max_pct(),
                c.f_e.t_max,
                1e6 * c.x_d.rms,
                1e6 * c.x_d.max
            ));
            let name = run_name(plant, scenario.name(), *kind);
            failures.extend(violations(&tol, &name, &c)?);
            results.push((name, c));
        }
    }
    print!("{out}");
    failures.extend(loose_regressions(&tol, &results));
    Ok(failures)
}

#[test]
fn paper_configurations_match_the_continuous_reference_on_the_ideal_plant() -> Result<()> {
    let failures = table("ideal", &StrategyKind::ALL, run_core)?;
    assert!(
        failures.is_empty(),
        "beyond tolerance:\n{}",
        failures.join("\n")
    );
    Ok(())
}

#[test]
fn foaic_law_without_binding_safety_bounds_matches_the_reference() -> Result<()> {
    // The same FOAIC with the two safety bounds that bind in the paper's scenarios widened
    // (see `foaic_unbounded`): separates the law's conformance from the bounds' effect.
    let failures = table("ideal-unbounded", &[StrategyKind::Foaic], |_, scenario| {
        let strategy = Foaic::<5>::new(&foaic_unbounded(scenario.surface()))
            .map_err(|e| anyhow!("core rejects the configuration: {e}"))?;
        let problem = catalog::problem(scenario, StrategyKind::Foaic, IntegralRealization::Split)?;
        Ok(run_ideal(&strategy, &problem))
    })?;
    assert!(
        failures.is_empty(),
        "beyond tolerance:\n{}",
        failures.join("\n")
    );
    Ok(())
}

#[test]
fn every_exception_and_regression_bound_judges_a_run() -> Result<()> {
    // An entry of tolerances.toml that decides no run of the three tables (ideal,
    // ideal-unbounded, two-link) hides a renamed run or a fixed problem.
    tolerances()?.check_all_used(&judged_runs())
}

#[test]
fn foaic_post_step_transient_is_discretization() -> Result<()> {
    // The max deviation right after Table 1's steps with the binding safety bounds widened
    // (the `ideal-unbounded` runs: the force-step transient that the exception
    // `ideal*/force-step.foaic` allows, and what is left of the position-step one once the
    // velocity bound no longer binds) must be discretization: it must shrink with the sample
    // period. A first-order error
    // shrinks 4x from 5 to 20 kHz; 3x leaves room for the part of the figure that is the
    // fixture's 1 ms grid, and a deviation of the law would not shrink at all.
    let tol = tolerances()?;
    let f_tol = tol.signal("f_e")?;
    for scenario in [
        BuiltinScenario::StiffnessStep,
        BuiltinScenario::PositionStep,
        BuiltinScenario::ForceStep,
    ] {
        let name = scenario.name();
        let problem = catalog::problem(scenario, StrategyKind::Foaic, IntegralRealization::Split)?;
        let rows = ideal_fixture(name, "foaic")?;
        let mut maxima = Vec::new();
        for rate in [5000_u32, 20000] {
            let t = 1.0 / rate as f32;
            let mut c = foaic_unbounded(scenario.surface());
            c.impedance.sample_period = t;
            c.estimator.sample_period = t;
            c.fopid.sample_period = t;
            let strategy = Foaic::<5>::new(&c).map_err(|e| anyhow!("core rejects T = {t}: {e}"))?;
            let run = run_ideal_at(&strategy, &problem, rate);
            let k = compare(&run, &rows, &problem, f_tol.settle, f_tol.switch_skip)?;
            println!(
                "{name} at {rate} Hz: f rms {:.4} %, max {:.4} % at {:.3} s",
                k.f_rms_pct(),
                k.f_max_pct(),
                k.f_e.t_max
            );
            maxima.push(k.f_e.max);
        }
        let [coarse, fine] = maxima[..] else {
            anyhow::bail!("two rates expected");
        };
        assert!(
            fine * 3.0 <= coarse,
            "{name}: max {coarse:.3e} N at 5 kHz, {fine:.3e} N at 20 kHz: not discretization"
        );
    }
    Ok(())
}

#[test]
fn reference_restates_the_core_s_unstated_choices() {
    // The reference restates (not imports) the choices the paper leaves open; they must agree
    // with the core's, or the comparison would measure a different design.
    assert_eq!(
        catalog::VIC_SIGMA as f32,
        foaic::paper::VIC_SIGMA,
        "VIC sigma"
    );
    assert_eq!(catalog::VIC_PERIOD as f32, foaic::paper::SAMPLE_PERIOD);
    assert_eq!(
        foaic::paper::cic().impedance.k,
        0.0,
        "CIC runs with k = 0 in both"
    );
    assert_eq!(
        catalog::FOAIC_DERIVATIVE_ROLLOFF as f32,
        foaic::paper::FOAIC_DERIVATIVE_ROLLOFF,
        "FOAIC derivative roll-off"
    );
}
