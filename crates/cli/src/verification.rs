//! Verification problems with exact answers (spec §7): each builds its scenario from a
//! TOML template at a given resolution, runs it, and measures its errors against the
//! project's own exact solutions (`hefp-exact`). The test suite runs them coarse; `hefp
//! verify` runs them finer and writes a report with profile plots and convergence.

use anyhow::{anyhow, Result};
use hefp_core::diagnostics::Totals;
use hefp_core::{Particles, Simulation};
use hefp_exact::noh::{noh, noh_shock_radius};
use hefp_exact::riemann::{Primitive, RiemannSolution};
use hefp_exact::sedov::Sedov;
use hefp_scenario::Scenario;

/// Runs a scenario text to its end time.
pub fn run_text(text: &str, name: &str) -> Result<(Simulation, f64)> {
    let scenario = Scenario::parse(text, name).map_err(|e| anyhow!("{e}"))?;
    let end = scenario.run.end_time;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    run_steps(&mut sim, end).map_err(|e| anyhow!("{name}: {e}"))?;
    Ok((sim, end))
}

/// Steps a simulation until it reaches `t` (s), landing on it exactly.
pub fn run_steps(sim: &mut Simulation, t: f64) -> Result<()> {
    while sim.time < t {
        sim.step(t).map_err(|e| anyhow!("t = {:.4e} s: {e}", sim.time))?;
    }
    Ok(())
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
    bisect(|up| target.pressure(up) - flyer.pressure(v - up), 0.0, v)
}

/// The root of `f`, negative at `lo` and positive at `hi`, by 200 bisections.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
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
        // One piece moving both ways: the right half is bonded to the left.
        body("left", 0.0, 0.025, [0.0, 0.5]) + &body("right", 0.025, 0.05, [0.0, -0.5]) + "part_of = \"left\"\n"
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

/// A stiff solid struck: PySPH's Taylor-bar steel (`bench/peer/taylor_bar.toml`: its
/// Mie–Grüneisen EOS with `S = 1800` as a polynomial EOS, no strength), a 5 mm flyer at
/// 400 m/s onto a 10 mm target at rest, planar slab, 4 rows periodic in y, free ends,
/// for 60 ns, at the default Courant number. Struck at u_p = 200 m/s its sound speed
/// rises from 3.6 to about 80 km/s. Sampled as [`plate_impact`] is; the exact state is
/// the EOS's own Hugoniot ([`polynomial_hugoniot`]). An error if the step collapsed.
pub fn stiff_impact(per_mm: usize) -> Result<StiffImpactResult> {
    let s = 1e-3 / per_mm as f64;
    let end = 60e-9;
    let header =
        slab_text("A stiff steel struck at 400 m/s.", "stiff_impact", end, [-0.006, 0.012], ["free", "free"], s);
    let steel = STIFF_STEEL;
    let body = |name, x, vx| {
        SlabBody { name, material: "pysph_steel", x, density: steel.rho0, pressure: 0.0, velocity: [vx, 0.0] }.text(s)
    };
    let material = format!(
        "[[material]]\nname = \"pysph_steel\"\neos = {{ type = \"polynomial\", rho0 = {}, k1 = {:e}, k2 = {:e}, k3 = {:e}, gamma0 = {} }}\n",
        steel.rho0, steel.k1, steel.k2, steel.k3, steel.gamma0
    );
    let text = format!("{header}{material}{}{}", body("flyer", [-0.005, 0.0], 400.0), body("target", [0.0, 0.01], 0.0));
    let (sim, _) = run_text(&text, "stiff_impact.toml")?;
    let up = 200.0;
    let x = polynomial_hugoniot(&steel, up);
    let p = &sim.particles;
    let plane = up * end;
    let near: Vec<usize> = (0..p.len()).filter(|&i| p.x[i] > plane && p.x[i] - plane < 1.5e-3).collect();
    let w: f64 = near.iter().map(|&i| p.mass[i]).sum();
    let mean = |f: &dyn Fn(usize) -> f64| near.iter().map(|&i| p.mass[i] * f(i)).sum::<f64>() / w;
    let rho = steel.rho0 / (1.0 - x);
    let e = 0.5 * up * up;
    let result = ImpactResult {
        per_length: per_mm,
        particle_velocity: mean(&|i| p.vx[i]),
        pressure: mean(&|i| p.p[i]),
        exact_velocity: up,
        exact_pressure: steel.rho0 * up * up / x,
    };
    let courant = end * steel.sound_speed(rho, e) / (sim.numerics.cfl * s);
    Ok(StiffImpactResult { impact: result, steps: sim.step, courant_steps: courant })
}

#[derive(Clone, Debug)]
pub struct StiffImpactResult {
    pub impact: ImpactResult,
    /// Steps the run took, and the steps the shocked state's Courant limit
    /// `C s/c_H` needs over the run (`c_H` its sound speed on the Hugoniot).
    pub steps: u64,
    pub courant_steps: f64,
}

/// PySPH's Taylor-bar steel as a polynomial EOS (`bench/peer/taylor_bar.toml`).
pub const STIFF_STEEL: hefp_core::eos::polynomial::Coefficients = hefp_core::eos::polynomial::Coefficients {
    rho0: 7850.0,
    k1: 1.03438665e11,
    k2: 3.72285582008175e14,
    k3: 1.0050867270174382e18,
    gamma0: 1.81,
};

/// The compression `x = 1 − ρ0/ρ` behind a shock that sets a polynomial-EOS solid at
/// rest moving at `up` (m/s): mass `x = u_p/U_s`, momentum `p = ρ0 U_s u_p = ρ0 u_p²/x`
/// and energy `E = u_p²/2` with `p = k1 x + k2 x² + k3 x³ + γ0 ρ0 E`, by bisection.
pub fn polynomial_hugoniot(c: &hefp_core::eos::polynomial::Coefficients, up: f64) -> f64 {
    bisect(|x| c.pressure(c.rho0 / (1.0 - x), 0.5 * up * up) - c.rho0 * up * up / x, 1e-12, 0.5)
}

#[derive(Clone, Debug)]
pub struct SpallResult {
    pub per_mm: usize,
    /// Free-surface velocity of the target's rear: its peak and the first minimum after
    /// it (m/s), and the record (s, m/s).
    pub peak: f64,
    pub pullback_minimum: f64,
    pub record: Vec<(f64, f64)>,
    /// `σ_sp = ½ ρ0 c_b Δu_fs` (Pa).
    pub spall_strength: f64,
    /// Depth below the rear surface, in the initial state, of the most cracked
    /// particle, and where theory puts the spall plane (the flyer's thickness, for a
    /// symmetric impact) (m).
    pub spall_depth: f64,
    pub theory_depth: f64,
    /// Largest porosity ρ V_C reached.
    pub max_porosity: f64,
    /// The fragments at the end, heaviest first.
    pub fragments: Vec<hefp_core::fragments::Fragment>,
}

/// A material of the spall problem: its name in `toml` (a `[[material]]` table: the
/// library's, or a variant being calibrated), reference density (kg/m³), bulk sound
/// speed c_b (m/s) and the flyer's speed (m/s).
#[derive(Clone, Copy, Debug)]
pub struct SpallMaterial<'a> {
    pub name: &'a str,
    pub toml: &'a str,
    pub rho0: f64,
    pub bulk_sound_speed: f64,
    pub flyer_speed: f64,
}

/// Spall in a symmetric flyer-plate impact: a 2 mm flyer onto a 4 mm target of the same
/// material, planar slab, free ends, 3 µs. The release waves from the flyer's back and
/// from the target's free rear meet 2 mm inside the target's rear face, and the tension
/// there opens cracks; the rear surface's velocity rises to the flyer's, then pulls
/// back by Δu_fs when the spall relieves the tension.
pub fn spall(per_mm: usize, m: SpallMaterial) -> Result<SpallResult> {
    let (flyer, target, speed, end) = (0.002, 0.004, m.flyer_speed, 3e-6);
    let s = 1e-3 / per_mm as f64;
    let header = slab_text("Spall: a flyer plate impact.", "spall", end, [-0.004, 0.008], ["free", "free"], s);
    let body = |name, x: [f64; 2], u| {
        SlabBody { name, material: m.name, x, density: m.rho0, pressure: 0.0, velocity: [u, 0.0] }.text(s)
    };
    let text =
        format!("{header}{}{}{}", m.toml, body("flyer", [-flyer, 0.0], speed), body("target", [0.0, target], 0.0));
    let scenario = Scenario::parse(&text, "spall.toml").map_err(|e| anyhow!("{e}"))?;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    // The rear surface: the target's last column of particles; and where each
    // particle started (the spall plane is a material plane).
    let (rear, start, rear_x0) = {
        let p = &sim.particles;
        let xmax = p.x.iter().cloned().fold(f64::MIN, f64::max);
        let rear: Vec<u64> = (0..p.len()).filter(|&i| p.x[i] > xmax - 0.5 * s).map(|i| p.id[i]).collect();
        let start: std::collections::HashMap<u64, f64> = (0..p.len()).map(|i| (p.id[i], p.x[i])).collect();
        (rear, start, xmax)
    };
    let mut record = Vec::new();
    let samples = 300;
    for k in 1..=samples {
        let stop = end * k as f64 / samples as f64;
        while sim.time < stop {
            sim.step(stop).map_err(|e| anyhow!("spall: {e}"))?;
        }
        let p = &sim.particles;
        let on_rear: Vec<usize> = (0..p.len()).filter(|&i| rear.contains(&p.id[i])).collect();
        let u = on_rear.iter().map(|&i| p.vx[i]).sum::<f64>() / on_rear.len().max(1) as f64;
        record.push((sim.time, u));
    }
    let (k_peak, peak) =
        record.iter().enumerate().fold((0, f64::MIN), |b, (k, r)| if r.1 > b.1 { (k, r.1) } else { b });
    // The pull-back: the lowest velocity after the peak before the spall signal lifts
    // the surface again (by more than 5 % of the peak; smaller ripples are the
    // elastic–plastic ringing of the release).
    let mut pullback_minimum = peak;
    for &(_, u) in &record[k_peak..] {
        if u > pullback_minimum + 0.05 * peak {
            break;
        }
        pullback_minimum = pullback_minimum.min(u);
    }
    let p = &sim.particles;
    let (i_max, porosity) =
        (0..p.len()).map(|i| (i, p.rho[i] * p.crack[i])).fold((0, 0.0), |b, (i, v)| if v > b.1 { (i, v) } else { b });
    let (rho0, cb) = (m.rho0, m.bulk_sound_speed);
    Ok(SpallResult {
        per_mm,
        peak,
        pullback_minimum,
        record,
        spall_strength: 0.5 * rho0 * cb * (peak - pullback_minimum),
        spall_depth: rear_x0 - start.get(&p.id[i_max]).copied().unwrap_or(f64::NAN),
        theory_depth: flyer,
        max_porosity: porosity,
        fragments: sim.fragments(),
    })
}

