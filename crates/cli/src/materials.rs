//! `hefp materials [NAME]`: the material library ([`hefp_core::material::presets`]).
//!
//! Without a name, a table of the presets (name, EOS, reference density, description);
//! with one, every parameter of that preset with its unit and source, and what it gives
//! at its reference state. An unknown name is an error that lists the presets.

use anyhow::{anyhow, Result};
use hefp_core::material::{self, eos_kind, Preset};
use std::fmt::Write;

/// Prints the table, or the preset called `name`.
pub fn run(name: Option<&str>) -> Result<()> {
    let text = match name {
        None => list(),
        Some(name) => describe(name)?,
    };
    print!("{text}");
    Ok(())
}

/// The table of every preset.
pub fn list() -> String {
    let presets = material::presets();
    let mut rows =
        vec![["name".to_string(), "EOS".to_string(), "density (kg/m^3)".to_string(), "description".to_string()]];
    let densities = decimal_aligned(presets.iter().map(|p| num(p.reference_density)).collect());
    for (p, density) in presets.iter().zip(densities) {
        let description = match p.flaw {
            Some(_) => format!("{} (flagged: fails its CJ check, not usable as a preset)", p.description),
            None => p.description.to_string(),
        };
        rows.push([p.name.to_string(), eos_kind(&p.eos).to_string(), density, description]);
    }
    let mut out = table(&rows);
    out.push_str(
        "\nDensities at each preset's reference state (gases: 1 atm, 15 °C).\n\
         `hefp materials NAME` prints every parameter of one, with its unit and source;\n\
         a scenario uses one with `preset = \"NAME\"` in a [[material]].\n",
    );
    out
}

/// Every parameter of the preset called `name` (ignoring case), with its unit and source.
pub fn describe(name: &str) -> Result<String> {
    let p = material::preset(name).ok_or_else(|| unknown(name))?;
    let mut out = String::new();
    let _ = writeln!(out, "{}: {}", p.name, p.description);
    let _ = writeln!(out, "equation of state: {}", eos_kind(&p.eos));
    match &p.flaw {
        Some(flaw) => {
            let _ = writeln!(out, "FLAGGED, not usable as a preset: {flaw}");
        }
        None => {
            let _ = writeln!(out, "in a scenario: preset = \"{}\"  (the same as eos = {})", p.name, eos_toml(p));
        }
    }
    if let Some(d) = p.detonation {
        let _ = writeln!(
            out,
            "detonation (programmed burn): velocity {} m/s, CJ pressure {} Pa, energy {} J/m^3, ramp {} spacings; it needs a [[detonator]]",
            num(d.velocity),
            num(d.pressure),
            num(d.energy_per_volume),
            num(d.ramp)
        );
    }
    out.push('\n');
    let mut rows = vec![["parameter", "value", "unit", "source"].map(str::to_string)];
    let values = decimal_aligned(p.parameters.iter().map(|q| num(q.value)).collect());
    for (q, value) in p.parameters.iter().zip(values) {
        rows.push([q.name.to_string(), value, q.unit.to_string(), q.source.to_string()]);
    }
    out.push_str(&table(&rows));
    let _ = writeln!(
        out,
        "\nat the reference state: specific internal energy {} J/kg, sound speed {} m/s",
        num(p.reference_energy()),
        num(p.reference_sound_speed())
    );
    Ok(out)
}

/// The error for a name that is not a preset: the presets, and the one meant if it is
/// clear.
fn unknown(name: &str) -> anyhow::Error {
    let names: Vec<&str> = material::presets().iter().map(|p| p.name).collect();
    let hint = hefp_scenario::did_you_mean(name, names.iter().copied())
        .map(|s| format!("; did you mean `{s}`?"))
        .unwrap_or_default();
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    let listed = match quoted.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
        _ => quoted.concat(),
    };
    anyhow!("unknown material `{name}`: the presets are {listed}{hint}")
}

