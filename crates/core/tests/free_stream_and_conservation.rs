//! Free-stream preservation and conservation to round-off (core-engine issue §9):
//! uniform states on jittered clouds stay uniform to 1e-10 for 1000 steps, next to walls
//! and the axis; a periodic box conserves momentum and total energy to round-off.

use hefp_core::boundary::{Domain, SideKind};
use hefp_core::diagnostics::Totals;
use hefp_core::eos::Eos;
use hefp_core::particles::{ParticleInit, Particles};
use hefp_core::{Geometry, Material, Numerics, Simulation};
use rand::{Rng, SeedableRng};

const GAMMA: f64 = 1.4;

/// An n × n jittered lattice on the unit square with density 1 and pressure 1.
fn jittered(n: usize, jitter: f64, velocity: impl Fn(f64, f64) -> (f64, f64)) -> Particles {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(42);
    let s = 1.0 / n as f64;
    let mut p = Particles::default();
    for j in 0..n {
        for i in 0..n {
            let x = (i as f64 + 0.5 + jitter * rng.gen_range(-0.5..0.5)) * s;
            let y = (j as f64 + 0.5 + jitter * rng.gen_range(-0.5..0.5)) * s;
            let (vx, vy) = velocity(x, y);
            p.push(ParticleInit {
                material: 0,
                mass: 0.0,
                x,
                y,
                vx,
                vy,
                rho: 1.0,
                e: 1.0 / ((GAMMA - 1.0) * 1.0),
                h: s,
                ..Default::default()
            });
        }
    }
    p
}

fn gas() -> Vec<Material> {
    vec![Material::fluid("gas", Eos::IdealGas { gamma: GAMMA })]
}

fn run(sim: &mut Simulation, steps: usize) {
    for _ in 0..steps {
        sim.step(f64::INFINITY).expect("stable");
    }
}

fn max_deviation(sim: &Simulation, v0: (f64, f64)) -> (f64, f64) {
    let p = &sim.particles;
    let c = (GAMMA * 1.0 / 1.0f64).sqrt();
    let dv = (0..p.len()).map(|i| (p.vx[i] - v0.0).abs().max((p.vy[i] - v0.1).abs()) / c).fold(0.0, f64::max);
    let drho = p.rho.iter().map(|r| (r - 1.0).abs()).fold(0.0, f64::max);
    (dv, drho)
}

#[test]
fn gas_at_rest_in_a_walled_box_stays_at_rest_on_a_jittered_cloud() {
    let dom = Domain { min: [0.0, 0.0], max: [1.0, 1.0], sides: [SideKind::Wall; 4] };
    let mut sim =
        Simulation::new(Geometry::Planar, dom, gas(), Numerics::default(), jittered(20, 0.4, |_, _| (0.0, 0.0)));
    run(&mut sim, 1000);
    let (dv, drho) = max_deviation(&sim, (0.0, 0.0));
    assert!(dv < 1e-10 && drho < 1e-10, "after 1000 steps: |v|/c = {dv:e}, |Δρ|/ρ = {drho:e}");
}

#[test]
fn uniform_axial_flow_in_rz_stays_uniform_next_to_the_axis() {
    // Axis at r = 0, wall at r = 1, periodic in z; the flow runs along the axis.
    let v0 = (0.0, 0.5);
    let dom = Domain {
        min: [0.0, 0.0],
        max: [1.0, 1.0],
        sides: [SideKind::Axis, SideKind::Wall, SideKind::Periodic, SideKind::Periodic],
    };
    let mut sim =
        Simulation::new(Geometry::Axisymmetric, dom, gas(), Numerics::default(), jittered(20, 0.4, |_, _| v0));
    run(&mut sim, 1000);
    let (dv, drho) = max_deviation(&sim, v0);
    assert!(dv < 1e-10 && drho < 1e-10, "after 1000 steps: |Δv|/c = {dv:e}, |Δρ|/ρ = {drho:e}");
}

