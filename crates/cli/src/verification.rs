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

/// The common part of the planar slab problems: 4 particle rows periodic in y between
/// x = 0 (a wall) and x = `length` (side `xmax`), one ideal gas with γ = 1.4.
fn slab_text(
    title: &str,
    name: &str,
    end_time: f64,
    length: f64,
    xmax: &str,
    split_ratio: f64,
    per_length: usize,
) -> String {
    let ly = 4.0 / per_length as f64;
    format!(
        r#"# {title}
[run]
name = "{name}"
geometry = "planar"
end_time = {end_time}
[domain]
min = [0.0, 0.0]
max = [{length}, {ly}]
xmin = "wall"
xmax = "{xmax}"
ymin = "periodic"
ymax = "periodic"
[numerics.cloud]
split_ratio = {split_ratio}
[[material]]
name = "gas"
eos = {{ type = "ideal_gas", gamma = 1.4 }}
"#
    )
}

/// A body of the slab problems: gas at rest filling x in [x0, x1].
fn slab_body(name: &str, x0: f64, x1: f64, density: f64, pressure: f64, per_length: usize) -> String {
    let s = 1.0 / per_length as f64;
    let ly = 4.0 * s;
    format!(
        r#"[[body]]
name = "{name}"
material = "gas"
shape = {{ type = "rectangle", min = [{x0}, 0.0], max = [{x1}, {ly}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = {density}, pressure = {pressure}, velocity = [0.0, 0.0] }}
"#
    )
}

pub fn sod_text(per_length: usize) -> String {
    slab_text("Sod's shock tube (Sod 1978) as a planar slab.", "sod", 0.2, 1.0, "wall", 0.0, per_length)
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
    slab_text(title, "vacuum", 0.25, 4.0, "free", split_ratio, per_length)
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
