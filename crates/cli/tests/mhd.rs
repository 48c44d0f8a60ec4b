//! Z-pinch MHD (spec §5, §7), ideal: the fast magnetosonic wave and the frozen flux, a
//! Bennett pinch at rest, and a current-driven implosion against the snowplow model.
//! `hefp verify` runs the same problems finer (docs/verification.md).

use hefp::pinch;

/// A standing fast wave across the field at 32 particles per wavelength: its phase
/// speed within 1 % of √(c² + v_A²) (measured −0.31 %; −1.29 % at 16, −0.075 % at
/// 64: second order), and planar frozen flux, B/ρ = Φ/m, to round-off.
#[test]
fn the_fast_magnetosonic_wave_runs_at_its_speed_and_the_flux_stays_frozen() {
    let r = pinch::fast_wave(32).unwrap_or_else(|e| panic!("{e}"));
    assert!((r.speed / r.exact - 1.0).abs() < 0.01, "speed {} against {}", r.speed, r.exact);
    assert!(r.frozen_flux < 1e-12, "B/ρ changed by {:e}", r.frozen_flux);
}

/// Bennett's pinch out to 2a (where Kadomtsev's m = 0 criterion holds everywhere) at
/// 20 particles across a: over 10 Alfvén transit times the mass-weighted L1 departure
/// of the density from the profile stays below 1 % (measured 0.34 %), the total flux
/// is unchanged to round-off, and the energy balance (kinetic + internal + magnetic −
/// the drive's work) within 2e-3 (measured 6.4e-4: a magnetised particle's internal
/// energy follows its own equation, so the sum is conserved to truncation error).
#[test]
fn a_bennett_pinch_stays_at_rest_for_ten_alfven_transits() {
    let r = pinch::equilibrium(true, 20, 2.0, 4, 10.0).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.density_drift < 0.01, "density drift {}", r.density_drift);
    assert!(r.flux_change.abs() < 1e-12, "flux changed by {:e}", r.flux_change);
    assert!(r.energy_change.abs() < 2e-3, "energy balance changed by {:e}", r.energy_change);
}

/// The seed's current pulse driving a column of nearly isothermal gas (γ = 1.01, shock
/// compression 201: the snowplow's thin sheet) follows the snowplow model within 15 %
/// until its sheet reaches 0.2 R0 at 0.9 µs (measured 8.3 %, at the end). The total
/// energy less what the drive delivered is conserved: the field stays outside (no flux
/// inside), and the drive's work enters each particle's total energy.
#[test]
fn a_thin_shell_implosion_follows_the_snowplow_and_conserves_energy() {
    let text = pinch::column_text(50, 4, 0.9e-6, 1.01, false);
    let r = pinch::implosion(&text, "column.toml", 0.9e-6, 2e-8).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.worst < 0.15, "radius off the snowplow by {} at worst: {:?}", r.worst, r.trajectory);
    assert!(r.energy_change.abs() < 1e-9, "energy balance changed by {:e} of the delivered", r.energy_change);
}

