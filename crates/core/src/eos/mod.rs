//! Equations of state: pointwise functions of density and specific internal energy.
//!
//! Nothing here knows about particles or neighbours. Each model is one file; [`Eos`]
//! dispatches. A planet's particles carry their own undisturbed state, which
//! [`Eos::with_rest_state`] puts into the Murnaghan EOS they share.

pub mod ideal_gas;
pub mod isenberg_schuster;
pub mod jwl;
pub mod mie_gruneisen;
pub mod murnaghan;
pub mod polynomial;
pub mod tillotson;

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Eos {
    /// `p = (γ−1) ρ E` (spec §2).
    IdealGas { gamma: f64 },
    /// Mie–Grüneisen on a linear U_s–u_p Hugoniot (spec §3): ρ0 (kg/m³), c0 (m/s), s, Γ0.
    MieGruneisen { rho0: f64, c0: f64, s: f64, gamma0: f64 },
    /// The seed's polynomial (12)–(13): ρ0 (kg/m³), k1, k2, k3 (Pa), γ0.
    Polynomial { rho0: f64, k1: f64, k2: f64, k3: f64, gamma0: f64 },
    /// Jones–Wilkins–Lee detonation products (spec §2): ρ0 (kg/m³) of the explosive,
    /// A, B (Pa), R1, R2, ω.
    Jwl { rho0: f64, a: f64, b: f64, r1: f64, r2: f64, omega: f64 },
    /// Isenberg–Schuster rock (spec §4a, (43)–(44)): ρ0 (kg/m³), the initial and the
    /// largest bulk modulus K_I, K_m (Pa), μ*, γ.
    IsenbergSchuster { rho0: f64, k_initial: f64, k_max: f64, mu_star: f64, gamma: f64 },
    /// Tillotson (water for the ocean): ρ0 (kg/m³), a, b, A, B (Pa), α, β, E0, E_iv,
    /// E_cv (J/kg).
    Tillotson {
        rho0: f64,
        a: f64,
        b: f64,
        #[serde(rename = "A")]
        big_a: f64,
        #[serde(rename = "B")]
        big_b: f64,
        alpha: f64,
        beta: f64,
        e0: f64,
        e_iv: f64,
        e_cv: f64,
    },
    /// Murnaghan with a Grüneisen term, for the Earth (spec §4b, (51)–(53)): the
    /// undisturbed density ρ0 (kg/m³) and pressure p0 (Pa, 0 unless given), K00 (Pa),
    /// K0', γ. A body laid as a planet gives each particle its own ρ0, p0 and γ.
    Murnaghan {
        rho0: f64,
        #[serde(default)]
        p0: f64,
        k00: f64,
        k0_prime: f64,
        gamma: f64,
    },
}

impl Eos {
    fn tillotson(&self) -> Option<tillotson::Tillotson> {
        match *self {
            Eos::Tillotson { rho0, a, b, big_a, big_b, alpha, beta, e0, e_iv, e_cv } => {
                Some(tillotson::Tillotson { rho0, a, b, big_a, big_b, alpha, beta, e0, e_iv, e_cv })
            }
            _ => None,
        }
    }

    fn murnaghan(&self) -> Option<murnaghan::Murnaghan> {
        match *self {
            Eos::Murnaghan { rho0, p0, k00, k0_prime, gamma } => {
                Some(murnaghan::Murnaghan { rho0, p0, k00, k0_prime, gamma })
            }
            _ => None,
        }
    }

    /// The EOS of a particle whose undisturbed state is `rho0` (kg/m³), `p0` (Pa) and
    /// Grüneisen parameter `gamma` ([`crate::particles::Particles::rest_rho`]): the
    /// Murnaghan EOS with those in place of the material's; any other EOS, or a
    /// particle without one (`rho0 = 0`), unchanged.
    pub fn with_rest_state(&self, rho0: f64, p0: f64, gamma: f64) -> Eos {
        match *self {
            Eos::Murnaghan { k00, k0_prime, .. } if rho0 > 0.0 => Eos::Murnaghan { rho0, p0, k00, k0_prime, gamma },
            eos => eos,
        }
    }

