//! Scattering functions behind one trait, [`Bsdf`], in a local shading
//! frame (`z` = the shading normal; directions point away from the
//! surface, `wo` towards the viewer, `wi` towards the light):
//!
//! * [`Lambert`]: `f = ρ/π`, sampled by Malley's method (cosine-weighted
//!   hemisphere, `pdf = cos θ/π`; Pharr, Jakob & Humphreys, *PBR* 4th ed.,
//!   §A.5.3), so `f·cos/pdf = ρ`.
//! * [`Mirror`]: the renderer's reflection-mapped specular term as a
//!   BSDF, a perfect mirror of weight `k_s`: `f = k_s δ(wi − reflect(wo))/cos θ`,
//!   a delta lobe (sampled only, never evaluated, no light sampling).
//! * [`LobeSum`]: the sum of two lobes, sampled by choosing one with
//!   probability ∝ its albedo (the render's `C = C_diffuse + k_s C_reflection`
//!   is `LobeSum<Lambert, Mirror>`). The smooth part's density is the
//!   chosen lobe's times the choice probability, which is what MIS must
//!   weigh with.
//!
//! * [`Ggx`]: the GGX (Trowbridge–Reitz) microfacet reflection lobe with
//!   Schlick's Fresnel per channel and the height-correlated Smith
//!   masking-shadowing (Heitz, *Understanding the Masking-Shadowing
//!   Function in Microfacet-Based BRDFs*, JCGT 3(2), 2014, eq. 99),
//!   sampled through its visible normals with their exact density (Heitz,
//!   *Sampling the GGX Distribution of Visible Normals*, JCGT 7(4), 2018):
//!
//!   ```text
//!   h = normalize(wo + wi),  D(h) = α² / (π ((h_z)²(α² − 1) + 1)²)
//!   Λ(w) = (√(1 + α² tan²θ_w) − 1)/2,  G1(w) = 1/(1 + Λ(w)),  G2 = 1/(1 + Λ(wo) + Λ(wi))
//!   F(x) = F0 + (1 − F0)(1 − x)⁵  (per channel, x = wo·h = wi·h)
//!   f    = F(wo·h) D(h) G2 / (4 wo_z wi_z)
//!   pdf  = D_wo(h) / (4 wo·h) = G1(wo) D(h) / (4 wo_z)      (D_wo = G1(wo) max(0, wo·h) D(h) / wo_z)
//!   ```
//!
//!   so `f·cos θ_i/pdf = F G2/G1(wo)`. `α` is clamped to [`MIN_ALPHA`]
//!   (a perceptual roughness 0 is a near-mirror, not a delta).
//! * [`MetallicRoughness`]: the glTF 2.0 metallic-roughness material as the
//!   glTF specification's own reference BRDF (Appendix B,
//!   `mix(dielectric_brdf, metal_brdf, metallic)` with
//!   `dielectric_brdf = fresnel_mix(ior 1.5, diffuse, specular)`):
//!
//!   ```text
//!   f = (1 − metallic)(1 − F_d(wo·h)) baseColor/π + F(wo·h; F0) D G2/(4 wo_z wi_z)
//!   F0 = mix(0.04, baseColor, metallic),  F_d(x) = 0.04 + 0.96 (1 − x)⁵
//!   ```
//!
//!   (the specular terms of both mixed lobes add up to Schlick's Fresnel
//!   of the mixed `F0`, since Schlick is linear in `F0`). The diffuse lobe
//!   is *weighted* by `1 − F_d` of the half vector rather than summed: that
//!   is the glTF material's definition (what the real-time `kD = (1 −
//!   metallic)(1 − FssEss − FmsEms)` of `probelight_render::glossy`
//!   approximates by directional albedos), it keeps `f` reciprocal
//!   (`wo·h = wi·h`) and never reflects more than a plain sum would; what
//!   the real-time formula changes (its multiple-scattering compensation,
//!   the averaged `kD`) then shows up as the measured error. Sampled by
//!   choosing the cosine lobe or the visible normals with probability
//!   ∝ their [`weight`](Bsdf::weight)s; the density is the mixture's.
//!
//! # Conventions
//!
//! `eval` returns `f` without the cosine; [`BsdfSample::weight`] is
//! `f·|cos θ_i|/pdf` (for a delta lobe the ratio of the deltas). Below the
//! shading hemisphere (`wi.z ≤ 0` or `wo.z ≤ 0`) reflection lobes are zero:
//! there is no transmission.