/// The spall problem's materials with the range of measured spall strengths
/// (shared/data/experiments.md, Pa) that their crack parameters are calibrated to. The
/// seed's copper viscosity is left out: at 300 K it holds 2.4 GPa of tension (well
/// above the measured range) and stops the Taylor anvil 2 mm long.
pub const SPALL: [(SpallMaterial<'static>, [f64; 2]); 4] = [
    (
        SpallMaterial {
            name: "copper",
            toml: "[[material]]\npreset = \"copper\"\nviscosity = { eta0 = 0.0, t0 = 0.0 }\n",
            rho0: 8930.0,
            bulk_sound_speed: 3940.0,
            flyer_speed: 300.0,
        },
        [1.2e9, 1.6e9],
    ),
    (
        SpallMaterial {
            name: "aluminium_6061",
            toml: ALUMINIUM,
            rho0: 2703.0,
            bulk_sound_speed: 5240.0,
            flyer_speed: 500.0,
        },
        [1.0e9, 1.5e9],
    ),
    (
        SpallMaterial {
            name: "iron",
            toml: "[[material]]\npreset = \"iron\"\n",
            rho0: 7870.0,
            bulk_sound_speed: 3574.0,
            flyer_speed: 400.0,
        },
        [1.5e9, 2.5e9],
    ),
    (
        SpallMaterial {
            name: "tantalum",
            toml: "[[material]]\npreset = \"tantalum\"\n",
            rho0: 16690.0,
            bulk_sound_speed: 3410.0,
            flyer_speed: 500.0,
        },
        [4.0e9, 7.0e9],
    ),
];

#[derive(Clone, Debug)]
pub struct ObjectivityResult {
    pub across: usize,
    /// Angle the spinning disk turned through (rad).
    pub angle: f64,
    /// Σ m S:S of the spinning disk over that of its resting twin, minus one.
    pub invariant_change: f64,
    /// RMS difference of the spinning disk's deviators from the resting twin's rotated
    /// by the angle, relative to the twin's RMS deviator; and the same unrotated (what a
    /// rate without the Jaumann terms would give).
    pub component_error: f64,
    pub unrotated_error: f64,
    /// Σ m S:S of the resting twin at the end over its start: the scheme's own decay of
    /// the residual stress, which the comparison with the twin takes out.
    pub resting_decay: f64,
}

/// Objectivity: two elastic disks (radius 10 mm, `across` particles across the radius)
/// carrying the same self-equilibrated deviator, one at rest and one spun as a rigid
/// body through `angle`. The deviator, in polar components, is
/// `S_rr = A (1 − q)³`, `S_θθ = A (1 − q)² (1 − 7q)`, `S_qq = −(S_rr + S_θθ)`,
/// `q = r²/r0²`, zero beyond r0 = 0.8 R, with zero pressure: `σ_θθ = d(r σ_rr)/dr`, so
/// the disk is in equilibrium and the jagged rim of the lattice carries no stress.
/// A = 0.2 G; the rim moves at 40 m/s, and the centrifugal stress it needs, about
/// `0.4 ρ v²`, is 0.3 % of A. The scheme is invariant under rotations of the cloud, so
/// the spinning disk's deviator must be the resting one's turned with the body,
/// `S(t) = R S_rest(t) Rᵀ`: comparing with the twin takes out the scheme's slow decay of
/// a residual stress (first order in the stencil's third derivatives). The material
/// (ρ0 = 1000 kg/m³, c0 = 1 km/s, G = 1 GPa, never yielding) makes the run short.
pub fn objectivity(across: usize, angle: f64) -> Result<ObjectivityResult> {
    let (radius, rho0, c0, g) = (0.01f64, 1000.0f64, 1000.0f64, 1e9f64);
    let (a, rim_speed, r0) = (0.2 * g, 40.0, 0.8 * radius);
    let omega = rim_speed / radius;
    let end = angle / omega;
    let s = radius / across as f64;
    let ss = |t: [f64; 4]| t[0] * t[0] + t[1] * t[1] + 2.0 * t[2] * t[2] + t[3] * t[3];
    let deviator = |p: &hefp_core::particles::Particles, i: usize| [p.sxx[i], p.syy[i], p.sxy[i], p.sqq[i]];
    let invariant =
        |p: &hefp_core::particles::Particles| (0..p.len()).map(|i| p.mass[i] * ss(deviator(p, i))).sum::<f64>();
    // The disk, run to the end; and its Σ m S:S at the start.
    let build = |spin: f64| -> Result<(Simulation, f64)> {
        let text = format!(
            r#"# Objectivity: a disk with a residual deviator, in rigid rotation or at rest.
[run]
name = "objectivity"
geometry = "planar"
end_time = {end}
[[material]]
name = "elastic"
eos = {{ type = "mie_gruneisen", rho0 = {rho0}, c0 = {c0}, s = 0.0, gamma0 = 0.0 }}
strength = {{ type = "elastic_plastic", shear_modulus = {g}, yield_stress = 1e15 }}
[[body]]
name = "disk"
material = "elastic"
shape = {{ type = "disk", center = [0.0, 0.0], radius = {radius} }}
lattice = {{ type = "hexagonal", spacing = {s} }}
state = {{ density = {rho0}, pressure = 0.0, velocity = {{ gradient = [[0.0, {w}], [{spin}, 0.0]], center = [0.0, 0.0] }} }}
"#,
            w = -spin
        );
        let scenario = Scenario::parse(&text, "objectivity.toml").map_err(|e| anyhow!("{e}"))?;
        let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
        let p = &mut sim.particles;
        for i in 0..p.len() {
            let (x, y) = (p.x[i], p.y[i]);
            let q = ((x * x + y * y) / (r0 * r0)).min(1.0);
            let (srr, stt) = (a * (1.0 - q).powi(3), a * (1.0 - q).powi(2) * (1.0 - 7.0 * q));
            let (sn, c) = y.atan2(x).sin_cos();
            (p.sxx[i], p.syy[i], p.sxy[i], p.sqq[i]) =
                (srr * c * c + stt * sn * sn, srr * sn * sn + stt * c * c, (srr - stt) * c * sn, -(srr + stt));
        }
        let start = invariant(&sim.particles);
        while sim.time < end {
            sim.step(end).map_err(|e| anyhow!("objectivity: {e}"))?;
        }
        Ok((sim, start))
    };
    let ((rest, start), (spun, _)) = (build(0.0)?, build(omega)?);
    let (pr, ps) = (&rest.particles, &spun.particles);
    // The same particle in both disks, matched by id (each run keeps its own order).
    let by_id = |p: &Particles| {
        let mut k: Vec<usize> = (0..p.len()).collect();
        k.sort_by_key(|&i| p.id[i]);
        k
    };
    let (kr, ks) = (by_id(pr), by_id(ps));
    if pr.len() != ps.len() || kr.iter().zip(&ks).any(|(&a, &b)| pr.id[a] != ps.id[b]) {
        return Err(anyhow!("objectivity: the two disks' particles differ ({} and {})", pr.len(), ps.len()));
    }
    let turned = omega * spun.time;
    let (c, sn) = (turned.cos(), turned.sin());
    let (mut e_rot, mut e_fixed, mut norm) = (0.0, 0.0, 0.0);
    for (&i, &j) in kr.iter().zip(&ks) {
        let r = deviator(pr, i);
        // R S Rᵀ in the plane; the out-of-plane component is unchanged.
        let rot = [
            c * c * r[0] - 2.0 * c * sn * r[2] + sn * sn * r[1],
            sn * sn * r[0] + 2.0 * c * sn * r[2] + c * c * r[1],
            c * sn * (r[0] - r[1]) + (c * c - sn * sn) * r[2],
            r[3],
        ];
        let now = deviator(ps, j);
        let m = pr.mass[i];
        e_rot += m * ss(std::array::from_fn(|k| now[k] - rot[k]));
        e_fixed += m * ss(std::array::from_fn(|k| now[k] - r[k]));
        norm += m * ss(r);
    }
    Ok(ObjectivityResult {
        across,
        angle: turned,
        invariant_change: invariant(ps) / invariant(pr) - 1.0,
        component_error: (e_rot / norm).sqrt(),
        unrotated_error: (e_fixed / norm).sqrt(),
        resting_decay: invariant(pr) / start,
    })
}

#[derive(Clone, Debug)]
pub struct SplitWaveResult {
    pub per_length: usize,
    /// Longitudinal stress σ_x = p − S_xx of the elastic precursor's plateau (Pa): the
    /// simulated one, the exact one (the Mie–Grüneisen EOS at the yield strain) and the
    /// linear-elastic `(1 − ν)/(1 − 2ν) Y`.
    pub hel: f64,
    pub hel_exact: f64,
    pub hel_linear: f64,
    /// Plastic wave speed relative to the unshocked material (m/s): simulated and from
    /// the Rankine–Hugoniot jump out of the precursor's state.
    pub plastic_speed: f64,
    pub plastic_speed_exact: f64,
    /// Elastic precursor speed (m/s), simulated and `c_L`.
    pub elastic_speed: f64,
    pub elastic_speed_exact: f64,
}

/// Elastic–plastic wave splitting in uniaxial strain: aluminium 6061 (its Mie–Grüneisen
/// EOS) as an elastic–perfectly plastic solid, G = 27.6 GPa, Y = 0.29 GPa, a 50 mm slab
/// at 200 m/s onto a rigid wall, fronts measured at 2 and 5 µs. In the frame of the
/// unshocked material the wall is a piston at 200 m/s; the precursor carries the state
/// at the yield strain (`−ln(1 − x) = Y/(2G)`, `σ = p(x) + 2Y/3`), the plastic shock
/// takes it to the piston's velocity on the plastic Hugoniot `σ = p(ρ, e) + 2Y/3`.
pub fn split_wave(per_length: usize) -> Result<SplitWaveResult> {
    let (rho0, c0, s_us, gamma0, g, y, u) = (2703.0f64, 5240.0f64, 1.40f64, 1.97f64, 27.6e9f64, 0.29e9f64, 200.0f64);
    let s = 0.05 / per_length as f64;
    let material = format!(
        "[[material]]\nname = \"al\"\neos = {{ type = \"mie_gruneisen\", rho0 = {rho0}, c0 = {c0}, s = {s_us}, gamma0 = {gamma0} }}\nstrength = {{ type = \"elastic_plastic\", shear_modulus = {g}, yield_stress = {y} }}\n"
    );
    let text = slab_text("Elastic–plastic wave splitting.", "split_wave", 5e-6, [0.0, 0.05], ["wall", "free"], s)
        + &material
        + &SlabBody { name: "slab", material: "al", x: [0.0, 0.05], density: rho0, pressure: 0.0, velocity: [-u, 0.0] }
            .text(s);
    let scenario = Scenario::parse(&text, "split_wave.toml").map_err(|e| anyhow!("{e}"))?;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let eos = hefp_core::eos::Eos::MieGruneisen { rho0, c0, s: s_us, gamma0 };
    // The exact states. Precursor: yield strain, energy of the elastic shock.
    let x1 = 1.0 - (-y / (2.0 * g)).exp();
    let rho1 = rho0 / (1.0 - x1);
    let sigma_at = |rho: f64, e: f64| eos.pressure(rho, e) + 2.0 * y / 3.0;
    // e1 = ½ σ1 (1/ρ0 − 1/ρ1): iterate (σ1 barely depends on e1).
    let mut e1 = 0.0;
    for _ in 0..20 {
        e1 = 0.5 * sigma_at(rho1, e1) * (1.0 / rho0 - 1.0 / rho1);
    }
    let sigma1 = sigma_at(rho1, e1);
    let m1 = (sigma1 / (1.0 / rho0 - 1.0 / rho1)).sqrt();
    let (elastic_exact, u1) = (m1 / rho0, m1 * (1.0 / rho0 - 1.0 / rho1));
    // Plastic shock from state 1 to the piston's velocity: bisect on ρ2.
    let jump = |rho2: f64| {
        let dv = 1.0 / rho1 - 1.0 / rho2;
        let mut e2 = e1;
        for _ in 0..50 {
            e2 = e1 + 0.5 * (sigma1 + sigma_at(rho2, e2)) * dv;
        }
        let m = ((sigma_at(rho2, e2) - sigma1) / dv).sqrt();
        (u1 + m * dv, u1 + m / rho1)
    };
    let (_, plastic_exact) = jump(bisect(|rho2| jump(rho2).0 - u, rho1 * (1.0 + 1e-9), 2.0 * rho0));
    let sigma2 = sigma1 + rho1 * (plastic_exact - u1) * (u - u1);
    // The fronts at two times; speeds in the frame of the unshocked material (+u).
    let (mut fronts, mut plateau) = (Vec::new(), 0.0);
    for stop in [2e-6, 5e-6] {
        while sim.time < stop {
            sim.step(stop).map_err(|e| anyhow!("split wave: {e}"))?;
        }
        let p = &sim.particles;
        let mut prof: Vec<(f64, f64)> = (0..p.len()).map(|i| (p.x[i], p.p[i] - p.sxx[i])).collect();
        prof.sort_by(|a, b| a.0.total_cmp(&b.0));
        let plastic = crossing(&prof, 0.5 * (sigma1 + sigma2));
        let elastic = crossing(&prof, 0.5 * sigma1);
        // The plateau between them, a millimetre clear of each front.
        let mut between: Vec<f64> =
            prof.iter().filter(|q| q.0 > plastic + 1e-3 && q.0 < elastic - 1e-3).map(|q| q.1).collect();
        between.sort_by(f64::total_cmp);
        plateau = between.get(between.len() / 2).copied().unwrap_or(f64::NAN);
        fronts.push((plastic, elastic));
    }
    let dt = 3e-6;
    let nu = (3.0 * rho0 * c0 * c0 - 2.0 * g) / (2.0 * (3.0 * rho0 * c0 * c0 + g));
    Ok(SplitWaveResult {
        per_length,
        hel: plateau,
        hel_exact: sigma1,
        hel_linear: (1.0 - nu) / (1.0 - 2.0 * nu) * y,
        plastic_speed: (fronts[1].0 - fronts[0].0) / dt + u,
        plastic_speed_exact: plastic_exact,
        elastic_speed: (fronts[1].1 - fronts[0].1) / dt + u,
        elastic_speed_exact: elastic_exact,
    })
}

#[derive(Clone, Debug)]
pub struct TaylorResult {
    /// Particles across the rod's radius.
    pub across: usize,
    /// Final length and foot radius (m): the outermost particle centres plus half a
    /// spacing.
    pub final_length: f64,
    pub foot_radius: f64,
    /// Fastest particle at the end (m/s): the rod has come to rest when this is small.
    pub residual_speed: f64,
    pub steps: u64,
}

/// The gallery's Taylor anvil (Johnson & Cook's copper at 190 m/s) at `across`
/// particles across the radius (12 in the gallery; a multiple of 3 so that the 25.4 mm
/// length is whole rows).
pub const TAYLOR_ANVIL: &str = include_str!("../../../scenarios/gallery/taylor_anvil.toml");

/// The Wilkins & Guinan geometry of experiments.md's code benchmark: 32.4 × 6.4 mm at
/// 227 m/s, bilinear copper (E 117 GPa, ν 0.35, Y0 0.4 GPa, E_t 0.1 GPa: a plastic
/// modulus E E_t/(E − E_t), written as Steinberg–Guinan with n = 1 and no pressure or
/// temperature terms), a linear EOS with K = E/(3(1 − 2ν)); reference simulations end
/// at 21.4–21.5 mm with a foot radius of 7.0–7.1 mm.
pub const TAYLOR_BENCHMARK: &str = r#"# Taylor anvil code benchmark (Wilkins & Guinan geometry, bilinear copper).
[run]
name = "taylor_benchmark"
geometry = "axisymmetric"
end_time = 120e-6
[domain]
min = [0.0, 0.0]
max = [0.03, 0.04]
xmin = "axis"
xmax = "free"
ymin = "wall"
ymax = "free"
[[material]]
name = "bilinear_copper"
eos = { type = "mie_gruneisen", rho0 = 8930.0, c0 = 3815.5, s = 0.0, gamma0 = 0.0 }
strength = { type = "steinberg_guinan", shear_modulus = 43.333e9, yield_stress = 0.4e9, max_yield_stress = 100e9, beta = 0.25025, n = 1.0, pressure_coefficient = 0.0, temperature_coefficient = 0.0, melt_temperature = 1e9, gamma0 = 2.0, melt_a = 1.5 }
specific_heat = 385.0
[[body]]
name = "rod"
material = "bilinear_copper"
shape = { type = "rectangle", min = [0.0, 0.0], max = [0.0032, 0.0324] }
lattice = { type = "square", spacing = 0.0004 }
state = { density = 8930.0, pressure = 0.0, velocity = [0.0, -227.0] }
"#;

/// Runs a Taylor anvil scenario (`text`, whose lattice line reads `spacing = {base}`)
/// at `across` particles across the rod's `radius` (m).
pub fn taylor(text: &str, base: &str, radius: f64, across: usize) -> Result<TaylorResult> {
    let s = radius / across as f64;
    let line = format!("spacing = {base}");
    if !text.contains(&line) {
        return Err(anyhow!("the Taylor scenario has no `{line}` to set the resolution with"));
    }
    let text = text.replacen(&line, &format!("spacing = {s}"), 1);
    let (sim, _) = run_text(&text, "taylor.toml")?;
    let p = &sim.particles;
    let top = p.y.iter().cloned().fold(f64::MIN, f64::max);
    let foot = (0..p.len()).filter(|&i| p.y[i] < 1.5 * s).map(|i| p.x[i]).fold(f64::MIN, f64::max);
    let fastest = (0..p.len()).map(|i| p.vx[i].hypot(p.vy[i])).fold(0.0, f64::max);
    Ok(TaylorResult {
        across,
        final_length: top + 0.5 * s,
        foot_radius: foot + 0.5 * s,
        residual_speed: fastest,
        steps: sim.step,
    })
}

/// The tensile rod of `scenarios/examples/tensile_rod.toml` (copper, 2 mm radius,
/// 20 mm, stretched at 4 × 10⁴ /s), whose lattice line reads `spacing = 0.0002`.
pub const TENSILE_ROD: &str = include_str!("../../../scenarios/examples/tensile_rod.toml");

#[derive(Clone, Debug)]
pub struct TensileRodResult {
    /// Lattice spacing (m) and the particles across the rod's radius.
    pub spacing: f64,
    pub across: usize,
    /// Last sample (s) at which the rod was one piece with every particle it started
    /// with (none merged: no clumping), and its length then (m).
    pub whole_until: f64,
    pub length_whole: f64,
    /// First sample (s) with two pieces of at least 40 % of the mass each; NaN if it
    /// never parted.
    pub parted_at: f64,
    /// At that sample, the mass share of the two largest pieces; 5 µs later, the axial
    /// position of the most porous particle (m), and its porosity ρ V_C, plastic strain
    /// and ductile damage.
    pub mass_in_two: f64,
    pub break_z: f64,
    pub break_porosity: f64,
    pub break_plastic_strain: f64,
    pub break_damage: f64,
    /// At the last sample before parting: the neck's radius (the smallest, over slices
    /// one initial spacing thick, of the outermost particle's radius; m) and how many
    /// particles had cracked through (ρ V_C ≥ 0.1).
    pub neck_radius: f64,
    pub cracked_before: usize,
    pub steps: u64,
}

/// Runs the tensile rod at lattice spacing `s` (m) with the copper preset, or without
/// its ductile nucleation (`nucleation = false`: the cracks then open by the mean
/// tension alone), sampling every 2.5 µs until it has parted and 5 µs more, or `end`.
pub fn tensile_rod(s: f64, nucleation: bool, end: f64) -> Result<TensileRodResult> {
    let line = "spacing = 0.0002";
    if !TENSILE_ROD.contains(line) {
        return Err(anyhow!("the tensile rod scenario has no `{line}` to set the resolution with"));
    }
    let mut text = TENSILE_ROD.replacen(line, &format!("spacing = {s}"), 1);
    if !nucleation {
        // The preset's own crack parameters, written out without its nucleation.
        let mat = "preset = \"copper\"\n";
        let c = hefp_core::material::preset("copper")
            .and_then(|p| p.cracks)
            .ok_or_else(|| anyhow!("the copper preset has no cracks to take the nucleation from"))?;
        if !text.contains(mat) {
            return Err(anyhow!("the tensile rod scenario has no `{}` to replace the cracks of", mat.trim()));
        }
        let degradation = match c.degradation {
            hefp_core::damage::Degradation::Hyperbolic => "hyperbolic",
            hefp_core::damage::Degradation::Exponential => "exponential",
        };
        let cracks = format!(
            "cracks = {{ k = {:e}, sigma0 = {:e}, vc0 = {:e}, vc1 = {:e}, degradation = \"{degradation}\" }}\n",
            c.k, c.sigma0, c.vc0, c.vc1
        );
        text = text.replacen(mat, &format!("{mat}{cracks}"), 1);
    }
    let scenario = Scenario::parse(&text, "tensile_rod.toml").map_err(|e| anyhow!("{e}"))?;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let n0 = sim.particles.len();
    let total = sim.particles.total_mass();
    let porosity = |p: &Particles, i: usize| p.rho[i] * p.crack[i];
    let mut r = TensileRodResult {
        spacing: s,
        across: (0.002 / s).round() as usize,
        whole_until: 0.0,
        length_whole: 0.0,
        parted_at: f64::NAN,
        mass_in_two: 0.0,
        break_z: f64::NAN,
        break_porosity: 0.0,
        break_plastic_strain: 0.0,
        break_damage: 0.0,
        neck_radius: f64::NAN,
        cracked_before: 0,
        steps: 0,
    };
    let mut stop = end;
    let mut k = 1;
    while sim.time < stop {
        let t = (2.5e-6 * k as f64).min(stop);
        k += 1;
        run_steps(&mut sim, t)?;
        let p = &sim.particles;
        let pieces = sim.fragments();
        let share = |j: usize| pieces.get(j).map_or(0.0, |f| f.mass / total);
        if pieces.len() == 1 && p.len() == n0 && r.parted_at.is_nan() {
            r.whole_until = t;
            let (lo, hi) = p.y.iter().fold((f64::MAX, f64::MIN), |(a, b), &y| (a.min(y), b.max(y)));
            r.length_whole = hi - lo + s;
        }
        if r.parted_at.is_nan() && share(1) >= 0.4 {
            r.parted_at = t;
            r.mass_in_two = share(0) + share(1);
            stop = (t + 5e-6).min(end);
        } else if r.parted_at.is_nan() {
            r.cracked_before =
                (0..p.len()).filter(|&i| porosity(p, i) >= hefp_core::fragments::CRACKED_THROUGH).count();
            r.neck_radius = neck_radius(p, s);
        }
    }
    let p = &sim.particles;
    let i = (0..p.len()).fold(0, |b, i| if porosity(p, i) > porosity(p, b) { i } else { b });
    (r.break_z, r.break_porosity) = (p.y[i], porosity(p, i));
    (r.break_plastic_strain, r.break_damage) = (p.eps_p[i], p.ductile[i]);
    r.steps = sim.step;
    Ok(r)
}

/// The smallest, over slices `s` thick along the axis that hold a particle, of the
/// outermost particle's radius (m), over the middle third of the particles' extent.
fn neck_radius(p: &Particles, s: f64) -> f64 {
    let (lo, hi) = p.y.iter().fold((f64::MAX, f64::MIN), |(a, b), &y| (a.min(y), b.max(y)));
    let (a, b) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
    let slices = ((b - a) / s).ceil().max(1.0) as usize;
    let mut outer = vec![0.0f64; slices];
    for i in 0..p.len() {
        if p.y[i] >= a && p.y[i] < b {
            let k = (((p.y[i] - a) / s) as usize).min(slices - 1);
            outer[k] = outer[k].max(p.x[i]);
        }
    }
    // A slice the stretched lattice's rows skip is a gap between rows, not a neck.
    outer.into_iter().filter(|&r| r > 0.0).fold(f64::MAX, f64::min) + 0.5 * s
}

/// The symmetric oblique collision of `scenarios/examples/jetting.toml` (copper plate at
/// β = 45°, V = 1.5 km/s normal to itself, 2 mm thick, 40 mm long), whose lattice line
/// reads `spacing = 0.00025`. [`jetting`] restates β, V and the length for the theory:
/// change them together.
pub const JETTING: &str = include_str!("../../../scenarios/examples/jetting.toml");

#[derive(Clone, Debug)]
pub struct JettingResult {
    pub spacing: f64,
    /// Steady theory (Birkhoff et al. 1948): collision point speed V/sin β, jet speed
    /// V/sin β + V/tan β (m/s), and the jet's share of the mass that has collided,
    /// (1 − cos β)/2.
    pub collision_speed: f64,
    pub jet_speed_exact: f64,
    pub jet_share_exact: f64,
    /// Measured at the end: the jet is the copper running ahead of the collision point
    /// (v_x above V/sin β); its mass-mean v_x (m/s), its mass over the mass that has
    /// collided (the plate's length V t / tan β of its 40 mm), its median temperature
    /// (K), and the largest temperature anywhere.
    pub jet_speed: f64,
    pub jet_share: f64,
    pub jet_temperature: f64,
    pub hottest: f64,
    /// Mass-mean temperature of the rest of the plate (K).
    pub rest_temperature: f64,
}

/// Runs the symmetric oblique collision at lattice spacing `s` (m) to its end time.
pub fn jetting(s: f64) -> Result<JettingResult> {
    let line = "spacing = 0.00025";
    if !JETTING.contains(line) {
        return Err(anyhow!("the jetting scenario has no `{line}` to set the resolution with"));
    }
    let text = JETTING.replacen(line, &format!("spacing = {s}"), 1);
    let (sim, t) = run_text(&text, "jetting.toml")?;
    let (beta, v, length) = (45f64.to_radians(), 1500.0, 0.04);
    let vc = v / beta.sin();
    let v1 = v / beta.tan();
    let p = &sim.particles;
    let total = p.total_mass();
    let jet: Vec<usize> = (0..p.len()).filter(|&i| p.vx[i] > vc).collect();
    let jet_mass: f64 = jet.iter().map(|&i| p.mass[i]).sum();
    let jet_momentum: f64 = jet.iter().map(|&i| p.mass[i] * p.vx[i]).sum();
    let mut temps: Vec<f64> = jet.iter().map(|&i| p.temperature[i]).collect();
    temps.sort_by(f64::total_cmp);
    let rest: Vec<usize> = (0..p.len()).filter(|&i| p.vx[i] <= vc).collect();
    let rest_mass: f64 = rest.iter().map(|&i| p.mass[i]).sum();
    Ok(JettingResult {
        spacing: s,
        collision_speed: vc,
        jet_speed_exact: vc + v1,
        jet_share_exact: 0.5 * (1.0 - beta.cos()),
        jet_speed: if jet.is_empty() { 0.0 } else { jet_momentum / jet_mass },
        jet_share: jet_mass / (total * (v1 * t / length).min(1.0)),
        jet_temperature: temps.get(temps.len() / 2).copied().unwrap_or(f64::NAN),
        hottest: p.temperature.iter().cloned().fold(0.0, f64::max),
        rest_temperature: rest.iter().map(|&i| p.mass[i] * p.temperature[i]).sum::<f64>() / rest_mass,
    })
}

#[derive(Clone, Debug)]
pub struct DetonationResult {
    pub per_length: usize,
    /// Front speed (m/s) between 2 and 4 µs, and D_CJ.
    pub speed: f64,
    pub speed_exact: f64,
    /// Largest pressure (Pa) at 4 µs, and P_CJ.
    pub peak: f64,
    pub peak_exact: f64,
    /// γ-law products: L1 error of the pressure behind the front at 4 µs against the
    /// Taylor wave, relative to the exact profile's L1 norm (NaN for JWL products).
    pub taylor_wave_l1: f64,
    /// Pressure profile at 4 µs: (x, p) of every particle, sorted by x.
    pub profile: Vec<(f64, f64)>,
}

/// γ of the γ-law products of the Taylor-wave check (that of experiments.md's 0.296).
pub const GAMMA_LAW: f64 = 3.0;

/// Planar detonation from a plane detonator on the rigid wall x = 0 of a 50 mm slab (4
/// rows periodic in y) at `per_length` particles per 50 mm. Products: TNT's JWL
/// (`gamma_law` false), or a γ = 3 gas with TNT's density and speed (ρ0 = 1630 kg/m³,
/// D = 6930 m/s, q = D²/(2(γ² − 1)), P_CJ = ρ0 D²/(γ + 1)), whose Taylor wave is exact
/// (spec §2, shared/data/experiments.md): for D t/2 ≤ x ≤ D t,
/// `c = ((γ − 1) x/t + D)/(γ + 1)`, `p = P_CJ (c/c_CJ)^(2γ/(γ−1))`, `c_CJ = γ D/(γ + 1)`,
/// and behind it the gas at rest at `P_CJ ((γ + 1)/(2γ))^(2γ/(γ−1))`. The front is where
/// the pressure, from ahead, first rises above P_CJ/2.
pub fn detonation(per_length: usize, gamma_law: bool) -> Result<DetonationResult> {
    let s = 0.05 / per_length as f64;
    let (rho0, d) = (1630.0f64, 6930.0f64);
    let g = GAMMA_LAW;
    let material = if gamma_law {
        let q = d * d / (2.0 * (g * g - 1.0));
        format!(
            "[[material]]\nname = \"explosive\"\neos = {{ type = \"ideal_gas\", gamma = {g} }}\ndetonation = {{ velocity = {d}, pressure = {p}, energy_per_volume = {e} }}\n",
            p = rho0 * d * d / (g + 1.0),
            e = rho0 * q
        )
    } else {
        "[[material]]\nname = \"explosive\"\npreset = \"tnt\"\n".to_string()
    };
    let p_cj = if gamma_law { rho0 * d * d / (g + 1.0) } else { 21.0e9 };
    let end = 4e-6;
    let text = slab_text("Planar detonation from a wall.", "detonation", end, [0.0, 0.05], ["wall", "free"], s)
        + &material
        + &format!(
            r#"[[body]]
name = "charge"
material = "explosive"
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [0.05, {ly}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = {rho0} }}
[[detonator]]
type = "plane"
at = [0.0, 0.0]
normal = [1.0, 0.0]
"#,
            ly = 4.0 * s
        );
    let scenario = Scenario::parse(&text, "detonation.toml").map_err(|e| anyhow!("{e}"))?;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let mut fronts = Vec::new();
    let mut profile = Vec::new();
    for stop in [0.5 * end, end] {
        while sim.time < stop {
            sim.step(stop).map_err(|e| anyhow!("detonation: {e}"))?;
        }
        let p = &sim.particles;
        profile = (0..p.len()).map(|i| (p.x[i], p.p[i])).collect();
        profile.sort_by(|a, b| a.0.total_cmp(&b.0));
        let ahead = profile.iter().rposition(|q| q.1 > 0.5 * p_cj).unwrap_or(0);
        let (a, b) = (profile[ahead], profile[(ahead + 1).min(profile.len() - 1)]);
        fronts.push(if b.1 != a.1 { a.0 + (0.5 * p_cj - a.1) / (b.1 - a.1) * (b.0 - a.0) } else { a.0 });
    }
    let peak = profile.iter().fold(0.0f64, |m, q| m.max(q.1));
    let taylor_wave_l1 = if gamma_law {
        let t = sim.time;
        let c_cj = g * d / (g + 1.0);
        let k = 2.0 * g / (g - 1.0);
        let exact = |x: f64| {
            if x > d * t {
                0.0
            } else if x < 0.5 * d * t {
                p_cj * ((g + 1.0) / (2.0 * g)).powf(k)
            } else {
                p_cj * (((g - 1.0) * x / t + d) / (g + 1.0) / c_cj).powf(k)
            }
        };
        let (mut err, mut norm) = (0.0, 0.0);
        for &(x, p) in profile.iter().filter(|q| q.0 < d * t) {
            err += (p - exact(x)).abs();
            norm += exact(x);
        }
        err / norm
    } else {
        f64::NAN
    };
    Ok(DetonationResult {
        per_length,
        speed: (fronts[1] - fronts[0]) / (0.5 * end),
        speed_exact: d,
        peak,
        peak_exact: p_cj,
        taylor_wave_l1,
        profile,
    })
}

