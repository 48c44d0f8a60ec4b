//! A supersampled RGB drawing surface shared by pictures and line plots.
//!
//! Everything is drawn at `k` times the output resolution (k = 2 for
//! pictures up to 6 megapixels, 1 above) and box-filtered down when the
//! PNG is encoded, which anti-aliases disc edges, lines and text alike.
//! Callers work in output-pixel coordinates (floats); the canvas scales them.
//!
//! Text uses DejaVu Sans, embedded through the `dejavu` crate and registered
//! with plotters' `ab_glyph` font backend, so no system font is needed.

use std::io::Cursor;
use std::sync::OnceLock;

use image::codecs::png::PngEncoder;
use image::{ExtendedColorType, ImageEncoder};
use plotters::coord::Shift;
use plotters::prelude::{BitMapBackend, DrawingArea, IntoDrawingArea, IntoFont, RGBColor};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontStyle, FontTransform, TextStyle};

use crate::PictureError;

/// Family name under which the embedded font is registered.
const FONT_FAMILY: &str = "hefp DejaVu Sans";

/// DejaVu Sans cap height as a fraction of the font size used by plotters'
/// ab_glyph backend (which scales so that ascent − descent = size):
/// 1493 / (1901 + 483) font units.
pub(crate) const CAP_HEIGHT: f64 = 0.626;
/// Descender depth in the same units: 483 / 2384.
pub(crate) const DESCENT: f64 = 0.203;
/// plotters' ab_glyph backend puts the baseline this far (× size) below the
/// top of the text anchor box.
const BASELINE_OFFSET: f64 = 0.5;

/// Smallest and largest accepted picture side, in pixels.
pub(crate) const MIN_SIDE: u32 = 64;
pub(crate) const MAX_SIDE: u32 = 8192;

/// Registers the embedded font once per process.
fn ensure_font() -> Result<(), PictureError> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, dejavu::sans::regular())
                .map_err(|_| "the embedded DejaVu Sans font could not be parsed".to_string())
        })
        .clone()
        .map_err(PictureError::Drawing)
}

/// Horizontal alignment of a text item relative to its anchor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Align {
    Left,
    Center,
    Right,
}

/// One piece of black text to draw.
#[derive(Debug, Clone)]
pub(crate) struct Text {
    pub text: String,
    /// Font size in output pixels.
    pub size: f64,
    /// Horizontal text: anchor x. Vertical text: x of the baseline.
    pub x: f64,
    /// Horizontal text: y of the baseline. Vertical text: centre y.
    pub y: f64,
    /// Alignment along the reading direction (vertical text is always centred).
    pub align: Align,
    /// Rotated by 90° counter-clockwise (reads bottom to top).
    pub vertical: bool,
}

impl Text {
    /// Horizontal black text with its baseline at `y`.
    pub fn new(text: impl Into<String>, size: f64, x: f64, y: f64, align: Align) -> Self {
        Text { text: text.into(), size, x, y, align, vertical: false }
    }

    /// Black text reading bottom to top, centred on `y`, with its baseline
    /// at `x` (so the letters extend to the left of `x`).
    pub fn vertical(text: impl Into<String>, size: f64, x: f64, y: f64) -> Self {
        Text { vertical: true, ..Text::new(text, size, x, y, Align::Center) }
    }
}

/// The drawing surface.
pub(crate) struct Canvas {
    /// Output size in pixels.
    width: u32,
    height: u32,
    /// Supersampling factor.
    k: u32,
    /// RGB bytes at `k×` resolution, row-major.
    buf: Vec<u8>,
}

impl Canvas {
    /// A white canvas of `width × height` output pixels.
    pub fn new(width: u32, height: u32) -> Result<Self, PictureError> {
        for (what, v) in [("width", width), ("height", height)] {
            if !(MIN_SIDE..=MAX_SIDE).contains(&v) {
                return Err(PictureError::Invalid(format!(
                    "picture {what} {v} is outside {MIN_SIDE}..={MAX_SIDE} pixels"
                )));
            }
        }
        ensure_font()?;
        let k = if u64::from(width) * u64::from(height) <= 6_000_000 { 2 } else { 1 };
        let len = (width * k) as usize * (height * k) as usize * 3;
        Ok(Canvas { width, height, k, buf: vec![255; len] })
    }

    /// The supersampling factor.
    pub fn k(&self) -> u32 {
        self.k
    }

    /// Size of the supersampled buffer.
    pub fn ss_size(&self) -> (u32, u32) {
        (self.width * self.k, self.height * self.k)
    }

    /// Mutable RGB bytes of the supersampled buffer.
    pub fn pixels_mut(&mut self) -> &mut [u8] {
        &mut self.buf
    }

    /// Supersampled pixel index of an output coordinate (rounded, clamped).
    pub fn ss(&self, v: f64, max: u32) -> u32 {
        let s = (v * f64::from(self.k)).round();
        if s.is_nan() || s <= 0.0 {
            0
        } else {
            (s as u32).min(max)
        }
    }

