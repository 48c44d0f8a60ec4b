//! Exact sums of `f64`: every term added without rounding into a fixed-point integer
//! that spans the whole exponent range, rounded once, to the nearest `f64`, when read.
//! The sum of a set of numbers is then the same bits in any order and any grouping:
//! over threads, and over the ranks of a distributed run, whose partial sums are added
//! word by word ([`ExactSum::words`], [`ExactSum::value_of_words`]). After Neal's (2015)
//! "small superaccumulator", simplified: 32 bits of the integer in each 64-bit limb,
//! so that 2³⁰ terms can be added before a carry pass. A sum that is a subnormal number
//! may be rounded twice (it is not one of a run's totals).

/// Bits of the integer per limb.
const LIMB_BITS: u32 = 32;
/// A finite `f64` is a 53-bit integer times 2^(s − 1074), 0 ≤ s ≤ 2045: 2 098 bits,
/// and a limb above them for the carries and the sign.
const LIMBS: usize = 67;
/// Words of [`ExactSum::words`]: the limbs and a flag for infinities and NaNs.
pub const WORDS: usize = LIMBS + 1;
/// Terms added between carry passes (each limb gains less than 2³² a term).
const CARRY_EVERY: u32 = 1 << 30;

#[derive(Clone, Debug, PartialEq)]
pub struct ExactSum {
    limbs: [i64; LIMBS],
    added: u32,
    /// The infinities and NaNs added, summed as `f64` (they make the sum theirs).
    special: f64,
}

impl Default for ExactSum {
    fn default() -> ExactSum {
        ExactSum { limbs: [0; LIMBS], added: 0, special: 0.0 }
    }
}

impl ExactSum {
    /// Adds `v`, exactly.
    pub fn add(&mut self, v: f64) {
        if !v.is_finite() {
            self.special += v;
            return;
        }
        let bits = v.to_bits();
        let exponent = ((bits >> 52) & 0x7ff) as u32;
        let mut significand = bits & ((1 << 52) - 1);
        let shift = if exponent == 0 {
            0
        } else {
            significand |= 1 << 52;
            exponent - 1
        };
        if significand == 0 {
            return;
        }
        let (limb, offset) = ((shift / LIMB_BITS) as usize, shift % LIMB_BITS);
        let wide = (significand as u128) << offset;
        let negative = bits >> 63 == 1;
        for k in 0..3 {
            let part = ((wide >> (LIMB_BITS * k as u32)) & 0xffff_ffff) as i64;
            self.limbs[limb + k] += if negative { -part } else { part };
        }
        self.added += 1;
        if self.added == CARRY_EVERY {
            self.carry();
        }
    }

    /// Adds every term of `other`.
    pub fn merge(&mut self, other: &ExactSum) {
        self.carry();
        let mut other = other.clone();
        other.carry();
        for (a, b) in self.limbs.iter_mut().zip(&other.limbs) {
            *a += b;
        }
        self.special += other.special;
        self.carry();
    }

    /// Moves each limb's carry into the next: every limb but the last in [0, 2³²).
    fn carry(&mut self) {
        for k in 0..LIMBS - 1 {
            let c = self.limbs[k] >> LIMB_BITS;
            self.limbs[k] -= c << LIMB_BITS;
            self.limbs[k + 1] += c;
        }
        self.added = 0;
    }

    /// The sum as words that ranks add, word by word, to sum their partial sums (fewer
    /// than 2³¹ of them): the limbs, carried (each below 2³² but the last), and a last
    /// word that is 1 where an infinity or a NaN was added.
    pub fn words(&self) -> [i64; WORDS] {
        let mut s = self.clone();
        s.carry();
        let mut words = [0; WORDS];
        words[..LIMBS].copy_from_slice(&s.limbs);
        words[LIMBS] = !s.is_finite() as i64;
        words
    }

    /// The sum of sums whose [`ExactSum::words`] were added into `words`, rounded: NaN
    /// where any took an infinity or a NaN.
    pub fn value_of_words(words: &[i64]) -> f64 {
        if words[LIMBS] > 0 {
            return f64::NAN;
        }
        let mut s = ExactSum { limbs: words[..LIMBS].try_into().expect("a sum's limbs"), added: 0, special: 0.0 };
        s.carry();
        s.value()
    }

    /// Whether no infinity or NaN was added.
    pub fn is_finite(&self) -> bool {
        self.special == 0.0
    }

