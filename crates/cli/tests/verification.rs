//! Verification problems at test-suite resolution, each against an exact solution with
//! the tolerance of the core-engine issue (PHYSICS.md §7). `hefp verify` runs the same
//! problems finer and writes the report.

use hefp::verification;
use hefp_core::diagnostics::Totals;
use hefp_scenario::Scenario;

/// Sod at 100, 200 and 400 particles per unit length: L1(ρ) ≤ 0.012 on [0, 1] at
/// t = 0.2 with 400, and at least a factor 1.6 per doubling (1.92 and 1.97 measured;
/// `hefp verify` doubles once more, to 800); the slab stays one-dimensional and
/// conserves energy (walls, no inflow).
#[test]
fn sod_density_l1_at_400_per_unit_length_converging_by_1_6_per_doubling() {
    let runs: Vec<_> = [100, 200, 400].iter().map(|&n| verification::sod(n).expect("Sod runs")).collect();
    let l1: Vec<f64> = runs.iter().map(|r| r.l1_rho).collect();
    assert!(l1[2] <= 0.012, "L1(rho) = {} at 400", l1[2]);
    assert!(l1[0] / l1[1] >= 1.6 && l1[1] / l1[2] >= 1.6, "L1 {l1:?}");
    for r in &runs {
        assert!(r.max_transverse_velocity < 1e-10, "transverse velocity {}", r.max_transverse_velocity);
        assert!(r.energy_drift.abs() < 5e-3, "energy drift {}", r.energy_drift);
    }
}

#[test]
fn sedov_cylindrical_shock_radius_and_energy() {
    // Coarse (25 particles across the final radius): shock radius within 1.5 % of the
    // exact 1.0 m, total energy within 0.5 %. (The peak-density target, ≥ 4.2 at 100
    // across, is checked by `hefp verify`.)
    let r = verification::sedov(false, 25, false).expect("Sedov runs");
    assert!((r.shock_radius / r.exact_radius - 1.0).abs() < 0.015, "shock radius {}", r.shock_radius);
    assert!(r.energy_drift.abs() < 0.005, "energy drift {}", r.energy_drift);
}

#[test]
fn sedov_spherical_in_rz_shock_radius_energy_and_axial_momentum() {
    // The whole sphere (z from −1.2 to 1.2 m) so that axial momentum must cancel.
    let r = verification::sedov(true, 20, true).expect("Sedov runs");
    assert!((r.shock_radius / r.exact_radius - 1.0).abs() < 0.015, "shock radius {}", r.shock_radius);
    assert!(r.energy_drift.abs() < 0.005, "energy drift {}", r.energy_drift);
    assert!(
        r.axial_momentum.abs() < 1e-10 * r.momentum_scale,
        "axial momentum {} of {}",
        r.axial_momentum,
        r.momentum_scale
    );
}

/// Cylindrical Noh at 40 per unit length: plateau within 5 % of 16 (15.82 measured),
/// shock radius within 2 % (+0.08 %).
#[test]
fn noh_cylindrical_plateau_and_shock_radius() {
    let r = verification::noh_problem(false, 40).expect("Noh runs");
    assert!((r.plateau_density / r.exact_plateau - 1.0).abs() < 0.05, "plateau {}", r.plateau_density);
    assert!((r.blast.shock_radius / r.blast.exact_radius - 1.0).abs() < 0.02, "shock radius {}", r.blast.shock_radius);
}

#[test]
fn noh_spherical_in_rz_plateau_and_shock_radius() {
    let r = verification::noh_problem(true, 40).expect("Noh runs");
    assert!((r.plateau_density / r.exact_plateau - 1.0).abs() < 0.05, "plateau {}", r.plateau_density);
    assert!((r.blast.shock_radius / r.blast.exact_radius - 1.0).abs() < 0.02, "shock radius {}", r.blast.shock_radius);
}

