//! Verification problems of the MHD (spec §5, §7): the fast magnetosonic wave, the
//! frozen flux, the Bennett equilibrium at rest, and the seed's neon pinch against the
//! snowplow model. Each builds its scenario from a TOML template, as
//! [`crate::verification`] does; the test suite runs them coarse, `hefp verify` finer.

use crate::verification::run_steps;
use anyhow::{anyhow, Result};
use hefp_core::mhd::{self, Pinch, MU0};
use hefp_core::Simulation;
use hefp_exact::snowplow;
use hefp_scenario::Scenario;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt::Write as _;

fn build(text: &str, name: &str) -> Result<Simulation> {
    let scenario = Scenario::parse(text, name).map_err(|e| anyhow!("{e}"))?;
    scenario.build().map_err(|e| anyhow!("{e}"))
}

#[derive(Clone, Debug)]
pub struct FastWaveResult {
    pub per_wavelength: usize,
    /// Measured and exact phase speeds (m/s).
    pub speed: f64,
    pub exact: f64,
    /// Largest departure of any particle's `B/ρ` from its start, relative: planar
    /// frozen flux (`B/ρ = Φ/m`) holds it to round-off.
    pub frozen_flux: f64,
    /// Change of the total energy (kinetic + internal + magnetic) over the wave's
    /// energy.
    pub energy_change: f64,
}

/// A standing fast magnetosonic wave across a uniform field, planar: gas with γ = 5/3,
/// ρ = 1 kg/m³, sound speed 1 m/s and Alfvén speed 1 m/s (B = √μ0 T out of the plane),
/// λ = 1 m periodic in x, four rows periodic in y; `v_x = A sin(kx)`, A = 10⁻⁴ m/s.
/// The wave's amplitude `Σ m v_x sin(kx)` goes as `cos(ω t)`; its zero crossings over
/// two periods give `ω`, and the phase speed `ω/k` is compared with `√(c² + v_A²)`.
pub fn fast_wave(per_wavelength: usize) -> Result<FastWaveResult> {
    let s = 1.0 / per_wavelength as f64;
    let ly = 4.0 * s;
    let (gamma, rho, cs, va) = (5.0f64 / 3.0, 1.0f64, 1.0f64, 1.0f64);
    let exact = (cs * cs + va * va).sqrt();
    let (p, b) = (rho * cs * cs / gamma, va * (MU0 * rho).sqrt());
    let end = 2.0 / exact;
    let head = box_head("fast_wave", end, 0.0, 1.0, ly);
    let text = format!(
        r#"{head}[mhd]
[[material]]
name = "gas"
eos = {{ type = "ideal_gas", gamma = {gamma} }}
[[body]]
material = "gas"
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [1.0, {ly}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = {rho}, pressure = {p}, field = {b} }}
"#
    );
    let mut sim = build(&text, "fast_wave.toml")?;
    let k = 2.0 * PI;
    let amplitude = 1e-4;
    for i in 0..sim.particles.len() {
        sim.particles.vx[i] = amplitude * (k * sim.particles.x[i]).sin();
    }
    let ratio0: Vec<f64> = (0..sim.particles.len()).map(|i| sim.particles.bphi[i] / sim.particles.rho[i]).collect();
    let e0 = sim.totals().energy();
    let wave_energy = 0.25 * amplitude * amplitude * rho;
    let mode = |sim: &Simulation| {
        let p = &sim.particles;
        (0..p.len()).map(|i| p.mass[i] * p.vx[i] * (k * p.x[i]).sin()).sum::<f64>()
    };
    let mut crossings = Vec::new();
    let (mut t_prev, mut m_prev) = (sim.time, mode(&sim));
    while sim.time < end {
        sim.step(end).map_err(|e| anyhow!("fast wave: {e}"))?;
        let m = mode(&sim);
        if m_prev * m < 0.0 {
            crossings.push(t_prev + (sim.time - t_prev) * m_prev / (m_prev - m));
        }
        (t_prev, m_prev) = (sim.time, m);
    }
    // Zero crossings come every half period, the first a quarter in.
    let (first, last) = (crossings.first().copied(), crossings.last().copied());
    let (Some(first), Some(last)) = (first, last) else {
        return Err(anyhow!("fast wave: the amplitude never crossed zero"));
    };
    let half_periods = (crossings.len() - 1) as f64;
    let period = if half_periods > 0.0 { 2.0 * (last - first) / half_periods } else { 4.0 * first };
    let p = &sim.particles;
    let frozen_flux = (0..p.len()).map(|i| ((p.bphi[i] / p.rho[i]) / ratio0[i] - 1.0).abs()).fold(0.0, f64::max);
    Ok(FastWaveResult {
        per_wavelength,
        speed: 1.0 / period,
        exact,
        frozen_flux,
        energy_change: (sim.totals().energy() - e0) / (wave_energy * 1.0 * ly),
    })
}

/// `[run]` and `[domain]` of a run to `end` (s) over `[x0, x1] × [0, ly]` (m), its
/// sides `sides` (`xmin`, and `xmax` if any) and both y sides `y_sides`.
fn head(name: &str, geometry: &str, end: f64, (x0, x1, ly): (f64, f64, f64), sides: &[&str], y_sides: &str) -> String {
    let sides: String = ["xmin", "xmax"].iter().zip(sides).map(|(k, v)| format!("{k} = \"{v}\"\n")).collect();
    format!(
        r#"[run]
name = "{name}"
geometry = "{geometry}"
end_time = {end}
[domain]
min = [{x0}, 0.0]
max = [{x1}, {ly}]
{sides}ymin = "{y_sides}"
ymax = "{y_sides}"
"#
    )
}

/// A planar box periodic both ways, `[x0, x1] × [0, ly]` (m), run to `end` (s).
fn box_head(name: &str, end: f64, x0: f64, x1: f64, ly: f64) -> String {
    head(name, "planar", end, (x0, x1, ly), &["periodic", "periodic"], "periodic")
}

/// A column in RZ, `r ∈ [0, r_max]` from the axis and periodic in z over `lz` (m), run
/// to `end` (s).
fn column_head(name: &str, end: f64, r_max: f64, lz: f64) -> String {
    head(name, "axisymmetric", end, (0.0, r_max, lz), &["axis"], "periodic")
}

/// `[mhd]` with the lines `mhd`, an ideal gas `name` (γ `gamma`, then the material's
/// lines `extra`) and one body of it over `[0, max]` (m) on a square lattice of
/// `spacing` (m), its state's inline table `state`.
fn gas_body(mhd: &str, name: &str, gamma: f64, extra: &str, max: [f64; 2], spacing: f64, state: &str) -> String {
    format!(
        r#"[mhd]
{mhd}
[[material]]
name = "{name}"
eos = {{ type = "ideal_gas", gamma = {gamma} }}
{extra}[[body]]
material = "{name}"
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [{}, {}] }}
lattice = {{ type = "square", spacing = {spacing} }}
state = {{ {state} }}
"#,
        max[0], max[1]
    )
}

#[derive(Clone, Debug)]
pub struct EquilibriumResult {
    pub per_radius: usize,
    pub particles: usize,
    /// Alfvén transit times run, and the transit time `a/v_A` (s), `v_A` from the
    /// peak field `μ0 I/(4π a)` and the density on the axis.
    pub transits: f64,
    pub transit_time: f64,
    /// Largest mass-weighted L1 departure of the density from the profile,
    /// `Σ m |ρ/ρ_B(r) − 1| / Σ m`, over samples every transit time.
    pub density_drift: f64,
    /// Largest speed at the end over the Alfvén speed.
    pub max_speed: f64,
    /// Change of the energy balance (kinetic + internal + magnetic − delivered) over
    /// the initial energy.
    pub energy_change: f64,
    /// Relative change of the total magnetic flux Σ Φ.
    pub flux_change: f64,
}

/// The profiles' radius a (m), current (A) and density on the axis (kg/m³).
const A: f64 = 2.0e-3;
const CURRENT: f64 = 1.0e6;
const RHO0: f64 = 1.0;

/// A pinch equilibrium (ρ0 = 1 kg/m³ on the axis, a = 2 mm, I = 1 MA, γ = 5/3):
/// Bennett's out to `outer` radii a, or the uniform current's out to a (`outer` 1).
/// Its free surface is held by the field of the current it encloses and by a halo at
/// its edge pressure (`[mhd]`'s `ambient_pressure`); `rows` rows periodic in z,
/// `per_radius` particles across a.
pub fn equilibrium_text(bennett: bool, per_radius: usize, outer: f64, rows: usize, transits: f64) -> (String, f64) {
    let (a, current, rho0) = (A, CURRENT, RHO0);
    let s = a / per_radius as f64;
    let big_r = outer * a;
    let lz = rows as f64 * s;
    let profile = profile(bennett);
    let enclosed = mhd::line_current_field(1.0, big_r).recip() * profile.state(big_r).2;
    let (_, edge_pressure, _) = profile.state(big_r);
    let kind = if bennett { "bennett" } else { "uniform_current" };
    let transit = a / (mhd::line_current_field(current, a) * 0.5 / (MU0 * rho0).sqrt());
    let head = column_head(kind, transits * transit, big_r, lz);
    (
        format!(
            r#"# A Z-pinch equilibrium at rest (plasma.md): nothing should move.
{head}[mhd]
current = {{ type = "constant", value = {enclosed} }}   # A: the current inside R
ambient_pressure = {edge_pressure}                      # Pa: the profile's at R
[[material]]
name = "plasma"
eos = {{ type = "ideal_gas", gamma = 1.6666666666666667 }}
[[body]]
material = "plasma"
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [{big_r}, {lz}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = {rho0}, pinch = {{ type = "{kind}", current = {current}, radius = {a} }} }}
"#
        ),
        transit,
    )
}

fn profile(bennett: bool) -> Pinch {
    if bennett {
        Pinch::Bennett { current: CURRENT, radius: A }
    } else {
        Pinch::UniformCurrent { current: CURRENT, radius: A }
    }
}

pub fn equilibrium(
    bennett: bool,
    per_radius: usize,
    outer: f64,
    rows: usize,
    transits: f64,
) -> Result<EquilibriumResult> {
    let (text, transit) = equilibrium_text(bennett, per_radius, outer, rows, transits);
    let mut sim = build(&text, "equilibrium.toml")?;
    let (a, current) = (A, CURRENT);
    let profile = profile(bennett);
    let drift = |sim: &Simulation| {
        let p = &sim.particles;
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..p.len() {
            num += p.mass[i] * (p.rho[i] / profile.state(p.x[i]).0 - 1.0).abs();
            den += p.mass[i];
        }
        num / den
    };
    let flux0: f64 = sim.particles.flux.iter().sum();
    let e0 = sim.totals();
    let mut worst = 0.0f64;
    for k in 1..=transits.ceil() as usize {
        let t = (k as f64 * transit).min(transits * transit);
        run_steps(&mut sim, t)?;
        worst = worst.max(drift(&sim));
    }
    let p = &sim.particles;
    let va = mhd::line_current_field(current, a) * 0.5 / MU0.sqrt();
    let max_speed = (0..p.len()).map(|i| p.vx[i].hypot(p.vy[i])).fold(0.0, f64::max) / va;
    let flux1: f64 = p.flux.iter().sum();
    let e1 = sim.totals();
    Ok(EquilibriumResult {
        per_radius,
        particles: p.len(),
        transits,
        transit_time: transit,
        density_drift: worst,
        max_speed,
        energy_change: (e1.balance() - e0.balance()) / e0.energy(),
        flux_change: (flux1 - flux0) / flux0,
    })
}

#[derive(Clone, Debug)]
pub struct ImplosionResult {
    pub spacing: f64,
    pub particles: usize,
    /// `(t, R_sim, R_snowplow)` (s, m, m): the pinch's outer radius (the mass-weighted
    /// radius of its outermost ring of particles) beside the snowplow's sheet.
    pub trajectory: Vec<(f64, f64, f64)>,
    /// Largest |R_sim/R_snowplow − 1| while the snowplow's radius is above 0.1 R0.
    pub worst: f64,
    /// The same of the radius of 90 % of the mass, from when the sheet is inside
    /// √0.9 R0 (where the snowplow's own 90 % is on its sheet).
    pub mass_worst: f64,
    /// Energy balance (kinetic + internal + magnetic − delivered) at the end over the
    /// energy delivered.
    pub energy_change: f64,
}

/// The particles' places (m) and masses (kg) a pinch's radii are measured from: a
/// simulation's own, or the whole cloud of a distributed run's ranks.
#[derive(Clone, Copy)]
pub struct Cloud<'a> {
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub mass: &'a [f64],
}