    /// Pressure (Pa) from density (kg/m³) and specific internal energy (J/kg).
    pub fn pressure(&self, rho: f64, e: f64) -> f64 {
        match *self {
            Eos::IdealGas { gamma } => ideal_gas::pressure(gamma, rho, e),
            Eos::MieGruneisen { rho0, c0, s, gamma0 } => mie_gruneisen::pressure(rho0, c0, s, gamma0, rho, e),
            Eos::Polynomial { rho0, k1, k2, k3, gamma0 } => {
                polynomial::Coefficients { rho0, k1, k2, k3, gamma0 }.pressure(rho, e)
            }
            Eos::Jwl { rho0, a, b, r1, r2, omega } => jwl::Jwl { rho0, a, b, r1, r2, omega }.pressure(rho, e),
            Eos::IsenbergSchuster { rho0, k_initial, k_max, mu_star, gamma } => {
                isenberg_schuster::IsenbergSchuster { rho0, k_initial, k_max, mu_star, gamma }.pressure(rho, e)
            }
            Eos::Tillotson { .. } => self.tillotson().map_or(f64::NAN, |t| t.pressure(rho, e)),
            Eos::Murnaghan { .. } => self.murnaghan().map_or(f64::NAN, |m| m.pressure(rho, e)),
        }
    }

    /// Adiabatic sound speed (m/s).
    pub fn sound_speed(&self, rho: f64, e: f64) -> f64 {
        match *self {
            Eos::IdealGas { gamma } => ideal_gas::sound_speed(gamma, rho, e),
            Eos::MieGruneisen { rho0, c0, s, gamma0 } => mie_gruneisen::sound_speed(rho0, c0, s, gamma0, rho, e),
            Eos::Polynomial { rho0, k1, k2, k3, gamma0 } => {
                polynomial::Coefficients { rho0, k1, k2, k3, gamma0 }.sound_speed(rho, e)
            }
            Eos::Jwl { rho0, a, b, r1, r2, omega } => jwl::Jwl { rho0, a, b, r1, r2, omega }.sound_speed(rho, e),
            Eos::IsenbergSchuster { rho0, k_initial, k_max, mu_star, gamma } => {
                isenberg_schuster::IsenbergSchuster { rho0, k_initial, k_max, mu_star, gamma }.sound_speed(rho, e)
            }
            Eos::Tillotson { .. } => self.tillotson().map_or(f64::NAN, |t| t.sound_speed(rho, e)),
            Eos::Murnaghan { .. } => self.murnaghan().map_or(f64::NAN, |m| m.sound_speed(rho, e)),
        }
    }

    /// Specific internal energy (J/kg) that gives pressure `p` at density `rho`.
    pub fn energy_from_pressure(&self, rho: f64, p: f64) -> f64 {
        match *self {
            Eos::IdealGas { gamma } => ideal_gas::energy(gamma, rho, p),
            Eos::MieGruneisen { rho0, c0, s, gamma0 } => mie_gruneisen::energy(rho0, c0, s, gamma0, rho, p),
            Eos::Polynomial { rho0, k1, k2, k3, gamma0 } => {
                polynomial::Coefficients { rho0, k1, k2, k3, gamma0 }.energy(rho, p)
            }
            Eos::Jwl { rho0, a, b, r1, r2, omega } => jwl::Jwl { rho0, a, b, r1, r2, omega }.energy(rho, p),
            Eos::IsenbergSchuster { rho0, k_initial, k_max, mu_star, gamma } => {
                isenberg_schuster::IsenbergSchuster { rho0, k_initial, k_max, mu_star, gamma }.energy(rho, p)
            }
            Eos::Tillotson { .. } => self.tillotson().map_or(f64::NAN, |t| t.energy(rho, p)),
            Eos::Murnaghan { .. } => self.murnaghan().map_or(f64::NAN, |m| m.energy(rho, p)),
        }
    }