#[test]
fn vacuum_expansion_converges_and_conserves_energy() {
    // Gas expanding into vacuum through a free surface, against the centred rarefaction:
    // L1(ρ) over the wall-to-fan window falls by ≥ 1.6 per doubling (measured 1.77, 1.82),
    // and the only energy not conserved to round-off is the dual-energy switch in the
    // cold, fast front (|drift| < 1e-4).
    let runs: Vec<_> = [25, 50, 100].iter().map(|&n| verification::vacuum(n, 0.0).expect("vacuum runs")).collect();
    for w in runs.windows(2) {
        assert!(w[0].l1_rho / w[1].l1_rho >= 1.6, "L1 {} -> {}", w[0].l1_rho, w[1].l1_rho);
    }
    for r in &runs {
        assert!(r.energy_drift.abs() < 1e-4, "energy drift {} at {}", r.energy_drift, r.per_length);
    }
}

#[test]
fn vacuum_expansion_with_insertion_keeps_its_accuracy() {
    // Particles split where the gas thins out; the split must conserve energy and may
    // not make the profile worse by more than half (measured: 1.41 times the error
    // without insertion at 100 per unit length).
    let plain = verification::vacuum(100, 0.0).expect("vacuum runs");
    let split = verification::vacuum(100, 2.0).expect("vacuum with insertion runs");
    assert!(split.inserted > 0, "nothing was inserted");
    assert!(split.energy_drift.abs() < 1e-4, "energy drift {}", split.energy_drift);
    assert!(split.l1_rho <= 1.5 * plain.l1_rho, "L1 {} with insertion, {} without", split.l1_rho, plain.l1_rho);
}

#[test]
fn elastic_longitudinal_wave_speed_within_one_percent() {
    // Copper, uniaxial strain, 100 particles over 50 mm: c_L = √(c0² + 4G/(3ρ0)) = 4758.7 m/s
    // (measured −0.41 %).
    let r = verification::elastic_wave(100, false).expect("runs");
    assert!((r.speed / r.exact - 1.0).abs() < 0.01, "c_L {} vs {}", r.speed, r.exact);
}

#[test]
fn elastic_shear_wave_speed_within_one_percent() {
    // Copper, 100 particles over 50 mm: c_s = √(G/ρ0) = 2311.2 m/s (measured −0.14 %).
    let r = verification::elastic_wave(100, true).expect("runs");
    assert!((r.speed / r.exact - 1.0).abs() < 0.01, "c_s {} vs {}", r.speed, r.exact);
}

#[test]
fn symmetric_copper_plate_impact_matches_the_hugoniot() {
    // Cu on Cu at 500 m/s: u_p = 250 m/s within 1 % (measured 250.1), pressure within 3 %
    // of ρ0 (c0 + s u_p) u_p = 9.627 GPa (measured +0.31 %, the strength's share).
    let r = verification::plate_impact(10, false).expect("runs");
    assert!((r.particle_velocity / r.exact_velocity - 1.0).abs() < 0.01, "u_p {}", r.particle_velocity);
    assert!((r.pressure / r.exact_pressure - 1.0).abs() < 0.03, "p {} vs {}", r.pressure, r.exact_pressure);
}

#[test]
fn a_stiff_steel_struck_at_the_default_courant_number_matches_its_hugoniot() {
    // PySPH's Taylor-bar steel (S = 1800): struck to u_p = 200 m/s its sound speed rises
    // 23-fold within a step (3.6 to 82 km/s). At the default Courant number the step
    // read at the start overshot and collapsed (10⁻¹⁸ s by step 36 of the bar); a step
    // whose Courant number at its predicted end is too large is taken again. u_p within
    // 1 % and the pressure within 3 % of the EOS's own Hugoniot (76.50 GPa), in at most
    // twice the steps the shocked state's Courant limit needs (measured: 199.93 m/s,
    // 76.43 GPa, 170 steps against 165; without the retry the step collapses at step 2).
    let run = verification::stiff_impact(10).expect("runs");
    let r = &run.impact;
    assert!((r.particle_velocity / r.exact_velocity - 1.0).abs() < 0.01, "u_p {}", r.particle_velocity);
    assert!((r.pressure / r.exact_pressure - 1.0).abs() < 0.03, "p {} vs {}", r.pressure, r.exact_pressure);
    let (steps, needed) = (run.steps, run.courant_steps);
    assert!((steps as f64) < 2.0 * needed, "{steps} steps, where the shocked state's limit needs {needed:.0}");
}