impl<'a> Cloud<'a> {
    pub fn of(p: &'a hefp_core::Particles) -> Cloud<'a> {
        Cloud { x: &p.x, y: &p.y, mass: &p.mass }
    }
}

/// The outer radius of the pinch: the mass-weighted mean radius of the particles whose
/// radius is within a spacing of the largest (over the whole column).
fn outer_radius(c: Cloud, spacing: f64) -> f64 {
    let rmax = c.x.iter().copied().fold(0.0, f64::max);
    let (mut sum, mut w) = (0.0, 0.0);
    for i in 0..c.x.len() {
        if c.x[i] > rmax - spacing {
            sum += c.mass[i] * c.x[i];
            w += c.mass[i];
        }
    }
    if w > 0.0 {
        sum / w
    } else {
        0.0
    }
}

/// Share of a column's mass inside its mass radius.
const MASS_FRACTION: f64 = 0.9;

/// The radius (m) inside which [`MASS_FRACTION`] of the pinch's mass lies, of the
/// particles within `band` (mid-height and half-height, m) if given; `sorted` is
/// workspace.
fn mass_radius(c: Cloud, band: Option<(f64, f64)>, sorted: &mut Vec<(f64, f64)>) -> f64 {
    sorted.clear();
    sorted.extend(
        (0..c.x.len())
            .filter(|&i| band.is_none_or(|(mid, half)| (c.y[i] - mid).abs() < half))
            .map(|i| (c.x[i], c.mass[i])),
    );
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let total: f64 = sorted.iter().map(|s| s.1).sum();
    let mut inside = 0.0;
    sorted
        .iter()
        .find(|s| {
            inside += s.1;
            inside >= MASS_FRACTION * total
        })
        .map_or(f64::NAN, |s| s.0)
}

/// A current-driven pinch's radius through a run, beside the snowplow model of its
/// column (R0 its outer radius at the start, ρ0 its mean density, the run's current):
/// `hefp run` writes it as `pinch_radius.csv` and `pinch_radius.png` for an
/// axisymmetric scenario driven by a current. Three radii: the outer one (as
/// [`implosion`]'s: the mass-weighted mean radius of the particles within a spacing of
/// the outermost, plus half a spacing; the spacing here the particles' median at the
/// start), and the radius inside which 90 % of the mass lies,
/// of the whole column and of its middle tenth in z (where the gallery's necks are; at
/// least a spacing either side of mid-height). A
/// blown-off layer carries the outer radius out with it; the mass radii follow the
/// shell.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RadiusTrack {
    /// R0 (m), ρ0 (kg/m³) and the particles' spacing (m) at the start.
    pub r0: f64,
    pub rho0: f64,
    pub spacing: f64,
    /// Mid-height (m) and half the middle band's height (m).
    pub mid: f64,
    pub half_band: f64,
    /// `time_s,outer_m,mass_radius_m,mass_radius_mid_m` rows, one per step.
    pub csv: String,
    #[serde(skip)]
    sorted: Vec<(f64, f64)>,
}

pub const RADIUS_HEADER: &str = "time_s,outer_m,mass_radius_m,mass_radius_mid_m\n";

impl RadiusTrack {
    /// The track of a simulation at its start: `None` unless it is axisymmetric and
    /// driven by a current.
    pub fn of(sim: &Simulation) -> Option<RadiusTrack> {
        let p = &sim.particles;
        if !RadiusTrack::wanted(sim) || p.is_empty() {
            return None;
        }
        let mut h = p.h.clone();
        h.sort_by(f64::total_cmp);
        let spacing = h[h.len() / 2];
        let mass: f64 = p.mass.iter().sum();
        let rho0 = p.mass.iter().zip(&p.rho).map(|(m, r)| m * r).sum::<f64>() / mass;
        let [y0, y1] = [sim.domain.min[1], sim.domain.max[1]];
        let mut track = RadiusTrack {
            r0: outer_radius(Cloud::of(p), spacing) + 0.5 * spacing,
            rho0,
            spacing,
            mid: 0.5 * (y0 + y1),
            half_band: (0.05 * (y1 - y0)).max(spacing),
            csv: RADIUS_HEADER.to_string(),
            sorted: Vec::new(),
        };
        track.record(sim.time, Cloud::of(p));
        Some(track)
    }

    /// Whether a run of `sim` keeps a track: axisymmetric and driven by a current.
    pub fn wanted(sim: &Simulation) -> bool {
        sim.geometry.is_axisymmetric() && sim.mhd.as_ref().is_some_and(|m| m.current.is_some())
    }

    /// Appends the radii of the whole `cloud` at time `time` (s).
    pub fn record(&mut self, time: f64, cloud: Cloud) {
        let outer = outer_radius(cloud, self.spacing) + 0.5 * self.spacing;
        let whole = mass_radius(cloud, None, &mut self.sorted);
        let middle = mass_radius(cloud, Some((self.mid, self.half_band)), &mut self.sorted);
        let _ = writeln!(self.csv, "{:.9e},{:.9e},{:.9e},{:.9e}", time, outer, whole, middle);
    }

    /// Writes `pinch_radius.csv` and `pinch_radius.png` into `dir`, the snowplow's
    /// sheet to `end` (s) with the run's current.
    pub fn write(&self, dir: &std::path::Path, sim: &Simulation, end: f64) -> Result<()> {
        hefp_output::atomic::write(&dir.join("pinch_radius.csv"), self.csv.as_bytes())?;
        let Some(current) = sim.mhd.as_ref().and_then(|m| m.current.clone()) else { return Ok(()) };
        let sheet = snowplow::trajectory(self.rho0, self.r0, |t| current.at(t), 0.01 * self.r0, end, 20_000);
        let rows: Vec<Vec<f64>> =
            self.csv.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect()).collect();
        let column = |k: usize| -> (Vec<f64>, Vec<f64>) { rows.iter().map(|r| (1e6 * r[0], 1e3 * r[k])).unzip() };
        let (sx, sy): (Vec<f64>, Vec<f64>) = sheet.iter().map(|s| (1e6 * s.0, 1e3 * s.1)).unzip();
        let ((ox, oy), (wx, wy), (mx, my)) = (column(1), column(2), column(3));
        use hefp_output::lineplot::{render_lines, Series, SeriesStyle};
        render_lines(
            &dir.join("pinch_radius.png"),
            &format!(
                "pinch radius against the snowplow model (R0 = {:.1} mm, ρ0 = {:.3} kg/m³)",
                1e3 * self.r0,
                self.rho0
            ),
            "t [µs]",
            "R [mm]",
            &[
                Series { label: "snowplow", x: &sx, y: &sy, style: SeriesStyle::Line },
                Series { label: "outer radius", x: &ox, y: &oy, style: SeriesStyle::Line },
                Series { label: "90 % of the mass", x: &wx, y: &wy, style: SeriesStyle::Line },
                Series { label: "90 % of the mass, mid-height", x: &mx, y: &my, style: SeriesStyle::Line },
            ],
            false,
        )
        .map_err(|e| anyhow!("pinch radius plot: {e}"))
    }
}

/// Runs a neon pinch scenario (the seed's, spec §5) to `end` (s), sampling its outer
/// radius every `every` (s) against the snowplow model with the same current.
pub fn implosion(text: &str, name: &str, end: f64, every: f64) -> Result<ImplosionResult> {
    let scenario = Scenario::parse(text, name).map_err(|e| anyhow!("{e}"))?;
    let mhd = scenario.mhd.clone().ok_or_else(|| anyhow!("{name}: no [mhd] table"))?;
    let current = mhd.current.clone().ok_or_else(|| anyhow!("{name}: the drive is not a current"))?;
    let body = scenario.bodies.first().ok_or_else(|| anyhow!("{name}: no body"))?;
    let spacing = body.lattice.spacing;
    let rho0 = body.state.density;
    let mut sim = scenario.build().map_err(|e| anyhow!("{e}"))?;
    let r0 = outer_radius(Cloud::of(&sim.particles), spacing) + 0.5 * spacing;
    let sheet = snowplow::trajectory(rho0, r0, |t| current.at(t), 0.01 * r0, end, 200_000);
    let e0 = sim.totals().balance();
    let mut trajectory = Vec::new();
    let (mut worst, mut mass_worst) = (0.0f64, 0.0f64);
    let mut sorted = Vec::new();
    let mut t = 0.0;
    while t < end {
        t = (t + every).min(end);
        run_steps(&mut sim, t)?;
        let r = outer_radius(Cloud::of(&sim.particles), spacing) + 0.5 * spacing;
        let Some(exact) = snowplow::radius_at(&sheet, t) else { break };
        trajectory.push((t, r, exact));
        if exact > 0.1 * r0 {
            worst = worst.max((r / exact - 1.0).abs());
            if exact < MASS_FRACTION.sqrt() * r0 {
                mass_worst =
                    mass_worst.max((mass_radius(Cloud::of(&sim.particles), None, &mut sorted) / exact - 1.0).abs());
            }
        }
    }
    let totals = sim.totals();
    Ok(ImplosionResult {
        spacing,
        particles: sim.particles.len(),
        trajectory,
        worst,
        mass_worst,
        energy_change: (totals.balance() - e0) / totals.driven.abs().max(f64::MIN_POSITIVE),
    })
}

/// The seed's neon column without its neck (`pinch_ideal.toml`'s current, density and
/// pressure; ratio of specific heats `gamma`, 5/3 for the seed's), `per_radius`
/// particles across R0 = 2.5 cm and `rows` rows periodic in z: a one-dimensional
/// implosion, to be compared with the snowplow model. The snowplow's sheet holds all
/// the gas it sweeps; a gas with γ = 5/3 shocks to only 4 times its density, and the
/// pressure of the thick shell (its hoop force) slows it: γ near 1 is the snowplow's
/// limit. `ionising` gives the gas two temperatures and neon's ionisation from z0 = 0.1
/// (`pinch_nonideal.toml`'s), the electrons paying the ionisation energy the shock
/// gives them; no resistivity, so the field stays on the surface.
pub fn column_text(per_radius: usize, rows: usize, end: f64, gamma: f64, ionising: bool) -> String {
    let r0 = 0.025;
    let s = r0 / per_radius as f64;
    let lz = rows as f64 * s;
    let current = r#"current = { type = "pulse", peak = 1.5e6, rise = 1.0e-7, fall = 9.0e-7 }"#;
    let (mhd, material) = if ionising {
        (
            format!(
                "{current}\nplasma = {{ ion_mass = 3.35e-26, charge = 0.1 }}\ntwo_temperature = true\nionisation = {{ element = \"neon\" }}"
            ),
            "specific_heat = 680.0\n",
        )
    } else {
        (current.to_string(), "")
    };
    let body = gas_body(&mhd, "neon", gamma, material, [r0, lz], s, "density = 0.1, pressure = 9.07e4");
    format!(
        "# The seed's neon pinch without its neck: a 1D implosion.\n{}{body}",
        column_head("pinch_column", end, 0.03, lz)
    )
}

#[derive(Clone, Debug)]
pub struct DiffusionResult {
    pub per_radius: usize,
    pub particles: usize,
    pub steps: u64,
    /// Largest diffusion number `D Δt/h²` of the run's steps: how far past an
    /// explicit scheme's limit (1/4) the implicit one went.
    pub diffusion_number: f64,
    /// `Σ V |B − B_exact| / Σ V |B_exact|` at the end, inside twice the final
    /// diffusion radius.
    pub l1: f64,
    /// Change of the energy balance (kinetic + internal + magnetic − delivered) over
    /// the Joule heat.
    pub energy_change: f64,
    /// Joule heat over the run (J).
    pub heat: f64,
}

