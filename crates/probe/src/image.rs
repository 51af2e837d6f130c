//! The in-memory HDR frame.

use crate::pixels::Pixels;

/// A linear-light RGB image, `f32` per channel, rows top to bottom,
/// pixels interleaved `[r, g, b]`.
#[derive(Debug, Clone, PartialEq)]
pub struct HdrImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `width * height` pixels, row-major, row 0 on top: an owned `Vec`
    /// or a frame of a mapped raw file ([`Pixels`]; both dereference to
    /// `[[f32; 3]]`).
    pub pixels: Pixels,
}

impl HdrImage {
    /// A black image.
    pub fn new(width: usize, height: usize) -> Self {
        Self { width, height, pixels: vec![[0.0; 3]; width * height].into() }
    }
    /// An image of `pixels` (`width * height` of them, row-major).
    pub fn from_pixels(width: usize, height: usize, pixels: impl Into<Pixels>) -> Self {
        Self { width, height, pixels: pixels.into() }
    }
    /// Pixel at column `x`, row `y`.
    #[inline]
    pub fn get(&self, x: usize, y: usize) -> [f32; 3] {
        self.pixels[y * self.width + x]
    }
    /// Mutable pixel at column `x`, row `y`.
    #[inline]
    pub fn get_mut(&mut self, x: usize, y: usize) -> &mut [f32; 3] {
        &mut self.pixels[y * self.width + x]
    }
}