/// `hefp run` tracks a current-driven pinch's radius (`pinch_radius.csv`): for the
/// thin-shell column (γ = 1.01) at 20 across, its outer radius starts at R0 and the
/// radius of 90 % of its mass follows the snowplow's sheet within 15 % from when the
/// sheet is inside √0.9 R0 (where the snowplow's own 90 % lies on the sheet) until it
/// reaches 0.2 R0 (measured 2.8 %; the outer radius, which
/// `a_thin_shell_implosion_follows_the_snowplow_and_conserves_energy` checks at 50
/// across, is 14.9 % off at 20).
#[test]
fn a_run_tracks_the_pinch_radius_beside_the_snowplow() {
    use hefp::run::{self, RunPlan, Start, Verbosity};
    let text = pinch::column_text(20, 4, 0.9e-6, 1.01, false);
    let scenario = hefp_scenario::Scenario::parse(&text, "column.toml").unwrap_or_else(|e| panic!("{e}"));
    let plan = RunPlan::from_scenario(&scenario);
    let parent = tempfile::tempdir().expect("tempdir");
    let dir = run::new_run_dir(parent.path(), "column").expect("dir");
    let sim = scenario.build().unwrap_or_else(|e| panic!("{e}"));
    let current = sim.mhd.as_ref().and_then(|m| m.current.clone()).expect("a current");
    let summary = run::run(Start::Fresh(sim), &plan, &dir, Verbosity::Quiet).unwrap_or_else(|e| panic!("{e}"));
    assert!(dir.join("pinch_radius.png").exists());
    let csv = std::fs::read_to_string(dir.join("pinch_radius.csv")).expect("pinch_radius.csv");
    let rows: Vec<Vec<f64>> =
        csv.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect()).collect();
    // One row at the start and one per step, in time, every radius a length.
    assert_eq!(rows.len() as u64, summary.steps + 1);
    assert!(rows.windows(2).all(|w| w[1][0] > w[0][0]), "times out of order");
    assert!(rows.iter().all(|r| r.len() == 4 && r[1..].iter().all(|v| v.is_finite() && *v > 0.0)), "a radius missing");
    let r0 = rows[0][1];
    assert!((r0 - 0.025).abs() < 1e-12, "R0 {r0}");
    let sheet = hefp_exact::snowplow::trajectory(0.1, r0, |t| current.at(t), 0.01 * r0, 0.9e-6, 20_000);
    let mut worst = 0.0f64;
    for row in &rows {
        let Some(exact) = hefp_exact::snowplow::radius_at(&sheet, row[0]) else { continue };
        if exact < 0.2 * r0 {
            break;
        }
        if exact < 0.9f64.sqrt() * r0 {
            worst = worst.max((row[2] / exact - 1.0).abs());
        }
    }
    assert!(worst > 0.0 && worst < 0.15, "90 % of the mass off the snowplow by {worst}");
}

/// A driven pinch with a field inside (a Bennett profile under the column's current
/// pulse) gives the same bits on one and two threads: the drive's limit on the step and
/// its delivered energy are reduced in a fixed order.
#[test]
fn a_driven_magnetised_pinch_gives_the_same_bits_on_one_and_two_threads() {
    let (text, _) = pinch::equilibrium_text(true, 10, 2.0, 4, 2.0);
    let mut scenario = hefp_scenario::Scenario::parse(&text, "pinch.toml").unwrap_or_else(|e| panic!("{e}"));
    let pulse = hefp_core::mhd::Waveform::Pulse { peak: 1.2e6, rise: 5.0e-8, fall: 5.0e-7 };
    scenario.mhd.as_mut().expect("[mhd]").current = Some(pulse);
    let go = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        pool.install(|| {
            let mut sim = scenario.build().unwrap_or_else(|e| panic!("{e}"));
            for _ in 0..60 {
                sim.step(1.0).unwrap_or_else(|e| panic!("{e}"));
            }
            (sim.particles, sim.driven_energy.to_bits())
        })
    };
    let (a, b) = (go(1), go(2));
    assert!(a.1 != 0.0f64.to_bits(), "the drive delivered nothing");
    assert_eq!(a, b);
}

/// A line current diffusing through a uniform resistive medium follows
/// `B = (μ0 I/(2π r)) (1 − exp(−r²/(4 D t)))` within 2 % (L1, inside twice the final
/// diffusion radius) at 16 particles per initial radius, with steps far past an explicit
/// scheme's limit; the Joule heat is the magnetic energy lost plus the Poynting flux in.
#[test]
fn a_line_current_diffuses_as_the_exact_solution_and_heats_the_medium_by_what_the_field_lost() {
    let r = pinch::diffusion(16).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{r:?}");
    assert!(r.l1 < 0.02, "L1 error {} of the field", r.l1);
    assert!(r.diffusion_number > 1.0, "D dt/h^2 only {}", r.diffusion_number);
    assert!(r.energy_change.abs() < 1e-6, "energy balance changed by {:e} of the Joule heat", r.energy_change);
}

/// The implicit diffusion's sums (the conjugate gradients' dot products, the Poynting
/// flux) are taken in fixed chunks: the same bits on one and two threads.
#[test]
fn resistive_diffusion_gives_the_same_bits_on_one_and_two_threads() {
    let go = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        pool.install(|| {
            let r = pinch::diffusion(8).unwrap_or_else(|e| panic!("{e}"));
            (r.l1.to_bits(), r.heat.to_bits(), r.energy_change.to_bits())
        })
    };
    assert_eq!(go(1), go(2));
}

