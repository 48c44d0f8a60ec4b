//! Ordnance validation at test-suite resolution (detonation and ordnance issue §5–7):
//! the gallery's penetrators against the engineering models they are judged by.

use hefp::ordnance;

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
