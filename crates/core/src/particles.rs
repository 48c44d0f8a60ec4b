//! Particle state as a structure of arrays.
//!
//! Every particle carries: a stable id, material id, body id (bodies meet at free-slip
//! contacts, see [`crate::physics::continuum`]), mass `m` (kg/m planar, kg per ring
//! in RZ, see [`crate::geometry`]), position `(x, y)` (m; `(r, z)` in RZ), velocity
//! `(vx, vy)` (m/s), density ρ (kg/m³), specific internal energy E (J/kg), pressure p
//! (Pa), sound speed c (m/s; the longitudinal speed in a solid), local spacing h (m; the
//! square root of the particle's in-plane area) and its initial spacing `h0`; solids
//! also the stress deviator `S_xx, S_yy, S_xy, S_θθ` (Pa; θθ the hoop component in RZ,
//! the out-of-plane one in planar strain), the equivalent plastic strain ε^p, the specific crack volume V_C (m³/kg) and the ductile damage D that lowers its threshold, the shear
//! modulus μ (Pa) and the temperature T (K); explosives their burn fraction F and
//! lighting time (s, +∞ where no detonator reaches), [`crate::burn`]; a planet's
//! particles their undisturbed density, pressure and Grüneisen parameter (the
//! Murnaghan EOS's reference state, [`crate::eos::Eos::with_rest_state`]); in MHD runs
//! the magnetic flux Φ through the particle's cell (T m²), its field B_φ = Φ/a (T) and
//! specific magnetic energy (J/kg), [`crate::mhd`].
//!
//! Fields are added in one place: the list in [`Particles::scalar_fields_mut`] drives
//! copying, removal and reordering, so a new field (stress, crack volume, B_φ, T_e, …)
//! is added to the struct and to that list and nothing else.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Particles {
    pub id: Vec<u64>,
    pub material: Vec<u16>,
    pub body: Vec<u32>,
    pub mass: Vec<f64>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    pub rho: Vec<f64>,
    pub e: Vec<f64>,
    pub p: Vec<f64>,
    pub c: Vec<f64>,
    pub h: Vec<f64>,
    pub h0: Vec<f64>,
    pub sxx: Vec<f64>,
    pub syy: Vec<f64>,
    pub sxy: Vec<f64>,
    pub sqq: Vec<f64>,
    pub eps_p: Vec<f64>,
    /// Specific crack volume V_C (m³/kg), [`crate::damage`].
    pub crack: Vec<f64>,
    /// Ductile damage D (0 to 1) from plastic flow, [`crate::damage::Nucleation`].
    pub ductile: Vec<f64>,
    /// Shear modulus (Pa) and temperature (K), set with the EOS.
    pub shear: Vec<f64>,
    pub temperature: Vec<f64>,
    /// Burn fraction F of an explosive (0 unreacted, 1 products) and its lighting time
    /// (s), [`crate::burn`].
    pub burn: Vec<f64>,
    pub light: Vec<f64>,
    /// Undisturbed density (kg/m³; 0: the material's own), pressure (Pa) and
    /// Grüneisen parameter of a planet's particle, fixed at its original radius.
    /// Checkpoints written before these fields load them empty, then filled with 0.
    #[serde(default)]
    pub rest_rho: Vec<f64>,
    #[serde(default)]
    pub rest_p: Vec<f64>,
    #[serde(default)]
    pub rest_gamma: Vec<f64>,
    /// Magnetic flux through the cell's in-plane area (T m²), conserved in ideal MHD;
    /// the field B_φ (B_z planar) = flux/area (T) and the specific magnetic energy
    /// B²V/(2μ0 m) (J/kg), both set with the cells ([`crate::mhd`]).
    #[serde(default)]
    pub flux: Vec<f64>,
    #[serde(default)]
    pub bphi: Vec<f64>,
    #[serde(default)]
    pub emag: Vec<f64>,
    /// The electrons' share of the specific internal energy `e` (J/kg) with two
    /// temperatures ([`crate::two_temperature`]); 0 otherwise.
    #[serde(default)]
    pub e_electron: Vec<f64>,
    /// An MHD gas's mean ion charge z ([`crate::ionisation`]; `[mhd].plasma`'s fixed
    /// charge without it, 1 without a plasma), and the specific energy its ionisation
    /// holds, `Q_i = ∫₀^z J dz'/m_i` (J/kg), counted in the internal energy; 0 for solids
    /// and without MHD.
    #[serde(default)]
    pub charge: Vec<f64>,
    #[serde(default)]
    pub e_ionisation: Vec<f64>,
    /// The specific energy `U/ρ` (J/kg) of the radiation a radiating gas holds
    /// ([`crate::physics::radiation`]); 0 otherwise.
    #[serde(default)]
    pub e_radiation: Vec<f64>,
    /// The particle's place along the space-filling curve when the particles were last
    /// put in its order ([`crate::order`]); `u64::MAX` for one placed since. The
    /// particles are always in the order of `(order, id)`, so that any subset of them
    /// (a rank's share and its halo in a distributed run) keeps the order the whole
    /// cloud has, and with it every tie-break by index.
    #[serde(default)]
    pub order: Vec<u64>,
    /// Whether the particle is another rank's, held as a neighbour of this rank's own
    /// (a distributed run): it is stepped with them, but not counted, and not kept.
    #[serde(skip)]
    pub halo: Vec<bool>,
    /// Next id to hand out on insertion.
    pub next_id: u64,
}