/// The m = 0 (sausage) instability of a sharp-boundary pinch grows within 20 % of
/// `γ² = (v_A/a)² ka I1(ka)/I0(ka)` at ka = π and 2π, 20 particles across the radius
/// (measured +9.1 % and −2.4 %).
#[test]
fn the_sausage_instability_grows_at_the_sharp_boundary_rate() {
    for ka in [std::f64::consts::PI, 2.0 * std::f64::consts::PI] {
        let r = pinch::sausage(20, ka).unwrap_or_else(|e| panic!("{e}"));
        let ratio = r.growth / r.exact;
        assert!((ratio - 1.0).abs() < 0.2, "ka = {ka}: growth {} against {} ({ratio})", r.growth, r.exact);
        let last = r.samples.last().expect("samples").1;
        assert!(last > 5.0, "ka = {ka}: the ripple grew only {last}-fold");
    }
}

/// Electrons at 100 eV and ions at 10 eV in neon (Z = 8) relax towards 90 eV as the
/// exchange ODE says, within 0.5 % at every sample (measured 8 × 10⁻⁵), and the
/// total energy stays what it was.
#[test]
fn two_temperatures_relax_as_their_ode_says() {
    let r = pinch::relaxation(25e-6).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.worst < 5e-3, "off the ODE by {} at worst: {:?}", r.worst, r.samples);
    let (_, te, ti, _, _) = *r.samples.last().expect("samples");
    assert!(te / ti < 1.01 && te > ti, "not relaxed: T_e {te}, T_i {ti}");
    assert!(r.energy_change.abs() < 1e-12, "energy changed by {:e}", r.energy_change);
}

/// The Z-pinch Noh problem (Velikovich et al. 2012): cold gas with ρ ∝ r² and a
/// uniform current density flowing in at 5.33 times the shock speed stagnates behind
/// a shock whose speed is within 3 % of the self-similar solution's (measured
/// +1.3 %), and the shocked gas's density between 0.7 and 0.9 of the shock radius is
/// within 3 % of the exact one (measured −2.8 %), at 160 particles across R (20 across
/// the shock's final radius).
#[test]
fn the_z_pinch_noh_shock_runs_at_its_exact_speed_and_compression() {
    let r = pinch::magnetised_noh(160).unwrap_or_else(|e| panic!("{e}"));
    let speed = r.shock_speed / r.shock_speed_exact - 1.0;
    assert!(speed.abs() < 0.03, "shock speed off by {speed:+.4}: {:?}", r.samples);
    assert!((r.compression - 1.0).abs() < 0.03, "shocked density off by {:+.4}", r.compression - 1.0);
}

/// Neon at 300 eV and z = 0.1 ionises: its charge and electron temperature follow the
/// ODE of the average-ion model with the electron–ion exchange within 1 % at every
/// sample (measured 0.20 % and 0.43 %), it ends within 0.5 % of the charge (and 1 %
/// of the temperature) at which the energy left balances ionisation against
/// recombination, every particle alike, and the energy, ionisation's included, is
/// conserved to round-off.
#[test]
fn a_hot_neon_plasma_ionises_as_its_ode_says_and_keeps_its_energy() {
    let r = pinch::ionisation_box(25e-6).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.worst_charge < 0.01, "z off the ODE by {} at worst: {:?}", r.worst_charge, r.samples);
    assert!(r.worst_temperature < 0.01, "T_e off the ODE by {} at worst: {:?}", r.worst_temperature, r.samples);
    let &(_, z, te, _, _, _) = r.samples.last().expect("samples");
    let (z_eq, t_eq) = r.equilibrium;
    assert!((z / z_eq - 1.0).abs() < 5e-3, "z {z} at the end, equilibrium {z_eq}");
    assert!((te / t_eq - 1.0).abs() < 0.01, "T_e {te} K at the end, equilibrium {t_eq} K");
    assert!(r.spread < 1e-4, "the particles' charges differ by {}", r.spread);
    assert!(r.energy_change.abs() < 1e-12, "energy changed by {:e}", r.energy_change);
}

