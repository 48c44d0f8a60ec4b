//! Verification problems with exact answers (spec §7): each builds its scenario from a
//! TOML template at a given resolution, runs it, and measures its errors against the
//! project's own exact solutions (`hefp-exact`). The test suite runs them coarse; `hefp
//! verify` runs them finer and writes a report with profile plots and convergence.

use anyhow::{anyhow, Result};
use hefp_core::diagnostics::Totals;
use hefp_core::Simulation;
use hefp_exact::noh::{noh, noh_shock_radius};
use hefp_exact::riemann::{Primitive, RiemannSolution};
use hefp_exact::sedov::Sedov;
use hefp_scenario::Scenario;

/// Runs a scenario text to its end time.
pub fn run_text(text: &str, name: &str) -> Result<(Simulation, f64)> {
    let scenario = Scenario::parse(text, name).map_err(|e| anyhow!("{e}"))?;
    let end = scenario.run.end_time;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    while sim.time < end {
        sim.step(end).map_err(|e| anyhow!("{name}: {e}"))?;
    }
    Ok((sim, end))
}

/// Radial profile: (radius, value, weight = particle volume share) of every particle.
fn radial(sim: &Simulation, f: impl Fn(usize) -> f64) -> Vec<(f64, f64, f64)> {
    let p = &sim.particles;
    (0..p.len()).map(|i| ((p.x[i] * p.x[i] + p.y[i] * p.y[i]).sqrt(), f(i), p.mass[i] / p.rho[i])).collect()
}

/// Mean of `value` in radial bins of width `dr` (empty bins are NaN).
fn binned(profile: &[(f64, f64, f64)], dr: f64, rmax: f64) -> Vec<(f64, f64)> {
    let nb = (rmax / dr).ceil() as usize;
    let mut sum = vec![0.0; nb];
    let mut wsum = vec![0.0; nb];
    for &(r, v, w) in profile {
        let b = (r / dr) as usize;
        if b < nb {
            sum[b] += v * w;
            wsum[b] += w;
        }
    }
    (0..nb).map(|b| ((b as f64 + 0.5) * dr, if wsum[b] > 0.0 { sum[b] / wsum[b] } else { f64::NAN })).collect()
}

/// Where the binned profile, going outward from its peak, falls below the midpoint
/// between the peak and `ambient` (linear interpolation): the shock radius.
fn front_radius(bins: &[(f64, f64)], ambient: f64) -> (f64, f64) {
    let (k, peak) = bins.iter().enumerate().filter(|(_, b)| b.1.is_finite()).fold((0, f64::MIN), |a, (k, b)| {
        if b.1 > a.1 {
            (k, b.1)
        } else {
            a
        }
    });
    let mid = 0.5 * (peak + ambient);
    for w in bins[k..].windows(2) {
        if w[1].1 < mid {
            let f = (w[0].1 - mid) / (w[0].1 - w[1].1);
            return (w[0].0 + f * (w[1].0 - w[0].0), peak);
        }
    }
    (f64::NAN, peak)
}

/// L1 norm over [a, b] of the particle values against `exact`, volume-weighted.
fn l1(profile: &[(f64, f64, f64)], exact: impl Fn(f64) -> f64, a: f64, b: f64) -> Result<f64> {
    hefp_exact::error::l1_error_weighted(profile, exact, (a, b)).map_err(|e| anyhow!("{e}"))
}

#[derive(Clone, Debug)]
pub struct SodResult {
    pub per_length: usize,
    pub l1_rho: f64,
    pub energy_drift: f64,
    pub max_transverse_velocity: f64,
    pub profile: Vec<(f64, f64)>,
}

/// The common part of the planar slab problems: x from `x[0]` to `x[1]` between sides
/// `sides` (xmin, xmax), 4 particle rows of spacing `s` periodic in y.
fn slab_text(title: &str, name: &str, end_time: f64, x: [f64; 2], sides: [&str; 2], s: f64) -> String {
    let ly = 4.0 * s;
    let ([x0, x1], [xmin, xmax]) = (x, sides);
    format!(
        r#"# {title}
[run]
name = "{name}"
geometry = "planar"
end_time = {end_time}
[domain]
min = [{x0}, 0.0]
max = [{x1}, {ly}]
xmin = "{xmin}"
xmax = "{xmax}"
ymin = "periodic"
ymax = "periodic"
"#
    )
}