/// The preset's EOS as a scenario's `eos` table: `{ type = "ideal_gas", gamma = 1.4 }`.
fn eos_toml(p: &Preset) -> String {
    let Ok(serde_json::Value::Object(fields)) = serde_json::to_value(&p.eos) else {
        return format!("{{ type = \"{}\" }}", eos_kind(&p.eos));
    };
    let mut parts = vec![format!("type = \"{}\"", eos_kind(&p.eos))];
    for (key, value) in fields.iter().filter(|(k, _)| k.as_str() != "type") {
        parts.push(format!("{key} = {value}"));
    }
    format!("{{ {} }}", parts.join(", "))
}

/// A number as the tables show it: as written where that is short, else to 6
/// significant digits (5/3 is `1.66667`).
fn num(v: f64) -> String {
    let exact = format!("{v}");
    if exact.len() <= 12 {
        return exact;
    }
    let rounded: f64 = format!("{v:.5e}").parse().unwrap_or(v);
    let short = format!("{rounded}");
    if short.len() <= 12 {
        short
    } else {
        format!("{rounded:e}")
    }
}

/// Numbers padded so that their decimal points line up (a number without one ends
/// where the points are), all of one width.
fn decimal_aligned(numbers: Vec<String>) -> Vec<String> {
    let point = |n: &str| n.find('.').unwrap_or(n.len());
    let int = numbers.iter().map(|n| point(n)).max().unwrap_or(0);
    let frac = numbers.iter().map(|n| n.len() - point(n)).max().unwrap_or(0);
    numbers
        .iter()
        .map(|n| {
            let (before, after) = (int - point(n), frac - (n.len() - point(n)));
            format!("{}{n}{}", " ".repeat(before), " ".repeat(after))
        })
        .collect()
}

/// Rows in columns two spaces apart, the first row a header, without trailing spaces.
fn table<const N: usize>(rows: &[[String; N]]) -> String {
    let mut width = [0; N];
    for row in rows {
        for (w, cell) in width.iter_mut().zip(row) {
            *w = (*w).max(cell.chars().count());
        }
    }
    let mut out = String::new();
    for row in rows {
        let cells: Vec<String> =
            row.iter().zip(width).map(|(cell, w)| format!("{cell}{}", " ".repeat(w - cell.chars().count()))).collect();
        out.push_str(cells.join("  ").trim_end());
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(num(1.4), "1.4");
        assert_eq!(num(101_325.0), "101325");
        assert_eq!(num(5.0 / 3.0), "1.66667");
        assert_eq!(num(0.028_964_4), "0.0289644");
        assert_eq!(num(0.002_015_88), "0.00201588");
        assert_eq!(num(206_786.234_567_8), "206786");
        assert_eq!(num(0.004_002_602), "0.004002602");
    }

    #[test]
    fn the_eos_reads_as_a_scenario_writes_it() {
        let air = material::preset("air").unwrap();
        assert_eq!(eos_toml(air), "{ type = \"ideal_gas\", gamma = 1.4 }");
    }

    #[test]
    fn columns_line_up() {
        let rows = [["a", "1.5"].map(str::to_string), ["long", "10"].map(str::to_string)];
        assert_eq!(table(&rows), "a     1.5\nlong  10\n");
        let numbers = ["1.4", "101325", "0.0289644"].map(str::to_string).to_vec();
        assert_eq!(decimal_aligned(numbers), ["     1.4      ", "101325        ", "     0.0289644"]);
    }

    #[test]
    fn every_preset_is_listed_and_described() {
        let list = list();
        for p in material::presets() {
            assert!(list.lines().any(|l| l.starts_with(&format!("{} ", p.name))), "{} is not listed", p.name);
            let text = describe(p.name).unwrap();
            for q in &p.parameters {
                assert!(text.contains(q.source), "{}: {}", p.name, q.name);
            }
        }
        assert!(describe("CARBON DIOXIDE").unwrap().starts_with("carbon_dioxide: "));
        let e = describe("ari").unwrap_err().to_string();
        assert!(e.contains("did you mean `air`?") && e.contains("`xenon`"), "{e}");
    }
}
