//! The complete example in `docs/scenarios.md` is a valid scenario.

use hefp_scenario::Scenario;

#[test]
fn the_documented_example_builds() {
    let doc = include_str!("../../../docs/scenarios.md");
    let start = doc.find("```toml\n").expect("the example block") + "```toml\n".len();
    let text = &doc[start..start + doc[start..].find("```").expect("the end of the example")];
    let scenario = Scenario::parse(text, "example.toml").unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(scenario.run.name, "example");
    assert_eq!(scenario.output.output_times(scenario.run.end_time), vec![0.1, 0.25, 0.5]);
    let sim = scenario.build().unwrap_or_else(|e| panic!("{e:#}"));
    assert_eq!(sim.particles.len(), 3600);
}

/// The table of presets in `docs/scenarios.md` lists every preset with its density.
#[test]
fn the_documented_presets_are_the_library() {
    let doc = include_str!("../../../docs/scenarios.md");
    let presets = hefp_core::material::presets();
    for p in presets {
        let start = format!("| `{}` | ", p.name);
        let row = doc.lines().find(|l| l.starts_with(&start)).unwrap_or_else(|| panic!("no row for `{}`", p.name));
        assert!(row.ends_with(&format!(" | {} |", p.reference_density)), "{row}: density {}", p.reference_density);
    }
    let rows =
        doc.lines().skip_while(|l| !l.starts_with("| `preset` | γ |")).skip(2).take_while(|l| l.starts_with('|'));
    assert_eq!(rows.count(), presets.len(), "the table has rows for presets that do not exist");
}