/// The gas of the slab problems (γ = 1.4) and the insertion rule.
fn slab_gas(split_ratio: f64) -> String {
    format!(
        r#"[numerics.cloud]
split_ratio = {split_ratio}
[[material]]
name = "gas"
eos = {{ type = "ideal_gas", gamma = 1.4 }}
"#
    )
}

/// A body of the slab problems, 4 rows of spacing `s` high: material `material`
/// filling x in [x0, x1] with the given density, pressure and velocity.
struct SlabBody<'a> {
    name: &'a str,
    material: &'a str,
    x: [f64; 2],
    density: f64,
    pressure: f64,
    velocity: [f64; 2],
}

impl SlabBody<'_> {
    fn text(&self, s: f64) -> String {
        let SlabBody { name, material, x: [x0, x1], density, pressure, velocity: [vx, vy] } = *self;
        let ly = 4.0 * s;
        format!(
            r#"[[body]]
name = "{name}"
material = "{material}"
shape = {{ type = "rectangle", min = [{x0}, 0.0], max = [{x1}, {ly}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = {density}, pressure = {pressure}, velocity = [{vx}, {vy}] }}
"#
        )
    }
}

/// Gas at rest filling x in [x0, x1] (the gas slab problems).
fn slab_body(name: &str, x0: f64, x1: f64, density: f64, pressure: f64, per_length: usize) -> String {
    SlabBody { name, material: "gas", x: [x0, x1], density, pressure, velocity: [0.0, 0.0] }
        .text(1.0 / per_length as f64)
}

pub fn sod_text(per_length: usize) -> String {
    let s = 1.0 / per_length as f64;
    slab_text("Sod's shock tube (Sod 1978) as a planar slab.", "sod", 0.2, [0.0, 1.0], ["wall", "wall"], s)
        + &slab_gas(0.0)
        + &slab_body("left", 0.0, 0.5, 1.0, 1.0, per_length)
        + &slab_body("right", 0.5, 1.0, 0.125, 0.1, per_length)
}

pub fn sod(per_length: usize) -> Result<SodResult> {
    let (sim, t) = run_text(&sod_text(per_length), "sod.toml")?;
    let exact =
        RiemannSolution::solve(Primitive { rho: 1.0, u: 0.0, p: 1.0 }, Primitive { rho: 0.125, u: 0.0, p: 0.1 }, 1.4)
            .map_err(|e| anyhow!("{e}"))?;
    let p = &sim.particles;
    let prof: Vec<(f64, f64, f64)> = (0..p.len()).map(|i| (p.x[i], p.rho[i], p.mass[i] / p.rho[i])).collect();
    let l1_rho = l1(&prof, |x| exact.sample((x - 0.5) / t).rho, 0.0, 1.0)?;
    let ly = 4.0 / per_length as f64;
    let e0 = (2.5 * 0.5 + 0.25 * 0.5) * ly;
    let mut profile: Vec<(f64, f64)> = prof.iter().map(|q| (q.0, q.1)).collect();
    profile.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(SodResult {
        per_length,
        l1_rho,
        energy_drift: (Totals::of(p).energy() - e0) / e0,
        max_transverse_velocity: p.vy.iter().fold(0.0, |m: f64, v| m.max(v.abs())),
        profile,
    })
}

#[derive(Clone, Debug)]
pub struct BlastResult {
    pub across_radius: usize,
    pub shock_radius: f64,
    pub exact_radius: f64,
    pub peak_density: f64,
    pub l1_rho: f64,
    pub energy_drift: f64,
    pub axial_momentum: f64,
    pub momentum_scale: f64,
    pub profile: Vec<(f64, f64)>,
}

