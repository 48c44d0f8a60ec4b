//! Sedov profiles against independent references (LANL ExactPack 1.7.11, Kamm–Timmes
//! algorithm): γ = 1.4, ρ0 = 1, t = 1; cylindrical with E = 0.311357 J/m
//! (`tests/data/sedov_cylindrical_g1.4.csv`) and spherical with E = 0.851072 J
//! (`tests/data/sedov_spherical_g1.4.csv`), 1200 rows on [1e-4, 1.2] each.
//!
//! Rows within 1e-3 of the shock are skipped: ExactPack interpolates linearly across it.
//! Every other row must satisfy, for density, pressure and velocity with post-shock value
//! `X2` as the scale of the field:
//!
//! * relative deviation ≤ 1e-3 where `|X_ref| ≥ 1e-3 X2`;
//! * absolute deviation ≤ 1e-4 X2 where `|X_ref| < 1e-3 X2` (the near-vacuum core, and the
//!   ambient zeros). ExactPack interpolates linearly from a table that does not resolve
//!   the core: at r = 1e-4 it gives ρ = 2.1e-5 where the exact ρ ∝ r^(j/(γ−1)) is ~1e-19.
//!
//! In the outer half (r_s/2 < r < r_s − 1e-3), where the reference is accurate, all four
//! fields (with the specific internal energy) must agree to 1e-4 relative.

mod common;

use hefp_exact::sedov::Sedov;

fn compare(file: &str, j: u32, energy: f64) {
    let sedov = Sedov::new(j, 1.4, 1.0, energy).unwrap();
    let t = 1.0;
    let r_shock = sedov.shock_radius(t);
    let post = sedov.state(r_shock, t);
    let scale = [post.rho, post.p, post.u];
    let rows = common::read_reference(file);

    let mut worst_rel = [0.0_f64; 3];
    let mut worst_abs = [0.0_f64; 3];
    let mut worst_outer = [0.0_f64; 4];
    let mut compared = 0;
    for row in rows.iter().filter(|r| (r.x - r_shock).abs() > 1e-3) {
        let s = sedov.state(row.x, t);
        let pairs = [(s.rho, row.rho), (s.p, row.p), (s.u, row.u)];
        for (k, (exact, reference)) in pairs.into_iter().enumerate() {
            if reference.abs() >= 1e-3 * scale[k] {
                let rel = (exact - reference).abs() / reference.abs();
                worst_rel[k] = worst_rel[k].max(rel);
                assert!(rel <= 1e-3, "{file}, r = {}: field {k}: {exact} vs {reference}", row.x);
            } else {
                let abs = (exact - reference).abs() / scale[k];
                worst_abs[k] = worst_abs[k].max(abs);
                assert!(abs <= 1e-4, "{file}, r = {}: field {k}: {exact} vs {reference}", row.x);
            }
        }
        if row.x > 0.5 * r_shock && row.x < r_shock {
            let outer = [(s.rho, row.rho), (s.p, row.p), (s.u, row.u), (s.e, row.e)];
            for (k, (exact, reference)) in outer.into_iter().enumerate() {
                let rel = (exact - reference).abs() / reference.abs();
                worst_outer[k] = worst_outer[k].max(rel);
                assert!(rel <= 1e-4, "{file}, r = {}: field {k}: {exact} vs {reference}", row.x);
            }
        }
        compared += 1;
    }
    println!(
        "{file}: r_s = {r_shock:.7}, {compared} of {} rows; max rel dev (rho, p, u) = \
         {:.2e}, {:.2e}, {:.2e}; max abs dev / post-shock value where tiny = {:.2e}, {:.2e}, \
         {:.2e}; outer half max rel dev (rho, p, u, e) = {:.2e}, {:.2e}, {:.2e}, {:.2e}",
        rows.len(),
        worst_rel[0],
        worst_rel[1],
        worst_rel[2],
        worst_abs[0],
        worst_abs[1],
        worst_abs[2],
        worst_outer[0],
        worst_outer[1],
        worst_outer[2],
        worst_outer[3]
    );
    assert!(compared > 1190, "{file}: only {compared} rows compared");
}

#[test]
fn cylindrical_profile_matches_reference() {
    compare("sedov_cylindrical_g1.4.csv", 2, 0.311357);
}

#[test]
fn spherical_profile_matches_reference() {
    compare("sedov_spherical_g1.4.csv", 3, 0.851072);
}
