//! Operators that need neighbours. [`points`] holds the extended cloud that every
//! operator reads (real particles, boundary images, free-surface fictitious points);
//! [`pair_flux`] is the interface state between two particles; [`continuum`] turns
//! them into the time derivatives of equations (28)–(31); [`induction`] diffuses the
//! magnetic field through a resistive plasma.

pub mod conduction;
pub mod continuum;
pub mod exterior;
pub mod hall;
pub mod implicit;
pub mod induction;
pub mod pair_flux;
pub mod points;
pub mod radiation;
pub mod stress;
pub mod thermoelectric;
pub mod viscosity;
