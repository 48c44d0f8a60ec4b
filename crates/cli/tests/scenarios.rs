//! Every scenario in the repository builds and runs a few steps (so none can rot), and
//! the command line reports a bad file with its line and field.

use hefp_core::diagnostics::Totals;
use hefp_scenario::Scenario;
use std::path::PathBuf;
use std::process::Command;

fn scenario_files() -> Vec<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut out = Vec::new();
    for dir in std::fs::read_dir(&root).expect("scenarios/") {
        let dir = dir.expect("entry").path();
        if dir.is_dir() {
            for f in std::fs::read_dir(&dir).expect("folder") {
                let f = f.expect("entry").path();
                if f.extension().is_some_and(|e| e == "toml") {
                    out.push(f);
                }
            }
        }
    }
    out.sort();
    out
}

#[test]
fn every_repository_scenario_runs_ten_steps_conserving_mass() {
    let files = scenario_files();
    assert!(!files.is_empty());
    for f in files {
        let s = Scenario::load(&f).unwrap_or_else(|e| panic!("{e}"));
        let mut sim = s.build().unwrap_or_else(|e| panic!("{e}"));
        let m0 = Totals::of(&sim.particles).mass;
        for _ in 0..10 {
            sim.step(s.run.end_time).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        }
        let m1 = Totals::of(&sim.particles).mass;
        assert!((m1 - m0).abs() <= 1e-12 * m0, "{}: mass {m0} -> {m1}", f.display());
    }
}

#[test]
fn check_names_the_line_and_field_of_a_bad_value() {
    let dir = tempfile::tempdir().expect("tempdir");
    let bad = dir.path().join("bad.toml");
    let text =
        std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/gallery/blast.toml"))
            .expect("blast.toml")
            .replace("density = 1.225", "density = -1.225");
    std::fs::write(&bad, text).expect("write");
    let out = Command::new(env!("CARGO_BIN_EXE_hefp")).arg("check").arg(&bad).output().expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.toml:") && err.contains("body[0].state.density") && err.contains("positive density"),
        "{err}"
    );
}
