//! The camera samples of a tile traced as a wavefront: the same path
//! tracer as [`FrameContext::sample`], reorganised so that the rays of many
//! samples are cast together.
//!
//! # Rounds
//!
//! A batch of camera samples ([`CameraSample`], up to [`WAVEFRONT`] of
//! them) is traced in stages (Laine, Karras & Aila, *Megakernels
//! Considered Harmful: Wavefront Path Tracing on GPUs*, HPG 2013, whose
//! stage split this follows on the CPU):
//!
//! 1. every camera ray, in one [`RayCaster::intersect_segments`] call;
//! 2. then, per round, for every path still alive: its light sample (all
//!    paths' together, [`Environment::sample_batch`]: their table reads
//!    overlap), its vertex's material and its BSDF sample — which queue a
//!    shadow ray and an escape (occlusion) query or a continuation
//!    (closest-hit) ray;
//! 3. the round's occlusion queries in one
//!    [`RayCaster::occluded_segments`] call, its continuation rays in one
//!    [`RayCaster::intersect_segments`] call;
//! 4. every path takes its answers: the light sample's contribution if
//!    unoccluded, then the next vertex, or the escaped radiance (the
//!    round's escaped rays looked up together,
//!    [`Environment::eval_batch`]).
//!
//! Each sample draws from its own stream ([`crate::rng`]) in the order the
//! scalar loop draws, computes every quantity with the same operations in
//! the same order, and adds to its radiance in the same order (light
//! sample, then BSDF sample, vertex after vertex): so with a ray caster
//! whose batched answers equal its one-ray answers (obvhs, brute force:
//! `segment_batches_answer_as_single_rays` in the transfer crate's tests)
//! every sample — and the image — is **bit-for-bit** the scalar
//! integrator's (`wavefront_image_is_the_scalar_image`, in
//! `tests/physics.rs`). What batching buys: one trait call per batch
//! instead of per ray, 16-wide packets for Embree, and the environment
//! tables' cache misses overlapped — 1.3–2× the one-sample loop's speed
//! in BENCHMARKS.md §10.
//!
//! [`Environment::sample_batch`]: crate::Environment::sample_batch
//! [`Environment::eval_batch`]: crate::Environment::eval_batch
//! [`RayCaster::intersect_segments`]: probelight_transfer::trace::RayCaster::intersect_segments
//! [`RayCaster::occluded_segments`]: probelight_transfer::trace::RayCaster::occluded_segments

use probelight_sh::linalg::f32::{dot, normalize};
use probelight_transfer::trace::{Hit, RaySegment};

use crate::bsdf::{Bsdf, ShadingFrame};
use crate::environment::LightSample;
use crate::integrator::{power_heuristic, FrameContext, Surface};
use crate::rng::SampleRng;

/// Most camera samples traced together.
pub const WAVEFRONT: usize = 256;

/// One camera sample: the sample point `(px, py)` and its random stream,
/// positioned after the pixel filter's draws.
#[derive(Debug, Clone)]
pub struct CameraSample {
    /// Sample point, pixels.
    pub px: f32,
    /// Sample point, pixels.
    pub py: f32,
    /// Its stream.
    pub rng: SampleRng,
}

/// What a path waits for after this round's scattering.
#[derive(Debug, Clone, Copy)]
enum Next {
    /// Nothing more: the path ends once its light sample is in.
    Done,
    /// Whether occlusion query `i` escapes (the last vertex's BSDF ray).
    Escape(usize),
    /// The closest hit of continuation ray `i`.
    Continue(usize),
}

/// A path in flight (the scalar loop's variables, kept across rounds).
#[derive(Debug, Clone)]
struct Path {
    /// Where its result goes.
    slot: usize,
    px: f32,
    py: f32,
    /// The camera ray's direction.
    dir: [f32; 3],
    /// The camera vertex (the shadow catcher's `E_u` is read there).
    first: Surface,
    /// The current vertex.
    s: Surface,
    wo: [f32; 3],
    beta: [f32; 3],
    l: [f32; 3],
    camera_chain: bool,
    depth: u32,
    catcher: bool,
    rng: SampleRng,
    /// This round's light-sample contribution and its occlusion query.
    light: Option<([f32; 3], usize)>,
    /// This round's BSDF direction (world), density and delta flag.
    wi: [f32; 3],
    bs_pdf: f32,
    bs_delta: bool,
    next: Next,
    /// This round's outcome.
    outcome: Outcome,
}