#[test]
fn copper_onto_aluminium_matches_impedance_matching() {
    // Cu at 500 m/s onto Al 6061: impedance matching gives u_p = 352.8 m/s and
    // 5.468 GPa; both within 3 % (measured −0.08 % and +0.33 %).
    let r = verification::plate_impact(10, true).expect("runs");
    assert!(
        (r.particle_velocity / r.exact_velocity - 1.0).abs() < 0.03,
        "u_p {} vs {}",
        r.particle_velocity,
        r.exact_velocity
    );
    assert!((r.pressure / r.exact_pressure - 1.0).abs() < 0.03, "p {} vs {}", r.pressure, r.exact_pressure);
}

/// Spall (solids issue §8): for each calibrated material, the pull-back spall strength
/// ½ ρ0 c_b Δu_fs within the experimental range, the spall plane within one spacing
/// of where the release waves meet, and the rear surface first reaching the flyer's
/// speed (within 3 %). At 10 particles per mm; `hefp verify` also runs 20.
#[test]
fn spall_strength_and_plane_of_the_calibrated_materials() {
    for (m, [lo, hi]) in verification::SPALL {
        let r = verification::spall(10, m).expect("runs");
        let name = m.name;
        assert!((lo..=hi).contains(&r.spall_strength), "{name}: spall strength {} GPa", r.spall_strength / 1e9);
        assert!((r.spall_depth - r.theory_depth).abs() <= 1e-4, "{name}: spall plane {} m deep", r.spall_depth);
        assert!((r.peak / m.flyer_speed - 1.0).abs() < 0.03, "{name}: free surface peak {} m/s", r.peak);
        assert!(r.max_porosity > 0.1, "{name}: largest porosity {}", r.max_porosity);
        // Cracked through: the flyer, the target's front and the spalled scab are three
        // fragments of about a third of the mass each (2 mm of 6 mm), and the scab — the
        // fragment farthest along x — flies off with most of the rear surface's speed.
        let total: f64 = r.fragments.iter().map(|f| f.mass).sum();
        let big: Vec<_> = r.fragments.iter().filter(|f| f.mass > 0.2 * total).collect();
        assert_eq!(big.len(), 3, "{name}: fragments {:?}", r.fragments);
        let scab = big.iter().max_by(|a, b| a.x.total_cmp(&b.x)).unwrap();
        assert!(scab.vx > 0.5 * m.flyer_speed, "{name}: scab at {} m/s", scab.vx);
    }
}

/// Elastic–plastic wave splitting in uniaxial strain (solids issue §8): the precursor's
/// plateau at the Hugoniot elastic limit within 5 %, the plastic wave at the
/// Rankine–Hugoniot speed within 3 % (measured +0.11 % and −0.30 % at 200).
#[test]
fn elastic_plastic_wave_splitting_at_the_hel_and_hugoniot_speed() {
    let r = verification::split_wave(200).expect("runs");
    assert!((r.hel / r.hel_exact - 1.0).abs() < 0.05, "HEL {} vs {}", r.hel, r.hel_exact);
    assert!(
        (r.plastic_speed / r.plastic_speed_exact - 1.0).abs() < 0.03,
        "plastic wave {} vs {} m/s",
        r.plastic_speed,
        r.plastic_speed_exact
    );
    assert!(
        (r.elastic_speed / r.elastic_speed_exact - 1.0).abs() < 0.01,
        "precursor {} vs {} m/s",
        r.elastic_speed,
        r.elastic_speed_exact
    );
}

/// Objectivity (solids issue §8): a disk carrying a self-equilibrated deviator, spun
/// through 45° at 10 particles across its radius, keeps Σ m S:S within 1 % of its
/// resting twin's (−0.36 % measured) while its deviators turn with it: they differ from
/// the twin's turned ones by 2.0 % RMS, from the unturned ones by 10 %.
#[test]
fn a_spinning_disk_keeps_its_stress_invariant_and_turns_its_components() {
    let r = verification::objectivity(10, 0.25 * std::f64::consts::PI).expect("runs");
    assert!(
        r.invariant_change.abs() < 0.01,
        "S:S changed by {:+.2} % against the resting disk",
        100.0 * r.invariant_change
    );
    assert!(r.component_error < 0.1, "components {:.1} % RMS off the turned ones", 100.0 * r.component_error);
    assert!(
        r.unrotated_error > 3.0 * r.component_error,
        "components {:.1} % off the unturned ones",
        100.0 * r.unrotated_error
    );
}

