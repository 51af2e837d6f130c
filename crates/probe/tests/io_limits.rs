//! Resource limits of the image readers (`ImageLimits`) and the shared
//! regular-file check: a header declaring more pixels than the limit, or
//! more data than the file can hold, is refused before the image is
//! allocated; devices, directories and pipes are refused before they are
//! opened.

mod io_support;

use exr::prelude::{Blocks, Compression, Encoding, LineOrder};
use io_support::{image, write_channels, Store};
use probelight_probe::io::{
    decode_image, hdr, read_image, read_image_with, read_regular_file, FileReadError, ImageLimits, ImageReader, DEFAULT_MAX_PIXELS,
};
use probelight_probe::{HdrImage, ProbeError};

fn err_of(r: Result<HdrImage, ProbeError>, what: &str) -> ProbeError {
    let e = r.expect_err(what);
    assert!(e.to_string().contains("f."), "{what}: the error names the file: {e}");
    e
}

/// The 121-byte `.hdr` of the issue asked for 6.4 GB: a size over the limit
/// is `TooLarge`; one under it that the data cannot hold is `Truncated`;
/// the same file decodes once the limit allows it.
#[test]
fn hdr_declared_size_is_checked_before_allocating() {
    let p = std::path::Path::new("f.hdr");
    let huge = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 40000 +X 40000\n\x02\x02\x9c\x40";
    assert!(matches!(err_of(hdr::decode(p, huge), "over the limit"), ProbeError::TooLarge { .. }));
    // 2^28 pixels exactly (at the limit) in a few bytes: each of the 16384
    // scan lines needs at least 4 bytes
    let at_limit = b"#?RADIANCE\n\n-Y 16384 +X 16384\n\x02\x02\x40\x00\x80\x00";
    const { assert!(16384 * 16384 <= DEFAULT_MAX_PIXELS) };
    let e = err_of(hdr::decode(p, at_limit), "data cannot hold it");
    assert!(matches!(e, ProbeError::Truncated { .. }) && e.to_string().contains("16384 scan lines"), "{e}");
    // a valid 12x10 file under a limit of 100 pixels, then 120
    let small = hdr::encode(&image(12, 10, 3));
    let e = err_of(hdr::decode_with(p, &small, &ImageLimits { max_pixels: 100 }), "over a custom limit");
    assert!(matches!(e, ProbeError::TooLarge { .. }) && e.to_string().contains("12x10"), "{e}");
    assert_eq!(hdr::decode_with(p, &small, &ImageLimits { max_pixels: 120 }).unwrap().pixels.len(), 120);
}

#[test]
fn pfm_declared_size_must_fit_the_file() {
    let p = std::path::Path::new("f.pfm");
    let e = err_of(decode_image(p, b"PF\n16000 16000\n-1\n\0\0\0\0"), "PFM under the limit, data missing");
    assert!(matches!(e, ProbeError::Truncated { .. }), "{e}");
    let e = err_of(decode_image(p, b"PF\n100000 100000\n-1\n\0\0\0\0"), "PFM over the limit");
    assert!(matches!(e, ProbeError::TooLarge { .. }), "{e}");
}

/// Byte offset of the 16 value bytes of the `dataWindow` attribute.
fn data_window_at(bytes: &[u8]) -> usize {
    let key = b"dataWindow\0box2i\0";
    bytes.windows(key.len()).position(|w| w == key).expect("dataWindow attribute") + key.len() + 4
}

fn set_i32(bytes: &mut [u8], at: usize, v: i32) {
    bytes[at..at + 4].copy_from_slice(&v.to_le_bytes());
}

