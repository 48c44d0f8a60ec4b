//! Tick positions and tick labels for axes and colour bars.
//!
//! Linear axes get ticks at multiples of a "nice" step (1, 2 or 5 × 10ᵏ);
//! labels carry just enough decimals for that step, use a true minus sign, and
//! move a common power of ten into a separate "×10ⁿ" multiplier when the
//! numbers would otherwise be very large or very small. Logarithmic axes get
//! ticks at decades ("10ⁿ"), or at 1-2-5 steps when the range spans less
//! than two decades.

/// Tick values with their labels and an optional common multiplier label.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Ticks {
    /// Tick positions in data units.
    pub values: Vec<f64>,
    /// One label per tick (already divided by the multiplier, if any).
    pub labels: Vec<String>,
    /// A label like "×10⁶" that applies to all tick labels.
    pub multiplier: Option<String>,
}

/// Most ticks ever produced for one axis; guards against absurd ranges.
const MAX_TICKS: i64 = 200;

/// The smallest of 1, 2, 5 × 10ᵏ that is at least `raw` (1 for bad input).
pub(crate) fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let e = raw.log10().floor();
    let base = 10f64.powf(e);
    let m = raw / base;
    let f = if m <= 1.0 + 1e-9 {
        1.0
    } else if m <= 2.0 + 1e-9 {
        2.0
    } else if m <= 5.0 + 1e-9 {
        5.0
    } else {
        10.0
    };
    f * base
}

/// Ticks at multiples of `step` within `[lo, hi]`.
pub(crate) fn linear(lo: f64, hi: f64, step: f64) -> Ticks {
    let values = multiples(lo, hi, step);
    let (labels, multiplier) = linear_labels(&values, step);
    Ticks { values, labels, multiplier }
}

/// Ticks within `[lo, hi]` with roughly `target` intervals.
pub(crate) fn linear_auto(lo: f64, hi: f64, target: f64) -> Ticks {
    linear(lo, hi, nice_step((hi - lo) / target.max(1.0)))
}

/// Multiples of `step` in `[lo, hi]`, at most [`MAX_TICKS`] of them.
fn multiples(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && step.is_finite() && step > 0.0 && hi >= lo) {
        return Vec::new();
    }
    let i0 = (lo / step - 1e-9).ceil();
    let i1 = (hi / step + 1e-9).floor();
    if !(i0.is_finite() && i1.is_finite()) || i1 - i0 > MAX_TICKS as f64 {
        return Vec::new();
    }
    // In range after the check above.
    let (i0, i1) = (i0 as i64, i1 as i64);
    (i0..=i1).map(|i| i as f64 * step).collect()
}

/// Labels for ticks at multiples of `step`, plus an optional multiplier.
fn linear_labels(values: &[f64], step: f64) -> (Vec<String>, Option<String>) {
    let max_abs = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let e = if max_abs > 0.0 { max_abs.log10().floor() as i32 } else { 0 };
    let exponent = (!(-3..5).contains(&e)).then_some(e);
    let scale = exponent.map_or(1.0, |e| 10f64.powi(-e));
    let scaled_step = step * scale;
    let decimals =
        if scaled_step >= 1.0 - 1e-9 { 0 } else { (-(scaled_step.log10() + 1e-9).floor()).clamp(0.0, 15.0) as usize };
    let labels = values
        .iter()
        .map(|v| {
            let v = v * scale;
            // Ticks at zero may carry rounding noise like -1e-17.
            let v = if v.abs() < scaled_step * 1e-6 { 0.0 } else { v };
            typographic_minus(&format!("{v:.decimals$}"))
        })
        .collect();
    (labels, exponent.map(|e| format!("×10{}", superscript(e))))
}

