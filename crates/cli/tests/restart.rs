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
