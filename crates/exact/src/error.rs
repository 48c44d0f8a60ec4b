//! L1 error norms of particle data against an exact profile.
//!
//! A particle solution is a set of samples `(x_i, f_i)` of a field at the particle
//! positions. On an interval `[a, b]` (closed; a particle on an end point counts) the L1
//! error `∫_a^b |f − f_exact| dx` is approximated in two ways:
//!
//! * [`l1_error`], unweighted:
//!   `L1 = (b − a) · (1/N) Σ_{i: a ≤ x_i ≤ b} |f_i − f_exact(x_i)|`, the mean absolute error
//!   of the `N` particles in the interval times its length. This is a quadrature of the
//!   integral when the particles are roughly uniformly spaced in `x`, as they are in the
//!   initial state of the verification problems (and stay, to first order, away from
//!   strong compressions).
//! * [`l1_error_weighted`], weighted: each particle carries a weight `w_i ≥ 0`, its share of
//!   length/area/volume (e.g. its current volume),
//!   `L1 = (b − a) · Σ_i w_i |f_i − f_exact(x_i)| / Σ_i w_i`, sums over the particles in
//!   the interval. This is the weighted mean error times the interval length, which stays
//!   a faithful quadrature when the particle spacing is non-uniform.
//!
//! Both have the units of `f` times the units of `x` (e.g. kg/m³ · m for density against
//! position); divide by `b − a` for the mean error. A NaN particle value gives a NaN norm.

use std::fmt;

/// Why an L1 error could not be computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum L1Error {
    /// The interval must have finite end points with `a < b`.
    InvalidInterval { a: f64, b: f64 },
    /// A particle position is not finite, so it cannot be placed in or out of the interval.
    NonFinitePosition { index: usize, position: f64 },
    /// A weight of a particle in the interval is negative or not finite.
    InvalidWeight { index: usize, weight: f64 },
    /// No particle lies in the interval (or all their weights are zero).
    EmptyInterval,
}

impl fmt::Display for L1Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidInterval { a, b } => {
                write!(f, "interval [{a}, {b}] must be finite with a < b")
            }
            Self::NonFinitePosition { index, position } => {
                write!(f, "particle {index} has a non-finite position {position}")
            }
            Self::InvalidWeight { index, weight } => {
                write!(f, "particle {index} has weight {weight}; weights must be finite and non-negative")
            }
            Self::EmptyInterval => write!(f, "no particle (with positive weight) in the interval"),
        }
    }
}

impl std::error::Error for L1Error {}

fn check_interval((a, b): (f64, f64)) -> Result<(), L1Error> {
    if a.is_finite() && b.is_finite() && a < b {
        Ok(())
    } else {
        Err(L1Error::InvalidInterval { a, b })
    }
}

/// `(b − a) · mean_{a ≤ x_i ≤ b} |f_i − exact(x_i)|` over `values = [(x_i, f_i)]`.
pub fn l1_error(values: &[(f64, f64)], exact: impl Fn(f64) -> f64, interval: (f64, f64)) -> Result<f64, L1Error> {
    check_interval(interval)?;
    let (a, b) = interval;
    let mut sum = 0.0;
    let mut count = 0_usize;
    for (index, &(x, f)) in values.iter().enumerate() {
        if !x.is_finite() {
            return Err(L1Error::NonFinitePosition { index, position: x });
        }
        if (a..=b).contains(&x) {
            sum += (f - exact(x)).abs();
            count += 1;
        }
    }
    if count == 0 {
        return Err(L1Error::EmptyInterval);
    }
    Ok((b - a) * sum / count as f64)
}