/// Taylor anvil (solids issue §8): the gallery's copper rod at 190 m/s, at the coarse
/// resolution of 6 particles across the radius, stops within 3 % of the 16.2 mm that
/// Johnson & Cook measured (16.61 mm measured here; 16.57 at the gallery's 12).
#[test]
fn taylor_anvil_final_length_within_three_percent() {
    let r = verification::taylor(verification::TAYLOR_ANVIL, "0.0003175", 0.00381, 6).expect("runs");
    assert!((r.final_length / 0.0162 - 1.0).abs() < 0.03, "final length {} mm", 1e3 * r.final_length);
    assert!(r.residual_speed < 5.0, "still moving at {} m/s", r.residual_speed);
}

/// Planar detonation (detonation issue §4): TNT's JWL products from a plane detonator
/// on a wall, 200 particles per 50 mm: the front runs at D_CJ within 1 % (−0.16 %
/// measured); the peak pressure converges towards P_CJ (−8.2 % here, −5.4 % at 400,
/// −3.5 % at 800, the verify run's finest, whose target is 5 %).
#[test]
fn a_planar_detonation_runs_at_the_cj_speed() {
    let r = verification::detonation(200, false).expect("runs");
    assert!((r.speed / r.speed_exact - 1.0).abs() < 0.01, "front at {} m/s", r.speed);
    assert!(r.peak < 1.02 * r.peak_exact && r.peak > 0.85 * r.peak_exact, "peak {} GPa", 1e-9 * r.peak);
}

/// γ-law products (γ = 3) behind a planar detonation: the Taylor wave within 3 % (L1)
/// of the exact profile at 400 per 50 mm (2.8 % measured), and the front at D.
#[test]
fn the_taylor_wave_behind_a_gamma_law_detonation_is_exact_within_three_percent() {
    let r = verification::detonation(400, true).expect("runs");
    assert!(r.taylor_wave_l1 < 0.03, "L1 {:.4}", r.taylor_wave_l1);
    assert!((r.speed / r.speed_exact - 1.0).abs() < 0.01, "front at {} m/s", r.speed);
}

/// Lighting times around an inert cylinder (planar) and sphere (RZ) at 60 particles
/// across the obstacle's radius: within 1 % of the exact shortest-path times at every
/// particle (0.72 % and 0.70 % measured; the error is first order, 1.9 % at 20 across
/// and 0.57 % at 80, at the particles hugging the obstacle's shadow side).
#[test]
fn lighting_times_wrap_around_an_inert_cylinder_and_sphere() {
    for sphere in [false, true] {
        let r = verification::lighting(sphere, 60).expect("builds");
        assert!(r.shadowed > r.particles / 5, "only {} of {} particles in the shadow", r.shadowed, r.particles);
        assert!(r.max_error < 0.01, "sphere {sphere}: worst {:.4}, rms {:.4}", r.max_error, r.rms_error);
    }
}

#[test]
fn an_isothermal_column_stays_at_rest_under_gravity() {
    // Ideal gas laid by `hydrostatic = true`, ρ = e^(−y/H) between walls, 20 particles
    // per scale height, for 10 sound-crossing times, planar and RZ. The issue's bound:
    // every speed below 1 % of the sound speed (measured 6.5e-5 in both). The energy,
    // gravitational part included, is conserved to round-off (measured < 2e-16).
    for rz in [false, true] {
        let r = verification::hydrostatic_column(20, rz, 10.0).expect("the column runs");
        assert!(r.initial_density_error < 1e-8, "laid density off by {:e}", r.initial_density_error);
        assert!(r.max_speed < 0.01, "speed {:e} of c (rz {rz})", r.max_speed);
        assert!(r.energy_drift.abs() < 1e-12, "energy drift {:e} (rz {rz})", r.energy_drift);
    }
}

