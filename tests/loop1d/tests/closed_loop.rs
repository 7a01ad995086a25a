//! Host run of every firmware check case: each must converge within its tolerance, and the
//! trace must be reproducible (two runs give the same checksum), which is what lets the
//! firmware compare its checksum against the host's.

use foaic::Strategy;
use foaic_loop1d::{for_each_case, run, Case, CaseVisitor, TraceChecksum};

struct Check {
    failures: Vec<String>,
    cases: usize,
}

impl CaseVisitor for Check {
    fn visit<S: Strategy>(&mut self, case: &Case, strategy: &S) {
        self.cases += 1;
        let first = run(strategy, &case.scenario, |s, st, sample| s.step(st, sample));
        let second = run(strategy, &case.scenario, |s, st, sample| s.step(st, sample));
        println!(
            "{} {}: final max |f_e - f_r| = {:e} N (tolerance {} N), peak f_e = {} N, checksum {:#018x}",
            case.strategy,
            case.scenario.name,
            first.final_max_error,
            case.tolerance,
            first.peak_f_e,
            first.checksum.value()
        );
        if !first.converged(case.tolerance) {
            self.failures.push(format!(
                "{} {} did not converge: {first:?}",
                case.strategy, case.scenario.name
            ));
        }
        if first != second {
            self.failures.push(format!(
                "{} {} is not reproducible: {first:?} vs {second:?}",
                case.strategy, case.scenario.name
            ));
        }
    }
}

#[test]
fn every_case_converges_and_is_reproducible() {
    let mut check = Check {
        failures: Vec::new(),
        cases: 0,
    };
    if let Err((strategy, error)) = for_each_case(&mut check) {
        unreachable!("cannot build {strategy}: {error}");
    }
    assert!(check.cases >= 2, "no cases ran");
    assert!(check.failures.is_empty(), "{:#?}", check.failures);
}

#[test]
fn checksum_sees_every_bit() {
    let mut a = TraceChecksum::new();
    let mut b = TraceChecksum::new();
    a.push(0.0);
    b.push(-0.0);
    assert_ne!(a, b, "sign of zero must change the checksum");
    let mut c = TraceChecksum::new();
    let mut d = TraceChecksum::new();
    c.push(1.0);
    d.push(f32::from_bits(1.0f32.to_bits() + 1));
    assert_ne!(c, d, "one ulp must change the checksum");
    let mut e = TraceChecksum::new();
    e.push(1.0);
    e.push(2.0);
    let mut f = TraceChecksum::new();
    f.push(2.0);
    f.push(1.0);
    assert_ne!(e, f, "order must change the checksum");
}
