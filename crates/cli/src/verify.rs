//! `hefp verify`: the verification problems at three resolutions each, with a report
//! (`report.md`, rewritten after every problem so a long run shows its progress) of
//! errors, convergence factors and targets, and profile plots against the exact
//! solutions.

use crate::ordnance;
use crate::verification::{self, BlastResult};
use anyhow::{anyhow, Result};
use hefp_exact::riemann::{Primitive, RiemannSolution};
use hefp_output::{atomic, lineplot};
use std::fmt::Write as _;
use std::path::Path;

fn plot(dir: &Path, name: &str, title: &str, x: &str, sim: &[(f64, f64)], exact: &[(f64, f64)]) -> Result<()> {
    let (sx, sy): (Vec<f64>, Vec<f64>) = sim.iter().copied().unzip();
    let (ex, ey): (Vec<f64>, Vec<f64>) = exact.iter().copied().unzip();
    chart(
        &dir.join(name),
        title,
        x,
        "density [kg/m³]",
        &[
            lineplot::Series { label: "exact", x: &ex, y: &ey, style: lineplot::SeriesStyle::Line },
            lineplot::Series { label: "hefp", x: &sx, y: &sy, style: lineplot::SeriesStyle::Points },
        ],
    )
}

/// A line plot of the report (linear axes).
fn chart(path: &Path, title: &str, x: &str, y: &str, series: &[lineplot::Series]) -> Result<()> {
    lineplot::render_lines(path, title, x, y, series, false).map_err(|e| anyhow!("{e}"))
}

/// Rows `| n | L1 | energy change |` at 10, 20 and 40 across from `run(n)`'s
/// `(L1, energy change)`, the L1 in per cent to `digits` places; whether the L1 at `at`
/// across is within `bound`.
fn l1_rows(
    md: &mut String,
    at: usize,
    bound: f64,
    digits: usize,
    run: impl Fn(usize) -> Result<(f64, f64)>,
) -> Result<bool> {
    let mut ok = true;
    for n in [10, 20, 40] {
        let (l1, energy) = run(n)?;
        if n == at {
            ok &= l1 < bound;
        }
        writeln!(md, "| {n} | {:.digits$} % | {energy:.1e} |", 100.0 * l1)?;
    }
    Ok(ok)
}

fn pass(ok: bool) -> &'static str {
    if ok {
        "pass"
    } else {
        "FAIL"
    }
}

