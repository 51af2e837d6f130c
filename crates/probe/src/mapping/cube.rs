//! Cube maps: horizontal and vertical crosses, OpenEXR's vertical strip.

use probelight_sh::linalg::{dot, mul_transpose_vec, mul_vec, try_normalize};

use super::{check_orthonormal, Mapping, MappingError, Mat3};

/// One face of a cube map, named by the axis through its centre.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CubeFace {
    /// +X.
    PosX,
    /// −X.
    NegX,
    /// +Y.
    PosY,
    /// −Y.
    NegY,
    /// +Z.
    PosZ,
    /// −Z.
    NegZ,
}

impl CubeFace {
    /// All faces in the order +X, −X, +Y, −Y, +Z, −Z.
    pub const ALL: [CubeFace; 6] = [Self::PosX, Self::NegX, Self::PosY, Self::NegY, Self::PosZ, Self::NegZ];

    /// The unit vector through the face centre.
    pub fn axis(self) -> [f64; 3] {
        match self {
            Self::PosX => [1.0, 0.0, 0.0],
            Self::NegX => [-1.0, 0.0, 0.0],
            Self::PosY => [0.0, 1.0, 0.0],
            Self::NegY => [0.0, -1.0, 0.0],
            Self::PosZ => [0.0, 0.0, 1.0],
            Self::NegZ => [0.0, 0.0, -1.0],
        }
    }

    fn of_direction(p: [f64; 3]) -> Self {
        let a = p.map(f64::abs);
        if a[0] >= a[1] && a[0] >= a[2] {
            if p[0] >= 0.0 {
                Self::PosX
            } else {
                Self::NegX
            }
        } else if a[1] >= a[2] {
            if p[1] >= 0.0 {
                Self::PosY
            } else {
                Self::NegY
            }
        } else if p[2] >= 0.0 {
            Self::PosZ
        } else {
            Self::NegZ
        }
    }
}

/// How the six faces are arranged in the image and oriented.
///
/// Inside a face, with `s` the column fraction (left → right) and `t` the row
/// fraction (top → bottom) of a point, `sc = 2s − 1`, `tc = 2t − 1`, the
/// direction is `normalize(axis + sc·S + tc·T)` where `(S, T)` is the face's
/// [`face_basis`](CubeLayout::face_basis).
///
/// * Crosses use the OpenGL / RenderMan cube-map convention (OpenGL 4.6
///   spec §8.13, table 8.19: `+X: sc = −r_z, tc = −r_y`; `−X: +r_z, −r_y`;
///   `+Y: +r_x, +r_z`; `−Y: +r_x, −r_z`; `+Z: +r_x, −r_y`; `−Z: −r_x, −r_y`),
///   `t` measured from the top row. That convention is left-handed: seen
///   from inside, the faces are mirror images of the view of a right-handed
///   camera (the usual property of GL cube maps).
///   Horizontal cross (4N × 3N): `+Y` above `+Z`, middle row `−X +Z +X −Z`,
///   `−Y` below `+Z`. Vertical cross (3N × 4N): `+Y`, `−X +Z +X`, `−Y`, and
///   `−Z` at the bottom turned by 180° so that it joins `−Y`'s lower edge.
/// * [`CubeLayout::OpenExrStrip`] (N × 6N): faces stacked top to bottom
///   `+X, −X, +Y, −Y, +Z, −Z` (`exrenvmap` docs, `CubeMapFace` enum). The
///   per-face orientation (not documented outside `ImfEnvmap.cpp`) was pinned
///   empirically against OpenEXR's lat-long with `OrientationCube.exr` /
///   `OrientationLatLong.exr` (test `map_openexr`): `+X: S = +z, T = −y`;
///   `−X: −z, −y`; `+Y: +x, −z`; `−Y: +x, +z`; `+Z: −x, −y`; `−Z: +x, −y`,
///   a right-handed (unmirrored) view from inside. As for its lat-long,
///   OpenEXR puts the centres of the border pixels on the face edges; here
///   the pixel-area convention is kept (≤ half a pixel apart).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CubeLayout {
    /// 4 faces wide, 3 high.
    HorizontalCross,
    /// 3 faces wide, 4 high.
    VerticalCross,
    /// OpenEXR's vertical strip, 1 face wide, 6 high.
    OpenExrStrip,
}

