//! `project` streams its output (issue 11): rows appear while an endless
//! input is still running, memory stays flat over thousands of frames, and
//! a NaN/Inf frame never poisons the frames after it.

use std::io::{BufRead, BufReader, Read, Write};
use std::path::Path;
use std::process::{Child, Command, Stdio};

use probelight_probe::io::raw::{encode, RawFormat};
use probelight_probe::HdrImage;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_probelight"))
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A smooth sky-like raw frame `w`×`h` (rgbf32le), varying with `k`.
fn raw_frame(w: usize, h: usize, k: usize) -> HdrImage {
    let mut im = HdrImage::new(w, h);
    for (i, p) in im.pixels.iter_mut().enumerate() {
        let (x, y) = ((i % w) as f32 / w as f32, (i / w) as f32 / h as f32);
        let t = k as f32 * 0.05;
        *p = [1.0 + (x * std::f32::consts::TAU + t).sin() * 0.5, 1.0 - y * 0.5, 0.5 + (t + y).cos() * 0.25];
    }
    im
}

/// Kills a child on drop (a failed assertion never leaves an endless writer behind).
struct Reap(Child);

impl Drop for Reap {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// The coefficient values of a CSV row (the last `3 n²` fields).
fn row_values(line: &str, n2: usize) -> Vec<f64> {
    let fields: Vec<&str> = line.trim_end().split(',').collect();
    assert!(fields.len() >= 3 + 3 * n2, "short row: {line}");
    fields[fields.len() - 3 * n2..].iter().map(|v| v.parse::<f64>().unwrap_or_else(|_| panic!("{v} in {line}"))).collect()
}

/// Resident set size of a running process, in KiB (`VmRSS` of `/proc/PID/status`).
fn rss_kib(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap();
    let line = status.lines().find(|l| l.starts_with("VmRSS:")).expect("VmRSS");
    line.split_whitespace().nth(1).unwrap().parse().unwrap()
}

/// A child process (`sh`) writing the same raw frame forever feeds
/// `project -`: the first rows arrive while it runs (CSV on stdout, and
/// CSV through a FIFO); the JSON document's first frame lines too.
#[test]
fn an_endless_raw_stream_is_followed_live() {
    let d = tempfile::tempdir().unwrap();
    let raw = d.path().join("frame.raw");
    std::fs::write(&raw, encode(&raw_frame(32, 16, 0), RawFormat::Rgb32f)).unwrap();
    let fifo = d.path().join("live.csv");
    let have_fifo = Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success());
    for (format, via_fifo) in [("csv", false), ("json", false), ("csv", true)] {
        if via_fifo && !have_fifo {
            probelight_testkit::skip("mkfifo", "a FIFO output is not tested");
            continue;
        }
        let mut writer =
            Reap(Command::new("sh").args(["-c", "while cat \"$0\"; do :; done", s(&raw)]).stdout(Stdio::piped()).spawn().unwrap());
        let feed = writer.0.stdout.take().unwrap();
        let mut cmd = bin();
        cmd.args(["project", "-q", "-", "--raw", "32x16", "-n", "3"]).stdin(feed).stderr(Stdio::null());
        if via_fifo {
            cmd.args(["-o", s(&fifo)]).stdout(Stdio::null());
        } else {
            cmd.args(["--format", format]).stdout(Stdio::piped());
        }
        let mut project = Reap(cmd.spawn().unwrap());
        let out: Box<dyn Read> =
            if via_fifo { Box::new(std::fs::File::open(&fifo).unwrap()) } else { Box::new(project.0.stdout.take().unwrap()) };
        let mut lines = BufReader::new(out).lines();
        let first: Vec<String> = (0..30).map(|_| lines.next().expect("a line while the stream runs").unwrap()).collect();
        assert!(project.0.try_wait().unwrap().is_none(), "project ended on an endless stream");
        if format == "csv" {
            assert!(first[0].starts_with("index,time,source,L0_0_r"), "{}", first[0]);
            for (k, row) in first[1..].iter().enumerate() {
                assert!(row.starts_with(&format!("{k},")), "{row}");
                assert!(row_values(row, 9).iter().all(|v| v.is_finite()), "{row}");
            }
        } else {
            assert_eq!(first[0], "{");
            let frames: Vec<&String> = first.iter().filter(|l| l.contains("\"coefficients\"")).collect();
            assert!(frames.len() >= 10, "{first:?}");
            let v: serde_json::Value = serde_json::from_str(frames[1].trim().trim_end_matches(',')).unwrap();
            assert_eq!(v["index"], 1);
        }
    }
}

