//! Per-stage milliseconds and frames/s of the live pipeline (Hajisharif's (2012)
//! table 4.2: 9 fps at 1628×814 up to 64 fps at 50×25 on a GTX 580).
//!
//! ```text
//! probelight bake bun_zipper.ply --ground-plane -o bunny.prt          # shadowed, order 4
//! cargo run --release -p probelight-live --example live_bench -- --prt bunny.prt
//! ```
//!
//! Setup: a 1280×720 render of the scene (no supersampling), probe frames
//! of 2400×1700 with a mirror ball of radius 850 centred in the frame (the
//! Hajisharif's camera frames), synthesised once from the built-in synthetic
//! sequence and stored as uncompressed f32 EXR files so that decoding is
//! real; downsampling factors 1, 2, 4, 8, 16, 32. Each factor runs
//! `--frames` frames (after one warm-up frame) with every frame processed
//! ([`Pacing::EveryFrame`]), once per scheduling, and reports the mean of
//! each stage and the wall-clock frames per second (frames / time from the
//! end of the warm-up frame until the GPU is idle after the last).
//! `serial`: every stage waited for, so the stages add up to the frame
//! time (`Σ ms`). `overlapped`: frame k+1 uploaded and projected in the
//! other projector slot while frame k renders; the stages are then the
//! pipeline thread's own costs and stalls (`upload` = packing and queueing,
//! `project` = waiting for the coefficients). Decoding runs ahead on its
//! own thread either way (`wait` is the stall when it does not keep up);
//! `--memory` preloads the frames (a memory source, no copy per frame) to
//! measure the GPU pipeline without the decoder. The `GPU …` columns are
//! the passes' own durations from timestamp queries (where the adapter has
//! them; the mean of the latest measured frames), on serial rows only
//! unless `--gpu-timing` (timestamps can serialise overlapped frames).
//!
//! Options: `--prt FILE` (default: bake the Stanford bunny from the shared
//! data with a ground plane, shadowed, order 4, cached in the temp dir),
//! `--mesh PLY`, `--frames N` (default 10), `--size WxH` (default
//! 1280x720), `--backend gpu|cpu`, `--factors 1,2,4`, `--readback` (also
//! copy every rendered image back, as headless output does),
//! `--scheduling serial|overlapped|both` (default both), `--upload f32|f16`,
//! `--memory`, `--distinct N` (write only N probe frames and loop over
//! them: long runs on a fast GPU without gigabytes of frames).

use std::path::PathBuf;
use std::sync::Arc;

