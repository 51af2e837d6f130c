//! Per-stage milliseconds and frames/s of the live pipeline (the thesis'
//! table 4.2: 9 fps at 1628×814 up to 64 fps at 50×25 on a GTX 580).
//!
//! ```text
//! probelight bake bun_zipper.ply --ground-plane -o bunny.prt          # shadowed, order 4
//! cargo run --release -p probelight-live --example live_bench -- --prt bunny.prt
//! ```
//!
//! Setup: a 1280×720 render of the scene (no supersampling), probe frames
//! of 2400×1700 with a mirror ball of radius 850 centred in the frame (the
//! thesis' camera frames), synthesised once from the built-in synthetic
//! sequence and stored as uncompressed f32 EXR files so that decoding is
//! real; downsampling factors 1, 2, 4, 8, 16, 32. Each factor runs
//! `--frames` frames (after one warm-up frame) with every frame processed
//! ([`Pacing::EveryFrame`]) and reports the mean of each stage. `fps` is
//! `1000 / Σ stages on the pipeline thread` (decode overlaps on its own
//! thread; `wait` is the stall when it does not keep up).
//!
//! Options: `--prt FILE` (default: bake the Stanford bunny from the shared
//! data with a ground plane, shadowed, order 4, cached in the temp dir),
//! `--mesh PLY`, `--frames N` (default 10), `--size WxH` (default
//! 1280x720), `--backend gpu|cpu`, `--factors 1,2,4`, `--readback` (also
//! copy every rendered image back, as headless output does).

use std::path::PathBuf;
use std::sync::Arc;

use probelight_live::{LivePipeline, LiveSettings, LiveSource, Pacing, ProjectionBackend, SourceSpec, StageTimings};
use probelight_probe::io::exr::{ExrWriteOptions, WriteCompression, WriteSample};
use probelight_probe::mapping::{BallCircle, Frame, MappingKind, MappingSpec};
use probelight_probe::synth::SynthParams;
use probelight_render::CameraSpec;
use probelight_transfer::{Backend, BakeOptions, GroundPlane, Mesh, Progress, PrtScene, Scene};

type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

struct Args {
    prt: Option<PathBuf>,
    mesh: Option<PathBuf>,
    frames: usize,
    size: (u32, u32),
    backend: ProjectionBackend,
    factors: Vec<usize>,
    readback: bool,
}

fn parse_args() -> Result<Args> {
    let mut a = Args {
        prt: None,
        mesh: None,
        frames: 10,
        size: (1280, 720),
        backend: ProjectionBackend::Gpu,
        factors: vec![1, 2, 4, 8, 16, 32],
        readback: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut val = || it.next().ok_or_else(|| format!("{arg} needs a value"));
        match arg.as_str() {
            "--prt" => a.prt = Some(val()?.into()),
            "--mesh" => a.mesh = Some(val()?.into()),
            "--frames" => a.frames = val()?.parse()?,
            "--size" => {
                let v = val()?;
                let (w, h) = v.split_once('x').ok_or("--size WxH")?;
                a.size = (w.parse()?, h.parse()?);
            }
            "--backend" => {
                a.backend = match val()?.as_str() {
                    "gpu" => ProjectionBackend::Gpu,
                    "cpu" => ProjectionBackend::Cpu,
                    other => return Err(format!("--backend {other}: gpu or cpu").into()),
                }
            }
            "--factors" => a.factors = val()?.split(',').map(str::parse).collect::<std::result::Result<_, _>>()?,
            "--readback" => a.readback = true,
            "--help" | "-h" => {
                println!("live_bench [--prt FILE | --mesh PLY] [--frames N] [--size WxH] [--backend gpu|cpu] [--factors 1,2,4] [--readback]");
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other}").into()),
        }
    }
    Ok(a)
}