/// Resistive diffusion of a line current (plasma.md): a current `I` on the axis of a
/// uniform medium of resistivity η spreads as `B = (μ0 I/(2π r)) (1 − exp(−r²/(4 D t)))`,
/// `D = η/μ0`. The field is laid at `t0` (diffusion radius `√(4 D t0)` = 2 mm) and run
/// to `4 t0` (4 mm) in RZ, out to 16 mm, four rows periodic in z, `per_radius`
/// particles across the first radius. D = 10 m²/s, `I` = 1 kA: the field's pressure
/// (4 kPa at 2 mm) is 4 × 10⁻⁴ of the gas's, which stays at rest. The gas's sound speed,
/// 12.5 km/s, sets steps with `D Δt/h² ≈ 2` at 16 per radius.
pub fn diffusion(per_radius: usize) -> Result<DiffusionResult> {
    let (a0, current, d) = (2.0e-3f64, 1.0e3f64, 10.0f64);
    let eta = d * MU0;
    let t0 = a0 * a0 / (4.0 * d);
    let t1 = 4.0 * t0;
    let s = a0 / per_radius as f64;
    let (big_r, lz) = (8.0 * a0, 4.0 * s);
    let (rho, c, gamma) = (0.1f64, 12.5e3f64, 5.0f64 / 3.0);
    let p = rho * c * c / gamma;
    let head = column_head("line_current_diffusion", t1, big_r, lz);
    let text = format!(
        r#"{head}[mhd]
current = {{ type = "constant", value = {current} }}
ambient_pressure = {p}
resistivity = {{ type = "constant", value = {eta} }}
[[material]]
name = "gas"
eos = {{ type = "ideal_gas", gamma = {gamma} }}
[[body]]
material = "gas"
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [{big_r}, {lz}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = {rho}, pressure = {p}, field = 1.0 }}
"#
    );
    let mut sim = build(&text, "line_current_diffusion.toml")?;
    let exact = |r: f64, t: f64| mhd::line_current_field(current, r) * (-(-r * r / (4.0 * d * t)).exp_m1());
    // The state's uniform 1 T laid the flux Φ = B a through each cell: scale it to the
    // profile at t0.
    {
        let p = &mut sim.particles;
        for i in 0..p.len() {
            let b = exact(p.x[i], t0);
            p.flux[i] *= b / p.bphi[i];
            p.bphi[i] = b;
            p.emag[i] = mhd::pressure(b) / p.rho[i];
        }
    }
    sim.time = t0;
    let e0 = sim.totals();
    let mut worst = 0.0f64;
    while sim.time < t1 {
        let report = sim.step(t1).map_err(|e| anyhow!("line current diffusion: {e}"))?;
        worst = worst.max(d * report.dt.dt / (s * s));
    }
    let e1 = sim.totals();
    let p = &sim.particles;
    let reach = 2.0 * (4.0 * d * t1).sqrt();
    let (mut num, mut den) = (0.0, 0.0);
    for i in (0..p.len()).filter(|&i| p.x[i] < reach) {
        let (v, b) = (p.mass[i] / p.rho[i], exact(p.x[i], t1));
        num += v * (p.bphi[i] - b).abs();
        den += v * b.abs();
    }
    let heat = (e1.internal - e0.internal) + (e1.kinetic - e0.kinetic);
    Ok(DiffusionResult {
        per_radius,
        particles: p.len(),
        steps: sim.step,
        diffusion_number: worst,
        l1: num / den,
        energy_change: (e1.balance() - e0.balance()) / heat,
        heat,
    })
}

#[derive(Clone, Debug)]
pub struct MagnetisedNohResult {
    pub per_radius: usize,
    pub particles: usize,
    pub steps: u64,
    /// The shock speed (m/s): the slope of the measured shock radius over the samples,
    /// and the exact one.
    pub shock_speed: f64,
    pub shock_speed_exact: f64,
    /// The shocked gas's mean density between 0.7 and 0.9 of the exact shock radius
    /// over the exact one's there, at the end (the compression, as measured).
    pub compression: f64,
    /// The exact jump `ρ2/ρ1` and inflow `V0/V_s`.
    pub jump: f64,
    pub inflow: f64,
    /// `(t, r_s, r_s exact)` (s, m, m).
    pub samples: Vec<(f64, f64, f64)>,
    /// Change of the energy balance (the totals less what the surface's field
    /// delivered) over the energy at the start.
    pub energy_change: f64,
}

/// The Z-pinch Noh problem (Velikovich et al. 2012; [`hefp_exact::magnetised_noh`]):
/// cold gas (γ = 5/3) with `ρ = ρ_R (r/R)²` and `B_φ = B_R r/R` (a uniform current
/// density, χ = 1) flowing in at `V0` towards the axis, `v_A = B_R/√(μ0 ρ_R)` equal to
/// the shock speed `V_s` = 10 km/s (`V0 = 5.33 V_s`, the inflow that stagnates behind
/// it); R = 0.1 m, ρ_R = 1 kg/m³, run to `t = R/(8 V_s)`, when the shock is at R/8
/// and the gas it holds came from inside 0.8 R. `per_radius` particles across R, four
/// rows periodic in z. The outer surface feels the exact field of the inflow's edge,
/// as the current `I = 2π r_e B_e/μ0` along its exact path. The shock's radius is
/// the outermost radius (in rings) where the pressure passes half the exact
/// post-shock pressure, sampled 10 times from `t/3`.
pub fn magnetised_noh(per_radius: usize) -> Result<MagnetisedNohResult> {
    use hefp_exact::magnetised_noh::solve;
    let (chi, gamma, alfven) = (1.0f64, 5.0f64 / 3.0, 1.0f64);
    let solution = solve(chi, gamma, alfven).map_err(|e| anyhow!("the magnetised Noh solution: {e}"))?;
    let (big_r, rho_r, vs) = (0.1f64, 1.0f64, 1.0e4f64);
    let v0 = vs * solution.inflow;
    let b_r = vs * alfven * (MU0 * rho_r).sqrt();
    let end = big_r / (8.0 * vs);
    let exact = |r: f64, t: f64| {
        if t > 0.0 {
            solution.state(r, t, v0, rho_r, big_r)
        } else {
            (rho_r * (r / big_r).powf(2.0 * chi), -v0, b_r * (r / big_r).powf(chi), 0.0)
        }
    };
    // The edge's path, dr/dt = v(r, t), by RK4; the current that makes its field.
    let n = 500;
    let dt = 1.1 * end / n as f64;
    let (mut r, mut t) = (big_r, 0.0);
    let mut points = Vec::with_capacity(n + 1);
    for _ in 0..=n {
        points.push(format!("[{t:e}, {:e}]", 2.0 * PI * r * exact(r, t).2 / MU0));
        let k1 = exact(r, t).1;
        let k2 = exact(r + 0.5 * dt * k1, t + 0.5 * dt).1;
        let k3 = exact(r + 0.5 * dt * k2, t + 0.5 * dt).1;
        let k4 = exact(r + dt * k3, t + dt).1;
        r += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        t += dt;
    }
    let s = big_r / per_radius as f64;
    let lz = 4.0 * s;
    let head = column_head("magnetised_noh", end, big_r, lz);
    // Cold: a pressure 1.3 × 10⁻⁴ of the field's.
    let e0 = 1e-4 * (alfven * vs).powi(2);
    let text = head
        + &gas_body(
            &format!("current = {{ type = \"table\", points = [{}] }}", points.join(", ")),
            "gas",
            gamma,
            "",
            [big_r, lz],
            s,
            &format!("density = 1.0, energy = {e0}, field = 1.0, velocity = [{}, 0.0]", -v0),
        );
    let mut sim = build(&text, "magnetised_noh.toml")?;
    // The uniform state's 1 kg/m³ and 1 T laid the masses and fluxes: scale them to
    // the profiles.
    {
        let p = &mut sim.particles;
        for i in 0..p.len() {
            let (rho, _, b, _) = exact(p.x[i], 0.0);
            p.mass[i] *= rho / p.rho[i];
            p.rho[i] = rho;
            p.flux[i] *= b / p.bphi[i];
            p.bphi[i] = b;
            p.emag[i] = mhd::pressure(b) / rho;
        }
    }
    sim.update_eos();
    let balance0 = sim.totals();
    let post = |t: f64| {
        let (_, _, _, p2) = exact(0.999 * vs * t, t);
        p2
    };
    let mut samples = Vec::new();
    for k in 0..10 {
        let t = end * (1.0 / 3.0 + k as f64 * (2.0 / 3.0) / 9.0);
        run_steps(&mut sim, t).map_err(|e| anyhow!("magnetised Noh: {e}"))?;
        // Ring means of the pressure, outermost first.
        let p = &sim.particles;
        let bins = (big_r / s).ceil() as usize + 1;
        let mut sum = vec![(0.0, 0.0, 0usize); bins];
        for i in 0..p.len() {
            let b = ((p.x[i] / s) as usize).min(bins - 1);
            sum[b].0 += p.x[i];
            sum[b].1 += p.p[i];
            sum[b].2 += 1;
        }
        let rings: Vec<(f64, f64)> =
            sum.iter().filter(|b| b.2 > 0).map(|b| (b.0 / b.2 as f64, b.1 / b.2 as f64)).collect();
        let half = 0.5 * post(sim.time);
        let k = rings.iter().rposition(|&(_, p)| p > half).ok_or_else(|| anyhow!("no shock at {t} s"))?;
        let r_s = match rings.get(k + 1) {
            Some(&(r1, p1)) => {
                let (r0, p0) = rings[k];
                r0 + (r1 - r0) * (p0 - half) / (p0 - p1)
            }
            None => rings[k].0,
        };
        samples.push((sim.time, r_s, vs * sim.time));
    }
    let count = samples.len() as f64;
    let (mt, mr) = (samples.iter().map(|q| q.0).sum::<f64>() / count, samples.iter().map(|q| q.1).sum::<f64>() / count);
    let slope = samples.iter().map(|q| (q.0 - mt) * (q.1 - mr)).sum::<f64>()
        / samples.iter().map(|q| (q.0 - mt).powi(2)).sum::<f64>();
    let p = &sim.particles;
    let r_s = vs * sim.time;
    let band = |r: f64| (0.7 * r_s..0.9 * r_s).contains(&r);
    let (mut measured, mut expected) = (0.0, 0.0);
    for i in (0..p.len()).filter(|&i| band(p.x[i])) {
        measured += p.rho[i];
        expected += exact(p.x[i], sim.time).0;
    }
    Ok(MagnetisedNohResult {
        per_radius,
        particles: p.len(),
        steps: sim.step,
        shock_speed: slope,
        shock_speed_exact: vs,
        compression: measured / expected,
        jump: solution.compression,
        inflow: solution.inflow,
        samples,
        energy_change: (sim.totals().balance() - balance0.balance()) / balance0.energy(),
    })
}

#[derive(Clone, Debug)]
pub struct SausageResult {
    pub per_radius: usize,
    /// `ka` of the mode.
    pub ka: f64,
    pub particles: usize,
    /// Measured and sharp-boundary growth rates (1/s).
    pub growth: f64,
    pub exact: f64,
    /// `(t γ_exact, A/A0)`: the surface ripple's amplitude against time.
    pub samples: Vec<(f64, f64)>,
}

/// The m = 0 instability of a sharp-boundary pinch (plasma.md; [`hefp_exact::sausage`]):
/// a field-free column, a = 2 mm, ρ = 1 kg/m³, at the uniform pressure `B_a²/(2μ0)` of
/// the 1 MA current's field on its surface (B_a = 100 T, v_A = 89 km/s), in RZ and
/// periodic over one wavelength `2π a/ka` in z, `per_radius` particles across a. The
/// particles are displaced by the incompressible eigenmode with surface amplitude
/// 0.002 a and let go at rest; the amplitude of the outermost column's ripple,
/// `A = (2/N) Σ x cos(kz)`, then goes as `A0 cosh(γ t)`. γ is the least-squares slope
/// of `acosh(A/A0)` against t over the samples with A/A0 between 1.2 and 30.
pub fn sausage(per_radius: usize, ka: f64) -> Result<SausageResult> {
    let (a, current, rho) = (2.0e-3f64, 1.0e6f64, 1.0f64);
    let b = mhd::line_current_field(current, a);
    let va = b / (MU0 * rho).sqrt();
    let k = ka / a;
    let exact = hefp_exact::sausage::growth_rate(va, a, k);
    let s = a / per_radius as f64;
    let lz = 2.0 * PI / k;
    let end = 3.5 / exact;
    let p = mhd::pressure(b);
    let head = column_head("sausage", end, 3.0 * a, lz);
    let text = format!(
        r#"{head}[mhd]
current = {{ type = "constant", value = {current} }}
[[material]]
name = "plasma"
eos = {{ type = "ideal_gas", gamma = 1.6666666666666667 }}
[[body]]
material = "plasma"
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [{a}, {lz}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = {rho}, pressure = {p} }}
"#
    );
    let mut sim = build(&text, "sausage.toml")?;
    let eps = 0.002 * a;
    let surface: Vec<u64> = {
        let p = &mut sim.particles;
        let mut ids = Vec::new();
        for i in 0..p.len() {
            if p.x[i] > a - s {
                ids.push(p.id[i]);
            }
            let (dr, dz) = hefp_exact::sausage::displacement(eps, a, k, p.x[i], p.y[i]);
            p.x[i] += dr;
            p.y[i] += dz;
        }
        ids
    };
    let amplitude = |sim: &Simulation| {
        let p = &sim.particles;
        let (mut sum, mut n) = (0.0, 0usize);
        for i in (0..p.len()).filter(|&i| surface.contains(&p.id[i])) {
            sum += p.x[i] * (k * p.y[i]).cos();
            n += 1;
        }
        2.0 * sum / n as f64
    };
    let a0 = amplitude(&sim);
    let mut samples = Vec::new();
    let every = 0.1 / exact;
    for step in 1..=35 {
        run_steps(&mut sim, (step as f64 * every).min(end))?;
        samples.push((sim.time * exact, amplitude(&sim) / a0));
    }
    let fit: Vec<(f64, f64)> =
        samples.iter().filter(|s| (1.2..30.0).contains(&s.1)).map(|&(t, r)| (t / exact, r.acosh())).collect();
    let growth = fit.iter().map(|(t, y)| t * y).sum::<f64>() / fit.iter().map(|(t, _)| t * t).sum::<f64>();
    Ok(SausageResult { per_radius, ka, particles: sim.particles.len(), growth, exact, samples })
}

