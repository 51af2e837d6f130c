//! OpenEXR reading and writing: round trips, the fast path against the
//! `exr` crate, channel sets, tiled mip-maps, truncated and garbage files.

mod io_support;

use exr::prelude::{Blocks, Compression, Encoding, LineOrder};
use io_support::{assert_same, image, to_half, write_channels, write_mipmapped, Store};
use probelight_probe::io::exr::{self as pexr, ExrWriteOptions, WriteCompression, WriteSample};
use probelight_probe::io::{read_image, write_image};
use probelight_probe::{HdrImage, ProbeError};

fn scanlines(compression: Compression) -> Encoding {
    Encoding { compression, blocks: Blocks::ScanLines, line_order: LineOrder::Increasing }
}

const FAST: [Compression; 4] = [Compression::Uncompressed, Compression::RLE, Compression::ZIP1, Compression::ZIP16];

/// Our writer, every option, read back: float exactly, half as the
/// half-rounded input (the only loss half storage allows).
#[test]
fn round_trip_all_write_options() {
    let dir = tempfile::tempdir().unwrap();
    let img = image(37, 21, 1);
    for sample in [WriteSample::Half, WriteSample::Float] {
        for compression in
            [WriteCompression::None, WriteCompression::Rle, WriteCompression::Zips, WriteCompression::Zip, WriteCompression::Piz]
        {
            let path = dir.path().join(format!("{sample:?}-{compression:?}.exr"));
            pexr::write(&path, &img, ExrWriteOptions { sample, compression }).unwrap();
            let back = read_image(&path).unwrap();
            let expected = if sample == WriteSample::Half { to_half(&img) } else { img.clone() };
            assert_same(&back, &expected, &format!("{sample:?} {compression:?}"));
        }
    }
    // write_image picks EXR by extension: float ZIP.
    let path = dir.path().join("default.EXR");
    write_image(&path, &img).unwrap();
    assert_same(&read_image(&path).unwrap(), &img, "write_image .exr");
    // No temporary file is left behind.
    let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert!(names.iter().all(|n| !n.to_string_lossy().starts_with('.')), "{names:?}");
}

/// The fast path must apply to, and agree bit for bit with the `exr` crate
/// on, every scan-line layout it claims: half, float and mixed channels,
/// odd widths, one-pixel images, sizes that leave a partial 16-line ZIP
/// block, NaN/Inf/negative samples (the test values include negatives; we
/// add specials below).
#[test]
fn fast_path_matches_exr_crate() {
    let dir = tempfile::tempdir().unwrap();
    let sizes = [(1, 1), (7, 3), (33, 17), (129, 40), (2, 70)];
    let stores =
        [[Store::Half, Store::Half, Store::Half], [Store::Float, Store::Float, Store::Float], [Store::Half, Store::Float, Store::Half]];
    for (k, &(w, h)) in sizes.iter().enumerate() {
        let mut img = image(w, h, k as u64);
        img.pixels[0] = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY];
        for st in stores {
            for c in FAST {
                let path = dir.path().join(format!("{w}x{h}-{st:?}-{c:?}.exr"));
                write_channels(&path, &img, &[("R", 0, st[0]), ("G", 1, st[1]), ("B", 2, st[2])], scanlines(c));
                let bytes = std::fs::read(&path).unwrap();
                let fast = pexr::decode_fast(&path, &bytes).unwrap().expect("fast path applies");
                let reference = pexr::decode_exr_crate(&path, &bytes).unwrap();
                assert_same(&fast, &reference, &format!("{w}x{h} {st:?} {c:?}"));
                // And both agree with what was written.
                let mut expected = img.clone();
                for (p, q) in expected.pixels.iter_mut().zip(&img.pixels) {
                    for ch in 0..3 {
                        if matches!(st[ch], Store::Half) {
                            p[ch] = half::f16::from_f32(q[ch]).to_f32();
                        }
                    }
                }
                assert!(fast.pixels[0][0].is_nan());
                assert_eq!(&fast.pixels[1..], &expected.pixels[1..], "{w}x{h} {st:?} {c:?}");
            }
        }
    }
}

/// Decreasing line order stores chunks bottom first; the offset table still
/// indexes by y.
#[test]
fn decreasing_line_order() {
    let dir = tempfile::tempdir().unwrap();
    let img = image(19, 37, 9);
    for c in FAST {
        let path = dir.path().join(format!("dec-{c:?}.exr"));
        let enc = Encoding { compression: c, blocks: Blocks::ScanLines, line_order: LineOrder::Decreasing };
        write_channels(&path, &img, &[("R", 0, Store::Float), ("G", 1, Store::Float), ("B", 2, Store::Float)], enc);
        let bytes = std::fs::read(&path).unwrap();
        let fast = pexr::decode_fast(&path, &bytes).unwrap().expect("fast path applies");
        assert_same(&fast, &img, &format!("decreasing {c:?}"));
    }
}

