//! Noh profiles against independent references (LANL ExactPack 1.7.11): γ = 5/3, ρ0 = 1,
//! inflow velocity −1 (speed u0 = 1), t = 0.6, so the shock is at r = 0.2; cylindrical
//! (`tests/data/noh_cylindrical_g5_3_t0.6.csv`) and spherical
//! (`tests/data/noh_spherical_g5_3_t0.6.csv`), 1200 rows on [1e-4, 1.2] each.
//!
//! The solution is piecewise elementary and the files print 10 significant digits, so every
//! row (none lies within 2.5e-4 of the shock) must agree to 1e-9 relative in density,
//! pressure, velocity and specific internal energy (1e-12 absolute for the zeros).

mod common;

use hefp_exact::noh::{noh, noh_shock_radius};

fn compare(file: &str, j: u32) {
    let (gamma, rho0, u0, t) = (5.0 / 3.0, 1.0, 1.0, 0.6);
    assert!((noh_shock_radius(gamma, u0, t) - 0.2).abs() < 1e-15);
    let rows = common::read_reference(file);
    let mut worst = [0.0_f64; 4];
    for row in &rows {
        let s = noh(j, gamma, rho0, u0, row.x, t).unwrap();
        let pairs = [(s.rho, row.rho), (s.p, row.p), (s.u, row.u), (s.e, row.e)];
        for (k, (exact, reference)) in pairs.into_iter().enumerate() {
            let dev = (exact - reference).abs();
            worst[k] = worst[k].max(dev / reference.abs().max(1e-300));
            assert!(dev <= 1e-9 * reference.abs() + 1e-12, "{file}, r = {}: field {k}: {exact} vs {reference}", row.x);
        }
    }
    println!(
        "{file}: {} rows; max rel dev (rho, p, u, e) = {:.2e}, {:.2e}, {:.2e}, {:.2e}",
        rows.len(),
        worst[0],
        worst[1],
        worst[2],
        worst[3]
    );
}

#[test]
fn cylindrical_profile_matches_reference() {
    compare("noh_cylindrical_g5_3_t0.6.csv", 2);
}

#[test]
fn spherical_profile_matches_reference() {
    compare("noh_spherical_g5_3_t0.6.csv", 3);
}