#[test]
fn a_free_block_falls_with_g_and_keeps_its_energy() {
    // A copper block in vacuum under g = 10⁶ m/s² for 20 µs: every particle falls
    // together, so its velocity is −g t and its position y0 − g t²/2 (Heun's step is
    // exact for a constant acceleration), it stays unstressed, and kinetic plus
    // gravitational energy is conserved to round-off.
    let text = format!(
        r#"[run]
geometry = "planar"
end_time = 2e-5
[gravity]
type = "uniform"
g = 1e6
{}[[body]]
material = "copper"
shape = {{ type = "rectangle", min = [0.0, 0.0], max = [0.01, 0.01] }}
lattice = {{ type = "square", spacing = 0.001 }}
state = {{ density = 8930.0, energy = 0.0 }}
"#,
        verification::COPPER
    );
    let scenario = Scenario::parse(&text, "fall.toml").expect("parses");
    let mut sim = scenario.build().expect("builds");
    // By id: the particles are put in Morton order as they go.
    let y0: std::collections::HashMap<u64, f64> =
        sim.particles.id.iter().copied().zip(sim.particles.y.clone()).collect();
    let e0 = sim.totals().energy();
    verification::run_steps(&mut sim, 2e-5).expect("runs");
    let (t, g) = (2e-5, 1e6);
    let p = &sim.particles;
    for i in 0..p.len() {
        assert!((p.vy[i] + g * t).abs() < 1e-9 * g * t, "particle {i}: vy {}", p.vy[i]);
        assert!((p.y[i] - (y0[&p.id[i]] - 0.5 * g * t * t)).abs() < 1e-12, "particle {i}: y {}", p.y[i]);
    }
    let k = Totals::of(p).kinetic;
    let drift = (sim.totals().energy() - e0) / k;
    assert!(drift.abs() < 1e-9, "energy drift {drift:e} of the kinetic energy");
}

#[test]
fn a_lithostatic_rock_column_with_a_free_surface_stays_at_rest() {
    // The granite preset (Isenberg–Schuster, Mohr–Coulomb; bulk sound speed 3.68 km/s),
    // 10 km deep on a wall, free on top, laid by
    // `hydrostatic = true` under g = 9.81 m/s², 40 particles deep, 10 crossings of its
    // depth at the bulk sound speed. The issue's bound: every speed below 1 % of the
    // sound speed (measured 0.13 m/s, 3.4e-5 of c0: the top row settles); the bottom carries
    // the column's weight ρ0 g d within 0.5 % (measured +0.3 %, the compression's).
    let text = r#"[run]
geometry = "planar"
end_time = 27.0
[domain]
min = [0.0, -10000.0]
max = [2000.0, 1000.0]
xmin = "periodic"
xmax = "periodic"
ymin = "wall"
[gravity]
type = "uniform"
g = 9.81
[[material]]
preset = "granite"
[[body]]
material = "granite"
shape = { type = "rectangle", min = [0.0, -10000.0], max = [2000.0, 0.0] }
lattice = { type = "square", spacing = 250.0 }
state = { density = 2630.0, pressure = 0.0, hydrostatic = true }
"#;
    let scenario = Scenario::parse(text, "rock_column.toml").expect("parses");
    let mut sim = scenario.build().expect("builds");
    let mut fastest: f64 = 0.0;
    while sim.time < 27.0 {
        sim.step(27.0).expect("steps");
        let p = &sim.particles;
        fastest = (0..p.len()).map(|i| p.vx[i].hypot(p.vy[i])).fold(fastest, f64::max);
    }
    assert!(fastest < 0.01 * 3680.0, "fastest {fastest} m/s");
    let p = &sim.particles;
    let bottom = (0..p.len()).min_by(|&a, &b| p.y[a].total_cmp(&p.y[b])).expect("particles");
    let weight = 2630.0 * 9.81 * -p.y[bottom];
    assert!((p.p[bottom] / weight - 1.0).abs() < 0.005, "bottom pressure {} against {weight}", p.p[bottom]);
}

