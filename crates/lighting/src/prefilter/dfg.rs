//! The DFG term of the split sum: a 2D table over `(n·v, r)` computed once,
//! and the multiple-scattering energy compensation that uses it.
//!
//! # The table (Karis 2013)
//!
//! The split sum's second factor is the directional albedo of the GGX
//! specular lobe with Schlick's Fresnel `F = F0 + (1 − F0)(1 − v·h)⁵`, which is
//! linear in `F0`: `E_ss(F0) = F0·A + B` with
//!
//! ```text
//! A(μ, r) = ∫ (1 − Fc) D V (n·l) dl,   B(μ, r) = ∫ Fc D V (n·l) dl,   Fc = (1 − v·h)⁵
//! V       = 0.5 / ((n·l)√((n·v)²(1 − α²) + α²) + (n·v)√((n·l)²(1 − α²) + α²))
//! ```
//!
//! (`V = G₂/(4 (n·l)(n·v))`, the height-correlated Smith visibility of
//! Heitz 2014, as Filament; `μ = n·v`, `α = r²`). The table is estimated at
//! texel centres `μ_i = (i + ½)/N`, `r_j = (j + ½)/N` by importance
//! sampling `D(h)(n·h)` with Hammersley points: each sample weighs
//! `4 V (n·l)(v·h)/(n·h)` (Karis 2013, `IntegrateBRDF`). Looked up
//! bilinearly with the coordinates clamped to the texel centres (as a GPU
//! texture with clamp-to-edge).
//!
//! # Energy compensation (Fdez-Agüera 2019)
//!
//! A single-scattering microfacet lobe loses the energy that bounces between
//! microfacets: `1 − E_ss`, up to about 40 % for a white metal at `r = 1`.
//! Fdez-Agüera ("A Multiple-Scattering Microfacet Model for Real-Time
//! Image-Based Lighting", JCGT 8(1), 2019, listing 2) adds it back from the
//! same table, for the environment seen through the cosine lobe (irradiance):
//!
//! ```text
//! FssEss = F0·A + B,   Ess = A + B,   Ems = 1 − Ess
//! Favg   = F0 + (1 − F0)/21
//! Fms    = FssEss·Favg / (1 − Ems·Favg)
//! L_o    = FssEss · prefiltered(r) + Fms·Ems · irradiance/π
//! ```
//!
//! For a white metal (`F0 = 1`) under a constant environment `c`,
//! `L_o = Ess·c + (1 − Ess)·c = c`: the white furnace. Filament uses the same
//! table with a simpler scaling (`1 + F0(1/Ess − 1)`, Kulla & Conty's idea);
//! Fdez-Agüera's form also tints the added energy for coloured metals.

use std::f64::consts::PI;

use rayon::prelude::*;

use super::ggx::{hammersley, sample_ggx_half};

/// [`DfgLut::standard`]'s texels.
const STANDARD_TABLE: &[u8] = include_bytes!("dfg_128.bin");

/// How the DFG table is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DfgConfig {
    /// Texels per side (`n·v` and roughness), default 128 (as Filament).
    pub size: usize,
    /// Hammersley samples per texel, default 4096 (1024 leave errors of 8e-3
    /// at grazing `n·v`).
    pub samples: u32,
}

impl Default for DfgConfig {
    fn default() -> Self {
        Self { size: 128, samples: 4096 }
    }
}

/// The split sum's `(A, B)` table (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct DfgLut {
    size: usize,
    /// `(A, B)` at `(μ_i, r_j)`, index `j·size + i`.
    data: Vec<[f32; 2]>,
}

/// The height-correlated Smith visibility `V = G₂/(4 (n·l)(n·v))` (Heitz
/// 2014, eq. 99 divided by `4 (n·l)(n·v)`; module docs).
#[inline]
pub fn smith_visibility(nov: f64, nol: f64, alpha: f64) -> f64 {
    let a2 = alpha * alpha;
    let gv = nol * (nov * nov * (1.0 - a2) + a2).sqrt();
    let gl = nov * (nol * nol * (1.0 - a2) + a2).sqrt();
    0.5 / (gv + gl)
}

