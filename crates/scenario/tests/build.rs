//! Valid scenarios build the particles they describe: counts, masses, areas, states,
//! deposits, overlaps and output settings.

use hefp_core::{Particles, Simulation};
use hefp_scenario::{Overlap, Scenario, Schedule, FIELDS};
use std::f64::consts::PI;

fn read(text: &str) -> Scenario {
    Scenario::parse(text, "test.toml").unwrap_or_else(|e| panic!("{e:#}"))
}

/// The particles as laid on the lattices.
fn lay(text: &str) -> Particles {
    read(text).particles().unwrap_or_else(|e| panic!("{e:#}"))
}

fn build(text: &str) -> Simulation {
    read(text).build().unwrap_or_else(|e| panic!("{e:#}"))
}

fn scenario(geometry: &str, domain: &str, bodies: &str, rest: &str) -> String {
    format!(
        r#"[run]
geometry = "{geometry}"
end_time = 1.0
{domain}
[[material]]
name = "air"
eos = {{ type = "ideal_gas", gamma = 1.4 }}
{bodies}
{rest}"#
    )
}

fn body(shape: &str, lattice: &str, state: &str) -> String {
    format!("[[body]]\nmaterial = \"air\"\nshape = {shape}\nlattice = {lattice}\nstate = {state}\n")
}

const UNIT_SQUARE: &str = r#"{ type = "rectangle", min = [0.0, 0.0], max = [1.0, 1.0] }"#;
const SQUARE_01: &str = r#"{ type = "square", spacing = 0.1 }"#;
const STILL: &str = "{ density = 2.0, pressure = 0.8 }";
const RZ_DOMAIN: &str = "[domain]\nmin = [0.0, 0.0]\nmax = [1.0, 1.0]\nxmin = \"axis\"\nymin = \"wall\"\n";

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn a_unit_square_at_a_tenth_makes_a_hundred_cells() {
    let text = scenario("planar", "", &body(UNIT_SQUARE, SQUARE_01, STILL), "");
    let p = lay(&text);
    assert_eq!(p.len(), 100);
    assert!(close(p.total_mass(), 2.0, 1e-12), "mass {} kg/m", p.total_mass());
    assert!(p.h.iter().all(|&h| close(h, 0.1, 1e-12)));
    // e = p / ((γ - 1) ρ), and the EOS gives the pressure back.
    assert!(p.e.iter().all(|&e| close(e, 0.8 / (0.4 * 2.0), 1e-12)));
    assert_eq!(build(&text).particles.len(), 100);
    assert_eq!(p.id, (0..100).collect::<Vec<u64>>());
    let xs: Vec<f64> = p.x[..10].to_vec();
    assert!(xs.iter().enumerate().all(|(i, &x)| close(x, (i as f64 + 0.5) * 0.1, 1e-12)));
}

