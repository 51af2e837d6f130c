//! Radiance RGBE and PFM files written by hand in the tests, format
//! sniffing by magic bytes, truncation and garbage.

mod io_support;

use io_support::{assert_same, image};
use probelight_probe::io::{read_image, write_image, ImageFormat};
use probelight_probe::{HdrImage, ProbeError};

// ---------------------------------------------------------------- RGBE ---

/// Radiance `setcolr`: m = max component = f·2^e with f ∈ [0.5, 1);
/// mantissas floor(c · 256 / 2^e), exponent byte e + 128.
fn rgbe(c: [f32; 3]) -> [u8; 4] {
    let m = c[0].max(c[1]).max(c[2]);
    if m < 1e-32 {
        return [0; 4];
    }
    let e = (m as f64).log2().floor() as i32 + 1; // m < 2^e, m >= 2^(e-1)
    let s = 256.0 / (e as f64).exp2();
    let q = |v: f32| ((v.max(0.0) as f64 * s).floor() as i64).clamp(0, 255) as u8;
    [q(c[0]), q(c[1]), q(c[2]), (e + 128) as u8]
}

/// What Radiance's `colr_color` gives back: (b + 0.5) · 2^(E − 136).
fn unrgbe(q: [u8; 4]) -> [f32; 3] {
    if q[3] == 0 {
        return [0.0; 3];
    }
    let f = (q[3] as f64 - 136.0).exp2();
    [0, 1, 2].map(|i| ((q[i] as f64 + 0.5) * f) as f32)
}

/// Run-length encodes one component of a scan line (runs of ≥ 3 as
/// `128 + n, v`, the rest as literals `n, bytes…`).
fn rle_component(v: &[u8], out: &mut Vec<u8>) {
    let mut i = 0;
    while i < v.len() {
        let mut run = 1;
        while i + run < v.len() && run < 127 && v[i + run] == v[i] {
            run += 1;
        }
        if run >= 3 {
            out.extend([128 + run as u8, v[i]]);
            i += run;
        } else {
            let start = i;
            while i < v.len() && i - start < 128 {
                if i + 2 < v.len() && v[i] == v[i + 1] && v[i] == v[i + 2] {
                    break;
                }
                i += 1;
            }
            out.push((i - start) as u8);
            out.extend_from_slice(&v[start..i]);
        }
    }
}

/// A Radiance file of `lines` (each a list of RGBE pixels in file order)
/// with the given resolution line.
fn hdr_file(resolution: &str, lines: &[Vec<[u8; 4]>], rle: bool) -> Vec<u8> {
    let mut f = b"#?RADIANCE\n# made by hand in a test\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1.0\n\n".to_vec();
    f.extend_from_slice(resolution.as_bytes());
    f.push(b'\n');
    for line in lines {
        if rle {
            let n = line.len();
            f.extend([2, 2, (n >> 8) as u8, n as u8]);
            for c in 0..4 {
                let comp: Vec<u8> = line.iter().map(|q| q[c]).collect();
                rle_component(&comp, &mut f);
            }
        } else {
            for q in line {
                f.extend_from_slice(q);
            }
        }
    }
    f
}

fn standard_lines(img: &HdrImage) -> Vec<Vec<[u8; 4]>> {
    img.pixels.chunks_exact(img.width).map(|r| r.iter().map(|&p| rgbe(p)).collect()).collect()
}

/// A test image with runs (for RLE) and black pixels.
fn runny(w: usize, h: usize) -> HdrImage {
    let mut img = image(w, h, 77);
    for (i, p) in img.pixels.iter_mut().enumerate() {
        if (i / 5) % 3 == 0 {
            *p = [1.5, 0.25, 3.0];
        }
        if i % 17 == 0 {
            *p = [0.0; 3];
        }
        for c in p.iter_mut() {
            *c = c.max(0.0);
        }
    }
    img
}