/// A scattering function in the local shading frame (module docs).
pub trait Bsdf {
    /// `f(wo, wi)` of the smooth (non-delta) part, per channel, without the cosine.
    fn eval(&self, wo: [f32; 3], wi: [f32; 3]) -> [f32; 3];
    /// The density [`sample`](Bsdf::sample) draws `wi` with through the
    /// smooth part, per steradian (0 for a delta-only BSDF).
    fn pdf(&self, wo: [f32; 3], wi: [f32; 3]) -> f32;
    /// A direction `wi` from the uniform numbers `uc` (lobe choice) and `u`.
    fn sample(&self, wo: [f32; 3], uc: f32, u: [f32; 2]) -> Option<BsdfSample>;
    /// Whether part of the BSDF is smooth (then light sampling applies).
    fn has_smooth_part(&self) -> bool;
    /// Directional albedo estimate used to choose between lobes (max channel).
    fn weight(&self) -> f32;
}

/// A direction drawn from a [`Bsdf`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BsdfSample {
    /// The incident direction, local frame.
    pub wi: [f32; 3],
    /// `f·cos θ_i / pdf` per channel.
    pub weight: [f32; 3],
    /// Density per steradian of the smooth part (meaningless for a delta sample).
    pub pdf: f32,
    /// Whether it came from a delta lobe (no MIS: light sampling cannot find it).
    pub delta: bool,
}

/// The Lambertian diffuse lobe `ρ/π` (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lambert {
    /// Albedo `ρ` per channel.
    pub albedo: [f32; 3],
}

impl Bsdf for Lambert {
    fn eval(&self, wo: [f32; 3], wi: [f32; 3]) -> [f32; 3] {
        if wo[2] <= 0.0 || wi[2] <= 0.0 {
            return [0.0; 3];
        }
        self.albedo.map(|a| a * std::f32::consts::FRAC_1_PI)
    }

    fn pdf(&self, wo: [f32; 3], wi: [f32; 3]) -> f32 {
        if wo[2] <= 0.0 || wi[2] <= 0.0 {
            return 0.0;
        }
        wi[2] * std::f32::consts::FRAC_1_PI
    }

    fn sample(&self, wo: [f32; 3], _uc: f32, u: [f32; 2]) -> Option<BsdfSample> {
        if wo[2] <= 0.0 {
            return None;
        }
        let wi = cosine_hemisphere(u);
        (wi[2] > 0.0).then_some(BsdfSample { wi, weight: self.albedo, pdf: wi[2] * std::f32::consts::FRAC_1_PI, delta: false })
    }

    fn has_smooth_part(&self) -> bool {
        true
    }

    fn weight(&self) -> f32 {
        self.albedo.iter().copied().fold(0.0, f32::max)
    }
}

/// A perfect mirror of weight `k_s` (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mirror {
    /// `k_s` (≥ 0, the same for every channel).
    pub weight: f32,
}

impl Bsdf for Mirror {
    fn eval(&self, _wo: [f32; 3], _wi: [f32; 3]) -> [f32; 3] {
        [0.0; 3]
    }

    fn pdf(&self, _wo: [f32; 3], _wi: [f32; 3]) -> f32 {
        0.0
    }

    fn sample(&self, wo: [f32; 3], _uc: f32, _u: [f32; 2]) -> Option<BsdfSample> {
        (wo[2] > 0.0 && self.weight > 0.0).then_some(BsdfSample {
            wi: [-wo[0], -wo[1], wo[2]],
            weight: [self.weight; 3],
            pdf: 0.0,
            delta: true,
        })
    }

    fn has_smooth_part(&self) -> bool {
        false
    }

    fn weight(&self) -> f32 {
        self.weight
    }
}

/// The sum of two lobes (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LobeSum<A, B> {
    /// First lobe.
    pub a: A,
    /// Second lobe.
    pub b: B,
}

impl<A: Bsdf, B: Bsdf> LobeSum<A, B> {
    /// Probability of choosing lobe `a`.
    fn choose_a(&self) -> f32 {
        let (wa, wb) = (self.a.weight().max(0.0), self.b.weight().max(0.0));
        if wa + wb > 0.0 {
            wa / (wa + wb)
        } else {
            1.0
        }
    }
}