/// `(A, B)` at `μ = n·v`, perceptual roughness `r`, by importance sampling
/// `D(h)(n·h)` over `samples` Hammersley points (module docs).
pub fn integrate(nov: f64, roughness: f64, samples: u32) -> [f64; 2] {
    let alpha = roughness * roughness;
    let v = [(1.0 - nov * nov).max(0.0).sqrt(), 0.0, nov];
    let (mut a, mut b) = (0.0, 0.0);
    for i in 0..samples {
        let (u1, u2) = hammersley(i, samples);
        let h = sample_ggx_half(u1, u2, alpha as f32).map(f64::from);
        let voh = v[0] * h[0] + v[1] * h[1] + v[2] * h[2];
        let nol = 2.0 * voh * h[2] - v[2];
        if nol <= 0.0 || voh <= 0.0 {
            continue;
        }
        let g = 4.0 * smith_visibility(nov, nol, alpha) * nol * voh / h[2];
        let fc = (1.0 - voh).powi(5);
        a += (1.0 - fc) * g;
        b += fc * g;
    }
    [a / f64::from(samples), b / f64::from(samples)]
}

impl DfgLut {
    /// The table at [`DfgConfig::default`] (128², 4096 samples per texel),
    /// shared by every renderer of the glossy path: decoded once per
    /// process from the copy embedded at build time (`dfg_128.bin`: the
    /// texels of [`DfgLut::new`] at the defaults as little-endian `f32`
    /// pairs, row by row, written by `cargo run -p probelight-lighting
    /// --example dfg_table`; a test recomputes texels of it), so no
    /// process spends the seconds of 67 million integrand samples.
    pub fn standard() -> std::sync::Arc<DfgLut> {
        static TABLE: std::sync::OnceLock<std::sync::Arc<DfgLut>> = std::sync::OnceLock::new();
        std::sync::Arc::clone(TABLE.get_or_init(|| std::sync::Arc::new(DfgLut::from_le_bytes(STANDARD_TABLE, DfgConfig::default().size))))
    }

    /// The table from [`to_le_bytes`](Self::to_le_bytes)'s layout (`size²`
    /// texels; a length that does not match is a build defect).
    fn from_le_bytes(bytes: &[u8], size: usize) -> DfgLut {
        assert_eq!(bytes.len(), size * size * 8, "the embedded DFG table has size² texels of two f32");
        let data = bytes
            .chunks_exact(8)
            .map(|t| {
                let f = |k: usize| f32::from_le_bytes([t[k], t[k + 1], t[k + 2], t[k + 3]]);
                [f(0), f(4)]
            })
            .collect();
        DfgLut { size, data }
    }

    /// The texels as little-endian `f32` pairs, row by row (the embedded
    /// table's layout).
    pub fn to_le_bytes(&self) -> Vec<u8> {
        self.data.iter().flat_map(|t| t.iter().flat_map(|v| v.to_le_bytes())).collect()
    }

    /// Computes the table (texels in parallel).
    pub fn new(config: &DfgConfig) -> Result<Self, crate::LightingError> {
        if !(2..=4096).contains(&config.size) || config.samples == 0 {
            return Err(crate::LightingError::BadSetting(format!(
                "the DFG table needs 2 to 4096 texels per side and at least 1 sample (got {} and {})",
                config.size, config.samples
            )));
        }
        let n = config.size;
        let data = (0..n * n)
            .into_par_iter()
            .map(|k| {
                let (i, j) = (k % n, k / n);
                let mu = (i as f64 + 0.5) / n as f64;
                let r = (j as f64 + 0.5) / n as f64;
                integrate(mu, r, config.samples).map(|x| x as f32)
            })
            .collect();
        Ok(Self { size: n, data })
    }

    /// Texels per side.
    pub fn size(&self) -> usize {
        self.size
    }

    /// The texels `(A, B)`, row `j` (roughness) by column `i` (`n·v`).
    pub fn data(&self) -> &[[f32; 2]] {
        &self.data
    }