#[test]
fn walled_box_conserves_mass_and_energy_to_round_off() {
    // Rigid walls do no work: total energy is conserved by the face fluxes and by the
    // integrator (total-energy form), mass exactly.
    let dom = Domain { min: [0.0, 0.0], max: [1.0, 1.0], sides: [SideKind::Wall; 4] };
    let tau = 2.0 * std::f64::consts::PI;
    let wave =
        |x: f64, y: f64| (0.3 * (tau * y).sin() * (0.5 * tau * x).sin(), 0.2 * (0.5 * tau * y).sin() * (tau * x).cos());
    let mut sim = Simulation::new(Geometry::Planar, dom, gas(), Numerics::default(), jittered(24, 0.3, wave));
    let t0 = Totals::of(&sim.particles);
    run(&mut sim, 200);
    let t1 = Totals::of(&sim.particles);
    assert!((t0.mass - t1.mass).abs() < 1e-14 * t0.mass, "mass {} -> {}", t0.mass, t1.mass);
    assert!((t1.energy() - t0.energy()).abs() < 1e-12 * t0.energy(), "energy {} -> {}", t0.energy(), t1.energy());
}

#[test]
fn periodic_box_conserves_momentum_to_round_off() {
    let dom = Domain { min: [0.0, 0.0], max: [1.0, 1.0], sides: [SideKind::Periodic; 4] };
    let tau = 2.0 * std::f64::consts::PI;
    let wave = |x: f64, y: f64| (0.3 * (tau * y).sin() + 0.1, 0.2 * (tau * x).cos() - 0.05);
    let mut sim = Simulation::new(Geometry::Planar, dom, gas(), Numerics::default(), jittered(24, 0.3, wave));
    let t0 = Totals::of(&sim.particles);
    run(&mut sim, 200);
    let t1 = Totals::of(&sim.particles);
    let scale: f64 = (0..sim.particles.len())
        .map(|i| sim.particles.mass[i] * sim.particles.vx[i].abs().max(sim.particles.vy[i].abs()))
        .sum();
    for (a, b) in [(t0.momentum_x, t1.momentum_x), (t0.momentum_y, t1.momentum_y)] {
        assert!((a - b).abs() < 1e-12 * scale, "momentum {a} -> {b}");
    }
}

#[test]
fn same_bits_on_one_and_two_threads() {
    let dom = Domain { min: [0.0, 0.0], max: [1.0, 1.0], sides: [SideKind::Periodic; 4] };
    let wave = |x: f64, y: f64| (0.3 * (6.0 * y).sin(), 0.2 * (6.0 * x).cos());
    let go = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        pool.install(|| {
            let mut sim =
                Simulation::new(Geometry::Planar, dom.clone(), gas(), Numerics::default(), jittered(16, 0.3, wave));
            run(&mut sim, 50);
            sim.particles
        })
    };
    assert_eq!(go(1), go(2));
}

#[test]
fn a_copper_block_at_rest_with_free_corners_stays_at_rest() {
    // A square block (20 × 20 particles) of the library's copper in free space: its
    // surface and corner cells must not change while nothing moves (a solid turns a
    // 1e-3 change of volume into 100 MPa). Planar and axisymmetric; 200 steps.
    let copper = hefp_core::material::preset("copper").expect("copper").material();
    for geometry in [Geometry::Planar, Geometry::Axisymmetric] {
        let s = 4e-4;
        let mut p = Particles::default();
        for j in 0..20 {
            for i in 0..20 {
                let x = (i as f64 + 0.5) * s + if geometry == Geometry::Planar { -0.004 } else { 0.0 };
                p.push(ParticleInit { x, y: (j as f64 + 0.5) * s - 0.004, rho: 8930.0, h: s, ..Default::default() });
            }
        }
        let xmin = if geometry == Geometry::Planar { SideKind::Free } else { SideKind::Axis };
        let lo = if geometry == Geometry::Planar { -0.01 } else { 0.0 };
        let dom = Domain {
            min: [lo, -0.01],
            max: [0.01, 0.01],
            sides: [xmin, SideKind::Free, SideKind::Free, SideKind::Free],
        };
        let mut sim = Simulation::new(geometry, dom, vec![copper.clone()], Numerics::default(), p);
        run(&mut sim, 200);
        let p = &sim.particles;
        let vmax = p.vx.iter().chain(&p.vy).fold(0.0f64, |m, v| m.max(v.abs()));
        let pmax = p.p.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(vmax < 1e-6 && pmax < 1.0, "{geometry:?}: |v| {vmax:e} m/s, |p| {pmax:e} Pa after 200 steps");
    }
}