/// The 3.4 KB uncompressed EXR asked for 7 GB. A data window
/// widened in the header while the chunks stay small: refused by the limit
/// when over it, and by the chunks' size (NONE stores 1 byte per byte, ZIP
/// at most 1032) when under it; on the fast path and on the exr crate's
/// (tiled) path alike.
#[test]
fn exr_declared_size_must_fit_the_chunks() {
    let dir = tempfile::tempdir().unwrap();
    let img = image(16, 4, 1);
    let half = [("R", 0, Store::Half), ("G", 1, Store::Half), ("B", 2, Store::Half)];
    for (name, compression, tiled) in [
        ("none", Compression::Uncompressed, false),
        ("zip", Compression::ZIP16, false),
        ("rle", Compression::RLE, false),
        ("tiled-none", Compression::Uncompressed, true),
    ] {
        let blocks = if tiled { Blocks::Tiles(exr::prelude::Vec2(16, 16)) } else { Blocks::ScanLines };
        let path = dir.path().join(format!("f.{name}.exr"));
        write_channels(&path, &img, &half, Encoding { compression, blocks, line_order: LineOrder::Increasing });
        let good = std::fs::read(&path).unwrap();
        assert_eq!(read_image(&path).unwrap().pixels.len(), 64, "{name}");
        let at = data_window_at(&good);
        // x_max far out: 1,000,000 x 4 pixels (under the limit) in < 1 KB
        let mut wide = good.clone();
        set_i32(&mut wide, at + 8, 999_999);
        if tiled {
            // one tile as wide as the window, so the offset table keeps one entry
            let key = b"tiles\0tiledesc\0";
            let t = wide.windows(key.len()).position(|w| w == key).expect("tiles attribute") + key.len() + 4;
            set_i32(&mut wide, t, 1 << 20);
        }
        std::fs::write(&path, &wide).unwrap();
        let e = err_of(read_image(&path), name);
        assert!(matches!(e, ProbeError::CorruptHeader { .. }) && e.to_string().contains("1000000x4"), "{name}: {e}");
        // and over the limit
        set_i32(&mut wide, at + 8, i32::MAX - 1);
        std::fs::write(&path, &wide).unwrap();
        assert!(matches!(err_of(read_image(&path), name), ProbeError::TooLarge { .. }), "{name}");
        // a raised limit lets the (valid) original through, a lowered one refuses it
        std::fs::write(&path, &good).unwrap();
        assert!(matches!(err_of(read_image_with(&path, &ImageLimits { max_pixels: 63 }), name), ProbeError::TooLarge { .. }));
        assert_eq!(read_image_with(&path, &ImageLimits { max_pixels: usize::MAX }).unwrap().pixels.len(), 64);
    }
}

#[test]
fn devices_directories_and_pipes_are_not_read() {
    let dir = tempfile::tempdir().unwrap();
    let mut targets = vec![dir.path().to_path_buf()];
    if std::path::Path::new("/dev/zero").exists() {
        targets.push("/dev/zero".into());
    }
    let fifo = dir.path().join("f.fifo");
    if std::process::Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success()) {
        targets.push(fifo); // opening it would block: it must not be opened
    } else {
        println!("SKIPPED the named-pipe case: mkfifo is not available");
    }
    for t in &targets {
        let e = read_image(t).expect_err("not a regular file");
        assert!(matches!(e, ProbeError::NotAFile { .. }), "{}: {e}", t.display());
        assert!(e.to_string().contains(&*t.to_string_lossy()), "{e}");
        let e = ImageReader::new().read_into(t, &mut HdrImage::new(0, 0)).expect_err("reader");
        assert!(matches!(e, ProbeError::NotAFile { .. }), "{}: {e}", t.display());
        assert!(matches!(read_regular_file(t, 1 << 20), Err(FileReadError::NotAFile)));
        let e = probelight_probe::sequence::check_files(vec![t.clone()]).expect_err("frame list");
        assert!(matches!(e, ProbeError::NotAFile { .. }), "{e}");
    }
    // a regular file over the caller's byte limit
    let f = dir.path().join("f.bin");
    std::fs::write(&f, [0u8; 100]).unwrap();
    assert!(matches!(read_regular_file(&f, 99), Err(FileReadError::TooLarge { len: 100, max: 99 })));
    assert_eq!(read_regular_file(&f, 100).unwrap().len(), 100);
}

/// Offset of chunk `i` in a single-part scan-line file (its offset table
/// follows the header's terminating null byte).
fn chunk_offset(bytes: &[u8], header_len: usize, i: usize) -> usize {
    u64::from_le_bytes(bytes[header_len + 8 * i..header_len + 8 * i + 8].try_into().unwrap()) as usize
}

