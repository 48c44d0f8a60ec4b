//! The undisturbed Earth (spec §4b): PREM's density `ρ0(R)` (Dziewonski & Anderson 1981,
//! isotropic, no ocean; `crates/core/data/prem.csv`, as shipped with obspy 1.5.1),
//! linear between its rows and with its discontinuities as two rows at one radius, and
//! the hydrostatic state it implies, seed (54)–(55):
//!
//! ```text
//! m0(R) = 4π ∫0^R ρ0 x² dx,    dp0/dR = −G m0(R) ρ0(R) / R²,   p0(R_E) = 0
//! ```
//!
//! `m0` is integrated exactly on each linear piece; `p0` by Gauss–Legendre quadrature
//! (8 nodes per piece, each piece cut to at most 20 km). Radii in m, densities in
//! kg/m³, masses in kg, pressures in Pa, speeds in m/s; `G` of [`crate::gravity::G`].
//!
//! The Grüneisen parameter γ(R) of the Murnaghan EOS (seed (51)) follows Stacey's
//! (1977) method: the Vashchenko–Zubarev ratio `γ = (K'/2 − 5/6 + 2p/(9K)) /
//! (1 − 4p/(3K))` from PREM's adiabatic modulus `K = ρ (v_p² − 4v_s²/3)` and its
//! pressure derivative within each layer. Stacey's own table was not found; the
//! values ([`GRUNEISEN`]) are that formula applied to PREM [L], and agree with Irvine &
//! Stacey's (1975) 0.8–1.0 in the mantle and 1.4 in the outer core [M].

use crate::gravity::G;
use std::f64::consts::PI;

const PREM_CSV: &str = include_str!("../data/prem.csv");

/// PREM's density against radius, and the hydrostatic pressure and mass inside.
#[derive(Clone, Debug)]
pub struct Earth {
    /// Rows from the centre out: radius (m), density (kg/m³), mass inside (kg), and
    /// pressure (Pa).
    radius: Vec<f64>,
    density: Vec<f64>,
    mass: Vec<f64>,
    pressure: Vec<f64>,
    /// PREM's compressional speed (m/s) at the rows; empty for a profile without one.
    vp: Vec<f64>,
}

/// γ(R): (radius in m, γ), linear between nodes, two nodes at one radius for a jump.
/// Vashchenko–Zubarev on PREM at the sampled radii; held through the inner core (where
/// PREM's K' gives an incredible 0.6; the literature's 1.3–1.5), through D″ and the
/// top of the outer core, and through the crust and the top 300 km of the mantle; the
/// transition zone (400–670 km, phase changes) is bridged linearly [L].
pub const GRUNEISEN: [(f64, f64); 16] = [
    (0.0, 1.40),
    (1.2215e6, 1.40),
    (1.2215e6, 1.31),
    (1.871e6, 1.31),
    (2.371e6, 1.29),
    (2.871e6, 1.35),
    (3.371e6, 1.39),
    (3.48e6, 1.39),
    (3.48e6, 1.17),
    (3.671e6, 1.17),
    (3.871e6, 1.09),
    (4.371e6, 1.00),
    (4.871e6, 1.06),
    (5.371e6, 1.19),
    (5.571e6, 1.25),
    (6.071e6, 0.90),
];

/// One row of [`travel_times`]: a surface-focus first P-type arrival.
#[derive(Clone, Debug, PartialEq)]
pub struct TravelTime {
    pub distance_deg: f64,
    /// `P`, `Pdiff`, `PKiKP` or `PKIKP`.
    pub phase: String,
    /// PREM (TauP) and, where tabulated, ak135 (IASPEI) times (s).
    pub prem: f64,
    pub ak135: Option<f64>,
}

/// PREM's and ak135's surface-focus travel times, `crates/core/data/travel_times.csv`.
pub fn travel_times() -> Vec<TravelTime> {
    include_str!("../data/travel_times.csv")
        .lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').map(str::trim).collect();
            Some(TravelTime {
                distance_deg: f.first()?.parse().ok()?,
                phase: f.get(1)?.to_string(),
                prem: f.get(2)?.parse().ok()?,
                ak135: f.get(3).and_then(|v| v.parse().ok()),
            })
        })
        .collect()
}

/// Gauss–Legendre nodes and weights on [0, 1], 8 points.
const NODES: [(f64, f64); 8] = [
    (0.019855071751231856, 0.050614268145188129),
    (0.10166676129318664, 0.11119051722668724),
    (0.23723379504183550, 0.15685332293894364),
    (0.40828267875217510, 0.18134189168918099),
    (0.59171732124782490, 0.18134189168918099),
    (0.76276620495816450, 0.15685332293894364),
    (0.89833323870681336, 0.11119051722668724),
    (0.98014492824876814, 0.050614268145188129),
];