    /// Bilinear lookup at `(n·v, r)`, coordinates clamped to the texel
    /// centres.
    pub fn sample(&self, nov: f32, roughness: f32) -> [f32; 2] {
        let n = self.size;
        let axis = |x: f32| {
            let x = (x.clamp(0.0, 1.0) * n as f32 - 0.5).clamp(0.0, (n - 1) as f32);
            let x0 = (x.floor() as usize).min(n - 2);
            (x0, x - x0 as f32)
        };
        let (i, fx) = axis(nov);
        let (j, fy) = axis(roughness);
        let at = |i: usize, j: usize| self.data[j * n + i];
        let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
        [0, 1].map(|k| (1.0 - fy) * ((1.0 - fx) * a[k] + fx * b[k]) + fy * ((1.0 - fx) * c[k] + fx * d[k]))
    }
}

/// Outgoing specular radiance of the split sum with Fdez-Agüera's
/// multiple-scattering compensation (module docs): `dfg` from
/// [`DfgLut::sample`], `prefiltered` the GGX chain's radiance at the
/// reflected direction and roughness, `irradiance` the cosine-weighted
/// environment divided by π (the radiance of a white Lambertian surface).
pub fn specular_radiance(f0: [f32; 3], dfg: [f32; 2], prefiltered: [f32; 3], irradiance: [f32; 3]) -> [f32; 3] {
    let [a, b] = dfg;
    let ess = a + b;
    let ems = 1.0 - ess;
    [0, 1, 2].map(|c| {
        let fss_ess = f0[c] * a + b;
        let favg = f0[c] + (1.0 - f0[c]) / 21.0;
        let fms = fss_ess * favg / (1.0 - ems * favg);
        fss_ess * prefiltered[c] + fms * ems * irradiance[c]
    })
}

