//! Animated GIFs from already rendered pictures.
//!
//! [`gif`] reads PNG (or any format the `image` crate decodes here) frames
//! of identical size and writes them as a looping animated GIF, atomically.
//! Each frame is quantised to its own 256-colour palette.

use std::path::{Path, PathBuf};

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame};

use crate::{atomic, PictureError};

/// Quantiser speed passed to the GIF encoder (1 = best, 30 = fastest).
const QUANTISER_SPEED: i32 = 10;

/// Writes the pictures `frames`, in order, as a looping animated GIF to
/// `out`, showing each for `delay_ms` milliseconds (GIF stores
/// hundredths of a second). All pictures must have the same size.
pub fn gif(frames: &[PathBuf], out: &Path, delay_ms: u16) -> Result<(), PictureError> {
    if frames.is_empty() {
        return Err(PictureError::Invalid("an animation needs at least one frame".to_string()));
    }
    let mut encoded = Vec::new();
    {
        let mut encoder = GifEncoder::new_with_speed(&mut encoded, QUANTISER_SPEED);
        encoder.set_repeat(Repeat::Infinite)?;
        let mut size = None;
        for path in frames {
            let picture = image::open(path)?.to_rgba8();
            let dims = picture.dimensions();
            match size {
                None => size = Some(dims),
                Some(first) if first != dims => {
                    return Err(PictureError::Invalid(format!(
                        "{} is {}×{} but the first frame is {}×{}",
                        path.display(),
                        dims.0,
                        dims.1,
                        first.0,
                        first.1
                    )))
                }
                Some(_) => {}
            }
            let delay = Delay::from_numer_denom_ms(u32::from(delay_ms), 1);
            encoder.encode_frame(Frame::from_parts(picture, 0, 0, delay))?;
        }
    }
    atomic::write(out, &encoded)?;
    Ok(())
}