#[test]
fn hdr_rle_and_flat_decode_exactly() {
    let dir = tempfile::tempdir().unwrap();
    for (w, h) in [(37, 5), (8, 3), (300, 4), (5, 2)] {
        let img = runny(w, h);
        let lines = standard_lines(&img);
        let expected: Vec<[f32; 3]> = lines.iter().flatten().map(|&q| unrgbe(q)).collect();
        for rle in [true, false] {
            if rle && w < 8 {
                continue; // RLE needs 8..=32767 pixels per line
            }
            let path = dir.path().join(format!("t{w}x{h}{rle}.hdr"));
            std::fs::write(&path, hdr_file(&format!("-Y {h} +X {w}"), &lines, rle)).unwrap();
            let back = read_image(&path).unwrap();
            assert_eq!((back.width, back.height), (w, h));
            assert_eq!(back.pixels, expected, "{w}x{h} rle={rle}");
            // Within half a quantisation step (2^(e-8)/2 ≤ max/256) of the input.
            for (p, q) in back.pixels.iter().zip(&img.pixels) {
                let m = q[0].max(q[1]).max(q[2]);
                for c in 0..3 {
                    assert!((p[c] - q[c]).abs() <= m / 256.0 + 1e-30, "{p:?} vs {q:?}");
                }
            }
        }
    }
}

/// Old-style RLE: `1 1 1 n` repeats the previous pixel n times (shifted by
/// 8 bits per consecutive code).
#[test]
fn hdr_old_style_repeats() {
    let dir = tempfile::tempdir().unwrap();
    let a = [10, 20, 30, 130];
    let b = [40, 50, 60, 129];
    // 3 pixels: a, then 1 repeat; then b ... width 300: a + 1x(a) ... use
    // a, repeat 2 => a a a; b, repeat (1 << 8) + ... keep simple:
    // a, [1 1 1 2], b, [1 1 1 0], [1 1 1 1]  => a a a b + 256 × b = 260 px.
    let line: Vec<u8> = [a, [1, 1, 1, 2], b, [1, 1, 1, 0], [1, 1, 1, 1]].concat();
    let mut f = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 260\n".to_vec();
    f.extend(&line);
    let path = dir.path().join("old.hdr");
    std::fs::write(&path, &f).unwrap();
    let img = read_image(&path).unwrap();
    assert_eq!(img.width, 260);
    assert_eq!(&img.pixels[..3], &[unrgbe(a); 3]);
    assert!(img.pixels[3..].iter().all(|&p| p == unrgbe(b)));
}

/// All eight resolution-line orientations on a 2×2 image
/// `A B / C D` (A top left), file order listed by hand.
#[test]
fn hdr_orientations() {
    let dir = tempfile::tempdir().unwrap();
    let q = |k: u8| [10 * k, 0, 0, 129];
    let (a, b, c, d) = (q(1), q(2), q(3), q(4));
    let cases: [(&str, [[u8; 4]; 4]); 8] = [
        ("-Y 2 +X 2", [a, b, c, d]),
        ("-Y 2 -X 2", [b, a, d, c]),
        ("+Y 2 +X 2", [c, d, a, b]),
        ("+Y 2 -X 2", [d, c, b, a]),
        ("+X 2 -Y 2", [a, c, b, d]),
        ("+X 2 +Y 2", [c, a, d, b]),
        ("-X 2 -Y 2", [b, d, a, c]),
        ("-X 2 +Y 2", [d, b, c, a]),
    ];
    let expected = [a, b, c, d].map(unrgbe).to_vec();
    for (res, order) in cases {
        let path = dir.path().join("o.hdr");
        let lines = vec![order[..2].to_vec(), order[2..].to_vec()];
        std::fs::write(&path, hdr_file(res, &lines, false)).unwrap();
        let img = read_image(&path).unwrap();
        assert_eq!(img.pixels, expected, "{res}");
    }
    // Non-square, columns: 3 wide, 2 high, "+X 3 -Y 2": columns left to right.
    let path = dir.path().join("cols.hdr");
    let px = |k: u8| q(k);
    let lines = vec![vec![px(1), px(4)], vec![px(2), px(5)], vec![px(3), px(6)]];
    std::fs::write(&path, hdr_file("+X 3 -Y 2", &lines, false)).unwrap();
    let img = read_image(&path).unwrap();
    assert_eq!((img.width, img.height), (3, 2));
    assert_eq!(img.pixels, (1..=6).map(|k| unrgbe(px(k))).collect::<Vec<_>>());
}