    /// Fills the rectangle `[x0, x1) × [y0, y1)` (output pixels).
    pub fn fill_rect(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, color: [u8; 3]) {
        let (w, h) = self.ss_size();
        let (x0, x1) = (self.ss(x0.min(x1), w), self.ss(x0.max(x1), w));
        let (y0, y1) = (self.ss(y0.min(y1), h), self.ss(y0.max(y1), h));
        for y in y0..y1 {
            let row = (y as usize * w as usize) * 3;
            for x in x0..x1 {
                let i = row + x as usize * 3;
                self.buf[i..i + 3].copy_from_slice(&color);
            }
        }
    }

    /// Draws the outline of a rectangle with lines of `width` output pixels
    /// centred on its edges.
    pub fn stroke_rect(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, width: f64, color: [u8; 3]) {
        let h = width / 2.0;
        self.fill_rect(x0 - h, y0 - h, x1 + h, y0 + h, color);
        self.fill_rect(x0 - h, y1 - h, x1 + h, y1 + h, color);
        self.fill_rect(x0 - h, y0 - h, x0 + h, y1 + h, color);
        self.fill_rect(x1 - h, y0 - h, x1 + h, y1 + h, color);
    }

    /// Width of `text` at `size` output pixels.
    pub fn text_width(&self, text: &str, size: f64) -> Result<f64, PictureError> {
        let k = f64::from(self.k);
        let font = (FONT_FAMILY, size * k).into_font();
        let (w, _) =
            font.box_size(text).map_err(|e| PictureError::Drawing(format!("measuring text {text:?}: {e:?}")))?;
        Ok(f64::from(w) / k)
    }

    /// Widest of several texts at `size`.
    pub fn max_text_width<'a>(
        &self,
        texts: impl IntoIterator<Item = &'a String>,
        size: f64,
    ) -> Result<f64, PictureError> {
        texts.into_iter().try_fold(0.0f64, |m, t| Ok(m.max(self.text_width(t, size)?)))
    }

    /// Runs plotters drawing code on the supersampled buffer. Coordinates
    /// inside `draw` are supersampled pixels; see [`Canvas::k`].
    pub fn with_plotters<F>(&mut self, draw: F) -> Result<(), PictureError>
    where
        F: FnOnce(&DrawingArea<BitMapBackend<'_>, Shift>) -> Result<(), String>,
    {
        let size = self.ss_size();
        let root = BitMapBackend::with_buffer_and_format(&mut self.buf, size)
            .map_err(|e| PictureError::Drawing(e.to_string()))?
            .into_drawing_area();
        draw(&root).map_err(PictureError::Drawing)?;
        root.present().map_err(|e| PictureError::Drawing(e.to_string()))
    }

    /// Draws text items, in black.
    pub fn draw_texts(&mut self, items: &[Text]) -> Result<(), PictureError> {
        let k = f64::from(self.k);
        self.with_plotters(|root| {
            for t in items {
                if t.text.is_empty() {
                    continue;
                }
                let size = t.size * k;
                let font = (FONT_FAMILY, size).into_font();
                let color = RGBColor(0, 0, 0);
                let (style, pos) = if t.vertical {
                    let style = TextStyle::from(font.transform(FontTransform::Rotate270))
                        .color(&color)
                        .pos(Pos::new(HPos::Center, VPos::Top));
                    (style, (t.x * k - BASELINE_OFFSET * size, t.y * k))
                } else {
                    let h = match t.align {
                        Align::Left => HPos::Left,
                        Align::Center => HPos::Center,
                        Align::Right => HPos::Right,
                    };
                    let style = TextStyle::from(font).color(&color).pos(Pos::new(h, VPos::Top));
                    (style, (t.x * k, t.y * k - BASELINE_OFFSET * size))
                };
                let pos = (pos.0.round() as i32, pos.1.round() as i32);
                root.draw_text(&t.text, &style, pos).map_err(|e| format!("drawing text {:?}: {e}", t.text))?;
            }
            Ok(())
        })
    }

    /// Box-filters down to the output size and encodes as PNG.
    pub fn into_png(self) -> Result<Vec<u8>, PictureError> {
        let rgb = self.downsample();
        let mut png = Vec::new();
        PngEncoder::new(Cursor::new(&mut png)).write_image(&rgb, self.width, self.height, ExtendedColorType::Rgb8)?;
        Ok(png)
    }

    /// The output-resolution RGB bytes.
    fn downsample(&self) -> Vec<u8> {
        let k = self.k as usize;
        let (w, h) = (self.width as usize, self.height as usize);
        if k == 1 {
            return self.buf.clone();
        }
        let ss_w = w * k;
        let n = (k * k) as u32;
        let mut out = vec![0u8; w * h * 3];
        for y in 0..h {
            for x in 0..w {
                let mut sum = [0u32; 3];
                for sy in 0..k {
                    let row = ((y * k + sy) * ss_w + x * k) * 3;
                    for px in self.buf[row..row + 3 * k].chunks_exact(3) {
                        for (s, &b) in sum.iter_mut().zip(px) {
                            *s += u32::from(b);
                        }
                    }
                }
                let o = (y * w + x) * 3;
                for (dst, s) in out[o..o + 3].iter_mut().zip(sum) {
                    // Rounded mean of k² bytes, always ≤ 255.
                    *dst = ((s + n / 2) / n) as u8;
                }
            }
        }
        out
    }
}