/// A section that `--only` may name: its name and what it runs.
type Section = (&'static str, fn(&mut String, &Path, usize) -> Result<()>);

/// The sections `--only` may name.
pub const SECTIONS: [Section; 4] = [
    ("mhd", mhd),
    ("cracks", |md, out, scale| {
        spall(md, out, scale)?;
        tensile_rod(md, out, scale)
    }),
    ("gurney", |md, out, scale| {
        cylinder(md, out, scale)?;
        sandwich(md)
    }),
    ("ordnance", |md, out, scale| {
        long_rod(md, out, scale)?;
        shaped_charge(md, out)?;
        efp(md, out)
    }),
];

pub fn run(out: &Path, quick: bool, only: Option<&str>) -> Result<()> {
    std::fs::create_dir_all(out)?;
    let mut md = String::from("# hefp verification report\n\n");
    let scale = if quick { 2 } else { 1 };
    if let Some(name) = only {
        let names: Vec<&str> = SECTIONS.iter().map(|s| s.0).collect();
        let (_, section) = SECTIONS
            .iter()
            .find(|s| s.0 == name)
            .ok_or_else(|| anyhow!("unknown section `{name}`: --only takes {}", names.join(", ")))?;
        section(&mut md, out, scale)?;
        atomic::write(&out.join("report.md"), md.as_bytes())?;
        print!("{md}");
        eprintln!("report written to {}", out.join("report.md").display());
        return Ok(());
    }

    // Sod.
    let sods: Vec<_> =
        [200 / scale, 400 / scale, 800 / scale].iter().map(|&n| verification::sod(n)).collect::<Result<_>>()?;
    writeln!(md, "## Sod shock tube (planar slab, t = 0.2)\n\n| particles per unit length | L1(ρ) | factor | energy drift | max |v_y| |\n|---:|---:|---:|---:|---:|")?;
    for (k, s) in sods.iter().enumerate() {
        let f = if k > 0 { format!("{:.2}", sods[k - 1].l1_rho / s.l1_rho) } else { "–".into() };
        writeln!(
            md,
            "| {} | {:.5} | {f} | {:.2e} | {:.1e} |",
            s.per_length, s.l1_rho, s.energy_drift, s.max_transverse_velocity
        )?;
    }
    let at400 = sods.iter().find(|s| s.per_length == 400).map(|s| s.l1_rho);
    let factors_ok = sods.windows(2).all(|w| w[0].l1_rho / w[1].l1_rho >= 1.6);
    writeln!(
        md,
        "\nTargets: L1(ρ) ≤ 0.012 at 400: {}; factor ≥ 1.6 per doubling: {}\n",
        at400.map_or("not run", |v| pass(v <= 0.012)),
        pass(factors_ok)
    )?;
    let exact =
        RiemannSolution::solve(Primitive { rho: 1.0, u: 0.0, p: 1.0 }, Primitive { rho: 0.125, u: 0.0, p: 0.1 }, 1.4)
            .map_err(|e| anyhow!("{e}"))?;
    let ex: Vec<(f64, f64)> =
        (0..=1000).map(|k| k as f64 / 1000.0).map(|x| (x, exact.sample((x - 0.5) / 0.2).rho)).collect();
    let last = sods.last().ok_or_else(|| anyhow!("no Sod run"))?;
    plot(
        out,
        "sod.png",
        &format!("Sod, {} particles per unit length, t = 0.2", last.per_length),
        "x [m]",
        &last.profile,
        &ex,
    )?;
    writeln!(md, "![Sod](sod.png)\n")?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;

    // Blasts.
    let blast_table = |md: &mut String,
                       title: &str,
                       rs: &[BlastResult],
                       file: &str,
                       exact: &dyn Fn(f64) -> f64|
     -> Result<()> {
        writeln!(md, "## {title}\n\n| particles across r_s | shock radius | error | peak ρ | L1(ρ) | energy drift |\n|---:|---:|---:|---:|---:|---:|")?;
        for r in rs {
            writeln!(
                md,
                "| {} | {:.4} | {:+.2} % | {:.2} | {:.4} | {:+.3} % |",
                r.across_radius,
                r.shock_radius,
                100.0 * (r.shock_radius / r.exact_radius - 1.0),
                r.peak_density,
                r.l1_rho,
                100.0 * r.energy_drift
            )?;
        }
        let last = rs.last().ok_or_else(|| anyhow!("no run"))?;
        let ex: Vec<(f64, f64)> =
            (1..=600).map(|k| 1.2 * last.exact_radius * k as f64 / 600.0).map(|r| (r, exact(r))).collect();
        plot(out, file, title, "r [m]", &last.profile, &ex)?;
        writeln!(md, "\n![{title}]({file})\n")?;
        Ok(())
    };
    for spherical in [false, true] {
        let rs: Vec<_> = [25 / scale, 50 / scale, 100 / scale]
            .iter()
            .map(|&n| verification::sedov(spherical, n, false))
            .collect::<Result<_>>()?;
        let j = if spherical { 3 } else { 2 };
        let sedov = hefp_exact::sedov::Sedov::new(
            j,
            1.4,
            1.0,
            hefp_exact::sedov::Sedov::new(j, 1.4, 1.0, 1.0).map_err(|e| anyhow!("{e:?}"))?.alpha(),
        )
        .map_err(|e| anyhow!("{e:?}"))?;
        let title = if spherical {
            "Sedov–Taylor, spherical (RZ), γ = 1.4, t = 1"
        } else {
            "Sedov–Taylor, cylindrical (planar), γ = 1.4, t = 1"
        };
        blast_table(
            &mut md,
            title,
            &rs,
            if spherical { "sedov_spherical.png" } else { "sedov_cylindrical.png" },
            &|r| sedov.state(r, 1.0).rho,
        )?;
        let fin = rs.last().ok_or_else(|| anyhow!("no run"))?;
        writeln!(
            md,
            "Targets at the finest run: radius within 1.5 %: {}; peak ρ ≥ 4.2: {}; |energy drift| ≤ 0.5 %: {}\n",
            pass((fin.shock_radius / fin.exact_radius - 1.0).abs() <= 0.015),
            pass(fin.peak_density >= 4.2),
            pass(fin.energy_drift.abs() <= 0.005)
        )?;
        atomic::write(&out.join("report.md"), md.as_bytes())?;
    }
    for spherical in [false, true] {
        let title = if spherical {
            "Noh, spherical (RZ), γ = 5/3, t = 0.6"
        } else {
            "Noh, cylindrical (planar), γ = 5/3, t = 0.6"
        };
        let rs: Vec<_> = match [50 / scale, 100 / scale, 200 / scale]
            .iter()
            .map(|&n| verification::noh_problem(spherical, n))
            .collect::<Result<Vec<_>>>()
        {
            Ok(rs) => rs,
            Err(e) => {
                writeln!(md, "## {title}\n\nFAIL: {e}\n")?;
                continue;
            }
        };
        writeln!(md, "## {title}\n\n| particles per unit length | plateau ρ | exact | shock radius | error |\n|---:|---:|---:|---:|---:|")?;
        for r in &rs {
            writeln!(
                md,
                "| {} | {:.2} | {:.0} | {:.4} | {:+.2} % |",
                r.blast.across_radius,
                r.plateau_density,
                r.exact_plateau,
                r.blast.shock_radius,
                100.0 * (r.blast.shock_radius / r.blast.exact_radius - 1.0)
            )?;
        }
        let fin = rs.last().ok_or_else(|| anyhow!("no run"))?;
        writeln!(
            md,
            "\nTargets at the finest run: plateau within 5 %: {}; shock radius within 2 %: {}\n",
            pass((fin.plateau_density / fin.exact_plateau - 1.0).abs() <= 0.05),
            pass((fin.blast.shock_radius / fin.blast.exact_radius - 1.0).abs() <= 0.02)
        )?;
        let j = if spherical { 3 } else { 2 };
        let file = if spherical { "noh_spherical.png" } else { "noh_cylindrical.png" };
        let ex: Vec<(f64, f64)> = (1..=600)
            .map(|k| k as f64 / 600.0)
            .map(|r| (r, hefp_exact::noh::noh(j, 5.0 / 3.0, 1.0, 1.0, r, 0.6).map(|s| s.rho).unwrap_or(f64::NAN)))
            .collect();
        plot(out, file, title, "r [m]", &fin.blast.profile, &ex)?;
        writeln!(md, "![{title}]({file})\n")?;
        atomic::write(&out.join("report.md"), md.as_bytes())?;
    }
    // Expansion into vacuum through a free surface, with and without insertion.
    let title = "Expansion into vacuum (planar slab, γ = 1.4, t = 0.25)";
    writeln!(md, "## {title}\n\n| particles per unit length | insertion | L1(ρ) on [0, 1.2] | factor | inserted | energy drift |\n|---:|---|---:|---:|---:|---:|")?;
    let mut finest = None;
    for split in [0.0, 2.0] {
        let runs: Vec<_> = [50 / scale, 100 / scale, 200 / scale]
            .iter()
            .map(|&n| verification::vacuum(n, split))
            .collect::<Result<_>>()?;
        for (k, r) in runs.iter().enumerate() {
            let f = if k > 0 { format!("{:.2}", runs[k - 1].l1_rho / r.l1_rho) } else { "–".into() };
            let ins = if split > 0.0 { format!("split at {split}") } else { "off".into() };
            writeln!(
                md,
                "| {} | {ins} | {:.5} | {f} | {} | {:.1e} |",
                r.per_length, r.l1_rho, r.inserted, r.energy_drift
            )?;
        }
        if split > 0.0 {
            finest = runs.last().cloned();
        }
    }
    if let Some(last) = finest {
        let ex: Vec<(f64, f64)> = (0..=1000)
            .map(|k| 2.6 * k as f64 / 1000.0)
            .map(|x| (x, hefp_exact::vacuum::expansion(1.0, 1.0, 1.4, (x - 1.0) / 0.25).map_or(f64::NAN, |s| s.rho)))
            .collect();
        plot(
            out,
            "vacuum.png",
            &format!("{title}, {} per unit length, insertion on", last.per_length),
            "x [m]",
            &last.profile,
            &ex,
        )?;
        writeln!(md, "\n![{title}](vacuum.png)\n")?;
    }
    atomic::write(&out.join("report.md"), md.as_bytes())?;

    // Solids: elastic waves and plate impacts in the library's copper and Al 6061-T6.
    writeln!(md, "## Elastic waves in copper (slab 50 mm, t = 2.5 → 5 µs)\n\n| wave | particles per 50 mm | speed, m/s | exact, m/s | error |\n|---|---:|---:|---:|---:|")?;
    let mut worst: [f64; 2] = [0.0; 2];
    for (k, shear) in [false, true].into_iter().enumerate() {
        for n in [100 / scale, 200 / scale, 400 / scale] {
            let r = verification::elastic_wave(n, shear)?;
            let err = r.speed / r.exact - 1.0;
            writeln!(
                md,
                "| {} | {n} | {:.1} | {:.1} | {:+.2} % |",
                if shear { "shear" } else { "longitudinal" },
                r.speed,
                r.exact,
                100.0 * err
            )?;
            worst[k] = err.abs();
        }
    }
    writeln!(
        md,
        "\nTargets at the finest run: longitudinal within 1 %: {}; shear within 1 %: {}\n",
        pass(worst[0] <= 0.01),
        pass(worst[1] <= 0.01)
    )?;
    writeln!(md, "## Plate impact, copper flyer at 500 m/s (planar slab, t = 1 µs)\n\n| target | particles per mm | u_p, m/s | exact | p, GPa | exact | error in p |\n|---|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for aluminium in [false, true] {
        for n in [10 / scale, 20 / scale] {
            let r = verification::plate_impact(n, aluminium)?;
            let (ev, ep) = (r.particle_velocity / r.exact_velocity - 1.0, r.pressure / r.exact_pressure - 1.0);
            ok &= ev.abs() <= if aluminium { 0.03 } else { 0.01 } && ep.abs() <= 0.03;
            writeln!(
                md,
                "| {} | {n} | {:.1} | {:.1} | {:.3} | {:.3} | {:+.2} % |",
                if aluminium { "Al 6061-T6" } else { "copper" },
                r.particle_velocity,
                r.exact_velocity,
                1e-9 * r.pressure,
                1e-9 * r.exact_pressure,
                100.0 * ep
            )?;
        }
    }
    writeln!(md, "\nTargets: Cu–Cu u_p within 1 % and p within 3 % of the Hugoniot; Cu–Al within 3 % of impedance matching: {}\n", pass(ok))?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    spall(&mut md, out, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    split_wave(&mut md, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    objectivity(&mut md, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    taylor(&mut md, out, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    tensile_rod(&mut md, out, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    detonation(&mut md, out)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    lighting(&mut md)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    cylinder(&mut md, out, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    sandwich(&mut md)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    jetting(&mut md, out, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    column(&mut md, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    planetary(&mut md, out, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    long_rod(&mut md, out, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    shaped_charge(&mut md, out)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    efp(&mut md, out)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    mhd(&mut md, out, scale)?;
    atomic::write(&out.join("report.md"), md.as_bytes())?;
    print!("{md}");
    eprintln!("report written to {}", out.join("report.md").display());
    Ok(())
}

/// Spall of the calibrated materials: 2 mm flyer onto a 4 mm target.
fn spall(md: &mut String, out: &Path, scale: usize) -> Result<()> {
    writeln!(md, "## Spall, symmetric flyer-plate impact (2 mm onto 4 mm, planar slab, t = 3 µs)\n\nσ_sp = ½ ρ0 c_b Δu_fs from the rear surface's pull-back; the spall plane is the most cracked particle's initial depth below the rear face (theory: the flyer's thickness, 2 mm).\n\n| material | flyer, m/s | particles per mm | peak u_fs, m/s | pull-back min, m/s | σ_sp, GPa | measured range, GPa | plane depth, mm | largest porosity |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for (m, [lo, hi]) in verification::SPALL {
        for n in [10 / scale, 20 / scale] {
            let r = verification::spall(n, m)?;
            if n == 20 / scale {
                ok &=
                    (lo..=hi).contains(&r.spall_strength) && (r.spall_depth - r.theory_depth).abs() <= 1e-3 / n as f64;
            }
            writeln!(
                md,
                "| {} | {} | {n} | {:.1} | {:.1} | {:.2} | {:.1}–{:.1} | {:.2} | {:.2} |",
                m.name,
                m.flyer_speed,
                r.peak,
                r.pullback_minimum,
                1e-9 * r.spall_strength,
                1e-9 * lo,
                1e-9 * hi,
                1e3 * r.spall_depth,
                r.max_porosity
            )?;
            if m.name == "copper" && n == 20 / scale {
                let (t, u): (Vec<f64>, Vec<f64>) = r.record.iter().map(|&(t, u)| (1e6 * t, u)).unzip();
                chart(
                    &out.join("spall_copper_free_surface.png"),
                    "Spall, copper at 300 m/s: rear free-surface velocity",
                    "t [µs]",
                    "u_fs [m/s]",
                    &[lineplot::Series { label: "hefp", x: &t, y: &u, style: lineplot::SeriesStyle::Line }],
                )?;
            }
        }
    }
    writeln!(md, "\n![copper free-surface velocity](spall_copper_free_surface.png)\n\nTargets at the finest run of each material: σ_sp within the measured range and the spall plane within one spacing of theory: {}\n", pass(ok))?;
    Ok(())
}

/// Planar detonations, JWL and γ-law products, at the same resolutions in quick and
/// full runs (the peak pressure's target is at the finest).
fn detonation(md: &mut String, out: &Path) -> Result<()> {
    writeln!(md, "## Planar detonation from a plane detonator on a wall (50 mm slab, t = 2 → 4 µs)\n\nFront where the pressure first rises above P_CJ/2 from ahead; speed between 2 and 4 µs. TNT: its JWL products (D 6930 m/s, P_CJ 21.0 GPa). γ-law: γ = 3 products with TNT's density and speed (P_CJ 19.57 GPa), against the exact Taylor wave (L1 of p over 0 ≤ x ≤ D t, relative).\n\n| products | particles per 50 mm | front speed, m/s | D_CJ | error | peak p, GPa | P_CJ | error | Taylor wave L1 |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for gamma_law in [false, true] {
        for n in [200, 400, 800] {
            let r = verification::detonation(n, gamma_law)?;
            let (es, ep) = (r.speed / r.speed_exact - 1.0, r.peak / r.peak_exact - 1.0);
            ok &= es.abs() <= 0.01;
            if n == 800 {
                ok &= ep.abs() <= 0.05 && (!gamma_law || r.taylor_wave_l1 <= 0.03);
            }
            let l1 = if gamma_law { format!("{:.2} %", 100.0 * r.taylor_wave_l1) } else { "–".into() };
            writeln!(
                md,
                "| {} | {n} | {:.0} | {:.0} | {:+.2} % | {:.2} | {:.2} | {:+.2} % | {l1} |",
                if gamma_law { "γ = 3" } else { "TNT (JWL)" },
                r.speed,
                r.speed_exact,
                100.0 * es,
                1e-9 * r.peak,
                1e-9 * r.peak_exact,
                100.0 * ep
            )?;
            if gamma_law && n == 800 {
                let (g, d, t) = (verification::GAMMA_LAW, r.speed_exact, 4e-6);
                let (ex, ey): (Vec<f64>, Vec<f64>) = (0..=400)
                    .map(|k| {
                        let x = 0.05 * k as f64 / 400.0;
                        let c = ((g - 1.0) * x.max(0.5 * d * t) / t + d) / (g + 1.0);
                        let p = if x > d * t {
                            0.0
                        } else {
                            r.peak_exact * (c / (g * d / (g + 1.0))).powf(2.0 * g / (g - 1.0))
                        };
                        (1e3 * x, 1e-9 * p)
                    })
                    .unzip();
                let (sx, sy): (Vec<f64>, Vec<f64>) = r.profile.iter().map(|&(x, p)| (1e3 * x, 1e-9 * p)).unzip();
                chart(
                    &out.join("detonation_taylor_wave.png"),
                    "Planar detonation, γ = 3 products, t = 4 µs, 800 per 50 mm",
                    "x [mm]",
                    "p [GPa]",
                    &[
                        lineplot::Series { label: "exact", x: &ex, y: &ey, style: lineplot::SeriesStyle::Line },
                        lineplot::Series { label: "hefp", x: &sx, y: &sy, style: lineplot::SeriesStyle::Points },
                    ],
                )?;
            }
        }
    }
    writeln!(md, "\n![Taylor wave](detonation_taylor_wave.png)\n\nTargets: front speed within 1 % of D_CJ; at 800 per 50 mm the peak within 5 % of P_CJ and the γ-law Taylor wave within 3 % (L1): {}\n", pass(ok))?;
    Ok(())
}

/// The most energy, over the total, that lifting gases to their floor may add to a
/// Gurney run whose wall speed is judged.
const FLOOR_FRACTION: f64 = 1e-3;

/// The cylinder test against Gurney: TNT at 1 and 0.5 mm in a quick run, and Composition B,
/// Octol and PETN at 0.5 mm besides in a full one; the target is judged at 0.5 mm.
fn cylinder(md: &mut String, out: &Path, scale: usize) -> Result<()> {
    writeln!(md, "## Cylinder test (copper tube, inner radius 13 mm, wall 2.6 mm, 300 mm long between walls, lit on the axis at one end)\n\nWall: the mass mean of the copper within 2 mm of z = 100 mm. Gurney: `√(2E) (M/C + 1/2)^(−1/2)` with the tabulated √(2E). TNT at two spacings; the others at the finer.\n\n| explosive | spacing, mm | M/C | √(2E), m/s | Gurney, m/s | wall at R/R0 ≈ 2, m/s | at the end, m/s | R/R0 at the end | error at the end | energy drift | lifted to the floor |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")?;
    let (coarse, fine) = (0.001, 0.0005);
    let mut runs: Vec<(&'static str, f64)> = vec![("tnt", coarse), ("tnt", fine)];
    if scale == 1 {
        runs.extend(["composition_b", "octol", "petn"].map(|e| (e, fine)));
    }
    let mut ok = true;
    let mut tnt = Vec::new();
    for (explosive, spacing) in runs {
        // A run that stops is a row of the table and a failed target, not the end of
        // the report.
        let r = match verification::cylinder_test(explosive, spacing) {
            Ok(r) => r,
            Err(e) => {
                ok = false;
                writeln!(md, "| {explosive} | {:.1} | – | – | – | – | – | – | stopped: {e} | – | – |", 1e3 * spacing)?;
                continue;
            }
        };
        let &(_, expansion, v) = r.record.last().expect("a record");
        let at2 = r.record.iter().find(|q| q.1 >= 2.0).map_or(f64::NAN, |q| q.2);
        let e = v / r.gurney - 1.0;
        // The products lifted to their floor must not be what moves the wall.
        if spacing == fine {
            ok &= e.abs() <= 0.05 && r.floor_fraction <= FLOOR_FRACTION;
        }
        let sqrt_2e = verification::GURNEY.iter().find(|g| g.0 == explosive).map_or(f64::NAN, |g| g.1);
        writeln!(
            md,
            "| {explosive} | {:.1} | {:.2} | {sqrt_2e:.0} | {:.0} | {at2:.0} | {v:.0} | {expansion:.2} | {:+.1} % | {:.1e} | {:.1e} |",
            1e3 * spacing,
            r.mass_ratio,
            r.gurney,
            100.0 * e,
            r.energy_drift,
            r.floor_fraction
        )?;
        if explosive == "tnt" {
            tnt.push((spacing, r));
        }
    }
    let curves: Vec<(String, Vec<f64>, Vec<f64>)> = tnt
        .iter()
        .map(|(s, r)| {
            (
                format!("hefp, {:.1} mm", 1e3 * s),
                r.record.iter().map(|q| q.1).collect(),
                r.record.iter().map(|q| q.2).collect(),
            )
        })
        .collect();
    if let Some((_, first)) = tnt.first() {
        let reach = curves.iter().flat_map(|c| c.1.iter().copied()).fold(1.0, f64::max);
        let (span, gurney) = ([1.0, reach], [first.gurney; 2]);
        let mut series: Vec<lineplot::Series> = curves
            .iter()
            .map(|(label, x, y)| lineplot::Series { label: label.as_str(), x, y, style: lineplot::SeriesStyle::Points })
            .collect();
        series.push(lineplot::Series { label: "Gurney", x: &span, y: &gurney, style: lineplot::SeriesStyle::Line });
        chart(
            &out.join("cylinder_test_tnt.png"),
            "Cylinder test, TNT in copper: wall velocity at z = 100 mm",
            "R/R0",
            "wall velocity [m/s]",
            &series,
        )?;
        writeln!(md, "\n![cylinder test](cylinder_test_tnt.png)")?;
    }
    writeln!(
        md,
        "\nThe products that escape the tube once its wall has thinned spread into vacuum and fall below their energy floor; the run lifts them back (`gas_energy_floor = \"clamp\"`), and the last column is the energy that added, over the total. Target: the wall within 5 % of Gurney once well expanded, at {} mm, with at most {FLOOR_FRACTION:.0e} of the energy lifted: {}\n",
        1e3 * fine,
        pass(ok)
    )?;
    Ok(())
}

/// The symmetric sandwich with a grazing detonation against Gurney.
fn sandwich(md: &mut String) -> Result<()> {
    writeln!(md, "## Symmetric sandwich, grazing detonation (planar, 10 mm TNT between copper plates, M/C = 1, 200 mm long; half on its mirror plane; 2 per mm)\n\nPlate speed: the mass mean of |v| over the copper within 2 mm of x = 100 mm. Gurney: `√(2E) (M/C + 1/3)^(−1/2)`, M both plates, C the charge.\n\n| explosive | M/C | Gurney, m/s | plate at 50 µs, m/s | displacement / half-charge | error | energy drift |\n|---|---:|---:|---:|---:|---:|---:|")?;
    let r = verification::sandwich("tnt", 2)?;
    let &(_, d, v) = r.record.last().expect("a record");
    let e = v / r.gurney - 1.0;
    writeln!(
        md,
        "| tnt | {:.3} | {:.0} | {v:.0} | {d:.1} | {:+.1} % | {:.1e} |",
        r.mass_ratio,
        r.gurney,
        100.0 * e,
        r.energy_drift
    )?;
    // The check is here alone: at four CPU-minutes it is too long for the test suite.
    let ok = e.abs() <= 0.05 && d > 10.0 && r.energy_drift.abs() < 1e-6;
    writeln!(
        md,
        "\nTarget: within 5 % of Gurney, beyond 10 half-charges out, energy drift below 1e-6: {}\n",
        pass(ok)
    )?;
    Ok(())
}

/// Lighting times around an inert cylinder and sphere.
fn lighting(md: &mut String) -> Result<()> {
    writeln!(md, "## Lighting times around an inert obstacle (TNT block 60 × 60 mm, copper cylinder or sphere of radius 10 mm, point detonator 25 mm below its centre)\n\nErrors relative to the exact shortest-path time (tangents and arc), over the explosive particles at least two spacings from the detonator.\n\n| obstacle | particles across its radius | particles | in its shadow | largest error | RMS error |\n|---|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for sphere in [false, true] {
        for n in [20, 40, 80] {
            let r = verification::lighting(sphere, n)?;
            if n == 80 {
                ok &= r.max_error <= 0.01;
            }
            writeln!(
                md,
                "| {} | {n} | {} | {} | {:.2} % | {:.2} % |",
                if sphere { "sphere (RZ)" } else { "cylinder (planar)" },
                r.particles,
                r.shadowed,
                100.0 * r.max_error,
                100.0 * r.rms_error
            )?;
        }
    }
    writeln!(md, "\nTarget: every lighting time within 1 % of the exact one at 80 across: {}\n", pass(ok))?;
    Ok(())
}

/// Objectivity: a disk with a residual deviator spun through a quarter turn, against
/// its resting twin.
fn objectivity(md: &mut String, scale: usize) -> Result<()> {
    writeln!(md, "## Objectivity, an elastic disk (R = 10 mm) with a self-equilibrated deviator spun through 90° at a rim speed of 40 m/s\n\nCompared with the same disk at rest over the same time, which takes out the scheme's own slow decay of a residual stress: Σ m S:S of the spinning disk against the resting one, and the RMS difference of the deviators from the resting ones turned with the body (and unturned: what a rate without the Jaumann terms would give).\n\n| particles across R | S:S against the resting twin | components, turned | unturned | resting disk's Σ m S:S, end over start |\n|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [10 / scale, 20 / scale] {
        let r = verification::objectivity(n, 0.5 * std::f64::consts::PI)?;
        ok &= r.invariant_change.abs() <= 0.01;
        writeln!(
            md,
            "| {n} | {:+.2} % | {:.1} % | {:.0} % | {:.3} |",
            100.0 * r.invariant_change,
            100.0 * r.component_error,
            100.0 * r.unrotated_error,
            r.resting_decay
        )?;
    }
    writeln!(md, "\nTarget: S:S within 1 %: {}\n", pass(ok))?;
    Ok(())
}

/// Elastic–plastic wave splitting in aluminium (elastic–perfectly plastic).
fn split_wave(md: &mut String, scale: usize) -> Result<()> {
    writeln!(md, "## Elastic–plastic wave splitting, aluminium 6061 as elastic–perfectly plastic (G 27.6 GPa, Y 0.29 GPa), 200 m/s onto a wall (50 mm slab, t = 2 → 5 µs)\n\nHEL: the precursor's plateau σ_x = p − S_xx; exact: the Mie–Grüneisen EOS at the yield strain (linear elasticity gives (1 − ν)/(1 − 2ν) Y). Speeds relative to the unshocked material; the plastic wave's from the Rankine–Hugoniot jump out of the precursor's state.\n\n| particles per 50 mm | HEL, GPa | exact | linear | error | plastic wave, m/s | exact | error | precursor, m/s | c_L | error |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")?;
    let mut last = None;
    for n in [100 / scale, 200 / scale, 400 / scale] {
        let r = verification::split_wave(n)?;
        let (eh, ep, ee) = (
            r.hel / r.hel_exact - 1.0,
            r.plastic_speed / r.plastic_speed_exact - 1.0,
            r.elastic_speed / r.elastic_speed_exact - 1.0,
        );
        writeln!(
            md,
            "| {n} | {:.4} | {:.4} | {:.4} | {:+.2} % | {:.0} | {:.0} | {:+.2} % | {:.0} | {:.0} | {:+.2} % |",
            1e-9 * r.hel,
            1e-9 * r.hel_exact,
            1e-9 * r.hel_linear,
            100.0 * eh,
            r.plastic_speed,
            r.plastic_speed_exact,
            100.0 * ep,
            r.elastic_speed,
            r.elastic_speed_exact,
            100.0 * ee
        )?;
        last = Some((eh, ep));
    }
    let (eh, ep) = last.ok_or_else(|| anyhow!("no run"))?;
    writeln!(
        md,
        "\nTargets at the finest run: HEL within 5 %: {}; plastic wave within 3 %: {}\n",
        pass(eh.abs() <= 0.05),
        pass(ep.abs() <= 0.03)
    )?;
    Ok(())
}

/// Taylor anvils: the gallery's copper at three resolutions, and (full run only) the
/// Wilkins & Guinan code benchmark.
fn taylor(md: &mut String, out: &Path, scale: usize) -> Result<()> {
    writeln!(md, "## Taylor anvil, OFHC copper 25.4 × 7.62 mm at 190 m/s (`scenarios/gallery/taylor_anvil.toml`, t = 100 µs)\n\nMeasured (Johnson & Cook 1983): final length 16.2 mm.\n\n| particles across the radius | final length, mm | error | foot radius, mm | fastest particle at the end, m/s | steps |\n|---:|---:|---:|---:|---:|---:|")?;
    let mut fin = f64::NAN;
    let sizes: &[usize] = if scale == 1 { &[6, 12, 24] } else { &[6, 12] };
    for &n in sizes {
        let r = verification::taylor(verification::TAYLOR_ANVIL, "0.0003175", 0.00381, n)?;
        fin = r.final_length / 0.0162 - 1.0;
        writeln!(
            md,
            "| {n} | {:.2} | {:+.1} % | {:.2} | {:.1} | {} |",
            1e3 * r.final_length,
            100.0 * fin,
            1e3 * r.foot_radius,
            r.residual_speed,
            r.steps
        )?;
        atomic::write(&out.join("report.md"), md.as_bytes())?;
    }
    writeln!(md, "\nTarget at the finest run: final length within 3 % of 16.2 mm: {}\n", pass(fin.abs() <= 0.03))?;
    if scale == 1 {
        writeln!(md, "### Code benchmark: Wilkins & Guinan geometry, 32.4 × 6.4 mm at 227 m/s, bilinear copper (t = 120 µs)\n\nReference simulations: final length 21.4–21.5 mm, foot radius 7.0–7.1 mm.\n\n| particles across the radius | final length, mm | foot radius, mm | fastest particle at the end, m/s |\n|---:|---:|---:|---:|")?;
        let r = verification::taylor(verification::TAYLOR_BENCHMARK, "0.0004", 0.0032, 8)?;
        writeln!(md, "| 8 | {:.2} | {:.2} | {:.1} |\n", 1e3 * r.final_length, 1e3 * r.foot_radius, r.residual_speed)?;
    }
    Ok(())
}

/// The tensile rod at 10 and (full run) 20 particles across its radius, with the
/// copper preset's ductile nucleation and without it.
fn tensile_rod(md: &mut String, out: &Path, scale: usize) -> Result<()> {
    writeln!(md, "## Tensile rod, OFHC copper 2 × 20 mm stretched at 4 × 10⁴ /s (`scenarios/examples/tensile_rod.toml`, RZ)\n\nSampled every 2.5 µs. Whole: one piece holding every particle it started with (none merged). Parted: two pieces of at least 40 % of the mass each. The neck radius and the cracked-through particles (ρ V_C ≥ 0.1) at the last sample before parting; the most porous particle 5 µs after it.\n\n| particles across the radius | nucleation | whole until, µs | length then, mm | parted at, µs | neck radius before, spacings | cracked through before | mass in two pieces | porosity at the break | its ε^p | its D | z of the break, mm |\n|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")?;
    let spacings: &[f64] = if scale == 1 { &[0.0002, 0.0001] } else { &[0.0002] };
    let mut finest = None;
    for &s in spacings {
        for nucleation in [true, false] {
            let r = verification::tensile_rod(s, nucleation, 100e-6)?;
            writeln!(
                md,
                "| {} | {} | {:.1} | {:.1} | {:.1} | {:.1} | {} | {:.3} | {:.3} | {:.2} | {:.2} | {:+.2} |",
                r.across,
                if nucleation { "Johnson–Cook" } else { "none" },
                1e6 * r.whole_until,
                1e3 * r.length_whole,
                1e6 * r.parted_at,
                r.neck_radius / s,
                r.cracked_before,
                r.mass_in_two,
                r.break_porosity,
                r.break_plastic_strain,
                r.break_damage,
                1e3 * r.break_z
            )?;
            atomic::write(&out.join("report.md"), md.as_bytes())?;
            if nucleation {
                finest = Some(r);
            }
        }
    }
    // The check is here alone: at three CPU-minutes it is too long for the test suite.
    let ok = finest.is_some_and(|r| {
        r.whole_until >= 50e-6
            && r.length_whole > 0.036
            && r.parted_at <= 95e-6
            && r.mass_in_two >= 0.95
            && r.break_z.abs() < 0.002
            && r.cracked_before > 0
            && r.break_porosity >= hefp_core::fragments::CRACKED_THROUGH
    });
    writeln!(md, "\nTarget at the finest run with nucleation: one piece until nearly doubled (longer than 36 mm), parted at the centre by 95 µs into two pieces, through a cracked-through particle, by cracks that open across the neck before it parts: {}\n", pass(ok))?;
    Ok(())
}

/// The symmetric oblique collision against the steady jetting theory.
fn jetting(md: &mut String, out: &Path, scale: usize) -> Result<()> {
    writeln!(md, "## Symmetric oblique collision (jetting), copper at β = 45°, V = 1.5 km/s (`scenarios/examples/jetting.toml`, planar, t = 12 µs)\n\nSteady theory (Birkhoff et al. 1948): the jet runs at V/sin β + V/tan β and carries (1 − cos β)/2 of the mass that has collided; the flow into the collision point (1.5 km/s) is subsonic, so the jet is shock-free and should stay near room temperature plus its plastic work. Jet: the copper running ahead of the collision point (v_x > V/sin β).\n\n| particles across the plate | jet speed, m/s | theory | error | jet share | theory | jet's median T, K | rest's mean T, K | hottest, K |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|")?;
    let spacings: &[f64] = if scale == 1 { &[0.0005, 0.00025, 0.000125] } else { &[0.0005, 0.00025] };
    let mut last = None;
    for &s in spacings {
        // A run that fails is a result here, not the end of the report.
        let r = match verification::jetting(s) {
            Ok(r) => r,
            Err(e) => {
                writeln!(md, "| {:.0} | failed: {} | | | | | | | |", 0.002 / s, e.to_string().replace('|', "/"))?;
                last = None;
                continue;
            }
        };
        writeln!(
            md,
            "| {:.0} | {:.0} | {:.0} | {:+.1} % | {:.3} | {:.3} | {:.0} | {:.0} | {:.0} |",
            0.002 / s,
            r.jet_speed,
            r.jet_speed_exact,
            100.0 * (r.jet_speed / r.jet_speed_exact - 1.0),
            r.jet_share,
            r.jet_share_exact,
            r.jet_temperature,
            r.rest_temperature,
            r.hottest
        )?;
        atomic::write(&out.join("report.md"), md.as_bytes())?;
        last = Some(r);
    }
    let ok = last.is_some_and(|r| {
        (r.jet_speed / r.jet_speed_exact - 1.0).abs() <= 0.05 && (r.jet_share / r.jet_share_exact - 1.0).abs() <= 0.2
    });
    writeln!(md, "\nTarget at the finest run (the detonation issue's jet, planar): jet speed within 5 % and jet share within 20 % of the steady theory: {}\n", pass(ok))?;
    Ok(())
}

fn column(md: &mut String, scale: usize) -> Result<()> {
    writeln!(md, "## Isothermal column at rest under uniform gravity (ideal gas γ = 1.4, ρ = e^(−y/H), H = 1 m, between walls 1 m apart; 10 sound-crossing times)\n\nLaid by `hydrostatic = true` from the state at the top. Target (the planetary issue): every speed below 1 % of the sound speed.\n\n| geometry | particles per scale height | density as laid, largest error | largest speed / c | energy drift (with gravity's) |\n|---|---:|---:|---:|---:|")?;
    let mut ok = true;
    for rz in [false, true] {
        for n in [20, 40, 80 / scale] {
            let r = verification::hydrostatic_column(n, rz, 10.0)?;
            ok &= r.max_speed < 0.01;
            let name = if rz { "RZ" } else { "planar" };
            writeln!(
                md,
                "| {name} | {n} | {:.1e} | {:.2e} | {:.1e} |",
                r.initial_density_error, r.max_speed, r.energy_drift
            )?;
        }
    }
    writeln!(md, "\nTarget: {}\n", pass(ok))?;
    writeln!(md, "## Self-gravitating polytrope of index 1 at rest (γ = 2 gas, R = 6400 km, ρ_c = 10⁴ kg/m³, monopole; 10 sound-crossing times of R/c_c = 1085 s)\n\nLaid with the exact profile on a rings lattice (`type = \"rings\"`, as the Earth), `viscosity_linear = 5`. Speeds over the central sound speed, sampled every crossing time. Target (the planetary issue): every speed below 1 % of the sound speed.\n\n| particles across R | particles | largest speed / c_c | within 0.9 R | central density, largest change | energy drift over −W₀ |\n|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for across in [20, 40 / scale] {
        match verification::polytrope(across, 0, 10.0) {
            Ok(r) => {
                ok &= r.max_speed < 0.01;
                writeln!(
                    md,
                    "| {across} | {} | {:.2e} | {:.2e} | {:.1e} | {:.1e} |",
                    r.particles, r.max_speed, r.max_speed_inside, r.central_density_change, r.energy_drift
                )?;
            }
            Err(e) => {
                ok = false;
                writeln!(md, "| {across} | failed: {} | | | | |", e.to_string().replace('|', "/"))?;
            }
        }
    }
    writeln!(md, "\nTarget: {}\n", pass(ok))?;
    Ok(())
}

/// The planetary issue's runs: the Earth at rest, the global impact's first arrivals,
/// the local impact's crater. A quick run does the Earth for half an hour only and
/// leaves out the two impacts (some 10 minutes each).
fn planetary(md: &mut String, out: &Path, scale: usize) -> Result<()> {
    let hours = if scale == 1 { 3.0 } else { 0.5 };
    let text = include_str!("../../../scenarios/examples/earth_at_rest.toml");
    writeln!(md, "## The undisturbed Earth (`scenarios/examples/earth_at_rest.toml`: PREM on the Murnaghan EOS, rings 100 km apart, monopole self-gravity; {hours} h)\n\nTarget (the planetary issue): speeds below 1 % of the local sound speed and the central density within 0.5 % over 3 hours.\n\n| time, s | largest speed / c | within 0.9 R | central density change |\n|---:|---:|---:|---:|")?;
    match verification::earth_at_rest(text, "earth_at_rest.toml", 3600.0 * hours, 1800.0) {
        Ok(r) => {
            for &(t, all, inside, central) in &r.samples {
                writeln!(md, "| {t:.0} | {all:.2e} | {inside:.2e} | {central:.1e} |")?;
            }
            let ok = r.samples.iter().all(|s| s.1 < 0.01 && s.3.abs() < 0.005) && hours >= 3.0;
            writeln!(
                md,
                "\n{} particles; energy drift {:.1e} of the total. Target: {}\n",
                r.particles,
                r.energy_drift,
                pass(ok)
            )?;
        }
        Err(e) => writeln!(md, "\nfailed: {e}\n")?,
    }
    if scale > 1 {
        return Ok(());
    }
    let impact = include_str!("../../../scenarios/gallery/earth_impact.toml");
    writeln!(md, "## Seismology: the 55 km asteroid's wave at the Earth's surface (`scenarios/gallery/earth_impact.toml`)\n\nFirst arrivals: a station's radial velocity departs by 0.05 m/s from its undisturbed twin's (the Earth alone, run beside it); times from contact. Rays: through the Murnaghan EOS's bulk sound speed at rest, `hefp_core::rays`. PREM: TauP's P/PKIKP (`crates/core/data/travel_times.csv`). Target: the run within 3 % of the rays.\n\n| Δ, ° | run, s | rays (bulk sound), s | run / rays − 1 | PREM phase | PREM, s | run / PREM − 1 | peak departure, m/s |\n|---:|---:|---:|---:|---|---:|---:|---:|")?;
    match verification::seismology(impact, "earth_impact.toml", 0.05) {
        Ok(r) => {
            let mut ok = true;
            for a in &r.arrivals {
                let cell = |v: Option<f64>| v.map_or("—".to_string(), |v| format!("{v:.0}"));
                let ratio = |a: Option<f64>, b: Option<f64>| match (a, b) {
                    (Some(a), Some(b)) => format!("{:+.1} %", 100.0 * (a / b - 1.0)),
                    _ => "—".into(),
                };
                if let (Some(t), Some(b)) = (a.simulated, a.bulk_sound) {
                    ok &= (t / b - 1.0).abs() <= 0.03;
                }
                let (phase, prem) = a.prem.clone().map_or(("—".to_string(), None), |(p, t)| (p, Some(t)));
                writeln!(
                    md,
                    "| {:.0} | {} | {} | {} | {phase} | {} | {} | {:.0} |",
                    a.distance_deg,
                    cell(a.simulated),
                    cell(a.bulk_sound),
                    ratio(a.simulated, a.bulk_sound),
                    cell(prem),
                    ratio(a.simulated, prem),
                    a.peak
                )?;
            }
            seismology_charts(out, &r)?;
            writeln!(md, "\n![first arrivals](seismology_first_arrivals.png)\n![record section](seismology_record_section.png)\n")?;
            writeln!(md, "\n{} particles, {} s. Energy (kinetic + internal + gravitational) changed by {:.1e} of the impactor's kinetic energy ({:.1e} of the total); the twin's largest speed {:.2e} of its sound speed. Target (where both exist): {}\n", r.particles, r.end_time, r.energy_change_over_impact, r.energy_change_over_total, r.twin_max_speed, pass(ok))?;
        }
        Err(e) => writeln!(md, "\nfailed: {e}\n")?,
    }
    let local = include_str!("../../../scenarios/gallery/asteroid_ocean.toml");
    writeln!(md, "## Transient crater of the 10 km asteroid into a 4 km ocean (`scenarios/gallery/asteroid_ocean.toml`)\n\nThe crater in the rock at the sea floor's level (−4 km), traced every 5 s; π-scaling (`shared/data/experiments.md`): 71 km in rock, 117 km in water. Target: within ±30 % of the rock's.\n\n| time, s | diameter, km | depth, km | volume, km³ |\n|---:|---:|---:|---:|")?;
    match verification::crater(local, "asteroid_ocean.toml", &["crust", "mantle"], -4000.0, 5.0) {
        Ok(r) => {
            for s in &r.samples {
                writeln!(
                    md,
                    "| {:.0} | {:.1} | {:.1} | {:.0} |",
                    s.time,
                    2e-3 * s.radius,
                    1e-3 * s.depth,
                    1e-9 * s.volume
                )?;
            }
            let d = 2e-3 * r.transient.radius;
            let ok = (d / 71.0 - 1.0).abs() <= 0.3;
            writeln!(md, "\nTransient crater (largest volume): {d:.1} km across at {:.0} s (π-scaling: 71 km, formation about 48 s, in rock). Energy changed by {:.1e} of the impactor's. Target: {}\n\nPeak pressure on the axis against depth below the sea floor:\n\n| depth, km | peak pressure, GPa |\n|---:|---:|", r.transient.time, r.energy_change_over_impact, pass(ok))?;
            for (depth, p) in r.peak_pressure.iter().step_by(2).take(20) {
                writeln!(md, "| {:.1} | {:.1} |", 1e-3 * depth, 1e-9 * p)?;
            }
            writeln!(md, "\nThe planar impedance match at contact gives about 260 GPa for rock on water (`shared/data/experiments.md`).\n")?;
        }
        Err(e) => writeln!(md, "\nfailed: {e}\n")?,
    }
    Ok(())
}

/// The gallery's long rod against Tate–Alekseevskii.
fn long_rod(md: &mut String, out: &Path, scale: usize) -> Result<()> {
    let spacing = 0.0005 * scale as f64;
    let r = ordnance::long_rod(ordnance::LONG_ROD, "0.0005", spacing)?;
    writeln!(md, "## Long rod: tungsten, L/D = 10 (60 × 6 mm), at 1.5 km/s into 4340 steel (`scenarios/gallery/long_rod.toml`, {:.1} mm spacing)\n\nCrater depth: the plate's face less the lowest rod particle. Tate–Alekseevskii with the run's own materials: rod strength Y_p = {:.2} GPa (tungsten's Y_max), target resistance R_t = {:.2} GPa (Tate's formula from 4340's Y_max and Young's modulus). {} particles at the end, {} steps, energy drift {:.1e}.\n\n| time after impact, µs | depth, mm | Tate–Alekseevskii, mm | difference | rod length, mm | rod's rear speed, m/s |\n|---:|---:|---:|---:|---:|---:|",
        1e3 * spacing, 1e-9 * r.rod_strength, 1e-9 * r.target_resistance, r.particles, r.steps, r.energy_drift)?;
    for &(t, d, l, v) in r.history.iter().filter(|h| (1e6 * h.0).round() as i64 % 10 == 0) {
        let m = ordnance::model_depth(&r.model, t);
        writeln!(
            md,
            "| {:.0} | {:.1} | {:.1} | {:+.1} % | {:.1} | {v:.0} |",
            1e6 * t,
            1e3 * d,
            1e3 * m,
            100.0 * (d / m - 1.0),
            1e3 * l
        )?;
    }
    let (t, d): (Vec<f64>, Vec<f64>) = r.history.iter().map(|h| (1e6 * h.0, 1e3 * h.1)).unzip();
    let (mt, mp): (Vec<f64>, Vec<f64>) = r.model.iter().map(|s| (1e6 * s.time, 1e3 * s.depth)).unzip();
    chart(
        &out.join("long_rod.png"),
        "Long rod, W L/D 10 at 1.5 km/s into 4340 steel: crater depth",
        "time after impact [µs]",
        "depth [mm]",
        &[
            lineplot::Series { label: "hefp", x: &t, y: &d, style: lineplot::SeriesStyle::Points },
            lineplot::Series { label: "Tate–Alekseevskii", x: &mt, y: &mp, style: lineplot::SeriesStyle::Line },
        ],
    )?;
    let (depth, model) = r.final_depths();
    writeln!(md, "\n![long rod](long_rod.png)\n\nFinal depth {:.1} mm against Tate–Alekseevskii's {:.1} mm ({:+.1} %); the model is a comparison, not a target.\n", 1e3 * depth, 1e3 * model, 100.0 * (depth / model - 1.0))?;
    Ok(())
}

/// The gallery's shaped charge: tip velocity, PER from the simulated collapse, and
/// penetration against the hydrodynamic theory.
fn shaped_charge(md: &mut String, out: &Path) -> Result<()> {
    let r = ordnance::shaped_charge(ordnance::SHAPED_CHARGE)?;
    writeln!(md, "## Shaped charge: 81 mm-class, Comp B, 42° copper cone, aluminium case, 4340 steel plate at one charge diameter (`scenarios/gallery/shaped_charge.toml`)\n\n{} particles at the end ({} inserted), {} steps; energy drift {:.1e}, of which the gas floor added {:.1e} of the initial energy.\n",
        r.particles, r.inserted, r.steps, r.energy_drift, r.floor_fraction)?;
    match r.impact {
        Some((t, v, l)) => writeln!(md, "Jet tip when it strikes the plate ({:.1} µs): **{v:.0} m/s**; jet (liner faster than 2 km/s) {:.0} mm long then.", 1e6 * t, 1e3 * l)?,
        None => writeln!(md, "The jet has not reached the plate by the end of the run.")?,
    }
    writeln!(md, "Fastest liner particle over the run: {:.0} m/s (one particle at one sample; the tip's speed in free flight, below, is what is measured).\n\nPER at each station of the cone, from the simulated collapse velocity V0 and deflection δ (read as each particle passes three quarters of its initial radius: accelerated, not yet turned by the collision), in its steady form β = α + 2δ (α = {:.1}°):\n\n| station (apex 0, base 1) | V0, m/s | δ, ° | PER jet, m/s | PER slug, m/s | fastest simulated at impact, m/s |\n|---:|---:|---:|---:|---:|---:|",
        r.fastest_jet, r.half_angle.to_degrees())?;
    for s in &r.stations {
        writeln!(
            md,
            "| {:.2} | {:.0} | {:.1} | {:.0} | {:.0} | {:.0} |",
            s.position,
            s.collapse_velocity,
            s.deflection.to_degrees(),
            s.per_jet,
            s.per_slug,
            s.fastest
        )?;
    }
    let per_tip = r.stations.iter().map(|s| s.per_jet).fold(f64::MIN, f64::max);
    let (simulated, what) =
        r.tip_speed.map_or((r.fastest_jet, "fastest liner particle"), |v| (v, "tip in free flight"));
    writeln!(md, "\nPER's fastest jet {per_tip:.0} m/s against the simulated {what}'s {:.0} m/s ({:+.1} %).\n\n| time, µs | tip height, mm | tip speed, m/s | fastest, m/s | jet length, mm | depth, mm | ℓ √(ρ_jet/ρ_t), mm |\n|---:|---:|---:|---:|---:|---:|---:|",
        simulated, 100.0 * (simulated / per_tip - 1.0))?;
    for h in r.history.iter().filter(|h| (2e6 * h.0).round() as i64 % 4 == 0) {
        writeln!(
            md,
            "| {:.0} | {:.1} | {:.0} | {:.0} | {:.1} | {:.1} | {:.1} |",
            1e6 * h.0,
            1e3 * h.1,
            h.2,
            h.6,
            1e3 * h.3,
            1e3 * h.4,
            1e3 * h.5
        )?;
    }
    if let Some((ta, ..)) = r.impact {
        let after: Vec<_> = r.history.iter().filter(|h| h.0 >= ta).collect();
        let t: Vec<f64> = after.iter().map(|h| 1e6 * h.0).collect();
        let depth: Vec<f64> = after.iter().map(|h| 1e3 * h.4).collect();
        let hydro: Vec<f64> = after.iter().map(|h| 1e3 * h.5).collect();
        chart(
            &out.join("shaped_charge_penetration.png"),
            "Shaped charge: depth into the steel plate",
            "time [µs]",
            "depth [mm]",
            &[
                lineplot::Series { label: "hefp", x: &t, y: &depth, style: lineplot::SeriesStyle::Points },
                lineplot::Series {
                    label: "hydrodynamic, jet consumed",
                    x: &t,
                    y: &hydro,
                    style: lineplot::SeriesStyle::Line,
                },
            ],
        )?;
        writeln!(md, "\n![penetration](shaped_charge_penetration.png)")?;
    }
    match r.tip_speed {
        Some(v) => writeln!(
            md,
            "\nThe tip's speed in free flight, from its height {:.0} µs apart before it strikes (as flash radiographs read it): **{v:.0} m/s**. Target (the BRL 81 mm charge with Comp B): 7700–8300 m/s: {}\n",
            1e6 * ordnance::TIP_WINDOW,
            pass((7700.0..=8300.0).contains(&v))
        )?,
        None => writeln!(md, "\nThe run is too short to read the tip's speed in free flight. Target 7700–8300 m/s: {}\n", pass(false))?,
    }
    Ok(())
}

/// The gallery's EFP: speed and L/D through the forming.
fn efp(md: &mut String, out: &Path) -> Result<()> {
    let r = ordnance::efp(ordnance::EFP)?;
    writeln!(md, "## Explosively formed projectile: 80 mm Octol charge, 3 mm copper dish (`scenarios/gallery/efp.toml`)\n\n{} particles at the end, {} steps; energy drift {:.1e}, of which the gas floor added {:.1e} of the initial energy. Speed: the liner's mass-mean axial speed; length and diameter between the 2 % and 98 % mass quantiles.\n\n| time, µs | speed, m/s | length, mm | diameter, mm | L/D |\n|---:|---:|---:|---:|---:|",
        r.particles, r.steps, r.energy_drift, r.floor_fraction)?;
    for &(t, v, l, d) in &r.history {
        writeln!(md, "| {:.0} | {v:.0} | {:.1} | {:.1} | {:.2} |", 1e6 * t, 1e3 * l, 1e3 * d, l / d)?;
    }
    let (t, v): (Vec<f64>, Vec<f64>) = r.history.iter().map(|h| (1e6 * h.0, h.1)).unzip();
    chart(
        &out.join("efp_speed.png"),
        "EFP: the liner's mean speed",
        "time [µs]",
        "speed [m/s]",
        &[lineplot::Series { label: "hefp", x: &t, y: &v, style: lineplot::SeriesStyle::Points }],
    )?;
    let &(_, v, l, d) = r.history.last().ok_or_else(|| anyhow!("no EFP sample"))?;
    writeln!(md, "\n![EFP speed](efp_speed.png)\n\nAt the end: {v:.0} m/s, L/D {:.2}. Range for copper under Octol or LX-14 (shared/data/experiments.md, ranges only): 1700–2500 m/s: {}\n", l / d, pass((1700.0..=2500.0).contains(&v)))?;
    Ok(())
}

/// The seismology section's two pictures: first arrivals against distance beside the
/// rays and PREM, and the record section of the stations' seismograms.
pub fn seismology_charts(out: &Path, r: &verification::SeismologyResult) -> Result<()> {
    let pick = |f: &dyn Fn(&verification::Arrival) -> Option<f64>| -> (Vec<f64>, Vec<f64>) {
        r.arrivals.iter().filter_map(|a| f(a).map(|t| (a.distance_deg, t / 60.0))).unzip()
    };
    let (rx, ry) = pick(&|a| a.simulated);
    let (bx, by) = pick(&|a| a.bulk_sound);
    let (px, py) = pick(&|a| a.prem.as_ref().map(|p| p.1));
    chart(
        &out.join("seismology_first_arrivals.png"),
        "First arrivals of the 55 km impact's wave at the Earth's surface",
        "angular distance from the impact [°]",
        "first arrival after contact [min]",
        &[
            lineplot::Series { label: "PREM P / PKIKP (TauP)", x: &px, y: &py, style: lineplot::SeriesStyle::Line },
            lineplot::Series {
                label: "rays, the EOS's bulk sound",
                x: &bx,
                y: &by,
                style: lineplot::SeriesStyle::Points,
            },
            lineplot::Series { label: "hefp", x: &rx, y: &ry, style: lineplot::SeriesStyle::Points },
        ],
    )?;
    // The record section: each station's seismogram at its distance, scaled to
    // its own peak (4° of the axis).
    let traces: Vec<(Vec<f64>, Vec<f64>)> = r
        .arrivals
        .iter()
        .map(|a| {
            let scale = if a.peak > 0.0 { 4.0 / a.peak } else { 0.0 };
            a.seismogram.iter().map(|&(t, u)| (t / 60.0, a.distance_deg + scale * u)).unzip()
        })
        .collect();
    let mut section: Vec<lineplot::Series> =
        traces.iter().map(|(x, y)| lineplot::Series { label: "", x, y, style: lineplot::SeriesStyle::Line }).collect();
    let (ay, ax): (Vec<f64>, Vec<f64>) = rx.iter().zip(&ry).map(|(&d, &t)| (d, t)).unzip();
    section.push(lineplot::Series {
        label: "first arrival picked",
        x: &ax,
        y: &ay,
        style: lineplot::SeriesStyle::Points,
    });
    chart(
        &out.join("seismology_record_section.png"),
        "Radial ground velocity less the undisturbed Earth's, each trace scaled to its peak",
        "time after contact [min]",
        "angular distance [°]",
        &section,
    )?;
    Ok(())
}

/// The MHD issue's problems (ideal MHD): the fast wave, the pinch equilibria, the
/// implosion against the snowplow model.
fn mhd(md: &mut String, out: &Path, scale: usize) -> Result<()> {
    writeln!(md, "## Fast magnetosonic wave (planar, γ = 5/3, c = v_A = 1 m/s across B_z, λ = 1 m periodic, 2 periods)\n\nPhase speed from the zero crossings of the standing wave's amplitude; exact √(c² + v_A²). Frozen flux: the largest change of any particle's B/ρ (Φ/m in planar runs). Target: within 1 % at 32 particles per wavelength.\n\n| particles per wavelength | speed, m/s | exact | error | frozen flux |\n|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [16, 32, 64 / scale] {
        let r = crate::pinch::fast_wave(n)?;
        let err = r.speed / r.exact - 1.0;
        if n == 32 {
            ok &= err.abs() < 0.01 && r.frozen_flux < 1e-12;
        }
        writeln!(md, "| {n} | {:.5} | {:.5} | {:+.2} % | {:.1e} |", r.speed, r.exact, 100.0 * err, r.frozen_flux)?;
    }
    writeln!(md, "\nTarget: {}\n", pass(ok))?;
    writeln!(md, "## Z-pinch equilibria at rest (ρ0 = 1 kg/m³ on the axis, a = 2 mm, I = 1 MA, γ = 5/3; 4 rows periodic in z; 10 Alfvén transit times a/v_A = 44.8 ns, v_A from μ0 I/(4π a) and ρ0)\n\nThe free surface carries the field of the current inside it and, for Bennett's, a halo at the profile's edge pressure. Drift: the largest mass-weighted L1 departure of the density from the profile, sampled every transit time. Energy: kinetic + internal + magnetic − delivered, change over the initial. Target: drift below 1 %.\n\n| profile | out to | particles across a | particles | density drift | largest speed / v_A | energy change | flux change |\n|---|---:|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for (bennett, outer, ns) in
        [(true, 2.0, [10, 20, 40 / scale]), (true, 3.0, [20, 20, 20]), (false, 1.0, [10, 20, 40 / scale])]
    {
        let mut done = Vec::new();
        for n in ns {
            if done.contains(&n) {
                continue;
            }
            done.push(n);
            let name = if bennett { "Bennett" } else { "uniform current" };
            match crate::pinch::equilibrium(bennett, n, outer, 4, 10.0) {
                Ok(r) => {
                    if n == 20 {
                        ok &= r.density_drift < 0.01;
                    }
                    writeln!(
                        md,
                        "| {name} | {outer} a | {n} | {} | {:.2} % | {:.1e} | {:.1e} | {:.0e} |",
                        r.particles,
                        100.0 * r.density_drift,
                        r.max_speed,
                        r.energy_change,
                        r.flux_change
                    )?;
                }
                Err(e) => {
                    ok = false;
                    writeln!(md, "| {name} | {outer} a | {n} | failed: {} | | | | |", e.to_string().replace('|', "/"))?;
                }
            }
        }
    }
    writeln!(md, "\nTarget at 20 particles across a: {}\n", pass(ok))?;
    writeln!(md, "## Resistive diffusion of a line current (RZ, D = η/μ0 = 10 m²/s, I = 1 kA; from the exact profile at diffusion radius √(4Dt) = 2 mm to 4 mm; out to 16 mm, 4 rows periodic in z)\n\nExact: B = (μ0 I/(2π r)) (1 − exp(−r²/(4Dt))). L1: Σ V |B − B_exact| / Σ V |B_exact| inside 8 mm at the end. D Δt/h²: the largest diffusion number of the steps (an explicit scheme needs ≤ 1/4). Energy: kinetic + internal + magnetic − delivered, change over the Joule heat. Target: L1 within 2 %.\n\n| particles across 2 mm | particles | steps | D Δt/h² | L1(B) | energy change |\n|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [8, 16, 32 / scale] {
        let r = crate::pinch::diffusion(n)?;
        if n == 16 {
            ok &= r.l1 < 0.02;
        }
        writeln!(
            md,
            "| {n} | {} | {} | {:.2} | {:.2} % | {:.1e} |",
            r.particles,
            r.steps,
            r.diffusion_number,
            100.0 * r.l1,
            r.energy_change
        )?;
    }
    writeln!(md, "\nTarget at 16 across: {}\n", pass(ok))?;
    writeln!(md, "## The m = 0 (sausage) instability of a sharp-boundary pinch (a = 2 mm, ρ = 1 kg/m³, B_a = 100 T, field-free inside at p = B_a²/(2μ0); one wavelength periodic in z)\n\nThe incompressible eigenmode laid with surface amplitude 0.002 a at rest; γ from the least-squares slope of acosh(A/A0) against t for 1.2 < A/A0 < 30, A the outermost column's ripple. Exact: γ² = (v_A/a)² ka I1(ka)/I0(ka). Target: within 20 % at two wavelengths.\n\n| ka | particles across a | particles | γ, 1/s | exact | γ/γ_exact | A/A0 at γ_exact t = 3.5 |\n|---:|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for ka in [std::f64::consts::PI, 2.0 * std::f64::consts::PI] {
        for n in [10, 20, 40 / scale] {
            let r = crate::pinch::sausage(n, ka)?;
            if n == 20 {
                ok &= (r.growth / r.exact - 1.0).abs() < 0.2;
            }
            let last = r.samples.last().map_or(f64::NAN, |s| s.1);
            writeln!(
                md,
                "| {ka:.3} | {n} | {} | {:.4e} | {:.4e} | {:.3} | {last:.1} |",
                r.particles,
                r.growth,
                r.exact,
                r.growth / r.exact
            )?;
        }
    }
    writeln!(md, "\nTarget at 20 across: {}\n", pass(ok))?;
    writeln!(md, "## Heat conduction of a Gaussian pulse (planar, D = κ/(ρ c_v) = 10 m²/s, w = 1 mm to W = 3w in 0.2 µs, 100 steps; T0 = 300 K, A = 30 K)\n\nExact: T = T0 + A (w/W) exp(−x²/W²), W² = w² + 4Dt. L1: Σ V |T − T_exact| / Σ V |T_exact − T0| at the end. Energy: change of the total over the pulse's heat. The ions: the pulse in T_i alone, two temperatures, `ion_conduction` (ions of 10⁻¹⁵ kg exchange nothing with the electrons in the time). Target: within 1 % (the test suite's bound at 16 across).\n\n| carrier | particles across w | D Δt/h² | L1(T) | energy change |\n|---|---:|---:|---:|---:|")?;
    let mut ok = true;
    for (n, ions) in [(8, false), (16, false), (32 / scale, false), (16, true)] {
        let r = crate::pinch::conduction(n, ions)?;
        if n == 16 {
            ok &= r.l1 < 0.01;
        }
        let carrier = if ions { "ions" } else { "gas" };
        writeln!(
            md,
            "| {carrier} | {n} | {:.2} | {:.2} % | {:.1e} |",
            r.diffusion_number,
            100.0 * r.l1,
            r.energy_change
        )?;
    }
    writeln!(md, "\nTarget at 16 across: {}\n", pass(ok))?;
    writeln!(md, "## Heat conduction to walls at a temperature (the electrodes at T0; planar slab 10 mm between walls at 300 K, 330 K at the start, D = 10 m²/s, to D t/L² = 0.05 in 100 steps)\n\nExact: the Fourier series of the slab with its faces held. L1: Σ V |T − T_exact| / Σ V |T_exact − T_w| at the end. Energy: change of the balance (internal less what the walls took) over the heat they took. Target: within 1 % at 16 across (the test suite's bound).\n\n| particles across | L1(T) | heat the walls took / excess | energy change |\n|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [8, 16, 32 / scale] {
        let r = crate::pinch::wall_cooling(n)?;
        if n == 16 {
            ok &= r.l1 < 0.01;
        }
        writeln!(md, "| {n} | {:.2} % | {:.3} | {:.1e} |", 100.0 * r.l1, r.lost, r.energy_change)?;
    }
    writeln!(md, "\nTarget at 16 across: {}\n", pass(ok))?;
    writeln!(md, "## The Biermann battery (planar neon box 1 cm between walls, ρ = 0.01 (1 + x/L) kg/m³, T_e = T_i = 100 (1 + y/L) eV, Z = 1, 20 ns)\n\nExact while the gas stays put: B_z = −k T0 t/(e L² (1 + x/L)), from none. Error: the largest |B/B_exact − 1| between 0.2 L and 0.8 L both ways (the walls' disturbance reaches 0.08 L). Energy: the total's change over the field's energy. Target: within 1 % at 40 across (the test suite's bound).\n\n| particles across | steps | worst B/B_exact − 1 | mean B, T | energy change |\n|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [10, 20, 40] {
        let r = crate::pinch::battery(n)?;
        if n == 40 {
            ok &= r.worst < 0.01;
        }
        writeln!(md, "| {n} | {} | {:.2} % | {:.4e} | {:.1e} |", r.steps, 100.0 * r.worst, r.field, r.energy_change)?;
    }
    writeln!(md, "\nTarget at 40 across: {}\n", pass(ok))?;
    writeln!(md, "## The Nernst effect (planar neon 1 cm between walls, n_e = 10²⁴ m⁻³, T_e = T_i = 100 (1 + x/L) eV, B = 1 mT, Z = 1, 10 ns)\n\nThe field moves to the colder side at v_N = g ∂T/∂x, g = (k/e) β∧/|B|: ∂B/∂t = ∂(a B)/∂x, a = g ∂T/∂x, exact along the characteristics (RK4 back from each particle). Error: Σ |B − B_exact| / Σ |B_exact − B0| between 0.2 L and 0.7 L, B0 each particle's field in the run without the terms. Energy: the total's change less that run's, over the field's energy. Target: within 1 % at 40 across (the test suite's bound).\n\n| particles across | steps | most sub-steps | exact growth | L1 of the growth | energy change |\n|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [20, 40, 80] {
        let r = crate::pinch::nernst(n)?;
        if n == 40 {
            ok &= r.l1 < 0.01;
        }
        writeln!(
            md,
            "| {n} | {} | {} | {:.2} % | {:.3} % | {:.1e} |",
            r.steps,
            r.substeps,
            100.0 * r.growth,
            100.0 * r.l1,
            r.energy_change
        )?;
    }
    writeln!(md, "\nTarget at 40 across: {}\n", pass(ok))?;
    writeln!(md, "## The thermoelectric heating (planar neon square 1 cm, walls in x, periodic in y, n_e = 10²⁴ m⁻³, B = 50 mT x/L, T_e = T_i = 100 (1 + ½ sin 2πy/L) eV, Z = 1, 10 ps)\n\nThe electrons gain Q = −∇·h∧ + j·E'' = (k T B1/(e μ0 L)) (∂(s β∧)/∂x − ∂β⊥/∂y); the field changes at (k/e) [∂(s β∧ ∂T/∂y)/∂y + (∂β⊥/∂x)(∂T/∂y)], both by central differences of Braginskii's coefficients. Measured: each particle's internal energy and field less the run's without the terms. Errors: L1 over 0.2 L < x < 0.8 L. Energy: the total's change less that run's, over Σ V |Q| t. Target: both within 2 % at 40 across (the test suite's bounds).\n\n| particles across | peak Q, W/m³ | L1 of Q | L1 of ∂B/∂t | energy change |\n|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [20, 40, 80] {
        let r = crate::pinch::thermoelectric_heat(n)?;
        if n == 40 {
            ok &= r.l1 < 0.02 && r.field_l1 < 0.02;
        }
        writeln!(
            md,
            "| {n} | {:.3e} | {:.2} % | {:.2} % | {:.1e} |",
            r.peak,
            100.0 * r.l1,
            100.0 * r.field_l1,
            r.energy_change
        )?;
    }
    writeln!(md, "\nTarget at 40 across: {}\n", pass(ok))?;
    writeln!(md, "## Radiation and matter coming to equilibrium (uniform gas at rest, ρ = 0.01 kg/m³, c_v = 10⁵ J/(kg K), T = 10⁶ K and no radiation at the start, l_P = 100 m; 0.5 µs in 100 steps)\n\nAgainst the ODE ρ c_v dT/dt = −(c/l_P)(a T⁴ − U) = −dU/dt by RK4, sampled every 50 ns. Target: T and U within 1 % at every sample (the test suite's bound at 1 mm).\n\n| spacing, mm | steps | worst T/T_ode − 1 | worst U/U_ode − 1 | T, U at 0.5 µs | energy change |\n|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for spacing in [1e-3, 0.5e-3] {
        let r = crate::pinch::radiation_exchange(spacing)?;
        ok &= r.worst_temperature < 0.01 && r.worst_radiation < 0.01;
        let (_, t, u, _, _) = r.samples.last().copied().unwrap_or_default();
        writeln!(
            md,
            "| {} | {} | {:.3} % | {:.3} % | {t:.4e} K, {u:.4e} J/m³ | {:.1e} |",
            spacing * 1e3,
            r.steps,
            100.0 * r.worst_temperature,
            100.0 * r.worst_radiation,
            r.energy_change
        )?;
    }
    writeln!(md, "\nTarget: {}\n", pass(ok))?;
    writeln!(md, "## The surface loss (88) of a thick slab (10 mm of gas at 10⁵ K between free surfaces, ρ = 1 kg/m³, c_v = 1000 J/(kg K), γ = 1.001, l_P = 1 nm, l_R = 1000 km; 100 ns in 100 steps)\n\nAgainst d/dt [L (ρ c_v T + a T⁴)] = −4 σ T⁴ (2 σ T⁴ = c U/2 through each face) by RK4. Energy: the change of the balance (the energy less what left) over what left. Target: the slab's energy within 1 % at every sample, at 10 across (the test suite's bound).\n\n| particles across | worst E/E_ode − 1 | fraction lost | energy change |\n|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [10, 20, 40] {
        let r = crate::pinch::surface_loss(n)?;
        if n == 10 {
            ok &= r.worst < 0.01;
        }
        writeln!(md, "| {n} | {:.3} % | {:.3} | {:.1e} |", 100.0 * r.worst, r.lost, r.energy_change)?;
    }
    writeln!(md, "\nTarget at 10 across: {}\n", pass(ok))?;
    writeln!(md, "## Zel'dovich's radiative heat wave (thick gas, κ = 16 σ l_R T³/3, l_R = 10 µm; ρ = 100 kg/m³, c_v = 10⁷ J/(kg K); centre 10⁷ K, front from 2 mm to 3 mm over a background at 10⁵ K; walls at 0 and 6 mm; 200 steps)\n\nAgainst Barenblatt's exact solution T = τ^(−1/5) (C − (3/40) x² τ^(−2/5))^(1/3), τ = κ0 t/(4 ρ c_v). L1: Σ V |T − T_exact| / Σ V (T_exact − T_bg). Front: where T passes T_bg + 10 % of the centre's rise. Target: L1 within 3 % and the front within 2 % at 30 across (the test suite's bounds).\n\n| particles across 6 mm | L1(T) | front / exact | energy change |\n|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [30, 60, 120 / scale] {
        let r = crate::pinch::heat_wave(n)?;
        if n == 30 {
            ok &= r.l1 < 0.03 && (r.front_ratio - 1.0).abs() < 0.02;
        }
        writeln!(md, "| {n} | {:.2} % | {:.4} | {:.1e} |", 100.0 * r.l1, r.front_ratio, r.energy_change)?;
    }
    writeln!(md, "\nTarget at 30 across: {}\n", pass(ok))?;
    writeln!(md, "## The Hall drift (RZ column R = 1 cm inside a wall, periodic over 1 cm, n_e = 10²⁴ m⁻³, B = (r/R)(1 + ½ sin kz) T; 10 ns)\n\nExact for a uniform density: ∂B/∂t = (1/(e n_e μ0 r)) ∂(B²)/∂z. Measured: each particle's field less the run's without the term, over the time; L1 over r < 0.7 R. Energy: the balance's change less that run's, over the field's energy. Target: within 2 % at 40 across (the test suite's bound).\n\n| particles across R | sub-steps | L1 of ∂B/∂t | energy change |\n|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [10, 20, 40] {
        let r = crate::pinch::hall_drift(n)?;
        if n == 40 {
            ok &= r.l1 < 0.02;
        }
        writeln!(md, "| {n} | {} | {:.2} % | {:.1e} |", r.substeps, 100.0 * r.l1, r.energy_change)?;
    }
    writeln!(md, "\nTarget at 40 across: {}\n", pass(ok))?;
    writeln!(md, "## The Hall term across a density gradient (planar, walls at 0 and L = 1 cm, periodic in y, n_e = 10²⁴ (1 + x/L) m⁻³, B = (1 + ½ sin 2πy/L) T; 10 ns)\n\nExact: ∂B/∂t = [∇(1/(e n_e)) × ∇(B²/2μ0)]_z. L1 over 0.2 L < x < 0.8 L. Target: within 2 % at 40 across (the test suite's bound).\n\n| particles across L | L1 of ∂B/∂t | energy change |\n|---:|---:|---:|")?;
    let ok = l1_rows(md, 40, 0.02, 2, |n| crate::pinch::hall_gradient(n).map(|r| (r.l1, r.energy_change)))?;
    writeln!(md, "\nTarget at 40 across: {}\n", pass(ok))?;
    writeln!(md, "## The ions' viscosity damping a shear, a compression and a radial mode (μ = 1 Pa s, ρ = 1 kg/m³; to e^(−½) in 100 steps)\n\nShear: planar v_y = V sin(kx), periodic; RZ v_z = V J0(kr) inside a wall at kR = 3.8317; exact exp(−ν k² t). Compression (the compressive part (μ/3)∇(∇·w) too, at 1 Pa): planar v_x = V sin(kx); RZ v_z = V sin(kz) in the same column; exact exp(−(4/3) ν k² t). Radial (RZ, at 1 Pa): u = V J1(kr) in the column, kR = 3.8317 where J1 = 0 (the wall's normal stress, the hoop terms); exact exp(−(4/3) ν k² t). Measured: the projection on the mode over that of the run without the viscosity. Target: within 1 % at 20 across (the test suite's bound).\n\n| mode | geometry | particles across | amplitude / exact − 1 | energy change |\n|---|---|---:|---:|---:|")?;
    let mut ok = true;
    use crate::pinch::ViscousMode::{Compression, Radial, Shear};
    for mode in [Shear, Compression, Radial] {
        for rz in [false, true].into_iter().filter(|&rz| rz || mode != Radial) {
            for n in [10, 20, 40] {
                let r = crate::pinch::viscous_decay(n, rz, mode, 100)?;
                if n == 20 {
                    ok &= (r.ratio / r.exact - 1.0).abs() < 0.01;
                }
                let name = if rz { "RZ" } else { "planar" };
                writeln!(
                    md,
                    "| {} | {name} | {n} | {:+.2} % | {:.1e} |",
                    match mode {
                        Shear => "shear",
                        Compression => "compression",
                        Radial => "radial",
                    },
                    100.0 * (r.ratio / r.exact - 1.0),
                    r.energy_change
                )?;
            }
        }
    }
    writeln!(md, "\nTarget at 20 across: {}\n", pass(ok))?;
    writeln!(md, "## The ions' viscosity on a radial flow in RZ (u = α r², V = 1 m/s at R = 1 cm, inside a wall; one step of 10⁻² h²ρ/μ)\n\nExact: the uniform acceleration 4μα/ρ (the Laplacian's 3μα and the compressive part's μα, through their hoop terms). L1 over 0.2 R < r < 0.6 R. Target: within 1 % at 20 across (the test suite's bound).\n\n| particles across R | L1 of the acceleration | energy change |\n|---:|---:|---:|")?;
    let ok = l1_rows(md, 20, 0.01, 3, |n| crate::pinch::radial_viscosity(n).map(|r| (r.l1, r.energy_change)))?;
    writeln!(md, "\nTarget at 20 across: {}\n", pass(ok))?;
    writeln!(md, "## Two-temperature relaxation (neon, ρ = 0.1 kg/m³, Z = 8, T_e = 100 eV and T_i = 10 eV at the start, at rest; 3 ns)\n\nAgainst the exchange ODE by RK4 in 10⁵ steps. Stiffness: the largest (1 + Z) ν Δt of the steps. Target: within 0.5 % (the test suite's bound).\n\n| spacing, µm | steps | (1 + Z) ν Δt | worst |T/T_ode − 1| | T_e, T_i at 3 ns, eV | energy change |\n|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for spacing in [25e-6, 50e-6, 200e-6] {
        let r = crate::pinch::relaxation(spacing)?;
        ok &= r.worst < 5e-3;
        let (_, te, ti, _, _) = r.samples.last().copied().unwrap_or_default();
        let ev = hefp_core::resistivity::KELVIN_PER_EV;
        writeln!(
            md,
            "| {:.0} | {} | {:.2} | {:.1e} | {:.2}, {:.2} | {:.0e} |",
            spacing * 1e6,
            r.steps,
            r.stiffness,
            r.worst,
            te / ev,
            ti / ev,
            r.energy_change
        )?;
    }
    writeln!(md, "\nTarget: {}\n", pass(ok))?;
    writeln!(md, "## The Z-pinch Noh problem (Velikovich et al. 2012; γ = 5/3, ρ = ρ_R (r/R)², B_φ = B_R r/R, v_A = V_s = 10 km/s, V0 = 5.33 V_s; R = 0.1 m, to t = R/(8 V_s); 4 rows periodic in z)\n\nAgainst the self-similar solution (`hefp_exact::magnetised_noh`). Shock speed: the slope of the shock's radius (where the ring pressure passes half the exact post-shock pressure) over ten samples from t/3. Density: the shocked gas's mean between 0.7 and 0.9 of the exact shock radius over the exact mean there, at the end. Energy: change of the balance over the energy at the start. Target: both within 3 % (the test suite's bound at 160 across R).\n\n| particles across R | particles | steps | shock speed / exact − 1 | shocked density / exact − 1 | energy change |\n|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for n in [80, 160, 320 / scale] {
        let r = crate::pinch::magnetised_noh(n)?;
        let speed = r.shock_speed / r.shock_speed_exact - 1.0;
        if n == 160 {
            ok &= speed.abs() < 0.03 && (r.compression - 1.0).abs() < 0.03;
        }
        writeln!(
            md,
            "| {n} | {} | {} | {:+.2} % | {:+.2} % | {:.1e} |",
            r.particles,
            r.steps,
            100.0 * speed,
            100.0 * (r.compression - 1.0),
            r.energy_change
        )?;
    }
    writeln!(md, "\nTarget at 160 across: {}\n", pass(ok))?;
    writeln!(md, "## Ionisation of neon (average ion, ρ = 0.1 kg/m³, z = 0.1 and T_e = T_i = 300 eV at the start, at rest; 40 ns; two temperatures)\n\nAgainst the ODE of (z, e_e) with the electron–ion exchange by RK4 at 2 × 10⁷ steps per µs; the end against the equilibrium the energy allows (one temperature, zero rate). Target: within 1 % of the ODE at 25 µm (the test suite's bound); coarser, with longer steps, the exchange's split from the ionisation shows.\n\n| spacing, µm | steps | worst z/z_ode − 1 | worst T_e/T_e,ode − 1 | z, T_e at 40 ns (eV) | equilibrium z, T (eV) | energy change |\n|---:|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    for spacing in [25e-6, 100e-6] {
        let r = crate::pinch::ionisation_box(spacing)?;
        if spacing == 25e-6 {
            ok &= r.worst_charge < 0.01 && r.worst_temperature < 0.01;
        }
        let (_, z, te, _, _, _) = r.samples.last().copied().unwrap_or_default();
        let ev = hefp_core::resistivity::KELVIN_PER_EV;
        writeln!(
            md,
            "| {:.0} | {} | {:.1e} | {:.1e} | {z:.3}, {:.2} | {:.3}, {:.2} | {:.0e} |",
            spacing * 1e6,
            r.steps,
            r.worst_charge,
            r.worst_temperature,
            te / ev,
            r.equilibrium.0,
            r.equilibrium.1 / ev,
            r.energy_change
        )?;
    }
    writeln!(md, "\nTarget at 25 µm: {}\n", pass(ok))?;
    writeln!(md, "## Implosion of the seed's column without its neck against the snowplow model (R0 = 2.5 cm, ρ0 = 0.1 kg/m³, the seed's current; 4 rows periodic in z)\n\nRadius: the mass-weighted mean radius of the particles within a spacing of the outermost, plus half a spacing. Error: the largest |R/R_snowplow − 1| while the snowplow's sheet is beyond 0.1 R0 (1.01 µs). The snowplow's sheet holds all the gas it sweeps: γ = 5/3 shocks it only fourfold, and the thick shell's pressure slows it; γ = 1.01 (compression 201) is the snowplow's limit. The ionising neon has two temperatures and neon's ionisation from z0 = 0.1 (the electrons pay the ionisation energy); no resistivity. Stagnation: the run's smallest radius, before 1.05 µs. Mass radius: the radius of 90 % of the mass, against the sheet from when it is inside √0.9 R0 to 0.1 R0. Target (the seed's gas, γ = 5/3 with or without ionisation): within 15 % until stagnation.\n\n| gas | particles across R0 | error until 0.1 R0 | error until 0.2 R0 | within 15 % until | stagnation: t, R | R/R_snowplow at 0.5 µs | mass radius's error until 0.1 R0 | energy balance over delivered |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|")?;
    let mut ok = true;
    let mut curves = Vec::new();
    for (gamma, ionising, label) in
        [(5.0 / 3.0, false, "γ = 5/3"), (5.0 / 3.0, true, "γ = 5/3, ionising neon"), (1.01, false, "γ = 1.01")]
    {
        for n in [50, 100 / scale] {
            let text = crate::pinch::column_text(n, 4, 1.05e-6, gamma, ionising);
            let r = crate::pinch::implosion(&text, "column.toml", 1.05e-6, 1e-8)?;
            let until = |fraction: f64| {
                r.trajectory
                    .iter()
                    .filter(|s| s.2 > fraction * 0.025)
                    .map(|s| (s.1 / s.2 - 1.0).abs())
                    .fold(0.0, f64::max)
            };
            let within = r.trajectory.iter().find(|s| (s.1 / s.2 - 1.0).abs() > 0.15).map_or(f64::NAN, |s| s.0);
            let smallest =
                r.trajectory.iter().copied().fold((f64::NAN, f64::INFINITY, 0.0), |a, s| if s.1 < a.1 { s } else { a });
            let mid = r.trajectory.iter().find(|s| (s.0 - 0.5e-6).abs() < 1e-12).map_or(f64::NAN, |s| s.1 / s.2);
            if gamma > 1.5 && n == 100 / scale {
                ok &= r.worst < 0.15;
            }
            writeln!(
                md,
                "| {label} | {n} | {:.1} % | {:.1} % | {} | {:.2} µs, {:.1} mm | {:.3} | {:.1} % | {:.1e} |",
                100.0 * r.worst,
                100.0 * until(0.2),
                if within.is_nan() { "the end".to_string() } else { format!("{:.2} µs", 1e6 * within) },
                1e6 * smallest.0,
                1e3 * smallest.1,
                mid,
                100.0 * r.mass_worst,
                r.energy_change
            )?;
            if n == 100 / scale {
                curves.push((label, r.trajectory));
            }
        }
    }
    writeln!(md, "\nTarget: {}\n", pass(ok))?;
    let to_us = |v: &[(f64, f64, f64)], k: usize| -> (Vec<f64>, Vec<f64>) {
        v.iter().map(|s| (1e6 * s.0, 1e3 * if k == 1 { s.1 } else { s.2 })).unzip()
    };
    let (sx, sy) = to_us(&curves[0].1, 2);
    let (ax, ay) = to_us(&curves[0].1, 1);
    let (bx, by) = to_us(&curves[1].1, 1);
    let (cx, cy) = to_us(&curves[2].1, 1);
    chart(
        &out.join("pinch_snowplow.png"),
        "pinch radius against the snowplow model (seed's current, R0 = 2.5 cm)",
        "t [µs]",
        "R [mm]",
        &[
            lineplot::Series { label: "snowplow", x: &sx, y: &sy, style: lineplot::SeriesStyle::Line },
            lineplot::Series { label: "hefp, γ = 5/3", x: &ax, y: &ay, style: lineplot::SeriesStyle::Points },
            lineplot::Series {
                label: "hefp, γ = 5/3, ionising neon",
                x: &bx,
                y: &by,
                style: lineplot::SeriesStyle::Points,
            },
            lineplot::Series { label: "hefp, γ = 1.01", x: &cx, y: &cy, style: lineplot::SeriesStyle::Points },
        ],
    )?;
    writeln!(md, "![pinch radius against the snowplow](pinch_snowplow.png)\n")?;
    Ok(())
}