/// The other compressions go through the exr crate and still read back.
#[test]
fn general_path_compressions() {
    let dir = tempfile::tempdir().unwrap();
    let img = image(64, 40, 3);
    let half = to_half(&img);
    for c in [Compression::PIZ, Compression::PXR24, Compression::B44, Compression::B44A] {
        let path = dir.path().join(format!("{c:?}.exr"));
        write_channels(&path, &img, &[("R", 0, Store::Half), ("G", 1, Store::Half), ("B", 2, Store::Half)], scanlines(c));
        let bytes = std::fs::read(&path).unwrap();
        assert!(pexr::decode_fast(&path, &bytes).unwrap().is_none(), "{c:?} is not a fast-path compression");
        let back = read_image(&path).unwrap();
        if matches!(c, Compression::PIZ | Compression::PXR24) {
            // Lossless for half (PXR24 only rounds float to 24 bits).
            assert_same(&back, &half, &format!("{c:?}"));
        } else {
            // B44 is lossy: 4x4 blocks of halves quantised in the log domain
            // with 6-bit differences; the OpenEXR docs bound the error by a
            // few percent of the block's range. Check a loose relative bound.
            let max_err = back
                .pixels
                .iter()
                .zip(&half.pixels)
                .flat_map(|(p, q)| (0..3).map(move |c| (p[c] - q[c]).abs() / (q[c].abs() + 1.0)))
                .fold(0.0f32, f32::max);
            assert!(max_err < 0.5, "{c:?}: max relative error {max_err}");
        }
    }
}

#[test]
fn tiled_mipmapped_reads_level_zero() {
    let dir = tempfile::tempdir().unwrap();
    for (w, h, tile) in [(64, 32, 16), (37, 23, 8)] {
        let img = image(w, h, 5);
        for c in [Compression::Uncompressed, Compression::ZIP16, Compression::PIZ] {
            let path = dir.path().join(format!("mip-{w}x{h}-{c:?}.exr"));
            write_mipmapped(&path, &img, tile, c);
            let back = read_image(&path).unwrap();
            assert_same(&back, &to_half(&img), &format!("mip {w}x{h} {c:?}"));
        }
    }
}

#[test]
fn channel_sets() {
    let dir = tempfile::tempdir().unwrap();
    let img = image(9, 5, 2);
    let p = |n: &str| dir.path().join(n);
    let enc = scanlines(Compression::ZIP16);
    // RGBA: alpha ignored.
    write_channels(
        &p("rgba.exr"),
        &img,
        &[("R", 0, Store::Float), ("G", 1, Store::Float), ("B", 2, Store::Float), ("A", 3, Store::Float)],
        enc,
    );
    assert_same(&read_image(p("rgba.exr")).unwrap(), &img, "RGBA");
    // Channels given in B, G, R order (files store them sorted anyway).
    write_channels(&p("bgr.exr"), &img, &[("B", 2, Store::Float), ("G", 1, Store::Float), ("R", 0, Store::Float)], enc);
    assert_same(&read_image(p("bgr.exr")).unwrap(), &img, "BGR");
    // Y only: grey.
    write_channels(&p("y.exr"), &img, &[("Y", 1, Store::Float)], enc);
    let grey = read_image(p("y.exr")).unwrap();
    assert!(grey.pixels.iter().zip(&img.pixels).all(|(g, q)| *g == [q[1]; 3]));
    // The exr-crate path agrees on grey (tiled forces it).
    let tiled =
        Encoding { compression: Compression::ZIP16, blocks: Blocks::Tiles(exr::prelude::Vec2(4, 4)), line_order: LineOrder::Increasing };
    write_channels(&p("y-tiled.exr"), &img, &[("Y", 1, Store::Half)], tiled);
    let grey_t = read_image(p("y-tiled.exr")).unwrap();
    assert!(grey_t.pixels.iter().zip(&img.pixels).all(|(g, q)| *g == [half::f16::from_f32(q[1]).to_f32(); 3]));
    // Missing B: a Channels error naming the file and listing what is there.
    write_channels(&p("rg.exr"), &img, &[("R", 0, Store::Float), ("G", 1, Store::Float)], enc);
    let err = read_image(p("rg.exr")).unwrap_err();
    assert!(matches!(&err, ProbeError::Channels { found, .. } if found == &["G", "R"]), "{err}");
    let msg = err.to_string();
    assert!(msg.contains("rg.exr") && msg.contains("G, R"), "{msg}");
    // Unrelated channels only.
    write_channels(&p("z.exr"), &img, &[("Z", 0, Store::Float)], enc);
    assert!(matches!(read_image(p("z.exr")), Err(ProbeError::Channels { .. })));
}

