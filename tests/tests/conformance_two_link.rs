//! The f32 core (the simulator's configurations of its built-in scenarios, T = 0.2 ms) on the
//! simulator's two-link arm against the same arm driven by the sampled f64 reference
//! controller (fixtures/two-link/), per scenario × strategy: max and rms deviation of the true
//! f_e and of the command x_d printed, failing beyond `fixtures/tolerances.toml`.

use anyhow::{anyhow, Result};
use foaic_sim::experiment;
use foaic_sim::experiment::BuiltinScenario;
use foaic_sim::experiment::StrategyKind;
use foaic_sim::f64ref::adapter::from_scenario;
use foaic_sim::f64ref::fixture::{self, plant_path};
use foaic_sim::plant::PlantKind;
use foaic_tests::{
    compare, loose_regressions, run_name, tolerances, violations, Sampled, DECIMATION,
};

#[test]
fn f32_core_matches_the_f64_reference_controller_on_the_two_link_arm() -> Result<()> {
    let tol = tolerances()?;
    let f_tol = tol.signal("f_e")?;
    let mut failures = Vec::new();
    let mut results = Vec::new();
    let mut out = format!(
        "\ntwo-link: f32 core vs f64 reference controller (% of max f_r; x in um)\n\
         {:<18} {:<6} {:>9} {:>9} {:>9} {:>10} {:>10}\n",
        "scenario", "strat", "f rms %", "f max %", "t max s", "x rms um", "x max um"
    );
    for builtin in BuiltinScenario::paper() {
        let name = builtin.name();
        let scenario = builtin.load().map_err(|e| anyhow!("{e}"))?;
        for kind in StrategyKind::ALL {
            let trace = experiment::run_strategy(kind, &scenario, PlantKind::TwoLink)?;
            let rows: Vec<_> = trace.rows.iter().step_by(DECIMATION).collect();
            let run = Sampled {
                t: rows.iter().map(|r| r.t).collect(),
                f_e: rows.iter().map(|r| r.f_e).collect(),
                x: rows.iter().map(|r| r.x_d).collect(),
            };
            let reference = fixture::read(&plant_path(
                &fixture::fixtures_dir(),
                "two-link",
                name,
                kind.name(),
            ))?;
            let problem = from_scenario(&scenario, kind)?;
            let c = compare(&run, &reference, &problem, f_tol.settle, f_tol.switch_skip)?;
            out.push_str(&format!(
                "{:<18} {:<6} {:>9.4} {:>9.4} {:>9.3} {:>10.3} {:>10.3}\n",
                name,
                kind.name(),
                c.f_rms_pct(),
                c.f_max_pct(),
                c.f_e.t_max,
                1e6 * c.x_d.rms,
                1e6 * c.x_d.max
            ));
            let run = run_name("two-link", name, kind);
            failures.extend(violations(&tol, &run, &c)?);
            results.push((run, c));
        }
    }
    print!("{out}");
    failures.extend(loose_regressions(&tol, &results));
    assert!(
        failures.is_empty(),
        "beyond tolerance:\n{}",
        failures.join("\n")
    );
    Ok(())
}
