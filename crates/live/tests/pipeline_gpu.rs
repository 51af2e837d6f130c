//! The live pipeline on a GPU adapter (lavapipe in CI): the headless demo's
//! frames, backend agreement, live settings. Skips locally without an
//! adapter; under `CI=true` a missing adapter fails ([`test_context`]).

use std::sync::Arc;

use probelight_gpu::test_context;
use probelight_live::demo::DemoScene;
use probelight_live::headless::{coverage, render_sequence, OutputSpec};
use probelight_live::{LivePipeline, Rebuilds as LiveRebuilds, LiveSettings, LiveSource, Pacing, ProjectionBackend, Scheduling, SourceSpec, UploadFormat};
use probelight_probe::mapping::{Frame, MappingKind, MappingSpec};
use probelight_probe::synth::SynthParams;
use probelight_render::{Backdrop, CameraSpec, ToneCurve};
use probelight_sh::Window;
use probelight_temporal::FilterSpec;
use probelight_transfer::bake::TransferKind;
use probelight_transfer::PrtScene;

fn synth_source(frames: usize) -> LiveSource {
    let params = SynthParams { frames, supersample: 2, ..SynthParams::default() };
    LiveSource::open(SourceSpec::synthetic_latlong(params, 128, 64)).unwrap()
}

fn pipeline(ctx: &Arc<probelight_gpu::GpuContext>, scenes: Vec<PrtScene>, settings: LiveSettings, frames: usize) -> LivePipeline {
    LivePipeline::new(
        Arc::clone(ctx),
        scenes,
        synth_source(frames),
        MappingSpec::new(MappingKind::Equirect),
        Frame::Default,
        settings,
        Pacing::EveryFrame,
        (160, 90, 1),
    )
    .unwrap()
}

/// The test adapter and the preview demo scene baked with `kind` (in a
/// temporary cache); `None` without an adapter (outside CI).
fn gpu_and_demo(kind: TransferKind) -> Option<(Arc<probelight_gpu::GpuContext>, PrtScene)> {
    let ctx = Arc::new(test_context()?);
    let cache = tempfile::tempdir().unwrap();
    Some((ctx, demo_scene(cache.path(), kind)))
}

/// The preview demo bake, cached in `dir`.
fn demo_scene(dir: &std::path::Path, kind: TransferKind) -> PrtScene {
    DemoScene::preview().load_or_bake(kind, dir, &mut |_| {}).unwrap().scene
}

/// Headless demo frames: the scene covers a good part of the frame (not all
/// backdrop), the frames change over the sequence, and two runs from a
/// cold and a warm cache write byte-identical PNGs (lavapipe and the bake
/// are deterministic; the cache must not change the result).
#[test]
fn headless_demo_frames_are_non_empty_and_deterministic() {
    let Some(ctx) = test_context() else { return };
    let ctx = Arc::new(ctx);
    let cache = tempfile::tempdir().unwrap();
    let first = DemoScene::preview().load_or_bake(TransferKind::Interreflected, cache.path(), &mut |_| {}).unwrap();
    assert!(first.baked_seconds.is_some(), "cold cache bakes");
    let second = DemoScene::preview().load_or_bake(TransferKind::Interreflected, cache.path(), &mut |_| {}).unwrap();
    assert!(second.baked_seconds.is_none(), "warm cache reads {}", second.path.display());
    assert_eq!(first.scene.transfer.data, second.scene.transfer.data);

    let run = |scene: PrtScene, dir: &std::path::Path| {
        let mut p = pipeline(&ctx, vec![scene], LiveSettings { specular: 0.1, ..LiveSettings::default() }, 3);
        let out = OutputSpec { dir: dir.to_path_buf(), stem: "frame".into(), exr: false, tone: ToneCurve::Filmic };
        let mut covered = Vec::new();
        let s = render_sequence(&mut p, &DemoScene::preview().camera(), 3, &out, &mut |_, img| covered.push(coverage(img))).unwrap();
        (s, covered)
    };
    let (d1, d2) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let (s1, cov) = run(first.scene, d1.path());
    let (s2, _) = run(second.scene, d2.path());
    assert_eq!(s1.frames, 3);
    for c in &cov {
        // the demo camera: the knot and spheres cover ~13 % (measured)
        assert!(*c > 0.08, "object coverage {c}");
    }
    let bytes: Vec<Vec<u8>> = s1.files.iter().map(|f| std::fs::read(f).unwrap()).collect();
    for (a, b) in s1.files.iter().zip(&s2.files) {
        assert_eq!(std::fs::read(a).unwrap(), std::fs::read(b).unwrap(), "{} differs between runs", a.display());
    }
    assert_ne!(bytes[0], bytes[2], "the lighting changes over the sequence");
}

