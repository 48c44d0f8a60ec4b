//! A run restarted from its checkpoint ends with the same bits as one never stopped.

use hefp::run::{self, RunPlan, Start, Verbosity};
use hefp_scenario::Scenario;

#[test]
fn restart_from_a_checkpoint_gives_the_same_bits() {
    let text = hefp::verification::sod_text(50).replace("end_time = 0.2", "end_time = 0.1")
        + "[output]\ntimes = [0.05, 0.1]\nfields = [\"rho\", \"p\"]\ncheckpoint_every = 0.04\n";
    let scenario = Scenario::parse(&text, "sod.toml").expect("valid");
    let plan = RunPlan::from_scenario(&scenario);
    let parent = tempfile::tempdir().expect("tempdir");

    let whole = run::new_run_dir(parent.path(), "whole").expect("dir");
    let a = run::run(Start::Fresh(scenario.build().expect("builds")), &plan, &whole, Verbosity::Quiet).expect("runs");
    // The newest checkpoint of the finished run is the one at t ≥ 0.08 s: go on from it.
    let state = run::load_checkpoint(&whole).expect("checkpoint");
    assert!(state.sim.time >= 0.08 && state.sim.time < 0.1, "checkpoint at {}", state.sim.time);
    let again = run::new_run_dir(parent.path(), "again").expect("dir");
    let b = run::run(Start::Resume(state), &plan, &again, Verbosity::Quiet).expect("resumes");

    assert_eq!(a.steps, b.steps);
    assert_eq!(a.particles, b.particles, "restarted run differs");
    assert!(again.join("output.pvd").exists() && whole.join("manifest.json").exists());
    // No temporary file is left behind by the atomic writes.
    let leftovers = std::fs::read_dir(&whole)
        .expect("dir")
        .filter(|e| e.as_ref().is_ok_and(|e| e.file_name().to_string_lossy().contains("tmp")))
        .count();
    assert_eq!(leftovers, 0);
}

/// The same for a current-driven pinch, ideal and non-ideal: the flux, the field, the
/// drive and the energy it delivered travel with the checkpoint, and so do the
/// electrons' share of the energy and what the implicit steps need.
#[test]
fn a_driven_pinch_restarts_to_the_same_bits() {
    let ideal = hefp::pinch::column_text(20, 4, 2.0e-7, 5.0 / 3.0, false);
    let non_ideal = ideal
        .replace(
            "[mhd]\n",
            "[mhd]\nresistivity = { type = \"spitzer\" }\nplasma = { ion_mass = 3.35e-26, charge = 0.1 }\ntwo_temperature = true\nconduction = { type = \"braginskii\" }\n",
        )
        .replace("[[body]]", "specific_heat = 680.0\n[[body]]");
    for text in [ideal, non_ideal] {
        let text =
            text + "[output]\ntimes = [1.0e-7, 2.0e-7]\nfields = [\"rho\", \"bphi\"]\ncheckpoint_every = 0.6e-7\n";
        let scenario = Scenario::parse(&text, "pinch.toml").unwrap_or_else(|e| panic!("{e}"));
        let plan = RunPlan::from_scenario(&scenario);
        let parent = tempfile::tempdir().expect("tempdir");
        let whole = run::new_run_dir(parent.path(), "whole").expect("dir");
        let a =
            run::run(Start::Fresh(scenario.build().expect("builds")), &plan, &whole, Verbosity::Quiet).expect("runs");
        let state = run::load_checkpoint(&whole).expect("checkpoint");
        assert!(state.sim.time >= 1.2e-7 && state.sim.time < 2.0e-7, "checkpoint at {}", state.sim.time);
        let again = run::new_run_dir(parent.path(), "again").expect("dir");
        let b = run::run(Start::Resume(state), &plan, &again, Verbosity::Quiet).expect("resumes");
        assert_eq!(a.steps, b.steps);
        assert_eq!(a.particles, b.particles, "restarted run differs");
        let radii = |d: &std::path::Path| std::fs::read_to_string(d.join("pinch_radius.csv")).expect("radii");
        assert_eq!(radii(&whole), radii(&again), "the pinch's radius track differs after the restart");
        // Resistive: the field has diffused into the plasma (ideal: none inside).
        let resistive = text.contains("resistivity");
        assert_eq!(a.particles.flux.iter().any(|&f| f != 0.0), resistive, "resistive {resistive}");
        assert!(
            a.totals.driven > 0.0 && a.totals.driven == b.totals.driven,
            "{} vs {}",
            a.totals.driven,
            b.totals.driven
        );
    }
}