/// A Gaussian temperature pulse conducting through a gas at rest spreads as the heat
/// equation's exact solution, within 1 % (L1 of the pulse; measured 0.27 %) at 16
/// across its width in steps of `D Δt/h² ≈ 5`, and the energy is conserved to the
/// solver's tolerance.
#[test]
fn a_temperature_pulse_conducts_as_the_heat_equation_says() {
    let r = pinch::conduction(16, false).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.l1 < 0.01, "L1 {} of the pulse", r.l1);
    assert!(r.diffusion_number > 1.0, "D dt/h^2 only {}", r.diffusion_number);
    assert!(r.energy_change.abs() < 1e-9, "energy changed by {:e} of the pulse's heat", r.energy_change);
}

/// The same pulse in the ions' temperature alone, with two temperatures and the ions'
/// conduction: the heat equation's solution within 1 % (L1; measured 0.29 %).
#[test]
fn an_ion_temperature_pulse_conducts_as_the_heat_equation_says() {
    let r = pinch::conduction(16, true).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.l1 < 0.01, "L1 {} of the pulse", r.l1);
    assert!(r.energy_change.abs() < 1e-9, "energy changed by {:e} of the pulse's heat", r.energy_change);
}

/// A gas slab between walls held at 300 K (the electrodes at T0) cools as the heat
/// equation with its faces held says, within 1 % (L1; measured 0.42 %) at 16 across,
/// and the heat the walls take is what the gas loses (to the solver's tolerance).
#[test]
fn a_slab_cools_into_walls_at_a_temperature_as_the_heat_equation_says() {
    let r = pinch::wall_cooling(16).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.l1 < 0.01, "L1 {} of the excess temperature", r.l1);
    assert!(r.lost > 0.3, "the walls took only {} of the excess heat", r.lost);
    assert!(r.energy_change.abs() < 1e-9, "energy balance changed by {:e} of the walls' heat", r.energy_change);
}

/// Radiation and matter come to equilibrium as their ODE says: a uniform gas at 10⁶ K
/// with no radiation, l_P = 100 m, within 1 % in T and in U at every sample (measured
/// 0.040 % and 0.34 %, the first sample's, backward Euler's lag), the energy conserved
/// to the solver's tolerance.
#[test]
fn radiation_and_matter_exchange_energy_as_their_ode_says() {
    let r = pinch::radiation_exchange(1e-3).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.worst_temperature < 0.01, "T off by {}: {:?}", r.worst_temperature, r.samples);
    assert!(r.worst_radiation < 0.01, "U off by {}: {:?}", r.worst_radiation, r.samples);
    assert!(r.energy_change.abs() < 1e-9, "energy changed by {:e}", r.energy_change);
}

/// The seed's surface loss (88): a thick slab loses `c U/2 = 2 σ T⁴` through each free
/// face, its energy within 1 % of the ODE at every sample (measured 0.56 % at 10 across,
/// the same at 20 and 40: backward Euler over 100 steps), and what left is what the
/// slab lost (to the solver's tolerance; measured 5e-9).
#[test]
fn a_thick_slab_radiates_two_sigma_t_to_the_fourth_from_each_face() {
    let r = pinch::surface_loss(10).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.worst < 0.01, "energy off by {}: {:?}", r.worst, r.samples);
    assert!(r.lost > 0.3, "only {} of the energy left", r.lost);
    assert!(r.energy_change.abs() < 1e-6, "energy balance changed by {:e} of what left", r.energy_change);
    assert!(r.unaccounted.abs() < 1e-12, "radiated_J and driven_J differ by {:e}", r.unaccounted);
}

/// Radiation diffusion in a thick gas: Zel'dovich's heat wave (κ = 16 σ l_R T³/3) from
/// its front at 2 mm to 3 mm against Barenblatt's exact solution, L1 within 3 %
/// (measured 1.10 % at 30 across, 1.00 % at 60) and its front within 2 % (+0.42 %),
/// the energy conserved to the solver's tolerance.
#[test]
fn a_radiative_heat_wave_runs_as_zeldovich_s_exact_solution() {
    let r = pinch::heat_wave(30).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.l1 < 0.03, "L1 {}", r.l1);
    assert!((r.front_ratio - 1.0).abs() < 0.02, "front at {} of the exact", r.front_ratio);
    assert!(r.energy_change.abs() < 1e-9, "energy changed by {:e}", r.energy_change);
}

