//! Free surfaces (core-engine issue §6, §7): a body's cells end at its shape, and a gas
//! cloud expanding into vacuum, with particles inserted as it thins, conserves mass,
//! momentum and energy to round-off.

use hefp_core::diagnostics::Totals;
use hefp_scenario::Scenario;
use std::path::PathBuf;

#[test]
fn gas_cloud_into_vacuum_conserves_and_starts_with_the_shapes_mass() {
    let f = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/examples/gas_cloud_into_vacuum.toml");
    let s = Scenario::load(&f).unwrap_or_else(|e| panic!("{e}"));
    let mut sim = s.build().unwrap_or_else(|e| panic!("{e}"));
    let t0 = Totals::of(&sim.particles);
    // ρ π R²; the hexagonal lattice only approximates the circle (measured +0.86 %).
    let exact = std::f64::consts::PI * 0.25;
    assert!((t0.mass / exact - 1.0).abs() < 0.015, "mass {} for {exact}", t0.mass);
    let end = s.run.end_time;
    while sim.time < end {
        sim.step(end).unwrap_or_else(|e| panic!("{e}"));
    }
    let t1 = Totals::of(&sim.particles);
    assert!(sim.cloud_counts.inserted > 100, "inserted {}", sim.cloud_counts.inserted);
    // Round-off of sums over some 4000 particles in a changing order.
    assert!((t1.mass - t0.mass).abs() < 1e-12 * t0.mass, "mass {} -> {}", t0.mass, t1.mass);
    assert!((t1.energy() - t0.energy()).abs() < 1e-12 * t0.energy(), "energy {} -> {}", t0.energy(), t1.energy());
    let p = &sim.particles;
    let scale: f64 = (0..p.len()).map(|i| p.mass[i] * p.vx[i].hypot(p.vy[i])).sum();
    assert!(
        t1.momentum_x.abs().max(t1.momentum_y.abs()) < 1e-13 * scale,
        "momentum {} {} of {scale}",
        t1.momentum_x,
        t1.momentum_y
    );
}