/// GPU and CPU projection give the same lighting (both compute the CPU
/// reference quadrature; f32 accumulation differs at ~1e-6 of L00, 1e-4 allowed).
#[test]
fn gpu_and_cpu_backends_agree() {
    let Some((ctx, scene)) = gpu_and_demo(TransferKind::Unshadowed) else { return };
    for k in [1, 4] {
        let mut lights = Vec::new();
        for backend in [ProjectionBackend::Gpu, ProjectionBackend::Cpu] {
            let mut p = pipeline(&ctx, vec![scene.clone()], LiveSettings { backend, downsample: k, ..LiveSettings::default() }, 2);
            let cam = p.camera(&CameraSpec::default());
            p.step(p.now(), &cam).unwrap();
            lights.push(p.lighting().clone());
        }
        let l00 = lights[0].coeffs()[0][0].abs();
        for (a, b) in lights[0].coeffs().iter().zip(lights[1].coeffs()) {
            for c in 0..3 {
                assert!((a[c] - b[c]).abs() < 1e-4 * l00, "K={k}: {a:?} vs {b:?}");
            }
        }
    }
}

/// Live setting changes rebuild only what depends on them, and take effect
/// on the current frame without advancing.
#[test]
fn settings_changes_rebuild_only_what_depends_on_them() {
    let Some(ctx) = test_context() else { return };
    let ctx = Arc::new(ctx);
    let cache = tempfile::tempdir().unwrap();
    let scenes = vec![demo_scene(cache.path(), TransferKind::Unshadowed), demo_scene(cache.path(), TransferKind::Shadowed)];
    let mut p = pipeline(&ctx, scenes, LiveSettings::default(), 4);
    p.pacer_mut().pause(std::time::Duration::ZERO);
    let cam = p.camera(&CameraSpec::default());
    let step = p.step(p.now(), &cam).unwrap();
    assert!(step.lit && step.rendered);
    let unwindowed = p.lighting().clone();
    let image0 = p.read_back().unwrap();

    // nothing changed: no relighting, no draw
    let step = p.step(p.now(), &cam).unwrap();
    assert!(!step.lit && !step.rendered);

    let base = p.rebuilds();
    let mut s = p.settings().clone();
    s.window = Window::Hanning;
    p.set_settings(s.clone()).unwrap();
    assert_eq!(p.rebuilds(), base, "a window change rebuilds nothing");
    let step = p.step(p.now(), &cam).unwrap();
    assert!(step.lit && step.rendered && step.tick.index == 0, "re-lit in place");
    let w = Window::Hanning.factors(4).unwrap();
    for (i, (a, b)) in p.lighting().coeffs().iter().zip(unwindowed.coeffs()).enumerate() {
        let l = (i as f64).sqrt().floor() as usize;
        for c in 0..3 {
            assert!((a[c] - w[l] * b[c]).abs() <= 1e-12 * b[c].abs().max(1.0), "coefficient {i}");
        }
    }

    s.exposure = 2.0;
    p.set_settings(s.clone()).unwrap();
    assert_eq!(p.rebuilds(), base, "exposure is a display setting");

    s.order = 3;
    p.set_settings(s.clone()).unwrap();
    assert_eq!(p.rebuilds().projector, base.projector + 1);
    p.step(p.now(), &cam).unwrap();
    assert_eq!(p.lighting().order(), 3);

    s.filter = FilterSpec::Ema { tau: 0.5 };
    p.set_settings(s.clone()).unwrap();
    assert_eq!((p.rebuilds().filter, p.rebuilds().renderer), (base.filter + 1, base.renderer));
    assert!(p.step(p.now(), &cam).unwrap().lit, "a new filter re-lights");

    s.specular = 0.5;
    s.backdrop = Backdrop::Transparent;
    p.set_settings(s.clone()).unwrap();
    assert_eq!(p.rebuilds(), LiveRebuilds { filter: base.filter + 1, projector: base.projector + 1, ..base }, "k_s and the backdrop rebuild nothing");
    let step = p.step(p.now(), &cam).unwrap();
    assert!(!step.lit && step.rendered, "redrawn, not re-lit");

    s.transfer = 1;
    p.set_settings(s.clone()).unwrap();
    assert_eq!(p.rebuilds().renderer, base.renderer + 1, "a new transfer rebuilds the renderer");
    p.step(p.now(), &cam).unwrap();
    let image1 = p.read_back().unwrap();
    assert_ne!(image0.pixels, image1.pixels, "shadowed transfer over a transparent backdrop looks different");

    // invalid settings are rejected and leave the pipeline as it was
    let before = p.settings().clone();
    for bad in [
        LiveSettings { order: 0, ..before.clone() },
        LiveSettings { order: 9, ..before.clone() },
        LiveSettings { downsample: 0, ..before.clone() },
        LiveSettings { transfer: 2, ..before.clone() },
        LiveSettings { specular: -1.0, ..before.clone() },
        LiveSettings { filter: FilterSpec::Gaussian { sigma: 1.0 }, ..before.clone() },
    ] {
        assert!(p.set_settings(bad).is_err());
        assert_eq!(p.settings(), &before);
    }
}

