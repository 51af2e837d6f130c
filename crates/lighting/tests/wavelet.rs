//! The per-frame wavelet lighting against its parts computed independently
//! (the f64 resampling reference, the transform, a full sort), and the
//! incremental approximation (Overbeck et al. 2006) against approximating
//! each frame from scratch on the synthetic sun sequence.

use probelight_lighting::wavelet::{resample_reference, WaveletConfig, WaveletLighting};
use probelight_probe::mapping::{Equirect, Mapping, MirrorBall, IDENTITY};
use probelight_probe::synth::SynthParams;
use probelight_wavelet::{haar, Cube, SparseVector, Terms};

fn rel_l2(a: &[[f32; 3]], b: &[[f32; 3]]) -> f64 {
    let (mut num, mut den) = (0.0f64, 0.0f64);
    for (x, y) in a.iter().zip(b) {
        for c in 0..3 {
            num += (x[c] as f64 - y[c] as f64).powi(2);
            den += (y[c] as f64).powi(2);
        }
    }
    (num / den).sqrt()
}

/// `process` = the f64 resampling reference → the transform (in f64) → the
/// K largest area-weighted terms, for a mirror ball and a lat-long.
#[test]
fn frame_is_resample_then_transform_then_select() {
    let params = SynthParams { supersample: 1, ..SynthParams::default() };
    let maps: Vec<Box<dyn Mapping>> =
        vec![Box::new(MirrorBall::new(160, 160, IDENTITY).unwrap()), Box::new(Equirect::new(256, 128, IDENTITY).unwrap())];
    for m in &maps {
        let frame = params.render_frame(m.as_ref(), 40);
        let config = WaveletConfig { face_size: 16, terms: Terms::Count(120), ..WaveletConfig::default() };
        let mut lighting = WaveletLighting::new(config, m.as_ref()).unwrap();
        let got = lighting.process(&frame).unwrap();
        assert_eq!(got.lighting, got.update);
        assert_eq!(got.lighting.len(), 120);
        let cube = Cube::new(16).unwrap();
        let mut coeffs = resample_reference(m.as_ref(), &cube, &frame);
        haar::forward(&mut coeffs, 16);
        let coeffs: Vec<[f32; 3]> = coeffs.iter().map(|c| c.map(|x| x as f32)).collect();
        assert!(rel_l2(lighting.coefficients(), &coeffs) < 1e-5);
        let weights: Vec<f32> = cube.support_solid_angles().iter().map(|&w| w as f32).collect();
        let want = SparseVector::largest(&coeffs, Some(&weights), Terms::Count(120)).unwrap();
        assert_eq!(got.lighting.indices(), want.indices(), "{:?}", m.size());
        assert!(rel_l2(got.lighting.values(), want.values()) < 1e-5);
    }
}

