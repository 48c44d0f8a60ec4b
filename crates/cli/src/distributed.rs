//! Distributed runs over MPI (the `mpi` feature): `mpirun -n N hefp run scenario.toml`.
//!
//! **Decomposition.** Every `reorder_every` steps the particles are put in Morton order
//! over the whole cloud's bounding box ([`hefp_core::order`]), and the curve is cut
//! into one range per rank, of equal measured cost: each rank weighs its particles by
//! the time per particle-step it spent computing since the last cut (its exchanges and
//! waits for the other ranks left out), the weights are
//! summed over ranks in 2¹⁶ ranges of the curve, and the cuts fall where the running
//! sum passes each rank's share. A rank owns the particles of its range until the next
//! cut (they move; the cut follows them), so where particles crowd (a jet, ejecta) the
//! ranges shrink there at the next cut. Particles change rank (migrate) at the cuts.
//!
//! **Halo.** A rank holds every other rank's particles within [`HALO_LAYERS`] squares
//! of side `R` (the longest search radius of any particle) of its own, and steps them
//! with its own: the two-stage step reaches a particle's neighbours' neighbours' cells
//! twice over, and the halo is deep enough that its own particles come out as they
//! would for the whole cloud (measured: two squares suffice for Sedov's blast and the
//! detonation of the tests, three for the Taylor anvil too; with four, the test's
//! ideal pinch on three ranks parted from one rank's in the tenth digit at step 52 under
//! some uneven shares, a halo particle's gradient at the predictor's stage on the rank
//! owning its neighbour read from points the halo lacked; five are taken, and 84
//! shuffled shares of it gave one rank's bits). The halo is received afresh once a step, after the
//! corrector and before the cells the step ends with, which then serve the next step
//! as well: one exchange and two cell builds a step, as on one machine. A rank tells
//! its occupied squares only to the ranks whose boxes come within the halo's depth of
//! its own (the boxes are all-gathered, four numbers a rank).
//!
//! **Same bits.** The particles are always in the cloud's order `(order, id)`
//! ([`hefp_core::Particles::order`]); a rank's share and halo, sorted the same way, keep
//! the relative order of the whole cloud, so every tie-break and every sum over a
//! particle's neighbours and faces goes as for the whole cloud. The cells are cut from
//! a grid on a lattice every rank shares ([`Simulation::shared_grid`]), sized from the
//! whole cloud's spacings every 20 steps. The step's length is the least of every
//! rank's choice ([`hefp_core::team::Team`]); the totals are exact sums
//! ([`hefp_core::exact_sum`]) that the ranks add limb by limb in one all-reduce, the
//! same bits whatever each rank holds. So any
//! number of ranks, one (`mpirun -n 1`) included, gives the same bits, diagnostics
//! and all. A build without MPI lays the cells' grid over its own points instead: its
//! cells agree with these to round-off, not to the bit, and a run's round-off grows
//! where the flow is unstable (a particle cloud's free surface is, at the scale of a
//! spacing), so the two part by more than round-off over a long run.
//!
//! **Output.** Each rank writes its share of a frame as `output/NNNNNN_RRRR.vtp`, and
//! the leader (rank 0) the `output/NNNNNN.pvtp` that joins them and the `.pvd` series.
//! The leader gathers the whole cloud for the pictures, fragments and checkpoints: a
//! checkpoint is one file, of the same format as one machine's, and restarts on any
//! number of ranks (or on one machine, to round-off).
//!
//! **New particles.** A split's halves get the ids one machine would give them: the
//! ranks gather the places of the parents that split, and number the halves in the
//! cloud's order of their parents (a step splits only where nothing merged, anywhere:
//! [`Team::any_rank`]).
//!
//! **Gravity.** A uniform field is local. Self-gravity's sums run over the whole
//! cloud: twice a step (at the step's start and after the predictor) every rank
//! gathers every rank's own particles' places, masses and spacings (six words each) in
//! the cloud's order, and sums their field at its own particles and its halo
//! ([`gravity::Field::evaluate_at`]), as one rank sums it over the cloud. That is the
//! whole cloud on every rank and most of the field's cost on every rank (`O(N log N +
//! N L)` for Legendre order L; measured at order 16 before the coefficients' table,
//! a sixth of a step on one thread, `docs/performance.md`): it does not shrink with
//! more ranks. The cloud is already whole on every rank at the start
//! ([`Crew::share`]).
//!
//! **Ideal MHD.** The field is carried by the particles and acts through their faces:
//! local. Three things are the whole cloud's: which free faces see the vacuum outside
//! the bodies, where the drive presses ([`hefp_core::physics::exterior`]: a flood over
//! a grid of every rank's particles, gathered as self-gravity's are, at each stage);
//! the drive's step limit (each rank bisects for its own particles, and the least step
//! is everyone's: the bisection's test holds for the whole cloud at a step exactly
//! when it holds for every rank); and the energy the drive delivers, summed in the
//! whole cloud, exactly ([`Team::cloud_sum`], as the totals are). The pinch's
//! radii are taken from the gathered cloud every step.
//!
//! **Periodic sides.** Each rank builds the periodic images of its own particles and
//! halo, as of mirrors; its halo takes in the particles near its own across the
//! periodic sides (a particle is sent where it, or it translated by ± a period, lies in
//! the squares about the receiver's own).
//!
//! **Not distributed yet** (refused with a message before the run starts): non-ideal
//! MHD (its implicit solves: resistivity, conduction, radiation, the ions' viscosity;
//! and the terms that go with them: two temperatures, ionisation, the Hall and
//! thermoelectric terms' substeps). What it needs: a conjugate gradient whose search
//! direction is exchanged with the halo's owners every iteration and whose dot
//! products are exact sums, and the substeps' fields
//! exchanged each substep.