#[test]
fn a_self_gravitating_polytrope_stays_at_rest_for_ten_crossings() {
    // The planetary issue's polytrope (index 1, γ = 2 gas, laid with the exact profile
    // on 40 rings, monopole self-gravity, `viscosity_linear = 5`): speeds below 1 % of
    // the central sound speed at every crossing time over 10 (measured at most 0.48 %;
    // 0.90 % at 20 across, and 26 % at the default c_L = 1). The energy, with the
    // gravitational, to 10⁻⁵ of |W₀| (measured 1.7 × 10⁻⁷).
    let r = verification::polytrope(40, 0, 10.0).expect("runs");
    assert!(r.max_speed < 0.01, "largest speed {} of the central sound speed", r.max_speed);
    assert!(r.energy_drift.abs() < 1e-5, "energy drift {} of |W0|", r.energy_drift);
}

#[test]
fn an_ocean_over_a_granite_crust_stays_at_rest() {
    // `scenarios/examples/ocean_over_crust.toml` as shipped (RZ, 4 km of sea water over
    // 16 km of granite at a 500 m spacing, each laid hydrostatically, the crust's top
    // given the ocean's weight), for its 10 s. The issue's bound: every speed below 1 %
    // of the sound speed, here the water's 1458 m/s (measured 0.92 m/s). The crust's
    // bottom keeps the pressure it was laid with within 0.5 % (measured 0.17 %; 0.54 %
    // at a 1 km spacing). That pressure is the weight of both layers at their reference
    // densities, ρ_w g 4 km + ρ_r g (d − 4 km), raised by their compression: within 2 %
    // (measured +0.6 %).
    let text = include_str!("../../../scenarios/examples/ocean_over_crust.toml");
    let scenario = Scenario::parse(text, "ocean_over_crust.toml").expect("parses");
    let mut sim = scenario.build().expect("builds");
    let lowest = |sim: &hefp_core::Simulation| {
        let p = &sim.particles;
        let i =
            (0..p.len()).min_by(|&a, &b| p.y[a].total_cmp(&p.y[b]).then(p.x[a].total_cmp(&p.x[b]))).expect("particles");
        (p.id[i], p.y[i], p.p[i])
    };
    let (id, depth, laid) = lowest(&sim);
    let end = scenario.run.end_time;
    let mut fastest: f64 = 0.0;
    while sim.time < end {
        sim.step(end).expect("steps");
        let p = &sim.particles;
        fastest = (0..p.len()).map(|i| p.vx[i].hypot(p.vy[i])).fold(fastest, f64::max);
    }
    assert!(fastest < 0.01 * 1458.0, "fastest {fastest} m/s");
    let p = &sim.particles;
    let now = p.p[p.id.iter().position(|&k| k == id).expect("the lowest particle is still there")];
    assert!((now / laid - 1.0).abs() < 0.005, "bottom pressure {now} against {laid} as laid");
    let weight = 9.81 * (1025.0 * 4000.0 + 2630.0 * (-depth - 4000.0));
    assert!(laid >= weight && laid < 1.02 * weight, "laid {laid} against the incompressible weight {weight}");
}

/// Named to sort early: the suite starts its tests in name order, and this one, among
/// the longest, started last and ran alone.
#[test]
fn an_undisturbed_earth_stays_at_rest_for_an_hour_and_a_half() {
    // `scenarios/examples/earth_at_rest.toml` (PREM on the Murnaghan EOS, 64 rings of
    // 100 km, monopole self-gravity, surface cells matched to their particles' own
    // volumes) for 5 400 s, about 5 crossings of the radius at the sound speed and past
    // the 75 minutes after which, with the mirror rule's cells alone, the surface sinks
    // (2.8 % of the sound speed at 5 400 s, 0.7 of it by 3 hours). The issue's bounds:
    // speeds below 1 % of the local sound speed and the central density within 0.5 %.
    // (Measured at most 0.56 % and 0.022 % over the issue's 3 hours, which are
    // `hefp verify`'s; docs/verification.md.) The energy, with the gravitational, is
    // conserved to 1e-7 of its magnitude.
    let text = include_str!("../../../scenarios/examples/earth_at_rest.toml");
    let r = verification::earth_at_rest(text, "earth_at_rest.toml", 5400.0, 1800.0).expect("runs");
    for &(t, all, _, central) in &r.samples {
        assert!(all < 0.01, "t = {t} s: speed {all} of the sound speed");
        assert!(central.abs() < 0.005, "t = {t} s: central density changed by {central}");
    }
    assert!(r.energy_drift.abs() < 1e-7, "energy drift {}", r.energy_drift);
}
