//! The material library: named materials with every parameter, its unit and its source.
//!
//! Ideal gases and metals (Mie–Grüneisen EOS with Steinberg–Guinan strength); explosives
//! join the same list with their own EOS, and [`Preset::parameters`] lists whatever
//! their models need. Each parameter says where its value comes from, so that `hefp materials NAME`
//! can print it and a user can check it.
//!
//! Gases are given at 1 atm (101325 Pa) and 15 °C (288.15 K), the sea-level state of the
//! ISO 2533 standard atmosphere. Their densities are those of the real gas there (from
//! the reference equations of state named in the sources, evaluated with CoolProp 8.1),
//! not `p M / (R T)`: the ideal-gas EOS is then started from the true density and
//! pressure, and only its temperature (which it does not carry) is off, by at most 0.6 %
//! (carbon dioxide, xenon).

use super::{Material, ROOM_TEMPERATURE};
use crate::burn::Detonation;
use crate::damage::{Cracks, Degradation, Nucleation};
use crate::eos::Eos;
use crate::strength::{MeltLaw, MohrCoulomb, SteinbergGuinan, Strength, Viscosity};
use std::sync::OnceLock;

/// 1 atm in Pa (exact by definition).
pub const ATMOSPHERE: f64 = 101_325.0;

/// 15 °C in K, the temperature of the ISO 2533 standard atmosphere at sea level.
pub const STANDARD_TEMPERATURE: f64 = 288.15;

/// One parameter of a preset: `value` in `unit` ("-" for a pure number), with the
/// reference it comes from.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// Name as printed; for an EOS parameter, its key in a scenario's `eos` table.
    pub name: &'static str,
    pub value: f64,
    pub unit: &'static str,
    pub source: &'static str,
}

/// A named material of the library.
#[derive(Clone, Debug, PartialEq)]
pub struct Preset {
    /// Lower-case name with `_` between words, as a scenario writes it.
    pub name: &'static str,
    pub description: &'static str,
    pub eos: Eos,
    /// Density in kg/m³ at the reference pressure and temperature.
    pub reference_density: f64,
    /// Pressure in Pa at which `reference_density` holds.
    pub reference_pressure: f64,
    /// Temperature in K at which `reference_density` holds.
    pub reference_temperature: f64,
    /// Every parameter: the EOS's first (under their keys), then the reference state
    /// and the properties behind it.
    pub parameters: Vec<Parameter>,
    pub strength: Strength,
    pub viscosity: Option<Viscosity>,
    pub specific_heat: Option<f64>,
    pub cracks: Option<Cracks>,
    pub detonation: Option<Detonation>,
    /// Why the preset must not be used as it stands (a row failing its consistency
    /// check), if it must not.
    pub flaw: Option<String>,
}

impl Preset {
    /// The material as a scenario uses it, under the preset's name.
    pub fn material(&self) -> Material {
        Material {
            name: self.name.to_string(),
            eos: self.eos.clone(),
            strength: self.strength,
            viscosity: self.viscosity,
            specific_heat: self.specific_heat,
            cracks: self.cracks,
            detonation: self.detonation,
        }
    }

    /// The parameter called `name`, if the preset has one.
    pub fn parameter(&self, name: &str) -> Option<&Parameter> {
        self.parameters.iter().find(|p| p.name == name)
    }

    /// Specific internal energy in J/kg at the reference state, through the EOS.
    pub fn reference_energy(&self) -> f64 {
        self.eos.energy_from_pressure(self.reference_density, self.reference_pressure)
    }

    /// Sound speed in m/s at the reference state, through the EOS.
    pub fn reference_sound_speed(&self) -> f64 {
        self.eos.sound_speed(self.reference_density, self.reference_energy())
    }
}

/// The name of an EOS's model, as its `type` is written in a scenario.
pub fn eos_kind(eos: &Eos) -> &'static str {
    match eos {
        Eos::IdealGas { .. } => "ideal_gas",
        Eos::MieGruneisen { .. } => "mie_gruneisen",
        Eos::Polynomial { .. } => "polynomial",
        Eos::Jwl { .. } => "jwl",
        Eos::IsenbergSchuster { .. } => "isenberg_schuster",
        Eos::Tillotson { .. } => "tillotson",
        Eos::Murnaghan { .. } => "murnaghan",
    }
}

/// Every preset, in the order `hefp materials` lists them.
pub fn presets() -> &'static [Preset] {
    static ALL: OnceLock<Vec<Preset>> = OnceLock::new();
    ALL.get_or_init(|| {
        GASES
            .iter()
            .map(Gas::preset)
            .chain(METALS.iter().map(Metal::preset))
            .chain(EXPLOSIVES.iter().map(Explosive::preset))
            .chain(ROCKS.iter().map(Rock::preset))
            .chain(WATERS.iter().map(Water::preset))
            .collect()
    })
}

/// The preset called `name`, ignoring case; a space or `-` counts as `_`
/// (`"Carbon dioxide"` finds `carbon_dioxide`).
pub fn preset(name: &str) -> Option<&'static Preset> {
    let wanted: String =
        name.trim().chars().map(|c| if c == ' ' || c == '-' { '_' } else { c.to_ascii_lowercase() }).collect();
    presets().iter().find(|p| p.name == wanted)
}

/// An ideal gas at 1 atm and 15 °C, as the table below writes it.
struct Gas {
    name: &'static str,
    description: &'static str,
    gamma: f64,
    gamma_source: &'static str,
    /// kg/m³ at 101325 Pa, 288.15 K.
    density: f64,
    density_source: &'static str,
    /// kg/mol.
    molar_mass: f64,
    molar_mass_source: &'static str,
}