/// Longest piece the pressure is integrated over in one quadrature (m).
const PIECE: f64 = 20e3;

impl Earth {
    /// PREM and its hydrostatic state.
    pub fn prem() -> Earth {
        let mut rows: Vec<(f64, f64, f64)> = PREM_CSV
            .lines()
            .skip(1)
            .filter_map(|l| {
                let f: Vec<f64> = l.split(',').filter_map(|v| v.trim().parse().ok()).collect();
                (f.len() >= 4).then(|| (1e3 * f[0], f[2], f[3]))
            })
            .collect();
        // The file runs from the surface down; from the centre out, a discontinuity's
        // two rows keep their order (below, then above).
        rows.reverse();
        let vp = rows.iter().map(|r| r.2).collect();
        let (radius, density) = rows.into_iter().map(|r| (r.0, r.1)).unzip();
        Earth { vp, ..Earth::from_profile(radius, density) }
    }

    /// The hydrostatic state of a density profile given at radii from 0 to the surface
    /// (linear between rows; two rows at one radius make a discontinuity).
    pub fn from_profile(radius: Vec<f64>, density: Vec<f64>) -> Earth {
        let n = radius.len();
        let mut mass = vec![0.0; n];
        for k in 1..n {
            mass[k] = mass[k - 1] + shell_mass(radius[k - 1], radius[k], density[k - 1], density[k]);
        }
        let mut earth = Earth { radius, density, mass, pressure: vec![0.0; n], vp: Vec::new() };
        for k in (0..n - 1).rev() {
            earth.pressure[k] = earth.pressure[k + 1] + earth.weight(k);
        }
        earth
    }

    /// `∫ G m ρ / R² dR` over row k's piece (to row k + 1).
    fn weight(&self, k: usize) -> f64 {
        let (r0, r1) = (self.radius[k], self.radius[k + 1]);
        if r1 <= r0 {
            return 0.0;
        }
        let parts = ((r1 - r0) / PIECE).ceil() as usize;
        let h = (r1 - r0) / parts as f64;
        let mut sum = 0.0;
        for j in 0..parts {
            for (t, w) in NODES {
                let r = r0 + (j as f64 + t) * h;
                let rho = self.density_in(k, r);
                let m = self.mass[k] + shell_mass(r0, r, self.density[k], rho);
                if r > 0.0 {
                    sum += w * h * G * m * rho / (r * r);
                }
            }
        }
        sum
    }

    /// Density on row k's piece at radius r.
    fn density_in(&self, k: usize, r: f64) -> f64 {
        let (r0, r1) = (self.radius[k], self.radius[k + 1]);
        let f = if r1 > r0 { (r - r0) / (r1 - r0) } else { 0.0 };
        self.density[k] + f * (self.density[k + 1] - self.density[k])
    }

    /// The piece holding radius r (the upper side of a discontinuity at r).
    fn piece(&self, r: f64) -> usize {
        let n = self.radius.len();
        (0..n - 1).rev().find(|&k| self.radius[k] <= r).unwrap_or(0).min(n - 2)
    }

    pub fn surface_radius(&self) -> f64 {
        *self.radius.last().expect("rows")
    }

    pub fn total_mass(&self) -> f64 {
        *self.mass.last().expect("rows")
    }

    /// ρ0 (kg/m³) at radius r (m).
    pub fn density(&self, r: f64) -> f64 {
        self.density_in(self.piece(r), r.clamp(0.0, self.surface_radius()))
    }

    /// m0(R) (kg).
    pub fn mass_inside(&self, r: f64) -> f64 {
        let k = self.piece(r);
        let r = r.clamp(0.0, self.surface_radius());
        self.mass[k] + shell_mass(self.radius[k], r, self.density[k], self.density_in(k, r))
    }

    /// p0(R) (Pa).
    pub fn pressure(&self, r: f64) -> f64 {
        let k = self.piece(r);
        let r = r.clamp(0.0, self.surface_radius());
        // What lies between r and the piece's top, integrated as that piece is.
        let top = Earth {
            radius: vec![r, self.radius[k + 1]],
            density: vec![self.density_in(k, r), self.density[k + 1]],
            mass: vec![self.mass_inside(r), 0.0],
            pressure: vec![0.0, 0.0],
            vp: Vec::new(),
        };
        self.pressure[k + 1] + top.weight(0)
    }

    /// PREM's compressional speed v_p (m/s) at radius r (m); NaN for a profile
    /// without one.
    pub fn p_wave_speed(&self, r: f64) -> f64 {
        if self.vp.is_empty() {
            return f64::NAN;
        }
        let k = self.piece(r);
        let (r0, r1) = (self.radius[k], self.radius[k + 1]);
        let f = if r1 > r0 { (r.clamp(0.0, self.surface_radius()) - r0) / (r1 - r0) } else { 0.0 };
        self.vp[k] + f * (self.vp[k + 1] - self.vp[k])
    }