#[derive(Clone, Debug)]
pub struct LightingResult {
    pub across: usize,
    /// Explosive particles, and those in the obstacle's shadow (whose shortest path
    /// bends around it).
    pub particles: usize,
    pub shadowed: usize,
    /// Largest and RMS error of the lighting times against the exact shortest paths,
    /// relative to the exact time, over the particles at least two spacings from the
    /// detonator.
    pub max_error: f64,
    pub rms_error: f64,
}

/// Lighting times around an inert obstacle (spec §2, programmed burn): a TNT block
/// 60 mm × 60 mm with a copper disk (planar: a cylinder) or, in RZ, a sphere of radius
/// 10 mm at its centre, lit at a point 25 mm below the obstacle's centre (on the axis in
/// RZ), `across` particles across the obstacle's radius. The exact time to a point p is
/// `|p − d|/D` where the segment misses the obstacle, else the two tangents and the arc
/// between: `(√(a² − R²) + √(b² − R²) + R (θ − acos(R/a) − acos(R/b)))/D`, with a, b
/// the distances of d and p from the centre and θ the angle between them; around a
/// sphere from a point on the axis the shortest path lies in the meridian plane.
pub fn lighting(sphere: bool, across: usize) -> Result<LightingResult> {
    let (r, s) = (0.01f64, 0.01 / across as f64);
    let (geometry, x0, xmin) = if sphere { ("axisymmetric", 0.0, "xmin = \"axis\"\n") } else { ("planar", -0.03, "") };
    let text = format!(
        r#"# Lighting times around an inert obstacle.
[run]
name = "lighting"
geometry = "{geometry}"
end_time = 1e-6
[domain]
min = [{x0}, 0.0]
max = [0.03, 0.06]
{xmin}[[material]]
preset = "tnt"
[[material]]
preset = "copper"
[[body]]
name = "charge"
material = "tnt"
shape = {{ type = "rectangle", min = [{x0}, 0.0], max = [0.03, 0.06] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = 1630.0 }}
[[body]]
name = "obstacle"
material = "copper"
shape = {{ type = "disk", center = [0.0, 0.03], radius = {r} }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = 8930.0, pressure = 0.0 }}
overlap = "replace"
[[detonator]]
type = "point"
at = [0.0, 0.005]
"#
    );
    let scenario = Scenario::parse(&text, "lighting.toml").map_err(|e| anyhow!("{e}"))?;
    let sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let (d, c, speed) = ([0.0f64, 0.005f64], [0.0f64, 0.03f64], 6930.0);
    let exact = |p: [f64; 2]| -> (f64, bool) {
        let (a, b) = ((d[0] - c[0]).hypot(d[1] - c[1]), (p[0] - c[0]).hypot(p[1] - c[1]));
        let cos = ((d[0] - c[0]) * (p[0] - c[0]) + (d[1] - c[1]) * (p[1] - c[1])) / (a * b);
        let arc = cos.clamp(-1.0, 1.0).acos() - (r / a).acos() - (r / b).acos();
        if arc <= 0.0 {
            ((p[0] - d[0]).hypot(p[1] - d[1]), false)
        } else {
            ((a * a - r * r).sqrt() + (b * b - r * r).sqrt() + r * arc, true)
        }
    };
    let p = &sim.particles;
    let (mut n, mut shadowed, mut worst, mut sum2) = (0, 0, 0.0f64, 0.0);
    for i in (0..p.len()).filter(|&i| p.material[i] == 0) {
        let (l, bent) = exact([p.x[i], p.y[i]]);
        if l < 2.0 * s {
            continue;
        }
        let e = p.light[i] * speed / l - 1.0;
        n += 1;
        shadowed += usize::from(bent);
        worst = worst.max(e.abs());
        sum2 += e * e;
    }
    Ok(LightingResult { across, particles: n, shadowed, max_error: worst, rms_error: (sum2 / n as f64).sqrt() })
}