impl Gas {
    fn preset(&self) -> Preset {
        Preset {
            name: self.name,
            description: self.description,
            eos: Eos::IdealGas { gamma: self.gamma },
            reference_density: self.density,
            reference_pressure: ATMOSPHERE,
            reference_temperature: STANDARD_TEMPERATURE,
            parameters: vec![
                Parameter { name: "gamma", value: self.gamma, unit: "-", source: self.gamma_source },
                Parameter {
                    name: "reference density",
                    value: self.density,
                    unit: "kg/m^3",
                    source: self.density_source,
                },
                Parameter {
                    name: "reference pressure",
                    value: ATMOSPHERE,
                    unit: "Pa",
                    source: "1 atm (exact by definition)",
                },
                Parameter {
                    name: "reference temperature",
                    value: STANDARD_TEMPERATURE,
                    unit: "K",
                    source: "15 °C, ISO 2533:1975 standard atmosphere at sea level",
                },
                Parameter {
                    name: "molar mass",
                    value: self.molar_mass,
                    unit: "kg/mol",
                    source: self.molar_mass_source,
                },
            ],
            strength: Strength::None,
            viscosity: None,
            specific_heat: None,
            cracks: None,
            detonation: None,
            flaw: None,
        }
    }
}

/// A metal: Mie–Grüneisen EOS on its linear U_s–u_p Hugoniot and Steinberg–Guinan
/// strength, at zero pressure and 300 K, as the table below writes it.
struct Metal {
    name: &'static str,
    description: &'static str,
    /// ρ0 kg/m³, c0 m/s, s, Γ0.
    hugoniot: [f64; 4],
    /// G0 Pa, Y0 Pa, Y_max Pa, β, n, ε_i, A Pa⁻¹, B K⁻¹, T_m0 K, a.
    strength: [f64; 10],
    /// c_p at 300 K, J/(kg K), standing in for c_v.
    specific_heat: f64,
    viscosity: Option<Viscosity>,
    cracks: Option<Cracks>,
    /// Where the EOS and strength rows come from.
    source: &'static str,
}

/// Where the metals' EOS and strength rows come from.
const STEINBERG: &str = "Steinberg, UCRL-MA-106439 (1996), via shared/data/materials.md [S]";
const STEINBERG_304: &str = "Steinberg (1996) 304 SS row: LLNL Spheral tests/functional/Strength/RotatingRod/RotatingSteelRod-2d.py (rho0, c0, s, G0, Y0, Ymax, beta, n, A, B, gamma0); Tm0 and a from Uintah SCG_304_SS.xml [S]";
const IRON: &str = "Armco iron: EOS Uintah MieGruneisenEOSIron.xml via materials.md [S]; G0, A, B from Guinan & Steinberg (1974) dG/dP 1.8, dG/dT -0.0387 GPa/K (Banerjee's testModelSt); Y0, beta, n fitted here to Johnson & Cook (1983) Armco iron A 175 MPa, B 380 MPa, n 0.32 (within 8 % for plastic strain 0.1-1) [D]; Tm0 1811 K; melt_a 1.5 assumed [A]";
const STEEL_4340: &str = "AISI 4340 steel as armour steel: Steinberg-Guinan set of Uintah SCGPlastic4340Steel.xml / Banerjee, Int. J. Solids Struct. 44 (2007) 834 (Ymax 1.25 GPa, the file's 0.25 a typo) [L]; EOS c0, s, gamma0 from Brown & Gust (1979) via Banerjee [L]; rho0 7830, c_p 477 from Uintah MaterialConst4340Steel.xml";
const CRC: &str = "CRC Handbook of Chemistry and Physics, c_p at 300 K (for c_v)";
/// Where the cracks' ductile nucleation (Johnson–Cook fracture strain) comes from.
const JOHNSON_COOK_1985: &str =
    "Johnson & Cook, Eng. Fract. Mech. 21 (1985) 31-48, fracture constants (OFHC copper, Armco iron) [L]";
/// The crack parameters: calibrated here (no published set, materials.md) so that
/// `hefp verify`'s symmetric spall problem gives a pull-back spall strength
/// ½ ρ0 c_b Δu_fs in the middle of experiments.md's range (docs/verification.md).
const CALIBRATED: &str =
    "calibrated against the spall strengths of shared/data/experiments.md (hefp verify, spall) [D]";