    /// The Grüneisen parameter γ(R) of [`GRUNEISEN`] at radius r (m) (the upper side
    /// of a jump at r).
    pub fn gruneisen(&self, r: f64) -> f64 {
        let k = (0..GRUNEISEN.len() - 1).rev().find(|&k| GRUNEISEN[k].0 <= r).unwrap_or(0);
        let ((r0, g0), (r1, g1)) = (GRUNEISEN[k], GRUNEISEN[(k + 1).min(GRUNEISEN.len() - 1)]);
        if r1 > r0 && r < r1 {
            g0 + (r - r0) / (r1 - r0) * (g1 - g0)
        } else {
            g1
        }
    }

    /// Gravity g0(R) = G m0(R)/R² (m/s²).
    pub fn gravity(&self, r: f64) -> f64 {
        if r > 0.0 {
            G * self.mass_inside(r) / (r * r)
        } else {
            0.0
        }
    }
}

/// `4π ∫ ρ x² dx` from r0 to r1 with ρ linear from rho0 to rho1 (kg).
fn shell_mass(r0: f64, r1: f64, rho0: f64, rho1: f64) -> f64 {
    if r1 <= r0 {
        return 0.0;
    }
    // ρ(x) = a + b x on [r0, r1].
    let b = (rho1 - rho0) / (r1 - r0);
    let a = rho0 - b * r0;
    let cube = |x: f64| a * x.powi(3) / 3.0 + b * x.powi(4) / 4.0;
    4.0 * PI * (cube(r1) - cube(r0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prem_mass_gravity_and_pressures() {
        // PREM's own values (Dziewonski & Anderson 1981, Table II, with G = 6.6723e-11):
        // mass 5.974e24 kg, surface gravity 9.815 m/s², pressure 135.75 GPa at the
        // core–mantle boundary (3480 km) and 363.85 GPa at the centre. The spec's
        // checks: ≈ 364 GPa and ≈ 136 GPa.
        let e = Earth::prem();
        assert_eq!(e.surface_radius(), 6.371e6);
        assert!((e.total_mass() / 5.974e24 - 1.0).abs() < 1e-3, "mass {:e}", e.total_mass());
        assert!((e.gravity(6.371e6) / 9.815 - 1.0).abs() < 2e-3, "g {}", e.gravity(6.371e6));
        let cmb = e.pressure(3.48e6);
        assert!((cmb / 135.75e9 - 1.0).abs() < 3e-3, "CMB {cmb:e}");
        let centre = e.pressure(0.0);
        assert!((centre / 363.85e9 - 1.0).abs() < 3e-3, "centre {centre:e}");
        assert_eq!(e.pressure(6.371e6), 0.0);
        // The outer core's top is liquid iron: density just below the CMB.
        assert!((e.density(3.4799e6) - 9903.0).abs() < 5.0, "{}", e.density(3.4799e6));
    }

    #[test]
    fn gruneisen_and_wave_speed_follow_their_tables() {
        let e = Earth::prem();
        assert_eq!(e.gruneisen(0.0), 1.40);
        assert_eq!(e.gruneisen(3.48e6), 1.17, "the mantle side of the CMB");
        assert_eq!(e.gruneisen(3.4799e6), 1.39);
        assert!((e.gruneisen(4.621e6) - 1.03).abs() < 1e-12);
        assert_eq!(e.gruneisen(6.371e6), 0.90);
        // PREM's v_p at the centre, and on both sides of the inner-core boundary.
        assert_eq!(e.p_wave_speed(0.0), 11262.20);
        assert_eq!(e.p_wave_speed(1.2215e6), 10355.68, "the outer core's side");
        assert!((e.p_wave_speed(1.2214e6) - 11028.27).abs() < 0.1);
    }

    #[test]
    fn a_uniform_sphere_has_the_exact_pressure() {
        // p0(R) = (2π/3) G ρ² (R_E² − R²).
        let (re, rho) = (6.0e6, 5000.0);
        let e = Earth::from_profile(vec![0.0, re], vec![rho, rho]);
        for r in [0.0, 2.0e6, 5.0e6] {
            let exact = 2.0 * PI / 3.0 * G * rho * rho * (re * re - r * r);
            assert!((e.pressure(r) / exact - 1.0).abs() < 1e-12, "r {r}: {} vs {exact}", e.pressure(r));
        }
        assert!((e.total_mass() / (4.0 / 3.0 * PI * rho * re.powi(3)) - 1.0).abs() < 1e-14);
    }
}