/// Gurney velocities √(2E) (m/s) of the library's explosives (Kennedy 1970; Cooper,
/// Explosives Engineering, 1996; via shared/data/experiments.md [L]).
pub const GURNEY: [(&str, f64); 4] = [("tnt", 2440.0), ("composition_b", 2700.0), ("octol", 2800.0), ("petn", 2930.0)];

/// A metal driven by an explosive, against Gurney.
#[derive(Clone, Debug)]
pub struct GurneyResult {
    pub explosive: &'static str,
    /// Metal-to-charge mass ratio M/C and the Gurney velocity for it (m/s).
    pub mass_ratio: f64,
    pub gurney: f64,
    /// (t in s, how far the metal has gone (see each problem), its velocity in m/s)
    /// at the station, at equal intervals.
    pub record: Vec<(f64, f64, f64)>,
    /// Total energy at the end over that at the start, minus one.
    pub energy_drift: f64,
    /// The energy lifting gases to their floor added (`gas_energy_floor = "clamp"`),
    /// over the total at the start.
    pub floor_fraction: f64,
}

/// The materials and bodies of a Gurney problem: a rectangle of the explosive (`charge`,
/// [min, max] corners in m) against a rectangle of rate-independent copper (`metal`,
/// called `metal_name`), on a square lattice of spacing `s`.
fn charge_against_copper(
    explosive: &str,
    rho_e: f64,
    s: f64,
    charge: [[f64; 2]; 2],
    metal: [[f64; 2]; 2],
    metal_name: &str,
) -> String {
    let ([c0, c1], [m0, m1]) = (charge, metal);
    format!(
        r#"[[material]]
preset = "{explosive}"
[[material]]
preset = "copper"
viscosity = {{ eta0 = 0.0 }}
[[body]]
name = "charge"
material = "{explosive}"
shape = {{ type = "rectangle", min = [{}, {}], max = [{}, {}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = {rho_e} }}
[[body]]
name = "{metal_name}"
material = "copper"
shape = {{ type = "rectangle", min = [{}, {}], max = [{}, {}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = 8930.0, pressure = 0.0 }}
"#,
        c0[0], c0[1], c1[0], c1[1], m0[0], m0[1], m1[0], m1[1]
    )
}

/// √(2E) (m/s) and density (kg/m³) of an explosive of [`GURNEY`].
fn gurney_explosive(explosive: &str) -> Result<(f64, f64)> {
    let sqrt_2e = GURNEY
        .iter()
        .find(|g| g.0 == explosive)
        .map(|g| g.1)
        .ok_or_else(|| anyhow!("no Gurney velocity for {explosive}"))?;
    let preset = hefp_core::material::preset(explosive).ok_or_else(|| anyhow!("no preset {explosive}"))?;
    Ok((sqrt_2e, preset.reference_density))
}

/// Runs a scenario to its end, recording `(t, position, velocity)` of `measure` at
/// `stops` equal intervals (and the position at the start); with the energy drift.
fn metal_history(
    text: &str,
    name: &str,
    stops: usize,
    measure: impl Fn(&Simulation) -> (f64, f64),
) -> Result<(f64, Vec<(f64, f64, f64)>, f64, f64)> {
    let scenario = Scenario::parse(text, name).map_err(|e| anyhow!("{e}"))?;
    let end = scenario.run.end_time;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let before = Totals::of(&sim.particles).energy();
    let start = measure(&sim).0;
    let mut record = Vec::new();
    for k in 1..=stops {
        let stop = end * k as f64 / stops as f64;
        while sim.time < stop {
            sim.step(stop).map_err(|e| anyhow!("{name}: {e}"))?;
        }
        let (x, v) = measure(&sim);
        record.push((sim.time, x, v));
    }
    let drift = Totals::of(&sim.particles).energy() / before - 1.0;
    Ok((start, record, drift, sim.floor_energy / before.abs()))
}

/// Mass means of (position component, velocity) over the copper (material 1) whose
/// `along` coordinate is within 2 mm of `station`.
fn station_mean(sim: &Simulation, station: f64, along_x: bool, value: impl Fn(usize) -> (f64, f64)) -> (f64, f64) {
    let p = &sim.particles;
    let (mut m, mut a, mut b) = (0.0, 0.0, 0.0);
    for i in 0..p.len() {
        let at = if along_x { p.x[i] } else { p.y[i] };
        if p.material[i] == 1 && (at - station).abs() < 0.002 {
            let (u, v) = value(i);
            m += p.mass[i];
            a += p.mass[i] * u;
            b += p.mass[i] * v;
        }
    }
    (a / m, b / m)
}

/// The cylinder test: a copper tube, inner radius 13 mm and wall 2.6 mm (the standard
/// 1-inch test at `spacing` = 1 mm), 300 mm long between rigid walls at z = 0 and 300 mm,
/// filled with the explosive and lit on the axis at z = 0; the wall's radial velocity at
/// z = 100 mm (mass mean of the copper within 2 mm of the station) until 60 µs, when the
/// wall has expanded to about five times its radius. The far wall keeps the products
/// from blowing out of the tube's end along the axis (with that end open, a run of
/// Composition B stopped at 28 µs: a particle on the axis of the jet fell below its
/// energy floor); its reflection reaches the station after 60 µs.
pub fn cylinder_test(explosive: &'static str, spacing: f64) -> Result<GurneyResult> {
    let (r1, r2, length, station) = (0.013f64, 0.0156f64, 0.3f64, 0.1f64);
    let (sqrt_2e, rho_e) = gurney_explosive(explosive)?;
    let text = format!(
        r#"# Cylinder test: copper tube filled with {explosive}, lit on the axis at the closed end.
[run]
name = "cylinder_test"
geometry = "axisymmetric"
end_time = 60e-6
[domain]
min = [0.0, 0.0]
max = [0.2, {length}]
xmin = "axis"
ymin = "wall"
ymax = "wall"
[numerics]
# Products that escape the tube once its wall has stretched thin spread into vacuum
# and fall below their floor (docs/verification.md); the energy lifting them adds is
# reported beside the wall's speed.
gas_energy_floor = "clamp"
[numerics.cloud]
split_ratio = 2.0
{bodies}[[detonator]]
type = "point"
at = [0.0, 0.0]
"#,
        bodies = charge_against_copper(
            explosive,
            rho_e,
            spacing,
            [[0.0, 0.0], [r1, length]],
            [[r1, 0.0], [r2, length]],
            "tube"
        )
    );
    // Position: the wall's mean radius over its initial one; velocity: radial.
    let wall = |sim: &Simulation| station_mean(sim, station, false, |i| (sim.particles.x[i], sim.particles.vx[i]));
    let (r0, mut record, energy_drift, floor_fraction) = metal_history(&text, "cylinder_test.toml", 30, wall)?;
    for q in &mut record {
        q.1 /= r0;
    }
    let mass_ratio = 8930.0 * (r2 * r2 - r1 * r1) / (rho_e * r1 * r1);
    let gurney = sqrt_2e / (mass_ratio + 0.5).sqrt();
    Ok(GurneyResult { explosive, mass_ratio, gurney, record, energy_drift, floor_fraction })
}

/// The symmetric sandwich with a grazing detonation, planar: a 10 mm charge between two
/// copper plates, M/C = 1 (both plates over the charge), 200 mm long between rigid end
/// walls, modelled as its half on the mirror y = 0 (5 mm of explosive and one plate of
/// thickness ρ_e a/ρ_cu), lit by a plane detonator across the charge at x = 0, `per_mm`
/// particles per mm. The plate's speed (mass mean of |v| over the copper within 2 mm of
/// x = 100 mm) is recorded until 50 µs, when the plate there has travelled about 15
/// half-thicknesses of the charge. Without insertion: with the products' particles split
/// as they spread (split ratio 2), an inserted particle overshot its energy floor in one
/// step and the run stopped at 25 µs (docs/verification.md).
pub fn sandwich(explosive: &'static str, per_mm: usize) -> Result<GurneyResult> {
    let (sqrt_2e, rho_e) = gurney_explosive(explosive)?;
    let (half, length, station) = (0.005f64, 0.2f64, 0.1f64);
    let s = 1e-3 / per_mm as f64;
    // M/C = 1: each plate weighs half the charge, ρ_cu b = ρ_e a, rounded to spacings.
    let b = ((half * rho_e / 8930.0) / s).round().max(1.0) * s;
    let end = 50e-6;
    let text = format!(
        r#"# Symmetric Gurney sandwich, grazing detonation, half on its mirror plane.
[run]
name = "sandwich"
geometry = "planar"
end_time = {end}
[domain]
min = [0.0, 0.0]
max = [{length}, 0.2]
xmin = "wall"
xmax = "wall"
ymin = "wall"
{bodies}[[detonator]]
type = "plane"
at = [0.0, 0.0]
normal = [1.0, 0.0]
"#,
        bodies = charge_against_copper(
            explosive,
            rho_e,
            s,
            [[0.0, 0.0], [length, half]],
            [[0.0, half], [length, half + b]],
            "plate"
        )
    );
    // Position: the plate's travel over the charge's half thickness; velocity: |v|.
    let plate = |sim: &Simulation| {
        let p = &sim.particles;
        station_mean(sim, station, true, |i| (p.y[i], p.vx[i].hypot(p.vy[i])))
    };
    let (y0, mut record, energy_drift, floor_fraction) = metal_history(&text, "sandwich.toml", 25, plate)?;
    for q in &mut record {
        q.1 = (q.1 - y0) / half;
    }
    let mass_ratio = 8930.0 * b / (rho_e * half);
    let gurney = sqrt_2e / (mass_ratio + 1.0 / 3.0).sqrt();
    Ok(GurneyResult { explosive, mass_ratio, gurney, record, energy_drift, floor_fraction })
}

/// An isothermal column of ideal gas (γ = 1.4) at rest under a uniform gravity, between
/// walls at y = 0 and 1 m (periodic sides, or the axis and a wall in RZ): ρ = e^(−y/H)
/// kg/m³ with the scale height H = (γ − 1) e / g = 1 m (e = 2.5 J/kg, g = 1 m/s²),
/// set by the scenario's `hydrostatic = true` from the state at its top.
pub fn column_text(per_height: usize, axisymmetric: bool, crossings: f64) -> String {
    let (geometry, xmin, xmax) =
        if axisymmetric { ("axisymmetric", "axis", "wall") } else { ("planar", "periodic", "periodic") };
    let s = 1.0 / per_height as f64;
    let top_density = (-1.0f64).exp();
    let end = crossings / COLUMN_SOUND_SPEED;
    format!(
        r#"# An isothermal atmosphere at rest in a box under uniform gravity (hydrostatic check).
[run]
name = "column"
geometry = "{geometry}"
end_time = {end}
[domain]
min = [0.0, 0.0]
max = [0.25, 1.0]
xmin = "{xmin}"
xmax = "{xmax}"
ymin = "wall"
ymax = "wall"
[gravity]
type = "uniform"
g = 1.0
[[material]]
name = "gas"
eos = {{ type = "ideal_gas", gamma = 1.4 }}
[[body]]
material = "gas"
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [0.25, 1.0] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = {top_density}, energy = 2.5, hydrostatic = true }}
"#
    )
}

