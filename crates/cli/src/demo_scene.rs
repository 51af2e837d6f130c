//! The built-in demo scene of `probelight demo` (application content: it
//! lives in the CLI, not in the pipeline libraries): a trefoil torus knot over three spheres on a
//! ground plane, baked once per transfer kind and cached.
//!
//! The knot hovers over a sphere it shadows; coloured albedo (gold knot,
//! red and blue spheres, grey ground) makes the interreflected transfer
//! show colour bleeding, and the spheres' contact shadows on the ground show
//! self-shadowing. The objects carry glTF metallic-roughness materials
//! (`.prt` version 2): a rough-gold knot, a chrome sphere, glossy red and
//! semi-gloss blue plastic, which `--shading materials` (the default) lights
//! with each frame's GGX prefilter. Everything is procedural
//! ([`probelight_transfer::procedural`]): nothing is downloaded.
//!
//! # Cache
//!
//! Each baked kind is stored as a `.prt` file in [`cache_dir`]
//! (`$XDG_CACHE_HOME/probelight`, else `~/.cache/probelight`), named
//! `demo-<kind>-<key>.prt` where `<key>` is the FNV-1a 64-bit hash of
//! [`DemoScene::fingerprint`] — every scene and bake parameter, the `.prt`
//! format version and [`CACHE_VERSION`] — so a change of any parameter bakes
//! anew instead of reading a stale file. Files are written atomically
//! ([`PrtFile::write`]); a corrupt cached file (bad checksum) is re-baked.
//! The bake uses a fixed seed and the fixed-order reductions of
//! [`probelight_transfer::bake()`], so it is deterministic.

use std::path::{Path, PathBuf};
use std::time::Instant;

use probelight_transfer::bake::{BakeOptions, Progress, TransferKind};
use probelight_transfer::procedural::{uv_sphere, TorusKnot};
use probelight_transfer::{Backend, GroundPlane, Material, Mesh, PrtFile, SamplePattern, Scene, SceneMaterials, Surface};

use anyhow::Context;

/// Bumped when the demo's geometry or bake code changes in a way its parameters
/// do not capture (2: unshadowed transfer in closed form; 3: materials).
pub const CACHE_VERSION: u32 = 3;

/// A sphere of the demo scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DemoSphere {
    /// Centre (world units, +Y up).
    pub centre: [f64; 3],
    /// Radius.
    pub radius: f64,
    /// Linear RGB albedo (the base colour).
    pub albedo: [f32; 3],
    /// glTF metallic factor.
    pub metallic: f32,
    /// glTF (perceptual) roughness factor.
    pub roughness: f32,
}

/// Parameters of the demo scene and its bake.
#[derive(Clone, Debug, PartialEq)]
pub struct DemoScene {
    /// The knot (axis +Y), before being lifted by `knot_height`.
    pub knot: TorusKnot,
    /// Height of the knot's centre above the ground.
    pub knot_height: f64,
    /// Linear RGB albedo (base colour) of the knot.
    pub knot_albedo: [f32; 3],
    /// The knot's glTF metallic and roughness factors.
    pub knot_metallic_roughness: [f32; 2],
    /// Spheres standing on the ground (`y = 0`).
    pub spheres: Vec<DemoSphere>,
    /// Sphere tessellation: stacks (slices are twice as many).
    pub sphere_stacks: u32,
    /// The ground plane.
    pub ground: GroundPlane,
    /// Ground albedo, linear RGB.
    pub ground_albedo: [f32; 3],
    /// Bake: SH order (bands).
    pub order: usize,
    /// Bake: sphere samples per vertex.
    pub samples: usize,
    /// Bake: interreflection bounces.
    pub bounces: usize,
    /// Bake: sample seed.
    pub seed: u64,
}

impl Default for DemoScene {
    /// The full-quality demo: ~35 k vertices, order 4, 512 stratified
    /// samples, 2 bounces (all three kinds bake in ~7 s on 2 cores).
    fn default() -> Self {
        DemoScene {
            knot: TorusKnot::default(),
            knot_height: 1.25,
            // gold's F0 (linear), rough
            knot_albedo: [1.0, 0.71, 0.29],
            knot_metallic_roughness: [1.0, 0.35],
            spheres: vec![
                // chrome
                DemoSphere { centre: [0.0, 0.45, 0.0], radius: 0.45, albedo: [0.90, 0.90, 0.90], metallic: 1.0, roughness: 0.05 },
                // glossy red plastic
                DemoSphere { centre: [2.05, 0.5, 0.9], radius: 0.5, albedo: [0.80, 0.12, 0.10], metallic: 0.0, roughness: 0.2 },
                // semi-gloss blue plastic
                DemoSphere { centre: [-1.9, 0.38, 1.1], radius: 0.38, albedo: [0.12, 0.25, 0.80], metallic: 0.0, roughness: 0.5 },
            ],
            sphere_stacks: 32,
            ground: GroundPlane { cells: 128, scale: 2.5 },
            ground_albedo: [0.6, 0.6, 0.6],
            order: 4,
            samples: 512,
            bounces: 2,
            seed: 0x5eed_1ab5,
        }
    }
}