fn assert_error_names_file(result: Result<HdrImage, ProbeError>, name: &str, what: &str) -> ProbeError {
    let err = result.expect_err(what);
    assert!(err.to_string().contains(name), "{what}: {err}");
    err
}

/// Cutting a valid file anywhere gives an error naming the file, never a
/// panic or a silently short image.
#[test]
fn truncated_files_error() {
    let dir = tempfile::tempdir().unwrap();
    let img = image(40, 33, 4);
    let mut cases = Vec::new();
    for c in [Compression::Uncompressed, Compression::ZIP16, Compression::PIZ] {
        let path = dir.path().join(format!("full-{c:?}.exr"));
        write_channels(&path, &img, &[("R", 0, Store::Half), ("G", 1, Store::Half), ("B", 2, Store::Half)], scanlines(c));
        cases.push(path);
    }
    let mip = dir.path().join("full-mip.exr");
    write_mipmapped(&mip, &img, 16, Compression::ZIP16);
    cases.push(mip);
    for path in cases {
        let bytes = std::fs::read(&path).unwrap();
        let n = bytes.len();
        for cut in [0, 3, 4, 8, 20, 100, 300, n / 3, n / 2, n - 100, n - 9, n - 1] {
            let cut_path = dir.path().join(format!("cut{cut}-{}", path.file_name().unwrap().to_string_lossy()));
            std::fs::write(&cut_path, &bytes[..cut]).unwrap();
            let name = cut_path.file_name().unwrap().to_string_lossy().to_string();
            let err = assert_error_names_file(read_image(&cut_path), &name, &format!("{name} cut at {cut} of {n}"));
            if cut > 300 {
                assert!(matches!(err, ProbeError::Truncated { .. }), "{name}: {err}");
            }
        }
    }
}

/// Random bytes after a valid magic, flipped bytes in the header and data,
/// and plain garbage: errors, no panic.
#[test]
fn garbage_files_error() {
    let dir = tempfile::tempdir().unwrap();
    let img = image(24, 20, 6);
    let path = dir.path().join("ok.exr");
    write_channels(&path, &img, &[("R", 0, Store::Half), ("G", 1, Store::Half), ("B", 2, Store::Half)], scanlines(Compression::ZIP16));
    let good = std::fs::read(&path).unwrap();
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 33) as usize
    };
    let bad = dir.path().join("bad.exr");
    // Magic plus noise.
    let mut noise = pexr::MAGIC.to_vec();
    noise.extend((0..4000).map(|_| rnd() as u8));
    std::fs::write(&bad, &noise).unwrap();
    assert_error_names_file(read_image(&bad), "bad.exr", "magic + noise");
    // Not an image at all.
    std::fs::write(&bad, b"hello, this is not an image").unwrap();
    let err = assert_error_names_file(read_image(&bad), "bad.exr", "text");
    assert!(matches!(err, ProbeError::UnknownFormat { .. }), "{err}");
    // Corrupted bytes anywhere: either an error or an image of the right
    // size (a flipped sample byte is valid data), never a panic.
    for _ in 0..300 {
        let mut b = good.clone();
        for _ in 0..1 + rnd() % 4 {
            let i = rnd() % b.len();
            b[i] ^= 1 << (rnd() % 8);
        }
        if let Ok(img) = pexr::decode(&bad, &b) {
            assert_eq!(img.pixels.len(), img.width * img.height);
        }
    }
}

#[test]
fn missing_file_is_not_found() {
    let err = read_image("/nonexistent/dir/probe.exr").unwrap_err();
    assert!(matches!(err, ProbeError::NotFound { .. }), "{err}");
    assert!(err.to_string().contains("/nonexistent/dir/probe.exr"));
}

/// Decoding into a reused image (the per-frame path) gives the same pixels
/// whatever the buffer held before, and resizes a buffer of the wrong size.
#[test]
fn decode_into_reuses_and_resizes() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (image(31, 9, 1), image(31, 9, 2));
    let (pa, pb) = (dir.path().join("a.exr"), dir.path().join("b.exr"));
    let opts = ExrWriteOptions { sample: WriteSample::Float, compression: WriteCompression::Zip };
    pexr::write(&pa, &a, opts).unwrap();
    pexr::write(&pb, &b, opts).unwrap();
    let mut reader = probelight_probe::io::ImageReader::new();
    let mut buf = HdrImage::new(3, 3);
    reader.read_into(&pa, &mut buf).unwrap();
    assert_same(&buf, &a, "resized");
    let ptr = buf.pixels.as_ptr();
    reader.read_into(&pb, &mut buf).unwrap();
    assert_same(&buf, &b, "reused");
    assert_eq!(ptr, buf.pixels.as_ptr(), "same-size frame decodes in place");
}
