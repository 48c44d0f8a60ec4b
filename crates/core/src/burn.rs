//! Programmed burn of high explosives (spec §2, seed (32)): every particle of an
//! explosive is lit at a time set before the run, the detonation front's arrival, and
//! its products' pressure ramps up behind the front:
//!
//! ```text
//!   t_L = min over detonators k of  t_k + ℓ_k(x)/D      (ℓ_k: shortest path inside the explosive)
//!   F   = max(F, min(1, max(0, (t − t_L) D / (n h0))))   (n spacings of ramp)
//!   F   = max(F, (1 − V/V0)/(1 − V_CJ/V0))              (optional: Wilkins' CJ-volume criterion)
//!   p   = F p_products(ρ, E)
//! ```
//!
//! with `V_CJ/V0 = 1 − P_CJ/(ρ0 D²)` from the Rayleigh line. Until lit the explosive is
//! inert (p = 0); its specific energy starts at the detonation energy `E0/ρ0`, so the
//! products release it as they expand and the total energy is conserved from the start.
//!
//! Lighting times are shortest paths through the particles of the explosives (lazy
//! Theta*: Dijkstra whose paths may cut straight to an earlier point of the path where
//! the segment stays inside the explosive). A detonation therefore wraps around an
//! inert obstacle instead of going through it, and in the open it runs in straight lines
//! from the detonator, free of the particle lattice's directions. A segment is inside the
//! explosive where every point along it, at half a spacing apart, lies within 0.75 h of
//! an explosive particle that is the nearest of all particles. In RZ a detonator on the
//! axis lights in the meridian plane, where the shortest paths around an axisymmetric
//! obstacle lie. Where explosives of different speeds meet, each segment is crossed at
//! the speed of the particle it reaches.
//!
//! Units: times in s, lengths in m, D in m/s, pressures in Pa.

use serde::{Deserialize, Serialize};
use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

/// The detonation properties of an explosive, beside its products' EOS.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Detonation {
    /// Chapman–Jouguet detonation speed D (m/s).
    pub velocity: f64,
    /// Chapman–Jouguet pressure P_CJ (Pa).
    pub pressure: f64,
    /// Detonation energy per unit initial volume E0 (J/m³; the handbooks' E0 in GPa
    /// times 1e9).
    pub energy_per_volume: f64,
    /// Width of the burn ramp behind the front, in initial particle spacings.
    #[serde(default = "default_ramp")]
    pub ramp: f64,
    /// Burn also by compression towards the CJ volume (Wilkins' criterion).
    #[serde(default)]
    pub cj_volume: bool,
}

fn default_ramp() -> f64 {
    2.0
}

impl Detonation {
    /// Burn fraction at time `t` of a particle lit at `light`, with initial spacing
    /// `h0` (m), at density `rho` of an explosive of initial density `rho0` (kg/m³; the
    /// CJ-volume criterion needs it), never below its earlier value `f`.
    pub fn fraction(&self, f: f64, t: f64, light: f64, h0: f64, rho: f64, rho0: Option<f64>) -> f64 {
        let mut g = ((t - light) * self.velocity / (self.ramp * h0)).clamp(0.0, 1.0);
        if let (true, Some(rho0)) = (self.cj_volume, rho0) {
            let v_cj = 1.0 - self.pressure / (rho0 * self.velocity * self.velocity);
            g = g.max(((1.0 - rho0 / rho) / (1.0 - v_cj)).clamp(0.0, 1.0));
        }
        f.max(g)
    }

    /// Checks the values; the message names the offending one.
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("velocity", self.velocity),
            ("pressure", self.pressure),
            ("energy_per_volume", self.energy_per_volume),
            ("ramp", self.ramp),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("detonation {name} must be a number > 0, got {v}"));
            }
        }
        Ok(())
    }
}

/// How well a products EOS agrees with its explosive's CJ state: the EOS's pressure at
/// the CJ point of the Rayleigh line `p = ρ0 D² (1 − V)` and the Hugoniot energy
/// `E = E0/ρ0 + ½ P_CJ (1 − V_CJ)/ρ0`, over P_CJ; and the slope of its isentrope there,
/// `−(ρ c)²` in specific volume, over the Rayleigh line's `−(ρ0 D)²` (tangency).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CjCheck {
    pub pressure_ratio: f64,
    pub slope_ratio: f64,
}