/// Sedov–Taylor blast, γ = 1.4, ρ0 = 1, shock at r = 1 at t = 1: `spherical` in RZ
/// (the half-plane z ≥ 0 above a mirror, or the full plane when `full`), else
/// cylindrical in planar geometry (a quadrant between two mirrors).
pub fn sedov_text(spherical: bool, across: usize, full: bool) -> Result<String> {
    let j = if spherical { 3 } else { 2 };
    let alpha = Sedov::new(j, 1.4, 1.0, 1.0).map_err(|e| anyhow!("{e:?}"))?.alpha();
    let s = 1.0 / across as f64;
    let l = 1.2;
    // The modelled share of the blast: a quadrant (cylindrical), a half or all (sphere).
    let share = if spherical {
        if full {
            1.0
        } else {
            0.5
        }
    } else {
        0.25
    };
    let (geometry, xmin, ymin) = if spherical { ("axisymmetric", "axis", "wall") } else { ("planar", "wall", "wall") };
    let ylo = if full { -l } else { 0.0 };
    Ok(format!(
        r#"# Sedov–Taylor point blast (Sedov 1959; Kamm & Timmes 2007), shock at r = 1 m at t = 1 s.
[run]
name = "sedov"
geometry = "{geometry}"
end_time = 1.0
[domain]
min = [0.0, {ylo}]
max = [{l}, {l}]
xmin = "{xmin}"
xmax = "wall"
ymin = "{ymin}"
ymax = "wall"
[[material]]
name = "gas"
eos = {{ type = "ideal_gas", gamma = 1.4 }}
[[body]]
material = "gas"
shape = {{ type = "rectangle", min = [0.0, {ylo}], max = [{l}, {l}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = 1.0, pressure = 1e-6, velocity = [0.0, 0.0] }}
[[deposit]]
center = [0.0, 0.0]
radius = {rd}
energy = {e}
"#,
        rd = 2.01 * s,
        e = share * alpha,
    ))
}

fn blast_result(
    sim: &Simulation,
    across: usize,
    exact_radius: f64,
    exact: impl Fn(f64) -> f64,
    ambient: f64,
    inner: f64,
) -> Result<BlastResult> {
    let s = 1.0 / across as f64;
    let prof = radial(sim, |i| sim.particles.rho[i]);
    let bins = binned(&prof, s, 1.5 * exact_radius.max(1e-9) + 5.0 * s);
    let (shock_radius, peak_density) = front_radius(&bins, ambient);
    let l1_rho = l1(&prof, exact, inner, 1.2 * exact_radius)?;
    let p = &sim.particles;
    let t = Totals::of(p);
    let momentum_scale: f64 = (0..p.len()).map(|i| p.mass[i] * p.vy[i].abs()).sum();
    Ok(BlastResult {
        across_radius: across,
        shock_radius,
        exact_radius,
        peak_density,
        l1_rho,
        energy_drift: 0.0,
        axial_momentum: t.momentum_y,
        momentum_scale,
        profile: bins.into_iter().filter(|b| b.1.is_finite()).collect(),
    })
}

pub fn sedov(spherical: bool, across: usize, full: bool) -> Result<BlastResult> {
    let text = sedov_text(spherical, across, full)?;
    let scenario = Scenario::parse(&text, "sedov.toml").map_err(|e| anyhow!("{e}"))?;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let e0 = Totals::of(&sim.particles).energy();
    while sim.time < 1.0 {
        sim.step(1.0).map_err(|e| anyhow!("sedov: {e}"))?;
    }
    let j = if spherical { 3 } else { 2 };
    let exact = Sedov::new(j, 1.4, 1.0, Sedov::new(j, 1.4, 1.0, 1.0).map_err(|e| anyhow!("{e:?}"))?.alpha())
        .map_err(|e| anyhow!("{e:?}"))?;
    let mut r = blast_result(&sim, across, exact.shock_radius(1.0), |x| exact.state(x, 1.0).rho, 1.0, 0.0)?;
    r.energy_drift = (Totals::of(&sim.particles).energy() - e0) / e0;
    Ok(r)
}

/// Noh's implosion (Noh 1987), γ = 5/3, ρ0 = 1, u0 = 1 towards the centre, t = 0.6.
pub fn noh_text(spherical: bool, across: usize) -> String {
    let s = 1.0 / across as f64;
    let (geometry, xmin) = if spherical { ("axisymmetric", "axis") } else { ("planar", "wall") };
    format!(
        r#"# Noh's implosion problem (Noh 1987), shock at r = 0.2 m at t = 0.6 s.
[run]
name = "noh"
geometry = "{geometry}"
end_time = 0.6
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
xmin = "{xmin}"
xmax = "free"
ymin = "wall"
ymax = "free"
[numerics.cloud]
split_ratio = 0.0
[[material]]
name = "gas"
eos = {{ type = "ideal_gas", gamma = 1.6666666666666667 }}
[[body]]
material = "gas"
shape = {{ type = "disk", center = [0.0, 0.0], radius = 1.0 }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = 1.0, pressure = 1e-6, velocity = {{ radial = -1.0, center = [0.0, 0.0] }} }}
"#
    )
}

