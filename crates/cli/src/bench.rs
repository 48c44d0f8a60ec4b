//! `hefp bench`: particle-steps per second at several particle counts and thread
//! counts, with the time per particle-step of each phase of the step
//! ([`hefp_core::simulation::PhaseTimes`]) and the memory the run held at its peak, per
//! particle. Problems: the spherical Sedov blast (gas dynamics, RZ), the cylindrical one
//! (planar) and the copper Taylor anvil (solids, RZ) at a finer lattice. Not a timed
//! test: a measurement to record in `docs/performance.md`.

use crate::verification;
use anyhow::{anyhow, bail, Result};
use hefp_core::simulation::{PhaseTimes, Simulation};
use hefp_scenario::Scenario;
use std::time::Instant;

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Problem {
    Sedov,
    SedovPlanar,
    Taylor,
}

/// The process's resident memory now and at its peak since the last [`reset_peak`]
/// (bytes), where Linux reports them.
fn resident() -> Option<(f64, f64)> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let field = |name: &str| -> Option<f64> {
        let line = status.lines().find(|l| l.starts_with(name))?;
        Some(1024.0 * line[name.len()..].trim().trim_end_matches("kB").trim().parse::<f64>().ok()?)
    };
    Some((field("VmRSS:")?, field("VmHWM:")?))
}

/// Starts a new peak of [`resident`] from the memory held now (Linux 4.0 and later).
fn reset_peak() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

/// The gallery's Taylor anvil with its lattice refined to about `n` particles.
fn taylor_text(n: usize) -> Result<String> {
    let old = "spacing = 0.0003175";
    let text = verification::TAYLOR_ANVIL;
    if !text.contains(old) {
        bail!("the Taylor anvil scenario no longer has `{old}`");
    }
    let spacing = (0.00381 * 0.0254 / n as f64).sqrt();
    Ok(text.replace(old, &format!("spacing = {spacing:e}")))
}

fn build(problem: Problem, n: usize) -> Result<Simulation> {
    let text = match problem {
        Problem::Sedov | Problem::SedovPlanar => {
            let across = ((n as f64).sqrt() / 1.2).round().max(10.0) as usize;
            verification::sedov_text(problem == Problem::Sedov, across, false)?
        }
        Problem::Taylor => taylor_text(n)?,
    };
    Scenario::parse(&text, "bench.toml").map_err(|e| anyhow!("{e}"))?.build().map_err(|e| anyhow!("{e}"))
}

pub fn run(problems: &[Problem], sizes: &[usize], threads: &[usize], steps: u64) -> Result<()> {
    let mut profiles = Vec::new();
    println!("| problem | particles | threads | steps | wall s | particle-steps/s | peak bytes per particle |");
    println!("|---|---:|---:|---:|---:|---:|---:|");
    for &problem in problems {
        for &n in sizes {
            for &t in threads {
                let pool = rayon::ThreadPoolBuilder::new().num_threads(t).build()?;
                reset_peak();
                // Only the process's first run: the allocator keeps the memory a run
                // frees, and later runs take it without the process growing.
                let before = resident().filter(|_| profiles.is_empty());
                let (count, wall, times) = pool.install(|| -> Result<(usize, f64, PhaseTimes)> {
                    let mut sim = build(problem, n)?;
                    for _ in 0..2 {
                        sim.step(1.0).map_err(|e| anyhow!("{e}"))?;
                    }
                    sim.times = PhaseTimes::default();
                    let t0 = Instant::now();
                    for _ in 0..steps {
                        sim.step(1.0).map_err(|e| anyhow!("{e}"))?;
                    }
                    Ok((sim.particles.len(), t0.elapsed().as_secs_f64(), sim.times))
                })?;
                let rate = count as f64 * steps as f64 / wall;
                // The peak over the set-up and the steps, less what the process held before.
                let bytes = before
                    .zip(resident())
                    .map_or("–".into(), |((base, _), (_, peak))| format!("{:.0}", (peak - base) / count as f64));
                println!("| {problem:?} | {count} | {t} | {steps} | {wall:.3} | {rate:.3e} | {bytes} |");
                profiles.push((problem, count, t, steps, times));
            }
        }
    }
    println!();
    println!("Peak bytes per particle: the first run's resident memory at its peak, less the process's before it.");
    println!();
    println!("Time per particle-step by phase (ns):");
    println!();
    println!(
        "| problem | particles | threads | neighbours | cells | eos | gradients | rates | integrate | upkeep | total |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (problem, count, threads, steps, t) in profiles {
        let ns = |s: f64| format!("{:.0}", 1e9 * s / (count as f64 * steps as f64));
        let cols = [t.neighbours, t.cells, t.eos, t.gradients, t.rates, t.integrate, t.upkeep, t.total()];
        println!("| {problem:?} | {count} | {threads} | {} |", cols.map(ns).join(" | "));
    }
    Ok(())
}
