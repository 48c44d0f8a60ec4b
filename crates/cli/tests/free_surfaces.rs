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

#[test]
fn cavitated_water_falls_freely_as_a_pressureless_spray() {
    // Two blocks of cold sea water, 0.4 ρ0 over 0.7 ρ0, one piece, closing at 2 cm/s under
    // g = 9.81 m/s²: in Tillotson's cold expansion (A μ of −1.3 and −0.7 GPa) the water
    // has cavitated into a pressureless mixture, so every particle falls freely, each
    // block keeps its density and no energy appears. Before the cavitation floor it
    // pulled itself together under that tension; before a closing pressureless pair's
    // reconstruction was bounded, the two weights ρ g⃗·d differing at the blocks' seam
    // drove its faces through zero volume by step 4 (the spray of the 10 km ocean impact).
    let text = r#"[run]
geometry = "planar"
end_time = 10.0
[gravity]
type = "uniform"
g = 9.81
[[material]]
preset = "sea_water"
[[body]]
name = "thin"
material = "sea_water"
shape = { type = "rectangle", min = [0.0, 1000.0], max = [1000.0, 2000.0] }
lattice = { type = "square", spacing = 100.0 }
state = { density = 410.0, pressure = 0.0, velocity = [0.0, -0.01] }
[[body]]
name = "dense"
material = "sea_water"
part_of = "thin"
shape = { type = "rectangle", min = [0.0, 0.0], max = [1000.0, 1000.0] }
lattice = { type = "square", spacing = 100.0 }
state = { density = 717.5, pressure = 0.0, velocity = [0.0, 0.01] }
"#;
    let s = Scenario::parse(text, "spray.toml").unwrap_or_else(|e| panic!("{e}"));
    let mut sim = s.build().unwrap_or_else(|e| panic!("{e}"));
    let t0 = Totals::of(&sim.particles);
    let rho0: Vec<f64> = sim.particles.rho.clone();
    let ids0: Vec<u64> = sim.particles.id.clone();
    while sim.time < 10.0 {
        sim.step(10.0).unwrap_or_else(|e| panic!("{e}"));
    }
    let p = &sim.particles;
    for i in 0..p.len() {
        // Free fall: v_y = ±0.01 − g t, v_x = 0; to 1 mm/s, and the density to 1 %.
        assert!(((p.vy[i] + 9.81 * 10.0).abs() - 0.01).abs() < 1e-3, "particle {} v_y {}", p.id[i], p.vy[i]);
        assert!(p.vx[i].abs() < 1e-3, "particle {} v_x {}", p.id[i], p.vx[i]);
        let k = ids0.iter().position(|&id| id == p.id[i]).expect("no particle is made or lost");
        assert!((p.rho[i] / rho0[k] - 1.0).abs() < 0.01, "particle {} ρ {} from {}", p.id[i], p.rho[i], rho0[k]);
        assert_eq!(p.p[i], 0.0, "particle {} carries pressure", p.id[i]);
    }
    let t1 = Totals::of(p);
    // ½ Σ m [(v0 − g t)² − v0²] = ½ M (g t)² − g t Σ m v0, the last the momentum.
    let gt = 9.81 * 10.0;
    let fall = t1.kinetic - t0.kinetic;
    let exact = 0.5 * t0.mass * gt * gt - gt * t0.momentum_y;
    assert!((fall / exact - 1.0).abs() < 1e-6, "kinetic energy gained {fall} J/m for {exact}");
    assert!(
        (t1.internal - t0.internal).abs() < 1e-6 * exact,
        "internal energy changed by {}",
        t1.internal - t0.internal
    );
}