#[derive(Clone, Debug)]
pub struct NohResult {
    pub blast: BlastResult,
    /// Mean density in the post-shock zone outside the wall-heating region.
    pub plateau_density: f64,
    pub exact_plateau: f64,
}

pub fn noh_problem(spherical: bool, across: usize) -> Result<NohResult> {
    let (sim, t) = run_text(&noh_text(spherical, across), "noh.toml")?;
    let j = if spherical { 3 } else { 2 };
    let g = 5.0 / 3.0;
    let rs = noh_shock_radius(g, 1.0, t);
    let exact = |r: f64| noh(j, g, 1.0, 1.0, r, t).map(|s| s.rho).unwrap_or(f64::NAN);
    let pre = exact(1.5 * rs);
    let blast = blast_result(&sim, across, rs, exact, pre, 0.25 * rs)?;
    let prof = radial(&sim, |i| sim.particles.rho[i]);
    let zone: Vec<&(f64, f64, f64)> = prof.iter().filter(|q| q.0 > 0.4 * rs && q.0 < 0.8 * rs).collect();
    let w: f64 = zone.iter().map(|q| q.2).sum();
    let plateau_density = zone.iter().map(|q| q.1 * q.2).sum::<f64>() / w;
    Ok(NohResult { blast, plateau_density, exact_plateau: exact(0.5 * rs) })
}

#[derive(Clone, Debug)]
pub struct VacuumResult {
    pub per_length: usize,
    pub split_ratio: f64,
    pub l1_rho: f64,
    pub energy_drift: f64,
    pub inserted: u64,
    pub removed: u64,
    pub profile: Vec<(f64, f64)>,
}

/// Gas (ρ0 = 1, p0 = 1, γ = 1.4) filling [0, 1] against a wall expands into vacuum
/// through a free surface at x = 1: a planar slab, t = 0.25.
pub fn vacuum_text(per_length: usize, split_ratio: f64) -> String {
    let title = "Expansion of a gas into vacuum (the centred rarefaction, Toro §4.6), planar slab.";
    slab_text(title, "vacuum", 0.25, [0.0, 4.0], ["wall", "free"], 1.0 / per_length as f64)
        + &slab_gas(split_ratio)
        + &slab_body("gas", 0.0, 1.0, 1.0, 1.0, per_length)
}

/// The window of the L1 norm: from the wall to past the fan's resolved part (the fan's
/// front, 2c0/(γ − 1) t = 1.48 m beyond the surface, lies at 2.48 m).
pub const VACUUM_WINDOW: (f64, f64) = (0.0, 1.2);

pub fn vacuum(per_length: usize, split_ratio: f64) -> Result<VacuumResult> {
    let text = vacuum_text(per_length, split_ratio);
    let scenario = Scenario::parse(&text, "vacuum.toml").map_err(|e| anyhow!("{e}"))?;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let e0 = Totals::of(&sim.particles).energy();
    let end = scenario.run.end_time;
    while sim.time < end {
        sim.step(end).map_err(|e| anyhow!("vacuum: {e}"))?;
    }
    let p = &sim.particles;
    let prof: Vec<(f64, f64, f64)> = (0..p.len()).map(|i| (p.x[i], p.rho[i], p.mass[i] / p.rho[i])).collect();
    let exact = |x: f64| hefp_exact::vacuum::expansion(1.0, 1.0, 1.4, (x - 1.0) / end).map_or(f64::NAN, |s| s.rho);
    let l1_rho = l1(&prof, exact, VACUUM_WINDOW.0, VACUUM_WINDOW.1)?;
    let mut profile: Vec<(f64, f64)> = prof.iter().map(|q| (q.0, q.1)).collect();
    profile.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(VacuumResult {
        per_length,
        split_ratio,
        l1_rho,
        energy_drift: (Totals::of(p).energy() - e0) / e0,
        inserted: sim.cloud_counts.inserted,
        removed: sim.cloud_counts.removed,
        profile,
    })
}