const PX: [f64; 3] = [1.0, 0.0, 0.0];
const NX: [f64; 3] = [-1.0, 0.0, 0.0];
const PY: [f64; 3] = [0.0, 1.0, 0.0];
const NY: [f64; 3] = [0.0, -1.0, 0.0];
const PZ: [f64; 3] = [0.0, 0.0, 1.0];
const NZ: [f64; 3] = [0.0, 0.0, -1.0];

impl CubeLayout {
    /// Image size in faces `(columns, rows)`.
    pub fn grid(self) -> (usize, usize) {
        match self {
            Self::HorizontalCross => (4, 3),
            Self::VerticalCross => (3, 4),
            Self::OpenExrStrip => (1, 6),
        }
    }

    /// The block `(column, row)`, in face units, that holds `face`.
    pub fn face_origin(self, face: CubeFace) -> (usize, usize) {
        use CubeFace::*;
        match (self, face) {
            (Self::OpenExrStrip, f) => (0, CubeFace::ALL.iter().position(|&g| g == f).unwrap_or(0)),
            (_, PosY) => (1, 0),
            (_, NegX) => (0, 1),
            (_, PosZ) => (1, 1),
            (_, PosX) => (2, 1),
            (_, NegY) => (1, 2),
            (Self::HorizontalCross, NegZ) => (3, 1),
            (Self::VerticalCross, NegZ) => (1, 3),
        }
    }

    /// `(S, T)`: the directions in which the column and row fractions grow
    /// on `face` (see the type's docs).
    pub fn face_basis(self, face: CubeFace) -> ([f64; 3], [f64; 3]) {
        use CubeFace::*;
        match self {
            Self::HorizontalCross | Self::VerticalCross => match face {
                PosX => (NZ, NY),
                NegX => (PZ, NY),
                PosY => (PX, PZ),
                NegY => (PX, NZ),
                PosZ => (PX, NY),
                NegZ if self == Self::VerticalCross => (PX, PY),
                NegZ => (NX, NY),
            },
            Self::OpenExrStrip => match face {
                PosX => (PZ, NY),
                NegX => (NZ, NY),
                PosY => (PX, NZ),
                NegY => (PX, PZ),
                PosZ => (NX, NY),
                NegZ => (PX, NY),
            },
        }
    }

    fn face_at(self, col: usize, row: usize) -> Option<CubeFace> {
        CubeFace::ALL.into_iter().find(|&f| self.face_origin(f) == (col, row))
    }

    fn name(self) -> &'static str {
        match self {
            Self::HorizontalCross | Self::VerticalCross => "cube-cross",
            Self::OpenExrStrip => "cube-strip",
        }
    }
}

/// A cube map of face size `N` in one of the [`CubeLayout`]s.
///
/// **Solid angle.** A face point `(a, b) ∈ [−1, 1]²` on the plane at distance
/// 1 has `dω = da db / (1 + a² + b²)^{3/2}`, whose primitive is
/// `F(a, b) = atan(a b / √(a² + b² + 1))` (the solid angle of the rectangle
/// `[0, a] × [0, b]`). A pixel `[a0, a1] × [b0, b1]` has
/// `Ω = F(a1, b1) − F(a0, b1) − F(a1, b0) + F(a0, b0)`; a face is `2π/3`,
/// the cube `4π`. Blank cells of a cross have `Ω = 0` and no direction.
#[derive(Debug, Clone, PartialEq)]
pub struct CubeMap {
    layout: CubeLayout,
    face: usize,
    world_from_probe: Mat3,
}

impl CubeMap {
    /// A cube map of the given layout on a `width × height` image; the size
    /// must be exactly the layout's grid of square faces.
    pub fn new(layout: CubeLayout, width: usize, height: usize, world_from_probe: Mat3) -> Result<Self, MappingError> {
        let (gc, gr) = layout.grid();
        let n = width / gc;
        if n == 0 || width != gc * n || height != gr * n {
            let why = match layout {
                CubeLayout::HorizontalCross => "width:height = 4:3 with square faces (4N x 3N)",
                CubeLayout::VerticalCross => "width:height = 3:4 with square faces (3N x 4N)",
                CubeLayout::OpenExrStrip => "height = 6·width (N x 6N)",
            };
            return Err(MappingError::BadSize { mapping: layout.name(), width, height, why: why.into() });
        }
        check_orthonormal(&world_from_probe)?;
        Ok(Self { layout, face: n, world_from_probe })
    }

