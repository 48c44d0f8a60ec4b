//! The time step (spec §1.4): the smallest of every limit, each one reported.
//!
//! - Courant: `Δt ≤ C h_i / (c_i + w_i)`, with `w_i` the fastest approach of any of the
//!   particle's pairs (the signal speed of the pair viscosity);
//! - viscosity: `Δt ≤ h_i / (c_L c_i)` where the pair viscosity's linear coefficient
//!   `c_L` exceeds `1/C`: the viscosity's share of a face's state is a diffusion of the
//!   velocity with `ν = c_L c h/2` ([`crate::physics::pair_flux`]), which an explicit
//!   step keeps stable only for `ν Δt/h² ≤ ½` (a polytrope at `c_L = 5`, `C = 0.3`
//!   reached 15 % of its sound speed within one crossing; at `C = 0.2` it stays below
//!   0.5 %);
//! - volume: `Δt ≤ f_V / |div_i|`, no particle changes its volume by more than `f_V`
//!   in a step;
//! - energy: `Δt ≤ ½ (e_i − e_floor) / (−de_i/dt)` where the internal energy of a gas
//!   falls, so that none loses more than half of what it has above the floor of its
//!   EOS (where its pressure vanishes: 0 for an ideal gas) in one step (cold gas at a
//!   hot interface or in a strong expansion would otherwise overshoot below it; a
//!   solid's energy is measured from its reference state and may pass through zero);
//! - sides: `Δt ≤ ½ max(d_i, h_i/10) / w_n`, no particle runs more than half way to a
//!   wall or the axis in one step (`d_i` its distance to the side, `w_n` its speed
//!   towards it), unless it is already within a tenth of its spacing `h_i`: matter
//!   converging on the axis (a shaped charge's liner, a pinch) reaches it, and a limit
//!   on the distance alone would halve the step without end; such a particle may step
//!   across by at most h_i/20 and is mirrored back (`Domain::enforce`);
//! - drive: `Δt ≤ min(C h_i / (c_i + Δ_i), f_V h_i / Δ_i)` at the particles a
//!   magnetic drive presses on, `Δ_i` the speed of its piston
//!   ([`crate::physics::pair_flux::piston`]) at the end of the step, `t + Δt` (the
//!   largest such Δt, by bisection): the Courant and volume limits the driven particle
//!   will meet, its compression rate `Δ_i/h_i` ahead of it. A current rising from zero
//!   would otherwise find a step chosen where it had not started, and a particle still
//!   at rest has no volume rate to limit its step by (a pinch's surface at 50 particles
//!   across R0 was crushed to a negative energy in its second step, with C alone);
//! - growth: `Δt ≤ g Δt_prev`, so that the step rises smoothly after a collapse;
//! - retried: the limits above are read from the rates at the step's start; where the
//!   step then changes a solid particle's own volume by more than a factor
//!   [`RETRY_VOLUME_FACTOR`] (two bodies meeting within the step: a shaped charge's
//!   copper spray at 1 % of its density striking the plate went through zero volume in
//!   one Courant step), the step is taken again from its start with a quarter of its
//!   length, up to [`RETRIES`] times; so is a step whose Courant number at the state
//!   its predictor reaches, `Δt (c_i + w_i)/h_i` there, exceeds [`COURANT_OVERSHOOT`]
//!   times the target `C`: where the sound speed jumps within a step (a stiff EOS
//!   struck, e.g. PySPH's Taylor bar, whose steel's `c` rises 23-fold at 200 m/s), the
//!   limit read at the start let the first rows overshoot and the step collapse;
//! - the next stop (an output time or the end time), which the step lands on exactly.
//! Strength, magnetic and diffusion limits join this list with their physics.

use crate::boundary::{Domain, SideKind};
use crate::physics::continuum::Rates;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Limit {
    Courant,
    Viscosity,
    Volume,
    Energy,
    Side,
    Growth,
    Drive,
    Output,
    Retried,
}

/// A step that changes a solid's own volume by more than this factor is taken again.
pub const RETRY_VOLUME_FACTOR: f64 = 2.0;
/// How many times a step is shortened, by a factor 4 each, before the run stops.
pub const RETRIES: usize = 6;