/// Streamed output is the buffered one byte for byte (`--shard 1/1` still
/// collects every frame before writing), on stdout and in a file.
#[test]
fn streamed_output_equals_the_buffered_file() {
    let d = tempfile::tempdir().unwrap();
    let pat = d.path().join("p_%03d.exr");
    let o = bin().args(["probe", "synth", "-q", "-o", s(&pat), "--size", "32x16", "--frames", "5"]).output().unwrap();
    assert!(o.status.success());
    for ext in ["json", "csv"] {
        let whole = d.path().join(format!("whole.{ext}"));
        let part = d.path().join(format!("part.{ext}"));
        let a = bin().args(["project", "-q", s(&pat), "-o", s(&whole)]).output().unwrap();
        let b = bin().args(["project", "-q", s(&pat), "--shard", "1/1", "-o", s(&part)]).output().unwrap();
        let c = bin().args(["project", "-q", s(&pat), "--format", ext]).output().unwrap();
        assert!(a.status.success() && b.status.success() && c.status.success(), "{}", String::from_utf8_lossy(&a.stderr));
        let whole = std::fs::read(&whole).unwrap();
        assert!(whole == std::fs::read(&part).unwrap(), "{ext}: streamed file differs from the buffered one");
        assert!(whole == c.stdout, "{ext}: stdout differs from the file");
    }
    let e = bin().args(["project", "-q", s(&pat), "--format", "csv", "-o", s(&d.path().join("x.json"))]).output().unwrap();
    assert!(String::from_utf8_lossy(&e.stderr).contains("--format csv does not match"));
}

/// Runs `project` streaming CSV rows of `n` frames from `args` (stdin fed
/// by `feed` when given); samples the process's RSS after 10 % and 95 % of
/// the rows; returns the rows and the two samples.
fn soak(args: &[&str], n: usize, feed: Option<Box<dyn FnOnce(std::process::ChildStdin) + Send>>) -> (Vec<Vec<f64>>, u64, u64) {
    let mut cmd = bin();
    cmd.args(["project", "-q", "-n", "8", "--format", "csv"]).args(args).stdout(Stdio::piped()).stderr(Stdio::piped());
    cmd.stdin(if feed.is_some() { Stdio::piped() } else { Stdio::null() });
    let mut child = Reap(cmd.spawn().unwrap());
    let pid = child.0.id();
    let writer = feed.map(|f| {
        let stdin = child.0.stdin.take().unwrap();
        std::thread::spawn(move || f(stdin))
    });
    let mut lines = BufReader::new(child.0.stdout.take().unwrap()).lines();
    lines.next().expect("header").unwrap();
    let (mut early, mut late) = (0, 0);
    let mut rows = Vec::with_capacity(n);
    for k in 0..n {
        let line = lines.next().unwrap_or_else(|| panic!("only {k} of {n} rows")).unwrap();
        rows.push(row_values(&line, 64));
        // the process is alive: it cannot finish before its last rows are read
        if k == n / 10 {
            early = rss_kib(pid);
        }
        if k == n * 95 / 100 {
            late = rss_kib(pid);
        }
    }
    assert!(lines.next().is_none(), "more than {n} rows");
    if let Some(w) = writer {
        w.join().unwrap();
    }
    let status = child.0.wait().unwrap();
    let mut err = String::new();
    child.0.stderr.take().unwrap().read_to_string(&mut err).unwrap();
    assert!(status.success(), "{err}");
    (rows, early, late)
}

/// Frames of the soak (`PROBELIGHT_SOAK_FRAMES`, default 2000).
fn soak_frames() -> usize {
    std::env::var("PROBELIGHT_SOAK_FRAMES").ok().and_then(|v| v.parse().ok()).unwrap_or(2000)
}

