//! A small test scene: a sphere standing on a shadow-catching ground
//! plane, baked with few samples (well under a second).
#![allow(dead_code)]

use probelight_render::CameraSpec;
use probelight_transfer::bake::{BakeOptions, Progress, TransferKind};
use probelight_transfer::procedural::uv_sphere;
use probelight_transfer::{Backend, GroundPlane, PrtScene, SamplePattern, Scene};

/// The sphere (radius 0.5, on `y = 0`) over a 24×24-cell ground, baked at
/// order 4 with 64 stratified samples and a fixed seed (deterministic).
pub fn scene(kind: TransferKind) -> PrtScene {
    let sphere = uv_sphere([0.0, 0.5, 0.0], 0.5, 12, 24, Some([0.8, 0.4, 0.2]));
    let scene = Scene::build(&[sphere], None, [0.6, 0.6, 0.6], Some(GroundPlane { cells: 24, scale: 2.0 }));
    let caster = kind.needs_rays().then(|| Backend::best_available().build(&scene.positions, &scene.triangles).unwrap());
    let opts = BakeOptions {
        kind,
        order: 4,
        samples: 64,
        pattern: SamplePattern::Stratified,
        seed: 7,
        bounces: if kind == TransferKind::Interreflected { 1 } else { 0 },
        ..BakeOptions::default()
    };
    let transfer = probelight_transfer::bake(&scene, caster.as_deref(), &opts, &Progress::default()).unwrap();
    PrtScene::new(&scene, transfer, "{\"tool\":\"probelight-live tests\"}".into())
}

/// A camera that frames the sphere and its contact shadow.
pub fn camera() -> CameraSpec {
    CameraSpec::Orbit { az_deg: 25.0, el_deg: 20.0, distance: Some(3.0), fov_y_deg: 40.0 }
}

/// [`scene`]'s sphere and ground with materials: a chrome-like sphere
/// (metallic 1, roughness 0.25) on the diffuse ground, shadowed transfer
/// (a version-2 `.prt` in memory).
pub fn glossy_scene() -> probelight_transfer::PrtFile {
    use probelight_transfer::{Material, MaterialOverride, SceneMaterials, Surface};
    let sphere = uv_sphere([0.0, 0.5, 0.0], 0.5, 12, 24, None);
    let n = sphere.positions.len();
    let chrome = Material { metallic: 1.0, roughness: 0.25, ..Material::diffuse("chrome", [0.9, 0.9, 0.9]) };
    let config = SceneMaterials { ground: MaterialOverride { base_color: Some([0.6; 3]), ..Default::default() }, ..Default::default() };
    let scene = Scene::build_with_materials(&[(sphere, Surface::uniform(n, chrome))], &config, Some(GroundPlane { cells: 24, scale: 2.0 }))
        .unwrap();
    let caster = Backend::best_available().build(&scene.positions, &scene.triangles).unwrap();
    let opts = BakeOptions {
        kind: TransferKind::Shadowed,
        order: 4,
        samples: 64,
        pattern: SamplePattern::Stratified,
        seed: 7,
        ..BakeOptions::default()
    };
    let transfer = probelight_transfer::bake(&scene, Some(caster.as_ref()), &opts, &Progress::default()).unwrap();
    probelight_transfer::PrtFile::new(&scene, transfer, "{\"tool\":\"probelight-live tests\"}".into())
}
