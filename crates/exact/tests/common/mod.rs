//! Reading the reference profiles in `tests/data/`.
//!
//! Each file starts with `#` comment lines (the first describes the problem and its source,
//! the second names the columns) followed by comma-separated rows
//! `position,density,pressure,velocity,specific_internal_energy`.

use std::path::PathBuf;

/// One row of a reference profile.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    pub x: f64,
    pub rho: f64,
    pub p: f64,
    pub u: f64,
    pub e: f64,
}

/// The rows of `tests/data/<name>`, after checking that its column header is the expected one.
pub fn read_reference(name: &str) -> Vec<Row> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|err| panic!("cannot read {}: {err}", path.display()));
    assert!(
        text.lines().any(|l| l.trim() == "# position,density,pressure,velocity,specific_internal_energy"),
        "{name}: unexpected column header"
    );
    let rows: Vec<Row> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .map(|s| s.trim().parse().unwrap_or_else(|_| panic!("{name}: bad number in {l:?}")))
                .collect();
            assert_eq!(v.len(), 5, "{name}: expected 5 columns in {l:?}");
            Row { x: v[0], rho: v[1], p: v[2], u: v[3], e: v[4] }
        })
        .collect();
    assert!(rows.len() > 100, "{name}: only {} rows", rows.len());
    rows
}