/// Buffering the frames (what `project` did before streaming) grows the
/// RSS by at least their coefficients, 64·3·8 bytes per frame at order 8
/// (3 MB over 2000 frames); streamed, growth between 10 % and 95 % of the
/// run stays under 1 MiB (allocator slack), for synthetic, raw stdin and
/// EXR inputs, and every value is finite.
#[test]
fn soak_memory_stays_flat_and_values_finite() {
    let n = soak_frames();
    let d = tempfile::tempdir().unwrap();
    let mut report = Vec::new();
    let (rows, a, b) = soak(&["--synth-frames", &n.to_string(), "--synth-size", "32x16"], n, None);
    report.push(("synthetic", rows, a, b));
    let frame = encode(&raw_frame(32, 16, 3), RawFormat::Rgb32f);
    let feed = Box::new(move |mut stdin: std::process::ChildStdin| {
        for _ in 0..n {
            stdin.write_all(&frame).unwrap();
        }
    });
    let (rows, a, b) = soak(&["-", "--raw", "32x16"], n, Some(feed));
    report.push(("raw stdin", rows, a, b));
    let pat = d.path().join("s_%05d.exr");
    let o = bin().args(["probe", "synth", "-q", "-o", s(&pat), "--size", "32x16", "--frames", &n.to_string()]).output().unwrap();
    assert!(o.status.success());
    let (rows, a, b) = soak(&[s(&pat)], n, None);
    report.push(("EXR files", rows, a, b));
    for (what, rows, early, late) in report {
        eprintln!("soak {what}: {n} frames, RSS {early} KiB at 10 %, {late} KiB at 95 %");
        assert!(rows.iter().flatten().all(|v| v.is_finite()), "{what}: non-finite value");
        assert!(late <= early + 1024, "{what}: RSS grew from {early} to {late} KiB over {n} frames");
    }
}

/// NaN and Inf pixels in frames 20 and 21 of a raw stream are repaired
/// under every temporal filter: every frame's coefficients stay finite,
/// and without memory in the filter (none; linear, one frame back) the
/// frames after them equal those of the clean stream exactly.
#[test]
fn non_finite_frames_never_poison_later_frames() {
    let (w, h, n) = (32, 16, 60);
    let frames = |poison: bool| -> Vec<u8> {
        let mut bytes = Vec::new();
        for k in 0..n {
            let mut im = raw_frame(w, h, k);
            if poison && (k == 20 || k == 21) {
                for (i, p) in im.pixels.iter_mut().enumerate().step_by(7) {
                    *p = if i % 2 == 0 { [f32::NAN, 1.0, f32::INFINITY] } else { [f32::NEG_INFINITY, f32::NAN, 0.0] };
                }
            }
            bytes.extend(encode(&im, RawFormat::Rgb32f));
        }
        bytes
    };
    let project = |filter: &str, input: Vec<u8>| -> Vec<Vec<f64>> {
        let mut child = bin()
            .args(["project", "-q", "-", "--raw", "32x16", "--format", "csv", "--filter", filter])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut stdin = child.stdin.take().unwrap();
        let writer = std::thread::spawn(move || stdin.write_all(&input).unwrap());
        let o = child.wait_with_output().unwrap();
        writer.join().unwrap();
        assert!(o.status.success(), "{filter}: {}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap().lines().skip(1).map(|l| row_values(l, 16)).collect()
    };
    for filter in ["none", "linear", "ema:0.1", "one-euro", "gaussian:0.05"] {
        let got = project(filter, frames(true));
        assert_eq!(got.len(), n, "{filter}");
        assert!(got.iter().flatten().all(|v| v.is_finite()), "{filter}: a non-finite coefficient");
        if matches!(filter, "none" | "linear") {
            let clean = project(filter, frames(false));
            assert_eq!(got[23..], clean[23..], "{filter}: frames after the bad ones differ");
            assert_eq!(got[..20], clean[..20], "{filter}: frames before the bad ones differ");
        }
    }
}