    /// A cross, horizontal (4:3) or vertical (3:4) by the image's aspect.
    pub fn cross(width: usize, height: usize, world_from_probe: Mat3) -> Result<Self, MappingError> {
        let layout = if 3 * width >= 4 * height { CubeLayout::HorizontalCross } else { CubeLayout::VerticalCross };
        Self::new(layout, width, height, world_from_probe).map_err(|e| match e {
            MappingError::BadSize { width, height, .. } => MappingError::BadSize {
                mapping: "cube-cross",
                width,
                height,
                why: "width:height = 4:3 (horizontal cross) or 3:4 (vertical cross) with square faces".into(),
            },
            e => e,
        })
    }

    /// The layout.
    pub fn layout(&self) -> CubeLayout {
        self.layout
    }

    /// Face size `N` in pixels.
    pub fn face_size(&self) -> usize {
        self.face
    }

    /// The rotation from the probe frame to the world.
    pub fn world_from_probe(&self) -> Mat3 {
        self.world_from_probe
    }

    /// Probe-frame direction at a point of `face` with column / row
    /// fractions `(s, t) ∈ [0, 1]²`.
    pub fn face_direction(&self, face: CubeFace, s: f64, t: f64) -> [f64; 3] {
        let (sv, tv) = self.layout.face_basis(face);
        let a = face.axis();
        let (sc, tc) = (2.0 * s - 1.0, 2.0 * t - 1.0);
        let v = [0, 1, 2].map(|k| a[k] + sc * sv[k] + tc * tv[k]);
        try_normalize(v).unwrap_or(a)
    }
}

/// `atan(a b / √(a² + b² + 1))`.
#[inline]
fn corner(a: f64, b: f64) -> f64 {
    (a * b / (a * a + b * b + 1.0).sqrt()).atan()
}

impl Mapping for CubeMap {
    fn size(&self) -> (usize, usize) {
        let (gc, gr) = self.layout.grid();
        (gc * self.face, gr * self.face)
    }

    /// Clamped within the face block the point lies in: no tap across a
    /// seam (the neighbouring block is another face, or empty).
    fn bilinear_taps(&self, u: f64, v: f64) -> [super::Tap; 4] {
        let n = self.face;
        let (w, h) = self.size();
        let bi = ((u.max(0.0) as usize) / n).min(w / n - 1);
        let bj = ((v.max(0.0) as usize) / n).min(h / n - 1);
        let (ou, ov) = ((bi * n) as f64, (bj * n) as f64);
        super::bilinear_grid(u - ou, v - ov, (n, n), false).map(|(i, j, w)| (i + bi * n, j + bj * n, w))
    }

    fn direction(&self, u: f64, v: f64) -> Option<[f64; 3]> {
        let (w, h) = self.size();
        if !(0.0..=w as f64).contains(&u) || !(0.0..=h as f64).contains(&v) {
            return None;
        }
        let n = self.face as f64;
        let (gc, gr) = self.layout.grid();
        let col = ((u / n) as usize).min(gc - 1);
        let row = ((v / n) as usize).min(gr - 1);
        let face = self.layout.face_at(col, row)?;
        let (s, t) = (u / n - col as f64, v / n - row as f64);
        Some(mul_vec(&self.world_from_probe, self.face_direction(face, s, t)))
    }

    /// The face is the one of the largest `|component|` (ties go to x, then
    /// y, then z); the point is clamped inside that face's block.
    fn coords(&self, dir: [f64; 3]) -> (f64, f64) {
        let p = mul_transpose_vec(&self.world_from_probe, dir);
        let face = CubeFace::of_direction(p);
        let a = face.axis();
        let major = dot(p, a).max(f64::MIN_POSITIVE);
        let (sv, tv) = self.layout.face_basis(face);
        let n = self.face as f64;
        let inside = |c: f64| (0.5 * (c + 1.0) * n).clamp(0.0, n * (1.0 - 1e-12));
        let (col, row) = self.layout.face_origin(face);
        (col as f64 * n + inside(dot(p, sv) / major), row as f64 * n + inside(dot(p, tv) / major))
    }

    fn solid_angle(&self, i: usize, j: usize) -> f64 {
        let n = self.face;
        if self.layout.face_at(i / n, j / n).is_none() {
            return 0.0;
        }
        let f = |k: usize| 2.0 * (k % n) as f64 / n as f64 - 1.0;
        let (a0, b0) = (f(i), f(j));
        let (a1, b1) = (a0 + 2.0 / n as f64, b0 + 2.0 / n as f64);
        corner(a1, b1) - corner(a0, b1) - corner(a1, b0) + corner(a0, b0)
    }
}