/// Overlapped scheduling (frame k+1 uploaded and projected while frame k
/// renders, two projector slots) renders exactly the frames serial
/// scheduling renders, with the same lighting, for every frame of a
/// sequence, with and without downsampling and with the f16 upload; each
/// frame is uploaded once (the renderer binds the projector's slot and
/// uploads nothing itself). After each frame the next one is already in
/// flight; a seek discards it and lights the frame asked for.
#[test]
fn overlapped_scheduling_renders_what_serial_renders() {
    let Some((ctx, scene)) = gpu_and_demo(TransferKind::Shadowed) else { return };
    let frames = 4;
    for (k, upload) in [(1, UploadFormat::F32), (2, UploadFormat::F32), (1, UploadFormat::F16)] {
        let mut runs = Vec::new();
        for scheduling in [Scheduling::Serial, Scheduling::Overlapped] {
            let settings = LiveSettings { downsample: k, scheduling, upload, specular: 0.3, ..LiveSettings::default() };
            let mut p = pipeline(&ctx, vec![scene.clone()], settings, frames);
            let cam = p.camera(&CameraSpec::default());
            let mut out = Vec::new();
            for f in 0..frames {
                let step = p.step(p.now(), &cam).unwrap();
                assert!(step.lit && step.tick.index == f);
                let expect_next = (scheduling == Scheduling::Overlapped && f + 1 < frames).then_some(f + 1);
                assert_eq!(p.prepared_index(), expect_next, "{scheduling:?} after frame {f}");
                assert_eq!(p.timings().overlapped, scheduling == Scheduling::Overlapped);
                out.push((p.lighting().clone(), p.read_back().unwrap()));
            }
            assert_eq!(p.renderer().probe_uploads(), 0, "{scheduling:?}: the renderer uploaded a probe itself");
            runs.push(out);
        }
        for (f, ((ls, is), (lo, io))) in runs[0].iter().zip(&runs[1]).enumerate() {
            assert_eq!(ls.coeffs(), lo.coeffs(), "K={k} {upload:?} frame {f}: lighting");
            assert!(is.pixels == io.pixels, "K={k} {upload:?} frame {f}: image");
        }
    }

    // a seek while frame 1 is in flight: frame 3 is lit, equal to its serial lighting
    let mut p = pipeline(&ctx, vec![scene.clone()], LiveSettings::default(), frames);
    let cam = p.camera(&CameraSpec::default());
    p.step(p.now(), &cam).unwrap();
    assert_eq!(p.prepared_index(), Some(1));
    let now = p.now();
    p.pacer_mut().seek(3, now);
    let step = p.step(p.now(), &cam).unwrap();
    assert_eq!((step.tick.index, p.current_index()), (3, Some(3)));
    let mut serial = pipeline(&ctx, vec![scene], LiveSettings { scheduling: Scheduling::Serial, ..LiveSettings::default() }, frames);
    let now = serial.now();
    serial.pacer_mut().seek(3, now);
    serial.step(serial.now(), &cam).unwrap();
    assert_eq!(p.lighting().coeffs(), serial.lighting().coeffs());
}

