//! The GPU wavelet shading ([`GpuWaveletShader`]) against its
//! specification, the CPU kernel [`probelight_wavelet::shade()`], on every
//! test adapter: per vertex and channel within 1e-5 of the vertex's
//! largest channel (both accumulate in `f32` in the row's order; they may
//! differ by fused multiply-adds and the order of a skipped zero term).
//! Both lighting paths: the `K`-term table in workgroup memory (with the
//! rows split into several chunks by a small binding limit) and the dense
//! table for more terms than workgroup memory holds.

use probelight_gpu::wavelet_shade::{bitmap_words, light_words, sliced_ell, BLOCK, LIGHT_HEADER};
use probelight_gpu::{GpuContext, GpuWaveletShader, WaveletShadeConfig};
use probelight_wavelet::quant::{pack, QuantisedRow};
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

/// The workgroup layout's lookup (bitmap + prefix + popcount), run on
/// the CPU, finds every kept term and nothing else.
#[test]
fn bitmap_lookup_finds_exactly_the_kept_terms() {
    const H: usize = LIGHT_HEADER;
    let dim = 200;
    let idx: Vec<u32> = vec![0, 5, 31, 32, 33, 63, 64, 150, 199];
    let vals: Vec<[f32; 3]> = idx.iter().map(|&k| [k as f32 + 0.5, -(k as f32), 1.0]).collect();
    let light = SparseVector::new(dim, idx.clone(), vals.clone()).unwrap();
    let w = light_words(&light, true);
    let n = bitmap_words(dim);
    assert_eq!(w[0] as usize, idx.len());
    for k in 0..dim as u32 {
        let bits = w[H + (k >> 5) as usize];
        let present = (bits >> (k & 31)) & 1 == 1;
        assert_eq!(present, idx.contains(&k), "k = {k}");
        if present {
            let rank = w[H + n + (k >> 5) as usize] + (bits & ((1u32 << (k & 31)) - 1)).count_ones();
            let base = H + 2 * n + 4 * rank as usize;
            assert_eq!(f32::from_bits(w[base]), k as f32 + 0.5);
            assert_eq!(f32::from_bits(w[base + 1]), -(k as f32));
        }
    }
    let dense = light_words(&light, false);
    assert_eq!(dense.len(), H + 4 * dim);
    assert_eq!(f32::from_bits(dense[H + 4 * 150]), 150.5);
    assert_eq!(dense[H + 4 * 151], 0);
}

/// Sliced ELL holds every word of every row at `start_b + 64 j + lane`,
/// pads with zero words, and splits at block boundaries under the word
/// limit.
#[test]
fn sliced_ell_layout_and_split() {
    let mut rows = QuantisedRows::new(64, 16).unwrap();
    for v in 0..150u32 {
        let words = (0..v % 7).map(|j| pack(j * 9, (v * 10 + j) as i32 - 700)).collect();
        rows.push(QuantisedRow { scale: 1.0, words }).unwrap();
    }
    let (vertices, words, starts) = sliced_ell(&rows, 0, usize::MAX, usize::MAX);
    assert_eq!(vertices, 150);
    assert_eq!(starts.len(), 150usize.div_ceil(BLOCK) + 1);
    for v in 0..150 {
        let (b, lane) = (v / BLOCK, v % BLOCK);
        let width = (starts[b + 1] - starts[b]) as usize / BLOCK;
        let row = rows.row_words(v);
        for j in 0..width {
            let w = words[starts[b] as usize + j * BLOCK + lane];
            assert_eq!(w, row.get(j).copied().unwrap_or(0), "v {v}, j {j}");
        }
    }
    // a limit of one block's words: one block per chunk
    let width0 = (starts[1] - starts[0]) as usize;
    let (first, _, s) = sliced_ell(&rows, 0, width0, usize::MAX);
    assert_eq!((first, s.len()), (BLOCK, 2));
    let (second, _, _) = sliced_ell(&rows, BLOCK, usize::MAX, usize::MAX);
    assert_eq!(second, 150 - BLOCK);
    // and a vertex limit of one block
    assert_eq!(sliced_ell(&rows, 0, usize::MAX, BLOCK).0, BLOCK);
}