impl Metal {
    fn preset(&self) -> Preset {
        let [rho0, c0, s, gamma0] = self.hugoniot;
        let [g0, y0, ymax, beta, n, eps_i, a_p, b_t, tm0, melt_a] = self.strength;
        let sg = SteinbergGuinan {
            shear_modulus: g0,
            yield_stress: y0,
            max_yield_stress: ymax,
            beta,
            n,
            initial_plastic_strain: eps_i,
            pressure_coefficient: a_p,
            temperature_coefficient: b_t,
            melt_temperature: tm0,
            gamma0,
            melt_a,
            melt_law: MeltLaw::Steinberg,
        };
        let p = |name, value, unit| Parameter { name, value, unit, source: self.source };
        let mut parameters = vec![
            p("rho0", rho0, "kg/m^3"),
            p("c0", c0, "m/s"),
            p("s", s, "-"),
            p("gamma0", gamma0, "-"),
            p("shear_modulus", g0, "Pa"),
            p("yield_stress", y0, "Pa"),
            p("max_yield_stress", ymax, "Pa"),
            p("beta", beta, "-"),
            p("n", n, "-"),
            p("initial_plastic_strain", eps_i, "-"),
            p("pressure_coefficient", a_p, "1/Pa"),
            p("temperature_coefficient", b_t, "1/K"),
            p("melt_temperature", tm0, "K"),
            p("melt_a", melt_a, "-"),
            Parameter { name: "specific_heat", value: self.specific_heat, unit: "J/(kg K)", source: CRC },
            p("reference density", rho0, "kg/m^3"),
            Parameter {
                name: "reference pressure",
                value: 0.0,
                unit: "Pa",
                source: "the Hugoniot's zero-pressure state",
            },
            Parameter {
                name: "reference temperature",
                value: ROOM_TEMPERATURE,
                unit: "K",
                source: "Steinberg's reference, 300 K",
            },
        ];
        if let Some(c) = self.cracks {
            let q = |name, value, unit| Parameter { name, value, unit, source: CALIBRATED };
            parameters.extend([
                q("cracks k", c.k, "1/(Pa s)"),
                q("cracks sigma0", c.sigma0, "Pa"),
                q("cracks vc0", c.vc0, "m^3/kg"),
                q("cracks vc1", c.vc1, "m^3/kg"),
            ]);
            if let Some(n) = c.nucleation {
                let r = |name, value| Parameter { name, value, unit: "-", source: JOHNSON_COOK_1985 };
                parameters.extend([
                    r("cracks nucleation d1", n.d1),
                    r("cracks nucleation d2", n.d2),
                    r("cracks nucleation d3", n.d3),
                    r("cracks nucleation d4", n.d4),
                    r("cracks nucleation d5", n.d5),
                ]);
            }
        }
        if let Some(v) = self.viscosity {
            let source = "seed eq. (24), via shared/data/materials.md [D]";
            parameters.push(Parameter { name: "viscosity eta0", value: v.eta0, unit: "Pa s", source });
            parameters.push(Parameter { name: "viscosity t0", value: v.t0, unit: "K", source });
        }
        Preset {
            name: self.name,
            description: self.description,
            eos: Eos::MieGruneisen { rho0, c0, s, gamma0 },
            reference_density: rho0,
            reference_pressure: 0.0,
            reference_temperature: ROOM_TEMPERATURE,
            parameters,
            strength: Strength::SteinbergGuinan(sg),
            viscosity: self.viscosity,
            specific_heat: Some(self.specific_heat),
            cracks: self.cracks,
            detonation: None,
            flaw: None,
        }
    }
}

