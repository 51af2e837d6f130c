//! `project --shard I/N` and `bake --batch`: the real binary; the parts of
//! a sharded run concatenate to one run's output byte for byte.

use std::path::Path;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_probelight")).args(args).output().expect("probelight runs")
}

fn ok(args: &[&str]) {
    let o = run(args);
    assert!(o.status.success(), "probelight {args:?} failed:\n{}", String::from_utf8_lossy(&o.stderr));
}

/// The synthetic sequence (17 frames, moving sun, switching lamp: every
/// frame differs) projected whole and in `n` shards, with `options`.
fn whole_and_shards(dir: &Path, ext: &str, n: usize, options: &[&str]) -> (Vec<u8>, Vec<u8>) {
    let base = ["project", "--synth-frames", "17", "--synth-size", "64x32", "--order", "3", "-q"];
    let all = dir.join(format!("all.{ext}"));
    let mut args: Vec<&str> = base.to_vec();
    args.extend(options);
    let all_s = all.to_str().unwrap().to_string();
    args.extend(["-o", &all_s]);
    ok(&args);
    let mut cat = Vec::new();
    for i in 1..=n {
        let part = dir.join(format!("part{i}.{ext}"));
        let (shard, part_s) = (format!("{i}/{n}"), part.to_str().unwrap().to_string());
        let mut args: Vec<&str> = base.to_vec();
        args.extend(options);
        args.extend(["--shard", &shard, "-o", &part_s]);
        ok(&args);
        cat.extend(std::fs::read(&part).unwrap());
    }
    (std::fs::read(&all).unwrap(), cat)
}

#[test]
fn shards_concatenate_to_the_whole_run_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    for (filter, n) in [("none", 3), ("linear", 4), ("gaussian:0.05", 3), ("gaussian:0.2", 5)] {
        for ext in ["json", "csv", "npy"] {
            let (whole, cat) = whole_and_shards(dir.path(), ext, n, &["--filter", filter, "--window", "hanning"]);
            assert!(whole == cat, "--filter {filter}, .{ext}: the {n} parts differ from the whole run");
        }
    }
}

#[test]
fn a_shard_without_its_warm_up_would_differ() {
    // the test above can fail: with linear filtering a part that started cold
    // at its first frame would give other numbers there
    let dir = tempfile::tempdir().unwrap();
    let (whole, _) = whole_and_shards(dir.path(), "json", 1, &["--filter", "linear"]);
    let cold = dir.path().join("cold.json");
    ok(&[
        "project",
        "--synth-frames",
        "17",
        "--synth-size",
        "64x32",
        "--order",
        "3",
        "-q",
        "--filter",
        "linear",
        "-o",
        cold.to_str().unwrap(),
    ]);
    let v: serde_json::Value = serde_json::from_slice(&whole).unwrap();
    let first_of_part2 = &v["frames"][17 / 2]["coefficients"];
    let unfiltered: serde_json::Value = {
        let p = dir.path().join("nofilter.json");
        ok(&["project", "--synth-frames", "17", "--synth-size", "64x32", "--order", "3", "-q", "-o", p.to_str().unwrap()]);
        serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap()
    };
    assert_ne!(first_of_part2, &unfiltered["frames"][17 / 2]["coefficients"]);
}

#[test]
fn unbounded_filters_and_bad_shards_are_refused() {
    for (args, says) in [
        (vec!["--filter", "ema:0.1", "--shard", "1/2"], "every earlier frame"),
        (vec!["--filter", "one-euro", "--shard", "2/2"], "every earlier frame"),
        (vec!["--skip-threshold", "0.01", "--shard", "1/2"], "skip-threshold"),
        (vec!["--shard", "3/2"], "1 <= I <= N"),
        (vec!["--shard", "1/40"], "only 17 frames"),
    ] {
        let mut a = vec!["project", "--synth-frames", "17", "--synth-size", "32x16", "-q"];
        a.extend(args);
        let o = run(&a);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(says), "{a:?}: {err}");
    }
}

/// A tetrahedron scaled by `s`, as OBJ text.
fn tetra(s: f32) -> String {
    format!("v 0 0 0\nv {s} 0 0\nv 0 {s} 0\nv 0 0 {s}\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
}

#[test]
fn batch_bake_writes_what_single_bakes_write_whatever_the_sharding() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (name, s) in [("a", 1.0), ("b", 2.0), ("c", 0.5)] {
        std::fs::write(d.join(format!("{name}.obj")), tetra(s)).unwrap();
    }
    std::fs::write(d.join("list.txt"), "# three scenes\na.obj\n\nb.obj c.obj\nc.obj\n").unwrap();
    let list = d.join("list.txt");
    let opts = ["--samples", "16", "--order", "2", "--ground-plane", "--ground-cells", "2", "-q"];
    let bake = |extra: &[&str]| {
        let mut a = vec!["bake"];
        a.extend(extra);
        a.extend(opts);
        ok(&a);
    };
    let (one, parts) = (d.join("one"), d.join("parts"));
    bake(&["--batch", list.to_str().unwrap(), "-o", one.to_str().unwrap()]);
    for shard in ["1/2", "2/2"] {
        bake(&["--batch", list.to_str().unwrap(), "--shard", shard, "-o", parts.to_str().unwrap()]);
    }
    let single = d.join("single.prt");
    let (b, c) = (d.join("b.obj"), d.join("c.obj"));
    bake(&[b.to_str().unwrap(), c.to_str().unwrap(), "-o", single.to_str().unwrap()]);
    let mut names: Vec<_> = std::fs::read_dir(&one).unwrap().map(|e| e.unwrap().file_name()).collect();
    names.sort();
    assert_eq!(names, ["a.prt", "b.prt", "c.prt"]);
    for n in &names {
        assert!(std::fs::read(one.join(n)).unwrap() == std::fs::read(parts.join(n)).unwrap(), "{n:?} differs between the runs");
    }
    assert!(std::fs::read(one.join("b.prt")).unwrap() == std::fs::read(&single).unwrap(), "the batch's b.prt is not `bake b.obj c.obj`'s");
    // a list naming one output twice is refused before anything is baked
    std::fs::write(d.join("dup.txt"), "a.obj\nsub/a.obj\n").unwrap();
    let o = run(&["bake", "--batch", d.join("dup.txt").to_str().unwrap(), "-o", d.join("dup").to_str().unwrap(), "-q"]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("would overwrite"));
    assert!(!d.join("dup").exists());
}
