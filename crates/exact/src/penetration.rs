//! Penetration of a target by an eroding rod or a jet: the models a hydrocode's long-rod
//! and shaped-charge runs are compared with (shared/data/experiments.md, "Shaped charges
//! and penetration").
//!
//! **Tate–Alekseevskii** (Tate, J. Mech. Phys. Solids 15, 387, 1967; Alekseevskii,
//! Combust. Explos. Shock Waves 2, 63, 1966). A rod of density ρ_p, strength Y_p (Pa),
//! length L and speed v (m/s) erodes at its nose, which moves into the target
//! (density ρ_t, resistance R_t) at the penetration speed u:
//!
//! ```text
//! ½ ρ_p (v − u)² + Y_p = ½ ρ_t u² + R_t      (Bernoulli across the nose)
//! ρ_p L dv/dt = −Y_p,   dL/dt = −(v − u),   dP/dt = u
//! ```
//!
//! When `½ ρ_p v² ≤ R_t − Y_p` the target does not yield (u = 0) and the rod only erodes;
//! when `½ ρ_t v² ≤ Y_p − R_t` the rod does not erode (u = v) and it penetrates as a rigid
//! body, decelerated by `ρ_p L dv/dt = −R_t`.
//!
//! **Target resistance** from the target's strength (Tate 1967):
//! `R_t = Y_t (2/3 + ln(0.57 E_t / Y_t))`, E_t Young's modulus.
//!
//! **Hydrodynamic penetration** of a continuous jet of length L (Birkhoff et al. 1948):
//! `P = L √(ρ_jet / ρ_t)`, the limit of Tate–Alekseevskii with no strength.

use std::fmt;

/// A rod or target the model cannot take (non-positive density, length or speed).
#[derive(Debug, Clone, PartialEq)]
pub struct PenetrationError(pub String);

impl fmt::Display for PenetrationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "penetration model: {}", self.0)
    }
}

impl std::error::Error for PenetrationError {}

/// A rod striking a semi-infinite target, in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErodingRod {
    /// Rod density ρ_p (kg/m³).
    pub rod_density: f64,
    /// Rod strength Y_p (Pa).
    pub rod_strength: f64,
    /// Initial rod length L0 (m).
    pub length: f64,
    /// Impact speed v0 (m/s).
    pub speed: f64,
    /// Target density ρ_t (kg/m³).
    pub target_density: f64,
    /// Target resistance R_t (Pa).
    pub target_resistance: f64,
}

/// One instant of a Tate–Alekseevskii penetration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PenetrationState {
    /// Time since impact (s).
    pub time: f64,
    /// Depth of the crater's floor below the target's face (m).
    pub depth: f64,
    /// Remaining rod length (m).
    pub length: f64,
    /// Speed of the rod's rear (m/s).
    pub rod_speed: f64,
    /// Speed of the nose into the target (m/s).
    pub penetration_speed: f64,
}

/// Tate's target resistance `R_t = Y_t (2/3 + ln(0.57 E_t / Y_t))` (Pa), from the
/// target's flow stress `Y_t` and Young's modulus `E_t` (Pa).
pub fn tate_resistance(flow_stress: f64, youngs_modulus: f64) -> f64 {
    flow_stress * (2.0 / 3.0 + (0.57 * youngs_modulus / flow_stress).ln())
}

/// The hydrodynamic depth `L √(ρ_jet/ρ_t)` of a continuous jet of length `L` (m).
pub fn hydrodynamic_depth(length: f64, jet_density: f64, target_density: f64) -> f64 {
    length * (jet_density / target_density).sqrt()
}

impl ErodingRod {
    /// The nose speed u at rod speed v: the root of the Bernoulli balance in [0, v].
    pub fn penetration_speed(&self, v: f64) -> f64 {
        let (rp, rt) = (self.rod_density, self.target_density);
        let excess = self.target_resistance - self.rod_strength;
        if 0.5 * rp * v * v <= excess {
            return 0.0;
        }
        if 0.5 * rt * v * v <= -excess {
            return v;
        }
        if (rp - rt).abs() <= 1e-12 * rp {
            // Equal densities: the balance is linear in u.
            return (0.5 * rp * v * v - excess) / (rp * v);
        }
        (rp * v - (rp * rt * v * v + 2.0 * (rp - rt) * excess).sqrt()) / (rp - rt)
    }