use crate::run::{Crew, Tally};
use anyhow::{bail, Result};
use hefp_core::boundary::SideKind;
use hefp_core::diagnostics::ParticleSums;
use hefp_core::exact_sum::{ExactSum, WORDS};
use hefp_core::gravity::{self, Gravity};
use hefp_core::team::{Team, Whole};
use hefp_core::timestep::{Choice, Limit};
use hefp_core::{Particles, Simulation, StepReport};
use mpi::collective::SystemOperation;
use mpi::datatype::{Partition, PartitionMut};
use mpi::topology::SimpleCommunicator;
use mpi::traits::*;
use mpi::Count;
use std::borrow::Cow;
use std::collections::HashSet;
use std::time::Instant;

/// Depth of the halo, in squares of the longest search radius.
pub const HALO_LAYERS: i64 = 5;

/// Ranges of the curve the cost is summed over to cut it.
const BINS: usize = 1 << 16;

/// The ranks of a distributed run, as a [`Crew`] of the run driver.
pub struct Ranks {
    world: SimpleCommunicator,
    rank: usize,
    size: usize,
    /// Measured wall time per particle-step of this rank since the last cut (s), its
    /// work alone: the time it spent exchanging and waiting for the others (in the
    /// exchanges and agreements, [`Ranks::waited`]) left out, or every rank would weigh
    /// the same, its waits making up for its lighter share.
    cost: f64,
    cost_steps: u64,
    cost_seconds: f64,
    /// A test's knob (`HEFP_SHUFFLE_SHARES`, a seed): every cut weighs each rank's
    /// particles by a pseudo-random cost between 0.01 and 100 instead of the measured
    /// one, so that a test meets the uneven and changing shares a loaded machine makes.
    shuffle: Option<u64>,
    cuts: u64,
    waited: f64,
    /// Largest and mean particle count of the ranks at the last cut.
    balance: (u64, f64),
    /// Since the start: steps, own particle-steps, halo particle-steps and words this
    /// rank sent.
    steps: u64,
    own_steps: u64,
    halo_steps: u64,
    words_sent: u64,
    /// Whether the particles hold a halo from their ranks' latest states, and how many
    /// they were when it came (a merge after it leaves it stale).
    halo_fresh: bool,
    halo_count: usize,
    /// The translations a particle is seen through by the periodic sides (none, and
    /// ± each period): a rank's halo takes the particles near its own across them.
    translations: Vec<[f64; 2]>,
}

/// Why a scenario cannot run on several ranks yet, if it cannot.
fn unsupported(sim: &Simulation) -> Option<&'static str> {
    let ideal = |m: &hefp_core::mhd::Mhd| {
        let local = hefp_core::mhd::Mhd {
            current: m.current.clone(),
            field: m.field.clone(),
            ambient_pressure: m.ambient_pressure,
            plasma: m.plasma,
            ..Default::default()
        };
        *m == local
    };
    if sim.mhd.as_ref().is_some_and(|m| !ideal(m)) {
        Some("non-ideal MHD (resistivity, conduction, radiation, two temperatures, ionisation, the Hall and thermoelectric terms, the ions' viscosity) is not distributed yet: run it on one machine (without mpirun); ideal MHD is")
    } else {
        None
    }
}