impl<A: Bsdf, B: Bsdf> Bsdf for LobeSum<A, B> {
    fn eval(&self, wo: [f32; 3], wi: [f32; 3]) -> [f32; 3] {
        let (x, y) = (self.a.eval(wo, wi), self.b.eval(wo, wi));
        [x[0] + y[0], x[1] + y[1], x[2] + y[2]]
    }

    fn pdf(&self, wo: [f32; 3], wi: [f32; 3]) -> f32 {
        let p = self.choose_a();
        p * self.a.pdf(wo, wi) + (1.0 - p) * self.b.pdf(wo, wi)
    }

    /// Chooses a lobe by `uc`, samples it, and returns the estimator of the
    /// whole sum: for a smooth direction `f_sum·cos/pdf_sum`, for a delta
    /// direction the lobe's weight over its choice probability.
    fn sample(&self, wo: [f32; 3], uc: f32, u: [f32; 2]) -> Option<BsdfSample> {
        let p = self.choose_a();
        let (s, chosen) = if uc < p { (self.a.sample(wo, uc / p, u)?, p) } else { (self.b.sample(wo, (uc - p) / (1.0 - p), u)?, 1.0 - p) };
        if s.delta {
            return Some(BsdfSample { weight: s.weight.map(|w| w / chosen), ..s });
        }
        let pdf = self.pdf(wo, s.wi);
        if pdf <= 0.0 {
            return None;
        }
        let f = self.eval(wo, s.wi);
        let c = s.wi[2].abs() / pdf;
        Some(BsdfSample { wi: s.wi, weight: f.map(|x| x * c), pdf, delta: false })
    }

    fn has_smooth_part(&self) -> bool {
        self.a.has_smooth_part() || self.b.has_smooth_part()
    }

    fn weight(&self) -> f32 {
        self.a.weight() + self.b.weight()
    }
}

/// Smallest GGX roughness `α` used (module docs): below it `D`'s peak
/// `1/(π α²)` would lose `f32` precision.
pub const MIN_ALPHA: f32 = 1e-3;

/// `wo` mirrored about the unit half vector `h`: `2(wo·h)h − wo`.
fn reflect(wo: [f32; 3], h: [f32; 3]) -> [f32; 3] {
    let voh = wo[0] * h[0] + wo[1] * h[1] + wo[2] * h[2];
    [0, 1, 2].map(|k| 2.0 * voh * h[k] - wo[k])
}

/// A direction `wi` drawn from `bsdf`'s smooth part as a [`BsdfSample`]:
/// its density [`Bsdf::pdf`] and weight `f·cos θ_i / pdf`; `None` below
/// the surface or where the density vanishes.
fn smooth_sample(bsdf: &impl Bsdf, wo: [f32; 3], wi: [f32; 3]) -> Option<BsdfSample> {
    if wi[2] <= 0.0 {
        return None;
    }
    let pdf = bsdf.pdf(wo, wi);
    if !(pdf > 0.0 && pdf.is_finite()) {
        return None;
    }
    let f = bsdf.eval(wo, wi);
    let c = wi[2] / pdf;
    Some(BsdfSample { wi, weight: f.map(|x| x * c), pdf, delta: false })
}

/// The GGX microfacet reflection lobe (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ggx {
    /// Roughness `α` (perceptual roughness squared), clamped to `MIN_ALPHA ..= 1`.
    pub alpha: f32,
    /// Fresnel reflectance at normal incidence, per channel.
    pub f0: [f32; 3],
}

impl Ggx {
    /// The lobe of perceptual roughness `roughness` (`α = roughness²`, glTF) and `f0`.
    pub fn new(roughness: f32, f0: [f32; 3]) -> Self {
        Self { alpha: (roughness * roughness).clamp(MIN_ALPHA, 1.0), f0 }
    }

    /// `D(h)` (module docs), `h` a unit vector of the upper hemisphere.
    #[inline]
    pub fn d(&self, h: [f32; 3]) -> f32 {
        let a2 = self.alpha * self.alpha;
        let t = h[2] * h[2] * (a2 - 1.0) + 1.0;
        a2 / (std::f32::consts::PI * t * t)
    }