    /// Density (kg/m³) at which the pressure is `p` (Pa) at specific internal energy `e`
    /// (J/kg), searched outwards from `guess` and then by bisection; `None` where no
    /// density gives it (the pressure is taken to rise with density at fixed energy).
    pub fn density_from_pressure(&self, p: f64, e: f64, guess: f64) -> Option<f64> {
        rising_root(|rho| self.pressure(rho, e) - p, (guess, guess), (|lo| 0.5 * lo, |hi| 2.0 * hi))
    }

    /// Slope `s` of the strong-shock relation `U_s ≈ c + s u_p`; it sets the quadratic
    /// term of the pair viscosity (for an ideal gas `s = (γ+1)/2`).
    pub fn shock_slope(&self) -> f64 {
        match *self {
            Eos::IdealGas { gamma } => 0.5 * (gamma + 1.0),
            Eos::MieGruneisen { s, .. } => s,
            Eos::Polynomial { k1, k2, .. } => 0.5 * k2 / k1,
            // The strong-shock limit of the expanded products, an ideal gas of γ = 1 + ω.
            Eos::Jwl { omega, .. } => 0.5 * (omega + 2.0),
            Eos::IsenbergSchuster { rho0, k_initial, k_max, mu_star, gamma } => {
                isenberg_schuster::IsenbergSchuster { rho0, k_initial, k_max, mu_star, gamma }.shock_slope()
            }
            // (1 + K')/4 with K' = 1 + 2B/A at rest.
            Eos::Tillotson { big_a, big_b, .. } => 0.5 * (1.0 + big_b / big_a),
            Eos::Murnaghan { .. } => self.murnaghan().map_or(f64::NAN, |m| m.shock_slope()),
        }
    }

    /// Lowest pressure the material can carry (Pa): 0 for a gas (detonation products
    /// too), which cannot pull; a solid takes any tension (spall is the crack model's
    /// business, rock's failure its Mohr–Coulomb line's: `Material::min_pressure`).
    pub fn min_pressure(&self) -> f64 {
        match *self {
            // A liquid cavitates rather than pulls; so does the strengthless rock of a
            // planet.
            Eos::IdealGas { .. } | Eos::Jwl { .. } | Eos::Tillotson { .. } | Eos::Murnaghan { .. } => 0.0,
            Eos::MieGruneisen { .. } | Eos::Polynomial { .. } | Eos::IsenbergSchuster { .. } => f64::NEG_INFINITY,
        }
    }

    /// Lowest specific internal energy (J/kg) a gas may reach at density `rho`: where
    /// its pressure vanishes (0 for an ideal gas; below 0 for detonation products, whose
    /// JWL terms hold pressure of their own). A solid's energy has no floor (−∞).
    pub fn energy_floor(&self, rho: f64) -> f64 {
        match *self {
            Eos::IdealGas { .. } => 0.0,
            Eos::Jwl { .. } => self.energy_from_pressure(rho, 0.0).min(0.0),
            Eos::MieGruneisen { .. }
            | Eos::Polynomial { .. }
            | Eos::IsenbergSchuster { .. }
            | Eos::Tillotson { .. }
            | Eos::Murnaghan { .. } => f64::NEG_INFINITY,
        }
    }

    /// Reference (zero-pressure) density of a solid (kg/m³); none for a gas (the ρ0 of
    /// detonation products is the explosive's, where they are not at zero pressure).
    pub fn reference_density(&self) -> Option<f64> {
        match *self {
            Eos::IdealGas { .. } | Eos::Jwl { .. } => None,
            Eos::MieGruneisen { rho0, .. }
            | Eos::Polynomial { rho0, .. }
            | Eos::IsenbergSchuster { rho0, .. }
            | Eos::Tillotson { rho0, .. }
            | Eos::Murnaghan { rho0, .. } => Some(rho0),
        }
    }