/// The smallest number of from-scratch terms whose error is at most `err`.
fn equivalent_terms(coeffs: &[[f32; 3]], weights: &[f32], err: f64) -> usize {
    let (mut lo, mut hi) = (1usize, coeffs.len());
    while lo < hi {
        let mid = (lo + hi) / 2;
        let approx = SparseVector::largest(coeffs, Some(weights), Terms::Count(mid)).unwrap().to_dense();
        if rel_l2(&approx, coeffs) <= err {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    lo
}

/// Incremental (Overbeck 2006) against from scratch at equal `K` over
/// `frames`: per frame both errors and the from-scratch terms the
/// incremental error is worth (printed); returns, from the fourth frame on,
/// whether incremental was better and that term ratio.
fn incremental_vs_scratch(
    name: &str,
    m: &dyn Mapping,
    frames: impl Iterator<Item = probelight_probe::HdrImage>,
    k: usize,
) -> Vec<(bool, f64)> {
    let base = WaveletConfig { face_size: 32, terms: Terms::Count(k), ..WaveletConfig::default() };
    let mut scratch = WaveletLighting::new(base, m).unwrap();
    let mut inc = WaveletLighting::new(WaveletConfig { incremental: true, ..base }, m).unwrap();
    let weights: Vec<f32> = scratch.cube().support_solid_angles().iter().map(|&w| w as f32).collect();
    let mut out = Vec::new();
    for (n, img) in frames.enumerate() {
        let s = scratch.process(&img).unwrap();
        let i = inc.process(&img).unwrap();
        assert!(i.update.len() <= k);
        let exact = scratch.coefficients().to_vec();
        assert_eq!(inc.coefficients(), &exact[..]);
        let (es, ei) = (rel_l2(&s.lighting.to_dense(), &exact), rel_l2(&i.lighting.to_dense(), &exact));
        let eq = equivalent_terms(&exact, &weights, ei);
        eprintln!(
            "{name} frame {n}: from scratch {es:.3e}, incremental {ei:.3e} ({} terms held) = from scratch with {eq} terms",
            i.lighting.len()
        );
        if n >= 3 {
            out.push((ei < es, eq as f64 / k as f64));
        }
    }
    let mean = out.iter().map(|p| p.1).sum::<f64>() / out.len() as f64;
    eprintln!("{name}: incremental K = {k} matches from scratch with {mean:.1}x the terms on average");
    out
}

/// On the synthetic sequence (sun moving ~1° per frame, lamp on), keeping
/// the approximation across frames beats approximating from scratch at
/// equal K on every frame after the first three, and its error equals
/// what from scratch needs several times the terms for (printed).
#[test]
fn incremental_beats_from_scratch_on_the_sun_sequence() {
    let params = SynthParams { supersample: 1, ..SynthParams::default() };
    let m = Equirect::new(512, 256, IDENTITY).unwrap();
    let per_frame = incremental_vs_scratch("synthetic", &m, (20..36).map(|f| params.render_frame(&m, f)), 100);
    for (n, (better, _)) in per_frame.iter().enumerate() {
        assert!(better, "frame {}: incremental is not better", n + 3);
    }
    assert!(per_frame.iter().map(|p| p.1).sum::<f64>() / per_frame.len() as f64 > 1.0);
}

/// A real probe sequence: Grace Cathedral (Probulator's 256×128 lat-long,
/// `../shared/data`) panned by one pixel (1.4°) per frame, a camera turning
/// on the spot. Incremental wins on average, as on the synthetic sequence
/// (figures printed; BENCHMARKS.md).
#[test]
fn incremental_on_a_panned_real_probe() {
    let Some(path) = probelight_testkit::data_file("probes/probulator_latlong_256x128/grace.hdr") else { return };
    let probe = probelight_probe::io::read_image(&path).unwrap();
    let (w, h) = (probe.width, probe.height);
    let m = Equirect::new(w, h, IDENTITY).unwrap();
    let pan = |shift: usize| {
        let mut img = probelight_probe::HdrImage::new(w, h);
        for j in 0..h {
            for i in 0..w {
                *img.get_mut(i, j) = probe.get((i + shift) % w, j);
            }
        }
        img
    };
    let per_frame = incremental_vs_scratch("grace panned", &m, (0..12).map(pan), 100);
    let mean = per_frame.iter().map(|p| p.1).sum::<f64>() / per_frame.len() as f64;
    assert!(mean > 1.0, "{mean}");
}

mod stage {
    //! The lighting stage's per-frame wavelet lighting
    //! ([`LightingConfig::wavelet`]) against [`WaveletLighting`] run on its
    //! own: the lighting of the same frame as the SH, reused with the
    //! projection by the change detector, the stage's streaming filter
    //! applied to all coefficients before the selection, and the same on
    //! the GPU backend (the wavelet side runs on the CPU there too).

    use std::sync::Arc;

    use probelight_lighting::wavelet::{WaveletConfig, WaveletLighting};
    use probelight_lighting::{Backend, LightingConfig, LightingError, LightingStage};
    use probelight_probe::mapping::{MappingKind, MappingSpec, ProbeAxes};
    use probelight_probe::synth::SynthParams;
    use probelight_probe::HdrImage;
    use probelight_temporal::FilterSpec;
    use probelight_wavelet::Terms;

    const SMALL: WaveletConfig = WaveletConfig { face_size: 8, terms: Terms::Count(30), area_weighted: true, incremental: false };
    const SIZE: (usize, usize) = (64, 32);

    fn frames(n: usize) -> Vec<HdrImage> {
        let params = SynthParams { frames: 60, supersample: 1, ..SynthParams::default() };
        let m = MappingSpec::new(MappingKind::Equirect).build(SIZE.0, SIZE.1, &ProbeAxes::Default).unwrap();
        (0..n).map(|k| params.render_frame(m.as_ref(), 20 * k)).collect()
    }

    fn alone(config: WaveletConfig) -> WaveletLighting {
        let m = MappingSpec::new(MappingKind::Equirect).build(SIZE.0, SIZE.1, &ProbeAxes::Default).unwrap();
        WaveletLighting::new(config, m.as_ref()).unwrap()
    }

    fn config(backend: Backend, filter: FilterSpec) -> LightingConfig {
        LightingConfig { mapping: Some(MappingKind::Equirect.into()), backend, filter, wavelet: Some(SMALL), ..LightingConfig::default() }
    }

    /// Without a filter each frame's wavelet lighting is, bit for bit, the
    /// wavelet lighting of that frame on its own (incremental too, frame
    /// after frame); without the setting there is none; a zero K and a bad
    /// face size are refused.
    #[test]
    fn stage_lighting_is_the_wavelet_lighting_of_the_same_frame() {
        let f = frames(3);
        for incremental in [false, true] {
            let c = WaveletConfig { incremental, ..SMALL };
            let mut stage =
                LightingStage::new(LightingConfig { wavelet: Some(c), ..config(Backend::Cpu, FilterSpec::None) }, SIZE, None).unwrap();
            let mut own = alone(c);
            for (k, img) in f.iter().enumerate() {
                let lit = stage.process(img, k as f64 / 30.0).unwrap();
                assert_eq!(*lit.wavelet.expect("configured"), own.process(img).unwrap(), "frame {k}, incremental {incremental}");
                assert!(lit.timings.wavelet.is_finite() && lit.timings.wavelet >= 0.0);
            }
        }
        assert_ne!(alone(SMALL).process(&f[0]).unwrap(), alone(SMALL).process(&f[2]).unwrap(), "frames differ");
        let mut plain = LightingStage::new(LightingConfig { wavelet: None, ..config(Backend::Cpu, FilterSpec::None) }, SIZE, None).unwrap();
        assert!(plain.process(&f[0], 0.0).unwrap().wavelet.is_none());
        for bad in [WaveletConfig { terms: Terms::Count(0), ..SMALL }, WaveletConfig { face_size: 12, ..SMALL }] {
            let e = LightingStage::new(LightingConfig { wavelet: Some(bad), ..config(Backend::Cpu, FilterSpec::None) }, SIZE, None)
                .unwrap_err();
            assert!(matches!(e, LightingError::BadSetting(_)), "{bad:?}: {e}");
        }
    }

    /// Reconfiguring the wavelet lighting rebuilds it (a new cube size,
    /// then none); an SH-only change (the order) keeps its setting.
    #[test]
    fn reconfigure_rebuilds_the_wavelet_lighting() {
        let f = frames(1);
        let mut stage = LightingStage::new(config(Backend::Cpu, FilterSpec::None), SIZE, None).unwrap();
        assert_eq!(stage.process(&f[0], 0.0).unwrap().wavelet.unwrap().lighting.dim(), 6 * 8 * 8);
        let bigger = WaveletConfig { face_size: 16, ..SMALL };
        stage.reconfigure(LightingConfig { wavelet: Some(bigger), ..config(Backend::Cpu, FilterSpec::None) }).unwrap();
        let lit = stage.process(&f[0], 0.1).unwrap();
        assert_eq!(*lit.wavelet.unwrap(), alone(bigger).process(&f[0]).unwrap());
        stage.reconfigure(LightingConfig { wavelet: Some(bigger), order: 3, ..config(Backend::Cpu, FilterSpec::None) }).unwrap();
        assert_eq!(stage.process(&f[0], 0.2).unwrap().wavelet.unwrap().lighting.dim(), 6 * 16 * 16);
        stage.reconfigure(LightingConfig { wavelet: None, ..config(Backend::Cpu, FilterSpec::None) }).unwrap();
        assert!(stage.process(&f[0], 0.3).unwrap().wavelet.is_none());
    }

    /// A reused frame shares the last lighting (the same allocation) without
    /// a filter; a changed frame gets its own; a reset forgets it.
    #[test]
    fn change_detector_reuses_the_wavelet_lighting() {
        let f = frames(3);
        let c = LightingConfig { skip_threshold: Some(1e-3), ..config(Backend::Cpu, FilterSpec::None) };
        let mut stage = LightingStage::new(c, SIZE, None).unwrap();
        let a = stage.process(&f[0], 0.0).unwrap();
        let b = stage.process(&f[0], 0.1).unwrap();
        let c = stage.process(&f[2], 0.2).unwrap();
        assert!(!a.reused && b.reused && !c.reused);
        let (a, b, c) = (a.wavelet.unwrap(), b.wavelet.unwrap(), c.wavelet.unwrap());
        assert!(Arc::ptr_eq(&a, &b));
        assert_eq!(*c, alone(SMALL).process(&f[2]).unwrap());
        stage.reset().unwrap();
        let d = stage.process(&f[2], 0.3).unwrap();
        assert!(!Arc::ptr_eq(&c, d.wavelet.as_ref().unwrap()));
    }

    /// With an EMA the kept terms are those of the filtered coefficients:
    /// the filter run by hand on the transform of each frame, then the
    /// selection; unlike the unfiltered frame's. A reused frame still feeds
    /// the filter (its lighting moves on towards the frame).
    #[test]
    fn the_stage_filter_is_applied_before_the_selection() {
        let f = frames(3);
        let ema = FilterSpec::Ema { tau: 0.1 };
        let mut stage = LightingStage::new(LightingConfig { skip_threshold: Some(1e-3), ..config(Backend::Cpu, ema) }, SIZE, None).unwrap();
        let mut own = alone(SMALL);
        let mut filter = ema.streaming().unwrap();
        for (k, img) in [&f[0], &f[2], &f[2]].into_iter().enumerate() {
            let t = k as f64 / 30.0;
            let lit = stage.process(img, t).unwrap();
            assert_eq!(lit.reused, k == 2);
            let dense: Vec<[f64; 3]> = own.transform(img).unwrap().iter().map(|c| c.map(f64::from)).collect();
            let filtered: Vec<[f32; 3]> = filter.push(t, &dense).iter().map(|c| c.map(|x| x as f32)).collect();
            let want = own.select(&filtered).unwrap();
            assert_eq!(**lit.wavelet.as_ref().unwrap(), want, "frame {k}");
            if k > 0 {
                assert_ne!(want, alone(SMALL).process(img).unwrap(), "frame {k}: the filter changes the lighting");
            }
        }
    }

    /// The GPU backend gives the CPU backend's wavelet lighting (computed
    /// from the caller's frame on both), on every test adapter.
    #[test]
    fn gpu_backend_gives_the_same_wavelet_lighting() {
        let f = frames(2);
        for ctx in probelight_gpu::test_contexts() {
            let ctx = Arc::new(ctx);
            let mut g = LightingStage::new(config(Backend::Gpu, FilterSpec::None), SIZE, Some(Arc::clone(&ctx))).unwrap();
            let mut own = alone(SMALL);
            for (k, img) in f.iter().enumerate() {
                let lit = g.process(img, k as f64 / 30.0).unwrap();
                assert_eq!(*lit.wavelet.unwrap(), own.process(img).unwrap(), "{}: frame {k}", ctx.describe());
            }
        }
    }
}
