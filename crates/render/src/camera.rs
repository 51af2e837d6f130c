//! The virtual camera: a pinhole with a look-at frame, in probelight's world
//! axes (right-handed, +Y up, −Z forward; see
//! [`probelight_sh`'s conventions](probelight_sh#conventions)).
//!
//! # Matrices
//!
//! Column vectors, `clip = clip_from_world · (x, y, z, 1)`. The view matrix
//! is the usual right-handed look-at (the camera looks down its −Z); the
//! projection maps view depth `−near … −far` to wgpu's NDC depth `0 … 1`:
//!
//! ```text
//! f = 1 / tan(fov_y / 2)
//! P = | f/aspect  0   0                 0                |
//!     | 0         f   0                 0                |
//!     | 0         0   far/(near−far)    near·far/(near−far) |
//!     | 0         0   −1                0                |
//! ```
//!
//! (`glam::Mat4::perspective_rh`, the Vulkan/WebGPU depth range.)
//!
//! # `--camera` syntax
//!
//! * `AZ,EL[,DIST]` — orbit about the centre of the scene's bounding sphere:
//!   azimuth `AZ` degrees from +Z towards +X, elevation `EL` degrees above
//!   the horizontal plane, distance `DIST` in scene units (default: the
//!   distance at which the bounding sphere fills the view, [`Camera::framing`]).
//!   `eye = centre + DIST · (sin AZ cos EL, sin EL, cos AZ cos EL)`.
//! * `eye=X,Y,Z:target=X,Y,Z[:up=X,Y,Z]` — an explicit look-at (up defaults to +Y).
//! * Either form may end with `:fov=DEGREES` (vertical field of view, default 40°).
//!
//! Examples: `30,15`, `0,0,3.5:fov=30`, `eye=0,1,4:target=0,0.5,0`.

use std::str::FromStr;

use probelight_sh::linalg::f32::{cross, dot, length, normalize, sub};

use crate::RenderError;

/// Default vertical field of view, degrees.
pub const DEFAULT_FOV_Y_DEG: f32 = 40.0;
/// Default orbit azimuth (degrees from +Z towards +X) of the framing camera.
pub const DEFAULT_AZIMUTH_DEG: f32 = 30.0;
/// Default orbit elevation (degrees) of the framing camera.
pub const DEFAULT_ELEVATION_DEG: f32 = 15.0;

/// A column-major 4×4 matrix, `m[column][row]` (WGSL `mat4x4<f32>` layout,
/// uploaded as is). Unlike the workspace's row-major 3×3
/// [`Mat3`](probelight_sh::linalg::Mat3), which the GPU crate converts at the
/// edge; camera matrices exist only for the shaders, so they keep WGSL's layout.
pub type Mat4 = [[f32; 4]; 4];

/// A sphere bounding (part of) a scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundingSphere {
    /// Centre, world units.
    pub center: [f32; 3],
    /// Radius, world units (> 0).
    pub radius: f32,
}

impl BoundingSphere {
    /// The sphere about the centre of the axis-aligned bounding box of
    /// `points`, with the radius of the farthest point (not minimal, but
    /// within a factor √3 of it and stable under small edits). `None` for no
    /// points. A zero radius (one point) becomes 1e-3.
    pub fn of_points(points: &[[f32; 3]]) -> Option<Self> {
        let first = *points.first()?;
        let (mut lo, mut hi) = (first, first);
        for p in points {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let center = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])];
        let radius = points.iter().map(|p| length(sub(*p, center))).fold(0.0f32, f32::max).max(1e-3);
        Some(Self { center, radius })
    }
}

/// A pinhole camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Eye position, world units.
    pub eye: [f32; 3],
    /// Point looked at.
    pub target: [f32; 3],
    /// Up hint (need not be orthogonal to the view direction, must not be parallel).
    pub up: [f32; 3],
    /// Vertical field of view, degrees.
    pub fov_y_deg: f32,
    /// Near plane distance (> 0).
    pub near: f32,
    /// Far plane distance (> near).
    pub far: f32,
}

