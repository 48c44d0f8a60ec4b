//! Ordnance validation at test-suite resolution (detonation and ordnance issue §5–7):
//! the gallery's penetrators against the engineering models they are judged by.

use hefp::ordnance;
use hefp::verification::run_steps;
use hefp_scenario::Scenario;

/// The long rod (tungsten, L/D 10, 1.5 km/s into 4340 steel) at 1 mm spacing, 3
/// particles across the rod's radius, over its first 40 µs: once past the initial shock
/// transient (the first 20 µs, about 2.5 rod diameters of penetration, driven by the
/// shock pressure rather than the quasi-steady Bernoulli balance of the model: +10 %
/// at 10 µs) the crater deepens as Tate–Alekseevskii says within 10 % — the model's own
/// scatter against tungsten-into-steel experiments with a fitted R_t (Anderson & Walker,
/// Int. J. Impact Eng. 11, 481, 1991); measured −1.3 % at 20 µs, −7.6 % at 30 µs,
/// −6.5 % at 40 µs (−2.7 % at 40 µs at the gallery's 0.5 mm). The erosion (merging and
/// detached points included) conserves energy (4.8e-7 measured).
#[test]
fn a_long_rod_penetrates_as_tate_alekseevskii_says() {
    let text = ordnance::LONG_ROD.replace("end_time = 120e-6", "end_time = 40e-6");
    let r = ordnance::long_rod(&text, "0.0005", 0.001).expect("runs");
    for &(t, depth, ..) in r.history.iter().filter(|h| h.0 >= 20e-6) {
        let model = ordnance::model_depth(&r.model, t);
        assert!((depth / model - 1.0).abs() < 0.1, "at {:.0} µs: {depth} m, model {model} m", 1e6 * t);
    }
    assert!(r.energy_drift.abs() < 1e-6, "energy drift {:.1e}", r.energy_drift);
}

/// The gallery's shaped charge over its first 6 µs, while the detonation sweeps the
/// liner from its apex: the copper is shocked and heated, so no particle's internal
/// energy may fall below its start (300 K) by more than 1 K's worth. Before a contact
/// face shared the heat its sliding takes by the heat each side holds, the products
/// sliding over the apex took it to −1 088 K by 6 µs. Energy is conserved to 10⁻⁹ (the
/// gas floor adds nothing this early).
#[test]
fn the_products_sliding_over_the_liner_do_not_cool_it() {
    let text = ordnance::SHAPED_CHARGE.replace("end_time = 40e-6", "end_time = 6e-6");
    let mut sim = Scenario::parse(&text, "shaped_charge.toml").expect("parses").build().expect("builds");
    let e0 = hefp_core::diagnostics::Totals::of(&sim.particles).energy();
    run_steps(&mut sim, 6e-6).expect("runs");
    let p = &sim.particles;
    let copper = sim.materials.iter().position(|m| m.name == "copper").expect("copper") as u16;
    let coldest = (0..p.len())
        .filter(|&i| p.material[i] == copper)
        .map(|i| (sim.materials[copper as usize].temperature(p.e[i]), i))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .expect("the liner has particles");
    assert!(
        coldest.0 > 299.0,
        "copper particle {} at {:.0} K, ({:.2e}, {:.2e}) m",
        coldest.1,
        coldest.0,
        p.x[coldest.1],
        p.y[coldest.1]
    );
    let drift = hefp_core::diagnostics::Totals::of(&sim.particles).energy() / e0 - 1.0;
    assert!(drift.abs() < 1e-9, "energy drift {drift:.1e}");
}