/// The CPU backend uploads each frame once, into the renderer.
#[test]
fn cpu_backend_uploads_each_frame_once() {
    let Some((ctx, scene)) = gpu_and_demo(TransferKind::Unshadowed) else { return };
    let mut p = pipeline(&ctx, vec![scene], LiveSettings { backend: ProjectionBackend::Cpu, ..LiveSettings::default() }, 3);
    let cam = p.camera(&CameraSpec::default());
    for _ in 0..3 {
        p.step(p.now(), &cam).unwrap();
    }
    assert_eq!(p.renderer().probe_uploads(), 3);
    assert_eq!(p.prepared_index(), None, "the CPU backend does not work ahead");
}

/// A probe file of another size mid-sequence stops the pipeline when that
/// frame is due (not ahead, while the frame before it is shown) with an
/// error naming the file, in both schedulings.
#[test]
fn wrong_size_frame_mid_sequence_names_the_file() {
    let Some((ctx, scene)) = gpu_and_demo(TransferKind::Unshadowed) else { return };
    let dir = tempfile::tempdir().unwrap();
    let mut paths = Vec::new();
    for (k, (w, h)) in [(64, 32), (64, 32), (32, 16)].into_iter().enumerate() {
        let p = dir.path().join(format!("f{k}.pfm"));
        probelight_probe::io::pfm::write(&p, &probelight_probe::HdrImage::new(w, h)).unwrap();
        paths.push(p);
    }
    for scheduling in [Scheduling::Serial, Scheduling::Overlapped] {
        let source = LiveSource::open(SourceSpec::Files { paths: paths.clone(), fps: 30.0 }).unwrap();
        let mut p = LivePipeline::new(
            Arc::clone(&ctx),
            vec![scene.clone()],
            source,
            MappingSpec::new(MappingKind::Equirect),
            Frame::Default,
            LiveSettings { scheduling, ..LiveSettings::default() },
            Pacing::EveryFrame,
            (32, 24, 1),
        )
        .unwrap();
        let cam = p.camera(&CameraSpec::default());
        p.step(p.now(), &cam).unwrap();
        p.step(p.now(), &cam).unwrap();
        let e = p.step(p.now(), &cam).expect_err("frame 2 has another size").to_string();
        assert!(e.contains("f2.pfm") && e.contains("(32, 16)") && e.contains("(64, 32)"), "{scheduling:?}: {e}");
    }
}