impl Camera {
    /// An orbit camera about `sphere`: azimuth `az_deg` from +Z towards +X,
    /// elevation `el_deg`, at `distance` from the centre (`None`: the framing
    /// distance `r / sin(fov_min / 2) · 1.05`, where `fov_min` is the smaller
    /// of the vertical and horizontal fields of view at `aspect` = width/height,
    /// so the whole sphere is in view with a 5 % margin).
    ///
    /// `near`/`far` are set from `scene_extent` (a sphere holding everything
    /// drawn, the ground plane included) so nothing is clipped.
    pub fn orbit(
        sphere: BoundingSphere,
        az_deg: f32,
        el_deg: f32,
        distance: Option<f32>,
        fov_y_deg: f32,
        aspect: f32,
        scene_extent: BoundingSphere,
    ) -> Self {
        let dist = distance.unwrap_or_else(|| framing_distance(sphere.radius, fov_y_deg, aspect));
        let (sa, ca) = az_deg.to_radians().sin_cos();
        let (se, ce) = el_deg.to_radians().sin_cos();
        let c = sphere.center;
        let eye = [c[0] + dist * sa * ce, c[1] + dist * se, c[2] + dist * ca * ce];
        Self::look_at(eye, c, [0.0, 1.0, 0.0], fov_y_deg, scene_extent)
    }

    /// A look-at camera with near/far planes fitted to `scene_extent`.
    pub fn look_at(eye: [f32; 3], target: [f32; 3], up: [f32; 3], fov_y_deg: f32, scene_extent: BoundingSphere) -> Self {
        let d = length(sub(scene_extent.center, eye));
        let far = (d + scene_extent.radius) * 1.01;
        // Depth32Float keeps ~1e-7 relative precision: near = far·1e-4 leaves
        // ample depth resolution and never clips a scene the eye is outside of.
        let near = (d - scene_extent.radius).max(far * 1e-4);
        Self { eye, target, up, fov_y_deg, near, far }
    }

    /// The default camera: the orbit at [`DEFAULT_AZIMUTH_DEG`],
    /// [`DEFAULT_ELEVATION_DEG`], [`DEFAULT_FOV_Y_DEG`], framing `sphere`.
    pub fn framing(sphere: BoundingSphere, aspect: f32, scene_extent: BoundingSphere) -> Self {
        Self::orbit(sphere, DEFAULT_AZIMUTH_DEG, DEFAULT_ELEVATION_DEG, None, DEFAULT_FOV_Y_DEG, aspect, scene_extent)
    }

    /// Orthonormal camera basis `(right, up, back)`: the camera looks along −back.
    pub fn basis(&self) -> ([f32; 3], [f32; 3], [f32; 3]) {
        let back = normalize(sub(self.eye, self.target));
        let right = normalize(cross(self.up, back));
        let up = cross(back, right);
        (right, up, back)
    }

    /// `view_from_world` (look-at, right-handed).
    pub fn view(&self) -> Mat4 {
        let (r, u, b) = self.basis();
        let e = self.eye;
        [[r[0], u[0], b[0], 0.0], [r[1], u[1], b[1], 0.0], [r[2], u[2], b[2], 0.0], [-dot(r, e), -dot(u, e), -dot(b, e), 1.0]]
    }

    /// `clip_from_view` for `aspect` = width / height (module docs).
    pub fn projection(&self, aspect: f32) -> Mat4 {
        let f = 1.0 / (0.5 * self.fov_y_deg.to_radians()).tan();
        let (n, fa) = (self.near, self.far);
        [[f / aspect, 0.0, 0.0, 0.0], [0.0, f, 0.0, 0.0], [0.0, 0.0, fa / (n - fa), -1.0], [0.0, 0.0, n * fa / (n - fa), 0.0]]
    }