/// MPI, when this process was started by `mpirun` (the universe ends MPI when dropped).
pub fn launched() -> Option<mpi::environment::Universe> {
    let started = ["OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"].iter().any(|v| std::env::var_os(v).is_some());
    if !started {
        return None;
    }
    mpi::initialize_with_threading(mpi::Threading::Funneled).map(|(universe, _)| universe)
}

impl Ranks {
    /// The ranks of `universe`'s world (one or more: `mpirun -n 1` runs the
    /// distributed engine on one rank, to the bits of any number of them).
    pub fn of(universe: &mpi::environment::Universe) -> Ranks {
        Ranks::new(universe.world())
    }

    fn new(world: SimpleCommunicator) -> Ranks {
        let (rank, size) = (world.rank() as usize, world.size() as usize);
        Ranks {
            world,
            rank,
            size,
            cost: 1.0,
            cost_steps: 0,
            cost_seconds: 0.0,
            shuffle: std::env::var("HEFP_SHUFFLE_SHARES").ok().and_then(|v| v.parse().ok()),
            cuts: 0,
            waited: 0.0,
            balance: (0, 0.0),
            steps: 0,
            own_steps: 0,
            halo_steps: 0,
            words_sent: 0,
            halo_fresh: false,
            halo_count: 0,
            translations: vec![[0.0, 0.0]],
        }
    }

    /// The leader's `value`, on every rank.
    fn broadcast_string(&self, value: String) -> String {
        let root = self.world.process_at_rank(0);
        let mut len = value.len() as u64;
        root.broadcast_into(&mut len);
        let mut bytes = if self.rank == 0 { value.into_bytes() } else { vec![0u8; len as usize] };
        root.broadcast_into(&mut bytes[..]);
        String::from_utf8(bytes).unwrap_or_default()
    }

    /// The first failing rank's message, on every rank, if any failed.
    pub fn first_error(&self, mine: Option<String>) -> Option<String> {
        let bytes = mine.map(|m| format!("rank {}: {m}", self.rank).into_bytes()).unwrap_or_default();
        let (all, counts) = self.all_gather(&bytes);
        let mut start = 0;
        for c in counts {
            if c > 0 {
                return Some(String::from_utf8_lossy(&all[start..start + c]).into_owned());
            }
            start += c;
        }
        None
    }

    /// Every rank's `mine`, concatenated in rank order, and how many each gave.
    fn all_gather<T: Equivalence + Copy + Default>(&self, mine: &[T]) -> (Vec<T>, Vec<usize>) {
        let mut counts = vec![0 as Count; self.size];
        self.world.all_gather_into(&(mine.len() as Count), &mut counts[..]);
        let displs = displacements(&counts);
        let mut all = buffer(counts.iter().map(|&c| c as usize).sum());
        let mine = owned(mine);
        let mut part = PartitionMut::new(&mut all[..], &counts[..], &displs[..]);
        self.world.all_gather_varcount_into(&mine[..], &mut part);
        (all, counts.iter().map(|&c| c as usize).collect())
    }

    /// Sends `out[r]` to rank r; what every rank sent here, in rank order, and how
    /// many words each sent.
    fn all_to_all(&mut self, out: &[Vec<u64>]) -> (Vec<u64>, Vec<usize>) {
        self.words_sent += out.iter().map(|v| v.len() as u64).sum::<u64>();
        let send_counts: Vec<Count> = out.iter().map(|v| v.len() as Count).collect();
        let mut recv_counts = vec![0 as Count; self.size];
        self.world.all_to_all_into(&send_counts[..], &mut recv_counts[..]);
        let flat = owned(&out.concat());
        let (sd, rd) = (displacements(&send_counts), displacements(&recv_counts));
        let mut back = buffer(recv_counts.iter().map(|&c| c as usize).sum());
        let send = Partition::new(&flat[..], &send_counts[..], &sd[..]);
        let mut recv = PartitionMut::new(&mut back[..], &recv_counts[..], &rd[..]);
        self.world.all_to_all_varcount_into(&send, &mut recv);
        (back, recv_counts.iter().map(|&c| c as usize).collect())
    }