/// Largest departure of either ratio of [`CjCheck`] from 1 for a consistent row.
pub const CJ_TOLERANCE: f64 = 0.01;

impl CjCheck {
    pub fn of(eos: &crate::eos::Eos, rho0: f64, d: &Detonation) -> CjCheck {
        let v = 1.0 - d.pressure / (rho0 * d.velocity * d.velocity);
        let rho = rho0 / v;
        let e = d.energy_per_volume / rho0 + 0.5 * d.pressure * (1.0 - v) / rho0;
        let c = eos.sound_speed(rho, eos.energy_from_pressure(rho, d.pressure));
        CjCheck {
            pressure_ratio: eos.pressure(rho, e) / d.pressure,
            slope_ratio: (rho * c / (rho0 * d.velocity)).powi(2),
        }
    }

    pub fn consistent(&self) -> bool {
        (self.pressure_ratio - 1.0).abs() <= CJ_TOLERANCE && (self.slope_ratio - 1.0).abs() <= CJ_TOLERANCE
    }
}

/// Where and when the explosive is lit. In RZ a point on the axis is a point, off it a
/// ring; a line is a cone, cylinder or disk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Detonator {
    /// A point (m), lit at `time` (s).
    Point { at: [f64; 2], time: f64 },
    /// The segment between two points (m).
    Line { from: [f64; 2], to: [f64; 2], time: f64 },
    /// The whole straight line through `at` (m) normal to `normal` (a plane wave).
    Plane { at: [f64; 2], normal: [f64; 2], time: f64 },
}

impl Detonator {
    /// The detonator's point nearest `p`, and its time.
    fn nearest(&self, p: [f64; 2]) -> ([f64; 2], f64) {
        match *self {
            Detonator::Point { at, time } => (at, time),
            Detonator::Line { from, to, time } => {
                let d = [to[0] - from[0], to[1] - from[1]];
                let l2 = d[0] * d[0] + d[1] * d[1];
                let s = if l2 > 0.0 {
                    (((p[0] - from[0]) * d[0] + (p[1] - from[1]) * d[1]) / l2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                ([from[0] + s * d[0], from[1] + s * d[1]], time)
            }
            Detonator::Plane { at, normal, time } => {
                let n = normal[0].hypot(normal[1]);
                let (nx, ny) = (normal[0] / n, normal[1] / n);
                let off = (p[0] - at[0]) * nx + (p[1] - at[1]) * ny;
                ([p[0] - off * nx, p[1] - off * ny], time)
            }
        }
    }
}

/// A time with a total order, for the heap.
#[derive(Clone, Copy, PartialEq)]
struct Time(f64);

impl Eq for Time {}

impl PartialOrd for Time {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Time {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// Whence a particle's path comes: a detonator (by index) or another particle.
#[derive(Clone, Copy, PartialEq)]
enum Parent {
    None,
    Detonator(usize),
    Particle(usize),
}

/// A uniform grid of the particles, for the nearest particle to a point.
struct Grid {
    cell: f64,
    origin: [f64; 2],
    nx: usize,
    ny: usize,
    start: Vec<usize>,
    items: Vec<usize>,
}

impl Grid {
    fn new(x: &[f64], y: &[f64], cell: f64) -> Grid {
        let fold = |v: &[f64]| v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &a| (lo.min(a), hi.max(a)));
        let ((x0, x1), (y0, y1)) = (fold(x), fold(y));
        let nx = ((x1 - x0) / cell) as usize + 1;
        let ny = ((y1 - y0) / cell) as usize + 1;
        let mut grid = Grid { cell, origin: [x0, y0], nx, ny, start: vec![0; nx * ny + 1], items: vec![0; x.len()] };
        let key: Vec<usize> = (0..x.len()).map(|i| grid.key(x[i], y[i]).expect("inside")).collect();
        for &k in &key {
            grid.start[k + 1] += 1;
        }
        for k in 0..nx * ny {
            grid.start[k + 1] += grid.start[k];
        }
        let mut fill = grid.start.clone();
        for (i, &k) in key.iter().enumerate() {
            grid.items[fill[k]] = i;
            fill[k] += 1;
        }
        grid
    }

    fn coords(&self, x: f64, y: f64) -> (i64, i64) {
        (((x - self.origin[0]) / self.cell).floor() as i64, ((y - self.origin[1]) / self.cell).floor() as i64)
    }

    fn key(&self, x: f64, y: f64) -> Option<usize> {
        let (i, j) = self.coords(x, y);
        (i >= 0 && j >= 0 && (i as usize) < self.nx && (j as usize) < self.ny)
            .then(|| j as usize * self.nx + i as usize)
    }

    /// Every particle in the cells within `reach` cells of the point's.
    fn around(&self, x: f64, y: f64, reach: i64) -> impl Iterator<Item = usize> + '_ {
        let (ci, cj) = self.coords(x, y);
        (cj - reach..=cj + reach).flat_map(move |j| (ci - reach..=ci + reach).map(move |i| (i, j))).flat_map(
            move |(i, j)| {
                let inside = i >= 0 && j >= 0 && (i as usize) < self.nx && (j as usize) < self.ny;
                let k = if inside { j as usize * self.nx + i as usize } else { 0 };
                let range = if inside { self.start[k]..self.start[k + 1] } else { 0..0 };
                self.items[range].iter().copied()
            },
        )
    }
}

/// The particle cloud as the lighting sees it.
struct Cloud<'a> {
    x: &'a [f64],
    y: &'a [f64],
    h: &'a [f64],
    speed: &'a [Option<f64>],
    grid: Grid,
}

impl Cloud<'_> {
    /// Whether `p` lies in an explosive: its nearest particle is one, within 0.75 h.
    fn in_explosive(&self, p: [f64; 2]) -> bool {
        let mut best = (f64::INFINITY, usize::MAX);
        for j in self.grid.around(p[0], p[1], 1) {
            let d = (self.x[j] - p[0]).powi(2) + (self.y[j] - p[1]).powi(2);
            if d < best.0 || (d == best.0 && j < best.1) {
                best = (d, j);
            }
        }
        best.1 != usize::MAX && self.speed[best.1].is_some() && best.0.sqrt() <= 0.75 * self.h[best.1]
    }

