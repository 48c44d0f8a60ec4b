//! Contacts between bodies (solids issue §6): free slip — no shear across the contact —
//! and separation without tension.

use hefp_core::Simulation;
use hefp_scenario::Scenario;

fn build(text: &str) -> Simulation {
    let s = Scenario::parse(text, "contact.toml").unwrap_or_else(|e| panic!("{e}"));
    s.build().unwrap_or_else(|e| panic!("{e}"))
}

fn run(sim: &mut Simulation, end: f64) {
    while sim.time < end {
        sim.step(end).unwrap_or_else(|e| panic!("{e}"));
    }
}

/// Mass and momentum of one body.
fn body_momentum(sim: &Simulation, body: u32) -> (f64, f64, f64) {
    let p = &sim.particles;
    (0..p.len())
        .filter(|&i| p.body[i] == body)
        .fold((0.0, 0.0, 0.0), |(m, px, py), i| (m + p.mass[i], px + p.mass[i] * p.vx[i], py + p.mass[i] * p.vy[i]))
}

/// A rectangular body of `material` on a square lattice of 0.25 mm, at `density`
/// (kg/m³), zero pressure and `velocity` (m/s).
fn block(name: &str, material: &str, min: [f64; 2], max: [f64; 2], density: f64, velocity: [f64; 2]) -> String {
    format!(
        "[[body]]\nname = \"{name}\"\nmaterial = \"{material}\"\nshape = {{ type = \"rectangle\", min = {min:?}, max = {max:?} }}\nlattice = {{ type = \"square\", spacing = 0.00025 }}\nstate = {{ density = {density:?}, pressure = 0.0, velocity = {velocity:?} }}\n"
    )
}

const MATERIALS: &str = r#"
[[material]]
preset = "copper"
viscosity = { eta0 = 0.0, t0 = 0.0 }
[[material]]
preset = "aluminium_6061"
"#;

/// A copper block strikes an aluminium slab (periodic along x, on a rigid wall) at 10 m/s while sliding
/// along it at 100 m/s, and slides on for 20 µs (2 mm, some twenty shear-wave transits
/// of the block). The contact carries the normal stress — the slab stops and throws
/// back the block's approach — but no shear: the tangential velocity stays within
/// 0.5 % (issue target). A welded interface would stop it within a few transits.
#[test]
fn a_block_slides_along_a_free_slip_contact() {
    let text = format!(
        "[run]\ngeometry = \"planar\"\nend_time = 20e-6\n[domain]\nmin = [0.0, 0.0]\nmax = [0.02, 0.01]\nxmin = \"periodic\"\nxmax = \"periodic\"\nymin = \"wall\"\n{MATERIALS}{}{}",
        block("slab", "aluminium_6061", [0.0, 0.0], [0.02, 0.002], 2703.0, [0.0, 0.0]),
        block("block", "copper", [0.005, 0.002], [0.01, 0.004], 8930.0, [100.0, -10.0])
    );
    let mut sim = build(&text);
    let (m, px0, _) = body_momentum(&sim, 1);
    run(&mut sim, 20e-6);
    let (_, px, py) = body_momentum(&sim, 1);
    let (u0, u) = (px0 / m, px / m);
    eprintln!("block velocity {u0} -> {u} m/s, normal {} m/s", py / m);
    assert!((u / u0 - 1.0).abs() < 5e-3, "block velocity {u0} -> {u} m/s (normal {} m/s)", py / m);
    assert!(py / m > 0.0, "the slab did not stop the block: normal velocity {} m/s", py / m);
}

/// Two copper blocks in contact, moving apart at 10 m/s each: a contact under tension
/// opens, so neither pulls the other and each keeps its momentum (to round-off; a welded
/// pair would ring with the tension wave).
#[test]
fn bodies_moving_apart_separate_without_tension() {
    let text = format!(
        "[run]\ngeometry = \"planar\"\nend_time = 5e-6\n{MATERIALS}\n{}{}",
        block("left", "copper", [0.0, 0.0], [0.004, 0.004], 8930.0, [-10.0, 0.0]),
        block("right", "copper", [0.004, 0.0], [0.008, 0.004], 8930.0, [10.0, 0.0])
    );
    let mut sim = build(&text);
    let before = [body_momentum(&sim, 0), body_momentum(&sim, 1)];
    run(&mut sim, 5e-6);
    for (b, (m, px0, _)) in before.into_iter().enumerate() {
        let (_, px, py) = body_momentum(&sim, b as u32);
        let scale = m * 10.0;
        assert!((px - px0).abs() < 1e-9 * scale && py.abs() < 1e-9 * scale, "body {b}: {px0} -> {px}, {py}");
    }
}

/// A soft solid (a foam: ρ0 = 100 kg/m³, sound speed 100 m/s) strikes a copper plate
/// at 2 km/s with the volume limit taken off (`max_volume_change = 100`) and a Courant
/// number of 1: steps chosen from the rates at their start then compress particles
/// faster than they can follow. Each step that changes a solid particle's density by
/// more than the factor 2 ([`hefp_core::timestep::RETRY_VOLUME_FACTOR`]) is taken
/// again with a quarter of its length, so none does; the plate's contact particle is
/// still crushed step after step (the limit taken off is what holds it), and the run
/// stops with the step's collapse named. Without the retry the largest change in a step
/// is 2.1-fold, and the run stops at its 9th step on a foam particle's non-finite
/// velocity.
#[test]
fn a_step_that_crushes_a_solid_is_taken_again_shorter() {
    let text = format!(
        "[run]\ngeometry = \"planar\"\nend_time = 1e-6\n[domain]\nmin = [0.0, 0.0]\nmax = [0.004, 0.01]\nxmin = \"periodic\"\nxmax = \"periodic\"\n[numerics]\ncfl = 1.0\nmax_volume_change = 100.0\n[numerics.cloud]\nmerge_fraction = 0.0\nremove_detached = false\n{MATERIALS}\n[[material]]\nname = \"foam\"\neos = {{ type = \"polynomial\", rho0 = 100.0, k1 = 1.0e6, k2 = 0.0, k3 = 0.0, gamma0 = 1.0 }}\n{}{}",
        block("plate", "copper", [0.0, 0.002], [0.004, 0.004], 8930.0, [0.0, 0.0]),
        block("foam", "foam", [0.0, 0.004125], [0.004, 0.006], 100.0, [0.0, -2000.0])
    );
    let mut sim = build(&text);
    let (mut retried, mut worst) = (0, 1.0f64);
    let ending = loop {
        let before: std::collections::HashMap<u64, f64> =
            sim.particles.id.iter().copied().zip(sim.particles.rho.iter().copied()).collect();
        let report = match sim.step(1e-6) {
            Ok(r) => r,
            Err(e) => break Some(e),
        };
        if report.dt.limit == hefp_core::timestep::Limit::Retried {
            retried += 1;
        }
        let p = &sim.particles;
        for i in 0..p.len() {
            if let Some(&rho) = before.get(&p.id[i]) {
                worst = worst.max((p.rho[i] / rho).max(rho / p.rho[i]));
            }
        }
        if sim.time >= 1e-6 {
            break None;
        }
    };
    eprintln!("{retried} steps retried; largest density change in a step {worst:.3}; ending {ending:?}");
    assert!(retried > 0, "no step was retried: the test does not reach the retry");
    assert!(worst <= hefp_core::timestep::RETRY_VOLUME_FACTOR, "a step changed a density {worst:.3}-fold");
    assert!(
        matches!(ending, Some(hefp_core::SimError::StepCollapsed { .. })),
        "the run should stop on the collapse of its step: {ending:?}"
    );
}