    /// Smith's `Λ(w)` (module docs).
    #[inline]
    pub fn lambda(&self, w: [f32; 3]) -> f32 {
        let z2 = w[2] * w[2];
        let tan2 = ((1.0 - z2).max(0.0)) / z2;
        0.5 * ((1.0 + self.alpha * self.alpha * tan2).sqrt() - 1.0)
    }

    /// Schlick's `F(x)` per channel.
    #[inline]
    fn fresnel(&self, x: f32) -> [f32; 3] {
        let c = (1.0 - x).clamp(0.0, 1.0).powi(5);
        self.f0.map(|f| f + (1.0 - f) * c)
    }

    /// A visible normal of `wo` (Heitz 2018, listing 1), `wo_z > 0`.
    pub fn sample_visible_normal(&self, wo: [f32; 3], u: [f32; 2]) -> [f32; 3] {
        let a = self.alpha;
        let vh = norm3([a * wo[0], a * wo[1], wo[2]]);
        let lensq = vh[0] * vh[0] + vh[1] * vh[1];
        let t1 = if lensq > 0.0 {
            let il = 1.0 / lensq.sqrt();
            [-vh[1] * il, vh[0] * il, 0.0]
        } else {
            [1.0, 0.0, 0.0]
        };
        let t2 = [vh[1] * t1[2] - vh[2] * t1[1], vh[2] * t1[0] - vh[0] * t1[2], vh[0] * t1[1] - vh[1] * t1[0]];
        let r = u[0].sqrt();
        let phi = 2.0 * std::f32::consts::PI * u[1];
        let (p1, p2) = (r * phi.cos(), r * phi.sin());
        let s = 0.5 * (1.0 + vh[2]);
        let p2 = (1.0 - s) * (1.0 - p1 * p1).max(0.0).sqrt() + s * p2;
        let p3 = (1.0 - p1 * p1 - p2 * p2).max(0.0).sqrt();
        let nh = [0, 1, 2].map(|k| p1 * t1[k] + p2 * t2[k] + p3 * vh[k]);
        norm3([a * nh[0], a * nh[1], nh[2].max(0.0)])
    }
}

#[inline]
fn norm3(v: [f32; 3]) -> [f32; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / l)
}

/// The unit half vector of `wo` and `wi`, `None` where it is undefined.
#[inline]
fn half_vector(wo: [f32; 3], wi: [f32; 3]) -> Option<[f32; 3]> {
    let h = [wo[0] + wi[0], wo[1] + wi[1], wo[2] + wi[2]];
    let l = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
    (l > 0.0 && l.is_finite()).then(|| h.map(|c| c / l))
}

impl Bsdf for Ggx {
    fn eval(&self, wo: [f32; 3], wi: [f32; 3]) -> [f32; 3] {
        if wo[2] <= 0.0 || wi[2] <= 0.0 {
            return [0.0; 3];
        }
        let Some(h) = half_vector(wo, wi) else { return [0.0; 3] };
        let g2 = 1.0 / (1.0 + self.lambda(wo) + self.lambda(wi));
        let s = self.d(h) * g2 / (4.0 * wo[2] * wi[2]);
        let voh = wo[0] * h[0] + wo[1] * h[1] + wo[2] * h[2];
        self.fresnel(voh).map(|f| f * s)
    }

    fn pdf(&self, wo: [f32; 3], wi: [f32; 3]) -> f32 {
        if wo[2] <= 0.0 || wi[2] <= 0.0 {
            return 0.0;
        }
        let Some(h) = half_vector(wo, wi) else { return 0.0 };
        let g1 = 1.0 / (1.0 + self.lambda(wo));
        g1 * self.d(h) / (4.0 * wo[2])
    }

    fn sample(&self, wo: [f32; 3], _uc: f32, u: [f32; 2]) -> Option<BsdfSample> {
        if wo[2] <= 0.0 {
            return None;
        }
        smooth_sample(self, wo, reflect(wo, self.sample_visible_normal(wo, u)))
    }

    fn has_smooth_part(&self) -> bool {
        true
    }

    fn weight(&self) -> f32 {
        // Schlick's hemispherical average F0 + (1 − F0)/21, max channel
        self.f0.iter().map(|&f| f + (1.0 - f) / 21.0).fold(0.0, f32::max)
    }
}

