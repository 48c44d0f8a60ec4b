//! First-arrival travel times through a spherically symmetric planet by ray tracing,
//! for the seismology check of the global impacts (spec §4b): the time the impact's
//! wave takes from a source on the surface to the surface at angular distance Δ.
//!
//! The planet is cut into `shells` shells of equal thickness, each of one speed `v`
//! (the speed at its mid-radius). In a shell a ray is straight; a ray of parameter
//! `q = r sin i / v` (s/rad, constant along it by Snell's law) passes the centre at
//! `b = q v` there, and from radius `r_hi` down to `r_lo`
//!
//! ```text
//!   Δ += acos(b/r_hi) − acos(b/max(r_lo, b)),
//!   T += (√(r_hi² − b²) − √(max(r_lo, b)² − b²)) / v,
//! ```
//!
//! turning where `b ≥ r_lo` (at `r_hi` if `b ≥ r_hi`, a jump of speed it cannot enter).
//! The way up mirrors the way down. Rays are sampled evenly in `q` from 0 (through the
//! centre, Δ = π) to grazing (`q = R/v(R)`); the first arrival at Δ is the earliest of
//! the rays' branches that bracket it, linear between neighbouring rays. Distances
//! where no ray lands (a core's shadow) have none. Units: m, m/s, s, radians.

/// Travel time (s) of the first ray arriving at each angular distance of `distances`
/// (radians, 0 to π) from a surface source on a planet of radius `radius` (m) with wave
/// speed `speed(r)` (m/s); `None` where no ray arrives.
pub fn first_arrivals(
    speed: impl Fn(f64) -> f64,
    radius: f64,
    shells: usize,
    rays: usize,
    distances: &[f64],
) -> Vec<Option<f64>> {
    let dr = radius / shells as f64;
    // Shells from the surface down: (outer radius, speed).
    let layers: Vec<(f64, f64)> =
        (0..shells).map(|k| (radius - k as f64 * dr, speed(radius - (k as f64 + 0.5) * dr))).collect();
    let grazing = radius / layers[0].1;
    let traced: Vec<(f64, f64)> = (0..=rays)
        .map(|j| {
            // Just short of grazing, so that the last ray still enters the top shell.
            let q = grazing * (j as f64 / rays as f64) * (1.0 - 1e-12);
            trace(&layers, dr, q)
        })
        .collect();
    distances
        .iter()
        .map(|&target| {
            traced
                .windows(2)
                .filter_map(|w| {
                    let ((d0, t0), (d1, t1)) = (w[0], w[1]);
                    let (lo, hi) = (d0.min(d1), d0.max(d1));
                    if !(lo <= target && target <= hi) || hi - lo > 0.02 {
                        return None;
                    }
                    let f = if hi > lo { (target - d0) / (d1 - d0) } else { 0.0 };
                    Some(t0 + f * (t1 - t0))
                })
                .reduce(f64::min)
        })
        .collect()
}

/// Angular distance (radians, folded to 0–π) and travel time (s) of the ray of
/// parameter `q` (s/rad) from the surface back to it.
fn trace(layers: &[(f64, f64)], dr: f64, q: f64) -> (f64, f64) {
    let (mut delta, mut time) = (0.0, 0.0);
    for &(r_hi, v) in layers {
        let b = q * v;
        if b >= r_hi {
            break;
        }
        let r_lo = (r_hi - dr).max(0.0);
        let bottom = r_lo.max(b);
        delta += (b / r_hi).acos() - (b / bottom).min(1.0).acos();
        time += ((r_hi * r_hi - b * b).sqrt() - (bottom * bottom - b * b).max(0.0).sqrt()) / v;
        if b >= r_lo {
            break;
        }
    }
    let (delta, time) = (2.0 * delta, 2.0 * time);
    let folded = delta.rem_euclid(std::f64::consts::TAU);
    (if folded > std::f64::consts::PI { std::f64::consts::TAU - folded } else { folded }, time)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::earth::Earth;

    #[test]
    fn in_a_uniform_sphere_the_rays_are_chords() {
        let (r, v) = (6.371e6, 8000.0);
        let deg: Vec<f64> = (1..=18).map(|k| (10.0 * k as f64).to_radians()).collect();
        let t = first_arrivals(|_| v, r, 500, 4000, &deg);
        for (d, t) in deg.iter().zip(t) {
            let exact = 2.0 * r * (0.5 * d).sin() / v;
            let t = t.expect("a ray");
            assert!((t / exact - 1.0).abs() < 1e-5, "{}°: {t} vs {exact}", d.to_degrees());
        }
    }

    #[test]
    fn prem_p_and_pkikp_times_match_taup() {
        // PREM's surface-focus times from TauP, `data/travel_times.csv` [M]: the P and
        // PKIKP rows (Pdiff and PKiKP are not first arrivals of ray theory).
        let table: Vec<(f64, f64)> = crate::earth::travel_times()
            .into_iter()
            .filter(|t| t.phase == "P" || t.phase == "PKIKP")
            .map(|t| (t.distance_deg, t.prem))
            .collect();
        assert_eq!(table.len(), 16);
        let e = Earth::prem();
        let deg: Vec<f64> = table.iter().map(|t| f64::to_radians(t.0)).collect();
        let t = first_arrivals(|r| e.p_wave_speed(r), e.surface_radius(), 6371, 20000, &deg);
        for ((d, exact), t) in table.iter().zip(t) {
            let t = t.expect("a ray");
            assert!((t / exact - 1.0).abs() < 3e-3, "{d}°: {t} vs {exact}");
        }
    }
}