/// The column's sound speed, √(γ (γ − 1) e) (m/s): isothermal, the same at every height.
pub const COLUMN_SOUND_SPEED: f64 = 1.1832159566199232;

#[derive(Clone, Debug)]
pub struct ColumnResult {
    pub per_height: usize,
    pub axisymmetric: bool,
    /// Sound-crossing times of the column run (1 m / c).
    pub crossings: f64,
    /// Largest speed of any particle at any step, over the sound speed.
    pub max_speed: f64,
    /// Largest departure of a particle's density from the exact e^(−y) at its start
    /// height, relative, at the start (how well the hydrostatic state was laid).
    pub initial_density_error: f64,
    /// (kinetic + internal + gravitational) energy at the end against the start,
    /// relative to the start's.
    pub energy_drift: f64,
}

pub fn hydrostatic_column(per_height: usize, axisymmetric: bool, crossings: f64) -> Result<ColumnResult> {
    let text = column_text(per_height, axisymmetric, crossings);
    let scenario = Scenario::parse(&text, "column.toml").map_err(|e| anyhow!("{e}"))?;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let p = &sim.particles;
    let initial_density_error = (0..p.len()).map(|i| (p.rho[i] / (-p.y[i]).exp() - 1.0).abs()).fold(0.0, f64::max);
    let e0 = sim.totals().energy();
    let end = scenario.run.end_time;
    let mut max_speed: f64 = 0.0;
    while sim.time < end {
        sim.step(end).map_err(|e| anyhow!("column: {e}"))?;
        let p = &sim.particles;
        max_speed = (0..p.len()).map(|i| p.vx[i].hypot(p.vy[i])).fold(max_speed, f64::max);
    }
    Ok(ColumnResult {
        per_height,
        axisymmetric,
        crossings,
        max_speed: max_speed / COLUMN_SOUND_SPEED,
        initial_density_error,
        energy_drift: (sim.totals().energy() - e0) / e0,
    })
}