/// Rock for impacts (spec §4a): an Isenberg–Schuster EOS and Mohr–Coulomb strength.
/// Each row is `(value, source)`. No published Isenberg–Schuster set was found for
/// either rock: `K_I` is the measured initial bulk modulus K0, and `K_m`, `μ*` follow
/// from K0, its pressure derivative K0′ and a high-pressure slope through the
/// low-compression match `(K_m − K_I)/μ* = K0 (K0′ − 1)`, so they are derived, not
/// measured [D]. The shear modulus follows from K0 and the Poisson ratio.
struct Rock {
    name: &'static str,
    description: &'static str,
    rho0: (f64, &'static str),
    k_initial: (f64, &'static str),
    k_max: (f64, &'static str),
    mu_star: (f64, &'static str),
    gamma: (f64, &'static str),
    shear_modulus: (f64, &'static str),
    cohesion: (f64, &'static str),
    friction: (f64, &'static str),
    von_mises_limit: (f64, &'static str),
}

impl Rock {
    fn preset(&self) -> Preset {
        let p = |name, (value, source): (f64, &'static str), unit| Parameter { name, value, unit, source };
        let rho0 = self.rho0.0;
        Preset {
            name: self.name,
            description: self.description,
            eos: Eos::IsenbergSchuster {
                rho0,
                k_initial: self.k_initial.0,
                k_max: self.k_max.0,
                mu_star: self.mu_star.0,
                gamma: self.gamma.0,
            },
            reference_density: rho0,
            reference_pressure: 0.0,
            reference_temperature: ROOM_TEMPERATURE,
            parameters: vec![
                p("rho0", self.rho0, "kg/m^3"),
                p("k_initial", self.k_initial, "Pa"),
                p("k_max", self.k_max, "Pa"),
                p("mu_star", self.mu_star, "-"),
                p("gamma", self.gamma, "-"),
                p("shear_modulus", self.shear_modulus, "Pa"),
                p("cohesion", self.cohesion, "Pa"),
                p("friction", self.friction, "-"),
                p("von_mises_limit", self.von_mises_limit, "Pa"),
                p("reference density", self.rho0, "kg/m^3"),
                Parameter {
                    name: "reference pressure",
                    value: 0.0,
                    unit: "Pa",
                    source: "the EOS's zero-pressure state",
                },
                Parameter {
                    name: "reference temperature",
                    value: ROOM_TEMPERATURE,
                    unit: "K",
                    source: "room temperature",
                },
            ],
            strength: Strength::MohrCoulomb(MohrCoulomb {
                shear_modulus: self.shear_modulus.0,
                cohesion: self.cohesion.0,
                friction: self.friction.0,
                von_mises_limit: self.von_mises_limit.0,
            }),
            viscosity: None,
            specific_heat: None,
            cracks: None,
            detonation: None,
            flaw: None,
        }
    }
}

/// Intact-rock strength of Collins, Melosh & Ivanov (2004) as the iSALE decks of that
/// group use it: `C0 = Y_i0`, `α_f = μ_i`, `Y_vm = Y_m` (their curve is smooth between
/// the line and the cap; ours has a corner).
const COLLINS_GRANITE: &str = "Collins, Melosh & Ivanov, MAPS 39 (2004) 217, intact granite as in the iSALE Chicxulub decks (Rae et al. 2019, JGR Planets; isale-wiki 'Chicxulub crater formation') [M]";
const COLLINS_DUNITE: &str =
    "Collins et al. (2004) model, dunite mantle as in the iSALE Chicxulub decks (Rae et al. 2019) [M]";

const ROCKS: [Rock; 2] = [
    Rock {
        name: "granite",
        description: "granite, the crust of impact targets: Isenberg-Schuster EOS, Mohr-Coulomb strength",
        rho0: (2630.0, "Melosh, Impact Cratering (1989), Hugoniot table, via shared/data/materials.md [L]"),
        k_initial: (35.7e9, "K0 of Melosh (1989) citing Kieffer & Simonds (1980), Murnaghan K0' = 3.94 [M]"),
        k_max: (118e9, "the Murnaghan curve's slope dp/dx at x = 0.5, K0 1.5^(K0'-1) [D]"),
        mu_star: (0.78, "(K_m - K0)/(K0 (K0' - 1)) [D]"),
        gamma: (1.8, "a + b of granite's Tillotson set (Allen 1967), its low-energy Grüneisen coefficient [D]"),
        shear_modulus: (16.5e9, "3 K0 (1 - 2 nu)/(2 (1 + nu)) with Poisson's ratio 0.30 of the iSALE decks [D]"),
        cohesion: (10e6, COLLINS_GRANITE),
        friction: (2.0, COLLINS_GRANITE),
        von_mises_limit: (2.5e9, COLLINS_GRANITE),
    },
    Rock {
        name: "dunite",
        description: "dunite, the mantle of impact targets: Isenberg-Schuster EOS, Mohr-Coulomb strength",
        rho0: (3320.0, "ANEOS dunite (miluphcuda material_data/dunite_.ANEOS.cfg) [M]"),
        k_initial: (
            128e9,
            "forsterite K0 = 128 GPa, K0' = 4.2: Stixrude & Lithgow-Bertelloni, GJI 184 (2011) 1180 [M]",
        ),
        k_max: (
            398e9,
            "PREM's slope dp/dx at the core-mantle boundary against this rho0 (Dziewonski & Anderson 1981) [D]",
        ),
        mu_star: (0.66, "(K_m - K0)/(K0 (K0' - 1)) [D]"),
        gamma: (0.99, "forsterite gamma0, Stixrude & Lithgow-Bertelloni (2011) [M]"),
        shear_modulus: (76.8e9, "3 K0 (1 - 2 nu)/(2 (1 + nu)) with Poisson's ratio 0.25 of the iSALE decks [D]"),
        cohesion: (10e6, COLLINS_DUNITE),
        friction: (1.2, COLLINS_DUNITE),
        von_mises_limit: (3.5e9, COLLINS_DUNITE),
    },
];

/// Water for the ocean: Tillotson's EOS, no strength.
struct Water {
    name: &'static str,
    description: &'static str,
    rho0: (f64, &'static str),
}

/// Water's Tillotson constants: a, b, A (Pa), B (Pa), α, β, E0, E_iv, E_cv (J/kg).
const TILLOTSON_WATER: [f64; 9] = [0.7, 0.15, 2.18e9, 13.25e9, 10.0, 5.0, 7.0e6, 4.19e5, 2.69e6];
const MELOSH_WATER: &str = "Melosh, Impact Cratering (1989), appendix II, water, as SWIFT (tillotson.h, set_Til_water) and LLNL Spheral (MaterialPropertiesLib.py) tabulate it [M]";

impl Water {
    fn preset(&self) -> Preset {
        let [a, b, big_a, big_b, alpha, beta, e0, e_iv, e_cv] = TILLOTSON_WATER;
        let rho0 = self.rho0.0;
        let p = |name, value, unit| Parameter { name, value, unit, source: MELOSH_WATER };
        Preset {
            name: self.name,
            description: self.description,
            eos: Eos::Tillotson { rho0, a, b, big_a, big_b, alpha, beta, e0, e_iv, e_cv },
            reference_density: rho0,
            reference_pressure: 0.0,
            reference_temperature: ROOM_TEMPERATURE,
            parameters: vec![
                Parameter { name: "rho0", value: rho0, unit: "kg/m^3", source: self.rho0.1 },
                p("a", a, "-"),
                p("b", b, "-"),
                p("A", big_a, "Pa"),
                p("B", big_b, "Pa"),
                p("alpha", alpha, "-"),
                p("beta", beta, "-"),
                p("e0", e0, "J/kg"),
                p("e_iv", e_iv, "J/kg"),
                p("e_cv", e_cv, "J/kg"),
                Parameter { name: "reference density", value: rho0, unit: "kg/m^3", source: self.rho0.1 },
                Parameter {
                    name: "reference pressure",
                    value: 0.0,
                    unit: "Pa",
                    source: "the EOS's zero-pressure state",
                },
                Parameter {
                    name: "reference temperature",
                    value: ROOM_TEMPERATURE,
                    unit: "K",
                    source: "room temperature",
                },
            ],
            strength: Strength::None,
            viscosity: None,
            specific_heat: None,
            cracks: None,
            detonation: None,
            flaw: None,
        }
    }
}

const WATERS: [Water; 2] = [
    Water {
        name: "water",
        description: "water, Tillotson EOS (cavitates rather than pulls)",
        rho0: (998.0, MELOSH_WATER),
    },
    Water {
        name: "sea_water",
        description: "sea water, the ocean of impact targets: water's Tillotson constants at sea water's density",
        rho0: (1025.0, "sea water's density at the surface (UNESCO 1981 equation of state, 35 g/kg, 15 °C: 1025.9); the constants are fresh water's, no sea-water set was found [L]"),
    },
];

/// An explosive: JWL products and its CJ detonation, as the table below writes it.
struct Explosive {
    name: &'static str,
    description: &'static str,
    /// ρ0 kg/m³, D_CJ m/s, P_CJ Pa.
    cj: [f64; 3],
    /// A Pa, B Pa, R1, R2, ω, E0 J/m³.
    jwl: [f64; 6],
    source: &'static str,
}

const DOBRATZ: &str =
    "Dobratz & Crawford, LLNL Explosives Handbook, UCRL-52997 (1985), via shared/data/materials.md [L]";
const DOBRATZ_S: &str = "the German encyclopaedia article \"Zustandsgleichung von Jones-Wilkins-Lee\", citing UCRL-52997, via shared/data/materials.md [S]";

impl Explosive {
    fn preset(&self) -> Preset {
        let [rho0, d, p_cj] = self.cj;
        let [a, b, r1, r2, omega, e0] = self.jwl;
        let eos = Eos::Jwl { rho0, a, b, r1, r2, omega };
        let detonation = Detonation { velocity: d, pressure: p_cj, energy_per_volume: e0, ramp: 2.0, cj_volume: false };
        let check = crate::burn::CjCheck::of(&eos, rho0, &detonation);
        let flaw = (!check.consistent()).then(|| {
            format!(
                "its JWL row fails the CJ consistency check: the products' pressure at the CJ point is {:+.1} % off P_CJ and their isentrope's slope {:+.1} % off the Rayleigh line's (tolerance {} %)",
                100.0 * (check.pressure_ratio - 1.0),
                100.0 * (check.slope_ratio - 1.0),
                100.0 * crate::burn::CJ_TOLERANCE
            )
        });
        let q = |name, value, unit| Parameter { name, value, unit, source: self.source };
        // The products at the explosive's density holding the whole detonation energy.
        let e = e0 / rho0;
        let reference_pressure = eos.pressure(rho0, e);
        Preset {
            name: self.name,
            description: self.description,
            eos,
            reference_density: rho0,
            reference_pressure,
            reference_temperature: ROOM_TEMPERATURE,
            parameters: vec![
                q("rho0", rho0, "kg/m^3"),
                q("a", a, "Pa"),
                q("b", b, "Pa"),
                q("r1", r1, "-"),
                q("r2", r2, "-"),
                q("omega", omega, "-"),
                q("detonation velocity", d, "m/s"),
                q("detonation pressure", p_cj, "Pa"),
                q("detonation energy_per_volume", e0, "J/m^3"),
                Parameter {
                    name: "detonation ramp",
                    value: 2.0,
                    unit: "spacings",
                    source: "hefp default (burn ramp width)",
                },
                Parameter { name: "reference density", value: rho0, unit: "kg/m^3", source: self.source },
                Parameter {
                    name: "reference pressure",
                    value: reference_pressure,
                    unit: "Pa",
                    source: "the products at rho0 holding E0 (the explosive starts with E = E0/rho0, inert until lit)",
                },
                Parameter {
                    name: "reference temperature",
                    value: ROOM_TEMPERATURE,
                    unit: "K",
                    source: "the unreacted explosive at room temperature",
                },
            ],
            strength: Strength::None,
            viscosity: None,
            specific_heat: None,
            cracks: None,
            detonation: Some(detonation),
            flaw,
        }
    }
}

/// GPa in Pa.
const GPA: f64 = 1e9;

const EXPLOSIVES: [Explosive; 9] = [
    Explosive {
        name: "tnt",
        description: "TNT, cast",
        cj: [1630.0, 6930.0, 21.0 * GPA],
        jwl: [371.2 * GPA, 3.231 * GPA, 4.15, 0.95, 0.30, 7.0 * GPA],
        source: DOBRATZ,
    },
    Explosive {
        name: "tnt_alternate",
        description: "TNT, the second JWL set",
        cj: [1630.0, 6930.0, 21.0 * GPA],
        jwl: [373.8 * GPA, 3.747 * GPA, 4.15, 0.90, 0.35, 6.0 * GPA],
        source: DOBRATZ_S,
    },
    Explosive {
        name: "composition_b",
        description: "Composition B (RDX/TNT 64/36)",
        cj: [1717.0, 7980.0, 29.5 * GPA],
        jwl: [524.2 * GPA, 7.678 * GPA, 4.20, 1.10, 0.34, 8.5 * GPA],
        source: DOBRATZ_S,
    },
    Explosive {
        name: "octol",
        description: "Octol 75/25 (HMX/TNT)",
        cj: [1821.0, 8480.0, 34.2 * GPA],
        jwl: [748.6 * GPA, 13.38 * GPA, 4.50, 1.20, 0.38, 9.6 * GPA],
        source: DOBRATZ,
    },
    Explosive {
        name: "lx_14",
        description: "LX-14 (HMX/Estane 95.5/4.5)",
        cj: [1835.0, 8800.0, 37.0 * GPA],
        jwl: [826.1 * GPA, 17.24 * GPA, 4.55, 1.32, 0.38, 10.2 * GPA],
        source: DOBRATZ,
    },
    Explosive {
        name: "petn",
        description: "PETN (low confidence)",
        cj: [1770.0, 8300.0, 33.5 * GPA],
        jwl: [617.0 * GPA, 16.93 * GPA, 4.40, 1.20, 0.25, 10.1 * GPA],
        source: DOBRATZ,
    },
    Explosive {
        name: "c4",
        description: "C-4 (low confidence)",
        cj: [1601.0, 8190.0, 28.0 * GPA],
        jwl: [609.8 * GPA, 12.95 * GPA, 4.50, 1.40, 0.25, 9.0 * GPA],
        source: DOBRATZ,
    },
    Explosive {
        name: "pbx_9501",
        description: "PBX 9501 (HMX/Estane/BDNPA-F 95/2.5/2.5)",
        cj: [1840.0, 8800.0, 37.0 * GPA],
        jwl: [852.4 * GPA, 18.02 * GPA, 4.55, 1.30, 0.38, 10.2 * GPA],
        source: DOBRATZ,
    },
    Explosive {
        name: "hmx",
        description: "HMX",
        cj: [1891.0, 9110.0, 42.0 * GPA],
        jwl: [778.3 * GPA, 7.071 * GPA, 4.20, 1.00, 0.30, 10.5 * GPA],
        source: DOBRATZ,
    },
];

/// Mbar⁻¹ in Pa⁻¹.
const PER_MBAR: f64 = 1e-11;

const METALS: [Metal; 9] = [
    Metal {
        name: "copper",
        description: "OFHC copper (half hard), Steinberg–Guinan, with the seed's viscosity (24)",
        hugoniot: [8930.0, 3940.0, 1.489, 2.02],
        strength: [47.7e9, 0.12e9, 0.64e9, 36.0, 0.45, 0.0, 2.83 * PER_MBAR, 3.77e-4, 1790.0, 1.5],
        specific_heat: 385.0,
        viscosity: Some(Viscosity { eta0: 5e-3, t0: 4380.0 }),
        cracks: Some(Cracks {
            k: 0.05,
            sigma0: 1.0e9,
            vc0: 1e-8,
            vc1: 1e-5,
            degradation: Degradation::Exponential,
            nucleation: Some(Nucleation { d1: 0.54, d2: 4.89, d3: -3.03, d4: 0.014, d5: 1.12 }),
        }),
        source: STEINBERG,
    },
    Metal {
        name: "aluminium_6061",
        description: "aluminium alloy 6061-T6, Steinberg–Guinan",
        hugoniot: [2703.0, 5240.0, 1.40, 1.97],
        strength: [27.6e9, 0.29e9, 0.68e9, 125.0, 0.10, 0.0, 6.52 * PER_MBAR, 6.16e-4, 1220.0, 1.5],
        specific_heat: 897.0,
        viscosity: None,
        cracks: Some(Cracks {
            k: 0.05,
            sigma0: 0.55e9,
            vc0: 1e-8,
            vc1: 3e-5,
            degradation: Degradation::Hyperbolic,
            nucleation: None,
        }),
        source: STEINBERG,
    },
    Metal {
        name: "aluminium_7075",
        description: "aluminium alloy 7075-T6, Steinberg–Guinan",
        hugoniot: [2803.0, 5200.0, 1.36, 2.20],
        strength: [26.7e9, 0.42e9, 0.81e9, 965.0, 0.10, 0.0, 6.52 * PER_MBAR, 6.16e-4, 1220.0, 1.7],
        specific_heat: 897.0,
        viscosity: None,
        cracks: None,
        source: STEINBERG,
    },
    Metal {
        name: "tantalum",
        description: "tantalum, Steinberg–Guinan",
        hugoniot: [16690.0, 3410.0, 1.20, 1.67],
        strength: [69.0e9, 0.77e9, 1.10e9, 22.0, 0.283, 0.0, 1.45 * PER_MBAR, 1.30e-4, 4340.0, 1.3],
        specific_heat: 140.0,
        viscosity: None,
        cracks: Some(Cracks {
            k: 0.05,
            sigma0: 5.0e9,
            vc0: 1e-8,
            vc1: 6e-6,
            degradation: Degradation::Hyperbolic,
            nucleation: None,
        }),
        source: STEINBERG,
    },
    Metal {
        name: "tungsten",
        description: "tungsten, Steinberg–Guinan",
        hugoniot: [19300.0, 4030.0, 1.237, 1.67],
        strength: [160.0e9, 2.2e9, 4.0e9, 24.0, 0.19, 0.0, 0.938 * PER_MBAR, 1.38e-4, 4520.0, 1.3],
        specific_heat: 132.0,
        viscosity: None,
        cracks: None,
        source: STEINBERG,
    },
    Metal {
        name: "uranium",
        description: "depleted uranium, Steinberg–Guinan",
        hugoniot: [19050.0, 2480.0, 1.53, 2.32],
        strength: [86.7e9, 0.40e9, 1.68e9, 2000.0, 0.16, 0.0375, 3.46 * PER_MBAR, 7.84e-4, 1710.0, 1.8],
        specific_heat: 116.0,
        viscosity: None,
        cracks: None,
        source: STEINBERG,
    },
    Metal {
        name: "stainless_304",
        description: "304 stainless steel, Steinberg–Guinan",
        hugoniot: [7900.0, 4570.0, 1.49, 1.93],
        strength: [77.0e9, 0.34e9, 2.5e9, 43.0, 0.35, 0.0, 2.26 * PER_MBAR, 4.55e-4, 2380.0, 1.4],
        specific_heat: 500.0,
        viscosity: None,
        cracks: None,
        source: STEINBERG_304,
    },
    Metal {
        name: "iron",
        description: "Armco iron (α phase, below the 13 GPa transition), Steinberg–Guinan form fitted to Johnson–Cook",
        hugoniot: [7870.0, 3574.0, 1.92, 1.69],
        strength: [81.9e9, 0.175e9, 2.5e9, 1000.0, 0.1545, 0.0, 2.20 * PER_MBAR, 4.73e-4, 1811.0, 1.5],
        specific_heat: 449.0,
        viscosity: None,
        cracks: Some(Cracks {
            k: 0.05,
            sigma0: 1.85e9,
            vc0: 1e-8,
            vc1: 1.2e-5,
            degradation: Degradation::Hyperbolic,
            nucleation: Some(Nucleation { d1: -2.20, d2: 5.43, d3: -0.47, d4: 0.016, d5: 0.63 }),
        }),
        source: IRON,
    },
    Metal {
        name: "steel_4340",
        description: "AISI 4340 steel, the armour steel, Steinberg–Guinan",
        hugoniot: [7830.0, 3935.0, 1.578, 1.69],
        strength: [81.8e9, 1.15e9, 1.25e9, 2.0, 0.50, 0.0, 2.06 * PER_MBAR, 1.6e-4, 2310.0, 1.67],
        specific_heat: 477.0,
        viscosity: None,
        cracks: None,
        source: STEEL_4340,
    },
];

const TOOLBOX: &str = "Engineering ToolBox, Specific Heat Ratio of Gases (cp/cv near 20 °C, 1 atm)";
const MONATOMIC: &str = "monatomic ideal gas, cp/cv = (5/2 R)/(3/2 R) = 5/3 (kinetic theory)";
const CIAAW: &str = "CIAAW standard atomic weights";

const GASES: [Gas; 9] = [
    Gas {
        name: "air",
        description: "dry air, ISO 2533 standard atmosphere at sea level",
        gamma: 1.4,
        gamma_source: "ISO 2533:1975 standard atmosphere (kappa = 1.4)",
        density: 1.225,
        density_source: "ISO 2533:1975 standard atmosphere at sea level",
        molar_mass: 0.028_964_4,
        molar_mass_source: "ISO 2533:1975 standard atmosphere",
    },
    Gas {
        name: "nitrogen",
        description: "nitrogen gas, N2",
        gamma: 1.4,
        gamma_source: TOOLBOX,
        density: 1.185,
        density_source: "Span et al., J. Phys. Chem. Ref. Data 29, 1361 (2000), via CoolProp 8.1",
        molar_mass: 0.028_013_4,
        molar_mass_source: CIAAW,
    },
    Gas {
        name: "oxygen",
        description: "oxygen gas, O2",
        gamma: 1.395,
        gamma_source: TOOLBOX,
        density: 1.354,
        density_source: "Schmidt & Wagner, Fluid Phase Equilib. 19, 175 (1985), via CoolProp 8.1",
        molar_mass: 0.031_998_8,
        molar_mass_source: CIAAW,
    },
    Gas {
        name: "hydrogen",
        description: "normal hydrogen gas, H2",
        gamma: 1.405,
        gamma_source: TOOLBOX,
        density: 0.085_20,
        density_source: "Leachman et al., J. Phys. Chem. Ref. Data 38, 721 (2009), via CoolProp 8.1",
        molar_mass: 0.002_015_88,
        molar_mass_source: CIAAW,
    },
    Gas {
        name: "carbon_dioxide",
        description: "carbon dioxide gas, CO2",
        gamma: 1.289,
        gamma_source: TOOLBOX,
        density: 1.872,
        density_source: "Span & Wagner, J. Phys. Chem. Ref. Data 25, 1509 (1996), via CoolProp 8.1",
        molar_mass: 0.044_009_5,
        molar_mass_source: CIAAW,
    },
    Gas {
        name: "helium",
        description: "helium, He (monatomic)",
        gamma: 5.0 / 3.0,
        gamma_source: MONATOMIC,
        density: 0.169_2,
        density_source: "Ortiz-Vega et al., helium reference EOS (NIST, 2023), via CoolProp 8.1",
        molar_mass: 0.004_002_602,
        molar_mass_source: CIAAW,
    },
    Gas {
        name: "neon",
        description: "neon, Ne (monatomic)",
        gamma: 5.0 / 3.0,
        gamma_source: MONATOMIC,
        density: 0.853_0,
        density_source: "Thol et al., neon reference EOS (2019), via CoolProp 8.1",
        molar_mass: 0.020_179_7,
        molar_mass_source: CIAAW,
    },
    Gas {
        name: "argon",
        description: "argon, Ar (monatomic)",
        gamma: 5.0 / 3.0,
        gamma_source: MONATOMIC,
        density: 1.691,
        density_source: "Tegeler et al., J. Phys. Chem. Ref. Data 28, 779 (1999), via CoolProp 8.1",
        molar_mass: 0.039_948,
        molar_mass_source: CIAAW,
    },
    Gas {
        name: "xenon",
        description: "xenon, Xe (monatomic)",
        gamma: 5.0 / 3.0,
        gamma_source: MONATOMIC,
        density: 5.585,
        density_source: "Lemmon & Span, J. Chem. Eng. Data 51, 785 (2006), via CoolProp 8.1",
        molar_mass: 0.131_293,
        molar_mass_source: CIAAW,
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_explosive_passes_the_cj_check_or_is_flagged() {
        // UCRL-52997's rows as shared/data/materials.md gives them: seven agree with
        // their CJ state to within 0.2 %; PBX 9501's and HMX's do not (2–3 %).
        let mut flagged = Vec::new();
        for p in presets().iter().filter(|p| p.detonation.is_some()) {
            let d = p.detonation.expect("explosive");
            let check = crate::burn::CjCheck::of(&p.eos, p.reference_density, &d);
            assert_eq!(p.flaw.is_some(), !check.consistent(), "{}: {check:?}", p.name);
            if p.flaw.is_some() {
                flagged.push(p.name);
            } else {
                // Γ_CJ = ρ0 D²/P_CJ − 1 in the handbook's band.
                let g = p.reference_density * d.velocity * d.velocity / d.pressure - 1.0;
                assert!((2.6..3.0).contains(&g), "{}: Γ_CJ {g}", p.name);
            }
        }
        assert_eq!(flagged, ["pbx_9501", "hmx"]);
    }

    /// The molar gas constant in J/(mol K) (exact since the 2019 SI).
    const R: f64 = 8.314_462_618;

    #[test]
    fn every_preset_is_valid_and_complete() {
        assert!(!presets().is_empty());
        for p in presets() {
            p.eos.validate().unwrap_or_else(|e| panic!("{}: {e}", p.name));
            assert!(p.reference_density > 0.0 && p.reference_density.is_finite(), "{}", p.name);
            assert!(!p.description.is_empty(), "{}", p.name);
            let e = p.reference_energy();
            assert!(e.is_finite() && e >= 0.0, "{}: e = {e}", p.name);
            assert!(p.reference_sound_speed() > 0.0, "{}", p.name);
            for q in &p.parameters {
                assert!(q.value.is_finite(), "{}: {}", p.name, q.name);
                assert!(!q.unit.is_empty() && !q.source.is_empty(), "{}: {}", p.name, q.name);
            }
            // The fields and the printed parameters are the same numbers.
            assert_eq!(p.parameter("reference density").map(|q| q.value), Some(p.reference_density));
            assert_eq!(p.parameter("reference pressure").map(|q| q.value), Some(p.reference_pressure));
            assert_eq!(p.parameter("reference temperature").map(|q| q.value), Some(p.reference_temperature));
            if let Eos::IdealGas { gamma } = p.eos {
                assert_eq!(p.parameter("gamma").map(|q| q.value), Some(gamma));
            }
        }
    }

    #[test]
    fn names_are_unique_and_written_as_in_a_scenario() {
        for (i, p) in presets().iter().enumerate() {
            assert!(p.name.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'), "{}", p.name);
            assert!(presets()[..i].iter().all(|q| q.name != p.name), "{} twice", p.name);
            assert_eq!(preset(p.name).map(|q| q.name), Some(p.name));
        }
    }

    #[test]
    fn lookup_ignores_case() {
        assert_eq!(preset("AIR").map(|p| p.name), Some("air"));
        assert_eq!(preset("Helium").map(|p| p.name), Some("helium"));
        assert_eq!(preset("Carbon Dioxide").map(|p| p.name), Some("carbon_dioxide"));
        assert_eq!(preset("carbon-dioxide").map(|p| p.name), Some("carbon_dioxide"));
        assert!(preset("ari").is_none());
        assert!(preset("").is_none());
    }

    #[test]
    fn the_gamma_values_are_the_tabulated_ones() {
        let gamma = |name: &str| match preset(name).unwrap().eos {
            Eos::IdealGas { gamma } => gamma,
            _ => f64::NAN,
        };
        assert_eq!(gamma("air"), 1.4);
        assert_eq!(gamma("nitrogen"), 1.4);
        assert_eq!(gamma("oxygen"), 1.395);
        assert_eq!(gamma("hydrogen"), 1.405);
        assert_eq!(gamma("carbon_dioxide"), 1.289);
        for monatomic in ["helium", "neon", "argon", "xenon"] {
            assert_eq!(gamma(monatomic), 5.0 / 3.0);
        }
    }

    #[test]
    fn metals_are_valid_solids_with_their_tabulated_moduli() {
        for name in ["copper", "aluminium_6061", "aluminium_7075", "tantalum", "tungsten", "uranium"] {
            let p = preset(name).unwrap_or_else(|| panic!("{name}"));
            p.material().validate().unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(!p.material().strength.is_none(), "{name}");
            // Zero pressure and energy at the reference density; c is the bulk c0 there.
            assert_eq!(p.reference_energy(), 0.0, "{name}");
            assert_eq!(p.reference_sound_speed(), p.parameter("c0").unwrap().value, "{name}");
        }
        let cu = preset("copper").unwrap();
        assert_eq!(cu.parameter("shear_modulus").unwrap().value, 47.7e9);
        // materials.md: η = 1.1×10⁴ Pa·s at 300 K.
        let eta = cu.material().viscosity.map_or(0.0, |v| v.at(300.0));
        assert!((eta / 1.1e4 - 1.0).abs() < 0.01, "{eta}");
    }

    #[test]
    fn air_has_its_sound_speed_at_the_reference_state() {
        let air = preset("air").unwrap();
        assert_eq!(air.reference_pressure, 101_325.0);
        let c = air.reference_sound_speed();
        assert!((c / 340.3 - 1.0).abs() < 0.005, "c = {c} m/s");
        let e = air.reference_energy();
        assert!((air.eos.pressure(air.reference_density, e) - 101_325.0).abs() < 1e-6);
    }

    /// A typo in a density or a molar mass shows as a gas far from `p M / (R T)`; real
    /// gases at 1 atm are within 0.6 % of it.
    #[test]
    fn densities_agree_with_the_molar_masses() {
        for p in presets().iter().filter(|p| matches!(p.eos, Eos::IdealGas { .. })) {
            let m = p.parameter("molar mass").unwrap().value;
            let ideal = p.reference_pressure * m / (R * p.reference_temperature);
            let z = ideal / p.reference_density;
            assert!((z - 1.0).abs() < 0.007, "{}: p M / (R T rho) = {z}", p.name);
        }
    }
}