    /// `clip_from_world = projection · view`.
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        mat_mul(&self.projection(aspect), &self.view())
    }

    /// Unit world direction of the ray through continuous pixel coordinates
    /// `(px, py)` of a `width × height` image (pixel centres at `i + 0.5`,
    /// row 0 on top, as the rasteriser samples).
    pub fn ray_direction(&self, px: f32, py: f32, width: u32, height: u32) -> [f32; 3] {
        let (r, u, b) = self.basis();
        let t = (0.5 * self.fov_y_deg.to_radians()).tan();
        let aspect = width as f32 / height as f32;
        let x = (2.0 * px / width as f32 - 1.0) * t * aspect;
        let y = (1.0 - 2.0 * py / height as f32) * t;
        normalize([x * r[0] + y * u[0] - b[0], x * r[1] + y * u[1] - b[1], x * r[2] + y * u[2] - b[2]])
    }
}

/// Distance at which a sphere of radius `r` fills the smaller field of view
/// with a 5 % margin: `1.05 · r / sin(fov_min / 2)`.
pub fn framing_distance(r: f32, fov_y_deg: f32, aspect: f32) -> f32 {
    let half_y = 0.5 * fov_y_deg.to_radians();
    let half_x = (half_y.tan() * aspect).atan();
    1.05 * r / half_y.min(half_x).sin()
}

/// A parsed `--camera` value (syntax in the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CameraSpec {
    /// Orbit about the bounding sphere's centre.
    Orbit {
        /// Azimuth, degrees from +Z towards +X.
        az_deg: f32,
        /// Elevation, degrees.
        el_deg: f32,
        /// Distance from the centre (`None`: framing distance).
        distance: Option<f32>,
        /// Vertical field of view, degrees.
        fov_y_deg: f32,
    },
    /// Explicit look-at.
    LookAt {
        /// Eye.
        eye: [f32; 3],
        /// Target.
        target: [f32; 3],
        /// Up hint.
        up: [f32; 3],
        /// Vertical field of view, degrees.
        fov_y_deg: f32,
    },
}

impl Default for CameraSpec {
    /// The framing orbit ([`Camera::framing`]).
    fn default() -> Self {
        CameraSpec::Orbit { az_deg: DEFAULT_AZIMUTH_DEG, el_deg: DEFAULT_ELEVATION_DEG, distance: None, fov_y_deg: DEFAULT_FOV_Y_DEG }
    }
}

impl CameraSpec {
    /// The camera for an image of `aspect` = width/height, orbiting or
    /// framing `object` (the bounding sphere of the non-ground geometry),
    /// with clip planes fitted to `extent` (everything drawn).
    pub fn camera(&self, object: BoundingSphere, extent: BoundingSphere, aspect: f32) -> Camera {
        match *self {
            CameraSpec::Orbit { az_deg, el_deg, distance, fov_y_deg } => {
                Camera::orbit(object, az_deg, el_deg, distance, fov_y_deg, aspect, extent)
            }
            CameraSpec::LookAt { eye, target, up, fov_y_deg } => Camera::look_at(eye, target, up, fov_y_deg, extent),
        }
    }
}