/// The live pipeline reports GPU timestamps of its passes (on an adapter
/// with timestamp queries): positive, and never longer than the slowest
/// wall-clock time of the same stage when every stage is waited for.
#[test]
fn gpu_stage_times_are_reported_and_bounded_by_the_wall_clock() {
    let Some((ctx, scene)) = gpu_and_demo(TransferKind::Unshadowed) else { return };
    if !ctx.has_timestamps() {
        eprintln!("skipping: the adapter has no timestamp queries");
        return;
    }
    let settings = LiveSettings { downsample: 2, scheduling: Scheduling::Serial, gpu_timing: true, ..LiveSettings::default() };
    let mut p = pipeline(&ctx, vec![scene], settings, 4);
    let cam = p.camera(&CameraSpec::default());
    let (mut wall_project, mut wall_render) = (0.0f64, 0.0f64);
    for _ in 0..4 {
        p.step(p.now(), &cam).unwrap();
        let t = p.timings();
        wall_project = wall_project.max(t.downsample + t.project);
        wall_render = wall_render.max(t.render);
    }
    let t = *p.timings();
    assert!(t.gpu_project > 0.0 && t.gpu_downsample > 0.0 && t.gpu_render > 0.0, "{t:?}");
    assert!(t.gpu_downsample + t.gpu_project <= wall_project, "{t:?} vs wall {wall_project}");
    assert!(t.gpu_render <= wall_render, "{t:?} vs wall {wall_render}");
    // off again: nothing more is measured, and nothing was rebuilt for it
    let rebuilds = p.rebuilds();
    p.set_settings(LiveSettings { gpu_timing: false, ..p.settings().clone() }).unwrap();
    assert_eq!(p.rebuilds(), rebuilds);
    p.step(p.now(), &cam).unwrap();
    assert_eq!((p.timings().gpu_project, p.timings().gpu_render), (0.0, 0.0));
}

/// Real-time pacing with overlapped scheduling, on a fake clock: frames
/// decoded ahead are started early (never waiting for the decoder), a frame
/// the clock skips past is discarded, and every frame lit has exactly the
/// lighting a serial pipeline computes for it.
#[test]
fn real_time_overlap_drops_skipped_frames_and_lights_the_due_one() {
    let Some((ctx, scene)) = gpu_and_demo(TransferKind::Unshadowed) else { return };
    let make = |scheduling| {
        LivePipeline::new(
            Arc::clone(&ctx),
            vec![scene.clone()],
            synth_source(8),
            MappingSpec::new(MappingKind::Equirect),
            Frame::Default,
            LiveSettings { scheduling, ..LiveSettings::default() },
            Pacing::RealTime,
            (64, 36, 1),
        )
        .unwrap()
    };
    let mut serial = make(Scheduling::Serial);
    let mut p = make(Scheduling::Overlapped);
    let cam = p.camera(&CameraSpec::default());
    let at = |k: f64| std::time::Duration::from_secs_f64(k / 30.0 + 1e-4);
    // frame times: 0, then 1 (next in order), then 5 (2–4 skipped), 6
    for (k, due) in [(0.0, 0), (1.0, 1), (5.0, 5), (6.0, 6)] {
        let step = p.step(at(k), &cam).unwrap();
        assert_eq!((step.tick.index, p.current_index()), (due, Some(due)));
        serial.step(at(k), &cam).unwrap();
        assert_eq!(p.lighting().coeffs(), serial.lighting().coeffs(), "frame {due}");
        // a repeat tick once the decode thread has had time: the next frame
        // is started then (try_fetch), and only that one
        let t0 = std::time::Instant::now();
        while p.prepared_index().is_none() {
            assert!(t0.elapsed().as_secs() < 20, "frame {} never started ahead", due + 1);
            std::thread::sleep(std::time::Duration::from_millis(5));
            assert!(!p.step(at(k), &cam).unwrap().lit);
        }
        assert_eq!(p.prepared_index(), Some(due + 1));
    }
    assert_eq!(p.pacer().counters().0, 3, "frames 2, 3 and 4 were dropped");
}