#[test]
fn hdr_bad_headers() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.hdr");
    let check = |bytes: &[u8], what: &str| {
        std::fs::write(&path, bytes).unwrap();
        let err = read_image(&path).expect_err(what);
        assert!(err.to_string().contains("bad.hdr"), "{what}: {err}");
        err
    };
    check(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 X 2\n", "bad resolution");
    check(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +Y 2\n", "same axis twice");
    let err = check(b"#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n\0\0\0\0", "xyze");
    assert!(matches!(err, ProbeError::Unsupported { .. }), "{err}");
    check(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 0 +X 5\n", "zero height");
    // An RLE line that claims another width.
    let mut f = b"#?RADIANCE\n\n-Y 1 +X 8\n".to_vec();
    f.extend([2, 2, 0, 9]);
    f.extend([0u8; 40]);
    let err = check(&f, "rle width mismatch");
    assert!(matches!(err, ProbeError::CorruptData { .. }), "{err}");
    // A run overrunning the line.
    let mut f = b"#?RADIANCE\n\n-Y 1 +X 8\n".to_vec();
    f.extend([2, 2, 0, 8, 128 + 9, 5]);
    check(&f, "run overrun");
}

#[test]
fn hdr_truncated_at_every_length() {
    let dir = tempfile::tempdir().unwrap();
    let img = runny(40, 6);
    let full = hdr_file("-Y 6 +X 40", &standard_lines(&img), true);
    let path = dir.path().join("cut.hdr");
    for cut in 0..full.len() {
        std::fs::write(&path, &full[..cut]).unwrap();
        let err = read_image(&path).expect_err("truncated file must not decode");
        assert!(err.to_string().contains("cut.hdr"), "cut {cut}: {err}");
        if cut > 60 {
            assert!(matches!(err, ProbeError::Truncated { .. }), "cut {cut}: {err}");
        }
    }
}

// ----------------------------------------------------------------- PFM ---

fn pfm_file(magic: &str, w: usize, h: usize, scale: &str, rows_bottom_up: &[Vec<f32>], big_endian: bool) -> Vec<u8> {
    let mut f = format!("{magic}\n{w} {h}\n{scale}\n").into_bytes();
    for row in rows_bottom_up {
        for v in row {
            f.extend(if big_endian { v.to_be_bytes() } else { v.to_le_bytes() });
        }
    }
    f
}

#[test]
fn pfm_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    for (w, h) in [(1, 1), (13, 7), (64, 3)] {
        let mut img = image(w, h, 8);
        img.pixels[0] = [f32::NAN, -0.0, f32::INFINITY];
        let path = dir.path().join(format!("r{w}x{h}.pfm"));
        write_image(&path, &img).unwrap();
        assert_same(&read_image(&path).unwrap(), &img, "pfm round trip");
        // Bottom row first in the file, little-endian, scale -1.
        let bytes = std::fs::read(&path).unwrap();
        let header = format!("PF\n{w} {h}\n-1.0\n");
        assert!(bytes.starts_with(header.as_bytes()));
        let first = f32::from_le_bytes(bytes[header.len()..header.len() + 4].try_into().unwrap());
        assert_eq!(first.to_bits(), img.get(0, h - 1)[0].to_bits());
    }
}

/// Hand-made files: 2×2 `A B / C D`, stored bottom row first.
#[test]
fn pfm_hand_made_orders_and_endianness() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("h.pfm");
    let (a, b, c, d) = ([1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0], [10.0, 11.0, 12.0]);
    let rows: Vec<Vec<f32>> = vec![[c, d].concat(), [a, b].concat()];
    for (scale, be, mul) in [("-1.0", false, 1.0), ("1.0", true, 1.0), ("-2", false, 2.0), ("0.5", true, 0.5)] {
        std::fs::write(&path, pfm_file("PF", 2, 2, scale, &rows, be)).unwrap();
        let img = read_image(&path).unwrap();
        let expected: Vec<[f32; 3]> = [a, b, c, d].iter().map(|p| p.map(|v: f32| v * mul)).collect();
        assert_eq!(img.pixels, expected, "scale {scale}");
    }
    // Grey.
    std::fs::write(&path, pfm_file("Pf", 2, 2, "-1", &[vec![3.0, 4.0], vec![1.0, 2.0]], false)).unwrap();
    let img = read_image(&path).unwrap();
    assert_eq!(img.pixels, vec![[1.0; 3], [2.0; 3], [3.0; 3], [4.0; 3]]);
    // Header with extra white space between fields.
    let mut f = b"PF  \n 1\t1 \n-1.0\n".to_vec();
    f.extend([1.0f32, 2.0, 3.0].iter().flat_map(|v| v.to_le_bytes()));
    std::fs::write(&path, f).unwrap();
    assert_eq!(read_image(&path).unwrap().pixels, vec![[1.0, 2.0, 3.0]]);
}