impl Limit {
    pub fn name(self) -> &'static str {
        match self {
            Limit::Courant => "courant",
            Limit::Viscosity => "viscosity",
            Limit::Volume => "volume",
            Limit::Energy => "energy",
            Limit::Side => "side",
            Limit::Growth => "growth",
            Limit::Drive => "drive",
            Limit::Output => "output",
            Limit::Retried => "retried",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Choice {
    pub dt: f64,
    pub limit: Limit,
    /// The particle that set a Courant, volume, energy or side limit.
    pub particle: Option<usize>,
}

/// The drive limit (module comment): the largest `Δt ≤ dt` for which every particle
/// exposed to the drive (`exposed[i]` its face's radius, +∞ for none) has
/// `Δt ≤ min(C h_i/(c_i + Δ_i), f_V h_i/Δ_i)` at `Δ_i = Δ_i(t + Δt)`, with
/// `piston_speed(i, t)` its piston's speed at time t (`C` and `f_V` from `ctl`). `None`
/// where no particle is exposed or `dt` already satisfies it. A distributed run's halo
/// (`halo[i]`) is left to its own ranks.
#[allow(clippy::too_many_arguments)]
pub fn drive_limit(
    ctl: &Controls,
    dt: f64,
    t: f64,
    h: &[f64],
    c: &[f64],
    exposed: &[f64],
    halo: &[bool],
    piston_speed: impl Fn(usize, f64) -> f64 + Sync,
) -> Option<(f64, usize)> {
    let tightest = |step: f64| {
        (0..h.len())
            .into_par_iter()
            .filter(|&i| exposed[i].is_finite() && !halo[i])
            .map(|i| {
                let speed = piston_speed(i, t + step);
                ((ctl.cfl * h[i] / (c[i] + speed)).min(ctl.max_volume_change * h[i] / speed), i)
            })
            .reduce(|| (f64::INFINITY, usize::MAX), |a, b| if b.0 < a.0 || (b.0 == a.0 && b.1 < a.1) { b } else { a })
    };
    let (limit, i) = tightest(dt);
    if i == usize::MAX || limit >= dt {
        return None;
    }
    // The limit falls as the step grows (a rising drive): bisect for the largest step
    // within it.
    let (mut lo, mut hi) = (0.0, dt);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if tightest(mid).0 >= mid {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (_, who) = tightest(lo);
    Some((lo, who))
}

pub struct Controls {
    pub cfl: f64,
    /// The pair viscosity's linear coefficient `c_L`.
    pub viscosity_linear: f64,
    pub max_volume_change: f64,
    pub growth: f64,
}

/// The smallest `½ max(d_i, h_i/10) / w_n` over particles moving towards a wall or the
/// axis (the `halo` ones left out: another rank counts them).
pub fn side_limit(
    domain: &Domain,
    x: &[f64],
    y: &[f64],
    vx: &[f64],
    vy: &[f64],
    h: &[f64],
    halo: &[bool],
) -> Option<(f64, usize)> {
    let mirror = |k: usize| matches!(domain.sides[k], SideKind::Wall | SideKind::Axis);
    (0..x.len())
        .into_par_iter()
        .filter(|&i| !halo[i])
        .map(|i| {
            let mut dt = f64::INFINITY;
            for (d, (q, v)) in [(x[i], vx[i]), (y[i], vy[i])].into_iter().enumerate() {
                let floor = 0.1 * h[i];
                if mirror(2 * d) && v < 0.0 {
                    dt = dt.min(0.5 * (q - domain.min[d]).max(floor) / -v);
                }
                if mirror(2 * d + 1) && v > 0.0 {
                    dt = dt.min(0.5 * (domain.max[d] - q).max(floor) / v);
                }
            }
            (dt, i)
        })
        .filter(|c| c.0.is_finite())
        .reduce_with(|a, b| if b.0 < a.0 || (b.0 == a.0 && b.1 < a.1) { b } else { a })
}

/// The shortest step the particles' own limits allow, from the rates at the start of
/// the step, the `halo` particles left out; `side` is [`side_limit`]. [`settle`] then
/// applies the growth limit and lands on the next stop.
#[allow(clippy::too_many_arguments)]
pub fn choose(
    h: &[f64],
    c: &[f64],
    e: &[f64],
    gas: &[bool],
    halo: &[bool],
    rates: &Rates,
    ctl: &Controls,
    side: Option<(f64, usize)>,
) -> Choice {
    // (dt, limit, particle) minimised with ties to the lowest index: deterministic.
    let best = (0..h.len())
        .into_par_iter()
        .filter(|&i| !halo[i])
        .map(|i| {
            let courant = (courant_limit(ctl.cfl, h[i], c[i], rates.approach[i]), Limit::Courant, i);
            let viscosity = (h[i] / (ctl.viscosity_linear * c[i]), Limit::Viscosity, i);
            let volume = (ctl.max_volume_change / rates.div[i].abs(), Limit::Volume, i);
            let energy =
                (if gas[i] && rates.de[i] < 0.0 { 0.5 * e[i] / -rates.de[i] } else { f64::INFINITY }, Limit::Energy, i);
            [viscosity, volume, energy].into_iter().fold(courant, |a, b| if b.0 < a.0 { b } else { a })
        })
        .reduce(
            || (f64::INFINITY, Limit::Courant, usize::MAX),
            |a, b| if b.0 < a.0 || (b.0 == a.0 && b.2 < a.2) { b } else { a },
        );
    let mut choice = Choice { dt: best.0, limit: best.1, particle: (best.2 != usize::MAX).then_some(best.2) };
    if let Some((dt, i)) = side {
        if dt < choice.dt {
            choice = Choice { dt, limit: Limit::Side, particle: Some(i) };
        }
    }
    choice
}

/// A step's Courant number at its predicted end may exceed its target `cfl` by this
/// factor (at 3 the struck Taylor bar's first rows still overshot and its step fell to
/// 10⁻¹⁴ s; at 1.5 it runs at its end state's own limit from the second step).
pub const COURANT_OVERSHOOT: f64 = 1.5;

/// Whether a step of `dt` (s) exceeds [`COURANT_OVERSHOOT`] times `cfl` at the state it
/// predicts (its spacings `h`, sound speeds `c` and `rates`' approach speeds).
pub fn courant_overshoot(dt: f64, h: &[f64], c: &[f64], halo: &[bool], rates: &Rates, cfl: f64) -> bool {
    let limit = COURANT_OVERSHOOT * cfl;
    (0..rates.approach.len())
        .into_par_iter()
        .any(|i| !halo[i] && dt > courant_limit(limit, h[i], c[i], rates.approach[i]))
}

/// The Courant limit `C h/(c + w)` (s) of a particle of spacing `h` (m), sound speed `c`
/// and fastest approach `w` (m/s).
fn courant_limit(cfl: f64, h: f64, c: f64, w: f64) -> f64 {
    cfl * h / (c + w)
}

/// The step from the shortest the particles allow: no longer than `growth` times the
/// previous step `prev`, and landed on the next stop `until` (s) away.
pub fn settle(mut choice: Choice, growth: f64, prev: Option<f64>, until: f64) -> Choice {
    if let Some(prev) = prev {
        if growth * prev < choice.dt {
            choice = Choice { dt: growth * prev, limit: Limit::Growth, particle: None };
        }
    }
    land(choice, until)
}

/// The step landing exactly on the next stop `until` (s) away if it reaches it, or
/// taking half of it if the stop is within one and a half steps: two even steps rather
/// than a full one and a sliver.
pub fn land(mut choice: Choice, until: f64) -> Choice {
    if until <= choice.dt {
        choice = Choice { dt: until, limit: Limit::Output, particle: None };
    } else if until < 1.5 * choice.dt {
        choice.dt = 0.5 * until;
    }
    choice
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_drive_limit_anticipates_the_courant_and_volume_limits_of_its_piston() {
        // Two exposed particles (one in the halo, left out) and one sheltered; the
        // piston's speed rises as t (m/s per s).
        let ctl = Controls { cfl: 0.3, viscosity_linear: 1.0, max_volume_change: 0.1, growth: 1.1 };
        let (h, c) = ([1e-3, 1e-3, 1e-3], [100.0, 100.0, 100.0]);
        let exposed = [1.0, 1.0, f64::INFINITY];
        let halo = [false, true, false];
        let rate = 1e9;
        let step = |dt| drive_limit(&ctl, dt, 0.0, &h, &c, &exposed, &halo, |_, t| rate * t);
        // Where Δ ≫ c the volume limit binds: Δt = f_V h/(rate Δt), Δt = √(f_V h/rate)
        // (to the bisection's 2⁻⁴⁰ of the step it starts from).
        let (dt, who) = step(1e-6).expect("a limit");
        let exact = (0.1 * 1e-3 / rate).sqrt();
        assert!((dt / exact - 1.0).abs() < 1e-9, "{dt:e} against {exact:e}");
        assert_eq!(who, 0);
        // A slow piston: the Courant limit C h/(c + Δ) binds, Δt (c + rate Δt) = C h.
        let slow = 1e4;
        let (dt, _) = drive_limit(&ctl, 1e-5, 0.0, &h, &c, &exposed, &halo, |_, t| slow * t).expect("a limit");
        let courant = (-100.0 + (100.0f64.powi(2) + 4.0 * slow * 0.3e-3).sqrt()) / (2.0 * slow);
        assert!((dt / courant - 1.0).abs() < 1e-9, "{dt:e} against {courant:e}");
        // A step already within the limit is left alone.
        assert_eq!(step(0.5 * exact), None);
    }

    #[test]
    fn reports_the_limit_and_the_particle() {
        let mut r = Rates::default();
        r.resize(3);
        r.div = vec![0.0, 0.0, -100.0];
        let ctl = Controls { cfl: 0.5, viscosity_linear: 1.0, max_volume_change: 0.1, growth: 1.1 };
        let e = [1.0; 3];
        let halo = [false; 3];
        let choose = |h: &[f64], c: &[f64], e: &[f64], gas: &[bool], r: &Rates, ctl: &Controls, side, prev, until| {
            settle(super::choose(h, c, e, gas, &halo[..h.len()], r, ctl, side), ctl.growth, prev, until)
        };
        let ch = choose(&[1.0, 0.5, 1.0], &[1.0, 1.0, 1.0], &e, &[true; 3], &r, &ctl, None, None, 10.0);
        assert_eq!((ch.limit, ch.particle), (Limit::Volume, Some(2)));
        assert!((ch.dt - 1e-3).abs() < 1e-15);
        r.de = vec![0.0, -1e4, 0.0];
        let ch = choose(&[1.0, 0.5, 1.0], &[1.0, 1.0, 1.0], &e, &[true; 3], &r, &ctl, None, None, 10.0);
        assert_eq!((ch.limit, ch.particle, ch.dt), (Limit::Energy, Some(1), 0.5e-4));
        let ch = choose(&[1.0, 0.5, 1.0], &[1.0, 1.0, 1.0], &e, &[true; 3], &r, &ctl, None, Some(1e-5), 10.0);
        assert_eq!(ch.limit, Limit::Growth);
        // A solid's energy may pass through zero: no energy limit.
        let ch = choose(&[1.0, 0.5, 1.0], &[1.0, 1.0, 1.0], &e, &[false; 3], &r, &ctl, None, None, 10.0);
        assert_eq!(ch.limit, Limit::Volume);
        let ch = choose(
            &[1.0],
            &[1.0],
            &[1.0],
            &[true],
            &Rates { div: vec![0.0], approach: vec![0.0], de: vec![0.0], ..Default::default() },
            &ctl,
            None,
            None,
            0.2,
        );
        assert_eq!((ch.limit, ch.dt), (Limit::Output, 0.2));
        // A pair viscosity stronger than 1/C: its diffusion's limit h/(c_L c) binds
        // (0.2 against the Courant limit's 0.5); at c_L = 1/C it does not.
        let at_rest = Rates { div: vec![0.0], approach: vec![0.0], de: vec![0.0], ..Default::default() };
        let strong = Controls { viscosity_linear: 5.0, ..ctl };
        let ch = choose(&[1.0], &[1.0], &[1.0], &[true], &at_rest, &strong, None, None, 10.0);
        assert_eq!((ch.limit, ch.particle, ch.dt), (Limit::Viscosity, Some(0), 0.2));
        let just = Controls { viscosity_linear: 2.0, ..ctl };
        let ch = choose(&[1.0], &[1.0], &[1.0], &[true], &at_rest, &just, None, None, 10.0);
        assert_eq!((ch.limit, ch.dt), (Limit::Courant, 0.5));
    }
}
