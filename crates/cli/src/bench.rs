//! `hefp bench`: particle-steps per second on the spherical Sedov problem (RZ), at
//! several particle counts and on 1 and 2 threads. Not a timed test: a measurement to
//! record in `docs/performance.md`.

use crate::verification;
use anyhow::{anyhow, Result};
use hefp_scenario::Scenario;
use std::time::Instant;

pub fn run(sizes: &[usize], steps: u64) -> Result<()> {
    let max_threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("| particles | threads | steps | wall s | particle-steps/s |");
    println!("|---:|---:|---:|---:|---:|");
    for &n in sizes {
        let across = ((n as f64).sqrt() / 1.2).round().max(10.0) as usize;
        let text = verification::sedov_text(true, across, false)?;
        for threads in [1, 2].into_iter().filter(|&t| t <= max_threads.max(2)) {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build()?;
            let (count, wall) = pool.install(|| -> Result<(usize, f64)> {
                let mut sim = Scenario::parse(&text, "sedov.toml")
                    .map_err(|e| anyhow!("{e}"))?
                    .build()
                    .map_err(|e| anyhow!("{e}"))?;
                for _ in 0..2 {
                    sim.step(1.0).map_err(|e| anyhow!("{e}"))?;
                }
                let t0 = Instant::now();
                for _ in 0..steps {
                    sim.step(1.0).map_err(|e| anyhow!("{e}"))?;
                }
                Ok((sim.particles.len(), t0.elapsed().as_secs_f64()))
            })?;
            println!("| {count} | {threads} | {steps} | {wall:.3} | {:.3e} |", count as f64 * steps as f64 / wall);
        }
    }
    Ok(())
}