/// A periodic planar box of 4 × 4 neon particles of `spacing` (m) at rest, density
/// `rho` (kg/m³) and specific energy `e0` (J/kg), with specific heat `cv` (J/(kg K)),
/// run to `end` (s), its `[mhd]` table's lines `mhd`.
fn neon_box(name: &str, end: f64, spacing: f64, mhd: &str, (rho, e0, cv): (f64, f64, f64)) -> String {
    let l = 4.0 * spacing;
    box_head(name, end, 0.0, l, l)
        + &gas_body(
            mhd,
            "neon",
            5.0 / 3.0,
            &format!("specific_heat = {cv}\n"),
            [l, l],
            spacing,
            &format!("density = {rho}, energy = {e0}"),
        )
}

/// Advances `y` of `dy/dt = rate(y)` from `t0` to `t1` (s) by fourth-order
/// Runge–Kutta in steps of at most `h_max` (s).
fn rk4(rate: impl Fn((f64, f64)) -> (f64, f64), y: &mut (f64, f64), t0: f64, t1: f64, h_max: f64) {
    let n = ((t1 - t0) / h_max).ceil().max(1.0);
    let h = (t1 - t0) / n;
    for _ in 0..n as usize {
        let k1 = rate(*y);
        let k2 = rate((y.0 + 0.5 * h * k1.0, y.1 + 0.5 * h * k1.1));
        let k3 = rate((y.0 + 0.5 * h * k2.0, y.1 + 0.5 * h * k2.1));
        let k4 = rate((y.0 + h * k3.0, y.1 + h * k3.1));
        y.0 += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        y.1 += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
    }
}

#[derive(Clone, Debug)]
pub struct RelaxationResult {
    pub steps: u64,
    /// Largest `(1 + Z) ν Δt` of the steps (ν at the start).
    pub stiffness: f64,
    /// Largest |T/T_ode − 1| of T_e and T_i over the samples.
    pub worst: f64,
    /// `(t, T_e, T_i, T_e ode, T_i ode)` (s, K).
    pub samples: Vec<(f64, f64, f64, f64, f64)>,
    /// Change of the total energy over its start.
    pub energy_change: f64,
}

/// Two-temperature relaxation of a uniform neon plasma at rest (ρ = 0.1 kg/m³, Z = 8
/// fixed, T_e = 100 eV, T_i = 10 eV at the start; 4 × 4 particles of `spacing` (m),
/// periodic, planar) against the ODE `dT_e/dt = −ν ΔT`, `dT_i/dt = Z ν ΔT`
/// ([`hefp_core::two_temperature`]) integrated by fourth-order Runge–Kutta in 10⁵
/// steps, over 3 ns (about 4.5 of ΔT's e-folding times, 0.66 ns at the start).
pub fn relaxation(spacing: f64) -> Result<RelaxationResult> {
    use hefp_core::resistivity::{Plasma, KELVIN_PER_EV};
    use hefp_core::two_temperature::exchange_rate;
    let plasma = Plasma { ion_mass: 3.35e-26, charge: 8.0 };
    let (rho, z, gamma) = (0.1f64, 8.0f64, 5.0f64 / 3.0);
    let cv = (1.0 + z) * hefp_core::resistivity::BOLTZMANN / ((gamma - 1.0) * plasma.ion_mass);
    let ci = cv / (1.0 + z);
    let (te0, ti0) = (100.0 * KELVIN_PER_EV, 10.0 * KELVIN_PER_EV);
    let e0 = ci * (z * te0 + ti0);
    let end = 3.0e-9;
    let mhd = format!("plasma = {{ ion_mass = {}, charge = {z} }}\ntwo_temperature = true", plasma.ion_mass);
    let text = neon_box("two_temperature_relaxation", end, spacing, &mhd, (rho, e0, cv));
    let mut sim = build(&text, "relaxation.toml")?;
    for ee in sim.particles.e_electron.iter_mut() {
        *ee = z * ci * te0;
    }
    let total0 = sim.totals().energy();
    // The reference: (T_e, T_i) by RK4.
    let rate = |(te, ti): (f64, f64)| {
        let nu = exchange_rate(&plasma, rho, te, ti);
        (-nu * (te - ti), z * nu * (te - ti))
    };
    let (mut reference, mut t_reference) = ((te0, ti0), 0.0);
    let (mut samples, mut worst, mut stiffness) = (Vec::new(), 0.0f64, 0.0f64);
    for k in 1..=6 {
        let t = k as f64 * end / 6.0;
        while sim.time < t {
            let (te, ti) = sim.electron_and_ion_temperatures(0);
            let report = sim.step(t).map_err(|e| anyhow!("two-temperature relaxation: {e}"))?;
            stiffness = stiffness.max((1.0 + z) * exchange_rate(&plasma, rho, te, ti) * report.dt.dt);
        }
        let (te, ti) = sim.electron_and_ion_temperatures(0);
        rk4(rate, &mut reference, t_reference, sim.time, end * 1e-5);
        t_reference = sim.time;
        let (te_ode, ti_ode) = reference;
        worst = worst.max((te / te_ode - 1.0).abs()).max((ti / ti_ode - 1.0).abs());
        samples.push((sim.time, te, ti, te_ode, ti_ode));
    }
    Ok(RelaxationResult {
        steps: sim.step,
        stiffness,
        worst,
        samples,
        energy_change: sim.totals().energy() / total0 - 1.0,
    })
}

#[derive(Clone, Debug)]
pub struct IonisationResult {
    pub steps: u64,
    /// Largest |z/z_ode − 1| and |T_e/T_e,ode − 1| over the samples.
    pub worst_charge: f64,
    pub worst_temperature: f64,
    /// `(t, z, T_e, T_i, z ode, T_e ode)` (s, -, K, K, -, K).
    pub samples: Vec<(f64, f64, f64, f64, f64, f64)>,
    /// The equilibrium the energy allows, `T_e = T_i` and `dz/dt = 0`: `(z, T)` (-, K).
    pub equilibrium: (f64, f64),
    /// Largest spread of z between the particles at the end (they are alike).
    pub spread: f64,
    /// Change of the total energy, ionisation's included, over its start.
    pub energy_change: f64,
}

/// Ionisation of a uniform neon plasma at rest (ρ = 0.1 kg/m³, n_i = 3 × 10²⁴ m⁻³,
/// z = 0.1 and T_e = T_i = 300 eV at the start; 4 × 4 particles of `spacing` (m),
/// periodic, planar, two temperatures) for 40 ns: the electrons pay for the charge
/// and the ions heat them. Against the ODE of `(z, e_e)`,
/// `dz/dt = F(z, T_e)`, `de_e/dt = −J(z) (e/m_i) dz/dt − z c_i ν (T_e − T_i)`
/// ([`hefp_core::ionisation`], [`hefp_core::two_temperature`]) by fourth-order
/// Runge–Kutta at 2 × 10⁷ steps per µs, and the end against the equilibrium, found by
/// bisection: one temperature, and the charge at which the rate vanishes with the
/// thermal energy that is left.
pub fn ionisation_box(spacing: f64) -> Result<IonisationResult> {
    use hefp_core::ionisation::Ionisation;
    use hefp_core::resistivity::{Plasma, BOLTZMANN, ELEMENTARY_CHARGE, KELVIN_PER_EV};
    use hefp_core::two_temperature::exchange_rate;
    let neon = Ionisation::neon();
    let (rho, z0, gamma, mi) = (0.1f64, 0.1f64, 5.0f64 / 3.0, 3.35e-26f64);
    let plasma = Plasma { ion_mass: mi, charge: z0 };
    let ci = BOLTZMANN / ((gamma - 1.0) * mi);
    let cv = (1.0 + z0) * ci;
    let t0 = 300.0 * KELVIN_PER_EV;
    let e0 = cv * t0;
    let ni = rho / mi;
    let end = 40e-9;
    let mhd = format!(
        "plasma = {{ ion_mass = {mi}, charge = {z0} }}\ntwo_temperature = true\nionisation = {{ element = \"neon\" }}"
    );
    let text = neon_box("ionisation", end, spacing, &mhd, (rho, e0, cv));
    let mut sim = build(&text, "ionisation.toml")?;
    let total0 = sim.totals().energy();
    // Thermal plus ionisation energy per kg, conserved.
    let held = |z: f64| neon.energy(z) * ELEMENTARY_CHARGE / mi;
    let whole = e0 + held(z0);
    let temperatures = |z: f64, ee: f64| (ee / (z * ci), (whole - held(z) - ee) / ci);
    let rate = |(z, ee): (f64, f64)| {
        let (te, ti) = temperatures(z, ee);
        let dz = neon.rate(z, ni, te);
        let nu = exchange_rate(&plasma.with_charge(z), rho, te, ti);
        (dz, -neon.potential(z) * ELEMENTARY_CHARGE / mi * dz - z * ci * nu * (te - ti))
    };
    let (mut reference, mut t_reference) = ((z0, z0 * ci * t0), 0.0);
    let (mut samples, mut worst_charge, mut worst_temperature) = (Vec::new(), 0.0f64, 0.0f64);
    for k in 1..=8 {
        let t = k as f64 * end / 8.0;
        while sim.time < t {
            sim.step(t).map_err(|e| anyhow!("ionisation: {e}"))?;
        }
        let (te, ti) = sim.electron_and_ion_temperatures(0);
        rk4(rate, &mut reference, t_reference, sim.time, 5e-14);
        t_reference = sim.time;
        let (z, z_ode) = (sim.particles.charge[0], reference.0);
        let te_ode = temperatures(reference.0, reference.1).0;
        worst_charge = worst_charge.max((z / z_ode - 1.0).abs());
        worst_temperature = worst_temperature.max((te / te_ode - 1.0).abs());
        samples.push((sim.time, z, te, ti, z_ode, te_ode));
    }
    // The equilibrium: T(z) from the energy left, and the rate's sign change.
    let one = |z: f64| (whole - held(z)) / ((1.0 + z) * ci);
    let (mut a, mut b) = (z0, 9.99);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if neon.rate(m, ni, one(m)) > 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    let charge = &sim.particles.charge;
    let spread = charge.iter().fold(0.0f64, |s, &z| s.max((z - charge[0]).abs()));
    Ok(IonisationResult {
        steps: sim.step,
        worst_charge,
        worst_temperature,
        samples,
        equilibrium: (a, one(a)),
        spread,
        energy_change: sim.totals().energy() / total0 - 1.0,
    })
}

#[derive(Clone, Debug)]
pub struct ConductionResult {
    pub per_width: usize,
    pub steps: u64,
    /// Largest `D Δt/h²` of the steps.
    pub diffusion_number: f64,
    /// `Σ V |T − T_exact| / Σ V |T_exact − T0|` at the end.
    pub l1: f64,
    /// Change of the total energy over the pulse's heat.
    pub energy_change: f64,
}