impl DemoScene {
    /// A coarse variant (≈ 1/6 of the vertices, 64 samples) that bakes in
    /// about a second: the same scene for previews and tests.
    pub fn preview() -> Self {
        let d = Self::default();
        DemoScene {
            knot: TorusKnot { segments: 160, sides: 16, ..d.knot },
            sphere_stacks: 12,
            ground: GroundPlane { cells: 48, ..d.ground },
            samples: 64,
            ..d
        }
    }

    /// The demo's camera: an orbit a little closer than the framing
    /// distance, so the knot and the contact shadows fill the frame.
    pub fn camera(&self) -> probelight_render::CameraSpec {
        probelight_render::CameraSpec::Orbit { az_deg: 25.0, el_deg: 24.0, distance: Some(6.6), fov_y_deg: 40.0 }
    }

    /// The meshes (knot first, then the spheres), without the ground plane
    /// and without vertex colours (their colour is their material's base
    /// colour, [`materials`](Self::materials)).
    pub fn meshes(&self) -> Vec<Mesh> {
        let mut knot = self.knot.mesh(None);
        for p in &mut knot.positions {
            p[1] += self.knot_height as f32;
        }
        let mut meshes = vec![knot];
        for s in &self.spheres {
            meshes.push(uv_sphere(s.centre, s.radius, self.sphere_stacks, 2 * self.sphere_stacks, None));
        }
        meshes
    }

    /// The materials of [`meshes`](Self::meshes), in order.
    pub fn materials(&self) -> Vec<Material> {
        let mut knot = Material::diffuse("gold", self.knot_albedo);
        [knot.metallic, knot.roughness] = self.knot_metallic_roughness;
        let mut out = vec![knot];
        for (i, s) in self.spheres.iter().enumerate() {
            let mut m = Material::diffuse(&format!("sphere{i}"), s.albedo);
            (m.metallic, m.roughness) = (s.metallic, s.roughness);
            out.push(m);
        }
        out
    }

    /// The scene to bake: meshes with their materials, then the ground
    /// plane at `y = 0` (diffuse, `ground_albedo`).
    pub fn scene(&self) -> Scene {
        let inputs: Vec<(Mesh, Surface)> = self
            .meshes()
            .into_iter()
            .zip(self.materials())
            .map(|(m, mat)| {
                let n = m.positions.len();
                (m, Surface::uniform(n, mat))
            })
            .collect();
        let config = SceneMaterials {
            ground: probelight_transfer::MaterialOverride { base_color: Some(self.ground_albedo), ..Default::default() },
            ..Default::default()
        };
        Scene::build_with_materials(&inputs, &config, Some(self.ground)).expect("the demo's materials are valid")
    }

    /// Bake options for `kind` (stratified samples, the fixed seed).
    pub fn bake_options(&self, kind: TransferKind) -> BakeOptions {
        BakeOptions {
            kind,
            order: self.order,
            samples: self.samples,
            pattern: SamplePattern::Stratified,
            seed: self.seed,
            bounces: if kind == TransferKind::Interreflected { self.bounces } else { 0 },
            ..BakeOptions::default()
        }
    }

    /// Every parameter that changes the baked file, as text (the cache key's input).
    pub fn fingerprint(&self, kind: TransferKind) -> String {
        format!("probelight-demo v{CACHE_VERSION} prt v{} {self:?} {:?}", probelight_transfer::prt::VERSION, self.bake_options(kind))
    }

    /// The cache file name for `kind`: `demo-<kind>-<16 hex digits>.prt`.
    pub fn cache_name(&self, kind: TransferKind) -> String {
        format!("demo-{}-{:016x}.prt", kind.name(), fnv1a64(self.fingerprint(kind).as_bytes()))
    }

    /// Bakes `kind` (on the global rayon pool). Returns the scene and the
    /// bake time in seconds.
    pub fn bake(&self, kind: TransferKind) -> anyhow::Result<(PrtFile, f64)> {
        let t0 = Instant::now();
        let scene = self.scene();
        let caster = if kind.needs_rays() { Some(Backend::best_available().build(&scene.positions, &scene.triangles)?) } else { None };
        let opts = self.bake_options(kind);
        let transfer = probelight_transfer::bake(&scene, caster.as_deref(), &opts, &Progress::default())?;
        let meta = format!(
            "{{\"tool\":\"probelight demo\",\"version\":\"{}\",\"scene\":\"torus knot and spheres over a ground plane\",\"cache_key\":\"{}\"}}",
            env!("CARGO_PKG_VERSION"),
            self.cache_name(kind)
        );
        Ok((PrtFile::new(&scene, transfer, meta), t0.elapsed().as_secs_f64()))
    }

