//! The pixel policy fused into EXR decoding (`decode_sanitized_into`)
//! against decoding, then sanitising: the same image bit for bit and the
//! same counts, on the fast path (half, float, mixed, grey; every fast
//! compression) and the general path, and against the slow references
//! (`decode_exr_crate` + `sanitize_reference`).

mod io_support;

use exr::prelude::{Blocks, Compression, Encoding, LineOrder, Vec2};
use io_support::{assert_same, image, write_channels, Store};
use probelight_probe::io::exr as pexr;
use probelight_probe::io::{decode_image_sanitized_into, ImageReader};
use probelight_probe::sanitize::{sanitize, sanitize_reference, SanitizeStats};
use probelight_probe::HdrImage;

/// Every class of sample the policy distinguishes, for both storages: NaN
/// (quiet, negative, signalling-looking payloads), ±Inf, negatives, ±0,
/// subnormals of both signs (f32 ones flush to 0 in half; half ones, 2⁻²⁰,
/// survive), the largest finite values, and half overflow (1e5 → +Inf).
const SPECIALS: [f32; 16] = [
    f32::NAN,
    -f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    -1.0,
    -0.003,
    -0.0,
    0.0,
    1e-45,
    -1e-45,
    1.0 / 1_048_576.0, // 2^-20, a half subnormal
    -1.0 / 1_048_576.0,
    65504.0,
    1e5,
    f32::MAX,
    0.5,
];

/// A test image with the specials scattered over it (several per line, in
/// every channel, crossing the sanitiser's 1024-sample blocks).
fn dirty_image(w: usize, h: usize, seed: u64) -> HdrImage {
    let mut img = image(w, h, seed);
    for (i, p) in img.pixels.iter_mut().enumerate() {
        for (c, v) in p.iter_mut().enumerate() {
            let k = i * 3 + c;
            if k % 7 == seed as usize % 7 {
                *v = SPECIALS[(k / 7) % SPECIALS.len()];
            }
        }
    }
    img
}

fn scanlines(compression: Compression) -> Encoding {
    Encoding { compression, blocks: Blocks::ScanLines, line_order: LineOrder::Increasing }
}

/// Fused against decode-then-sanitize and against the references; returns
/// the counts.
fn check(path: &std::path::Path, what: &str, expect_fast: bool) -> SanitizeStats {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(pexr::decode_fast(path, &bytes).unwrap().is_some(), expect_fast, "{what}: fast path applies");
    // fused, into a fresh image and into a reused one of another size
    let mut fused = HdrImage::new(0, 0);
    let stats = pexr::decode_sanitized_into(path, &bytes, &mut fused).unwrap();
    let mut reused = HdrImage::new(3, 1);
    assert_eq!(decode_image_sanitized_into(path, &bytes, &mut reused).unwrap(), stats, "{what}: io-level");
    assert_same(&reused, &fused, what);
    let mut reader = ImageReader::new();
    assert_eq!(reader.read_sanitized_into(path, &mut reused).unwrap(), stats, "{what}: reader");
    assert_same(&reused, &fused, what);
    // decode, then sanitize (the separate pass)
    let mut separate = pexr::decode(path, &bytes).unwrap();
    assert_eq!(sanitize(&mut separate), stats, "{what}: counts vs separate pass");
    assert_same(&fused, &separate, what);
    // the slow references
    let mut slow = pexr::decode_exr_crate(path, &bytes).unwrap();
    assert_eq!(sanitize_reference(&mut slow), stats, "{what}: counts vs reference");
    assert_same(&fused, &slow, what);
    stats
}

#[test]
fn fused_equals_decode_then_sanitize() {
    let dir = tempfile::tempdir().unwrap();
    let stores =
        [[Store::Half, Store::Half, Store::Half], [Store::Float, Store::Float, Store::Float], [Store::Half, Store::Float, Store::Half]];
    // widths across a 1024-sample block, a partial 16-line ZIP block
    for (k, &(w, h)) in [(1usize, 1usize), (37, 21), (400, 19)].iter().enumerate() {
        let img = dirty_image(w, h, k as u64 + 1);
        for st in stores {
            for c in [Compression::Uncompressed, Compression::RLE, Compression::ZIP1, Compression::ZIP16] {
                let path = dir.path().join(format!("{w}x{h}-{st:?}-{c:?}.exr"));
                write_channels(&path, &img, &[("R", 0, st[0]), ("G", 1, st[1]), ("B", 2, st[2])], scanlines(c));
                let s = check(&path, &format!("{w}x{h} {st:?} {c:?}"), true);
                if w * h > 1 {
                    assert!(s.nan > 0 && s.inf > 0 && s.negative > 0, "{w}x{h} {st:?}: every class occurs: {s:?}");
                }
            }
            // the general path (PIZ, tiled) sanitises after decoding
            let path = dir.path().join(format!("{w}x{h}-{st:?}-piz.exr"));
            write_channels(&path, &img, &[("R", 0, st[0]), ("G", 1, st[1]), ("B", 2, st[2])], scanlines(Compression::PIZ));
            check(&path, &format!("{w}x{h} {st:?} PIZ"), false);
            let tiled = Encoding { compression: Compression::ZIP16, blocks: Blocks::Tiles(Vec2(16, 8)), line_order: LineOrder::Increasing };
            let path = dir.path().join(format!("{w}x{h}-{st:?}-tiled.exr"));
            write_channels(&path, &img, &[("R", 0, st[0]), ("G", 1, st[1]), ("B", 2, st[2])], tiled);
            check(&path, &format!("{w}x{h} {st:?} tiled"), false);
        }
    }
}

/// A grey (`Y`) file: each bad sample of the file is three samples of the
/// image, counted three times, as the separate pass counts them.
#[test]
fn fused_grey_counts_each_output_sample() {
    let dir = tempfile::tempdir().unwrap();
    let mut img = HdrImage::new(5, 2);
    for (p, &v) in img.pixels.iter_mut().zip(&[f32::NAN, -2.0, f32::INFINITY, 1.0, 0.0, -0.0, 3.0, f32::NEG_INFINITY, 2.0, -1e-45]) {
        *p = [0.0, v, 0.0];
    }
    let path = dir.path().join("y.exr");
    write_channels(&path, &img, &[("Y", 1, Store::Float)], scanlines(Compression::ZIP16));
    let s = check(&path, "grey", true);
    assert_eq!(s, SanitizeStats { nan: 3, inf: 6, negative: 6 });
}
