//! The fault table of ROBUSTNESS.md as tests: FOAIC (guarded, plane gains, 12 N) on both plants
//! under each built-in fault scenario, with the required outcome checked on the true contact
//! force. The figures are measured by `foaic_sim::robustness::measure::faults`, which also
//! writes them into that table (`cargo run --release -p foaic-sim -- robustness`).

#![allow(clippy::unwrap_used, clippy::indexing_slicing)] // a failing test is meant to panic

use foaic_sim::robustness::measure::{self, Faults, CONTACT_LOSS_PEAK_BOUND, PLANTS};

fn faults() -> Vec<(foaic_sim::plant::PlantKind, Faults)> {
    PLANTS
        .iter()
        .map(|&p| (p, measure::faults(p).unwrap()))
        .collect()
}

#[test]
fn every_fault_scenario_meets_its_requirement() {
    for (p, f) in faults() {
        assert!(f.finite, "{p:?}: NaN in a run");
        // 10 ms at T = 0.2 ms is 50 samples, each shown as NaN in f_meas and rejected.
        assert_eq!(f.nan_samples, 50, "{p:?}");
        assert!(f.nan_all_rejected, "{p:?}");
        assert!(f.nan_worst <= 0.05, "{p:?}: {}", f.nan_worst);
        // One 10x reading every 0.5 s from t = 1 s to the end (5 s): nine. Every one of them
        // must be rejected, and nothing else: a guard that let one spike through, or that took
        // a good reading for a fault, fails here.
        let expected = measure::spike_times();
        assert_eq!(f.spikes.len(), expected.len(), "{p:?}: {:?}", f.spikes);
        for (got, want) in f.spikes.iter().zip(&expected) {
            assert!(
                (got - want).abs() < 1e-9,
                "{p:?}: spike at {got} s, not {want} s"
            );
        }
        assert_eq!(
            f.spike_rejected, f.spikes,
            "{p:?}: the rejected samples are the spikes"
        );
        assert!(f.spike_worst <= 0.10, "{p:?}: {}", f.spike_worst);
        // The fault table asked for a peak ≤ 3 f_r = 36 N after t = 3 s. Not achievable by any
        // controller that has re-established 12 N on the moved surface: when the surface steps
        // back 5 mm toward the tool, the force jumps at once by k_e · 5 mm = 25 N, to 37 N,
        // before the controller can act. So the bound checked is that physical one.
        assert!(
            f.contact_loss_peak <= CONTACT_LOSS_PEAK_BOUND,
            "{p:?}: {}",
            f.contact_loss_peak
        );
        assert!(
            f.contact_loss_worst <= 0.05,
            "{p:?}: {}",
            f.contact_loss_worst
        );
        assert!(
            !f.stiffness_protective,
            "{p:?}: must not need the safe state"
        );
        assert!(f.stiffness_worst <= 0.05, "{p:?}: {}", f.stiffness_worst);
        // plane-constant with 0.2 N rms noise, a 0.1 N bias and 2 % dropouts: the guard must
        // not mistake noise for faults (a 50-sigma event against the 10 N jump limit), and
        // since the controller tracks the measured force, the true force settles at f_r − bias.
        assert_eq!(f.noisy_rejected, 0, "{p:?}");
        assert!(!f.noisy_protective, "{p:?}");
        assert!(
            (f.noisy_mean - 11.9).abs() < 0.05,
            "{p:?}: {}",
            f.noisy_mean
        );
        for i in 0..5 {
            assert!(f.meets(i), "{p:?}: row {i}");
        }
    }
}