#[test]
fn an_rz_disk_on_the_axis_is_a_sphere() {
    let radius: f64 = 0.3;
    let shape = format!("{{ type = \"disk\", center = [0.0, 0.5], radius = {radius} }}");
    let p =
        lay(&scenario("axisymmetric", RZ_DOMAIN, &body(&shape, r#"{ type = "square", spacing = 0.003 }"#, STILL), ""));
    let sphere = 2.0 * 4.0 / 3.0 * PI * radius.powi(3);
    let m = p.total_mass();
    assert!(close(m, sphere, 0.01), "mass {m} kg against {sphere} kg");
    assert!(p.x.iter().all(|&r| r > 0.0));
}

#[test]
fn an_rz_disk_centred_on_the_axis_and_the_ground_is_a_hemisphere() {
    let shape = "{ type = \"disk\", center = [0.0, 0.0], radius = 0.5, inner_radius = 0.25 }";
    let p =
        lay(&scenario("axisymmetric", RZ_DOMAIN, &body(shape, r#"{ type = "square", spacing = 0.004 }"#, STILL), ""));
    let shell = 2.0 * 2.0 / 3.0 * PI * (0.5f64.powi(3) - 0.25f64.powi(3));
    let m = p.total_mass();
    assert!(close(m, shell, 0.01), "mass {m} kg against {shell} kg");
    assert!(p.y.iter().all(|&z| z > 0.0));
}

#[test]
fn a_hexagonal_lattice_gives_each_particle_its_cell() {
    let s = 0.05;
    let lattice = format!("{{ type = \"hexagonal\", spacing = {s} }}");
    let p = lay(&scenario("planar", "", &body(UNIT_SQUARE, &lattice, STILL), ""));
    let cell = s * s * 3f64.sqrt() / 2.0;
    assert!(p.h.iter().all(|&h| close(h * h, cell, 1e-12)));
    assert!(p.mass.iter().all(|&m| close(m, 2.0 * cell, 1e-12)));
    let n = p.len() as f64;
    assert!(close(n, 1.0 / cell, 0.05), "{n} particles for {} cells", 1.0 / cell);
    // Nearest neighbours are one spacing apart.
    let nearest = (1..p.len()).map(|j| (p.x[j] - p.x[0]).hypot(p.y[j] - p.y[0])).fold(f64::INFINITY, f64::min);
    assert!(close(nearest, s, 1e-9));
}

#[test]
fn a_deposit_adds_exactly_the_energy_asked() {
    let deposit = "[[deposit]]\ncenter = [0.5, 0.5]\nradius = 0.16\nenergy = 0.25\n";
    let still = build(&scenario("planar", "", &body(UNIT_SQUARE, SQUARE_01, STILL), ""));
    let blast = build(&scenario("planar", "", &body(UNIT_SQUARE, SQUARE_01, STILL), deposit));
    let (a, b) = (&still.particles, &blast.particles);
    let added: f64 = (0..a.len()).map(|i| b.mass[i] * (b.e[i] - a.e[i])).sum();
    assert!(close(added, 0.25, 1e-12), "added {added} J/m");
    let heated = (0..a.len()).filter(|&i| b.e[i] > a.e[i]).count();
    assert_eq!(heated, 12, "the particles within 0.16 m of the centre");
}

#[test]
fn an_rz_deposit_counts_whole_rings() {
    let deposit = "[[deposit]]\ncenter = [0.0, 0.0]\nradius = 0.05\nenergy = 4.0e6\n";
    let text = scenario(
        "axisymmetric",
        RZ_DOMAIN,
        &body(UNIT_SQUARE, r#"{ type = "square", spacing = 0.01 }"#, STILL),
        deposit,
    );
    let sim = build(&text);
    let p = &sim.particles;
    let e0 = 0.8 / (0.4 * 2.0);
    let added: f64 = (0..p.len()).map(|i| p.mass[i] * (p.e[i] - e0)).sum();
    assert!(close(added, 4.0e6, 1e-12), "added {added} J");
}

#[test]
fn touching_bodies_share_one_lattice() {
    let left = body(r#"{ type = "rectangle", min = [0.0, 0.0], max = [0.5, 1.0] }"#, SQUARE_01, STILL);
    let right = body(
        r#"{ type = "rectangle", min = [0.5, 0.0], max = [1.0, 1.0] }"#,
        SQUARE_01,
        "{ density = 1.0, energy = 2.5 }",
    );
    let domain = "[domain]\nmin = [0.0, 0.0]\nmax = [1.0, 1.0]\nxmin = \"wall\"\nxmax = \"wall\"\nymin = \"periodic\"\nymax = \"periodic\"\n";
    let p = lay(&scenario("planar", domain, &format!("{left}{right}"), ""));
    assert_eq!(p.len(), 100);
    assert!(close(p.total_mass(), 1.5, 1e-12));
    assert!((0..p.len()).all(|i| (p.x[i] < 0.5) == (p.rho[i] == 2.0)));
}

#[test]
fn a_replacing_body_takes_the_place_of_the_earlier_particles() {
    let background = body(UNIT_SQUARE, SQUARE_01, STILL);
    let inclusion = body(
        r#"{ type = "disk", center = [0.5, 0.5], radius = 0.25 }"#,
        SQUARE_01,
        "{ density = 8.0, pressure = 0.8 }",
    ) + "overlap = \"replace\"\n";
    let text = scenario("planar", "", &format!("{background}{inclusion}"), "");
    let s = Scenario::parse(&text, "t.toml").unwrap();
    assert_eq!(s.bodies[1].overlap, Overlap::Replace);
    let p = s.particles().unwrap();
    assert_eq!(p.len(), 100, "the same lattice, one particle per site");
    let inside = |i: usize| (p.x[i] - 0.5).hypot(p.y[i] - 0.5) < 0.25;
    assert!((0..p.len()).all(|i| inside(i) == (p.rho[i] == 8.0)));
    assert_eq!(p.id, (0..100).collect::<Vec<u64>>(), "ids are dense after a replacement");
}

#[test]
fn polygons_and_unions_fill_their_area() {
    let triangle = r#"{ type = "polygon", points = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]] }"#;
    let union = r#"{ type = "union", shapes = [
        { type = "rectangle", min = [0.0, 0.0], max = [0.5, 0.5] },
        { type = "rectangle", min = [0.25, 0.25], max = [1.0, 0.5] },
    ] }"#;
    let fine = r#"{ type = "square", spacing = 0.01 }"#;
    let p = lay(&scenario("planar", "", &body(triangle, fine, STILL), ""));
    assert!(close(p.total_mass(), 2.0 * 0.5, 0.02));
    let p = lay(&scenario("planar", "", &body(union, fine, STILL), ""));
    assert!(close(p.total_mass(), 2.0 * (0.25 + 0.125), 1e-9));
}

#[test]
fn a_radial_velocity_converges_on_its_centre() {
    let state = "{ density = 1.0, pressure = 1e-6, velocity = { radial = -1.0, center = [0.0, 0.0] } }";
    let domain = "[domain]\nmin = [0.0, 0.0]\nmax = [1.0, 1.0]\nxmin = \"wall\"\nymin = \"wall\"\n";
    let shape = r#"{ type = "disk", center = [0.0, 0.0], radius = 1.0 }"#;
    let p = lay(&scenario("planar", domain, &body(shape, SQUARE_01, state), ""));
    for i in 0..p.len() {
        let r = p.x[i].hypot(p.y[i]);
        assert!(close(p.vx[i], -p.x[i] / r, 1e-12) && close(p.vy[i], -p.y[i] / r, 1e-12));
    }
    assert!(close(p.total_mass(), PI / 4.0, 0.05));
}

#[test]
fn defaults_fill_in_what_the_file_leaves_out() {
    let text = scenario("planar", "", &body(UNIT_SQUARE, SQUARE_01, STILL), "");
    let s = Scenario::parse(&text, "runs/sod.toml").unwrap();
    assert_eq!(s.run.name, "sod");
    assert_eq!(s.bodies[0].name, "body 0");
    assert!(s.domain.is_none());
    assert_eq!(s.numerics, hefp_core::Numerics::default());
    assert_eq!(s.output.schedule, Schedule::End);
    assert_eq!(s.output.output_times(1.0), vec![1.0]);
    assert_eq!(s.output.fields, FIELDS.to_vec());
    assert!(s.output.pictures.is_empty() && s.output.checkpoint_every.is_none());
    assert_eq!(s.source, text);
}

#[test]
fn output_settings_are_read() {
    let output = r#"[output]
every = 0.25
fields = ["rho", "speed"]
pictures = [{ field = "p", log = true, colormap = "inferno", range = [0.01, 10] }, { field = "material", colormap = "qualitative" }]
checkpoint_every = 0.5
[numerics]
cfl = 0.2
[numerics.cloud]
split_ratio = 0.0
"#;
    let s = Scenario::parse(&scenario("planar", "", &body(UNIT_SQUARE, SQUARE_01, STILL), output), "t.toml").unwrap();
    assert_eq!(s.output.output_times(1.0), vec![0.25, 0.5, 0.75, 1.0]);
    // The last multiple an ulp short of the end is the end (13 × 5e-8 < 6.5e-7), not a
    // stop a sliver before it.
    let mut every = s.output.clone();
    every.schedule = hefp_scenario::Schedule::Every(5e-8);
    let times = every.output_times(6.5e-7);
    assert_eq!((times.len(), times.last().copied()), (13, Some(6.5e-7)));
    // The stops are the multiples k × dt to the last bit, which a running sum is not
    // (70 of the first 79 sums of 0.5 µs to 40 µs differ): a harness that samples a
    // run with the same interval stops where `hefp run` does, so takes the same steps.
    let stops = hefp_scenario::Schedule::Every(0.5e-6).times(40e-6);
    assert_eq!((stops.len(), stops.last().copied()), (80, Some(40e-6)));
    assert!(stops[..79].iter().enumerate().all(|(k, &t)| t == (k + 1) as f64 * 0.5e-6));
    let sums: Vec<f64> = (0..80)
        .scan(0.0, |t, _| {
            *t += 0.5e-6;
            Some(*t)
        })
        .collect();
    assert_eq!(stops[..79].iter().zip(&sums).filter(|(a, b)| a != b).count(), 70);
    assert_eq!(s.output.fields, vec!["rho", "speed"]);
    assert_eq!(s.output.pictures[0].range, Some((0.01, 10.0)));
    assert_eq!(s.output.pictures[0].colormap, "inferno");
    assert!(s.output.pictures[0].log);
    assert_eq!(s.output.pictures[1].colormap, "qualitative");
    assert_eq!(s.output.checkpoint_every, Some(0.5));
    assert_eq!(s.numerics.cfl, 0.2);
    assert_eq!(s.numerics.cloud.split_ratio, 0.0);
    assert_eq!(s.numerics.min_neighbours, hefp_core::Numerics::default().min_neighbours);
}

#[test]
fn errors_carry_their_position_and_show_the_line() {
    let text = scenario("planar", "", &body(UNIT_SQUARE, SQUARE_01, "{ density = -1, pressure = 1.0 }"), "");
    let e = Scenario::parse(&text, "t.toml").unwrap_err();
    assert_eq!((e.line(), e.column()), (Some(12), Some(21)));
    assert_eq!(e.path, "body[0].state.density");
    assert_eq!(
        format!("{e:#}"),
        "t.toml:12:21: body[0].state.density: expected a positive density in kg/m^3, got -1\n   |\n12 | state = { density = -1, pressure = 1.0 }\n   |                     ^^"
    );
}

#[test]
fn a_missing_file_says_so() {
    let e = Scenario::load(std::path::Path::new("/nonexistent/sod.toml")).unwrap_err();
    assert!(e.location.is_none());
    assert!(e.to_string().starts_with("/nonexistent/sod.toml: cannot read the scenario file"), "{e}");
}

#[test]
fn a_preset_brings_its_viscosity_and_eta0_zero_removes_it() {
    let copper = |extra: &str| {
        format!(
            "[run]\ngeometry = \"planar\"\nend_time = 1.0\n[[material]]\npreset = \"copper\"\n{extra}\n[[body]]\nmaterial = \"copper\"\nshape = {UNIT_SQUARE}\nlattice = {SQUARE_01}\nstate = {{ density = 8930.0, pressure = 0.0 }}\n"
        )
    };
    let seed = read(&copper("")).materials[0].viscosity.expect("copper has the seed's viscosity");
    assert_eq!((seed.eta0, seed.t0), (5e-3, 4380.0));
    assert_eq!(read(&copper("viscosity = { eta0 = 0.0, t0 = 0.0 }")).materials[0].viscosity, None);
    let own = read(&copper("viscosity = { eta0 = 2.0, t0 = 100.0 }")).materials[0].viscosity.unwrap();
    assert_eq!((own.eta0, own.t0), (2.0, 100.0));
}

#[test]
fn a_linear_velocity_is_its_gradient_times_the_offset() {
    let state = "{ density = 1.0, pressure = 1e-6, velocity = { gradient = [[0.5, -2.0], [3.0, 0.25]], center = [0.5, 0.25] } }";
    let p = lay(&scenario("planar", "", &body(UNIT_SQUARE, SQUARE_01, state), ""));
    for i in 0..p.len() {
        let (dx, dy) = (p.x[i] - 0.5, p.y[i] - 0.25);
        assert!((p.vx[i] - (0.5 * dx - 2.0 * dy)).abs() < 1e-12 && (p.vy[i] - (3.0 * dx + 0.25 * dy)).abs() < 1e-12);
    }
}

/// `[resolution] refine = 2` lays every body on a lattice of half the spacing: four
/// times the particles, the same mass and state; `refined` appends the table to the text
/// (so the file's own lines keep their numbers) and refuses a file that has one.
#[test]
fn refining_halves_every_spacing_and_keeps_the_mass() {
    let text = scenario("planar", "", &body(UNIT_SQUARE, SQUARE_01, STILL), "");
    let coarse = read(&text);
    assert_eq!(coarse.refine, None);
    let fine = coarse.refined(2).unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(fine.refine, Some(2));
    assert!(
        fine.source.starts_with(&text) && fine.source.ends_with("[resolution]\nrefine = 2    # added by --refine 2\n")
    );
    let p = fine.particles().unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(p.len(), 400);
    assert!(close(p.total_mass(), 2.0, 1e-12), "mass {} kg/m", p.total_mass());
    assert!(p.h.iter().all(|&h| close(h, 0.05, 1e-12)));
    assert!(p.e.iter().all(|&e| close(e, 0.8 / (0.4 * 2.0), 1e-12)));
    assert_eq!(lay(&fine.source).len(), 400, "the refined text alone lays the same");
    let again = fine.refined(3).expect_err("a second refinement");
    assert_eq!(again.line(), Some(text.lines().count() + 3), "{again}");
    assert!(again.message.contains("refine = 2 already"), "{again}");
}