/// `(b − a) · Σ w_i |f_i − exact(x_i)| / Σ w_i` over the particles of
/// `values = [(x_i, f_i, w_i)]` with `a ≤ x_i ≤ b`.
pub fn l1_error_weighted(
    values: &[(f64, f64, f64)],
    exact: impl Fn(f64) -> f64,
    interval: (f64, f64),
) -> Result<f64, L1Error> {
    check_interval(interval)?;
    let (a, b) = interval;
    let mut sum = 0.0;
    let mut total_weight = 0.0;
    for (index, &(x, f, w)) in values.iter().enumerate() {
        if !x.is_finite() {
            return Err(L1Error::NonFinitePosition { index, position: x });
        }
        if (a..=b).contains(&x) {
            if !(w.is_finite() && w >= 0.0) {
                return Err(L1Error::InvalidWeight { index, weight: w });
            }
            sum += w * (f - exact(x)).abs();
            total_weight += w;
        }
    }
    if total_weight <= 0.0 {
        return Err(L1Error::EmptyInterval);
    }
    Ok((b - a) * sum / total_weight)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unweighted_norm_of_a_constant_offset() {
        // f − f_exact = 0.5 everywhere: L1 = 0.5 · (b − a) = 1.
        let values: Vec<(f64, f64)> = (0..=20).map(|i| (0.1 * i as f64, 0.5)).collect();
        let l1 = l1_error(&values, |_| 0.0, (0.0, 2.0)).unwrap();
        assert!((l1 - 1.0).abs() < 1e-15, "{l1}");
    }

    #[test]
    fn unweighted_norm_uses_only_particles_in_the_interval() {
        // Errors 1, 2, 3 at x = 1, 2, 3; only x = 2 and 3 lie in [1.5, 3]: mean 2.5, L1 3.75.
        let values = [(1.0, 1.0), (2.0, 2.0), (3.0, 3.0), (4.0, 100.0)];
        let l1 = l1_error(&values, |_| 0.0, (1.5, 3.0)).unwrap();
        assert!((l1 - 3.75).abs() < 1e-15, "{l1}");
    }

    #[test]
    fn unweighted_norm_approximates_the_integral() {
        // |x − x²| against 0 on [0, 1]: ∫ x − x² dx = 1/6; midpoints of 1000 cells.
        let n = 1000;
        let values: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let x = (i as f64 + 0.5) / n as f64;
                (x, x * x)
            })
            .collect();
        let l1 = l1_error(&values, |x| x, (0.0, 1.0)).unwrap();
        assert!((l1 - 1.0 / 6.0).abs() < 1e-6, "{l1}");
    }

    #[test]
    fn weighted_norm_weights_the_errors() {
        // Errors 1 (weight 3) and 5 (weight 1) on [0, 2]: (3 + 5)/4 · 2 = 4.
        let values = [(0.5, 1.0, 3.0), (1.5, 5.0, 1.0), (2.5, 7.0, -1.0)];
        let l1 = l1_error_weighted(&values, |_| 0.0, (0.0, 2.0)).unwrap();
        assert!((l1 - 4.0).abs() < 1e-15, "{l1}");
    }

    #[test]
    fn weighted_norm_of_non_uniform_particles_approximates_the_integral() {
        // Cells clustered towards x = 0 (x = s², s uniform), value x² against 0 on [0, 1]:
        // the weights are the cell lengths, ∫ x² dx = 1/3.
        let n = 2000;
        let values: Vec<(f64, f64, f64)> = (0..n)
            .map(|i| {
                let (s0, s1) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
                let x = 0.5 * (s0 * s0 + s1 * s1);
                (x, x * x, s1 * s1 - s0 * s0)
            })
            .collect();
        let l1 = l1_error_weighted(&values, |_| 0.0, (0.0, 1.0)).unwrap();
        assert!((l1 - 1.0 / 3.0).abs() < 1e-6, "{l1}");
    }

    #[test]
    fn bad_input_is_an_error() {
        let values = [(0.5, 1.0)];
        assert_eq!(l1_error(&values, |_| 0.0, (1.0, 0.0)), Err(L1Error::InvalidInterval { a: 1.0, b: 0.0 }));
        assert_eq!(l1_error(&values, |_| 0.0, (2.0, 3.0)), Err(L1Error::EmptyInterval));
        assert!(matches!(
            l1_error(&[(f64::NAN, 1.0)], |_| 0.0, (0.0, 1.0)),
            Err(L1Error::NonFinitePosition { index: 0, .. })
        ));
        assert_eq!(
            l1_error_weighted(&[(0.5, 1.0, -1.0)], |_| 0.0, (0.0, 1.0)),
            Err(L1Error::InvalidWeight { index: 0, weight: -1.0 })
        );
        assert_eq!(l1_error_weighted(&[(0.5, 1.0, 0.0)], |_| 0.0, (0.0, 1.0)), Err(L1Error::EmptyInterval));
    }
}
