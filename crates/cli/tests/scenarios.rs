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

/// The gallery's `fine` variants (`--refine 2`) lay four times the particles of the
/// ordnance scenarios (less what the shapes' edges round off), and a run made with
/// `--refine` keeps the table in its copy of the scenario.
#[test]
fn the_fine_variants_refine_the_gallery_and_say_so_in_the_run_directory() {
    let gallery = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/gallery");
    for name in ["shaped_charge", "efp", "long_rod", "perforation"] {
        let coarse = Scenario::load(&gallery.join(format!("{name}.toml"))).unwrap_or_else(|e| panic!("{e}"));
        let fine = coarse.refined(2).unwrap_or_else(|e| panic!("{e}"));
        let (n1, n2) = (coarse.particles().expect("lays").len(), fine.particles().expect("lays").len());
        let ratio = n2 as f64 / n1 as f64;
        assert!((3.8..=4.2).contains(&ratio), "{name}: {n1} -> {n2} particles");
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("square.toml");
    std::fs::write(
        &file,
        "[run]\ngeometry = \"planar\"\nend_time = 1e-4\n[[material]]\nname = \"air\"\neos = { type = \"ideal_gas\", gamma = 1.4 }\n[[body]]\nmaterial = \"air\"\nshape = { type = \"rectangle\", min = [0.0, 0.0], max = [1.0, 1.0] }\nlattice = { type = \"square\", spacing = 0.1 }\nstate = { density = 1.0, pressure = 1e5 }\n[output]\ntimes = [1e-4]\npictures = []\n",
    )
    .expect("write");
    let hefp = |args: &[&str]| Command::new(env!("CARGO_BIN_EXE_hefp")).args(args).output().expect("runs");
    let check = hefp(&["check", file.to_str().unwrap(), "--refine", "2"]);
    assert!(String::from_utf8_lossy(&check.stdout).contains("valid; 400 particles"), "{check:?}");
    let out = dir.path().join("runs");
    let run = hefp(&["run", "--quiet", "--refine", "2", "--out", out.to_str().unwrap(), file.to_str().unwrap()]);
    assert!(run.status.success(), "{run:?}");
    let copy = std::fs::read_to_string(out.join("square/scenario.toml")).expect("the run's scenario.toml");
    assert!(copy.ends_with("[resolution]\nrefine = 2    # added by --refine 2\n"), "{copy}");
    let manifest = std::fs::read_to_string(out.join("square/manifest.json")).expect("manifest");
    assert!(manifest.contains("\"particles\": 400"), "{manifest}");
    let twice = hefp(&["check", out.join("square/scenario.toml").to_str().unwrap(), "--refine", "2"]);
    assert_eq!(twice.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&twice.stderr).contains("resolution.refine: the file sets refine = 2 already"));
}
