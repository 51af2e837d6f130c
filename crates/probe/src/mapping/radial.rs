//! Exact solid angles of pixels of the disc mappings (mirror ball, angular
//! map), whose Jacobian depends on the normalised radius only.
//!
//! In normalised disc coordinates `(x, y)` (unit disc, `r² = x² + y²`) such a
//! mapping has `dω = ρ(r) dA`. With `P(r) = ∫_0^r ρ(s) s ds` the solid-angle
//! form is exact: `ρ dA = dP ∧ dφ = d(P dφ)`, so by Green's theorem the solid
//! angle of a region is the boundary integral `∮ P(r) dφ`, and with
//! `r² dφ = x dy − y dx`
//!
//! ```text
//! Ω(R) = ∮_{∂R} g(r) (x dy − y dx),     g(r) = P(r) / r²   (smooth at 0)
//! ```
//!
//! * A pixel fully inside the disc: along an edge `a → b`,
//!   `x dy − y dx = (a × b) dt`, so `Ω = Σ_edges (a × b) ∫_0^1 g(|a + t(b−a)|) dt`,
//!   a smooth 1-D integral (Gauss–Legendre with 4 or 8 nodes, see
//!   `Rules::new`: the edge is one pixel long and `g` analytic).
//! * A pixel cut by the rim `r = 1`: on the rim arcs `P = P(1)`, so
//!   `Ω = 2π P(1)·[origin ∈ pixel] + Σ_edges ∫_{edge ∩ disc} (P(r) − P(1))/r² (x dy − y dx)`:
//!   only the chords inside the disc are integrated (16 nodes), and the
//!   integrand vanishes at the rim. Requires the rim pixels to stay away from
//!   the origin, guaranteed by the ball radius ≥ 2 px.

use probelight_sh::linalg::try_normalize;

use super::quadrature::gauss_legendre;

/// A radial Jacobian: `p(r) = P(r) = ∫_0^r ρ(s) s ds` and `g(r) = P(r)/r²`
/// (evaluated stably near 0).
pub(crate) trait Radial {
    fn p(&self, r: f64) -> f64;
    fn g(&self, r: f64) -> f64;
}

/// Gauss–Legendre rules on `[0, 1]` used by [`disc_pixel_solid_angle`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Rules {
    inner: Vec<(f64, f64)>,
    cut: Vec<(f64, f64)>,
}

impl Rules {
    /// Rules for a disc of `radius` pixels. An interior edge is `1/R` long
    /// in normalised units and `g` is analytic with derivatives ~`π^k`, so
    /// the `n`-point rule's error is ~`(π/2R)^{2n}/(2n)!` per edge, amplified
    /// ~`R` by the cancellation between opposite edges: 4 nodes keep it
    /// below 1e-14 of the pixel's Ω for `R ≥ 64`, 8 nodes below that for
    /// `R ≥ 2`.
    pub(crate) fn new(radius: f64) -> Self {
        let on01 = |n| gauss_legendre(n).into_iter().map(|(x, w)| (0.5 * (x + 1.0), 0.5 * w)).collect();
        Self { inner: on01(if radius >= 64.0 { 4 } else { 8 }), cut: on01(16) }
    }
}

/// Solid angle of the rectangle `[x0, x1] × [y0, y1]` (normalised disc
/// coordinates, `x0 < x1`, `y0 < y1`) intersected with the unit disc.
pub(crate) fn disc_pixel_solid_angle<R: Radial>(f: &R, rules: &Rules, x0: f64, x1: f64, y0: f64, y1: f64) -> f64 {
    // nearest point of the rectangle to the origin
    let nx = 0.0f64.clamp(x0, x1);
    let ny = 0.0f64.clamp(y0, y1);
    if nx * nx + ny * ny >= 1.0 {
        return 0.0;
    }
    // counter-clockwise in (x right, y up)
    let c = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
    let inside = |p: [f64; 2]| p[0] * p[0] + p[1] * p[1] <= 1.0;
    if c.iter().all(|&p| inside(p)) {
        let mut total = 0.0;
        for k in 0..4 {
            let (a, b) = (c[k], c[(k + 1) % 4]);
            let cross = a[0] * b[1] - a[1] * b[0];
            if cross == 0.0 {
                continue;
            }
            let s: f64 = rules
                .inner
                .iter()
                .map(|&(t, w)| {
                    let (x, y) = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
                    w * f.g((x * x + y * y).sqrt())
                })
                .sum();
            total += cross * s;
        }
        return total;
    }
    let p1 = f.p(1.0);
    let mut total = if x0 <= 0.0 && 0.0 < x1 && y0 <= 0.0 && 0.0 < y1 { 2.0 * std::f64::consts::PI * p1 } else { 0.0 };
    for k in 0..4 {
        let (a, b) = (c[k], c[(k + 1) % 4]);
        let d = [b[0] - a[0], b[1] - a[1]];
        // |a + t d|² = 1 → dd t² + 2 ad t + (aa − 1) = 0
        let dd = d[0] * d[0] + d[1] * d[1];
        let ad = a[0] * d[0] + a[1] * d[1];
        let aa = a[0] * a[0] + a[1] * a[1];
        let disc = ad * ad - dd * (aa - 1.0);
        if disc <= 0.0 {
            continue;
        }
        let sq = disc.sqrt();
        let t0 = ((-ad - sq) / dd).max(0.0);
        let t1 = ((-ad + sq) / dd).min(1.0);
        if t1 <= t0 {
            continue;
        }
        let cross = a[0] * b[1] - a[1] * b[0];
        let s: f64 = rules
            .cut
            .iter()
            .map(|&(t, w)| {
                let t = t0 + t * (t1 - t0);
                let r = (a[0] + t * d[0]).hypot(a[1] + t * d[1]);
                w * (f.p(r) - p1) / (r * r)
            })
            .sum();
        total += cross * s * (t1 - t0);
    }
    total
}