/// Ticks for a logarithmic axis over `[lo, hi]` (both > 0), about `target`
/// of them.
pub(crate) fn log(lo: f64, hi: f64, target: f64) -> Ticks {
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return Ticks { values: Vec::new(), labels: Vec::new(), multiplier: None };
    }
    let (l0, l1) = (lo.log10(), hi.log10());
    let k0 = (l0 - 1e-9).ceil() as i64;
    let k1 = (l1 + 1e-9).floor() as i64;
    if k1 - k0 >= 1 {
        let count = k1 - k0 + 1;
        let every = ((count as f64 / target.max(1.0)).ceil() as i64).max(1);
        let ks: Vec<i64> = (k0..=k1).filter(|k| (k - k0) % every == 0).collect();
        return Ticks {
            values: ks.iter().map(|&k| exact_decimal(1, k)).collect(),
            labels: ks.iter().map(|&k| format!("10{}", superscript(k as i32))).collect(),
            multiplier: None,
        };
    }
    let mut values = Vec::new();
    for k in (l0.floor() as i64)..=(l1.ceil() as i64) {
        for m in [1, 2, 5] {
            let v = exact_decimal(m, k);
            if v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9) {
                values.push(v);
            }
        }
    }
    if values.len() >= 2 {
        let labels = values.iter().map(|&v| compact(v)).collect();
        return Ticks { values, labels, multiplier: None };
    }
    linear_auto(lo, hi, target)
}

/// The double nearest to `m × 10ᵏ` (parsing avoids the rounding noise of
/// repeated multiplication, so it prints as a short decimal).
fn exact_decimal(m: i64, k: i64) -> f64 {
    format!("{m}e{k}").parse().unwrap_or(f64::NAN)
}

/// A short label for one value: plain decimal between 10⁻³ and 10⁵,
/// otherwise "m×10ⁿ".
pub(crate) fn compact(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return typographic_minus(&format!("{v}"));
    }
    let e = v.abs().log10().floor() as i32;
    if (-3..5).contains(&e) {
        typographic_minus(&format!("{}", round_sig(v, 6)))
    } else {
        let m = round_sig(v / 10f64.powi(e), 6);
        typographic_minus(&format!("{m}×10{}", superscript(e)))
    }
}

/// `v` rounded to `digits` (≥ 1) significant digits.
fn round_sig(v: f64, digits: usize) -> f64 {
    format!("{:.*e}", digits.saturating_sub(1), v).parse().unwrap_or(v)
}

/// Replaces ASCII hyphen-minus with the typographic minus sign U+2212.
pub(crate) fn typographic_minus(s: &str) -> String {
    s.replace('-', "\u{2212}")
}

/// An integer in Unicode superscript digits, e.g. -3 → "⁻³".
pub(crate) fn superscript(n: i32) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            '9' => '⁹',
            other => other,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps() {
        assert_eq!(nice_step(0.7), 1.0);
        assert_eq!(nice_step(1.3), 2.0);
        assert_eq!(nice_step(3.0), 5.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert!((nice_step(0.013) - 0.02).abs() < 1e-15);
    }

    #[test]
    fn linear_labels_have_matching_decimals() {
        let t = linear(-1.0, 1.0, 0.5);
        assert_eq!(t.labels, ["−1.0", "−0.5", "0.0", "0.5", "1.0"]);
        assert_eq!(t.multiplier, None);
        let t = linear(0.0, 3.0e9, 1.0e9);
        assert_eq!(t.labels, ["0", "1", "2", "3"]);
        assert_eq!(t.multiplier.as_deref(), Some("×10⁹"));
    }

    #[test]
    fn log_ticks_use_decades_or_125() {
        let t = log(1e-3, 10.0, 8.0);
        assert_eq!(t.labels, ["10⁻³", "10⁻²", "10⁻¹", "10⁰", "10¹"]);
        let t = log(0.15, 1.2, 8.0);
        assert_eq!(t.labels, ["0.2", "0.5", "1"]);
    }

    #[test]
    fn bad_ranges_give_no_ticks() {
        assert!(linear(1.0, 0.0, 0.1).values.is_empty());
        assert!(linear(0.0, f64::INFINITY, 0.1).values.is_empty());
        assert!(linear(0.0, 1.0, 1e-300).values.is_empty());
        assert!(log(-1.0, 1.0, 5.0).values.is_empty());
    }
}