impl FromStr for CameraSpec {
    type Err = RenderError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = |why: &str| RenderError::BadCamera { spec: s.to_string(), why: why.to_string() };
        let num = |t: &str| -> Result<f32, RenderError> {
            t.trim().parse::<f32>().ok().filter(|v| v.is_finite()).ok_or_else(|| bad(&format!("{t:?} is not a finite number")))
        };
        let vec3 = |t: &str| -> Result<[f32; 3], RenderError> {
            let v = t.split(',').map(num).collect::<Result<Vec<_>, _>>()?;
            <[f32; 3]>::try_from(v).map_err(|_| bad(&format!("{t:?} is not three numbers X,Y,Z")))
        };
        let mut fov = DEFAULT_FOV_Y_DEG;
        let (mut eye, mut target, mut up) = (None, None, [0.0, 1.0, 0.0]);
        let mut orbit = None;
        for part in s.split(':').map(str::trim).filter(|p| !p.is_empty()) {
            match part.split_once('=') {
                Some((k, v)) => match k.trim().to_ascii_lowercase().as_str() {
                    "fov" => fov = num(v)?,
                    "eye" => eye = Some(vec3(v)?),
                    "target" => target = Some(vec3(v)?),
                    "up" => up = vec3(v)?,
                    k => return Err(bad(&format!("unknown key {k:?} (expected eye, target, up, fov)"))),
                },
                None if orbit.is_none() => {
                    let v = part.split(',').map(num).collect::<Result<Vec<_>, _>>()?;
                    orbit = Some(match v[..] {
                        [a, e] => (a, e, None),
                        [a, e, d] if d > 0.0 => (a, e, Some(d)),
                        [_, _, _] => return Err(bad("the orbit distance must be > 0")),
                        _ => return Err(bad("an orbit is AZ,EL or AZ,EL,DIST")),
                    });
                }
                None => return Err(bad(&format!("unexpected {part:?}"))),
            }
        }
        if !(fov > 0.0 && fov < 179.0) {
            return Err(bad("fov must be in (0, 179) degrees"));
        }
        match (orbit, eye, target) {
            (Some((az_deg, el_deg, distance)), None, None) => {
                if el_deg.abs() >= 90.0 {
                    return Err(bad("the elevation must be strictly between -90 and 90 degrees"));
                }
                Ok(CameraSpec::Orbit { az_deg, el_deg, distance, fov_y_deg: fov })
            }
            (None, Some(eye), Some(target)) => {
                let d = sub(target, eye);
                if length(d) == 0.0 {
                    return Err(bad("eye and target coincide"));
                }
                if length(cross(d, up)) <= 1e-6 * length(d) * length(up) {
                    return Err(bad("up is parallel to the view direction"));
                }
                Ok(CameraSpec::LookAt { eye, target, up, fov_y_deg: fov })
            }
            (None, None, None) => {
                Ok(CameraSpec::Orbit { az_deg: DEFAULT_AZIMUTH_DEG, el_deg: DEFAULT_ELEVATION_DEG, distance: None, fov_y_deg: fov })
            }
            (Some(_), _, _) => Err(bad("give either AZ,EL[,DIST] or eye=…:target=…, not both")),
            _ => Err(bad("a look-at camera needs both eye= and target=")),
        }
    }
}

/// `a · b` for column-major 4×4 matrices.
pub fn mat_mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut m = [[0.0f32; 4]; 4];
    for (c, col) in m.iter_mut().enumerate() {
        for (r, v) in col.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    m
}