/// `(A, B)` as integrals of `D V (n·l)` weighted by `1 − Fc` and `Fc`
/// over the light direction (module docs), by midpoint
/// quadrature over the light direction `(θ_l, φ_l)` on a `m_θ × 2m_θ`
/// grid: an independent check of [`integrate`] (no importance sampling,
/// `D` evaluated directly). Accurate where the lobe spans many cells
/// (`r ≳ 0.3` at `m_θ = 1000`).
pub fn albedo_by_quadrature(nov: f64, roughness: f64, m_theta: usize) -> [f64; 2] {
    let alpha = roughness * roughness;
    let a2 = alpha * alpha;
    let v = [(1.0 - nov * nov).max(0.0).sqrt(), 0.0, nov];
    let m_phi = 2 * m_theta;
    let (dt, dp) = (0.5 * PI / m_theta as f64, 2.0 * PI / m_phi as f64);
    (0..m_theta)
        .into_par_iter()
        .map(|it| {
            let th = (it as f64 + 0.5) * dt;
            let (st, ct) = th.sin_cos();
            let mut acc = [0.0f64; 2];
            for ip in 0..m_phi {
                let (sp, cp) = ((ip as f64 + 0.5) * dp).sin_cos();
                let l = [st * cp, st * sp, ct];
                let hv = [v[0] + l[0], v[1] + l[1], v[2] + l[2]];
                let len = (hv[0] * hv[0] + hv[1] * hv[1] + hv[2] * hv[2]).sqrt();
                let noh = hv[2] / len;
                let voh = (v[0] * hv[0] + v[1] * hv[1] + v[2] * hv[2]) / len;
                let q = noh * noh * (a2 - 1.0) + 1.0;
                let d = a2 / (PI * q * q);
                let f = d * smith_visibility(nov, ct, alpha) * ct * st * dt * dp;
                let fc = (1.0 - voh).powi(5);
                acc[0] += (1.0 - fc) * f;
                acc[1] += fc * f;
            }
            acc
        })
        .reduce(|| [0.0; 2], |a, b| [a[0] + b[0], a[1] + b[1]])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The embedded table is [`DfgLut::new`]'s at the defaults: 256 texels
    /// spread over it (every row and column) recomputed from the integral
    /// within 1e-6 (the same code; the slack is for a libm that rounds a
    /// last bit differently).
    #[test]
    fn the_embedded_table_is_the_integral() {
        let lut = DfgLut::standard();
        let (n, samples) = (DfgConfig::default().size, DfgConfig::default().samples);
        assert_eq!(lut.size(), n);
        for k in 0..256 {
            let (i, j) = ((k * 37) % n, (k * 91 + k / n) % n);
            let want = integrate((i as f64 + 0.5) / n as f64, (j as f64 + 0.5) / n as f64, samples);
            let got = lut.data()[j * n + i];
            for c in 0..2 {
                assert!(
                    (f64::from(got[c]) - want[c]).abs() < 1e-6,
                    "texel ({i}, {j}) channel {c}: embedded {} integral {}",
                    got[c],
                    want[c]
                );
            }
        }
        assert_eq!(DfgLut::from_le_bytes(&lut.to_le_bytes(), n), *lut, "the byte layout round-trips");
    }

    /// The table against the direct quadrature of the albedo integral
    /// (another parameterisation, no sampling) at off-grid points: within
    /// 5e-3 in `A` and `B` for `r ≥ 0.3` (the 4096-sample estimate per texel,
    /// largest at grazing `n·v`, plus the bilinear interpolation of the 128²
    /// table; at 1024 samples it was 8e-3 at `n·v = 0.07`).
    #[test]
    fn table_matches_the_direct_integral() {
        let lut = DfgLut::standard();
        let mut worst = 0.0f64;
        for &mu in &[0.07, 0.23, 0.5, 0.81, 0.99] {
            for &r in &[0.31, 0.47, 0.66, 0.9, 1.0] {
                let q = albedo_by_quadrature(mu, r, 1000);
                let t = lut.sample(mu as f32, r as f32);
                for k in 0..2 {
                    let e = (f64::from(t[k]) - q[k]).abs();
                    worst = worst.max(e);
                    assert!(e < 5e-3, "mu {mu} r {r} channel {k}: table {} quadrature {}", t[k], q[k]);
                }
            }
        }
        eprintln!("DFG table vs quadrature, r >= 0.3: worst abs error {worst:.2e}");
    }

    /// At low roughness the lobe is too narrow for the grid: there the
    /// table is checked against a much denser sample estimate (65536
    /// Hammersley points, not the table's 1024) at off-grid points.
    #[test]
    fn table_matches_a_dense_estimate_at_low_roughness() {
        let lut = DfgLut::standard();
        for &mu in &[0.07, 0.5, 0.99] {
            for &r in &[0.03, 0.1, 0.2] {
                let q = integrate(mu, r, 65536);
                let t = lut.sample(mu as f32, r as f32);
                for k in 0..2 {
                    assert!((f64::from(t[k]) - q[k]).abs() < 6e-3, "mu {mu} r {r} channel {k}: {} vs {}", t[k], q[k]);
                }
            }
        }
    }

    /// Closed forms: a smooth white metal at normal incidence reflects
    /// everything (`A + B → 1` as `r → 0`); at `r = 1` (`D = 1/π`) and
    /// normal incidence `V = 1/(2(1 + n·l))`, so
    /// `A + B = ∫₀¹ 2c/(2(1 + c)) dc = 1 − ln 2 ≈ 0.307`: single scattering
    /// loses 69 % there (the reason for the compensation).
    #[test]
    fn albedo_closed_forms() {
        let e = |mu, r| {
            let [a, b] = integrate(mu, r, 4096);
            a + b
        };
        assert!((e(1.0, 0.02) - 1.0).abs() < 2e-3);
        assert!((e(1.0, 1.0) - (1.0 - 2f64.ln())).abs() < 1e-3, "{}", e(1.0, 1.0));
        let q = albedo_by_quadrature(1.0, 1.0, 1000);
        assert!((q[0] + q[1] - (1.0 - 2f64.ln())).abs() < 1e-4, "{q:?}");
    }

    /// Fdez-Agüera's compensation restores a white metal under a constant
    /// environment to the environment for any table value.
    #[test]
    fn compensation_closes_the_white_furnace() {
        for dfg in [[0.5f32, 0.1], [0.9, 0.05], [0.3, 0.2]] {
            let out = specular_radiance([1.0; 3], dfg, [2.0; 3], [2.0; 3]);
            assert!(out.iter().all(|&x| (x - 2.0).abs() < 1e-5), "{out:?}");
        }
        // a dielectric reflects less than the environment
        let d = specular_radiance([0.04; 3], [0.5, 0.1], [1.0; 3], [1.0; 3]);
        assert!(d[0] > 0.1 && d[0] < 0.3, "{d:?}");
    }
}