    /// Checks the parameters; the message names the offending one.
    pub fn validate(&self) -> Result<(), String> {
        match *self {
            Eos::IdealGas { gamma } => {
                if !(gamma > 1.0 && gamma.is_finite()) {
                    return Err(format!("gamma must be a number > 1, got {gamma}"));
                }
                Ok(())
            }
            Eos::MieGruneisen { rho0, c0, s, gamma0 } => {
                positive("rho0", rho0)?;
                positive("c0", c0)?;
                not_negative("s", s)?;
                not_negative("gamma0", gamma0)
            }
            Eos::Polynomial { rho0, k1, k2, k3, gamma0 } => {
                positive("rho0", rho0)?;
                positive("k1", k1)?;
                not_negative("k2", k2)?;
                not_negative("k3", k3)?;
                not_negative("gamma0", gamma0)
            }
            Eos::Jwl { rho0, a, b, r1, r2, omega } => {
                positive("rho0", rho0)?;
                not_negative("a", a)?;
                not_negative("b", b)?;
                positive("r1", r1)?;
                positive("r2", r2)?;
                positive("omega", omega)
            }
            Eos::IsenbergSchuster { rho0, k_initial, k_max, mu_star, gamma } => {
                positive("rho0", rho0)?;
                positive("k_initial", k_initial)?;
                if !(k_max >= k_initial && k_max.is_finite()) {
                    return Err(format!("k_max must be a number >= k_initial ({k_initial}), got {k_max}"));
                }
                positive("mu_star", mu_star)?;
                positive("gamma", gamma)
            }
            Eos::Tillotson { rho0, a, b, big_a, big_b, alpha, beta, e0, e_iv, e_cv } => {
                positive("rho0", rho0)?;
                positive("A", big_a)?;
                not_negative("B", big_b)?;
                not_negative("a", a)?;
                not_negative("b", b)?;
                not_negative("alpha", alpha)?;
                not_negative("beta", beta)?;
                positive("e0", e0)?;
                positive("e_iv", e_iv)?;
                if !(e_cv > e_iv && e_cv.is_finite()) {
                    return Err(format!("e_cv must be a number > e_iv ({e_iv}), got {e_cv}"));
                }
                Ok(())
            }
            Eos::Murnaghan { rho0, p0, k00, k0_prime, gamma } => {
                positive("rho0", rho0)?;
                not_negative("p0", p0)?;
                positive("k00", k00)?;
                positive("k0_prime", k0_prime)?;
                positive("gamma", gamma)
            }
        }
    }
}

/// The root of `f`, which rises with its argument: the bracket `(lo, hi)` is widened by
/// `widen` (applied to each end until `f(lo) ≤ 0 ≤ f(hi)`, at most 200 times), then
/// halved to round-off. `None` where no bracket is found.
pub(crate) fn rising_root(
    f: impl Fn(f64) -> f64,
    (mut lo, mut hi): (f64, f64),
    widen: (fn(f64) -> f64, fn(f64) -> f64),
) -> Option<f64> {
    for _ in 0..200 {
        if f(lo) <= 0.0 {
            break;
        }
        lo = widen.0(lo);
    }
    for _ in 0..200 {
        if f(hi) >= 0.0 {
            break;
        }
        hi = widen.1(hi);
    }
    if !(f(lo) <= 0.0 && f(hi) >= 0.0) {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

fn positive(name: &str, v: f64) -> Result<(), String> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(format!("{name} must be a number > 0, got {v}"))
    }
}

fn not_negative(name: &str, v: f64) -> Result<(), String> {
    if v >= 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(format!("{name} must be a number >= 0, got {v}"))
    }
}