    fn max(&self, v: f64) -> f64 {
        let mut out = 0.0;
        self.world.all_reduce_into(&v, &mut out, SystemOperation::max());
        out
    }

    fn sum_u64(&self, v: [u64; 4]) -> [u64; 4] {
        let mut out = [0u64; 4];
        self.world.all_reduce_into(&v[..], &mut out[..], SystemOperation::sum());
        out
    }

    /// Cuts the curve anew by cost and sends every particle to its range's rank.
    fn rebalance(&mut self, sim: &mut Simulation) {
        drop_halo(&mut sim.particles);
        self.halo_fresh = false;
        if self.cost_steps > 0 {
            self.cost = self.cost_seconds / self.cost_steps as f64;
        }
        if let Some(seed) = self.shuffle {
            let u =
                (splitmix(seed ^ splitmix(self.cuts ^ splitmix(self.rank as u64))) >> 11) as f64 / (1u64 << 53) as f64;
            self.cost = 10f64.powf(4.0 * u - 2.0);
        }
        self.cuts += 1;
        (self.cost_steps, self.cost_seconds) = (0, 0.0);
        let p = &sim.particles;
        let mut bins = vec![0.0f64; BINS];
        for &k in &p.order {
            bins[((k >> 16) as usize).min(BINS - 1)] += self.cost;
        }
        let mut summed = vec![0.0f64; BINS];
        self.world.all_reduce_into(&bins[..], &mut summed[..], SystemOperation::sum());
        let total: f64 = summed.iter().sum();
        // cuts[r]: the first bin of rank r.
        let mut cuts = vec![0usize; self.size + 1];
        let (mut running, mut r) = (0.0, 1);
        for (b, w) in summed.iter().enumerate() {
            while r < self.size && running >= total * r as f64 / self.size as f64 {
                cuts[r] = b;
                r += 1;
            }
            running += w;
        }
        for c in cuts.iter_mut().skip(r) {
            *c = BINS;
        }
        cuts[self.size] = BINS;
        let owner = |k: u64| cuts[1..].partition_point(|&c| c <= ((k >> 16) as usize).min(BINS - 1));
        let mut out = vec![Vec::new(); self.size];
        let leave: Vec<bool> = (0..p.len())
            .map(|i| {
                let r = owner(p.order[i]);
                if r != self.rank {
                    p.pack(i, &mut out[r]);
                }
                r != self.rank
            })
            .collect();
        let (back, _) = self.all_to_all(&out);
        let p = &mut sim.particles;
        p.retain(&leave);
        for words in back.chunks_exact(Particles::PACKED_WORDS) {
            p.push_packed(words, false);
        }
        sort(p);
        let counts = self.all_gather(&[p.len() as u64]).0;
        self.balance =
            (counts.iter().copied().max().unwrap_or(0), counts.iter().sum::<u64>() as f64 / self.size as f64);
    }