use probelight_live::lighting::GpuOptions;
use probelight_live::{
    Backend as ProjectionBackend, LightingConfig, LivePipeline, LiveSettings, LiveSource, Pacing, PipelineParts, RenderSize, Scheduling,
    SourceSpec, StageTimings, UploadFormat,
};
use probelight_probe::io::exr::{ExrWriteOptions, WriteCompression, WriteSample};
use probelight_probe::mapping::{BallCircle, MappingKind, MappingSpec, ProbeAxes};
use probelight_probe::synth::SynthParams;
use probelight_probe::HdrImage;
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
    scheduling: Vec<Scheduling>,
    upload: UploadFormat,
    memory: bool,
    distinct: Option<usize>,
    gpu_timing: bool,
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
        scheduling: vec![Scheduling::Serial, Scheduling::Overlapped],
        upload: UploadFormat::F32,
        memory: false,
        distinct: None,
        gpu_timing: false,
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
            "--memory" => a.memory = true,
            "--distinct" => a.distinct = Some(val()?.parse()?),
            "--gpu-timing" => a.gpu_timing = true,
            "--upload" => {
                a.upload = match val()?.as_str() {
                    "f32" => UploadFormat::F32,
                    "f16" => UploadFormat::F16,
                    other => return Err(format!("--upload {other}: f32 or f16").into()),
                }
            }
            "--scheduling" => {
                a.scheduling = match val()?.as_str() {
                    "serial" => vec![Scheduling::Serial],
                    "overlapped" => vec![Scheduling::Overlapped],
                    "both" => vec![Scheduling::Serial, Scheduling::Overlapped],
                    other => return Err(format!("--scheduling {other}: serial, overlapped or both").into()),
                }
            }
            "--help" | "-h" => {
                println!(
                    "live_bench [--prt FILE | --mesh PLY] [--frames N] [--size WxH] [--backend gpu|cpu] [--factors 1,2,4] [--readback] \\
                     [--scheduling serial|overlapped|both] [--upload f32|f16] [--memory] [--distinct N] [--gpu-timing]"
                );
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
        None => probelight_testkit::data_file("meshes/stanford_bunny/bun_zipper.ply")
            .ok_or("no --prt or --mesh, and the shared bunny is absent")?,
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
    let mapping = spec.build(w, h, &ProbeAxes::Default)?;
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
    let distinct = a.distinct.unwrap_or(n).clamp(1, n);
    eprintln!("writing {distinct} synthetic 2400x1700 mirror-ball frames …");
    let (_dir, paths, spec) = probe_frames(distinct)?;
    println!("adapter: {}", ctx.describe());
    println!(
        "render {}x{}, probe 2400x1700 mirror ball, {} projection, order 4, {:?} upload, {} frames per factor{}{}",
        a.size.0,
        a.size.1,
        if a.backend == ProjectionBackend::Gpu { "GPU" } else { "CPU" },
        a.upload,
        a.frames,
        if a.readback { ", image read back" } else { "" },
        if a.memory { ", frames preloaded in memory (no decoding)" } else { "" }
    );
    println!();
    println!("| K | projected | mode | decode | wait | upload | downsample | project | filter | render | readback | Σ ms | fps | GPU down | GPU proj | GPU render |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let memory: Option<Vec<Arc<HdrImage>>> = if a.memory {
        let mut reader = probelight_probe::io::ImageReader::new();
        let mut frames = Vec::new();
        for p in &paths {
            let mut img = HdrImage::new(0, 0);
            reader.read_into(p, &mut img)?;
            frames.push(Arc::new(img));
        }
        Some(frames)
    } else {
        None
    };
    for &k in &a.factors {
        for &scheduling in &a.scheduling {
            let source = match &memory {
                Some(frames) => LiveSource::open(SourceSpec::Memory { frames: frames.clone(), fps: 30.0, name: "preloaded".into() })?,
                None => LiveSource::open(SourceSpec::Files { paths: paths.clone(), fps: 30.0 })?,
            };
            // timestamps only where nothing overlaps anyway (some drivers serialise timed submissions)
            let gpu_timing = a.gpu_timing || scheduling == Scheduling::Serial;
            let lighting = LightingConfig {
                mapping: Some(spec),
                order: 4,
                downsample: k,
                backend: a.backend,
                gpu: GpuOptions { upload: a.upload, timing: gpu_timing, ..GpuOptions::default() },
                ..LightingConfig::default()
            };
            let settings = LiveSettings { lighting, scheduling, ..LiveSettings::default() };
            let size = RenderSize { width: a.size.0, height: a.size.1, supersample: 1 };
            let parts = PipelineParts {
                gpu: Some(Arc::clone(&ctx)),
                scenes: vec![scene.clone().into()],
                source,
                settings,
                pacing: Pacing::EveryFrame,
                size,
            };
            let mut p = LivePipeline::new(parts)?;
            p.pacer_mut().set_looping(distinct < n);
            let camera = p.camera(&CameraSpec::default());
            let mut sum = StageTimings::default();
            let mut t0 = std::time::Instant::now();
            for f in 0..n {
                let now = p.now();
                p.step(now, &camera)?;
                if a.readback {
                    p.read_back()?;
                }
                if f == 0 {
                    // warm-up done: pipelines compiled, first frame in place
                    ctx.wait_idle()?;
                    t0 = std::time::Instant::now();
                } else {
                    sum.add_scaled(p.timings(), 1.0 / a.frames as f64);
                }
            }
            ctx.wait_idle()?;
            let wall_fps = a.frames as f64 / t0.elapsed().as_secs_f64();
            let (pw, ph) = probelight_probe::downsample::output_size(2400, 1700, k);
            println!(
                "| {k} | {pw}x{ph} | {} | {:.1} | {:.1} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.1} | {:.1} | {:.1} | {:.3} | {:.3} | {:.3} |",
                if scheduling == Scheduling::Serial { "serial" } else { "overlapped" },
                sum.decode,
                sum.wait,
                sum.upload,
                sum.downsample,
                sum.project,
                sum.filter,
                sum.render,
                sum.readback,
                sum.total(),
                wall_fps,
                sum.gpu_downsample,
                sum.gpu_project,
                sum.gpu_render
            );
        }
    }
    Ok(())
}
