//! The Radiance RGBE encoder (`probelight_probe::io::hdr::encode`) read
//! back by our decoder and, independently, by the `image` crate's.

use probelight_probe::io::hdr;
use probelight_probe::HdrImage;

fn test_image(w: usize, h: usize) -> HdrImage {
    let mut img = HdrImage::new(w, h);
    for j in 0..h {
        for i in 0..w {
            // runs (constant left half of each row), ramps, a bright spot, black, a tiny value
            let p = if i < w / 2 {
                [0.25, 0.5, 1.0]
            } else {
                [i as f32 * 0.37 + 0.01, (j as f32 * 1.7).exp2() * 1e-3, ((i * 7 + j) % 5) as f32]
            };
            img.pixels[j * w + i] = p;
        }
    }
    img.pixels[0] = [0.0; 3];
    img.pixels[1] = [5000.0, 20.0, 0.001];
    img.pixels[2] = [1e-40, 0.0, 0.0];
    img
}

/// Every decoded value is within RGBE's quantisation: a bin is at most
/// `v/128` wide at the pixel's largest component `v`; our decoder returns
/// the bin's centre (error ≤ `v/256`), the `image` crate its bottom
/// (error ≤ `v/128`): `bins` is that bound in units of `v/256`.
fn check_close(a: &HdrImage, b: &HdrImage, bins: f32, what: &str) {
    assert_eq!((a.width, a.height), (b.width, b.height));
    for (k, (p, q)) in a.pixels.iter().zip(&b.pixels).enumerate() {
        let v = p[0].max(p[1]).max(p[2]);
        for c in 0..3 {
            // below 1e-32 the encoder writes black
            let tol = if v < 1e-32 { 1e-32 } else { bins * v / 256.0 + 1e-30 };
            assert!((p[c] - q[c]).abs() <= tol, "{what}: pixel {k} channel {c}: {} vs {}", p[c], q[c]);
        }
    }
}

#[test]
fn encode_round_trips_through_our_decoder_and_the_image_crate() {
    for (w, h) in [(256, 128), (7, 3), (300, 2), (8, 1)] {
        let img = test_image(w, h);
        let bytes = hdr::encode(&img);
        let ours = hdr::decode(std::path::Path::new("mem.hdr"), &bytes).unwrap();
        check_close(&img, &ours, 1.0, "our decoder");

        let theirs = image::codecs::hdr::HdrDecoder::new(std::io::Cursor::new(&bytes)).unwrap();
        let meta = theirs.metadata();
        assert_eq!((meta.width as usize, meta.height as usize), (w, h));
        let mut buf = vec![0u8; w * h * 12];
        image::ImageDecoder::read_image(theirs, &mut buf).unwrap();
        let px: Vec<f32> = buf.chunks_exact(4).map(|b| f32::from_le_bytes(b.try_into().unwrap())).collect();
        let mut other = HdrImage::new(w, h);
        for (p, q) in other.pixels.iter_mut().zip(px.chunks_exact(3)) {
            *p = [q[0], q[1], q[2]];
        }
        check_close(&img, &other, 2.0, "image crate");
    }
}

#[test]
fn runs_are_compressed() {
    let mut img = HdrImage::new(256, 4);
    img.pixels.fill([1.0, 1.0, 1.0]);
    let bytes = hdr::encode(&img);
    // header + 4 lines × (4 + 4 components × 3 runs of ≤ 127 · 2 bytes)
    assert!(bytes.len() < 200, "{} bytes for a constant image", bytes.len());
}