/// Heat conduction of a Gaussian temperature pulse in a gas at rest (planar, periodic):
/// `T = T0 + A (w/W) exp(−x²/W²)`, `W² = w² + 4 D t`, D = κ/(ρ c) = 10 m²/s, w = 1 mm
/// at the start, run to 0.2 µs (W = 3 w) in 100 steps, `per_width` particles across w,
/// 8 w either side, four rows. T0 = 300 K, A = 30 K, ρ = 1 kg/m³, c_v = 1000 J/(kg K),
/// γ = 1.4: sound crosses w in 2.4 µs, so the gas stays at rest while the heat spreads.
/// With `ions`, the pulse is the ions' alone (two temperatures, `ion_conduction`; c the
/// ions' c_v/2 with Z = 1, ions of 10⁻¹⁵ kg so that they and the electrons exchange
/// nothing in the time), the electrons at T0.
pub fn conduction(per_width: usize, ions: bool) -> Result<ConductionResult> {
    let (w, d, t_end) = (1.0e-3f64, 10.0f64, 2.0e-7f64);
    let (rho, cv, gamma, t0, amp) = (1.0f64, 1000.0f64, 1.4f64, 300.0f64, 30.0f64);
    // The conducting specific heat: the ions' half of c_v, or the gas's.
    let c = if ions { 0.5 * cv } else { cv };
    let kappa = d * rho * c;
    let s = w / per_width as f64;
    let (half, ly) = (8.0 * w, 4.0 * s);
    let e0 = cv * t0;
    let lo = -half;
    let head = box_head("conduction", t_end, lo, half, ly);
    let mhd = if ions {
        format!("plasma = {{ ion_mass = 1e-15, charge = 1.0 }}\ntwo_temperature = true\nion_conduction = {{ type = \"constant\", value = {kappa} }}")
    } else {
        format!("conduction = {{ type = \"constant\", value = {kappa} }}")
    };
    let text = format!(
        r#"{head}[mhd]
{mhd}
[[material]]
name = "gas"
eos = {{ type = "ideal_gas", gamma = {gamma} }}
specific_heat = {cv}
[[body]]
material = "gas"
shape = {{ type = "rectangle", min = [{lo}, 0.0], max = [{half}, {ly}] }}
lattice = {{ type = "square", spacing = {s} }}
state = {{ density = {rho}, energy = {e0} }}
"#
    );
    let mut sim = build(&text, "conduction.toml")?;
    let exact = |x: f64, t: f64| {
        let big2 = w * w + 4.0 * d * t;
        t0 + amp * (w * w / big2).sqrt() * (-x * x / big2).exp()
    };
    // The electrons (with two temperatures, the other half of c_v) stay at T0.
    for i in 0..sim.particles.len() {
        sim.particles.e[i] = cv * t0 + c * (exact(sim.particles.x[i], 0.0) - t0);
    }
    sim.update_eos();
    let total0 = sim.totals().energy();
    let pulse_heat: f64 = (0..sim.particles.len()).map(|i| sim.particles.mass[i] * (sim.particles.e[i] - e0)).sum();
    let temperature = |sim: &Simulation, i: usize| {
        if ions {
            sim.electron_and_ion_temperatures(i).1
        } else {
            sim.particles.e[i] / cv
        }
    };
    let mut worst = 0.0f64;
    for k in 1..=100 {
        let t = k as f64 * t_end / 100.0;
        while sim.time < t {
            let report = sim.step(t).map_err(|e| anyhow!("conduction: {e}"))?;
            worst = worst.max(d * report.dt.dt / (s * s));
        }
    }
    let p = &sim.particles;
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..p.len() {
        let (v, te) = (p.mass[i] / p.rho[i], exact(p.x[i], sim.time));
        num += v * (temperature(&sim, i) - te).abs();
        den += v * (te - t0).abs();
    }
    Ok(ConductionResult {
        per_width,
        steps: sim.step,
        diffusion_number: worst,
        l1: num / den,
        energy_change: (sim.totals().energy() - total0) / pulse_heat,
    })
}

#[derive(Clone, Debug)]
pub struct WallCoolingResult {
    pub per_length: usize,
    pub steps: u64,
    /// `Σ V |T − T_exact| / Σ V |T_exact − T_w|` at the end.
    pub l1: f64,
    /// Change of the energy balance (the internal energy less what the walls took)
    /// over the heat the walls took.
    pub energy_change: f64,
    /// The fraction of the slab's excess heat the walls took.
    pub lost: f64,
}

/// Heat conduction to walls held at a temperature (the electrodes at T0): a gas slab
/// between walls at `T_w` = 300 K, 10 mm apart, at 330 K at the start, D = κ/(ρ c_v) =
/// 10 m²/s (ρ = 1 kg/m³, c_v = 1000 J/(kg K), γ = 1.4), run 100 steps to `D t/L² = 0.05`,
/// `per_length` particles across it, four rows periodic. Exact (Fourier, 400 terms):
/// `T = T_w + (T1 − T_w) Σ_{n odd} (4/(nπ)) sin(nπx/L) exp(−(nπ/L)² D t)`.
pub fn wall_cooling(per_length: usize) -> Result<WallCoolingResult> {
    let (l, d) = (1.0e-2f64, 10.0f64);
    let t_end = 0.05 * l * l / d;
    let (rho, cv, gamma, tw, t1) = (1.0f64, 1000.0f64, 1.4f64, 300.0f64, 330.0f64);
    let kappa = d * rho * cv;
    let s = l / per_length as f64;
    let ly = 4.0 * s;
    let head = head("wall_cooling", "planar", t_end, (0.0, l, ly), &["wall", "wall"], "periodic");
    let text = head
        + &gas_body(
            &format!("conduction = {{ type = \"constant\", value = {kappa} }}\nwall_temperature = {tw}"),
            "gas",
            gamma,
            &format!("specific_heat = {cv}\n"),
            [l, ly],
            s,
            &format!("density = {rho}, energy = {}", cv * t1),
        );
    let mut sim = build(&text, "wall_cooling.toml")?;
    let balance0 = sim.totals();
    for k in 1..=100 {
        let t = k as f64 * t_end / 100.0;
        while sim.time < t {
            sim.step(t).map_err(|e| anyhow!("wall cooling: {e}"))?;
        }
    }
    let exact = |x: f64, t: f64| {
        let sum: f64 = (0..400)
            .map(|k| {
                let n = (2 * k + 1) as f64;
                4.0 / (n * PI) * (n * PI * x / l).sin() * (-(n * PI / l).powi(2) * d * t).exp()
            })
            .sum();
        tw + (t1 - tw) * sum
    };
    let p = &sim.particles;
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..p.len() {
        let (v, te) = (p.mass[i] / p.rho[i], exact(p.x[i], sim.time));
        num += v * (p.e[i] / cv - te).abs();
        den += v * (te - tw).abs();
    }
    let end = sim.totals();
    let excess: f64 = p.mass.iter().map(|m| m * cv * (t1 - tw)).sum();
    Ok(WallCoolingResult {
        per_length,
        steps: sim.step,
        l1: num / den,
        energy_change: (end.balance() - balance0.balance()) / -end.driven,
        lost: -end.driven / excess,
    })
}

#[derive(Clone, Debug)]
pub struct BatteryResult {
    pub per_length: usize,
    pub steps: u64,
    /// Largest |B/B_exact − 1| over the particles between 0.2 L and 0.8 L both ways, where
    /// the walls' disturbance (sound crosses 0.08 L) has not reached.
    pub worst: f64,
    /// The field there at the end (T), its mean.
    pub field: f64,
    /// Change of the total energy (field included) over the field's energy.
    pub energy_change: f64,
}

/// The Biermann battery from crossed gradients: neon (Z = 1 fixed, two temperatures) in
/// a planar box 1 cm across between walls, its density rising along x,
/// `ρ = ρ0 (1 + x/L)` (ρ0 = 0.01 kg/m³), its temperature along y,
/// `T_e = T_i = T0 (1 + y/L)` (T0 = 100 eV), for 20 ns in 20 steps or more. Exact,
/// while the gas stays put (its pressure gradient moves it by 0.03 mm, and the walls'
/// disturbance reaches 0.8 mm in):
/// `B_z = −(k/(e n_e)) (∂n_e/∂x)(∂T_e/∂y) t = −k T0 t/(e L² (1 + x/L))`, from none.
pub fn battery(per_length: usize) -> Result<BatteryResult> {
    use hefp_core::resistivity::{BOLTZMANN, ELEMENTARY_CHARGE, KELVIN_PER_EV};
    let (l, rho0, t0, mi) = (0.01f64, 0.01f64, 100.0 * KELVIN_PER_EV, 3.35e-26f64);
    let end = 20e-9;
    let ci = BOLTZMANN / ((2.0 / 3.0) * mi);
    let cv = 2.0 * ci;
    let s = l / per_length as f64;
    let head = head("battery", "planar", end, (0.0, l, l), &["wall", "wall"], "wall");
    let text = head
        + &gas_body(
            &format!("plasma = {{ ion_mass = {mi}, charge = 1.0 }}\ntwo_temperature = true\nbattery = true"),
            "neon",
            5.0 / 3.0,
            &format!("specific_heat = {cv}\n"),
            [l, l],
            s,
            &format!("density = {rho0}, energy = {}", cv * t0),
        );
    let mut sim = build(&text, "battery.toml")?;
    {
        let p = &mut sim.particles;
        for i in 0..p.len() {
            let f = 1.0 + p.x[i] / l;
            p.mass[i] *= f;
            p.rho[i] *= f;
            let te = t0 * (1.0 + p.y[i] / l);
            p.e_electron[i] = ci * te;
            p.e[i] = 2.0 * ci * te;
        }
    }
    sim.update_eos();
    let e0 = sim.totals().energy();
    for k in 1..=20 {
        run_steps(&mut sim, k as f64 * end / 20.0).map_err(|e| anyhow!("battery: {e}"))?;
    }
    let p = &sim.particles;
    let inside = |v: f64| v > 0.2 * l && v < 0.8 * l;
    let (mut worst, mut sum, mut count) = (0.0f64, 0.0, 0.0);
    for i in (0..p.len()).filter(|&i| inside(p.x[i]) && inside(p.y[i])) {
        let exact = -BOLTZMANN * t0 * sim.time / (ELEMENTARY_CHARGE * l * l * (1.0 + p.x[i] / l));
        worst = worst.max((p.bphi[i] / exact - 1.0).abs());
        sum += p.bphi[i];
        count += 1.0;
    }
    let t = sim.totals();
    Ok(BatteryResult {
        per_length,
        steps: sim.step,
        worst,
        field: sum / count,
        energy_change: (t.energy() - e0) / t.magnetic,
    })
}

/// A neon plasma (Z = 1 fixed, two temperatures) in a planar box `[0, l] × [0, ly]`
/// between walls in x, periodic in y, `n_e = 10²⁴ m⁻³`, with the thermoelectric terms
/// on or off, its electrons and ions at `te(x, y)` (K) and its field `field(x, y)` (T).
fn thermoelectric_box(
    name: &str,
    on: bool,
    (l, ly, s, end): (f64, f64, f64, f64),
    te: impl Fn(f64, f64) -> f64,
    field: impl Fn(f64, f64) -> f64,
) -> Result<Simulation> {
    use hefp_core::resistivity::BOLTZMANN;
    let mi = 3.35e-26f64;
    let ci = BOLTZMANN / ((2.0 / 3.0) * mi);
    let head = head(name, "planar", end, (0.0, l, ly), &["wall", "wall"], "periodic");
    let text = head
        + &gas_body(
            &format!("plasma = {{ ion_mass = {mi}, charge = 1.0 }}\ntwo_temperature = true\nthermoelectric = {on}"),
            "neon",
            5.0 / 3.0,
            &format!("specific_heat = {}\n", 2.0 * ci),
            [l, ly],
            s,
            &format!("density = {}, energy = {}, field = 1.0", THERMOELECTRIC_DENSITY, 2.0 * ci * te(0.0, 0.0)),
        );
    let mut sim = build(&text, &format!("{name}.toml"))?;
    let p = &mut sim.particles;
    for i in 0..p.len() {
        let t = te(p.x[i], p.y[i]);
        p.e_electron[i] = ci * t;
        p.e[i] = 2.0 * ci * t;
    }
    scale_field(&mut sim, field);
    Ok(sim)
}

/// Sets the field of a run built with a unit field to `field(x, y)` (T), with its
/// flux and magnetic energy, and the EOS to match.
fn scale_field(sim: &mut Simulation, field: impl Fn(f64, f64) -> f64) {
    let p = &mut sim.particles;
    for i in 0..p.len() {
        let b = field(p.x[i], p.y[i]);
        p.flux[i] *= b;
        p.bphi[i] *= b;
        p.emag[i] *= b * b;
    }
    sim.update_eos();
}

/// The density (kg/m³) of the thermoelectric boxes: `n_e = 10²⁴ m⁻³` of neon.
const THERMOELECTRIC_DENSITY: f64 = 1e24 * 3.35e-26;

/// Braginskii's `(β⊥, s β∧, g = (k/e) β∧/|B|)` at `n_e = 10²⁴ m⁻³`, Z = 1, temperature
/// `te` (K) and field `b` (T).
fn thermoelectric_coefficients(te: f64, b: f64) -> (f64, f64, f64) {
    use hefp_core::braginskii::Electrons;
    use hefp_core::conductivity::electron_hall_parameter;
    use hefp_core::resistivity::{BOLTZMANN, ELECTRON_MASS, ELEMENTARY_CHARGE};
    let (tau, x) = electron_hall_parameter(1e24, te, 1.0, b, 0.0);
    let e = Electrons::at_charge(1.0);
    let over_x = e.thermal_force_cross_over_x(x);
    (e.thermal_force(x), ELEMENTARY_CHARGE * b * tau / ELECTRON_MASS * over_x, BOLTZMANN * tau / ELECTRON_MASS * over_x)
}

