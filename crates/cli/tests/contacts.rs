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
        r#"[run]
geometry = "planar"
end_time = 20e-6
[domain]
min = [0.0, 0.0]
max = [0.02, 0.01]
xmin = "periodic"
xmax = "periodic"
ymin = "wall"
{MATERIALS}
[[body]]
name = "slab"
material = "aluminium_6061"
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [0.02, 0.002] }}
lattice = {{ type = "square", spacing = 0.00025 }}
state = {{ density = 2703.0, pressure = 0.0 }}
[[body]]
name = "block"
material = "copper"
shape = {{ type = "rectangle", min = [0.005, 0.002], max = [0.01, 0.004] }}
lattice = {{ type = "square", spacing = 0.00025 }}
state = {{ density = 8930.0, pressure = 0.0, velocity = [100.0, -10.0] }}
"#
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
    let block = |name: &str, x0: f64, u: f64| {
        format!(
            "[[body]]\nname = \"{name}\"\nmaterial = \"copper\"\nshape = {{ type = \"rectangle\", min = [{x0}, 0.0], max = [{}, 0.004] }}\nlattice = {{ type = \"square\", spacing = 0.00025 }}\nstate = {{ density = 8930.0, pressure = 0.0, velocity = [{u}, 0.0] }}\n",
            x0 + 0.004
        )
    };
    let text = format!(
        "[run]\ngeometry = \"planar\"\nend_time = 5e-6\n{MATERIALS}\n{}{}",
        block("left", 0.0, -10.0),
        block("right", 0.004, 10.0)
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
