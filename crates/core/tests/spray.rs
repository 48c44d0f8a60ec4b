//! Spray: solid particles flying almost alone, their own volume a small part of the
//! cells their vacuum points draw (the shaped charge's jet; `continuum::rates`).

use hefp_core::boundary::{Domain, SideKind};
use hefp_core::particles::{ParticleInit, Particles};
use hefp_core::{Geometry, Numerics, Simulation};

/// A copper particle at rest, its own volume 1 % of its cell, with a column of five
/// more 3.5 mm to one side coming at it at 500 m/s, vacuum on the other side (planar,
/// no strength). Its velocity gradient, fitted over them, converges, and its vacuum
/// faces lie far from its matter. Compressed, it must hold at least half the energy of
/// the isentrope through its density, `∫ p dV ≈ K μ² / (2 ρ0)`, `K = ρ0 c0²` (to
/// second order in μ; 0.71 of it measured at μ up to 0.072). Its vacuum faces, moving
/// with the column's converging field, compressed it without work while its face with
/// the column expanded it with work: its energy fell to −111 times the isentrope's.
#[test]
fn a_solid_flying_almost_alone_is_not_compressed_without_work() {
    let preset = hefp_core::material::presets::preset("copper").expect("preset");
    let mut copper = preset.material();
    (copper.strength, copper.viscosity, copper.cracks) = (hefp_core::strength::Strength::None, None, None);
    let rho0 = 8930.0;
    let mut p = Particles::default();
    let mut add = |x: f64, y: f64, vx: f64| {
        p.push(ParticleInit { x, y, vx, rho: rho0, h: 2e-3, ..Default::default() });
    };
    add(0.0, 0.0, 0.0);
    for k in -2..=2 {
        add(-3.5e-3, 2e-3 * k as f64, 500.0);
    }
    let domain = Domain { min: [-0.05, -0.05], max: [0.05, 0.05], sides: [SideKind::Free; 4] };
    let mut sim = Simulation::new(Geometry::Planar, domain, vec![copper.clone()], Numerics::default(), p);
    for m in &mut sim.particles.mass {
        *m *= 0.01;
    }
    let centre = 0;
    let bulk = rho0 * preset.reference_sound_speed().powi(2);
    let (mut densest, mut short) = (0.0f64, f64::INFINITY);
    for _ in 0..40 {
        sim.step(f64::INFINITY).expect("stable");
        let mu = sim.particles.rho[centre] / rho0 - 1.0;
        if mu > 1e-3 {
            let isentrope = bulk * mu * mu / (2.0 * rho0);
            short = short.min(sim.particles.e[centre] / isentrope);
            densest = densest.max(mu);
        }
    }
    eprintln!("densest μ = {densest:.4}; least e / isentrope's energy = {short:.3}");
    assert!(densest > 0.0, "the particle was not compressed: the test does not reach the defect");
    assert!(short > 0.5, "e / the isentrope's energy fell to {short:.3} (μ up to {densest:.4})");
}