/// A self-gravitating polytrope of index 1 (`p = K ρ²`, an ideal gas of γ = 2 on its
/// isentrope): `ρ = ρ_c sin ξ / ξ`, `ξ = r/α`, `α² = K/(2πG)`, radius `R = π α`, here an
/// Earth-sized R = 6400 km with ρ_c = 10⁴ kg/m³ (central sound speed 5 899 m/s, sound
/// crossing R/c_c = 1 085 s), laid on a square RZ lattice of `across` particles per R
/// with the exact profile, under self-gravity of Legendre order `order`.
pub const POLYTROPE_RADIUS: f64 = 6.4e6;
const POLYTROPE_CENTRAL_DENSITY: f64 = 1.0e4;

#[derive(Clone, Debug)]
pub struct PolytropeResult {
    pub across: usize,
    pub particles: usize,
    pub crossings: f64,
    /// Largest speed at any sample (every crossing time), over the central sound speed:
    /// of all particles, and of those within 0.9 R.
    pub max_speed: f64,
    pub max_speed_inside: f64,
    /// Largest change of the mean density within 0.15 R, relative.
    pub central_density_change: f64,
    /// Change of the total energy (with the gravitational) over |W| at the start.
    pub energy_drift: f64,
}

pub fn polytrope(across: usize, order: usize, crossings: f64) -> Result<PolytropeResult> {
    use hefp_core::gravity::{Gravity, G};
    use std::f64::consts::PI;
    let (big_r, rho_c) = (POLYTROPE_RADIUS, POLYTROPE_CENTRAL_DENSITY);
    let alpha = big_r / PI;
    let k = 2.0 * PI * G * alpha * alpha;
    let c0 = (2.0 * k * rho_c).sqrt();
    let end = crossings * big_r / c0;
    let text = format!(
        r#"# An index-1 polytrope (gamma = 2 gas) in self-gravity; its profile is laid by hefp::verification::polytrope.
[run]
name = "polytrope"
geometry = "axisymmetric"
end_time = {end}
[domain]
min = [0.0, -1e8]
max = [1e8, 1e8]
xmin = "axis"
# The surface layer, where the density falls to zero, rings at its own small sound
# speed; a stronger pair viscosity damps it (0.9 % of c_c over 10 crossings at 20
# across, 0.5 % at 40; 21 % and 26 % at the default c_L = 1; docs/verification.md).
[numerics]
viscosity_linear = 5.0
[[material]]
name = "gas"
eos = {{ type = "ideal_gas", gamma = 2.0 }}
[[body]]
material = "gas"
shape = {{ type = "disk", center = [0.0, 0.0], radius = {big_r} }}
lattice = {{ type = "rings", spacing = {} }}
state = {{ density = {rho_c}, energy = 1.0 }}
"#,
        big_r / across as f64
    );
    let laid =
        Scenario::parse(&text, "polytrope.toml").map_err(|e| anyhow!("{e}"))?.build().map_err(|e| anyhow!("{e}"))?;
    let mut p = laid.particles.clone();
    for i in 0..p.len() {
        let xi = p.x[i].hypot(p.y[i]) / alpha;
        p.rho[i] = if xi > 0.0 { rho_c * xi.sin() / xi } else { rho_c };
        p.e[i] = k * p.rho[i];
    }
    let mut sim = Simulation::new(laid.geometry, laid.domain.clone(), laid.materials.clone(), laid.numerics.clone(), p);
    sim.gravity = Some(Gravity::SelfGravity { centre: 0.0, order });
    let central = |sim: &Simulation| {
        let p = &sim.particles;
        let inside: Vec<usize> = (0..p.len()).filter(|&i| p.x[i].hypot(p.y[i]) < 0.15 * big_r).collect();
        inside.iter().map(|&i| p.mass[i] * p.rho[i]).sum::<f64>() / inside.iter().map(|&i| p.mass[i]).sum::<f64>()
    };
    let (e0, rho0) = (sim.totals(), central(&sim));
    let (mut max_speed, mut max_speed_inside, mut central_density_change) = (0.0f64, 0.0f64, 0.0f64);
    for k in 1..=crossings.ceil() as usize {
        run_steps(&mut sim, (k as f64 * big_r / c0).min(end)).map_err(|e| anyhow!("polytrope: {e}"))?;
        let p = &sim.particles;
        for i in 0..p.len() {
            let v = p.vx[i].hypot(p.vy[i]) / c0;
            max_speed = max_speed.max(v);
            if p.x[i].hypot(p.y[i]) < 0.9 * big_r {
                max_speed_inside = max_speed_inside.max(v);
            }
        }
        central_density_change = central_density_change.max((central(&sim) / rho0 - 1.0).abs());
    }
    Ok(PolytropeResult {
        across,
        particles: sim.particles.len(),
        crossings,
        max_speed,
        max_speed_inside,
        central_density_change,
        energy_drift: (sim.totals().energy() - e0.energy()) / e0.gravitational.abs(),
    })
}

