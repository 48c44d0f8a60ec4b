//! PNG line plots: profiles against an exact solution, diagnostics against
//! time.
//!
//! [`render_lines`] draws several [`Series`] on common axes, each as a line
//! or as point markers, with light grid lines, a legend (when any series has
//! a label), and a linear or logarithmic y axis. Series colours come from the
//! Tableau 10 qualitative palette in order. Non-finite points (and, on a log
//! axis, points with y ≤ 0) are skipped; lines break there.

use std::path::Path;

use plotters::element::{Circle, PathElement};
use plotters::style::{Color, RGBColor};

use crate::canvas::{Align, Canvas, Text, CAP_HEIGHT, DESCENT};
use crate::picture::{Colormap, BACKGROUND};
use crate::ticks::{self, Ticks};
use crate::{atomic, PictureError};

/// Size of the plots in pixels.
pub const WIDTH: u32 = 1200;
/// Size of the plots in pixels.
pub const HEIGHT: u32 = 900;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesStyle {
    /// A connected line (for exact solutions and time histories).
    Line,
    /// A filled marker per point (for particle values).
    Points,
}

/// One data series.
#[derive(Debug, Clone, Copy)]
pub struct Series<'a> {
    /// Legend text; empty to leave the series out of the legend.
    pub label: &'a str,
    /// Abscissae.
    pub x: &'a [f64],
    /// Ordinates, one per abscissa.
    pub y: &'a [f64],
    /// Line or points.
    pub style: SeriesStyle,
}

/// Renders `series` as a line plot (1200 × 900) and writes the PNG to
/// `path` atomically. `x_label` and `y_label` should include the unit, e.g.
/// `x [m]`, `ρ [kg/m³]`.
pub fn render_lines(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    log_y: bool,
) -> Result<(), PictureError> {
    let png = render(title, x_label, y_label, series, log_y)?;
    atomic::write(path, &png)?;
    Ok(())
}

/// Sizes in output pixels.
struct Metrics {
    fs_tick: f64,
    fs_label: f64,
    fs_title: f64,
    fs_legend: f64,
    margin: f64,
    tick_len: f64,
    pad: f64,
    line: f64,
    series_line: f64,
    marker: f64,
}

const METRICS: Metrics = Metrics {
    fs_tick: 21.0,
    fs_label: 24.0,
    fs_title: 27.0,
    fs_legend: 20.0,
    margin: 18.0,
    tick_len: 7.0,
    pad: 7.0,
    line: 1.5,
    series_line: 2.5,
    marker: 4.0,
};

/// A linear or logarithmic axis mapping data values onto a pixel span.
#[derive(Clone, Copy)]
struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
}

impl Axis {
    /// Fraction of the way from `lo` to `hi`.
    fn frac(&self, v: f64) -> f64 {
        if self.log {
            (v.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln())
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }

    fn ticks(&self, target: f64) -> Ticks {
        if self.log {
            ticks::log(self.lo, self.hi, target)
        } else {
            ticks::linear_auto(self.lo, self.hi, target)
        }
    }
}

/// Data range of the usable points, padded by 4 % (in log space for a log
/// axis) and widened when degenerate.
fn axis_for(values: impl Iterator<Item = f64>, log: bool) -> Option<Axis> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if lo > hi {
        return None;
    }
    let axis = if log {
        let (a, b) = (lo.log10(), hi.log10());
        let (a, b) = if a == b { (a - 0.5, b + 0.5) } else { (a, b) };
        let pad = 0.04 * (b - a);
        Axis { lo: 10f64.powf(a - pad), hi: 10f64.powf(b + pad), log }
    } else {
        let (a, b) = if lo == hi {
            let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.05 };
            (lo - d, hi + d)
        } else {
            (lo, hi)
        };
        let pad = 0.04 * (b - a);
        Axis { lo: a - pad, hi: b + pad, log }
    };
    let valid = axis.lo.is_finite() && axis.hi.is_finite() && axis.lo < axis.hi;
    (valid && (!log || axis.lo > 0.0)).then_some(axis)
}