/// The f64 fields, listed once: this drives copying, removal and reordering.
macro_rules! scalar_fields {
    ($($f:ident),* $(,)?) => {
        impl Particles {
            /// Words in one packed particle.
            pub const PACKED_WORDS: usize = 4 + [$(stringify!($f)),*].len();

            /// Every f64 field, so that bulk operations treat them all alike.
            fn scalar_fields_mut(&mut self) -> [&mut Vec<f64>; [$(stringify!($f)),*].len()] {
                [$(&mut self.$f),*]
            }

            /// Appends particle i's words for another rank ([`Particles::PACKED_WORDS`]
            /// of them): id, material, body, place on the curve, then every f64 field
            /// bit for bit.
            pub fn pack(&self, i: usize, out: &mut Vec<u64>) {
                out.extend([self.id[i], self.material[i] as u64, self.body[i] as u64, self.order[i]]);
                $(out.push(self.$f[i].to_bits());)*
            }

            /// Appends the particle `words` from [`Particles::pack`], marked as a halo
            /// particle or as this rank's own.
            pub fn push_packed(&mut self, words: &[u64], halo: bool) {
                self.id.push(words[0]);
                self.material.push(words[1] as u16);
                self.body.push(words[2] as u32);
                self.order.push(words[3]);
                self.halo.push(halo);
                let mut rest = words[4..Self::PACKED_WORDS].iter();
                $(self.$f.push(f64::from_bits(*rest.next().expect("a whole particle")));)*
            }

            fn clone_scalars_from(&mut self, src: &Particles) {
                $(copy_in_parallel(&mut self.$f, &src.$f);)*
            }

            /// Puts the particles in the order `order` (a permutation of the indices).
            pub fn permute(&mut self, order: &[u32]) {
                fn gather<T: Copy>(v: &mut Vec<T>, order: &[u32]) {
                    *v = order.iter().map(|&k| v[k as usize]).collect();
                }
                gather(&mut self.id, order);
                gather(&mut self.material, order);
                gather(&mut self.body, order);
                gather(&mut self.order, order);
                gather(&mut self.halo, order);
                $(gather(&mut self.$f, order);)*
            }
        }
    };
}

scalar_fields!(
    mass,
    x,
    y,
    vx,
    vy,
    rho,
    e,
    p,
    c,
    h,
    h0,
    sxx,
    syy,
    sxy,
    sqq,
    eps_p,
    crack,
    ductile,
    shear,
    temperature,
    burn,
    light,
    rest_rho,
    rest_p,
    rest_gamma,
    flux,
    bphi,
    emag,
    e_electron,
    charge,
    e_ionisation,
    e_radiation,
);

/// `dst = src`, reusing `dst`'s array, copied by chunks in parallel: one thread's
/// memory copy of the state (the step makes two) held back two threads' stepping.
fn copy_in_parallel<T: Copy + Send + Sync>(dst: &mut Vec<T>, src: &[T]) {
    const CHUNK: usize = 1 << 14;
    dst.truncate(src.len());
    let kept = dst.len();
    dst.extend_from_slice(&src[kept..]);
    dst[..kept].par_chunks_mut(CHUNK).zip(src[..kept].par_chunks(CHUNK)).for_each(|(d, s)| d.copy_from_slice(s));
}

/// Field by field, so that `clone_from` reuses the arrays it overwrites (the step
/// copies the whole state twice).
impl Clone for Particles {
    fn clone(&self) -> Self {
        let mut p = Particles::default();
        p.clone_from(self);
        p
    }

    fn clone_from(&mut self, src: &Self) {
        copy_in_parallel(&mut self.id, &src.id);
        copy_in_parallel(&mut self.material, &src.material);
        copy_in_parallel(&mut self.body, &src.body);
        copy_in_parallel(&mut self.order, &src.order);
        copy_in_parallel(&mut self.halo, &src.halo);
        self.clone_scalars_from(src);
        self.next_id = src.next_id;
    }
}

