//! Radiation transport (spec §5, seed (77), (82)–(83), (88), (91)): gray, with the
//! radiation's own energy density `U` (J/m³) beside the electrons' temperature `T`, so
//! that it holds from the optically thick pinch of the seed to a thin one. Per unit
//! volume,
//!
//! ```text
//!   ∂U/∂t   = ∇·(D ∇U) + (c/l_P)(a T⁴ − U),        D = c/(3/l_R + |∇U|/U)
//!   ρ c ∂T/∂t = … − (c/l_P)(a T⁴ − U)
//!   on the free surface: the flux c U/2 leaves (seed (88))
//! ```
//!
//! with the lengths from [`crate::opacity`]. Where the plasma is thick (`l_P` small) `U`
//! is held at `a T⁴ = U^p` (91) and this is the seed's diffusion `κ^p = 16 σ l_R T³/3`
//! (82)–(83) with its surface flux `c U^p/2 = 2 σ T⁴`; where it is thin, `U ≪ a T⁴` and
//! the plasma emits `4 σ T⁴/l_P`, which the diffusion alone would have made the
//! black body's. The limiter in `D` (Levermore & Pomraning's simplest) keeps the flux
//! below the free streaming `c U`.
//!
//! **Step**, backward Euler on the cells at the step's end, the emission linearised,
//! `a T'⁴ ≈ a T⁴ + β (T' − T)`, `β = 4 a T³`: eliminating `T'` particle by particle
//! leaves one symmetric system in `U'`,
//!
//! ```text
//!   V (U' − U) = Δt Σ_f D_f A_f (U'_j − U'_i)/d_ij + Δt V (c/l_P) φ (a T⁴ − U') − Δt (c/2) A_s U'
//!   C (T' − T) = −Δt V (c/l_P) φ (a T⁴ − U'),      φ = 1/(1 + Δt V (c/l_P) β/C)
//! ```
//!
//! (`V` the cell's volume, `C` the heat capacity, `A_s` its faces on the outer free
//! surface): what the electrons lose the radiation gains, to the solver's tolerance,
//! and what leaves the surface is reported. `D_f` is the series (harmonic) mean of the
//! two cells', its limiter from the start's `U` across the face. Walls, the axis and a
//! hole's faces ([`super::exterior`]) pass none: the electrodes are mirrors. The
//! radiation's energy `U/ρ` moves with its particle; its pressure `U/3` and that
//! pressure's work are left out (`U ≤ a T⁴` is at most the electrons' energy at 100 eV
//! and 10²⁵ m⁻³, and far less in a thin plasma).

use super::exterior::Exterior;
use super::implicit::{across, harmonic, ordered_sum, Across, NotConverged, System};
use super::points::Points;
use crate::cells::Cells;
use crate::opacity::{LIGHT_SPEED as C, RADIATION_CONSTANT as A};
use rayon::prelude::*;

/// The workspace of the solve, kept between steps.
#[derive(Clone, Debug, Default)]
pub struct Radiation {
    system: System,
    /// Each particle's emission coupling `Δt V (c/l_P) φ` (m³) and surface loss
    /// `Δt (c/2) A_s` (m³).
    emission: Vec<f64>,
    surface: Vec<f64>,
    temperature: Vec<f64>,
    lost: Vec<f64>,
}

/// The step's inputs besides the workspace.
pub struct Step<'a> {
    pub points: &'a Points,
    pub cells: &'a Cells,
    pub exterior: &'a Exterior,
    /// Which particles radiate.
    pub radiating: &'a [bool],
    /// Each particle's temperature (K), heat capacity (J/K), radiation energy density
    /// (J/m³), and Rosseland and Planck lengths (m).
    pub temperature: &'a [f64],
    pub capacity: &'a [f64],
    pub energy: &'a [f64],
    pub rosseland: &'a [f64],
    pub planck: &'a [f64],
    pub axisymmetric: bool,
    pub dt: f64,
}

/// What a step did.
pub struct Report<'a> {
    /// The radiation's energy density (J/m³) and the temperature (K) after it.
    pub energy: &'a [f64],
    pub temperature: &'a [f64],
    /// The energy (J; J/m planar) that left through the free surface.
    pub lost: f64,
    /// The conjugate gradients' iterations.
    pub iterations: usize,
}