    /// The penetration from impact until the rod is consumed or stops, sampled every
    /// `interval` seconds (the last sample is the end); RK4 on (P, L, v) with steps of
    /// a thousandth of the nominal duration L0/v0, the last one ending as the rod is
    /// used up.
    pub fn history(&self, interval: f64) -> Result<Vec<PenetrationState>, PenetrationError> {
        let positive = [
            ("rod density", self.rod_density),
            ("rod length", self.length),
            ("impact speed", self.speed),
            ("target density", self.target_density),
            ("sampling interval", interval),
        ];
        if let Some((name, v)) = positive.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
            return Err(PenetrationError(format!("the {name} must be positive and finite, not {v}")));
        }
        if self.rod_strength < 0.0 || self.target_resistance < 0.0 {
            return Err(PenetrationError("strengths must not be negative".into()));
        }
        let rates = |s: [f64; 3]| -> [f64; 3] {
            let [_, l, v] = s;
            let u = self.penetration_speed(v);
            let l = l.max(1e-12 * self.length);
            // Rigid penetration (u = v) is decelerated by the target's resistance.
            let drag = if u >= v { self.target_resistance } else { self.rod_strength };
            [u, -(v - u), -drag / (self.rod_density * l)]
        };
        let dt = 1e-3 * self.length / self.speed;
        let mut s = [0.0, self.length, self.speed];
        let (mut t, mut next) = (0.0, 0.0);
        let mut out = Vec::new();
        let record = |t: f64, s: [f64; 3], out: &mut Vec<PenetrationState>| {
            out.push(PenetrationState {
                time: t,
                depth: s[0],
                length: s[1],
                rod_speed: s[2],
                penetration_speed: self.penetration_speed(s[2]),
            });
        };
        loop {
            if t >= next {
                record(t, s, &mut out);
                next += interval;
            }
            if s[1] <= 1e-6 * self.length || s[2] <= 1e-6 * self.speed {
                break;
            }
            let add = |a: [f64; 3], k: [f64; 3], f: f64| std::array::from_fn(|i| a[i] + f * k[i]);
            let k1 = rates(s);
            // The last step ends where the rod is used up.
            let h = if k1[1] < 0.0 { dt.min(-s[1] / k1[1]) } else { dt };
            let k2 = rates(add(s, k1, 0.5 * h));
            let k3 = rates(add(s, k2, 0.5 * h));
            let k4 = rates(add(s, k3, h));
            let mut n: [f64; 3] = std::array::from_fn(|i| s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
            n[1] = n[1].max(0.0);
            n[2] = n[2].max(0.0);
            s = n;
            t += h;
        }
        if out.last().is_none_or(|l| l.time < t) {
            record(t, s, &mut out);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rod(yp: f64, rt: f64) -> ErodingRod {
        ErodingRod {
            rod_density: 19300.0,
            rod_strength: yp,
            length: 0.06,
            speed: 1500.0,
            target_density: 7830.0,
            target_resistance: rt,
        }
    }

    #[test]
    fn equal_strengths_give_the_hydrodynamic_nose_speed_and_depth() {
        let r = rod(0.0, 0.0);
        let u = r.penetration_speed(1500.0);
        let exact = 1500.0 / (1.0 + (7830.0f64 / 19300.0).sqrt());
        assert!((u - exact).abs() < 1e-9 * exact, "{u} vs {exact}");
        let end = *r.history(1e-6).unwrap().last().unwrap();
        let depth = hydrodynamic_depth(0.06, 19300.0, 7830.0);
        assert!((end.depth - depth).abs() < 1e-6 * depth, "{} vs {depth}", end.depth);
        assert!((end.time - 0.06 / (1500.0 - exact)).abs() < 1e-3 * end.time);
    }

    #[test]
    fn the_nose_speed_satisfies_the_bernoulli_balance() {
        for (yp, rt) in [(4e9, 6.5e9), (2e9, 1e9), (1e9, 5e9)] {
            let r = rod(yp, rt);
            for v in [600.0, 1000.0, 1500.0, 3000.0] {
                let u = r.penetration_speed(v);
                if u > 0.0 && u < v {
                    let lhs = 0.5 * r.rod_density * (v - u).powi(2) + yp;
                    let rhs = 0.5 * r.target_density * u * u + rt;
                    assert!((lhs - rhs).abs() < 1e-9 * rhs, "{yp} {rt} {v}: {lhs} vs {rhs}");
                }
            }
        }
    }

    #[test]
    fn a_strong_target_stops_the_nose_and_a_weak_one_lets_a_strong_rod_through_rigidly() {
        let r = rod(1e9, 6e9);
        assert_eq!(r.penetration_speed(600.0), 0.0);
        let r = rod(6e9, 1e9);
        assert_eq!(r.penetration_speed(1000.0), 1000.0);
        // Rigid penetration conserves nothing but decelerates by R_t: P = ρ_p L v² / (2 R_t).
        let end = *r.history(1e-6).unwrap().last().unwrap();
        let rigid = 19300.0 * 0.06 * 1500.0f64.powi(2) / (2.0 * 1e9);
        assert!(end.depth > 0.0 && end.depth <= rigid * 1.001, "{} vs {rigid}", end.depth);
    }

    #[test]
    fn strength_shortens_the_penetration() {
        let hydro = rod(0.0, 0.0).history(1e-6).unwrap().last().unwrap().depth;
        let real = rod(4e9, tate_resistance(1.25e9, 200e9)).history(1e-6).unwrap().last().unwrap().depth;
        assert!(real < hydro && real > 0.3 * hydro, "{real} vs {hydro}");
    }

    #[test]
    fn bad_input_is_an_error() {
        let mut r = rod(1e9, 1e9);
        r.length = 0.0;
        assert!(r.history(1e-6).is_err());
        r.length = 0.06;
        r.rod_strength = -1.0;
        assert!(r.history(1e-6).is_err());
    }
}