    /// Whether the segment from `a` to particle j stays inside the explosive, sampled
    /// every half spacing of j (its endpoints are taken as inside).
    fn sees(&self, a: [f64; 2], j: usize) -> bool {
        let (dx, dy) = (self.x[j] - a[0], self.y[j] - a[1]);
        let n = ((dx.hypot(dy) / (0.5 * self.h[j])).ceil() as usize).max(1);
        (1..n).all(|k| {
            let s = k as f64 / n as f64;
            self.in_explosive([a[0] + s * dx, a[1] + s * dy])
        })
    }

    fn at(&self, i: usize) -> [f64; 2] {
        [self.x[i], self.y[i]]
    }
}

/// Lighting time (s) of every particle: `speed[i]` is its explosive's D (m/s), none for
/// an inert particle, whose time is +∞ (as is that of explosive no detonator reaches).
/// `h` is the particles' spacing (m).
pub fn light_times(x: &[f64], y: &[f64], h: &[f64], speed: &[Option<f64>], detonators: &[Detonator]) -> Vec<f64> {
    let n = x.len();
    let mut time = vec![f64::INFINITY; n];
    if n == 0 || detonators.is_empty() || speed.iter().all(Option::is_none) {
        return time;
    }
    let hmax = h.iter().fold(0.0f64, |a, &b| a.max(b));
    let cloud = Cloud { x, y, h, speed, grid: Grid::new(x, y, 1.5 * hmax) };
    let mut parent = vec![Parent::None; n];
    let mut done = vec![false; n];
    let mut heap = BinaryHeap::new();
    let dist = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
    // Time to reach j from a parent: straight from the detonator's nearest point, or from
    // a particle.
    let via = |time: &[f64], p: Parent, j: usize| -> f64 {
        let d = speed[j].unwrap_or(f64::NAN);
        match p {
            Parent::Detonator(k) => {
                let (q, t) = detonators[k].nearest(cloud.at(j));
                t + dist(q, cloud.at(j)) / d
            }
            Parent::Particle(i) => time[i] + dist(cloud.at(i), cloud.at(j)) / d,
            Parent::None => f64::INFINITY,
        }
    };
    // Seeds: explosive particles within two spacings of a detonator.
    for j in (0..n).filter(|&j| speed[j].is_some()) {
        for k in 0..detonators.len() {
            let (q, _) = detonators[k].nearest(cloud.at(j));
            if dist(q, cloud.at(j)) <= 2.0 * h[j] {
                let t = via(&time, Parent::Detonator(k), j);
                if t < time[j] {
                    time[j] = t;
                    parent[j] = Parent::Detonator(k);
                }
            }
        }
        if time[j].is_finite() {
            heap.push(Reverse((Time(time[j]), j)));
        }
    }
    let reach = |i: usize| 2.5 * h[i];
    while let Some(Reverse((Time(t), i))) = heap.pop() {
        if done[i] || t > time[i] {
            continue;
        }
        // Lazy Theta*: the parent was assumed visible; if it is not, take the best
        // finished neighbour instead.
        let seen_from = match parent[i] {
            Parent::Detonator(k) => detonators[k].nearest(cloud.at(i)).0,
            Parent::Particle(p) => cloud.at(p),
            Parent::None => cloud.at(i),
        };
        if !matches!(parent[i], Parent::None) && !cloud.sees(seen_from, i) {
            let (mut best, mut from) = (f64::INFINITY, Parent::None);
            for j in cloud.grid.around(x[i], y[i], 2) {
                if done[j] && j != i && dist(cloud.at(j), cloud.at(i)) <= reach(i) && cloud.sees(cloud.at(j), i) {
                    let c = via(&time, Parent::Particle(j), i);
                    if c < best {
                        (best, from) = (c, Parent::Particle(j));
                    }
                }
            }
            if from == Parent::None {
                // Only a seed can get here (its detonator hidden behind inert matter):
                // it keeps its straight-line time.
                from = parent[i];
                best = time[i];
            }
            time[i] = best;
            parent[i] = from;
        }
        done[i] = true;
        let grand = parent[i];
        for j in cloud.grid.around(x[i], y[i], 2) {
            if done[j] || speed[j].is_none() || dist(cloud.at(j), cloud.at(i)) > reach(i) {
                continue;
            }
            // Through i's parent (checked when j is taken), else through i.
            let (c, p) = {
                let through = via(&time, grand, j);
                let direct = via(&time, Parent::Particle(i), j);
                if through <= direct {
                    (through, grand)
                } else {
                    (direct, Parent::Particle(i))
                }
            };
            if c < time[j] {
                time[j] = c;
                parent[j] = p;
                heap.push(Reverse((Time(c), j)));
            }
        }
    }
    time
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cj_check_is_exact_for_gamma_law_products() {
        // γ = 3: P_CJ = ρ0 D²/4 and q = D²/16 put the CJ point on the Rayleigh line,
        // tangent to the isentrope.
        let (rho0, d, g) = (1630.0, 6930.0, 3.0);
        let det = Detonation {
            velocity: d,
            pressure: rho0 * d * d / (g + 1.0),
            energy_per_volume: rho0 * d * d / (2.0 * (g * g - 1.0)),
            ramp: 2.0,
            cj_volume: false,
        };
        let c = CjCheck::of(&crate::eos::Eos::IdealGas { gamma: g }, rho0, &det);
        assert!((c.pressure_ratio - 1.0).abs() < 1e-12 && (c.slope_ratio - 1.0).abs() < 1e-12, "{c:?}");
        // A pressure 5 % high is caught.
        let c = CjCheck::of(
            &crate::eos::Eos::IdealGas { gamma: g },
            rho0,
            &Detonation { pressure: 1.05 * det.pressure, ..det },
        );
        assert!(!c.consistent(), "{c:?}");
    }

    #[test]
    fn the_burn_ramps_over_its_width_and_never_goes_back() {
        let det = Detonation { velocity: 8000.0, pressure: 30e9, energy_per_volume: 9e9, ramp: 2.0, cj_volume: false };
        let h = 1e-3;
        // Lit at 1 µs: half burnt one spacing of travel later, all burnt after two.
        assert_eq!(det.fraction(0.0, 0.9e-6, 1e-6, h, 1700.0, None), 0.0);
        assert!((det.fraction(0.0, 1e-6 + h / 8000.0, 1e-6, h, 1700.0, None) - 0.5).abs() < 1e-12);
        assert_eq!(det.fraction(0.0, 1e-6 + 2.01 * h / 8000.0, 1e-6, h, 1700.0, None), 1.0);
        assert_eq!(det.fraction(0.7, 0.0, 1e-6, h, 1700.0, None), 0.7);
        // Wilkins: compressed to the CJ volume, burnt whatever the clock says.
        let w = Detonation { cj_volume: true, ..det };
        let v_cj = 1.0 - 30e9 / (1700.0 * 8000.0f64.powi(2));
        assert!((w.fraction(0.0, 0.0, 1.0, h, 1700.0 / v_cj, Some(1700.0)) - 1.0).abs() < 1e-12);
    }

    /// A square lattice of spacing s over [0, w] × [0, l], with an inert disk.
    fn slab(s: f64, w: f64, l: f64, hole: Option<([f64; 2], f64)>) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<Option<f64>>) {
        let (mut x, mut y, mut sp) = (Vec::new(), Vec::new(), Vec::new());
        for j in 0..(l / s).round() as usize {
            for i in 0..(w / s).round() as usize {
                let p = [(i as f64 + 0.5) * s, (j as f64 + 0.5) * s];
                x.push(p[0]);
                y.push(p[1]);
                let inert = hole.is_some_and(|(c, r)| (p[0] - c[0]).hypot(p[1] - c[1]) < r);
                sp.push(if inert { None } else { Some(8000.0) });
            }
        }
        let h = vec![s; x.len()];
        (x, y, h, sp)
    }

    #[test]
    fn a_point_detonator_lights_in_straight_lines() {
        let (x, y, h, sp) = slab(1.0, 40.0, 30.0, None);
        let det = [Detonator::Point { at: [0.0, 0.0], time: 1e-6 }];
        let t = light_times(&x, &y, &h, &sp, &det);
        let worst =
            (0..x.len()).map(|i| (t[i] - 1e-6) * 8000.0 / x[i].hypot(y[i]) - 1.0).fold(0.0f64, |a, e| a.max(e.abs()));
        assert!(worst < 1e-12, "worst relative error {worst}");
    }

    #[test]
    fn a_plane_detonator_lights_at_the_distance_from_its_line() {
        let (x, y, h, sp) = slab(1.0, 20.0, 20.0, None);
        // The diagonal x + y = 20 across the square: both halves light from it.
        let det = [Detonator::Plane { at: [10.0, 10.0], normal: [1.0, 1.0], time: 0.0 }];
        let t = light_times(&x, &y, &h, &sp, &det);
        let worst = (0..x.len())
            .map(|i| t[i] * 8000.0 - (x[i] + y[i] - 20.0).abs() / 2f64.sqrt())
            .fold(0.0f64, |a, e| a.max(e.abs()));
        assert!(worst < 1e-9, "worst error {worst} m");
    }

    #[test]
    fn the_detonation_goes_around_an_inert_disk_not_through_it() {
        let (c, r) = ([30.0, 30.0], 10.0);
        let (x, y, h, sp) = slab(0.5, 60.0, 60.0, Some((c, r)));
        let det = [Detonator::Point { at: [30.0, 5.0], time: 0.0 }];
        let t = light_times(&x, &y, &h, &sp, &det);
        // Straight behind the disk, the exact path: two tangents and the arc between.
        let exact = |p: [f64; 2]| -> f64 {
            let d = [30.0, 5.0];
            let (a, b) = ((d[0] - c[0]).hypot(d[1] - c[1]), (p[0] - c[0]).hypot(p[1] - c[1]));
            let between = ((d[0] - c[0]) * (p[0] - c[0]) + (d[1] - c[1]) * (p[1] - c[1])) / (a * b);
            let arc = between.clamp(-1.0, 1.0).acos() - (r / a).acos() - (r / b).acos();
            if arc <= 0.0 {
                (p[0] - d[0]).hypot(p[1] - d[1])
            } else {
                (a * a - r * r).sqrt() + (b * b - r * r).sqrt() + r * arc
            }
        };
        let i = (0..x.len()).find(|&i| (x[i] - 30.25).abs() < 1e-9 && (y[i] - 55.25).abs() < 1e-9).expect("a particle");
        let e = t[i] * 8000.0 / exact([x[i], y[i]]) - 1.0;
        assert!(e.abs() < 0.01, "behind the disk: {e:+.4}");
        assert!(t[i] * 8000.0 > 50.25 * 1.05, "it went through the disk");
    }
}