    /// The cached bake of `kind` in `dir`, baking and writing it first if
    /// it is missing or unreadable. `on_bake` is called before a bake
    /// starts (for a "baking …" message).
    pub fn load_or_bake(&self, kind: TransferKind, dir: &Path, on_bake: &mut dyn FnMut(TransferKind)) -> anyhow::Result<Cached> {
        let path = dir.join(self.cache_name(kind));
        if path.is_file() {
            if let Ok(scene) = PrtFile::read(&path) {
                return Ok(Cached { scene, path, baked_seconds: None });
            }
        }
        on_bake(kind);
        let (scene, secs) = self.bake(kind)?;
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        scene.write(&path).with_context(|| format!("writing {}", path.display()))?;
        Ok(Cached { scene, path, baked_seconds: Some(secs) })
    }
}

/// A demo bake, loaded from or written to the cache.
#[derive(Debug)]
pub struct Cached {
    /// The baked scene and its materials.
    pub scene: PrtFile,
    /// Its cache file.
    pub path: PathBuf,
    /// `Some(seconds)` when it was baked now, `None` when read from the cache.
    pub baked_seconds: Option<f64>,
}

/// The cache directory: `$XDG_CACHE_HOME/probelight` when that is an
/// absolute path (XDG Base Directory spec: relative values are ignored),
/// else `$HOME/.cache/probelight`; `None` when neither is set.
pub fn cache_dir() -> Option<PathBuf> {
    if let Some(x) = std::env::var_os("XDG_CACHE_HOME").map(PathBuf::from).filter(|p| p.is_absolute()) {
        return Some(x.join("probelight"));
    }
    std::env::var_os("HOME").filter(|h| !h.is_empty()).map(|h| PathBuf::from(h).join(".cache").join("probelight"))
}

/// FNV-1a, 64 bit (Fowler–Noll–Vo): a hash whose value is fixed by its
/// definition (unlike `std`'s `DefaultHasher`), so cache names are stable
/// across Rust versions and platforms.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv_reference_values() {
        // published FNV-1a 64 test vectors
        assert_eq!(fnv1a64(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a64(b"a"), 0xaf63dc4c8601ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x85944171f73967e8);
    }

    #[test]
    fn cache_key_changes_with_every_parameter() {
        let d = DemoScene::preview();
        let k = TransferKind::Shadowed;
        let base = d.cache_name(k);
        assert_eq!(base, DemoScene::preview().cache_name(k), "the key is a pure function of the parameters");
        assert_ne!(base, d.cache_name(TransferKind::Interreflected));
        let variants = [
            DemoScene { samples: 65, ..d.clone() },
            DemoScene { seed: 1, ..d.clone() },
            DemoScene { order: 3, ..d.clone() },
            DemoScene { knot_height: 1.3, ..d.clone() },
            DemoScene { knot: TorusKnot { q: 5, ..d.knot }, ..d.clone() },
            DemoScene { ground: GroundPlane { cells: 49, ..d.ground }, ..d.clone() },
            DemoScene { knot_metallic_roughness: [1.0, 0.4], ..d.clone() },
        ];
        for v in variants {
            assert_ne!(v.cache_name(k), base, "{v:?}");
        }
        assert!(base.starts_with("demo-shadowed-") && base.ends_with(".prt"));
    }

    #[test]
    fn scene_stands_on_the_ground_and_the_knot_clears_the_spheres() {
        let d = DemoScene::preview();
        let s = d.scene();
        let g = s.ground_start.expect("ground plane") as usize;
        assert!(s.positions[g..].iter().all(|p| p[1] == 0.0), "the ground is at y = 0 (the spheres touch it)");
        let knot = &s.positions[..s.mesh_starts[1] as usize];
        for sp in &d.spheres {
            let gap = knot
                .iter()
                .map(|p| (0..3).map(|k| (p[k] as f64 - sp.centre[k]).powi(2)).sum::<f64>().sqrt() - sp.radius)
                .fold(f64::INFINITY, f64::min);
            assert!(gap > 0.1, "the knot comes within {gap} of the sphere at {:?}", sp.centre);
        }
        assert!(knot.iter().all(|p| p[1] > 0.5), "the knot hovers");
        assert!(!s.albedo_is_grey(), "coloured albedo: interreflection bakes three channels");
        // each object's albedo is its material's base colour, once (not squared by vertex colours)
        let surface = s.surface.as_ref().expect("materials");
        assert_eq!(surface.materials.len(), d.spheres.len() + 2, "knot, spheres, ground");
        assert_eq!(s.albedo[0], d.knot_albedo);
        assert_eq!(s.albedo[s.mesh_starts[1] as usize], d.spheres[0].albedo);
        assert_eq!(surface.materials[surface.vertex_materials[s.mesh_starts[1] as usize] as usize].metallic, 1.0, "chrome");
    }
}
