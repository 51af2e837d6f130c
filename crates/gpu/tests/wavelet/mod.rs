//! The GPU wavelet shading ([`GpuWaveletShader`]) against its
//! specification, the CPU kernel [`probelight_wavelet::shade()`], on every
//! test adapter: per vertex and channel within 1e-5 of the vertex's
//! largest channel (both accumulate in `f32` in the row's order; they may
//! differ by fused multiply-adds and the order of a skipped zero term).
//! Both lighting paths: the `K`-term table in workgroup memory (with the
//! rows split into several chunks by a small binding limit) and the dense
//! table for more terms than workgroup memory holds.

use probelight_gpu::{GpuContext, GpuWaveletShader, WaveletShadeConfig};
use probelight_wavelet::{haar, shade, Cube, LightTable, QuantConfig, QuantisedRows, SparseVector, Terms};

/// Transport of `vertices` vertices whose normals turn around the sphere,
/// `T = V·max(0, n·ω)·Ω` with an occluder cap (hard shadow edges), in the
/// wavelet domain, quantised to `m` terms; lighting a sky plus a 6° sun.
fn scene(n: usize, vertices: usize, m: usize) -> (QuantisedRows, Vec<[f32; 3]>) {
    let cube = Cube::new(n).unwrap();
    let (dirs, omega) = (cube.directions(), cube.solid_angles());
    let sun = [0.3f64, 0.8, -0.5];
    let len = (sun[0] * sun[0] + sun[1] * sun[1] + sun[2] * sun[2]).sqrt();
    let mut light: Vec<[f32; 3]> = dirs
        .iter()
        .map(|d| {
            let cos = (d[0] * sun[0] + d[1] * sun[1] + d[2] * sun[2]) / len;
            let sky = 0.3 + 0.2 * d[1].max(0.0);
            let s = if cos > 6f64.to_radians().cos() { 800.0 } else { 0.0 };
            [(sky + s) as f32, (sky + 0.9 * s) as f32, (1.5 * sky + 0.7 * s) as f32]
        })
        .collect();
    haar::forward(&mut light, n);
    let mut dense = Vec::with_capacity(vertices * dirs.len());
    for v in 0..vertices {
        let a = v as f64 * 2.399963;
        let z = 1.0 - 2.0 * (v as f64 + 0.5) / vertices as f64;
        let r = (1.0 - z * z).sqrt();
        let nrm = [r * a.cos(), z, r * a.sin()];
        let mut row: Vec<f32> = dirs
            .iter()
            .zip(&omega)
            .map(|(d, o)| {
                let cos = (d[0] * nrm[0] + d[1] * nrm[1] + d[2] * nrm[2]).max(0.0);
                if d[1] > 0.5 && d[0] > 0.1 * (v % 5) as f64 {
                    0.0
                } else {
                    (0.2 + cos) as f32 * *o as f32
                }
            })
            .collect();
        haar::forward(&mut row, n);
        dense.extend_from_slice(&row);
    }
    let rows = QuantisedRows::from_dense(cube.texels(), &dense, QuantConfig { terms: Terms::Count(m), bits: 16 }).unwrap();
    (rows, light)
}

/// Largest per-vertex error relative to the vertex's largest channel.
fn worst(gpu: &[[f32; 3]], cpu: &[[f32; 3]]) -> f64 {
    gpu.iter()
        .zip(cpu)
        .map(|(g, c)| {
            let scale = c.iter().fold(0.0f64, |m, x| m.max(x.abs() as f64));
            if scale == 0.0 {
                // no kept lighting term in the row: both sums are empty
                assert_eq!(g, c);
                return 0.0;
            }
            (0..3).map(|k| (g[k] as f64 - c[k] as f64).abs()).fold(0.0, f64::max) / scale
        })
        .fold(0.0, f64::max)
}

fn cpu_shade(rows: &QuantisedRows, light: &SparseVector<[f32; 3]>) -> Vec<[f32; 3]> {
    let mut table = LightTable::new(rows.dim());
    table.set(light).unwrap();
    let mut out = vec![[0.0f32; 3]; rows.rows()];
    shade(rows, &table, &mut out).unwrap();
    out
}

fn check_adapter(ctx: &GpuContext) {
    // workgroup path, rows split in chunks of at most 16 KiB (one 64-vertex
    // block of 48 words is 12 KiB: one block per chunk)
    let (rows, light) = scene(8, 700, 48);
    let config = WaveletShadeConfig { max_binding_bytes: 4096 * 4 };
    let mut g = GpuWaveletShader::new(ctx, &rows, config).unwrap();
    assert!(g.chunks() > 5, "{}: {} chunks", ctx.describe(), g.chunks());
    assert_eq!(g.chunk_ranges().iter().map(|c| c.1).sum::<usize>(), 700);
    for k in [40, 1] {
        let lit = SparseVector::largest(&light, None, Terms::Count(k)).unwrap();
        let got = g.shade(ctx, &lit).unwrap();
        assert!(g.uses_workgroup_light());
        let e = worst(&got, &cpu_shade(&rows, &lit));
        eprintln!("{}: wavelet shading, 6x8², K = {k}, {} chunks: worst {e:.2e}", ctx.describe(), g.chunks());
        assert!(e <= 1e-5, "{}: K = {k}: {e}", ctx.describe());
    }
    // a lighting of another dimension is refused
    assert!(g.write_light(ctx, &SparseVector::new(10, vec![], vec![]).unwrap()).is_err());

    // the dense path: all 6144 terms of a 6×32² cube exceed workgroup memory
    let (rows, light) = scene(32, 200, 256);
    let mut g = GpuWaveletShader::new(ctx, &rows, WaveletShadeConfig::default()).unwrap();
    assert_eq!(g.chunks(), 1);
    let lit = SparseVector::largest(&light, None, Terms::All).unwrap();
    assert!(lit.len() > g.workgroup_capacity());
    let got = g.shade(ctx, &lit).unwrap();
    assert!(!g.uses_workgroup_light());
    let e = worst(&got, &cpu_shade(&rows, &lit));
    eprintln!("{}: wavelet shading, 6x32², K = all (dense table): worst {e:.2e}", ctx.describe());
    assert!(e <= 1e-5, "{}: dense: {e}", ctx.describe());
    // and K = 200 of the same cube in workgroup memory
    let lit = SparseVector::largest(&light, None, Terms::Count(200)).unwrap();
    let got = g.shade(ctx, &lit).unwrap();
    assert!(g.uses_workgroup_light());
    let e = worst(&got, &cpu_shade(&rows, &lit));
    eprintln!("{}: wavelet shading, 6x32², K = 200 (workgroup memory): worst {e:.2e}", ctx.describe());
    assert!(e <= 1e-5, "{}: K = 200: {e}", ctx.describe());
    assert!(g.state_bytes() >= 4 * 256 * 200, "the rows are read");
}

#[test]
fn wavelet_shading_matches_the_cpu_kernel() {
    for ctx in probelight_gpu::test_contexts() {
        check_adapter(&ctx);
    }
}