/// The glTF 2.0 metallic-roughness material (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MetallicRoughness {
    /// `baseColor·(1 − metallic)`, the diffuse lobe's albedo.
    pub diffuse: [f32; 3],
    /// The specular lobe (`F0 = mix(0.04, baseColor, metallic)`).
    pub specular: Ggx,
}

impl MetallicRoughness {
    /// The material of `base_color`, `metallic` and perceptual `roughness` (glTF).
    pub fn new(base_color: [f32; 3], metallic: f32, roughness: f32) -> Self {
        let f0 = base_color.map(|c| 0.04 + metallic * (c - 0.04));
        Self { diffuse: base_color.map(|c| c * (1.0 - metallic)), specular: Ggx::new(roughness, f0) }
    }

    /// Probability of sampling the diffuse lobe.
    fn choose_diffuse(&self) -> f32 {
        let wd = self.diffuse.iter().copied().fold(0.0, f32::max);
        let ws = self.specular.weight();
        if wd + ws > 0.0 {
            wd / (wd + ws)
        } else {
            0.0
        }
    }
}

impl Bsdf for MetallicRoughness {
    fn eval(&self, wo: [f32; 3], wi: [f32; 3]) -> [f32; 3] {
        if wo[2] <= 0.0 || wi[2] <= 0.0 {
            return [0.0; 3];
        }
        let Some(h) = half_vector(wo, wi) else { return [0.0; 3] };
        let voh = wo[0] * h[0] + wo[1] * h[1] + wo[2] * h[2];
        let fd = 0.04 + 0.96 * (1.0 - voh).clamp(0.0, 1.0).powi(5);
        let s = self.specular.eval(wo, wi);
        [0, 1, 2].map(|k| (1.0 - fd) * self.diffuse[k] * std::f32::consts::FRAC_1_PI + s[k])
    }

    fn pdf(&self, wo: [f32; 3], wi: [f32; 3]) -> f32 {
        if wo[2] <= 0.0 || wi[2] <= 0.0 {
            return 0.0;
        }
        let p = self.choose_diffuse();
        p * wi[2] * std::f32::consts::FRAC_1_PI + (1.0 - p) * self.specular.pdf(wo, wi)
    }

    fn sample(&self, wo: [f32; 3], uc: f32, u: [f32; 2]) -> Option<BsdfSample> {
        if wo[2] <= 0.0 {
            return None;
        }
        let wi = if uc < self.choose_diffuse() { cosine_hemisphere(u) } else { reflect(wo, self.specular.sample_visible_normal(wo, u)) };
        smooth_sample(self, wo, wi)
    }

    fn has_smooth_part(&self) -> bool {
        true
    }

    fn weight(&self) -> f32 {
        self.diffuse.iter().copied().fold(0.0, f32::max) + self.specular.weight()
    }
}

/// Malley's method: a uniform point of the unit disc (Shirley & Chiu's
/// concentric map, 1997) lifted to the hemisphere, `pdf = cos θ/π`.
pub fn cosine_hemisphere(u: [f32; 2]) -> [f32; 3] {
    let (a, b) = (2.0 * u[0] - 1.0, 2.0 * u[1] - 1.0);
    let (r, phi) = if a == 0.0 && b == 0.0 {
        (0.0, 0.0)
    } else if a.abs() > b.abs() {
        (a, std::f32::consts::FRAC_PI_4 * (b / a))
    } else {
        (b, std::f32::consts::FRAC_PI_2 - std::f32::consts::FRAC_PI_4 * (a / b))
    };
    let (x, y) = (r * phi.cos(), r * phi.sin());
    [x, y, (1.0 - x * x - y * y).max(0.0).sqrt()]
}

/// An orthonormal shading frame about a unit normal (the workspace's
/// [`tangent_frame`](probelight_sh::linalg::tangent_frame)).
#[derive(Debug, Clone, Copy)]
pub struct ShadingFrame {
    t: [f32; 3],
    b: [f32; 3],
    n: [f32; 3],
}

impl ShadingFrame {
    /// The frame of unit normal `n`.
    pub fn new(n: [f32; 3]) -> Self {
        let [t, b] = probelight_sh::linalg::tangent_frame(n.map(|c| c as f64));
        Self { t: t.map(|c| c as f32), b: b.map(|c| c as f32), n }
    }