/// `m · (p, 1)`, the homogeneous result.
pub fn transform_point(m: &Mat4, p: [f32; 3]) -> [f32; 4] {
    let mut out = [0.0f32; 4];
    for (r, o) in out.iter_mut().enumerate() {
        *o = m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit() -> BoundingSphere {
        BoundingSphere { center: [0.0, 0.5, 0.0], radius: 1.0 }
    }

    #[test]
    fn parse_forms() {
        assert_eq!(
            "30,15".parse::<CameraSpec>().unwrap(),
            CameraSpec::Orbit { az_deg: 30.0, el_deg: 15.0, distance: None, fov_y_deg: 40.0 }
        );
        assert_eq!(
            "0, -10, 3.5:fov=30".parse::<CameraSpec>().unwrap(),
            CameraSpec::Orbit { az_deg: 0.0, el_deg: -10.0, distance: Some(3.5), fov_y_deg: 30.0 }
        );
        assert_eq!(
            "eye=0,1,4:target=0,0.5,0".parse::<CameraSpec>().unwrap(),
            CameraSpec::LookAt { eye: [0.0, 1.0, 4.0], target: [0.0, 0.5, 0.0], up: [0.0, 1.0, 0.0], fov_y_deg: 40.0 }
        );
        for bad in ["", "1", "1,2,3,4", "a,b", "0,90", "eye=0,0,1", "eye=0,1,0:target=0,0,0", "0,0:fov=0", "0,0:zoom=2", "0,0,-1"] {
            let r = bad.parse::<CameraSpec>();
            if bad.is_empty() {
                assert!(r.is_ok());
            } else {
                assert!(matches!(r, Err(RenderError::BadCamera { .. })), "{bad:?} gave {r:?}");
            }
        }
    }

    /// The eye of an orbit lies at the stated distance, azimuth and
    /// elevation; az 0 / el 0 looks along −Z.
    #[test]
    fn orbit_geometry() {
        let c = Camera::orbit(unit(), 0.0, 0.0, Some(2.0), 40.0, 1.0, unit());
        assert!((c.eye[2] - 2.0).abs() < 1e-6 && c.eye[0].abs() < 1e-6 && (c.eye[1] - 0.5).abs() < 1e-6);
        let (_, _, back) = c.basis();
        assert!((back[2] - 1.0).abs() < 1e-6);
        let c = Camera::orbit(unit(), 90.0, 30.0, Some(3.0), 40.0, 1.0, unit());
        let d = sub(c.eye, unit().center);
        assert!((length(d) - 3.0).abs() < 1e-5);
        assert!((d[1] / 3.0 - 0.5).abs() < 1e-6, "sin 30° elevation");
        assert!(d[0] > 2.5, "azimuth 90° is +X");
    }

    /// Framing: every point of the bounding sphere projects inside NDC
    /// [-1, 1]² and depth (0, 1), and its silhouette touches the smaller
    /// half-extent to within the 5 % margin.
    #[test]
    fn framing_contains_sphere() {
        for aspect in [0.5f32, 1.0, 16.0 / 9.0] {
            let s = unit();
            let c = Camera::framing(s, aspect, s);
            let m = c.clip_from_world(aspect);
            let mut max_ndc = 0.0f32;
            for k in 0..2000 {
                // Fibonacci points on the sphere
                let z = 1.0 - 2.0 * (k as f32 + 0.5) / 2000.0;
                let phi = k as f32 * 2.399_963;
                let r = (1.0 - z * z).sqrt();
                let p = [s.center[0] + r * phi.cos(), s.center[1] + r * phi.sin(), s.center[2] + z];
                let h = transform_point(&m, p);
                let (x, y, d) = (h[0] / h[3], h[1] / h[3], h[2] / h[3]);
                assert!(x.abs() <= 1.0 && y.abs() <= 1.0 && d > 0.0 && d < 1.0, "{aspect} {p:?} -> {x} {y} {d}");
                max_ndc = max_ndc.max(if aspect >= 1.0 { y.abs() } else { x.abs() });
            }
            assert!(max_ndc > 0.9 && max_ndc < 1.0, "aspect {aspect}: silhouette reaches {max_ndc}");
        }
    }

    /// The ray through a pixel centre projects back onto that pixel centre.
    #[test]
    fn rays_match_projection() {
        let s = unit();
        let c = Camera::orbit(s, 20.0, 10.0, Some(4.0), 35.0, 2.0, s);
        let (w, h) = (64u32, 32u32);
        let m = c.clip_from_world(2.0);
        for (px, py) in [(0.5f32, 0.5f32), (31.5, 16.5), (63.5, 31.5), (10.5, 28.5)] {
            let d = c.ray_direction(px, py, w, h);
            let p = [c.eye[0] + 3.0 * d[0], c.eye[1] + 3.0 * d[1], c.eye[2] + 3.0 * d[2]];
            let q = transform_point(&m, p);
            let (x, y) = ((q[0] / q[3] + 1.0) * 0.5 * w as f32, (1.0 - q[1] / q[3]) * 0.5 * h as f32);
            assert!((x - px).abs() < 1e-3 && (y - py).abs() < 1e-3, "({px},{py}) -> ({x},{y})");
        }
    }
}
