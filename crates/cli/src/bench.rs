//! `hefp bench`: particle-steps per second at several particle counts and thread
//! counts, with the time per particle-step of each phase of the step
//! ([`hefp_core::simulation::PhaseTimes`]) and the memory the run held at its peak, per
//! particle. Problems: the spherical Sedov blast (gas dynamics, RZ), the cylindrical one
//! (planar) and the copper Taylor anvil (solids, RZ) at a finer lattice. Not a timed
//! test: a measurement to record in `docs/performance.md`.
//!
//! A shared machine's speed drifts by tens of per cent over minutes, more than a
//! second thread is meant to gain; so with `repeat` the thread counts are measured in
//! turn, again and again, and each speed-up is the ratio of two runs made one after the
//! other, reported as the median (and range) of those paired ratios.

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

/// One measurement: `steps` steps of `problem` at about `n` particles on `threads`
/// threads, after two steps to warm up. Returns the particle count, the wall time of
/// the measured steps (s), their phase times and, for the process's first measurement,
/// the peak memory it held per particle (bytes).
fn measure(
    problem: Problem,
    n: usize,
    threads: usize,
    steps: u64,
    first: bool,
) -> Result<(usize, f64, PhaseTimes, Option<f64>)> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build()?;
    reset_peak();
    // Only the process's first run: the allocator keeps the memory a run frees, and
    // later runs take it without the process growing.
    let before = resident().filter(|_| first);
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
    // The peak over the set-up and the steps, less what the process held before.
    let bytes = before.zip(resident()).map(|((base, _), (_, peak))| (peak - base) / count as f64);
    Ok((count, wall, times, bytes))
}

/// The median, smallest and largest of `ratios` (not empty).
fn spread(ratios: &[f64]) -> (f64, f64, f64) {
    let mut r = ratios.to_vec();
    r.sort_by(f64::total_cmp);
    let k = r.len() / 2;
    let median = if r.len() % 2 == 1 { r[k] } else { 0.5 * (r[k - 1] + r[k]) };
    (median, r[0], r[r.len() - 1])
}

pub fn run(problems: &[Problem], sizes: &[usize], threads: &[usize], steps: u64, repeat: usize) -> Result<()> {
    if repeat == 0 {
        bail!("--repeat must be at least 1");
    }
    let mut profiles = Vec::new();
    let mut speedups = Vec::new();
    let mut first = true;
    println!(
        "| problem | particles | threads | repeat | steps | wall s | particle-steps/s | peak bytes per particle |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|");
    for &problem in problems {
        for &n in sizes {
            // rates[k][r]: particle-steps/s on threads[k] in round r.
            let mut rates = vec![Vec::with_capacity(repeat); threads.len()];
            let mut summed = vec![PhaseTimes::default(); threads.len()];
            let mut count = 0;
            for r in 1..=repeat {
                for (k, &t) in threads.iter().enumerate() {
                    let (c, wall, times, bytes) = measure(problem, n, t, steps, first)?;
                    first = false;
                    count = c;
                    let rate = c as f64 * steps as f64 / wall;
                    let bytes = bytes.map_or("–".into(), |b| format!("{b:.0}"));
                    println!("| {problem:?} | {c} | {t} | {r} | {steps} | {wall:.3} | {rate:.3e} | {bytes} |");
                    rates[k].push(rate);
                    summed[k] = summed[k].plus(&times);
                }
            }
            for (k, &t) in threads.iter().enumerate() {
                profiles.push((problem, count, t, steps * repeat as u64, summed[k]));
                if k > 0 {
                    let ratios: Vec<f64> = rates[k].iter().zip(&rates[0]).map(|(a, b)| a / b).collect();
                    speedups.push((problem, count, t, spread(&ratios)));
                }
            }
        }
    }
    println!();
    println!("Peak bytes per particle: the first run's resident memory at its peak, less the process's before it.");
    if !speedups.is_empty() {
        println!();
        let plural = |n: usize, what: &str| format!("{n} {what}{}", if n == 1 { "" } else { "s" });
        println!(
            "Speed-up: each round's rate over the same round's on {}, {}:",
            plural(threads[0], "thread"),
            plural(repeat, "round")
        );
        println!();
        println!("| problem | particles | threads | median | least | most |");
        println!("|---|---:|---:|---:|---:|---:|");
        for (problem, count, t, (median, least, most)) in speedups {
            println!("| {problem:?} | {count} | {t} | {median:.2} | {least:.2} | {most:.2} |");
        }
    }
    println!();
    println!("Time per particle-step by phase (ns), over all rounds:");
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

#[cfg(test)]
mod tests {
    use super::spread;

    #[test]
    fn the_speed_up_is_the_median_of_the_paired_ratios() {
        assert_eq!(spread(&[1.9, 1.5, 1.8]), (1.8, 1.5, 1.9));
        assert_eq!(spread(&[2.0, 1.25, 1.75, 1.5]), (1.625, 1.25, 2.0));
        assert_eq!(spread(&[1.7]), (1.7, 1.7, 1.7));
    }
}