    /// World → local.
    #[inline]
    pub fn to_local(&self, v: [f32; 3]) -> [f32; 3] {
        let d = |a: [f32; 3]| a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
        [d(self.t), d(self.b), d(self.n)]
    }

    /// Local → world.
    #[inline]
    pub fn to_world(&self, v: [f32; 3]) -> [f32; 3] {
        [0, 1, 2].map(|k| self.t[k] * v[0] + self.b[k] * v[1] + self.n[k] * v[2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SampleRng;

    /// Cosine sampling: unit vectors in the upper hemisphere whose mean
    /// `z` is 2/3 (`E[cos θ]` under `cos θ/π`) within 5 standard errors.
    #[test]
    fn cosine_hemisphere_moments() {
        let n = 100_000;
        let mut s = 0.0f64;
        for k in 0..n {
            let mut r = SampleRng::new(4, 0, k, 0);
            let w = cosine_hemisphere(r.uniform2());
            assert!((w[0] * w[0] + w[1] * w[1] + w[2] * w[2] - 1.0).abs() < 1e-5 && w[2] >= 0.0);
            s += w[2] as f64;
        }
        // Var(cos θ) = 1/2 − 4/9 = 1/18
        assert!((s / n as f64 - 2.0 / 3.0).abs() < 5.0 * (1.0f64 / 18.0).sqrt() / (n as f64).sqrt());
    }

    /// The sum's estimator is unbiased: `E[weight] = ∫ f cos dω + k_s`
    /// (the directional albedo ρ + k_s) within 5 standard errors, and for
    /// a smooth sample `weight = f·cos/pdf` with the sum's own `eval`/`pdf`.
    #[test]
    fn lobe_sum_albedo() {
        let m = LobeSum { a: Lambert { albedo: [0.6, 0.3, 0.1] }, b: Mirror { weight: 0.25 } };
        let wo = [0.3, -0.2, (1.0f32 - 0.13).sqrt()];
        let n = 200_000;
        let (mut s, mut s2) = ([0.0f64; 3], [0.0f64; 3]);
        let mut deltas = 0;
        for k in 0..n {
            let mut r = SampleRng::new(5, 0, k, 0);
            let uc = r.uniform();
            let x = m.sample(wo, uc, r.uniform2()).unwrap();
            if x.delta {
                deltas += 1;
                assert!((x.wi[2] - wo[2]).abs() < 1e-6 && (x.wi[0] + wo[0]).abs() < 1e-6);
            } else {
                let f = m.eval(wo, x.wi);
                assert!((x.weight[0] - f[0] * x.wi[2] / x.pdf).abs() < 1e-5);
                assert!((x.pdf - m.pdf(wo, x.wi)).abs() < 1e-6);
            }
            for c in 0..3 {
                s[c] += x.weight[c] as f64;
                s2[c] += (x.weight[c] as f64).powi(2);
            }
        }
        let p_mirror = 0.25 / 0.85;
        assert!((deltas as f64 / n as f64 - p_mirror).abs() < 5.0 * (p_mirror * (1.0 - p_mirror) / n as f64).sqrt());
        for (c, rho) in [0.6f64, 0.3, 0.1].into_iter().enumerate() {
            let mean = s[c] / n as f64;
            let se = ((s2[c] / n as f64 - mean * mean) / n as f64).sqrt();
            assert!((mean - (rho + 0.25)).abs() < 5.0 * se + 1e-6, "channel {c}: {mean}");
        }
        assert!(m.has_smooth_part() && !Mirror { weight: 1.0 }.has_smooth_part());
        // below the surface: nothing
        assert!(m.sample([0.0, 0.0, -1.0], 0.1, [0.5, 0.5]).is_none());
        assert_eq!(Lambert { albedo: [1.0; 3] }.eval(wo, [0.0, 0.0, -1.0]), [0.0; 3]);
    }

    #[test]
    fn frame_round_trip() {
        for n in [[0.0f32, 0.0, 1.0], [0.0, 0.0, -1.0], [0.6, 0.0, 0.8], [0.0, 1.0, 0.0]] {
            let f = ShadingFrame::new(n);
            let v = [0.3f32, -0.5, 0.81];
            let b = f.to_world(f.to_local(v));
            assert!((0..3).all(|k| (b[k] - v[k]).abs() < 1e-6));
            assert!((f.to_local(n)[2] - 1.0).abs() < 1e-6);
        }
    }
}