    /// Receives the halo: every other rank's particles within [`HALO_LAYERS`] squares
    /// of this rank's own.
    fn exchange_halo(&mut self, p: &mut Particles, search_factor: f64) {
        drop_halo(p);
        let reach = search_factor * p.h.iter().copied().fold(0.0, f64::max);
        let side = self.max(reach);
        let square = |i: usize| ((p.x[i] / side).floor() as i64, (p.y[i] / side).floor() as i64);
        let mut mine: Vec<(i64, i64)> = (0..p.len()).map(square).collect();
        mine.sort_unstable();
        mine.dedup();
        let words: Vec<u64> = mine.iter().flat_map(|&(a, b)| [a as u64, b as u64]).collect();
        // Only the ranks whose particles may lie near this rank's (or it near theirs)
        // learn its squares: every rank's box, grown by the halo's depth and a square,
        // against this one's, through every periodic translation (symmetric, as the
        // translations come in ± pairs).
        let bounds = hefp_core::order::bounds(&p.x, &p.y, |_| true);
        let (boxes, _) = self.all_gather(&bounds);
        let grow = (HALO_LAYERS + 1) as f64 * side;
        let neighbours: Vec<bool> = (0..self.size)
            .map(|r| {
                let b = &boxes[4 * r..4 * r + 4];
                r != self.rank
                    && self.translations.iter().any(|t| {
                        bounds[0] + t[0] <= b[2] + grow
                            && bounds[2] + t[0] >= b[0] - grow
                            && bounds[1] + t[1] <= b[3] + grow
                            && bounds[3] + t[1] >= b[1] - grow
                    })
            })
            .collect();
        let squares_out: Vec<Vec<u64>> =
            neighbours.iter().map(|&n| if n { words.clone() } else { Vec::new() }).collect();
        let (all, counts) = self.all_to_all(&squares_out);
        let mut out = vec![Vec::new(); self.size];
        let mut start = 0;
        for (r, &c) in counts.iter().enumerate() {
            let theirs = &all[start..start + c];
            start += c;
            if c == 0 {
                continue;
            }
            let mut near: HashSet<(i64, i64)> = HashSet::new();
            for q in theirs.chunks_exact(2) {
                let (a, b) = (q[0] as i64, q[1] as i64);
                for da in -HALO_LAYERS..=HALO_LAYERS {
                    for db in -HALO_LAYERS..=HALO_LAYERS {
                        near.insert((a + da, b + db));
                    }
                }
            }
            for i in 0..p.len() {
                let seen = |t: &[f64; 2]| {
                    let (x, y) = (p.x[i] + t[0], p.y[i] + t[1]);
                    near.contains(&((x / side).floor() as i64, (y / side).floor() as i64))
                };
                if self.translations.iter().any(seen) {
                    p.pack(i, &mut out[r]);
                }
            }
        }
        let (back, _) = self.all_to_all(&out);
        for words in back.chunks_exact(Particles::PACKED_WORDS) {
            p.push_packed(words, true);
        }
        sort(p);
        self.halo_fresh = true;
        self.halo_count = p.len();
    }

    /// Gives the halves this rank's splits appended in the last step (ids from
    /// `first_id` on, in the order they were appended) the ids one machine gives them:
    /// in the cloud's order of their parents, after every id handed out before. The
    /// halves of halo particles keep theirs until the halo is received again.
    fn number_the_born(&mut self, sim: &mut Simulation, first_id: u64) {
        let p = &mut sim.particles;
        let appended: Vec<usize> = (0..p.len()).filter(|&i| p.id[i] >= first_id).collect();
        let mut own: Vec<(u64, u64, usize)> = Vec::new();
        for &i in &appended {
            let k = (p.id[i] - first_id) as usize;
            if !p.halo[i] {
                let (order, id) = sim.born[k];
                own.push((order, id, i));
            }
        }
        let words: Vec<u64> = own.iter().flat_map(|&(order, id, _)| [order, id]).collect();
        let (all, _) = self.all_gather(&words);
        let mut parents: Vec<(u64, u64)> = all.chunks_exact(2).map(|w| (w[0], w[1])).collect();
        p.next_id = first_id + parents.len() as u64;
        if parents.is_empty() {
            return;
        }
        parents.sort_unstable();
        for (order, id, i) in own {
            let place = parents.partition_point(|&q| q < (order, id));
            p.id[i] = first_id + place as u64;
        }
        sort(p);
    }

    /// The least of every rank's `local` step (see [`Team::agree_step`]).
    fn shortest(&self, local: Choice, p: &Particles) -> Choice {
        let (order, id) = local.particle.map_or((u64::MAX, u64::MAX), |i| (p.order[i], p.id[i]));
        let code = LIMITS.iter().position(|&l| l == local.limit).unwrap_or(0) as u64;
        let mine = [local.dt.to_bits(), (local.limit == Limit::Side) as u64, order, id, code];
        let mut all = vec![0u64; 5 * self.size];
        self.world.all_gather_into(&mine[..], &mut all[..]);
        let key = |r: usize| {
            let q = &all[5 * r..5 * r + 5];
            (f64::from_bits(q[0]), q[1], q[2], q[3])
        };
        let best = (0..self.size)
            .min_by(|&a, &b| {
                let (ka, kb) = (key(a), key(b));
                ka.0.total_cmp(&kb.0).then(ka.1.cmp(&kb.1)).then(ka.2.cmp(&kb.2)).then(ka.3.cmp(&kb.3))
            })
            .unwrap_or(self.rank);
        let q = &all[5 * best..5 * best + 5];
        Choice {
            dt: f64::from_bits(q[0]),
            limit: LIMITS[q[4] as usize],
            particle: if best == self.rank { local.particle } else { None },
        }
    }