/// `D` (m²/s) of a face whose sides hold `u` and `v` (J/m³) a distance `d` apart, with
/// the Rosseland length `l` (m).
fn limited_diffusivity(l: f64, u: f64, v: f64, d: f64) -> f64 {
    let mean = 0.5 * (u + v);
    let steep = if mean > 0.0 { (v - u).abs() / (d * mean) } else { 0.0 };
    C / (3.0 / l + steep)
}

impl Radiation {
    pub fn radiate(&mut self, s: &Step) -> Result<Report<'_>, NotConverged> {
        let pts = s.points;
        let rz = s.axisymmetric;
        let n = pts.n_real;
        let Radiation { system, emission, surface, temperature, lost } = self;
        emission.resize(n, 0.0);
        surface.resize(n, 0.0);
        (emission.as_mut_slice(), surface.as_mut_slice()).into_par_iter().enumerate().for_each(|(i, (em, sf))| {
            (*em, *sf) = (0.0, 0.0);
            if !s.radiating[i] {
                return;
            }
            let v = s.cells.volume[i];
            let rate = v * C / s.planck[i];
            let beta = 4.0 * A * s.temperature[i].powi(3);
            *em = s.dt * rate / (1.0 + s.dt * rate * beta / s.capacity[i]);
            let (xi, yi) = (pts.x[i], pts.y[i]);
            let h = s.cells.area[i].sqrt();
            for f in s.cells.faces_of(i) {
                if let Across::Vacuum = across(pts, f.neighbour, rz, s.radiating) {
                    if s.exterior.faces_outside((xi, yi), h, (f.nx, f.ny)) {
                        *sf += s.dt * 0.5 * C * f.area;
                    }
                }
            }
        });
        let (em, sf) = (&*emission, &*surface);
        system.assemble(n, |i, row| {
            if !s.radiating[i] {
                (*row.diag, *row.rhs) = (1.0, s.energy[i]);
                return;
            }
            let v = s.cells.volume[i];
            *row.diag = v + em[i] + sf[i];
            *row.rhs = v * s.energy[i] + em[i] * A * s.temperature[i].powi(4);
            let (xi, yi) = (pts.x[i], pts.y[i]);
            for f in s.cells.faces_of(i) {
                if let Across::Particle { source, point } = across(pts, f.neighbour, rz, s.radiating) {
                    let d = (pts.x[point] - xi).hypot(pts.y[point] - yi);
                    let l = harmonic(s.rosseland[i], s.rosseland[source]);
                    let diffusivity = limited_diffusivity(l, s.energy[i], s.energy[source], d);
                    row.couple(source, s.dt * diffusivity * f.area / d);
                }
            }
        });
        let iterations = system.solve(s.energy)?;
        let u = system.solution();
        temperature.clear();
        temperature.extend((0..n).map(|i| {
            if s.radiating[i] {
                s.temperature[i] - em[i] * (A * s.temperature[i].powi(4) - u[i]) / s.capacity[i]
            } else {
                s.temperature[i]
            }
        }));
        lost.clear();
        lost.extend((0..n).map(|i| sf[i] * u[i]));
        let lost = ordered_sum(lost, &mut system.partials);
        Ok(Report { energy: system.solution(), temperature, lost, iterations })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_limiter_holds_the_flux_below_free_streaming_and_leaves_diffusion_alone() {
        // Thick and gentle: D = c l/3.
        let d = limited_diffusivity(1e-6, 1.0, 1.0 + 1e-9, 1e-3);
        assert!((d / (C * 1e-6 / 3.0) - 1.0).abs() < 1e-6);
        // Thin and steep: the flux D ΔU/d tends to c Ū.
        let (u, v, dist) = (1.0, 3.0, 1e-3);
        let flux = limited_diffusivity(1e9, u, v, dist) * (v - u) / dist;
        assert!((flux / (C * 0.5 * (u + v)) - 1.0).abs() < 1e-6);
    }
}