/// The state of one particle, for building and for insertion.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ParticleInit {
    pub material: u16,
    pub body: u32,
    pub mass: f64,
    pub x: f64,
    pub y: f64,
    pub vx: f64,
    pub vy: f64,
    pub rho: f64,
    pub e: f64,
    pub h: f64,
    /// Stress deviator `[S_xx, S_yy, S_xy, S_θθ]` (Pa).
    pub stress: [f64; 4],
    pub eps_p: f64,
    pub crack: f64,
    pub ductile: f64,
    pub burn: f64,
    pub light: f64,
    /// Undisturbed density, pressure and Grüneisen parameter (0 for none).
    pub rest_rho: f64,
    pub rest_p: f64,
    pub rest_gamma: f64,
    /// Magnetic flux (T m²), field (T) and specific magnetic energy (J/kg). A new
    /// simulation sets the flux from the field and its cell.
    pub flux: f64,
    pub bphi: f64,
    pub emag: f64,
    /// The electrons' share of `e` (J/kg), two temperatures only.
    pub e_electron: f64,
    /// Mean ion charge and ionisation energy (J/kg), a plasma's only.
    pub charge: f64,
    pub e_ionisation: f64,
    /// The radiation's specific energy (J/kg).
    pub e_radiation: f64,
}

impl Particles {
    pub fn len(&self) -> usize {
        self.x.len()
    }

    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Appends a particle; pressure and sound speed are filled by the EOS update.
    pub fn push(&mut self, q: ParticleInit) {
        self.id.push(self.next_id);
        self.next_id += 1;
        self.order.push(u64::MAX);
        self.halo.push(false);
        self.material.push(q.material);
        self.body.push(q.body);
        self.mass.push(q.mass);
        self.x.push(q.x);
        self.y.push(q.y);
        self.vx.push(q.vx);
        self.vy.push(q.vy);
        self.rho.push(q.rho);
        self.e.push(q.e);
        self.p.push(0.0);
        self.c.push(0.0);
        self.h.push(q.h);
        self.h0.push(q.h);
        self.sxx.push(q.stress[0]);
        self.syy.push(q.stress[1]);
        self.sxy.push(q.stress[2]);
        self.sqq.push(q.stress[3]);
        self.eps_p.push(q.eps_p);
        self.crack.push(q.crack);
        self.ductile.push(q.ductile);
        self.shear.push(0.0);
        self.temperature.push(0.0);
        self.burn.push(q.burn);
        self.light.push(q.light);
        self.rest_rho.push(q.rest_rho);
        self.rest_p.push(q.rest_p);
        self.rest_gamma.push(q.rest_gamma);
        self.flux.push(q.flux);
        self.bphi.push(q.bphi);
        self.emag.push(q.emag);
        self.e_electron.push(q.e_electron);
        self.charge.push(q.charge);
        self.e_ionisation.push(q.e_ionisation);
        self.e_radiation.push(q.e_radiation);
    }

    pub fn get(&self, i: usize) -> ParticleInit {
        ParticleInit {
            material: self.material[i],
            body: self.body[i],
            mass: self.mass[i],
            x: self.x[i],
            y: self.y[i],
            vx: self.vx[i],
            vy: self.vy[i],
            rho: self.rho[i],
            e: self.e[i],
            h: self.h[i],
            stress: [self.sxx[i], self.syy[i], self.sxy[i], self.sqq[i]],
            eps_p: self.eps_p[i],
            crack: self.crack[i],
            ductile: self.ductile[i],
            burn: self.burn[i],
            light: self.light[i],
            rest_rho: self.rest_rho[i],
            rest_p: self.rest_p[i],
            rest_gamma: self.rest_gamma[i],
            flux: self.flux[i],
            bphi: self.bphi[i],
            emag: self.emag[i],
            e_electron: self.e_electron[i],
            charge: self.charge[i],
            e_ionisation: self.e_ionisation[i],
            e_radiation: self.e_radiation[i],
        }
    }

    /// Overwrites particle i with `q` (its id and its h0 stay).
    pub fn set(&mut self, i: usize, q: ParticleInit) {
        self.material[i] = q.material;
        self.body[i] = q.body;
        self.mass[i] = q.mass;
        self.x[i] = q.x;
        self.y[i] = q.y;
        self.vx[i] = q.vx;
        self.vy[i] = q.vy;
        self.rho[i] = q.rho;
        self.e[i] = q.e;
        self.h[i] = q.h;
        [self.sxx[i], self.syy[i], self.sxy[i], self.sqq[i]] = q.stress;
        self.eps_p[i] = q.eps_p;
        self.crack[i] = q.crack;
        self.ductile[i] = q.ductile;
        self.burn[i] = q.burn;
        self.light[i] = q.light;
        self.rest_rho[i] = q.rest_rho;
        self.rest_p[i] = q.rest_p;
        self.rest_gamma[i] = q.rest_gamma;
        self.flux[i] = q.flux;
        self.bphi[i] = q.bphi;
        self.emag[i] = q.emag;
        self.e_electron[i] = q.e_electron;
        self.charge[i] = q.charge;
        self.e_ionisation[i] = q.e_ionisation;
        self.e_radiation[i] = q.e_radiation;
    }