    /// Every rank's own particles' places, masses and spacings, in the cloud's order.
    fn whole(&mut self, p: &Particles, whole: &mut Whole) {
        let start = Instant::now();
        let own = (0..p.len()).filter(|&i| !p.halo[i]);
        let words: Vec<u64> = own
            .flat_map(|i| {
                [p.order[i], p.id[i], p.x[i].to_bits(), p.y[i].to_bits(), p.mass[i].to_bits(), p.h[i].to_bits()]
            })
            .collect();
        let (all, _) = self.all_gather(&words);
        let mut rings: Vec<&[u64]> = all.chunks_exact(6).collect();
        rings.sort_unstable_by_key(|w| (w[0], w[1]));
        let columns = [&mut whole.x, &mut whole.y, &mut whole.mass, &mut whole.h];
        for (k, column) in columns.into_iter().enumerate() {
            column.clear();
            column.extend(rings.iter().map(|w| f64::from_bits(w[2 + k])));
        }
        self.waited += start.elapsed().as_secs_f64();
    }

    /// The whole cloud's particles, on the leader, in the cloud's order.
    fn gather(&self, p: &Particles) -> Option<Particles> {
        let mut words = Vec::with_capacity((p.len() * Particles::PACKED_WORDS).max(1));
        for i in (0..p.len()).filter(|&i| !p.halo[i]) {
            p.pack(i, &mut words);
        }
        let root = self.world.process_at_rank(0);
        let n = words.len() as Count;
        if self.rank == 0 {
            let mut counts = vec![0 as Count; self.size];
            root.gather_into_root(&n, &mut counts[..]);
            let displs = displacements(&counts);
            let mut all = buffer(counts.iter().map(|&c| c as usize).sum());
            let mut part = PartitionMut::new(&mut all[..], &counts[..], &displs[..]);
            root.gather_varcount_into_root(&words[..], &mut part);
            let mut whole = Particles { next_id: p.next_id, ..Particles::default() };
            for w in all.chunks_exact(Particles::PACKED_WORDS) {
                whole.push_packed(w, false);
            }
            sort(&mut whole);
            Some(whole)
        } else {
            root.gather_into(&n);
            root.gather_varcount_into(&words[..]);
            None
        }
    }
}