/// The codecs without a byte-for-byte bound (PIZ, DWAA, DWAB) are bounded
/// too, and an empty chunk (which the exr crate would decode as zeros, so
/// a file of 16-byte empty chunks could stand for any size) is corrupt.
#[test]
fn exr_dwa_and_piz_declared_sizes_and_empty_chunks() {
    let dir = tempfile::tempdir().unwrap();
    let img = image(16, 300, 2);
    let half = [("R", 0, Store::Half), ("G", 1, Store::Half), ("B", 2, Store::Half)];
    for (name, compression) in [("dwab", Compression::DWAB(None)), ("dwaa", Compression::DWAA(None)), ("piz", Compression::PIZ)] {
        let path = dir.path().join(format!("f.{name}.exr"));
        write_channels(&path, &img, &half, Encoding { compression, blocks: Blocks::ScanLines, line_order: LineOrder::Increasing });
        let good = std::fs::read(&path).unwrap();
        assert_eq!(read_image(&path).unwrap().pixels.len(), 16 * 300, "{name}");
        let header_len = probelight_probe::io::exr::ExrHeader::parse(&path, &good).unwrap().header_len;
        let mut empty = good.clone();
        let off = chunk_offset(&good, header_len, 0);
        empty[off + 4..off + 8].copy_from_slice(&0i32.to_le_bytes());
        std::fs::write(&path, &empty).unwrap();
        let e = err_of(read_image(&path), name);
        assert!(matches!(e, ProbeError::CorruptData { .. }) && e.to_string().contains("chunk 0 is empty"), "{name}: {e}");
        // 2^27 x 300 pixels (under a raised limit) from a few KB
        let mut wide = good.clone();
        set_i32(&mut wide, data_window_at(&good) + 8, (1 << 27) - 1);
        std::fs::write(&path, &wide).unwrap();
        let e = err_of(read_image_with(&path, &ImageLimits { max_pixels: usize::MAX }), name);
        assert!(matches!(e, ProbeError::CorruptHeader { .. }) && e.to_string().contains("134217728x300"), "{name}: {e}");
    }
}

/// A DWAB file of `lines` × `width` pixels (under the default limit) built
/// from the header of a valid one: its offset table and `chunks` chunks of
/// `chunk_bytes` bytes each (a few KB in all).
fn dwab_with_chunks(width: i32, lines: i32, chunk_bytes: usize) -> Vec<u8> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("seed.exr");
    let half = [("R", 0, Store::Half), ("G", 1, Store::Half), ("B", 2, Store::Half)];
    let enc = Encoding { compression: Compression::DWAB(None), blocks: Blocks::ScanLines, line_order: LineOrder::Increasing };
    write_channels(&path, &image(8, 6, 5), &half, enc);
    let good = std::fs::read(&path).unwrap();
    let header_len = probelight_probe::io::exr::ExrHeader::parse(&path, &good).unwrap().header_len;
    let mut b = good[..header_len].to_vec();
    let at = data_window_at(&b);
    set_i32(&mut b, at + 8, width - 1);
    set_i32(&mut b, at + 12, lines - 1);
    let chunks = (lines as usize).div_ceil(256); // DWAB: 256 scan lines per chunk
    let key = b"chunkCount\0int\0";
    if let Some(c) = b.windows(key.len()).position(|w| w == key) {
        set_i32(&mut b, c + key.len() + 4, chunks as i32);
    }
    let first = header_len + 8 * chunks;
    for i in 0..chunks {
        b.extend(((first + i * (8 + chunk_bytes)) as u64).to_le_bytes());
    }
    for i in 0..chunks {
        b.extend(((i * 256) as i32).to_le_bytes());
        b.extend((chunk_bytes as i32).to_le_bytes());
        b.extend(vec![0u8; chunk_bytes]);
    }
    b
}