/// The Hall term carries an azimuthal field along the axis at `2B/(e n_e μ0 r)`: in a
/// uniform column, `∂B/∂t = (1/(e n_e μ0 r)) ∂(B²)/∂z` within 2 % (L1 over r < 0.7 R;
/// measured 1.02 % at 40 across R, 3.4 % at 20, 6.3 % at 10), the energy balance within
/// 1e-3 of the field's energy (measured 1.7e-4: the upwinding's diffusion, not returned).
#[test]
fn the_hall_term_drifts_the_field_along_the_axis_at_its_exact_rate() {
    let r = pinch::hall_drift(40).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.l1 < 0.02, "L1 {} of ∂B/∂t", r.l1);
    assert!(r.energy_change.abs() < 1e-3, "energy changed by {:e} of the field's", r.energy_change);
}

/// The Hall term across a density gradient: planar, n_e = n0 (1 + x/L) and
/// `B = B0 (1 + ½ sin ky)`, `∂B/∂t = [∇(1/(e n_e)) × ∇(B²/2μ0)]_z` within 2 % (L1 over
/// 0.2 L < x < 0.8 L; measured 0.84 % at 40 across, 3.2 % at 20, 12 % at 10: second
/// order), the energy balance within 1e-3 of the field's energy (measured 3.6e-5).
#[test]
fn the_hall_term_moves_the_field_across_a_density_gradient_at_its_exact_rate() {
    let r = pinch::hall_gradient(40).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.l1 < 0.02, "L1 {} of ∂B/∂t", r.l1);
    assert!(r.energy_change.abs() < 1e-3, "energy changed by {:e} of the field's", r.energy_change);
}

/// The Biermann battery: crossed density and temperature gradients make the field
/// `−(k/(e n_e)) ∇n_e × ∇T_e t` within 1 % (measured 0.35 % at 40 across; 0.87 % at
/// 20, 4 % at 10) away from the walls, and the electrons pay for its energy (the
/// total moves by 0.6 % of the field's energy, the magnetised steps' truncation).
#[test]
fn crossed_gradients_make_the_biermann_field() {
    let r = pinch::battery(40).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.steps >= 20, "only {} steps", r.steps);
    assert!(r.worst < 0.01, "the field off by {} at worst (mean {} T)", r.worst, r.field);
    assert!(r.energy_change.abs() < 0.02, "energy changed by {} of the field's", r.energy_change);
}

/// The Nernst effect carries a weak field down a temperature gradient: within 1 % (L1,
/// of the 10 % change) of its exact growth along the characteristics (measured
/// 0.076 % at 40 across; 1.0 % at 20, 0.009 % at 80), the total energy with the field
/// kept to 10⁻³ of the field's (measured 3 × 10⁻⁴, the two runs' hydrodynamics).
#[test]
fn the_nernst_effect_carries_the_field_down_the_temperature_gradient() {
    let r = pinch::nernst(40).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.growth > 0.09, "the exact field grew by only {}", r.growth);
    assert!(r.l1 < 0.01, "L1 {} of the field's growth", r.l1);
    assert!(r.energy_change.abs() < 1e-3, "energy changed by {} of the field's", r.energy_change);
}

/// The thermoelectric heat flux and the thermal force's work heat the electrons at
/// Braginskii's rate within 2 % (L1; measured 0.76 % at 40 across, 3.3 % at 20,
/// 0.20 % at 80), the field changes at the rate of the Nernst term and `E''` within 2 %
/// (measured 0.29 %), and the energy moved is conserved to 10⁻⁵ (measured 10⁻⁷).
#[test]
fn the_thermoelectric_terms_heat_the_electrons_at_braginskii_s_rate() {
    let r = pinch::thermoelectric_heat(40).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.l1 < 0.02, "L1 {} of the heating (peak {} W/m³)", r.l1, r.peak);
    assert!(r.field_l1 < 0.02, "L1 {} of the field's rate", r.field_l1);
    assert!(r.energy_change.abs() < 1e-5, "energy changed by {} of the heat", r.energy_change);
}

/// The thermoelectric terms' sub-steps and face sums are per particle, in its faces'
/// order: the same bits on one and two threads.
#[test]
fn the_thermoelectric_terms_give_the_same_bits_on_one_and_two_threads() {
    let go = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        pool.install(|| {
            let r = pinch::thermoelectric_heat(20).unwrap_or_else(|e| panic!("{e}"));
            let n = pinch::nernst(20).unwrap_or_else(|e| panic!("{e}"));
            (r.l1.to_bits(), r.field_l1.to_bits(), n.l1.to_bits(), n.energy_change.to_bits())
        })
    };
    assert_eq!(go(1), go(2));
}