    /// The sum, rounded to the nearest `f64` (ties to even).
    pub fn value(&self) -> f64 {
        if self.special != 0.0 || self.special.is_nan() {
            return self.special;
        }
        let mut s = self.clone();
        s.carry();
        let negative = s.limbs[LIMBS - 1] < 0;
        if negative {
            s.limbs.iter_mut().for_each(|l| *l = -*l);
            s.carry();
        }
        let Some(top) = s.limbs.iter().rposition(|&l| l != 0) else { return 0.0 };
        let limb = |k: isize| if k >= 0 { s.limbs[k as usize] as u128 } else { 0 };
        let t = top as isize;
        // The top three limbs (65 or more significant bits), and a sticky bit for what
        // lies below them, which the rounding to 53 bits then sees.
        let mut window = (limb(t) << 64) | (limb(t - 1) << 32) | limb(t - 2);
        if top >= 3 && s.limbs[..top - 2].iter().any(|&l| l != 0) {
            window |= 1;
        }
        let magnitude = scale(window as f64, LIMB_BITS as i32 * (t as i32 - 2) - 1074);
        if negative {
            -magnitude
        } else {
            magnitude
        }
    }
}

/// `v 2^k`, exactly where the result is a normal number.
fn scale(mut v: f64, mut k: i32) -> f64 {
    let power = |k: i32| f64::from_bits(((k + 1023) as u64) << 52);
    while k > 1000 {
        v *= power(1000);
        k -= 1000;
    }
    while k < -1000 {
        v *= power(-1000);
        k += 1000;
    }
    v * power(k)
}

/// `Σ values`, exactly, then rounded once.
pub fn exact_sum(values: impl IntoIterator<Item = f64>) -> f64 {
    let mut s = ExactSum::default();
    values.into_iter().for_each(|v| s.add(v));
    s.value()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_that_rounding_loses_come_out_exact() {
        assert_eq!(exact_sum([1e308, 1.0, -1e308]), 1.0);
        // Ten tenths: 0.9999999999999999 summed in order.
        assert_eq!(exact_sum([0.1; 10]), 1.0);
        assert_eq!(exact_sum([f64::MAX, f64::MAX, -f64::MAX]), f64::MAX);
        assert_eq!(exact_sum([5e-324, 5e-324]), 1e-323);
        assert_eq!(exact_sum([-2.5, 1.0]), -1.5);
        assert_eq!(exact_sum([]), 0.0);
        assert!(exact_sum([1.0, f64::NAN]).is_nan());
        assert_eq!(exact_sum([1.0, f64::INFINITY]), f64::INFINITY);
    }

    #[test]
    fn the_sum_is_the_integers_sum_rounded_once() {
        // Terms k 2^-20 with |k| < 2^60: their sum is an integer times 2^-20, exact in
        // i128, and `as f64` rounds it to nearest.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..50 {
            let ks: Vec<i64> = (0..1000).map(|_| (next() >> 4) as i64 - (1 << 59)).collect();
            let terms: Vec<f64> = ks.iter().map(|&k| k as f64 * 2f64.powi(-20)).collect();
            let exact: i128 = terms.iter().map(|&t| (t * 2f64.powi(20)) as i128).sum();
            assert_eq!(exact_sum(terms.iter().copied()), exact as f64 * 2f64.powi(-20));
        }
    }

    #[test]
    fn any_order_and_grouping_gives_the_same_bits() {
        let terms: Vec<f64> = (0..5000).map(|i| ((i * 7919) % 1013) as f64 * 1.1f64.powi(i % 300 - 150)).collect();
        let whole = exact_sum(terms.iter().copied());
        let backwards = exact_sum(terms.iter().rev().copied());
        let mut parts: Vec<ExactSum> = terms
            .chunks(333)
            .map(|c| {
                let mut s = ExactSum::default();
                c.iter().for_each(|&v| s.add(v));
                s
            })
            .collect();
        let mut merged = parts.pop().expect("a part");
        parts.iter().for_each(|p| merged.merge(p));
        // As ranks add their words.
        let mut words = [0i64; WORDS];
        for c in terms.chunks(777) {
            let mut s = ExactSum::default();
            c.iter().for_each(|&v| s.add(v));
            for (a, b) in words.iter_mut().zip(s.words()) {
                *a += b;
            }
        }
        assert_eq!(whole.to_bits(), backwards.to_bits());
        assert_eq!(whole.to_bits(), merged.value().to_bits());
        assert_eq!(whole.to_bits(), ExactSum::value_of_words(&words).to_bits());
        let mut infinite = ExactSum::default();
        infinite.add(f64::INFINITY);
        words.iter_mut().zip(infinite.words()).for_each(|(a, b)| *a += b);
        assert!(ExactSum::value_of_words(&words).is_nan());
        // And within the rounding of the plain sum.
        let plain: f64 = terms.iter().sum();
        assert!((whole - plain).abs() <= 1e-12 * whole.abs());
    }
}