/// How long after a station's trigger its first pulse is looked for (s): a pulse
/// smeared over a few spacings of 100 km at some 10 km/s.
const PICK_WINDOW: f64 = 150.0;

/// The onset of a pulse in a seismogram `(t, u)`: where `|u|` first reaches half of the
/// first pulse's peak, the largest `|u|` within `window` of the first crossing of
/// `trigger`; linear between samples. A front smeared by the method over a few spacings
/// rises ahead of the exact one and peaks behind it; its half-amplitude point is where
/// the front is. `None` where nothing crosses the trigger.
pub fn onset(record: &[(f64, f64)], trigger: f64, window: f64) -> Option<f64> {
    let k = record.iter().position(|q| q.1.abs() > trigger)?;
    let t0 = record[k].0;
    let peak = record[k..].iter().take_while(|q| q.0 <= t0 + window).map(|q| q.1.abs()).fold(0.0, f64::max);
    let half = 0.5 * peak;
    // Above the trigger: forward from it; below: back from it to where the rise began.
    let j = if half >= trigger {
        k + record[k..].iter().position(|q| q.1.abs() >= half)?
    } else {
        record[..k].iter().rposition(|q| q.1.abs() < half).map_or(0, |i| i + 1)
    };
    if j == 0 {
        return Some(record[0].0);
    }
    let ((ta, a), (tb, b)) = ((record[j - 1].0, record[j - 1].1.abs()), (record[j].0, record[j].1.abs()));
    Some(ta + (half - a) / (b - a) * (tb - ta))
}

/// One angular distance of [`seismology`].
#[derive(Clone, Debug)]
pub struct Arrival {
    pub distance_deg: f64,
    /// First arrival in the run (s after contact): the [`onset`] of the departure of
    /// the station's radial velocity from the same station's in the undisturbed Earth,
    /// triggered at the threshold. `None`: nothing by the end.
    pub simulated: Option<f64>,
    /// Ray tracing through the EOS's bulk sound speed at rest (s); `None`: in a shadow.
    pub bulk_sound: Option<f64>,
    /// PREM's first P-type phase and its time (TauP, `travel_times.csv`).
    pub prem: Option<(String, f64)>,
    /// Largest departure of the station's radial velocity (m/s) over the run.
    pub peak: f64,
    /// The departure (m/s, signed) against time after contact (s), at every step: the
    /// station's seismogram.
    pub seismogram: Vec<(f64, f64)>,
}

#[derive(Clone, Debug)]
pub struct SeismologyResult {
    pub particles: usize,
    pub end_time: f64,
    pub threshold: f64,
    pub arrivals: Vec<Arrival>,
    /// Kinetic + internal + gravitational energy at the end minus at the start, over
    /// the impactor's kinetic energy, and over the magnitude of the total.
    pub energy_change_over_impact: f64,
    pub energy_change_over_total: f64,
    /// Largest speed in the undisturbed twin over its local sound speed.
    pub twin_max_speed: f64,
}

/// First arrivals of a global impact's wave at the Earth's surface (spec §4b), from a
/// scenario whose first body is a `planet = "prem"` Earth centred at the origin and
/// whose particles of other materials are the impactor, which strikes the pole on the
/// +z axis.
///
/// The run goes beside an undisturbed twin (the Earth alone, interpolated to the run's
/// step times) so that the lattice's own small motions are not taken for the wave.
/// The stations are particles of the outermost ring at 10°, 20°, …, 180° from the
/// pole; the time is counted from the impactor's contact (its gap over its speed).
/// Against: rays through the bulk sound speed of the Murnaghan EOS at rest,
/// `c² = (K0 + γ p0)/ρ0` ([`hefp_core::rays`]), and PREM's P/PKIKP times.
pub fn seismology(text: &str, name: &str, threshold: f64) -> Result<SeismologyResult> {
    use hefp_core::earth::Earth;
    let scenario = Scenario::parse(text, name).map_err(|e| anyhow!("{e}"))?;
    let end = scenario.run.end_time;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    // The Earth's particles are those of its material (the impactor may be bonded to
    // it, one piece).
    let earth = sim.particles.material[0];
    let mut alone = Particles::default();
    for i in (0..sim.particles.len()).filter(|&i| sim.particles.material[i] == earth) {
        alone.push(sim.particles.get(i));
    }
    let mut twin =
        Simulation::new(sim.geometry, sim.domain.clone(), sim.materials.clone(), sim.numerics.clone(), alone);
    twin.gravity = sim.gravity;
    // The impactor: its lowest point's height above the ground, and its speed.
    let prem = Earth::prem();
    let p = &sim.particles;
    let impactor: Vec<usize> = (0..p.len()).filter(|&i| p.material[i] != earth).collect();
    let lowest = impactor.iter().map(|&i| p.y[i] - 0.5 * p.h[i]).fold(f64::INFINITY, f64::min);
    let speed = impactor.iter().map(|&i| p.vy[i].abs()).fold(0.0, f64::max);
    let contact = if speed > 0.0 { (lowest - prem.surface_radius()).max(0.0) / speed } else { 0.0 };
    let impact_energy: f64 = impactor.iter().map(|&i| 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i])).sum();
    // Stations on the outermost ring, by id.
    let t = &twin.particles;
    let radius = |i: usize| t.x[i].hypot(t.y[i]);
    let top = (0..t.len()).map(radius).fold(0.0, f64::max);
    let outer: Vec<usize> = (0..t.len()).filter(|&i| radius(i) > top - 0.25 * t.h[i]).collect();
    let spacing = outer.iter().map(|&i| t.h[i]).sum::<f64>() / outer.len() as f64;
    let distances: Vec<f64> = (1..=18).map(|k| 10.0 * k as f64).collect();
    let stations: Vec<u64> = distances
        .iter()
        .map(|&d| {
            let angle = |i: usize| t.x[i].atan2(t.y[i]).to_degrees();
            let best = outer.iter().copied().min_by(|&a, &b| (angle(a) - d).abs().total_cmp(&(angle(b) - d).abs()));
            t.id[best.expect("an outer ring")]
        })
        .collect();
    let radial = |s: &Simulation, ids: &[u64]| -> Vec<f64> {
        let p = &s.particles;
        let at: std::collections::HashMap<u64, usize> = (0..p.len()).map(|i| (p.id[i], i)).collect();
        ids.iter()
            .map(|id| at.get(id).map_or(f64::NAN, |&i| (p.vx[i] * p.x[i] + p.vy[i] * p.y[i]) / p.x[i].hypot(p.y[i])))
            .collect()
    };
    let e0 = sim.totals().energy();
    // Each run steps freely (landing on sample times would shorten its steps, and the
    // growth limit would keep them short); the stations' radial velocities are kept at
    // every step and compared at the impact run's step times, the twin's interpolated.
    let record = |s: &mut Simulation, series: &mut Vec<(f64, Vec<f64>)>, max_speed: &mut f64| -> Result<()> {
        series.push((s.time, radial(s, &stations)));
        while s.time < end {
            s.step(end).map_err(|e| anyhow!("{name}: t = {:.4e} s: {e}", s.time))?;
            series.push((s.time, radial(s, &stations)));
            let p = &s.particles;
            *max_speed = (0..p.len()).map(|i| p.vx[i].hypot(p.vy[i]) / p.c[i]).fold(*max_speed, f64::max);
        }
        Ok(())
    };
    let (mut hit, mut quiet) = (Vec::new(), Vec::new());
    let (mut ignored, mut twin_max_speed) = (0.0, 0.0);
    record(&mut sim, &mut hit, &mut ignored)?;
    record(&mut twin, &mut quiet, &mut twin_max_speed)?;
    let twin_at = |t: f64, s: usize| -> f64 {
        let k = quiet.partition_point(|q| q.0 < t).clamp(1, quiet.len() - 1);
        let ((t0, a), (t1, b)) = (&quiet[k - 1], &quiet[k]);
        let f = if t1 > t0 { ((t - t0) / (t1 - t0)).clamp(0.0, 1.0) } else { 1.0 };
        a[s] + f * (b[s] - a[s])
    };
    let mut peak = vec![0.0f64; stations.len()];
    let mut seismograms: Vec<Vec<(f64, f64)>> = vec![Vec::new(); stations.len()];
    for s in 0..stations.len() {
        for (t, v) in &hit {
            let signed = v[s] - twin_at(*t, s);
            seismograms[s].push((t - contact, signed));
            peak[s] = peak[s].max(signed.abs());
        }
    }
    let first: Vec<Option<f64>> = seismograms.iter().map(|g| onset(g, threshold, PICK_WINDOW)).collect();
    // Bulk sound at rest, through the same EOS on the same Earth: PREM's density
    // averaged over a ring spacing, as the particles are laid (`planet = "prem"`; the
    // 24 km crust, unresolved, would otherwise be a fast lid over a slower mantle).
    let eos = sim.materials[usize::from(sim.particles.material[0])].eos;
    let half = 0.5 * spacing;
    let bulk = |r: f64| {
        let (lo, hi) = ((r - half).max(0.0), (r + half).min(prem.surface_radius()));
        let rho = (prem.mass_inside(hi) - prem.mass_inside(lo))
            / (4.0 / 3.0 * std::f64::consts::PI * (hi.powi(3) - lo.powi(3)));
        eos.with_rest_state(rho, prem.pressure(r), prem.gruneisen(r)).sound_speed(rho, 0.0)
    };
    let radians: Vec<f64> = distances.iter().map(|d| d.to_radians()).collect();
    let rays = hefp_core::rays::first_arrivals(bulk, prem.surface_radius(), 6371, 100_000, &radians);
    let table = hefp_core::earth::travel_times();
    let arrivals = distances
        .iter()
        .enumerate()
        .map(|(s, &d)| Arrival {
            distance_deg: d,
            simulated: first[s],
            bulk_sound: rays[s],
            prem: table.iter().find(|t| t.distance_deg == d).map(|t| (t.phase.clone(), t.prem)),
            peak: peak[s],
            seismogram: std::mem::take(&mut seismograms[s]),
        })
        .collect();
    let change = sim.totals().energy() - e0;
    Ok(SeismologyResult {
        particles: sim.particles.len(),
        end_time: end,
        threshold,
        arrivals,
        energy_change_over_impact: change / impact_energy,
        energy_change_over_total: change / e0.abs(),
        twin_max_speed,
    })
}