#[derive(Clone, Debug)]
pub struct NernstResult {
    pub per_length: usize,
    pub steps: u64,
    /// The most sub-steps the terms took in a step.
    pub substeps: usize,
    /// `Σ |B − B_exact| / Σ |B_exact − B0|` over the particles between 0.2 L and 0.7 L.
    pub l1: f64,
    /// The exact field's mean growth there, `B_exact/B0 − 1`.
    pub growth: f64,
    /// Change of the total energy (field included), less the run's without the terms,
    /// over the field's energy.
    pub energy_change: f64,
}

/// The Nernst effect: a weak field carried down a temperature gradient. Neon between
/// walls 1 cm apart (`thermoelectric_box`, `per_length` across, 4 rows), `T_e = T_i =
/// 100 (1 + x/L)` eV, `B = 1 mT` (Hall parameter below 0.02), for 10 ns. The field
/// moves to the colder side at `v_N = g ∂T/∂x`, faster where it is hotter, so
/// `∂B/∂t = ∂(a B)/∂x`, `a = g ∂T/∂x`: along `dX/dt = −a(X)` from `X0`,
/// `B = B0 exp(∫ a'(X) dt)` — integrated (RK4) back from each particle, with g from the
/// Braginskii coefficients at B0 (the field's 10 % change shifts them by 10⁻⁴). The
/// gas itself moves (its pressure gradient): the field the run without the terms ends
/// with stands for B0, particle by particle.
pub fn nernst(per_length: usize) -> Result<NernstResult> {
    use hefp_core::resistivity::KELVIN_PER_EV;
    let (l, end, b0) = (0.01f64, 10e-9, 1e-3);
    let s = l / per_length as f64;
    let (t0, slope) = (100.0 * KELVIN_PER_EV, 100.0 * KELVIN_PER_EV / l);
    let te = move |x: f64, _: f64| t0 + slope * x;
    let setup = (l, 4.0 * s, s, end);
    let mut with = thermoelectric_box("nernst", true, setup, te, |_, _| b0)?;
    let mut without = thermoelectric_box("nernst", false, setup, te, |_, _| b0)?;
    let e0 = with.totals().energy() - without.totals().energy();
    let mut substeps = 0;
    while with.time < end {
        with.step(end).map_err(|e| anyhow!("nernst: {e}"))?;
        substeps = substeps.max(with.thermoelectric_substeps);
    }
    run_steps(&mut without, end).map_err(|e| anyhow!("nernst, without: {e}"))?;
    let a = |x: f64| thermoelectric_coefficients(te(x, 0.0), b0).2 * slope;
    let da = |x: f64| (a(x + 1e-6 * l) - a(x - 1e-6 * l)) / (2e-6 * l);
    let reference: std::collections::HashMap<u64, f64> =
        (0..without.particles.len()).map(|i| (without.particles.id[i], without.particles.bphi[i])).collect();
    let p = &with.particles;
    let (mut num, mut den, mut growth, mut count) = (0.0, 0.0, 0.0, 0.0);
    for i in (0..p.len()).filter(|&i| p.x[i] > 0.2 * l && p.x[i] < 0.7 * l) {
        // Back along the characteristic: dX/dτ = a(X), d ln B/dτ = −(−a'(X)).
        let mut y = (p.x[i], 0.0);
        rk4(|(x, _)| (a(x), da(x)), &mut y, 0.0, end, end / 200.0);
        let exact = y.1.exp();
        let b = p.bphi[i] / reference[&p.id[i]];
        num += (b - exact).abs();
        den += (exact - 1.0).abs();
        growth += exact - 1.0;
        count += 1.0;
    }
    let t = with.totals();
    Ok(NernstResult {
        per_length,
        steps: with.step,
        substeps,
        l1: num / den,
        growth: growth / count,
        energy_change: (t.energy() - without.totals().energy() - e0) / t.magnetic,
    })
}

#[derive(Clone, Debug)]
pub struct ThermoelectricHeatResult {
    pub per_length: usize,
    /// `Σ V |Q − Q_exact| / Σ V |Q_exact|` over the particles between 0.2 L and 0.8 L
    /// in x, Q the electrons' gain per volume and time.
    pub l1: f64,
    /// The largest |Q_exact| (W/m³).
    pub peak: f64,
    /// `Σ V |Ḃ − Ḃ_exact| / Σ V |Ḃ_exact|` there, Ḃ the field's change less the run's
    /// without the terms, over the time.
    pub field_l1: f64,
    /// Change of the total energy (field included), less the run's without the terms,
    /// over `Σ V |Q_exact| t`.
    pub energy_change: f64,
}

/// The thermoelectric terms' heating: `B = B1 x/L` (B1 = 50 mT, Hall parameter up to
/// 0.5) across `T_e = T_i = 100 (1 + ½ sin(2π y/L))` eV, a square box 1 cm across
/// (`thermoelectric_box`, walls in x, periodic in y), for 10 ps (in which the Nernst
/// term changes the field by 0.1 %). The electrons gain
///
/// ```text
///   Q = −∇·h∧ + j·E''  = (k T B1/(e μ0 L)) ∂(s β∧)/∂x − (k T B1/(e μ0 L)) ∂β⊥/∂y
/// ```
///
/// (`h∧ = −(k T/e) s β∧ ∇B/μ0`, `j = −(B1/(μ0 L)) ŷ`, `E'' = (k/e) T ∇β⊥`; the Nernst
/// term's work vanishes, j being across its E), by central differences of Braginskii's
/// coefficients. The gain is each particle's internal energy less that of the run
/// without the terms. The field changes at
/// `∂B/∂t = (k/e) [∂(s β∧ ∂T/∂y)/∂y + (∂β⊥/∂x)(∂T/∂y)]` (the Nernst term and E'').
pub fn thermoelectric_heat(per_length: usize) -> Result<ThermoelectricHeatResult> {
    use hefp_core::resistivity::{BOLTZMANN, ELEMENTARY_CHARGE, KELVIN_PER_EV};
    let (l, end, b1) = (0.01f64, 1e-11, 0.05);
    let s = l / per_length as f64;
    let t0 = 100.0 * KELVIN_PER_EV;
    let te = move |_: f64, y: f64| t0 * (1.0 + 0.5 * (2.0 * PI * y / l).sin());
    let field = move |x: f64, _: f64| b1 * x / l;
    let setup = (l, l, s, end);
    let mut with = thermoelectric_box("thermoelectric_heat", true, setup, te, field)?;
    let mut without = thermoelectric_box("thermoelectric_heat", false, setup, te, field)?;
    let e0 = with.totals().energy() - without.totals().energy();
    run_steps(&mut with, end).map_err(|e| anyhow!("thermoelectric heat: {e}"))?;
    run_steps(&mut without, end).map_err(|e| anyhow!("thermoelectric heat, without: {e}"))?;
    let k_e = BOLTZMANN / ELEMENTARY_CHARGE;
    let d = 1e-6 * l;
    let exact = |x: f64, y: f64| {
        let c = |x: f64, y: f64| thermoelectric_coefficients(te(x, y), field(x, y));
        let dcross = (c(x + d, y).1 - c(x - d, y).1) / (2.0 * d);
        let dbeta = (c(x, y + d).0 - c(x, y - d).0) / (2.0 * d);
        k_e * te(x, y) * b1 / (MU0 * l) * (dcross - dbeta)
    };
    let dt_dy = |y: f64| (te(0.0, y + d) - te(0.0, y - d)) / (2.0 * d);
    let exact_field = |x: f64, y: f64| {
        let c = |x: f64, y: f64| thermoelectric_coefficients(te(x, y), field(x, y));
        let nernst = (c(x, y + d).1 * dt_dy(y + d) - c(x, y - d).1 * dt_dy(y - d)) / (2.0 * d);
        let dbeta = (c(x + d, y).0 - c(x - d, y).0) / (2.0 * d);
        k_e * (nernst + dbeta * dt_dy(y))
    };
    let reference: std::collections::HashMap<u64, (f64, f64)> = (0..without.particles.len())
        .map(|i| (without.particles.id[i], (without.particles.e[i], without.particles.bphi[i])))
        .collect();
    let p = &with.particles;
    let (mut num, mut den, mut peak, mut all) = (0.0, 0.0, 0.0f64, 0.0);
    let (mut field_num, mut field_den) = (0.0, 0.0);
    for i in 0..p.len() {
        let volume = p.mass[i] / p.rho[i];
        let q = exact(p.x[i], p.y[i]);
        all += volume * q.abs() * end;
        if p.x[i] > 0.2 * l && p.x[i] < 0.8 * l {
            let (e, b) = reference[&p.id[i]];
            let gain = (p.e[i] - e) * p.mass[i] / (volume * end);
            num += volume * (gain - q).abs();
            den += volume * q.abs();
            peak = peak.max(q.abs());
            let rate = exact_field(p.x[i], p.y[i]);
            field_num += volume * ((p.bphi[i] - b) / end - rate).abs();
            field_den += volume * rate.abs();
        }
    }
    Ok(ThermoelectricHeatResult {
        per_length,
        l1: num / den,
        peak,
        field_l1: field_num / field_den,
        energy_change: (with.totals().energy() - without.totals().energy() - e0) / all,
    })
}

/// `[mhd]`'s lines for a gas that radiates with fixed Rosseland and Planck lengths (m).
fn radiating(rosseland: f64, planck: f64) -> String {
    format!("radiation = {{ type = \"constant\", rosseland_length = {rosseland}, planck_length = {planck} }}")
}

/// Matter's and radiation's energy density (J/m³) of `sim`, volume-weighted.
fn matter_and_radiation(sim: &Simulation) -> (f64, f64, f64) {
    let p = &sim.particles;
    let volume: f64 = (0..p.len()).map(|i| p.mass[i] / p.rho[i]).sum();
    let t = sim.totals();
    (t.internal / volume, t.radiation / volume, volume)
}

#[derive(Clone, Debug)]
pub struct RadiationExchangeResult {
    pub steps: u64,
    /// Largest |T/T_ode − 1| and |U/U_ode − 1| over the samples.
    pub worst_temperature: f64,
    pub worst_radiation: f64,
    /// `(t, T, U, T ode, U ode)` (s, K, J/m³).
    pub samples: Vec<(f64, f64, f64, f64, f64)>,
    /// Change of the total energy over its start.
    pub energy_change: f64,
}

/// Matter and radiation coming to equilibrium in a uniform gas at rest (ρ = 0.01 kg/m³,
/// c_v = 10⁵ J/(kg K), T = 10⁶ K and no radiation at the start; l_P = 100 m; 4 × 4
/// particles of `spacing` (m), periodic, planar) against the ODE
/// `ρ c_v dT/dt = −(c/l_P)(a T⁴ − U) = −dU/dt` by RK4, over 0.5 µs (about four of its
/// e-folding times): it ends at T = 7.4×10⁵ K with a quarter of the energy in the
/// radiation. The steps are held to a hundredth of the run.
pub fn radiation_exchange(spacing: f64) -> Result<RadiationExchangeResult> {
    use hefp_core::opacity::{LIGHT_SPEED, RADIATION_CONSTANT};
    let (rho, cv, t0, planck, end) = (0.01f64, 1.0e5f64, 1.0e6f64, 100.0f64, 5.0e-7f64);
    let text = neon_box("radiation_exchange", end, spacing, &radiating(1.0, planck), (rho, cv * t0, cv));
    let mut sim = build(&text, "radiation_exchange.toml")?;
    let total0 = sim.totals().energy();
    let rate = |(t, u): (f64, f64)| {
        let q = LIGHT_SPEED / planck * (RADIATION_CONSTANT * t.powi(4) - u);
        (-q / (rho * cv), q)
    };
    let (mut reference, mut t_reference) = ((t0, 0.0), 0.0);
    let (mut samples, mut worst_t, mut worst_u) = (Vec::new(), 0.0f64, 0.0f64);
    for k in 1..=100 {
        let t = k as f64 * end / 100.0;
        run_steps(&mut sim, t).map_err(|e| anyhow!("radiation exchange: {e}"))?;
        if k % 10 == 0 {
            rk4(rate, &mut reference, t_reference, sim.time, end * 1e-5);
            t_reference = sim.time;
            let (matter, radiation, _) = matter_and_radiation(&sim);
            let temperature = matter / (rho * cv);
            worst_t = worst_t.max((temperature / reference.0 - 1.0).abs());
            worst_u = worst_u.max((radiation / reference.1 - 1.0).abs());
            samples.push((sim.time, temperature, radiation, reference.0, reference.1));
        }
    }
    Ok(RadiationExchangeResult {
        steps: sim.step,
        worst_temperature: worst_t,
        worst_radiation: worst_u,
        samples,
        energy_change: sim.totals().energy() / total0 - 1.0,
    })
}

