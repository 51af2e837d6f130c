//! Ground truth for `render`: `probelight_reference`'s path tracer of the
//! same scene under the full-resolution probe image, as
//! `probelight reference` runs it.

use std::sync::Arc;

use numpy::ndarray::Array3;
use numpy::{AllowTypeChange, IntoPyArray, PyArray3, PyArrayLike3};
use probelight_reference::{PixelFilter, ReferenceError, ReferenceRenderer, ReferenceSettings};
use probelight_render::{CameraSpec, RgbaImage};
use probelight_transfer::Backend;
use pyo3::prelude::*;

use crate::bake::Transfer;
use crate::convert::{self as cv, image_from_array};
use crate::errors::{config, PyProbelightErr};

/// `(H, W, 4)` float32 of an RGBA image.
fn to_array<'py>(py: Python<'py>, image: RgbaImage) -> Bound<'py, PyArray3<f32>> {
    let (w, h) = (image.width, image.height);
    let flat: Vec<f32> = bytemuck::allocation::try_cast_vec(image.pixels).unwrap_or_else(|(_, v)| v.into_iter().flatten().collect());
    Array3::from_shape_vec((h, w, 4), flat).expect("H × W × 4").into_pyarray(py)
}

/// The rendered image and its per-pixel variance, as numpy arrays (see [`reference`]).
type ImagePair<'py> = (Bound<'py, PyArray3<f32>>, Bound<'py, PyArray3<f32>>);

/// Path-traces ``transfer``'s scene (its meshes, albedo and ground plane)
/// under the full-resolution ``probe`` image (``(H, W, 3)`` float32 in
/// ``mapping``/``frame``, as :func:`render` takes it) and returns
/// ``(rgba, variance)``, both ``(H, W, 4)`` float32: linear radiance RGB
/// and coverage alpha with :func:`render`'s meaning, and the variance of
/// each pixel's mean (``inf`` with ``spp=1``).
///
/// The same camera, size, ``specular`` weight and ``backdrop``
/// (``"environment"``, ``"transparent"``) as :func:`render`, so
/// ``render(...) - reference(...)[0]`` is the real-time method's error.
/// ``spp`` samples per pixel; ``bounces`` indirect bounces (``None``: those
/// the transfer was baked with); ``pixel_filter``: ``"box"`` (uniform over
/// the pixel) or ``"point"`` (the pixel centre, the renderer's ray without
/// supersampling); ``compensation``: MIS compensation of the environment's
/// sampling; ``backend``: ``"auto"``, ``"obvhs"`` or ``"embree"``; ``seed``
/// and ``frame_index`` key the random streams (same key, same bytes,
/// whatever the thread count). ``shading``: ``"materials"`` shades each
/// object with the transfer's glTF metallic-roughness materials (a
/// version-2 ``.prt``; GGX specular, ``specular`` does not apply to them),
/// ``"diffuse"`` with the albedo and ``specular`` mirror only, ``None``
/// (default): materials unless they are all plain diffuse, as the CLI's
/// ``--shading auto``. The GIL is released while rendering.
#[pyfunction]
#[pyo3(signature = (transfer, probe, *, camera=None, size=(640, 480), spp=64, bounces=None, seed=0, specular=0.0, backdrop="environment", mapping=None, ball=None, frame="default", pixel_filter="box", compensation=true, backend="auto", frame_index=0, shading=None))]
#[allow(clippy::too_many_arguments)]
pub fn reference<'py>(
    py: Python<'py>,
    transfer: &Transfer,
    probe: PyArrayLike3<'py, f32, AllowTypeChange>,
    camera: Option<&str>,
    size: (u32, u32),
    spp: u32,
    bounces: Option<u32>,
    seed: u64,
    specular: f32,
    backdrop: &str,
    mapping: Option<&str>,
    ball: Option<(f64, f64, f64)>,
    frame: &str,
    pixel_filter: &str,
    compensation: bool,
    backend: &str,
    frame_index: u64,
    shading: Option<&str>,
) -> PyResult<ImagePair<'py>> {
    let surface = transfer.file.surface.as_ref();
    let surface = match shading {
        Some("diffuse") => None,
        Some("materials") if surface.is_none() => {
            return Err(config("shading=\"materials\": this transfer has no materials (a version-1 .prt, or baked from arrays)"))
        }
        Some("materials") => surface,
        None => surface.filter(|s| !s.is_plain_diffuse()),
        Some(other) => return Err(config(format!("shading {other:?}: expected \"materials\" or \"diffuse\""))),
    };
    let backdrop = cv::backdrop(backdrop)?;
    let filter = match pixel_filter {
        "box" => PixelFilter::Box,
        "point" => PixelFilter::Point,
        other => return Err(config(format!("pixel_filter {other:?}: expected \"box\" or \"point\""))),
    };
    let backend = match backend {
        "auto" => Backend::best_available(),
        "obvhs" => Backend::Obvhs,
        "embree" => Backend::Embree,
        other => return Err(config(format!("backend {other:?}: expected auto, obvhs or embree"))),
    };
    let camera: CameraSpec = match camera {
        Some(c) => c.parse().map_err(config)?,
        None => CameraSpec::default(),
    };
    let image = image_from_array(&probe, "probe")?;
    let frame = cv::frame(frame)?;
    let cfg = probelight_lighting::LightingConfig { mapping: cv::mapping(mapping, ball)?, ..Default::default() };
    let spec = cfg.resolve_mapping(image.width, image.height).map_err(config)?;
    let scene = &transfer.file.scene;
    let settings = ReferenceSettings {
        width: size.0,
        height: size.1,
        spp,
        bounces: bounces.unwrap_or(scene.transfer.bounces.min(probelight_reference::MAX_BOUNCES as usize) as u32),
        seed,
        specular,
        backdrop,
        filter,
        compensation,
        backend,
    };
    let out = py
        .detach(|| -> Result<_, ReferenceError> {
            let mut r = ReferenceRenderer::new(scene, settings)?;
            r.set_materials(surface)?;
            r.set_probe_frame(Arc::new(image), &spec, &frame)?;
            let cam = r.camera(&camera);
            r.render(&cam, frame_index, &|_| {}, None)
        })
        .map_err(PyProbelightErr::from)?;
    Ok((to_array(py, out.color), to_array(py, out.variance)))
}