/// The Hall term, the radiation and the ions' viscosity give the same bits on one
/// thread and on two.
#[test]
fn the_hall_term_radiation_and_viscosity_give_the_same_bits_on_one_and_two_threads() {
    let go = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
        pool.install(|| {
            let h = pinch::hall_drift(10).unwrap_or_else(|e| panic!("{e}"));
            let r = pinch::heat_wave(30).unwrap_or_else(|e| panic!("{e}"));
            let v = pinch::viscous_decay(10, true, pinch::ViscousMode::Shear, 100).unwrap_or_else(|e| panic!("{e}"));
            let c =
                pinch::viscous_decay(10, true, pinch::ViscousMode::Compression, 100).unwrap_or_else(|e| panic!("{e}"));
            let bits = [h.l1, r.l1, r.energy_change, v.ratio, v.energy_change, c.ratio, c.energy_change];
            bits.map(f64::to_bits)
        })
    };
    assert_eq!(go(1), go(2));
}

/// The ions' viscosity damps a shear as `exp(−ν k² t)`: planar `v_y = V sin(kx)` within
/// 1 % at 20 across (measured +0.53 %; +1.76 % at 10, +0.23 % at 40), and in RZ an
/// axial `v_z = V J0(kr)` within 1 % (measured +0.28 %; +0.73 % at 10, +0.16 % at 40);
/// the kinetic energy it takes is the heat it gives (to the solver's tolerance, 1e-6).
/// With its compressive part a velocity along the wave, planar `v_x = V sin(kx)` and in
/// RZ `v_z = V sin(kz)`, decays as `exp(−(4/3) ν k² t)` within 1 % at 20 across
/// (measured +0.78 % in both; +2.88 % at 10, +0.24 % at 40), its energy to round-off
/// (1e-10; measured 5e-14); and a radial `u = V J1(kr)` in RZ inside a wall at J1's
/// zero, through the hoop terms and the wall's normal stress, within 1 % too (measured
/// +0.21 %; +0.67 % at 10, +0.10 % at 40; +8.0 % at 20 when the wall passed no stress).
#[test]
fn the_ions_viscosity_damps_a_shear_and_a_compression_at_their_exact_rates() {
    use pinch::ViscousMode::{Compression, Radial, Shear};
    for (mode, energy) in [(Shear, 1e-6), (Compression, 1e-10), (Radial, 1e-10)] {
        for rz in [false, true].into_iter().filter(|&rz| rz || mode != Radial) {
            let r = pinch::viscous_decay(20, rz, mode, 100).unwrap_or_else(|e| panic!("{e}"));
            assert!((r.ratio / r.exact - 1.0).abs() < 0.01, "{mode:?}, rz {rz}: decay {} against {}", r.ratio, r.exact);
            assert!(r.energy_change.abs() < energy, "{mode:?}, rz {rz}: energy changed by {:e}", r.energy_change);
        }
    }
}

/// The viscosity's hoop terms: a radial flow `u = α r²` in RZ accelerates uniformly at
/// `4μα/ρ` (the Laplacian's `u'' + u'/r − u/r²` and the compressive part's
/// `(1/3) ∂(u' + u/r)/∂r`): L1 within 1 % at 20 across (measured 0.090 %; 0.37 % at 10,
/// 0.022 % at 40; without the ring term of the compressive part's divergence, 8.4 %),
/// and the energy to 1e-9 of the kinetic energy taken (measured 1e-11).
#[test]
fn the_ions_viscosity_accelerates_a_radial_flow_as_its_hoop_terms_say() {
    let r = pinch::radial_viscosity(20).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.l1 < 0.01, "acceleration off by {} (L1)", r.l1);
    assert!(r.energy_change.abs() < 1e-9, "energy changed by {:e} of the heat", r.energy_change);
}