#[derive(Clone, Debug)]
pub struct SurfaceLossResult {
    pub per_length: usize,
    pub steps: u64,
    /// Largest |E/E_ode − 1| of the slab's energy (matter and radiation) over the samples.
    pub worst: f64,
    /// `(t, E, E ode)` (s, J/m² of slab face).
    pub samples: Vec<(f64, f64, f64)>,
    /// Change of the balance (the energy less what left) over what left.
    pub energy_change: f64,
    /// The fraction of the start's energy that left (`radiated`).
    pub lost: f64,
    /// `(radiated + driven)/radiated`: what the drive's balance holds besides the
    /// radiation (none here).
    pub unaccounted: f64,
}

/// The seed's surface loss (88): a thick slab (l_P = 1 nm, so U = a T⁴, and l_R =
/// 1000 km, so T is uniform), 10 mm of gas (ρ = 1 kg/m³, c_v = 1000 J/(kg K), γ = 1.001
/// so that it hardly moves) at 10⁵ K between two free surfaces, `per_length` particles
/// across it, four rows periodic, loses `c U/2 = 2 σ T⁴` through each face:
/// `d/dt [L (ρ c_v T + a T⁴)] = −4 σ T⁴`, by RK4 in the energy. Over 100 ns it loses
/// half its energy.
pub fn surface_loss(per_length: usize) -> Result<SurfaceLossResult> {
    use hefp_core::opacity::{RADIATION_CONSTANT as A, STEFAN_BOLTZMANN};
    let (l, rho, cv, t0, end) = (0.01f64, 1.0f64, 1000.0f64, 1.0e5f64, 1.0e-7f64);
    let s = l / per_length as f64;
    let ly = 4.0 * s;
    let text = head("surface_loss", "planar", end, (-l, 2.0 * l, ly), &["free", "free"], "periodic")
        + &gas_body(
            &radiating(1e6, 1e-9),
            "gas",
            1.001,
            &format!("specific_heat = {cv}\n"),
            [l, ly],
            s,
            &format!("density = {rho}, energy = {}", cv * t0),
        );
    let mut sim = build(&text, "surface_loss.toml")?;
    let balance0 = sim.totals().balance();
    // The energy per unit face E(T) = L (ρ c_v T + a T⁴), and its inverse by Newton.
    let energy = |t: f64| l * (rho * cv * t + A * t.powi(4));
    let temperature = |e: f64| {
        let mut t = e / (l * rho * cv);
        for _ in 0..50 {
            t -= (energy(t) - e) / (l * (rho * cv + 4.0 * A * t.powi(3)));
        }
        t
    };
    let rate = |(e, _): (f64, f64)| (-4.0 * STEFAN_BOLTZMANN * temperature(e).powi(4), 0.0);
    let e0 = l * rho * cv * t0;
    let (mut reference, mut t_reference) = ((e0, 0.0), 0.0);
    let (mut samples, mut worst) = (Vec::new(), 0.0f64);
    for k in 1..=100 {
        let t = k as f64 * end / 100.0;
        run_steps(&mut sim, t).map_err(|e| anyhow!("surface loss: {e}"))?;
        if k % 10 == 0 {
            rk4(rate, &mut reference, t_reference, sim.time, end * 1e-5);
            t_reference = sim.time;
            let tot = sim.totals();
            let e = (tot.internal + tot.kinetic + tot.radiation) / ly;
            worst = worst.max((e / reference.0 - 1.0).abs());
            samples.push((sim.time, e, reference.0));
        }
    }
    let end = sim.totals();
    Ok(SurfaceLossResult {
        per_length,
        steps: sim.step,
        worst,
        samples,
        energy_change: (end.balance() - balance0) / end.radiated,
        lost: end.radiated / (e0 * ly),
        unaccounted: (end.radiated + end.driven) / end.radiated,
    })
}

#[derive(Clone, Debug)]
pub struct HeatWaveResult {
    pub per_length: usize,
    pub steps: u64,
    /// `Σ V |T − T_exact| / Σ V (T_exact − T_bg)` at the end.
    pub l1: f64,
    /// The front (where T passes T_bg + 10 % of the centre's rise) over the exact one.
    pub front_ratio: f64,
    /// Change of the total energy over its start.
    pub energy_change: f64,
}

/// The radiation's heat wave in an optically thick gas: Zel'dovich's nonlinear wave,
/// `ρ c_v ∂T/∂t = ∂/∂x (κ0 T³ ∂T/∂x)` with `κ0 = 16 σ l_R/3`, whose exact solution
/// from a plane source (Barenblatt–Pattle) is
/// `T = τ^{-1/5} (C − (3/40) x² τ^{-2/5})^{1/3}`, `τ = κ0 t/(4 ρ c_v)`. Gas of
/// ρ = 100 kg/m³, c_v = 10⁷ J/(kg K), γ = 1 + 10⁻¹⁰ (so that it stays put), l_R =
/// 10 µm, l_P = 1 nm (U = a T⁴, a heat capacity 0.3 % of the matter's at the peak); the
/// wave starts at 10⁷ K at its centre with its front at 2 mm and runs to 3 mm, on a
/// background at 10⁵ K; walls at x = 0 (the plane of symmetry) and 6 mm,
/// `per_length` particles over 6 mm, four rows periodic, in 200 steps.
pub fn heat_wave(per_length: usize) -> Result<HeatWaveResult> {
    use hefp_core::opacity::STEFAN_BOLTZMANN;
    let (w, rho, cv, rosseland, tc0, front0, front1, t_bg) =
        (6.0e-3f64, 100.0f64, 1.0e7f64, 1.0e-5f64, 1.0e7f64, 2.0e-3f64, 3.0e-3f64, 1.0e5f64);
    let kappa0 = 16.0 * STEFAN_BOLTZMANN * rosseland / 3.0;
    let tau_of = |t: f64| kappa0 * t / (4.0 * rho * cv);
    // At τ0 the centre is at tc0 and the front at front0: front² = (40/3) C τ^{2/5},
    // C = (T_c τ^{1/5})³.
    let tau0 = 3.0 * front0 * front0 / (40.0 * tc0.powi(3));
    let c = (tc0 * tau0.powf(0.2)).powi(3);
    let tau1 = tau0 * (front1 / front0).powi(5);
    let (t0, t1) = (4.0 * rho * cv * tau0 / kappa0, 4.0 * rho * cv * tau1 / kappa0);
    let exact = |x: f64, t: f64| {
        let tau = tau_of(t);
        let core = c - 3.0 / 40.0 * x * x * tau.powf(-0.4);
        if core > 0.0 {
            (tau.powf(-0.2) * core.cbrt()).max(t_bg)
        } else {
            t_bg
        }
    };
    let s = w / per_length as f64;
    let ly = 4.0 * s;
    let text = head("heat_wave", "planar", t1 - t0, (0.0, w, ly), &["wall", "wall"], "periodic")
        + &gas_body(
            &radiating(rosseland, 1e-9),
            "gas",
            1.0 + 1e-10,
            &format!("specific_heat = {cv}\n"),
            [w, ly],
            s,
            &format!("density = {rho}, energy = {}", cv * t_bg),
        );
    let mut sim = build(&text, "heat_wave.toml")?;
    for i in 0..sim.particles.len() {
        sim.particles.e[i] = cv * exact(sim.particles.x[i], t0);
    }
    sim.update_eos();
    let total0 = sim.totals().energy();
    for k in 1..=200 {
        run_steps(&mut sim, k as f64 * (t1 - t0) / 200.0).map_err(|e| anyhow!("heat wave: {e}"))?;
    }
    let p = &sim.particles;
    let (mut num, mut den) = (0.0, 0.0);
    let mut profile: Vec<(f64, f64)> = Vec::new();
    for i in 0..p.len() {
        let (v, te) = (p.mass[i] / p.rho[i], exact(p.x[i], t1));
        let t = p.e[i] / cv;
        num += v * (t - te).abs();
        den += v * (te - t_bg);
        profile.push((p.x[i], t));
    }
    profile.sort_by(|a, b| a.0.total_cmp(&b.0));
    let level = t_bg + 0.1 * (exact(0.0, t1) - t_bg);
    let crossing = |f: &dyn Fn(f64) -> f64| -> f64 {
        let k = profile.iter().position(|q| f(q.0) < level).unwrap_or(profile.len() - 1).max(1);
        let ((x0, _), (x1, _)) = (profile[k - 1], profile[k]);
        let (y0, y1) = (f(x0), f(x1));
        x0 + (x1 - x0) * (y0 - level) / (y0 - y1)
    };
    let temperature_at = |x: f64| {
        let k = profile.partition_point(|q| q.0 < x).clamp(1, profile.len() - 1);
        let ((x0, y0), (x1, y1)) = (profile[k - 1], profile[k]);
        y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    };
    let front = crossing(&temperature_at);
    let exact_front = crossing(&|x| exact(x, t1));
    Ok(HeatWaveResult {
        per_length,
        steps: sim.step,
        l1: num / den,
        front_ratio: front / exact_front,
        energy_change: sim.totals().energy() / total0 - 1.0,
    })
}

#[derive(Clone, Debug)]
pub struct HallResult {
    /// Particles across R (or L).
    pub per_length: usize,
    pub substeps: usize,
    /// `Σ V |∂B/∂t − exact| / Σ V |exact|` over the middle (r < 0.7 R; 0.2 L < x < 0.8 L).
    pub l1: f64,
    /// The exact rate's largest |∂B/∂t| / B0 there (1/s).
    pub peak: f64,
    /// The total's change less the other run's, over the field's energy.
    pub energy_change: f64,
}

/// The Hall drift of an azimuthal field along the axis: a plasma column (RZ, R = 1 cm
/// inside a wall, periodic over λ = 1 cm in z, n_e = 10²⁴ m⁻³ uniform, Z = 1, cold) carrying
/// `B = B0 (r/R)(1 + ½ sin kz)`, B0 = 1 T, for 10 ns (the Hall speed `2B/(e n_e μ0 r)`
/// ≈ 1 km/s moves the field by 0.3 % of itself; the plasma hardly moves). Exact
/// (uniform n_e): `∂B/∂t = (1/(e n_e μ0 r)) ∂(B²)/∂z`. Measured: each particle's field
/// less that of the run without the term, over the time; `per_radius` across R.
pub fn hall_drift(per_radius: usize) -> Result<HallResult> {
    use hefp_core::resistivity::ELEMENTARY_CHARGE;
    let (radius, lambda, ne, b0, end) = (0.01f64, 0.01f64, 1e24f64, 1.0f64, 1e-8f64);
    let mi = 3.35e-26f64;
    let k = 2.0 * PI / lambda;
    let s = radius / per_radius as f64;
    let field = |r: f64, z: f64| b0 * (r / radius) * (1.0 + 0.5 * (k * z).sin());
    let column = |on: bool| -> Result<Simulation> {
        let text = head("hall_drift", "axisymmetric", end, (0.0, radius, lambda), &["axis", "wall"], "periodic")
            + &gas_body(
                &format!("plasma = {{ ion_mass = {mi}, charge = 1.0 }}\nhall = {on}"),
                "plasma",
                5.0 / 3.0,
                "",
                [radius, lambda],
                s,
                &format!("density = {}, pressure = 1.0, field = 1.0", ne * mi),
            );
        let mut sim = build(&text, "hall_drift.toml")?;
        scale_field(&mut sim, field);
        Ok(sim)
    };
    let (mut with, mut without) = (column(true)?, column(false)?);
    let e0 = with.totals().energy() - without.totals().energy();
    let magnetic0 = with.totals().magnetic;
    let mut substeps = 0;
    while with.time < end {
        with.step(end).map_err(|e| anyhow!("Hall drift: {e}"))?;
        substeps = substeps.max(with.hall_substeps);
    }
    run_steps(&mut without, end).map_err(|e| anyhow!("Hall drift, without: {e}"))?;
    let exact = |r: f64, z: f64| {
        let b = field(r, z);
        let db_dz = b0 * (r / radius) * 0.5 * k * (k * z).cos();
        2.0 * b * db_dz / (ELEMENTARY_CHARGE * ne * MU0 * r)
    };
    let reference: std::collections::HashMap<u64, f64> =
        (0..without.particles.len()).map(|i| (without.particles.id[i], without.particles.bphi[i])).collect();
    let p = &with.particles;
    let (mut num, mut den, mut peak) = (0.0, 0.0, 0.0f64);
    for i in 0..p.len() {
        if p.x[i] < 0.7 * radius {
            let volume = p.mass[i] / p.rho[i];
            let rate = exact(p.x[i], p.y[i]);
            num += volume * ((p.bphi[i] - reference[&p.id[i]]) / end - rate).abs();
            den += volume * rate.abs();
            peak = peak.max(rate.abs() / b0);
        }
    }
    Ok(HallResult {
        per_length: per_radius,
        substeps,
        l1: num / den,
        peak,
        energy_change: (with.totals().energy() - without.totals().energy() - e0) / magnetic0,
    })
}