/// SplitMix64's mixing of `z`: a well-spread hash for [`Ranks::shuffle`].
fn splitmix(z: u64) -> u64 {
    let z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    let z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A buffer of `n` elements for MPI that is never a dangling pointer, even empty: Open
/// MPI reads the address 1 (an empty `Vec<u8>`'s) as `MPI_IN_PLACE`.
fn buffer<T: Copy + Default>(n: usize) -> Vec<T> {
    let mut v = Vec::with_capacity(n.max(1));
    v.resize(n, T::default());
    v
}

/// `items` in a [`buffer`].
fn owned<T: Copy + Default>(items: &[T]) -> Vec<T> {
    let mut v = buffer(0);
    v.extend_from_slice(items);
    v
}

/// Drops the halo particles.
fn drop_halo(p: &mut Particles) {
    if p.halo.contains(&true) {
        let halo = p.halo.clone();
        p.retain(&halo);
    }
}

/// Offsets of consecutive blocks of `counts`.
fn displacements(counts: &[Count]) -> Vec<Count> {
    counts.iter().scan(0, |acc, &c| Some(std::mem::replace(acc, *acc + c))).collect()
}

/// Puts the particles in the cloud's order.
fn sort(p: &mut Particles) {
    let order = hefp_core::order::sorted_order(&p.order, &p.id);
    p.permute(&order);
}

const LIMITS: [Limit; 9] = [
    Limit::Courant,
    Limit::Viscosity,
    Limit::Volume,
    Limit::Energy,
    Limit::Side,
    Limit::Growth,
    Limit::Drive,
    Limit::Output,
    Limit::Retried,
];

impl Team for Ranks {
    fn bounds(&mut self, b: [f64; 4]) -> [f64; 4] {
        let mine = [b[0], b[1], -b[2], -b[3]];
        let mut out = [0.0; 4];
        self.world.all_reduce_into(&mine[..], &mut out[..], SystemOperation::min());
        [out[0], out[1], -out[2], -out[3]]
    }

    fn sum(&mut self, counts: &mut [u64]) {
        let mine = owned(counts);
        self.world.all_reduce_into(&mine[..], counts, SystemOperation::sum());
    }

    fn renew_halo(&mut self, particles: &mut Particles, search_factor: f64) {
        let start = Instant::now();
        self.exchange_halo(particles, search_factor);
        self.waited += start.elapsed().as_secs_f64();
    }

    fn gather_whole(&mut self, particles: &Particles, whole: &mut Whole) -> bool {
        self.whole(particles, whole);
        true
    }

    fn cloud_sum(&mut self, p: &Particles, values: &[f64]) -> f64 {
        let start = Instant::now();
        let mut sum = ExactSum::default();
        (0..p.len()).filter(|&i| !p.halo[i]).for_each(|i| sum.add(values[i]));
        let mine = sum.words();
        let mut all = [0i64; WORDS];
        self.world.all_reduce_into(&mine[..], &mut all[..], SystemOperation::sum());
        self.waited += start.elapsed().as_secs_f64();
        ExactSum::value_of_words(&all)
    }

    fn any_rank(&mut self, flag: bool) -> bool {
        let mut out = false;
        self.world.all_reduce_into(&flag, &mut out, SystemOperation::logical_or());
        out
    }

    fn agree_step(&mut self, local: Choice, p: &Particles) -> Choice {
        let start = Instant::now();
        let choice = self.shortest(local, p);
        self.waited += start.elapsed().as_secs_f64();
        choice
    }
}

impl Crew for Ranks {
    fn check(&self, sim: &Simulation) -> Result<()> {
        match unsupported(sim) {
            Some(why) => bail!("{why}"),
            None => Ok(()),
        }
    }

    fn share(&mut self, sim: &mut Simulation) -> Result<()> {
        self.check(sim)?;
        sim.shared_grid = true;
        let d = &sim.domain;
        for axis in 0..2 {
            if d.sides[2 * axis] == SideKind::Periodic {
                let mut shift = [0.0; 2];
                shift[axis] = d.max[axis] - d.min[axis];
                let plus = self.translations.iter().map(|t| [t[0] + shift[0], t[1] + shift[1]]);
                let minus = self.translations.iter().map(|t| [t[0] - shift[0], t[1] - shift[1]]);
                let both: Vec<[f64; 2]> = plus.chain(minus).collect();
                self.translations.extend(both);
            }
        }
        // Every rank built (or read) the whole cloud: each keeps a run of it in the
        // cloud's order, until the first cut.
        let n = sim.particles.len();
        let (lo, hi) = (n * self.rank / self.size, n * (self.rank + 1) / self.size);
        let leave: Vec<bool> = (0..n).map(|i| i < lo || i >= hi).collect();
        sim.particles.retain(&leave);
        Ok(())
    }

    fn leader_says(&mut self, text: String) -> String {
        self.broadcast_string(text)
    }

    fn step(&mut self, sim: &mut Simulation, stop: f64) -> Result<StepReport> {
        if sim.prepare(self) {
            self.rebalance(sim);
        }
        // A merge since the halo came (the step's upkeep) may have left it stale.
        let fresh = self.halo_fresh && sim.particles.len() == self.halo_count;
        if self.any(!fresh) {
            self.exchange_halo(&mut sim.particles, sim.numerics.search_factor);
        }
        let (waited, working) = (self.waited, Instant::now());
        let held = sim.particles.halo.iter().filter(|&&h| h).count() as u64;
        let first_id = sim.particles.next_id;
        // The step ends with a fresh halo (Team::renew_halo), kept for the next one.
        let result = sim.step_with(stop, self);
        let failed = self.first_error(result.as_ref().err().map(|e| e.to_string()));
        if failed.is_none() {
            self.number_the_born(sim, first_id);
        }
        self.steps += 1;
        self.own_steps += sim.particles.len() as u64 - held;
        self.halo_steps += held;
        self.cost_steps += sim.particles.halo.iter().filter(|&&h| !h).count() as u64;
        self.cost_seconds += working.elapsed().as_secs_f64() - (self.waited - waited);
        match (result, failed) {
            (Ok(r), None) => Ok(r),
            (Err(e), _) => Err(e.into()),
            (Ok(_), Some(elsewhere)) => bail!("{elsewhere}"),
        }
    }

    fn tally(&mut self, sim: &Simulation) -> Tally {
        // Exact sums of every rank's own particles, added limb by limb: the bits of one
        // rank's, whatever the shares.
        let p = &sim.particles;
        let mine = ParticleSums::of(p, |i| !p.halo[i]).words();
        let mut all = vec![0i64; mine.len()];
        self.world.all_reduce_into(&mine[..], &mut all[..], SystemOperation::sum());
        let (mut totals, moment) = ParticleSums::from_words(&all);
        match sim.gravity {
            Some(Gravity::Uniform { g }) => totals.gravitational = g * moment,
            Some(gravity @ Gravity::SelfGravity { .. }) => {
                // ½ Σ m Φ needs the whole cloud's field: every rank sums it alike.
                let mut s = Whole::default();
                self.whole(p, &mut s);
                totals.gravitational = gravity::potential_energy(&gravity, &s.x, &s.y, &s.mass, &s.h);
            }
            None => {}
        }
        // Summed over every rank's particles every step (Team::cloud_sum): the same on
        // every rank.
        (totals.driven, totals.radiated) = (sim.driven_energy, sim.radiated_energy);
        let c = &sim.cloud_counts;
        let own = sim.particles.halo.iter().filter(|&&h| !h).count() as u64;
        let [particles, inserted, removed, degenerate_stencils] =
            self.sum_u64([own, c.inserted, c.removed, sim.degenerate_stencils as u64]);
        let mut floor_energy = 0.0;
        self.world.all_reduce_into(&sim.floor_energy, &mut floor_energy, SystemOperation::sum());
        Tally { totals, particles, inserted, removed, degenerate_stencils, floor_energy }
    }

    fn whole<'a>(&mut self, sim: &'a Simulation) -> Option<Cow<'a, Simulation>> {
        let c = &sim.cloud_counts;
        let [inserted, removed, _, _] = self.sum_u64([c.inserted, c.removed, 0, 0]);
        let mut floor_energy = 0.0;
        self.world.all_reduce_into(&sim.floor_energy, &mut floor_energy, SystemOperation::sum());
        let particles = self.gather(&sim.particles)?;
        let mut c = sim.checkpoint();
        c.particles = particles;
        c.cloud_counts.inserted = inserted;
        c.cloud_counts.removed = removed;
        c.floor_energy = floor_energy;
        // Its neighbours for the fragments (the cells' round-off does not matter to them).
        let mut whole = Simulation::restart(c);
        whole.rebuild();
        Some(Cow::Owned(whole))
    }

    fn report(&mut self) -> serde_json::Value {
        let mine = [self.own_steps, self.halo_steps, self.words_sent, 0];
        let [own, halo, words, _] = self.sum_u64(mine);
        let steps = self.steps.max(1) as f64;
        serde_json::json!({
            "halo_per_own_particle": halo as f64 / own.max(1) as f64,
            "bytes_sent_per_rank_and_step": 8.0 * words as f64 / steps / self.size as f64,
            "largest_share_over_mean_at_last_cut": self.balance.0 as f64 / self.balance.1.max(1.0),
            "halo_layers_of_search_radius": HALO_LAYERS,
        })
    }

    fn own_only(&mut self, sim: &mut Simulation) {
        drop_halo(&mut sim.particles);
        self.halo_fresh = false;
    }

    fn cloud(&mut self, sim: &Simulation) -> Option<Whole> {
        let mut whole = Whole::default();
        self.whole(&sim.particles, &mut whole);
        Some(whole)
    }

    fn agree(&mut self, result: Result<()>) -> Result<()> {
        let mine = result.as_ref().err().map(|e| format!("{e:#}"));
        match (result, self.first_error(mine)) {
            (Err(e), _) => Err(e),
            (Ok(()), Some(elsewhere)) => bail!("{elsewhere}"),
            (Ok(()), None) => Ok(()),
        }
    }

    fn any(&mut self, flag: bool) -> bool {
        let mut out = false;
        self.world.all_reduce_into(&flag, &mut out, SystemOperation::logical_or());
        out
    }

    fn leader(&self) -> bool {
        self.rank == 0
    }

    fn piece(&self) -> Option<(usize, usize)> {
        Some((self.rank, self.size))
    }
}