    /// Removes the particles whose `remove` flag is set, keeping the order of the rest
    /// (so that results do not depend on how removals were found).
    pub fn retain(&mut self, remove: &[bool]) {
        fn keep<T: Copy>(v: &mut Vec<T>, remove: &[bool]) {
            let mut k = 0;
            for i in 0..v.len() {
                if !remove[i] {
                    v[k] = v[i];
                    k += 1;
                }
            }
            v.truncate(k);
        }
        keep(&mut self.id, remove);
        keep(&mut self.material, remove);
        keep(&mut self.body, remove);
        keep(&mut self.order, remove);
        keep(&mut self.halo, remove);
        for f in self.scalar_fields_mut() {
            keep(f, remove);
        }
    }

    /// Fills the undisturbed state and the magnetic fields of a checkpoint written
    /// before they existed (none), its places on the curve (none yet) and its halo
    /// flags (a checkpoint holds no halo).
    pub fn fill_rest_state(&mut self) {
        let n = self.len();
        self.order.resize(n, u64::MAX);
        self.halo.resize(n, false);
        for f in [
            &mut self.rest_rho,
            &mut self.rest_p,
            &mut self.rest_gamma,
            &mut self.flux,
            &mut self.bphi,
            &mut self.emag,
            &mut self.e_electron,
            &mut self.charge,
            &mut self.e_ionisation,
            &mut self.e_radiation,
        ] {
            f.resize(n, 0.0);
        }
    }

    /// Total mass (kg/m planar, kg in RZ), summed in index order.
    pub fn total_mass(&self) -> f64 {
        self.mass.iter().sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn init(x: f64) -> ParticleInit {
        ParticleInit {
            material: 0,
            mass: 1.0,
            x,
            y: 0.0,
            vx: 0.0,
            vy: 0.0,
            rho: 1.0,
            e: 1.0,
            h: 0.1,
            ..Default::default()
        }
    }

    #[test]
    fn permute_moves_every_field_together() {
        let mut p = Particles::default();
        for k in 0..4 {
            p.push(ParticleInit { e: 10.0 * k as f64, light: k as f64, body: k, ..init(k as f64) });
        }
        p.permute(&[2, 0, 3, 1]);
        assert_eq!(p.x, vec![2.0, 0.0, 3.0, 1.0]);
        assert_eq!(p.id, vec![2, 0, 3, 1]);
        assert_eq!(p.body, vec![2, 0, 3, 1]);
        assert_eq!(p.e, vec![20.0, 0.0, 30.0, 10.0]);
        assert_eq!(p.light, vec![2.0, 0.0, 3.0, 1.0]);
    }

    /// A packed particle comes back with every field, bit for bit.
    #[test]
    fn a_packed_particle_comes_back_whole() {
        let mut p = Particles::default();
        for k in 0..3 {
            p.push(ParticleInit { e: 0.1 * k as f64, light: -1.5, body: 7 + k, material: 2, ..init(k as f64 / 3.0) });
        }
        p.order[1] = 12345;
        p.sqq[1] = f64::MIN_POSITIVE;
        p.e_radiation[1] = -0.0;
        let mut words = Vec::new();
        p.pack(1, &mut words);
        assert_eq!(words.len(), Particles::PACKED_WORDS);
        let mut q = Particles::default();
        q.push_packed(&words, true);
        let mut back = Vec::new();
        q.pack(0, &mut back);
        assert_eq!(words, back);
        assert_eq!((q.id[0], q.material[0], q.body[0], q.order[0], q.halo[0]), (1, 2, 8, 12345, true));
        assert_eq!((q.x[0], q.e[0], q.e_radiation[0].to_bits()), (p.x[1], p.e[1], (-0.0f64).to_bits()));
    }

    #[test]
    fn retain_keeps_order_and_all_fields_aligned() {
        let mut p = Particles::default();
        for k in 0..5 {
            p.push(init(k as f64));
        }
        p.retain(&[false, true, false, true, false]);
        assert_eq!(p.x, vec![0.0, 2.0, 4.0]);
        assert_eq!(p.id, vec![0, 2, 4]);
        assert_eq!(p.h.len(), 3);
        assert_eq!(p.next_id, 5);
    }
}