/// The hang of `probe info` on a DWAB file (issue 11), reconstructed: a
/// few KB of DWAB header and empty chunks declaring 16384 × 16384 pixels.
/// The `exr` crate decodes an empty chunk as zeros (877 bytes declaring
/// 8192 × 8192 take it 1.3 s and 400 MB; the old limit allowed 32 times
/// that), so the old reader spent minutes and gigabytes producing a black
/// image; now the empty chunk is refused at once, and so is a file whose
/// (non-empty) chunks are too small for the size declared.
#[test]
fn dwab_of_empty_chunks_is_refused_at_once() {
    let p = std::path::Path::new("f.dwab.exr");
    let empty = dwab_with_chunks(16384, 16384, 0);
    assert!(empty.len() < 4096, "{} bytes", empty.len());
    let e = err_of(decode_image(p, &empty), "empty chunks");
    assert!(matches!(e, ProbeError::CorruptData { .. }) && e.to_string().contains("chunk 0 is empty"), "{e}");
    let tiny = dwab_with_chunks(16384, 16384, 1);
    let e = err_of(decode_image(p, &tiny), "1-byte chunks");
    assert!(matches!(e, ProbeError::CorruptHeader { .. }) && e.to_string().contains("16384x16384"), "{e}");
}

/// Found by the `exr` fuzz target: a tiled file whose chunk names a level
/// the file does not have tripped an assertion inside the `exr` crate
/// (caught, but a panic all the same). Every tiled chunk's coordinates are
/// now checked against the levels and tiles the header declares.
#[test]
fn exr_tiles_outside_the_file_are_corrupt() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("f.tiled.exr");
    let half = [("R", 0, Store::Half), ("G", 1, Store::Half), ("B", 2, Store::Half)];
    let blocks = Blocks::Tiles(exr::prelude::Vec2(4, 4));
    write_channels(&path, &image(8, 6, 7), &half, Encoding { compression: Compression::ZIP16, blocks, line_order: LineOrder::Increasing });
    let good = std::fs::read(&path).unwrap();
    assert_eq!(read_image(&path).unwrap().pixels.len(), 48);
    let header_len = probelight_probe::io::exr::ExrHeader::parse(&path, &good).unwrap().header_len;
    let off = chunk_offset(&good, header_len, 0);
    // (x, y, level x, level y): a level past the only one, then a tile past the 2 x 2
    for (field, value) in [(2, 1), (3, 1), (0, 2), (1, -1)] {
        let mut bad = good.clone();
        set_i32(&mut bad, off + 4 * field, value);
        std::fs::write(&path, &bad).unwrap();
        let e = err_of(read_image(&path), "tile coordinates");
        assert!(matches!(e, ProbeError::CorruptData { .. }) && e.to_string().contains("chunk 0 names tile"), "{field}={value}: {e}");
    }
}

/// Found by the `exr` fuzz target: in a multi-part file only the first
/// part's size was checked, and the exr crate sized a later part of
/// 327688 × 65532 pixels (an 85 GB allocation). Every part is checked now.
#[test]
fn every_part_of_a_multipart_exr_is_checked() {
    use exr::prelude::{Image, ImageAttributes, IntegerBounds, Layer, LayerAttributes, SpecificChannels, Vec2, WritableImage};
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("f.multipart.exr");
    let enc = Encoding { compression: Compression::ZIP16, blocks: Blocks::ScanLines, line_order: LineOrder::Increasing };
    let layer = |name: &str| {
        let ch = SpecificChannels::rgb(|p: Vec2<usize>| (p.0 as f32, p.1 as f32, 0.5f32));
        Layer::new((8, 6), LayerAttributes::named(name), enc, ch)
    };
    let attrs = ImageAttributes::new(IntegerBounds::from_dimensions((8, 6)));
    Image::from_layers(attrs, vec![layer("a"), layer("b")]).write().to_file(&path).unwrap();
    let good = std::fs::read(&path).unwrap();
    assert_eq!(read_image(&path).unwrap().pixels.len(), 48);
    let parts = probelight_probe::io::exr::ExrHeader::parse_parts(&path, &good).unwrap();
    assert_eq!(parts.len(), 2);
    // the second part's dataWindow
    let key = b"dataWindow\0box2i\0";
    let second = good.windows(key.len()).enumerate().filter(|(_, w)| w == key).nth(1).expect("two data windows").0;
    let mut bad = good.clone();
    set_i32(&mut bad, second + key.len() + 4 + 8, 327_687);
    set_i32(&mut bad, second + key.len() + 4 + 12, 65_531);
    std::fs::write(&path, &bad).unwrap();
    let e = err_of(read_image(&path), "second part");
    assert!(matches!(e, ProbeError::TooLarge { .. }) && e.to_string().contains("327688x65532"), "{e}");
}