#[derive(Clone, Debug)]
pub struct ViscousDecayResult {
    pub per_length: usize,
    pub steps: u64,
    /// The mode's amplitude with the viscosity over that without it, and the exact
    /// decay, `exp(−ν k² t)` or `exp(−(4/3) ν k² t)`.
    pub ratio: f64,
    pub exact: f64,
    /// Change of the total energy over the kinetic energy the viscosity took.
    pub energy_change: f64,
}

/// `J0(x)`, the Bessel function of the first kind, by its power series (|x| < 5).
fn bessel_j0(x: f64) -> f64 {
    let q = -0.25 * x * x;
    let (mut term, mut sum) = (1.0, 1.0);
    for k in 1..60 {
        term *= q / (k * k) as f64;
        sum += term;
    }
    sum
}

/// `J1(x)`, by its power series (|x| < 5).
fn bessel_j1(x: f64) -> f64 {
    let q = -0.25 * x * x;
    let (mut term, mut sum) = (0.5 * x, 0.5 * x);
    for k in 1..60 {
        term *= q / (k * (k + 1)) as f64;
        sum += term;
    }
    sum
}

/// The velocity mode the ions' viscosity damps in [`viscous_decay`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ViscousMode {
    /// Along the layers: planar `v_y = V sin(kx)`, periodic both ways, k = 2π/L; RZ
    /// `v_z = V J0(kr)` in a column inside a wall at `kR = 3.8317` (the wall passes no
    /// stress: J0'(kR) = 0), periodic in z. Decays as `exp(−ν k² t)`.
    Shear,
    /// Along the wave: planar `v_x = V sin(kx)`; RZ `v_z = V sin(kz)` in the same
    /// column, k = 2π/L. `∇·(2μS) = (4/3) μ ∂²w/∂x²`: decays as `exp(−(4/3) ν k² t)`.
    Compression,
    /// RZ only: radial, `u = V J1(kr)` in the column, `kR = 3.8317` (J1(kR) = 0: the
    /// wall holds u at zero), through the hoop terms and the wall's normal stress:
    /// `∇·(2μS) = −(4/3) μ k² u`, decaying as `exp(−(4/3) ν k² t)`.
    Radial,
}

/// The ions' viscosity damping a velocity mode: with a constant μ = 1 Pa s in a gas at
/// rest (ρ = 1 kg/m³, γ = 1.4), to e^(−½) in `steps` samples (and steps, unless the
/// sound's Courant limit takes more), in a box of L = 1 cm (planar)
/// or a column of R = 1 cm and 1 cm in z (`axisymmetric`). V = 1 m/s. The shear's gas is
/// at 10⁵ Pa (Mach 0.003); the compression's and the radial mode's at 1 Pa, so that sound (c k = 740 s⁻¹)
/// does not move it in the run's 1 µs. The amplitude is the velocity's projection on
/// the mode; the hydrodynamics' own damping is taken out with the run without the
/// viscosity.
pub fn viscous_decay(
    per_length: usize,
    axisymmetric: bool,
    mode: ViscousMode,
    steps: usize,
) -> Result<ViscousDecayResult> {
    let (l, rho, mu, speed) = (0.01f64, 1.0f64, 1.0f64, 1.0f64);
    let compression = mode != ViscousMode::Shear;
    let k = if axisymmetric && mode != ViscousMode::Compression { 3.831_705_970_207_512 / l } else { 2.0 * PI / l };
    let rate = if compression { 4.0 / 3.0 } else { 1.0 } * mu / rho * k * k;
    let end = 0.5 / rate;
    let s = l / per_length as f64;
    let pressure = if compression { 1.0 } else { 1e5 };
    // The mode's shape at (x, y), and whether it is along x (else y).
    let profile = |x: f64, y: f64| match (mode, axisymmetric) {
        (ViscousMode::Shear, true) => bessel_j0(k * x),
        (ViscousMode::Shear, false) | (ViscousMode::Compression, false) => (k * x).sin(),
        (ViscousMode::Compression, true) => (k * y).sin(),
        (ViscousMode::Radial, _) => bessel_j1(k * x),
    };
    let along_x = mode == ViscousMode::Radial || (compression && !axisymmetric);
    let run = |viscous: bool| -> Result<(Simulation, f64, f64)> {
        let head = if axisymmetric {
            head("viscous_decay", "axisymmetric", end, (0.0, l, l), &["axis", "wall"], "periodic")
        } else {
            box_head("viscous_decay", end, 0.0, l, l)
        };
        let mhd =
            if viscous { format!("ion_viscosity = {{ type = \"constant\", value = {mu} }}") } else { String::new() };
        let state = format!("density = {rho}, pressure = {pressure}");
        let text = head + &gas_body(&mhd, "gas", 1.4, "", [l, l], s, &state);
        let mut sim = build(&text, "viscous_decay.toml")?;
        let p = &mut sim.particles;
        for i in 0..p.len() {
            let v = speed * profile(p.x[i], p.y[i]);
            if along_x {
                p.vx[i] = v;
            } else {
                p.vy[i] = v;
            }
        }
        let start = sim.totals();
        for step in 1..=steps {
            run_steps(&mut sim, step as f64 * end / steps as f64).map_err(|e| anyhow!("viscous decay: {e}"))?;
        }
        Ok((sim, start.energy(), start.kinetic))
    };
    let amplitude = |sim: &Simulation| {
        let p = &sim.particles;
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..p.len() {
            let (v, f) = (p.mass[i] / p.rho[i], profile(p.x[i], p.y[i]));
            num += v * if along_x { p.vx[i] } else { p.vy[i] } * f;
            den += v * f * f;
        }
        num / den
    };
    let (with, energy0, kinetic0) = run(true)?;
    let (without, _, _) = run(false)?;
    let end_totals = with.totals();
    Ok(ViscousDecayResult {
        per_length,
        steps: with.step,
        ratio: amplitude(&with) / amplitude(&without),
        exact: (-rate * end).exp(),
        energy_change: (end_totals.energy() - energy0) / (kinetic0 - end_totals.kinetic),
    })
}

#[derive(Clone, Debug)]
pub struct RadialViscosityResult {
    pub per_radius: usize,
    /// `Σ m |a − a_exact| / Σ m a_exact` of the viscosity's acceleration over
    /// 0.2 R < r < 0.6 R.
    pub l1: f64,
    /// Change of the total energy over the kinetic energy the viscosity took.
    pub energy_change: f64,
}

/// The ions' viscosity on a radial flow in RZ, where its hoop terms act: `u = α r²`
/// (V = 1 m/s at R = 1 cm), μ = 1 Pa s, ρ = 1 kg/m³ at 1 Pa, in a column inside a wall,
/// periodic over R in z. `∇·(2μS) = μ (u'' + u'/r − u/r²) + (μ/3) ∂(u' + u/r)/∂r
/// = 3μα + μα`: a uniform acceleration `4μα/ρ` (the compressive part a quarter of it,
/// through the ring terms of its divergence and its force). Measured over one step of
/// 10⁻² h²ρ/μ, against the run without the viscosity.
pub fn radial_viscosity(per_radius: usize) -> Result<RadialViscosityResult> {
    let (l, rho, mu, speed) = (0.01f64, 1.0f64, 1.0f64, 1.0f64);
    let alpha = speed / (l * l);
    let s = l / per_radius as f64;
    let dt = 1e-2 * s * s * rho / mu;
    let run = |viscous: bool| -> Result<(Simulation, f64, f64)> {
        let head = head("radial_viscosity", "axisymmetric", dt, (0.0, l, l), &["axis", "wall"], "periodic");
        let mhd =
            if viscous { format!("ion_viscosity = {{ type = \"constant\", value = {mu} }}") } else { String::new() };
        let text = head + &gas_body(&mhd, "gas", 1.4, "", [l, l], s, &format!("density = {rho}, pressure = 1.0"));
        let mut sim = build(&text, "radial_viscosity.toml")?;
        for i in 0..sim.particles.len() {
            sim.particles.vx[i] = alpha * sim.particles.x[i].powi(2);
        }
        let start = sim.totals();
        run_steps(&mut sim, dt).map_err(|e| anyhow!("radial viscosity: {e}"))?;
        Ok((sim, start.energy(), start.kinetic))
    };
    let (with, energy0, kinetic0) = run(true)?;
    let (without, _, _) = run(false)?;
    let exact = 4.0 * mu * alpha / rho;
    let (p, q) = (&with.particles, &without.particles);
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..p.len() {
        assert_eq!(p.id[i], q.id[i], "the two runs keep their particles in step");
        if p.x[i] > 0.2 * l && p.x[i] < 0.6 * l {
            num += p.mass[i] * ((p.vx[i] - q.vx[i]) / with.time - exact).abs();
            den += p.mass[i] * exact;
        }
    }
    let end = with.totals();
    Ok(RadialViscosityResult {
        per_radius,
        l1: num / den,
        energy_change: (end.energy() - energy0) / (kinetic0 - end.kinetic),
    })
}

/// The Hall term across a density gradient: a planar box (walls at x = 0 and L = 1 cm,
/// periodic in y), n_e = 10²⁴ (1 + x/L) m⁻³, Z = 1, cold, `B_z = B0 (1 + ½ sin(2πy/L))`,
/// B0 = 1 T, for 10 ns (the term changes the field by 0.2 %; the plasma moves 0.4 µm).
/// Exact:
/// `∂B/∂t = [∇(1/(e n_e)) × ∇(B²/(2μ0))]_z = −B ∂B/∂y/(e μ0 n0 L (1 + x/L)²)`. Measured
/// as [`hall_drift`]'s, over 0.2 L < x < 0.8 L.
pub fn hall_gradient(per_length: usize) -> Result<HallResult> {
    use hefp_core::resistivity::ELEMENTARY_CHARGE;
    let (l, n0, b0, end, mi) = (0.01f64, 1e24f64, 1.0f64, 1e-8f64, 3.35e-26f64);
    let k = 2.0 * PI / l;
    let s = l / per_length as f64;
    let field = |_: f64, y: f64| b0 * (1.0 + 0.5 * (k * y).sin());
    let build_box = |on: bool| -> Result<Simulation> {
        let text = head("hall_gradient", "planar", end, (0.0, l, l), &["wall", "wall"], "periodic")
            + &gas_body(
                &format!("plasma = {{ ion_mass = {mi}, charge = 1.0 }}\nhall = {on}"),
                "plasma",
                5.0 / 3.0,
                "",
                [l, l],
                s,
                &format!("density = {}, pressure = 1.0, field = 1.0", n0 * mi),
            );
        let mut sim = build(&text, "hall_gradient.toml")?;
        let p = &mut sim.particles;
        for i in 0..p.len() {
            let f = 1.0 + p.x[i] / l;
            p.mass[i] *= f;
            p.rho[i] *= f;
        }
        scale_field(&mut sim, field);
        Ok(sim)
    };
    let (mut with, mut without) = (build_box(true)?, build_box(false)?);
    let e0 = with.totals().energy() - without.totals().energy();
    let magnetic0 = with.totals().magnetic;
    let mut substeps = 0;
    while with.time < end {
        with.step(end).map_err(|e| anyhow!("Hall gradient: {e}"))?;
        substeps = substeps.max(with.hall_substeps);
    }
    run_steps(&mut without, end).map_err(|e| anyhow!("Hall gradient, without: {e}"))?;
    let exact = |x: f64, y: f64| {
        let db_dy = b0 * 0.5 * k * (k * y).cos();
        -field(x, y) * db_dy / (ELEMENTARY_CHARGE * MU0 * n0 * l * (1.0 + x / l).powi(2))
    };
    let reference: std::collections::HashMap<u64, f64> =
        (0..without.particles.len()).map(|i| (without.particles.id[i], without.particles.bphi[i])).collect();
    let p = &with.particles;
    let (mut num, mut den, mut peak) = (0.0, 0.0, 0.0f64);
    for i in 0..p.len() {
        if p.x[i] > 0.2 * l && p.x[i] < 0.8 * l {
            let volume = p.mass[i] / p.rho[i];
            let rate = exact(p.x[i], p.y[i]);
            num += volume * ((p.bphi[i] - reference[&p.id[i]]) / end - rate).abs();
            den += volume * rate.abs();
            peak = peak.max(rate.abs() / b0);
        }
    }
    Ok(HallResult {
        per_length,
        substeps,
        l1: num / den,
        peak,
        energy_change: (with.totals().energy() - without.totals().energy() - e0) / magnetic0,
    })
}