/// The compressive part is explicit beside the implicit Laplacian, and the pair is
/// stable at any step: one step to e^(−½) at 40 across (ν Δt/h² = 15) damps the mode by
/// the scheme's own factor `(1 − c)/(1 + a)`, `a = (ν Δt/h²)(2 − 2 cos kh)` the implicit
/// Laplacian's and `c = (ν Δt/3h²) sin² kh` the explicit central gradient of the central
/// divergence (0.63747 against the exact 0.6065), within 10⁻⁶ (measured 8e-9, the
/// hydrodynamics' part at 1 Pa), and keeps the energy.
#[test]
fn the_compressive_viscosity_is_stable_at_a_step_fifteen_times_the_explicit_limit() {
    let r = pinch::viscous_decay(40, false, pinch::ViscousMode::Compression, 1).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.steps, 1);
    let kh = 2.0 * std::f64::consts::PI / 40.0;
    // ν Δt k² = ½ · ¾: the run ends at e^(−½) of the (4/3) ν k² decay.
    let number = 0.375 / (kh * kh);
    let (a, c) = (number * (2.0 - 2.0 * kh.cos()), number / 3.0 * kh.sin().powi(2));
    let scheme = (1.0 - c) / (1.0 + a);
    assert!((r.ratio / scheme - 1.0).abs() < 1e-6, "one step damped by {} against the scheme's {scheme}", r.ratio);
    assert!(r.energy_change.abs() < 1e-10, "energy changed by {:e} of the heat", r.energy_change);
}

/// Through a shock tube the electrons' share of compression is adiabatic, whatever
/// the shock does to the ions: with the exchange made negligible (Sod's tube in units
/// where the gas is hot, 2.5 × 10⁶ K, its ions heavy, 10⁻¹⁵ kg, and few), every particle
/// keeps its `e_e/ρ^{γ−1}` to round-off, also across the steps that put the particles in
/// a new order.
#[test]
fn the_electrons_are_compressed_adiabatically_through_a_shock() {
    let text = r#"[run]
name = "two_temperature_shock_tube"
geometry = "planar"
end_time = 1.0
[domain]
min = [0.0, 0.0]
max = [1.0, 0.04]
xmin = "wall"
xmax = "wall"
ymin = "periodic"
ymax = "periodic"
[mhd]
plasma = { ion_mass = 1.0e-15, charge = 1.0 }
two_temperature = true
[[material]]
name = "gas"
eos = { type = "ideal_gas", gamma = 1.4 }
specific_heat = 1.0e-6
[[body]]
material = "gas"
shape = { type = "rectangle", min = [0.0, 0.0], max = [0.5, 0.04] }
lattice = { type = "square", spacing = 0.01 }
state = { density = 1.0, pressure = 1.0 }
[[body]]
material = "gas"
shape = { type = "rectangle", min = [0.5, 0.0], max = [1.0, 0.04] }
lattice = { type = "square", spacing = 0.01 }
state = { density = 0.125, pressure = 0.1 }
"#;
    let scenario = hefp_scenario::Scenario::parse(text, "tube.toml").unwrap_or_else(|e| panic!("{e}"));
    let mut sim = scenario.build().unwrap_or_else(|e| panic!("{e}"));
    let entropy = |sim: &hefp_core::Simulation| -> Vec<(u64, f64)> {
        let p = &sim.particles;
        let mut v: Vec<(u64, f64)> = (0..p.len()).map(|i| (p.id[i], p.e_electron[i] / p.rho[i].powf(0.4))).collect();
        v.sort_by_key(|a| a.0);
        v
    };
    // The state's densities are set with the first cells: take the start after a step.
    sim.step(1.0).unwrap_or_else(|e| panic!("{e}"));
    let start = entropy(&sim);
    for _ in 0..60 {
        sim.step(1.0).unwrap_or_else(|e| panic!("{e}"));
    }
    let end = entropy(&sim);
    assert_eq!(start.len(), end.len());
    let worst = start.iter().zip(&end).map(|(a, b)| (b.1 / a.1 - 1.0).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-9, "e_e/rho^0.4 changed by {worst} at worst");
    let p = &sim.particles;
    let (te, ti) = (0..p.len())
        .map(|i| sim.electron_and_ion_temperatures(i))
        .fold((0.0f64, 0.0f64), |a, t| (a.0.max(t.0), a.1.max(t.1)));
    assert!(ti > 1.05 * te, "the shock heated the ions (T_i {ti} K, T_e {te} K)");
}