fn render(title: &str, x_label: &str, y_label: &str, series: &[Series], log_y: bool) -> Result<Vec<u8>, PictureError> {
    if series.is_empty() {
        return Err(PictureError::Invalid("no series to plot".to_string()));
    }
    for s in series {
        if s.x.len() != s.y.len() {
            return Err(PictureError::Invalid(format!(
                "series {:?} has {} x values but {} y values",
                s.label,
                s.x.len(),
                s.y.len()
            )));
        }
    }
    let usable = |x: f64, y: f64| x.is_finite() && y.is_finite() && (!log_y || y > 0.0);
    let points = || series.iter().flat_map(|s| s.x.iter().zip(s.y)).filter(|(x, y)| usable(**x, **y));
    let no_data = || PictureError::Invalid("no series has a plottable point".to_string());
    let x_axis = axis_for(points().map(|(x, _)| *x), false).ok_or_else(no_data)?;
    let y_axis = axis_for(points().map(|(_, y)| *y), log_y).ok_or_else(no_data)?;

    let mut canvas = Canvas::new(WIDTH, HEIGHT)?;
    let m = &METRICS;
    let (w, h) = (f64::from(WIDTH), f64::from(HEIGHT));
    let label_h = (CAP_HEIGHT + DESCENT + 0.06) * m.fs_label;
    let top = m.margin + (CAP_HEIGHT + DESCENT + 0.06) * m.fs_title + 2.5 * m.pad;
    let bottom_h = m.tick_len + m.pad + CAP_HEIGHT * m.fs_tick + 1.5 * m.pad + label_h + m.margin;
    let bottom = h - bottom_h;
    let ph = bottom - top;
    let y_ticks = y_axis.ticks((ph / 90.0).clamp(3.0, 10.0));
    let y_tick_w = canvas.max_text_width(&y_ticks.labels, m.fs_tick)?;
    let left = m.margin + label_h + m.pad + y_tick_w + m.pad + m.tick_len;
    let mut x_ticks = x_axis.ticks(((w - left) / 130.0).clamp(3.0, 10.0));
    let last_x = x_ticks.labels.last().map_or("", String::as_str);
    let right = w - m.margin - (canvas.text_width(last_x, m.fs_tick)? / 2.0).max(m.pad);
    // Thin out x ticks until their labels do not collide.
    let widest = canvas.max_text_width(&x_ticks.labels, m.fs_tick)?;
    let mut target = ((right - left) / 130.0).clamp(3.0, 10.0);
    while x_ticks.values.len() > 2
        && (right - left) / (x_ticks.values.len() as f64) < widest + 3.0 * m.pad
        && target > 2.0
    {
        target -= 1.0;
        x_ticks = x_axis.ticks(target);
    }

    let px = |v: f64| left + x_axis.frac(v) * (right - left);
    let py = |v: f64| bottom - y_axis.frac(v) * (bottom - top);
    let grid = [232, 232, 232];
    let black = [0, 0, 0];
    let half = m.line / 2.0;
    let mut texts = Vec::new();
    for (v, label) in x_ticks.values.iter().zip(&x_ticks.labels) {
        let x = px(*v);
        if !(left - 0.5..=right + 0.5).contains(&x) {
            continue;
        }
        canvas.fill_rect(x - 0.5, top, x + 0.5, bottom, grid);
        canvas.fill_rect(x - half, bottom, x + half, bottom + m.tick_len, black);
        let baseline = bottom + m.tick_len + m.pad + CAP_HEIGHT * m.fs_tick;
        texts.push(Text::new(label.clone(), m.fs_tick, x, baseline, Align::Center));
    }
    for (v, label) in y_ticks.values.iter().zip(&y_ticks.labels) {
        let y = py(*v);
        if !(top - 0.5..=bottom + 0.5).contains(&y) {
            continue;
        }
        canvas.fill_rect(left, y - 0.5, right, y + 0.5, grid);
        canvas.fill_rect(left - m.tick_len, y - half, left, y + half, black);
        let baseline = y + CAP_HEIGHT * m.fs_tick / 2.0;
        texts.push(Text::new(label.clone(), m.fs_tick, left - m.tick_len - m.pad, baseline, Align::Right));
    }
    if let Some(mult) = &x_ticks.multiplier {
        let baseline = bottom + m.tick_len + m.pad + CAP_HEIGHT * m.fs_tick + 1.5 * m.pad + CAP_HEIGHT * m.fs_label;
        texts.push(Text::new(mult.clone(), m.fs_tick, right, baseline, Align::Right));
    }
    if let Some(mult) = &y_ticks.multiplier {
        texts.push(Text::new(mult.clone(), m.fs_tick, left, top - m.pad, Align::Left));
    }

    // Series, clipped to the plot area by construction of the axis ranges.
    let k = f64::from(canvas.k());
    let color_of = |i: usize| {
        let c = Colormap::Qualitative.sample(i as f64);
        RGBColor(c[0], c[1], c[2])
    };
    canvas.with_plotters(|root| {
        let ss = |x: f64, y: f64| ((x * k).round() as i32, (y * k).round() as i32);
        for (i, s) in series.iter().enumerate() {
            let color = color_of(i);
            match s.style {
                SeriesStyle::Line => {
                    let style = color.stroke_width((m.series_line * k).round() as u32);
                    let mut run: Vec<(i32, i32)> = Vec::new();
                    for (&x, &y) in s.x.iter().zip(s.y).chain(std::iter::once((&f64::NAN, &f64::NAN))) {
                        if usable(x, y) {
                            run.push(ss(px(x), py(y)));
                        } else if !run.is_empty() {
                            root.draw(&PathElement::new(std::mem::take(&mut run), style)).map_err(|e| e.to_string())?;
                        }
                    }
                }
                SeriesStyle::Points => {
                    let r = (m.marker * k).round() as i32;
                    for (&x, &y) in s.x.iter().zip(s.y) {
                        if usable(x, y) {
                            root.draw(&Circle::new(ss(px(x), py(y)), r, color.filled())).map_err(|e| e.to_string())?;
                        }
                    }
                }
            }
        }
        Ok(())
    })?;
    canvas.stroke_rect(left, top, right, bottom, m.line, black);

    // Legend in the corner of the plot that hides the fewest points (upper right first).
    let entries: Vec<(usize, &Series)> = series.iter().enumerate().filter(|(_, s)| !s.label.is_empty()).collect();
    if !entries.is_empty() {
        let labels: Vec<String> = entries.iter().map(|(_, s)| s.label.to_string()).collect();
        let text_w = canvas.max_text_width(&labels, m.fs_legend)?;
        let row = 1.5 * m.fs_legend;
        let sample_w = 36.0;
        let box_w = m.pad * 2.0 + sample_w + m.pad * 1.5 + text_w + m.pad * 2.0;
        let box_h = row * entries.len() as f64 + m.pad * 1.5;
        let (x_left, x_right) = (left + m.pad * 2.0, right - m.pad * 2.0 - box_w);
        let (y_top, y_bottom) = (top + m.pad * 2.0, bottom - m.pad * 2.0 - box_h);
        let hidden = |&(x0, y0): &(f64, f64)| {
            let inside = |x: &f64, y: &f64| (x0..=x0 + box_w).contains(&px(*x)) && (y0..=y0 + box_h).contains(&py(*y));
            points().filter(|(x, y)| inside(x, y)).count()
        };
        let corners = [(x_right, y_top), (x_left, y_top), (x_right, y_bottom), (x_left, y_bottom)];
        let (bx0, by0) = corners.into_iter().min_by_key(hidden).unwrap_or((x_right, y_top));
        let bx1 = bx0 + box_w;
        canvas.fill_rect(bx0, by0, bx1, by0 + box_h, BACKGROUND);
        canvas.stroke_rect(bx0, by0, bx1, by0 + box_h, 1.0, [160, 160, 160]);
        let sample_x = bx0 + m.pad * 2.0;
        for (row_i, ((i, s), label)) in entries.iter().zip(labels).enumerate() {
            let cy = by0 + m.pad * 0.75 + row * (row_i as f64 + 0.5);
            let c = Colormap::Qualitative.sample(*i as f64);
            match s.style {
                SeriesStyle::Line => canvas.fill_rect(
                    sample_x,
                    cy - m.series_line / 2.0,
                    sample_x + sample_w,
                    cy + m.series_line / 2.0,
                    c,
                ),
                SeriesStyle::Points => {
                    let cx = sample_x + sample_w / 2.0;
                    canvas.with_plotters(|root| {
                        let r = (m.marker * k).round() as i32;
                        let centre = ((cx * k).round() as i32, (cy * k).round() as i32);
                        root.draw(&Circle::new(centre, r, color_of(*i).filled())).map_err(|e| e.to_string())
                    })?;
                }
            }
            let baseline = cy + CAP_HEIGHT * m.fs_legend / 2.0;
            texts.push(Text::new(label, m.fs_legend, sample_x + sample_w + m.pad * 1.5, baseline, Align::Left));
        }
    }

    texts.push(Text::new(
        title,
        m.fs_title,
        (left + right) / 2.0,
        top - 2.5 * m.pad - DESCENT * m.fs_title,
        Align::Center,
    ));
    texts.push(Text::new(
        x_label,
        m.fs_label,
        (left + right) / 2.0,
        bottom + m.tick_len + m.pad + CAP_HEIGHT * m.fs_tick + 1.5 * m.pad + CAP_HEIGHT * m.fs_label,
        Align::Center,
    ));
    texts.push(Text::vertical(
        y_label,
        m.fs_label,
        left - m.tick_len - m.pad - y_tick_w - m.pad - DESCENT * m.fs_label,
        (top + bottom) / 2.0,
    ));
    canvas.draw_texts(&texts)?;
    canvas.into_png()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_pad_and_widen() {
        let a = axis_for([1.0, 3.0].into_iter(), false).unwrap();
        assert!(a.lo < 1.0 && a.hi > 3.0);
        let a = axis_for([2.0, 2.0].into_iter(), false).unwrap();
        assert!(a.lo < 2.0 && a.hi > 2.0);
        let a = axis_for([1e-3, 1e3].into_iter(), true).unwrap();
        assert!(a.lo < 1e-3 && a.hi > 1e3);
        assert!(axis_for(std::iter::empty(), false).is_none());
    }
}