/// The crater of [`crater`] at one time.
#[derive(Clone, Copy, Debug)]
pub struct CraterSample {
    pub time: f64,
    /// Radius (m) at which the target's surface comes back up to its level before the
    /// impact, and the depth (m) of the surface on the axis below that level.
    pub radius: f64,
    pub depth: f64,
    /// Volume (m³) of the cavity below the level.
    pub volume: f64,
}

#[derive(Clone, Debug)]
pub struct CraterResult {
    pub particles: usize,
    pub samples: Vec<CraterSample>,
    /// The transient crater: the sample of largest volume.
    pub transient: CraterSample,
    /// Peak pressure (Pa) reached on the axis against the initial depth below the
    /// target's surface (m), of the target's particles within a spacing of the axis.
    pub peak_pressure: Vec<(f64, f64)>,
    /// Kinetic + internal + gravitational energy at the end minus at the start, over
    /// the impactor's kinetic energy.
    pub energy_change_over_impact: f64,
}

/// A local impact's transient crater (spec §4a) in an axisymmetric scenario whose
/// bodies named `target` (the rock layers, by name) lie under a level `level` (m) —
/// the pre-impact surface the crater is measured at — and whose last body is the
/// impactor. At each sample time the rock's surface is traced in columns one spacing
/// wide: from the bottom up, the top of the rock before the first gap of more than
/// 2.5 spacings (so that flying ejecta are not taken for the ground). The crater's
/// radius is where that surface first comes back to within half a spacing of the
/// level, its volume what lies below the level inside; the transient crater is the
/// sample of largest volume.
pub fn crater(text: &str, name: &str, target: &[&str], level: f64, sample: f64) -> Result<CraterResult> {
    use std::collections::HashMap;
    let scenario = Scenario::parse(text, name).map_err(|e| anyhow!("{e}"))?;
    let end = scenario.run.end_time;
    let rock: Vec<u16> =
        scenario.bodies.iter().filter(|b| target.contains(&b.name.as_str())).map(|b| b.material).collect();
    if rock.is_empty() {
        return Err(anyhow!("{name}: no body named {target:?}"));
    }
    let spacing = scenario.bodies.iter().map(|b| b.lattice.spacing).fold(0.0, f64::max);
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let impactor_piece = scenario.bodies.last().map(|b| b.piece).unwrap_or(0);
    let impact_energy = {
        let p = &sim.particles;
        (0..p.len())
            .filter(|&i| p.body[i] == impactor_piece)
            .map(|i| 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]))
            .sum::<f64>()
    };
    let e0 = sim.totals().energy();
    // The target's particles near the axis, by id, with their initial depth.
    let p = &sim.particles;
    let on_axis: HashMap<u64, f64> = (0..p.len())
        .filter(|&i| rock.contains(&p.material[i]) && p.x[i] < spacing)
        .map(|i| (p.id[i], level - p.y[i]))
        .collect();
    let mut peak: HashMap<u64, f64> = on_axis.keys().map(|&id| (id, 0.0)).collect();
    let mut samples = Vec::new();
    let count = (end / sample).round().max(1.0) as usize;
    for k in 1..=count {
        let time = (k as f64 * sample).min(end);
        // Peak pressure at every step, not only at the samples.
        while sim.time < time {
            sim.step(time).map_err(|e| anyhow!("{name}: t = {:.4e} s: {e}", sim.time))?;
            let p = &sim.particles;
            for i in 0..p.len() {
                if let Some(v) = peak.get_mut(&p.id[i]) {
                    *v = v.max(p.p[i]);
                }
            }
        }
        let p = &sim.particles;
        let mut columns: HashMap<i64, Vec<f64>> = HashMap::new();
        for i in (0..p.len()).filter(|&i| rock.contains(&p.material[i])) {
            columns.entry((p.x[i] / spacing).floor() as i64).or_default().push(p.y[i]);
        }
        let surface = |c: i64| -> Option<f64> {
            let mut ys = columns.get(&c)?.clone();
            ys.sort_by(f64::total_cmp);
            let mut top = ys[0];
            for &y in &ys[1..] {
                if y - top > 2.5 * spacing {
                    break;
                }
                top = y;
            }
            // The particle's top face, not its centre.
            Some(top + 0.5 * spacing)
        };
        let (mut radius, mut volume) = (0.0, 0.0);
        let depth = level - surface(0).unwrap_or(f64::NEG_INFINITY).min(level);
        for c in 0.. {
            match surface(c) {
                // Half a spacing of settling under the weight above is not a crater.
                Some(top) if top < level - 0.5 * spacing => {
                    let (r0, r1) = (c as f64 * spacing, (c + 1) as f64 * spacing);
                    volume += std::f64::consts::PI * (r1 * r1 - r0 * r0) * (level - top);
                    radius = r1;
                }
                Some(_) => break,
                None => {
                    radius = (c + 1) as f64 * spacing;
                    if c as f64 * spacing > 1e3 * spacing {
                        break;
                    }
                }
            }
        }
        samples.push(CraterSample { time, radius, depth, volume });
    }
    let transient = *samples.iter().max_by(|a, b| a.volume.total_cmp(&b.volume)).expect("a sample");
    let mut peak_pressure: Vec<(f64, f64)> = on_axis.iter().map(|(id, &d)| (d, peak[id])).collect();
    peak_pressure.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(CraterResult {
        particles: sim.particles.len(),
        samples,
        transient,
        peak_pressure,
        energy_change_over_impact: (sim.totals().energy() - e0) / impact_energy,
    })
}

/// The undisturbed Earth of [`earth_at_rest`].
#[derive(Clone, Debug)]
pub struct EarthAtRest {
    pub particles: usize,
    pub end_time: f64,
    /// Per sample: time (s), largest speed over the local sound speed (all particles,
    /// and those within 0.9 R), and the change of the central density (within 600 km).
    pub samples: Vec<(f64, f64, f64, f64)>,
    /// Change of the total energy (with the gravitational) over its magnitude.
    pub energy_drift: f64,
}

/// A scenario of a planet laid at rest (`planet = "prem"`, `scenarios/examples/
/// earth_at_rest.toml`) run to `end` (s), sampled every `sample` s.
pub fn earth_at_rest(text: &str, name: &str, end: f64, sample: f64) -> Result<EarthAtRest> {
    let scenario = Scenario::parse(text, name).map_err(|e| anyhow!("{e}"))?;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let surface = hefp_core::earth::Earth::prem().surface_radius();
    let central = |sim: &Simulation| {
        let p = &sim.particles;
        let inside: Vec<usize> = (0..p.len()).filter(|&i| p.x[i].hypot(p.y[i]) < 6.0e5).collect();
        inside.iter().map(|&i| p.mass[i] * p.rho[i]).sum::<f64>() / inside.iter().map(|&i| p.mass[i]).sum::<f64>()
    };
    let (e0, rho0) = (sim.totals().energy(), central(&sim));
    let mut samples = Vec::new();
    for k in 1..=(end / sample).ceil() as usize {
        let time = (k as f64 * sample).min(end);
        run_steps(&mut sim, time).map_err(|e| anyhow!("{name}: {e}"))?;
        let p = &sim.particles;
        let (mut all, mut inside) = (0.0f64, 0.0f64);
        for i in 0..p.len() {
            let v = p.vx[i].hypot(p.vy[i]) / p.c[i];
            all = all.max(v);
            if p.x[i].hypot(p.y[i]) < 0.9 * surface {
                inside = inside.max(v);
            }
        }
        samples.push((time, all, inside, central(&sim) / rho0 - 1.0));
    }
    Ok(EarthAtRest {
        particles: sim.particles.len(),
        end_time: end,
        samples,
        energy_drift: (sim.totals().energy() - e0) / e0.abs(),
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_onset_of_a_smeared_front_is_its_half_amplitude_point() {
        // u = A (1 + tanh((t − t0)/w))/2 peaks at A behind the front; its half is at t0,
        // whichever side of the trigger it lies.
        for (a, trigger) in [(1.0, 0.05), (0.08, 0.05), (-2.0, 0.05)] {
            let (t0, w) = (400.0, 20.0);
            let record: Vec<(f64, f64)> =
                (0..2000).map(|k| k as f64 * 0.5).map(|t| (t, a * 0.5 * (1.0 + ((t - t0) / w).tanh()))).collect();
            let t = super::onset(&record, trigger, 150.0).expect("an onset");
            assert!((t - t0).abs() < 0.05, "A {a}: onset {t} against {t0}");
        }
        assert_eq!(super::onset(&[(0.0, 0.01), (1.0, 0.02)], 0.05, 150.0), None);
    }
}
