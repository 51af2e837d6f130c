//! Rendered frames and their files: linear RGBA in memory ([`RgbaImage`]),
//! OpenEXR (linear, with alpha) and PNG (display-referred) on disk.
//!
//! # Alpha
//!
//! `A` is the virtual object's coverage of the pixel (1 inside, fractional
//! at supersampled edges). With [`Backdrop::Transparent`](crate::Backdrop)
//! the colour is *premultiplied* (OpenEXR's convention) and the ground
//! plane's shadow is carried as a black matte, `A = 1 − shadow ratio`, so
//! `out = fg + (1 − A)·plate` (Porter–Duff *over*) reproduces the
//! differential-rendering result `plate · ratio` on the floor. With an
//! opaque backdrop (environment or plate) the colour already holds the full
//! composite and `A` is a holdout matte of the object alone.
//!
//! # Files
//!
//! The codecs live in the probe crate: EXR through
//! [`probelight_probe::io::exr::write_rgba`] / [`read_rgba`](probelight_probe::io::exr::read_rgba),
//! PNG through [`write_atomic`](probelight_probe::io::write_atomic), so
//! every file is written the same way (temporary file, fsync, rename).

use std::path::Path;

use probelight_probe::ProbeError;

use crate::tonemap::DisplayTransform;
use crate::RenderError;

/// A linear RGBA float image, row-major, row 0 on top.
#[derive(Debug, Clone, PartialEq)]
pub struct RgbaImage {
    /// Width, pixels.
    pub width: usize,
    /// Height, pixels.
    pub height: usize,
    /// `width · height` pixels: linear radiance R, G, B and coverage A.
    pub pixels: Vec<[f32; 4]>,
}

impl RgbaImage {
    /// A transparent black image.
    pub fn new(width: usize, height: usize) -> Self {
        Self { width, height, pixels: vec![[0.0; 4]; width * height] }
    }

    /// Pixel `(x, y)`.
    pub fn get(&self, x: usize, y: usize) -> [f32; 4] {
        self.pixels[y * self.width + x]
    }

    /// Box-filter reduction by an integer `factor` (supersampling resolve):
    /// each output pixel is the mean of a `factor × factor` block, colour and
    /// alpha alike (so premultiplied colour stays premultiplied).
    /// Requires both dimensions divisible by `factor`.
    pub fn downsample(&self, factor: usize) -> RgbaImage {
        assert!(factor >= 1 && self.width.is_multiple_of(factor) && self.height.is_multiple_of(factor));
        if factor == 1 {
            return self.clone();
        }
        let (w, h) = (self.width / factor, self.height / factor);
        let inv = 1.0 / (factor * factor) as f32;
        let mut out = RgbaImage::new(w, h);
        for y in 0..h {
            for x in 0..w {
                let mut acc = [0.0f32; 4];
                for dy in 0..factor {
                    for dx in 0..factor {
                        let p = self.get(x * factor + dx, y * factor + dy);
                        (0..4).for_each(|k| acc[k] += p[k]);
                    }
                }
                out.pixels[y * w + x] = acc.map(|v| v * inv);
            }
        }
        out
    }

    /// Display-referred 8-bit RGBA: colour through `transform`; alpha
    /// quantised linearly. With `straight` the colour is first divided by
    /// alpha (PNG stores straight, not premultiplied, alpha).
    pub fn to_rgba8(&self, transform: &DisplayTransform, straight: bool) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.pixels.len() * 4);
        for p in &self.pixels {
            let a = p[3].clamp(0.0, 1.0);
            let s = if straight && a > 0.0 { 1.0 / a } else { 1.0 };
            for v in &p[..3] {
                out.push(transform.apply_u8(v * s));
            }
            out.push((a * 255.0 + 0.5) as u8);
        }
        out
    }
}

/// Writes linear RGBA as a 32-bit float, ZIP-compressed scan-line OpenEXR
/// file (channels `A`, `B`, `G`, `R`), atomically
/// ([`probelight_probe::io::exr::write_rgba`]). No exposure, no tone curve:
/// the values are the rendered radiance.
pub fn write_exr_rgba(path: &Path, image: &RgbaImage) -> Result<(), RenderError> {
    check_size(path, image)?;
    probelight_probe::io::exr::write_rgba(path, image.width, image.height, &image.pixels)?;
    Ok(())
}