/// Exact area of `[x0, x1] × [y0, y1] ∩ unit disc`, in closed form:
/// `∫_{x0}^{x1} max(0, min(y1, h) − max(y0, −h)) dx`, `h = √(1 − x²)`,
/// split where `h` crosses `|y0|`, `|y1|` (and at 0), each piece integrated with
/// `∫ h dx = (x h + asin x)/2`.
pub(crate) fn disc_rect_area(x0: f64, x1: f64, y0: f64, y1: f64) -> f64 {
    let (a, b) = (x0.max(-1.0), x1.min(1.0));
    if b <= a || y0 >= 1.0 || y1 <= -1.0 {
        return 0.0;
    }
    // h(x) = |y| only at ±√(1 − y²); for |y| = 1 (a rectangle edge tangent
    // to the disc) at x = 0, so 0 is a cut too and no midpoint is a tangency
    let mut cuts = vec![a, b];
    if a < 0.0 && 0.0 < b {
        cuts.push(0.0);
    }
    for y in [y0, y1] {
        if y.abs() < 1.0 {
            let x = (1.0 - y * y).sqrt();
            for x in [-x, x] {
                if a < x && x < b {
                    cuts.push(x);
                }
            }
        }
    }
    cuts.sort_by(f64::total_cmp);
    let prim = |x: f64| 0.5 * (x * (1.0 - x * x).max(0.0).sqrt() + x.clamp(-1.0, 1.0).asin());
    let mut area = 0.0;
    for w in cuts.windows(2) {
        let (l, r) = (w[0], w[1]);
        if r <= l {
            continue;
        }
        let m = 0.5 * (l + r);
        let h = (1.0 - m * m).sqrt();
        let top_is_h = h < y1;
        let bot_is_h = -h > y0;
        let top = if top_is_h { h } else { y1 };
        let bot = if bot_is_h { -h } else { y0 };
        if top <= bot {
            continue;
        }
        let ih = prim(r) - prim(l);
        let len = r - l;
        let top_int = if top_is_h { ih } else { y1 * len };
        let bot_int = if bot_is_h { -ih } else { y0 * len };
        area += top_int - bot_int;
    }
    area
}

/// Whether the rectangle lies entirely inside the unit disc.
pub(crate) fn rect_inside_disc(x0: f64, x1: f64, y0: f64, y1: f64) -> bool {
    // the farthest corner; x² + y² (not `hypot`, a libm call: this runs for
    // every pixel of a disc mapping when its weights are built)
    let (x, y) = (x0.abs().max(x1.abs()), y0.abs().max(y1.abs()));
    x * x + y * y <= 1.0
}

/// Solid-angle-weighted mean direction of `[x0, x1] × [y0, y1] ∩ disc`
/// (normalised), by a 16 × 16 midpoint rule with weights `ρ(r)`; `dir`
/// maps normalised disc coordinates to a direction, `rho` is the Jacobian.
/// Falls back to the rectangle's point nearest the disc centre, pulled
/// onto the disc, when no sub-sample is inside.
pub(crate) fn rim_pixel_direction(
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    dir: impl Fn(f64, f64) -> Option<[f64; 3]>,
    rho: impl Fn(f64) -> f64,
) -> Option<[f64; 3]> {
    const N: usize = 16;
    let mut acc = [0.0f64; 3];
    for b in 0..N {
        for a in 0..N {
            let x = x0 + (x1 - x0) * (a as f64 + 0.5) / N as f64;
            let y = y0 + (y1 - y0) * (b as f64 + 0.5) / N as f64;
            if let Some(d) = dir(x, y) {
                // `sqrt` inlines (and vanishes when `rho` ignores r); `hypot` is a libm call
                let w = rho((x * x + y * y).sqrt());
                for k in 0..3 {
                    acc[k] += w * d[k];
                }
            }
        }
    }
    try_normalize(acc).or_else(|| {
        let (nx, ny) = (0.0f64.clamp(x0, x1), 0.0f64.clamp(y0, y1));
        let r = nx.hypot(ny);
        if r > 1.0 {
            None
        } else {
            dir(nx, ny)
        }
    })
}