/// How a round ended for a path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Outcome {
    /// It goes on from its new vertex.
    Alive,
    /// It ends; its BSDF ray escaped, and brings the environment's light.
    Escaped,
    /// It ends with nothing more.
    Ended,
}

/// Reusable buffers of [`FrameContext::trace_wavefront`] (one per thread
/// at a time).
#[derive(Debug, Default)]
pub struct WavefrontBuffers {
    paths: Vec<Path>,
    occ: Vec<RaySegment>,
    occ_out: Vec<bool>,
    rays: Vec<RaySegment>,
    hits: Vec<Option<Hit>>,
    ul: Vec<[f64; 2]>,
    lights: Vec<Option<LightSample>>,
    escaped: Vec<[f32; 3]>,
    escaped_light: Vec<([f32; 3], f32)>,
}

impl FrameContext<'_> {
    /// Linear RGB + coverage of each of `samples` into `out` (resized to
    /// `samples.len()`), traced as a wavefront (module docs); equal to
    /// [`FrameContext::sample`] of each.
    pub fn trace_wavefront(&self, samples: &[CameraSample], out: &mut Vec<[f32; 4]>, buf: &mut WavefrontBuffers) {
        let (w, h) = self.size;
        out.clear();
        out.resize(samples.len(), [0.0; 4]);
        buf.rays.clear();
        buf.rays.extend(samples.iter().map(|c| RaySegment {
            origin: self.camera.eye,
            dir: self.camera.ray_direction(c.px, c.py, w, h),
            tnear: 0.0,
        }));
        buf.hits.clear();
        buf.hits.resize(samples.len(), None);
        self.caster.intersect_segments(&buf.rays, &mut buf.hits);
        buf.paths.clear();
        for (slot, (c, (ray, hit))) in samples.iter().zip(buf.rays.iter().zip(&buf.hits)).enumerate() {
            let dir = ray.dir;
            let Some(hit) = hit else {
                let b = self.background(c.px, c.py, dir);
                out[slot] = [b[0], b[1], b[2], 0.0];
                continue;
            };
            let s = self.surface(hit);
            buf.paths.push(Path {
                slot,
                px: c.px,
                py: c.py,
                dir,
                first: s,
                s,
                wo: [-dir[0], -dir[1], -dir[2]],
                beta: [1.0; 3],
                l: [0.0; 3],
                camera_chain: true,
                depth: 0,
                catcher: s.ground,
                rng: c.rng.clone(),
                light: None,
                wi: [0.0; 3],
                bs_pdf: 0.0,
                bs_delta: false,
                next: Next::Done,
                outcome: Outcome::Alive,
            });
        }
        while !buf.paths.is_empty() {
            buf.occ.clear();
            buf.rays.clear();
            // every path's light sample first (the round's first draws), in one batch
            buf.ul.clear();
            buf.ul.extend(buf.paths.iter_mut().map(|p| [p.rng.uniform_f64(), p.rng.uniform_f64()]));
            self.env.sample_batch(&buf.ul, &mut buf.lights);
            for (p, ls) in buf.paths.iter_mut().zip(&buf.lights) {
                self.scatter(p, *ls, &mut buf.occ, &mut buf.rays);
            }
            buf.occ_out.clear();
            buf.occ_out.resize(buf.occ.len(), false);
            self.caster.occluded_segments(&buf.occ, &mut buf.occ_out);
            buf.hits.clear();
            buf.hits.resize(buf.rays.len(), None);
            self.caster.intersect_segments(&buf.rays, &mut buf.hits);
            buf.escaped.clear();
            for p in buf.paths.iter_mut() {
                p.outcome = self.gather(p, &buf.occ_out, &buf.hits);
                if p.outcome == Outcome::Escaped {
                    buf.escaped.push(p.wi);
                }
            }
            // the escaped rays' light, all together (their table reads overlap)
            self.env.eval_batch(&buf.escaped, &mut buf.escaped_light);
            let mut escaped = buf.escaped_light.iter();
            buf.paths.retain_mut(|p| {
                match p.outcome {
                    Outcome::Alive => return true,
                    Outcome::Escaped => self.add_escaped(p, *escaped.next().expect("one per escaped path")),
                    Outcome::Ended => {}
                }
                let (first, l) = (p.first, p.l);
                out[p.slot] = if p.catcher { self.catcher(p.px, p.py, p.dir, &first, l) } else { [l[0], l[1], l[2], 1.0] };
                false
            });
        }
    }

    /// Step 2 for one path: [`FrameContext::radiance`]'s loop body up to
    /// its ray casts, which are queued instead; `light`: the environment's
    /// sample of this round's first uniform pair (drawn by the caller for
    /// all paths together, [`Environment::sample_batch`](crate::Environment::sample_batch)).
    fn scatter(&self, p: &mut Path, light: Option<LightSample>, occ: &mut Vec<RaySegment>, rays: &mut Vec<RaySegment>) {
        let s = &p.s;
        let (bsdf, emission) = self.vertex_bsdf(s, p.catcher && p.depth == 0);
        if let Some(e) = emission {
            (0..3).for_each(|c| p.l[c] += p.beta[c] * e[c]);
        }
        let frame = ShadingFrame::new(s.ns);
        let mut wo_l = frame.to_local(p.wo);
        if p.depth == 0 {
            wo_l[2] = wo_l[2].abs();
        }
        p.light = None;
        if bsdf.has_smooth_part() {
            if let Some(ls) = light {
                let wi_l = frame.to_local(ls.dir);
                let f = bsdf.eval(wo_l, wi_l);
                if wi_l[2] > 0.0 && f.iter().any(|&x| x > 0.0) {
                    let w = power_heuristic(ls.pdf, bsdf.pdf(wo_l, wi_l)) * wi_l[2] / ls.pdf;
                    let add = [0, 1, 2].map(|c| p.beta[c] * f[c] * ls.radiance[c] * w);
                    p.light = Some((add, occ.len()));
                    occ.push(RaySegment { origin: self.offset(s, ls.dir), dir: ls.dir, tnear: 0.0 });
                }
            }
        }
        p.next = Next::Done;
        let uc = p.rng.uniform();
        let Some(bs) = bsdf.sample(wo_l, uc, p.rng.uniform2()) else { return };
        (0..3).for_each(|c| p.beta[c] *= bs.weight[c]);
        if p.beta.iter().all(|&x| x <= 0.0) {
            return;
        }
        let wi = normalize(frame.to_world(bs.wi));
        p.camera_chain &= bs.delta;
        (p.wi, p.bs_pdf, p.bs_delta) = (wi, bs.pdf, bs.delta);
        let ray = RaySegment { origin: self.offset(s, wi), dir: wi, tnear: 0.0 };
        if p.depth == self.bounces {
            p.next = Next::Escape(occ.len());
            occ.push(ray);
        } else {
            p.next = Next::Continue(rays.len());
            rays.push(ray);
        }
    }

    /// Step 4 for one path, but for the escaped light (added by
    /// [`add_escaped`](Self::add_escaped) once the round's escaped rays
    /// are looked up): the light sample's contribution, the next vertex.
    fn gather(&self, p: &mut Path, occ: &[bool], hits: &[Option<Hit>]) -> Outcome {
        if let Some((add, q)) = p.light {
            if !occ[q] {
                (0..3).for_each(|c| p.l[c] += add[c]);
            }
        }
        match p.next {
            Next::Done => Outcome::Ended,
            Next::Escape(q) => {
                if occ[q] {
                    Outcome::Ended
                } else {
                    Outcome::Escaped
                }
            }
            Next::Continue(q) => match &hits[q] {
                None => Outcome::Escaped,
                Some(hit) => {
                    let next = self.surface(hit);
                    if dot(next.ns, p.wi) >= 0.0 {
                        return Outcome::Ended; // its back: no light
                    }
                    p.s = next;
                    p.wo = [-p.wi[0], -p.wi[1], -p.wi[2]];
                    p.depth += 1;
                    Outcome::Alive
                }
            },
        }
    }

    /// The light of a BSDF ray that escaped (the scalar loop's `escaped`),
    /// `eval` = [`Environment::eval`](crate::Environment::eval) of its direction.
    fn add_escaped(&self, p: &mut Path, eval: ([f32; 3], f32)) {
        let (le, w) = if p.bs_delta {
            (if p.camera_chain { self.env.probe_view().lookup(p.wi) } else { eval.0 }, 1.0)
        } else {
            let (le, pdf) = eval;
            (le, power_heuristic(p.bs_pdf, pdf))
        };
        (0..3).for_each(|c| p.l[c] += p.beta[c] * le[c] * w);
    }
}