/// The library's OFHC copper and Al 6061-T6 (Mie–Grüneisen EOS, Steinberg–Guinan
/// strength; `hefp materials copper`), as the solid verification problems use them.
pub const COPPER: &str = "[[material]]\npreset = \"copper\"\n";
pub const ALUMINIUM: &str = "[[material]]\npreset = \"aluminium_6061\"\n";

/// Linear Us–up Hugoniot of a plate material: ρ0 (kg/m³), c0 (m/s), s.
#[derive(Clone, Copy, Debug)]
pub struct Hugoniot {
    pub rho0: f64,
    pub c0: f64,
    pub s: f64,
}

impl Hugoniot {
    pub const COPPER: Hugoniot = Hugoniot { rho0: 8930.0, c0: 3940.0, s: 1.489 };
    pub const ALUMINIUM: Hugoniot = Hugoniot { rho0: 2703.0, c0: 5240.0, s: 1.40 };

    /// Shock pressure (Pa) at particle velocity `up` (m/s).
    pub fn pressure(&self, up: f64) -> f64 {
        self.rho0 * (self.c0 + self.s * up) * up
    }
}

/// Impedance matching: the particle velocity of the target (at rest) struck by a flyer
/// at `v`, where both Hugoniots give the same pressure (bisection).
pub fn impedance_match(flyer: Hugoniot, target: Hugoniot, v: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, v);
    for _ in 0..200 {
        let up = 0.5 * (lo + hi);
        if target.pressure(up) > flyer.pressure(v - up) {
            hi = up;
        } else {
            lo = up;
        }
    }
    0.5 * (lo + hi)
}

#[derive(Clone, Debug)]
pub struct WaveResult {
    pub per_length: usize,
    /// Measured and exact front speeds (m/s).
    pub speed: f64,
    pub exact: f64,
}

/// Where the velocity component `v` (sorted by x) first crosses `level` going in +x.
fn crossing(profile: &[(f64, f64)], level: f64) -> f64 {
    for w in profile.windows(2) {
        if (w[0].1 - level) * (w[1].1 - level) <= 0.0 && w[0].1 != w[1].1 {
            return w[0].0 + (level - w[0].1) / (w[1].1 - w[0].1) * (w[1].0 - w[0].0);
        }
    }
    f64::NAN
}

/// Elastic waves in a copper slab 50 mm long, 4 rows periodic in y, t = 5 µs.
/// Longitudinal: the slab moves at −1 m/s onto a rigid wall at x = 0; the compression
/// front (half the velocity jump) runs at `c_L = √(c0² + 4G/(3ρ0))`. Shear: the halves
/// move at ±0.5 m/s along y; the two shear fronts run apart at `c_s = √(G/ρ0)`.
pub fn elastic_wave(per_length: usize, shear: bool) -> Result<WaveResult> {
    let s = 0.05 / per_length as f64;
    let end = 5e-6;
    let body = |name, x0, x1, velocity| {
        SlabBody { name, material: "copper", x: [x0, x1], density: 8930.0, pressure: 0.0, velocity }.text(s)
    };
    let bodies = if shear {
        body("left", 0.0, 0.025, [0.0, 0.5]) + &body("right", 0.025, 0.05, [0.0, -0.5])
    } else {
        body("slab", 0.0, 0.05, [-1.0, 0.0])
    };
    let text = slab_text("Elastic wave in a copper slab.", "elastic_wave", end, [0.0, 0.05], ["wall", "free"], s)
        + COPPER
        + &bodies;
    let scenario = Scenario::parse(&text, "elastic_wave.toml").map_err(|e| anyhow!("{e}"))?;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    // The front at half time and at the end: the speed is their difference over the
    // time between, free of where the front formed.
    let mut fronts = Vec::new();
    for stop in [0.5 * end, end] {
        while sim.time < stop {
            sim.step(stop).map_err(|e| anyhow!("elastic wave: {e}"))?;
        }
        let p = &sim.particles;
        let mut prof: Vec<(f64, f64)> = (0..p.len()).map(|i| (p.x[i], if shear { p.vy[i] } else { p.vx[i] })).collect();
        prof.sort_by(|a, b| a.0.total_cmp(&b.0));
        // Shear: the front running into the left half, where v_y crosses 0.25 m/s;
        // longitudinal: where v_x crosses −0.5 m/s.
        fronts.push(if shear { -crossing(&prof, 0.25) } else { crossing(&prof, -0.5) });
    }
    let (rho0, c0, g) = (8930.0f64, 3940.0f64, 47.7e9f64);
    let exact = if shear { (g / rho0).sqrt() } else { (c0 * c0 + 4.0 * g / (3.0 * rho0)).sqrt() };
    Ok(WaveResult { per_length, speed: (fronts[1] - fronts[0]) / (0.5 * end), exact })
}