fn bunny_scene(a: &Args) -> Result<PrtScene> {
    if let Some(p) = &a.prt {
        return Ok(PrtScene::read(p)?);
    }
    let mesh_path = match &a.mesh {
        Some(m) => m.clone(),
        None => probelight_testkit::data_file("meshes/stanford_bunny/bun_zipper.ply").ok_or("no --prt or --mesh, and the shared bunny is absent")?,
    };
    let cache = std::env::temp_dir().join("probelight-live-bench-bunny-shadowed-o4.prt");
    if a.mesh.is_none() {
        if let Ok(s) = PrtScene::read(&cache) {
            return Ok(s);
        }
    }
    eprintln!("baking {} with a ground plane (shadowed, order 4, 1024 samples) …", mesh_path.display());
    let t = std::time::Instant::now();
    let mesh = Mesh::load(&mesh_path)?;
    let scene = Scene::build(&[mesh], None, [0.8, 0.8, 0.8], Some(GroundPlane::default()));
    let caster = Backend::best_available().build(&scene.positions, &scene.triangles)?;
    let transfer = probelight_transfer::bake(&scene, Some(caster.as_ref()), &BakeOptions::default(), &Progress::default())?;
    let prt = PrtScene::new(&scene, transfer, "{\"tool\":\"live_bench\"}".into());
    eprintln!("  baked {} vertices in {:.1} s", prt.num_vertices(), t.elapsed().as_secs_f64());
    if a.mesh.is_none() {
        prt.write(&cache)?;
    }
    Ok(prt)
}

/// Writes `n` synthetic 2400×1700 mirror-ball frames (uncompressed f32 EXR).
fn probe_frames(n: usize) -> Result<(tempfile::TempDir, Vec<PathBuf>, MappingSpec)> {
    let (w, h) = (2400, 1700);
    let spec = MappingSpec::new(MappingKind::MirrorBall).with_circle(BallCircle { cx: 1200.0, cy: 850.0, radius: 850.0 });
    let mapping = spec.build(w, h, &Frame::Default)?;
    let params = SynthParams { frames: n, supersample: 1, ..SynthParams::default() };
    let dir = tempfile::tempdir()?;
    let opts = ExrWriteOptions { sample: WriteSample::Float, compression: WriteCompression::None };
    let mut paths = Vec::new();
    for k in 0..n {
        let img = params.render_frame(mapping.as_ref(), k);
        let p = dir.path().join(format!("ball_{k:04}.exr"));
        probelight_probe::io::exr::write(&p, &img, opts)?;
        paths.push(p);
    }
    Ok((dir, paths, spec))
}

fn main() -> Result<()> {
    let a = parse_args()?;
    let ctx = Arc::new(probelight_gpu::GpuContext::new_headless()?);
    let scene = bunny_scene(&a)?;
    eprintln!("scene: {} vertices, {} triangles, order {}", scene.num_vertices(), scene.triangles.len(), scene.transfer.order);
    let n = a.frames + 1;
    eprintln!("writing {n} synthetic 2400x1700 mirror-ball frames …");
    let (_dir, paths, spec) = probe_frames(n)?;
    println!("adapter: {}", ctx.describe());
    println!(
        "render {}x{}, probe 2400x1700 mirror ball, {} projection, order 4, {} frames per factor{}",
        a.size.0,
        a.size.1,
        if a.backend == ProjectionBackend::Gpu { "GPU" } else { "CPU" },
        a.frames,
        if a.readback { ", image read back" } else { "" }
    );
    println!();
    println!("| K | projected | decode | wait | upload | downsample | project | filter | render | readback | total ms | fps |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for &k in &a.factors {
        let source = LiveSource::open(SourceSpec::Files { paths: paths.clone(), fps: 30.0 })?;
        let settings = LiveSettings { order: 4, downsample: k, backend: a.backend, ..LiveSettings::default() };
        let mut p = LivePipeline::new(
            Arc::clone(&ctx),
            vec![scene.clone()],
            source,
            spec,
            Frame::Default,
            settings,
            Pacing::EveryFrame,
            (a.size.0, a.size.1, 1),
        )?;
        let camera = p.camera(&CameraSpec::default());
        let mut sum = StageTimings::default();
        for f in 0..n {
            let now = p.now();
            p.step(now, &camera)?;
            if a.readback {
                p.read_back()?;
            }
            if f > 0 {
                sum.add_scaled(p.timings(), 1.0 / a.frames as f64);
            }
        }
        let (pw, ph) = probelight_probe::downsample::output_size(2400, 1700, k);
        let total = sum.total();
        println!(
            "| {k} | {pw}x{ph} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.2} | {:.1} | {:.1} | {:.1} | {:.1} |",
            sum.decode,
            sum.wait,
            sum.upload,
            sum.downsample,
            sum.project,
            sum.filter,
            sum.render,
            sum.readback,
            total,
            1000.0 / total
        );
    }
    Ok(())
}
