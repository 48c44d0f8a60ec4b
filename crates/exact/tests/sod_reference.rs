//! The sampled Sod profile against an independent reference (`tests/data/sod_g1.4_t0.2.csv`,
//! LANL ExactPack 1.7.11): γ = 1.4, left (ρ, u, p) = (1, 0, 1), right (0.125, 0, 0.1),
//! diaphragm at x0 = 0.5, t = 0.2, 1001 rows on [0, 1].
//!
//! Away from the waves (rows more than 2e-3 from the rarefaction head and tail, the contact
//! and the shock, where the sampling position decides which side a row falls on) density,
//! pressure, velocity and specific internal energy must agree to 1e-8 absolute (the values
//! are O(1) and printed to 10 digits; the verification suite needs 1e-4).

mod common;

use hefp_exact::riemann::{Primitive, RiemannSolution, Wave};

#[test]
fn sod_profile_matches_reference() {
    let left = Primitive { rho: 1.0, u: 0.0, p: 1.0 };
    let right = Primitive { rho: 0.125, u: 0.0, p: 0.1 };
    let solution = RiemannSolution::solve(left, right, 1.4).unwrap();
    let (x0, t) = (0.5, 0.2);

    let mut edges = vec![solution.u_star()];
    for wave in [solution.left_wave(), solution.right_wave()] {
        match wave {
            Wave::Shock { speed } => edges.push(speed),
            Wave::Rarefaction { head, tail } => edges.extend([head, tail]),
        }
    }
    let edges: Vec<f64> = edges.into_iter().map(|xi| x0 + xi * t).collect();
    assert_eq!(edges.len(), 4, "Sod: rarefaction, contact and shock");

    let rows = common::read_reference("sod_g1.4_t0.2.csv");
    let mut worst = [0.0_f64; 4];
    let mut compared = 0;
    for row in rows.iter().filter(|r| edges.iter().all(|e| (r.x - e).abs() > 2e-3)) {
        let s = solution.sample((row.x - x0) / t);
        let e = s.p / (0.4 * s.rho);
        for (k, d) in [s.rho - row.rho, s.p - row.p, s.u - row.u, e - row.e].into_iter().enumerate() {
            worst[k] = worst[k].max(d.abs());
        }
        compared += 1;
    }
    println!(
        "Sod vs ExactPack, {compared} of {} rows: max |d rho| = {:.2e}, |d p| = {:.2e}, \
         |d u| = {:.2e}, |d e| = {:.2e}",
        rows.len(),
        worst[0],
        worst[1],
        worst[2],
        worst[3]
    );
    assert!(compared > 950, "only {compared} rows compared");
    for (k, name) in ["density", "pressure", "velocity", "energy"].iter().enumerate() {
        assert!(worst[k] < 1e-8, "{name}: max deviation {:e}", worst[k]);
    }
}