#[derive(Clone, Debug)]
pub struct ImpactResult {
    pub per_length: usize,
    /// Mean particle velocity (m/s) and pressure (Pa) of the shocked material.
    pub particle_velocity: f64,
    pub pressure: f64,
    /// Particle velocity and pressure of the Hugoniot (hydrodynamic, linear Us–up).
    pub exact_velocity: f64,
    pub exact_pressure: f64,
}

/// Plate impact: a 5 mm copper flyer at 500 m/s onto a 10 mm target at rest, copper
/// (symmetric: the shocked material moves at 250 m/s) or aluminium (impedance
/// matching); planar slab, 4 rows periodic in y, free ends, t = 1 µs. The shocked
/// pressure is the target's Hugoniot's, `ρ0 U_s u_p` with `U_s = c0 + s u_p`. Sampled
/// in the target within 1.5 mm of the impact plane (which moves at u_p).
pub fn plate_impact(per_mm: usize, aluminium_target: bool) -> Result<ImpactResult> {
    let (target, target_text) =
        if aluminium_target { (Hugoniot::ALUMINIUM, ALUMINIUM) } else { (Hugoniot::COPPER, "") };
    let up = impedance_match(Hugoniot::COPPER, target, 500.0);
    let target_name = if aluminium_target { "aluminium_6061" } else { "copper" };
    let s = 1e-3 / per_mm as f64;
    let header = slab_text(
        "Plate impact: a copper flyer at 500 m/s.",
        "plate_impact",
        1e-6,
        [-0.006, 0.012],
        ["free", "free"],
        s,
    );
    let text = format!(
        r#"{header}{COPPER}{target_text}{flyer}{target_body}"#,
        flyer = SlabBody {
            name: "flyer",
            material: "copper",
            x: [-0.005, 0.0],
            density: 8930.0,
            pressure: 0.0,
            velocity: [500.0, 0.0]
        }
        .text(s),
        target_body = SlabBody {
            name: "target",
            material: target_name,
            x: [0.0, 0.01],
            density: target.rho0,
            pressure: 0.0,
            velocity: [0.0, 0.0]
        }
        .text(s),
    );
    let (sim, _) = run_text(&text, "plate_impact.toml")?;
    let p = &sim.particles;
    let plane = up * 1e-6;
    let near: Vec<usize> = (0..p.len()).filter(|&i| p.x[i] > plane && p.x[i] - plane < 1.5e-3).collect();
    let w: f64 = near.iter().map(|&i| p.mass[i]).sum();
    let mean = |f: &dyn Fn(usize) -> f64| near.iter().map(|&i| p.mass[i] * f(i)).sum::<f64>() / w;
    Ok(ImpactResult {
        per_length: per_mm,
        particle_velocity: mean(&|i| p.vx[i]),
        pressure: mean(&|i| p.p[i]),
        exact_velocity: up,
        exact_pressure: target.pressure(up),
    })
}