/// Reads the first RGBA layer of an OpenEXR file (missing alpha reads as 1),
/// e.g. to check a rendered frame or to load a plate with a matte
/// ([`probelight_probe::io::exr::read_rgba`]).
pub fn read_exr_rgba(path: &Path) -> Result<RgbaImage, RenderError> {
    let (width, height, pixels) = probelight_probe::io::exr::read_rgba(path)?;
    Ok(RgbaImage { width, height, pixels })
}

/// Writes an 8-bit sRGB PNG through `transform`, atomically: RGB when
/// `with_alpha` is false, else RGBA with straight alpha.
pub fn write_png(path: &Path, image: &RgbaImage, transform: &DisplayTransform, with_alpha: bool) -> Result<(), RenderError> {
    check_size(path, image)?;
    let rgba = image.to_rgba8(transform, with_alpha);
    let (data, color) = if with_alpha {
        (rgba, image::ExtendedColorType::Rgba8)
    } else {
        (rgba.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect(), image::ExtendedColorType::Rgb8)
    };
    encode_png(path, &data, image.width, image.height, color)
}

/// Writes 8-bit pixels (`color` = RGB8 or RGBA8) as PNG, atomically.
pub fn encode_png(path: &Path, data: &[u8], width: usize, height: usize, color: image::ExtendedColorType) -> Result<(), RenderError> {
    use image::ImageEncoder;
    probelight_probe::io::write_atomic(path, |w| {
        image::codecs::png::PngEncoder::new(w)
            .write_image(data, width as u32, height as u32, color)
            .map_err(|e| ProbeError::Write { path: path.to_path_buf(), reason: e.to_string() })
    })?;
    Ok(())
}

/// Reads an 8-bit PNG as RGBA8 `(width, height, pixels)` (golden images).
pub fn read_png_rgba8(path: &Path) -> Result<(usize, usize, Vec<u8>), RenderError> {
    let img = image::open(path).map_err(|e| RenderError::Image { path: path.to_path_buf(), reason: e.to_string() })?;
    let rgba = img.to_rgba8();
    Ok((rgba.width() as usize, rgba.height() as usize, rgba.into_raw()))
}

fn check_size(path: &Path, image: &RgbaImage) -> Result<(), RenderError> {
    if image.width == 0 || image.height == 0 || image.pixels.len() != image.width * image.height {
        return Err(RenderError::Image {
            path: path.to_path_buf(),
            reason: format!("image is {}x{} with {} pixels", image.width, image.height, image.pixels.len()),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn downsample_averages_blocks() {
        let mut im = RgbaImage::new(4, 2);
        for (i, p) in im.pixels.iter_mut().enumerate() {
            *p = [i as f32, 0.0, 1.0, if i % 2 == 0 { 1.0 } else { 0.0 }];
        }
        let d = im.downsample(2);
        assert_eq!((d.width, d.height), (2, 1));
        assert_eq!(d.pixels[0], [(0.0 + 1.0 + 4.0 + 5.0) / 4.0, 0.0, 1.0, 0.5]);
        assert_eq!(d.pixels[1], [(2.0 + 3.0 + 6.0 + 7.0) / 4.0, 0.0, 1.0, 0.5]);
    }

    /// EXR round trip through the probe crate's RGBA writer and reader and
    /// its RGB decoder, exact for f32.
    #[test]
    fn exr_rgba_roundtrip() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("a.exr");
        let mut im = RgbaImage::new(3, 2);
        for (i, px) in im.pixels.iter_mut().enumerate() {
            *px = [i as f32 * 1.5, 100.0 + i as f32, -0.25, i as f32 / 5.0];
        }
        write_exr_rgba(&p, &im).unwrap();
        assert_eq!(read_exr_rgba(&p).unwrap(), im);
        // the probe crate's reader sees the same colour
        let rgb = probelight_probe::io::read_image(&p).unwrap();
        assert_eq!(rgb.get(2, 1), [7.5, 105.0, -0.25]);
    }

    #[test]
    fn png_straight_alpha() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("a.png");
        let mut im = RgbaImage::new(2, 1);
        im.pixels = vec![[0.25, 0.25, 0.25, 0.5], [1.0, 0.0, 0.0, 1.0]];
        write_png(&p, &im, &DisplayTransform::default(), true).unwrap();
        let (w, h, px) = read_png_rgba8(&p).unwrap();
        assert_eq!((w, h), (2, 1));
        let half = (srgb(0.5) * 255.0 + 0.5) as u8;
        assert_eq!(&px[..4], &[half, half, half, 128]);
        assert_eq!(&px[4..], &[255, 0, 0, 255]);
        fn srgb(c: f32) -> f32 {
            crate::tonemap::srgb_oetf(c)
        }
    }
}