#[test]
fn pfm_truncated_and_bad() {
    let dir = tempfile::tempdir().unwrap();
    let img = image(5, 4, 2);
    let good = dir.path().join("good.pfm");
    write_image(&good, &img).unwrap();
    let full = std::fs::read(&good).unwrap();
    let path = dir.path().join("cut.pfm");
    for cut in 0..full.len() {
        std::fs::write(&path, &full[..cut]).unwrap();
        let err = read_image(&path).expect_err("cut file");
        assert!(err.to_string().contains("cut.pfm"), "{cut}: {err}");
        if cut > 20 {
            assert!(matches!(err, ProbeError::Truncated { .. }), "{cut}: {err}");
        }
    }
    for (bytes, what) in [
        (&b"PF\n-3 2\n-1\n"[..], "negative width"),
        (b"PF\n3 2\n0\n", "zero scale"),
        (b"PF\n3 2\nabc\n", "bad scale"),
        (b"PF\n99999999 99999999\n-1\n", "huge"),
    ] {
        std::fs::write(&path, bytes).unwrap();
        let err = read_image(&path).expect_err(what);
        if what == "huge" {
            assert!(matches!(err, ProbeError::TooLarge { .. }), "{what}: {err}");
        } else {
            assert!(matches!(err, ProbeError::CorruptHeader { .. }), "{what}: {err}");
        }
    }
}

// ------------------------------------------------------------- sniffing ---

#[test]
fn format_chosen_by_magic_not_extension() {
    let dir = tempfile::tempdir().unwrap();
    let img = image(6, 4, 3);
    let pfm = dir.path().join("a.pfm");
    write_image(&pfm, &img).unwrap();
    let disguised = dir.path().join("really-a-pfm.exr");
    std::fs::copy(&pfm, &disguised).unwrap();
    assert_same(&read_image(&disguised).unwrap(), &img, "pfm named .exr");
    assert_eq!(ImageFormat::sniff(&std::fs::read(&pfm).unwrap()), Some(ImageFormat::Pfm));
    assert_eq!(ImageFormat::sniff(b"#?RGBE\n"), Some(ImageFormat::Hdr));
    assert_eq!(ImageFormat::sniff(&[0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0]), Some(ImageFormat::Exr));
    assert_eq!(ImageFormat::sniff(b"PFX"), None);
    // Writing: by extension only.
    let err = write_image(dir.path().join("x.png"), &img).unwrap_err();
    assert!(matches!(err, ProbeError::UnsupportedExtension { .. }), "{err}");
    // Empty file.
    let empty = dir.path().join("empty.exr");
    std::fs::write(&empty, b"").unwrap();
    let err = read_image(&empty).unwrap_err();
    assert!(matches!(err, ProbeError::Truncated { .. }) && err.to_string().contains("empty.exr"), "{err}");
}

#[test]
fn atomic_write_replaces_and_cleans_up() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.pfm");
    write_image(&path, &image(3, 3, 1)).unwrap();
    write_image(&path, &image(4, 2, 2)).unwrap();
    assert_same(&read_image(&path).unwrap(), &image(4, 2, 2), "second write replaces the first");
    // A failing writer leaves the old file and no temporary.
    let err = probelight_probe::io::write_atomic(&path, |w| {
        use std::io::Write;
        w.write_all(b"partial").unwrap();
        Err(ProbeError::Write { path: path.clone(), reason: "test failure".into() })
    })
    .unwrap_err();
    assert!(matches!(err, ProbeError::Write { .. }));
    assert_same(&read_image(&path).unwrap(), &image(4, 2, 2), "old file intact");
    let entries: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(entries.len(), 1, "{entries:?}");
    // Writing into a missing directory names the file.
    let err = write_image(dir.path().join("no/such/dir/x.exr"), &image(2, 2, 0)).unwrap_err();
    assert!(err.to_string().contains("x.exr"), "{err}");
}
