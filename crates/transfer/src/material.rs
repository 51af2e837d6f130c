//! Surface materials of a baked scene: glTF 2.0 metallic-roughness
//! materials (Khronos, glTF 2.0 specification §3.9), their textures, and the
//! per-vertex texture coordinates and material indices that attach them.
//!
//! # The model
//! A [`Material`] is glTF's `pbrMetallicRoughness` with the normal and
//! emissive maps: base colour factor (linear RGBA), metallic and roughness
//! factors, emissive factor (linear RGB), and optional textures sampled at
//! the vertex's `TEXCOORD_0` (glTF UV convention: `(0, 0)` is the first
//! texel of the image, `v` grows downwards). As in glTF, the value used at
//! a surface point is `factor × texture` (§3.9.2):
//! * base colour: `base_color × texture` (the texture is sRGB-encoded,
//!   decoded with IEC 61966-2-1, [`crate::mesh::srgb_to_linear`]);
//! * metallic = `metallic × B`, roughness = `roughness × G` of the
//!   metallic-roughness texture (linear);
//! * normal: the tangent-space normal `(2·RGB/255 − 1)·(scale, scale, 1)`
//!   (linear; MikkTSpace tangents, §3.9.3);
//! * emissive: `emissive × texture` (sRGB-encoded).
//!
//! # Albedo and base colour
//! The scene's per-vertex `albedo` (what the diffuse bake and a per-vertex
//! renderer use) is the material's base colour factor times the vertex
//! colour (`COLOR_0`, PLY/OBJ colours; 1 where absent), glTF's definition
//! of the base colour without the texture. A renderer that shades per pixel
//! multiplies the interpolated albedo by the base-colour texture sample;
//! it must not multiply by [`Material::base_color`] again.
//!
//! # Defaults
//! Meshes without materials (PLY; OBJ without `usemtl`; glTF primitives
//! without `material`) get [`Material::diffuse`]: base colour 0.8 grey
//! (1 when the mesh has vertex colours, so that they show as they are),
//! metallic 0, roughness 1: probelight's diffuse look before materials.
//! (glTF's own default material is metallic 1; a baked diffuse scene is
//! the more useful reading of a file that names none.)

/// Base colour factor of [`Material::diffuse`] on meshes without vertex colours.
pub const DEFAULT_BASE_COLOR: [f32; 3] = [0.8; 3];

/// Most texels of one texture (16384²): a texture declaring more is
/// refused before its pixels are allocated.
pub const MAX_TEXTURE_PIXELS: u64 = 1 << 28;

/// No texture (the code of an absent texture index in the `.prt` file).
pub const NO_TEXTURE: u32 = u32::MAX;

/// A glTF 2.0 metallic-roughness material (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// Name (the file's, or made up: `default`, `ground`).
    pub name: String,
    /// Base colour factor, linear RGBA in `[0, 1]`.
    pub base_color: [f32; 4],
    /// Base colour texture (index into [`Surface::textures`]), sRGB.
    pub base_color_texture: Option<u32>,
    /// Metallic factor in `[0, 1]`.
    pub metallic: f32,
    /// Perceptual roughness factor in `[0, 1]` (glTF's, α = roughness²).
    pub roughness: f32,
    /// Metallic (B) and roughness (G) texture, linear.
    pub metallic_roughness_texture: Option<u32>,
    /// Tangent-space normal map, linear.
    pub normal_texture: Option<u32>,
    /// Scale of the normal map's X and Y (glTF `normalTexture.scale`), finite.
    pub normal_scale: f32,
    /// Emissive factor, linear RGB, `≥ 0` (radiance, in the lighting's units).
    pub emissive: [f32; 3],
    /// Emissive texture, sRGB.
    pub emissive_texture: Option<u32>,
}

impl Material {
    /// probelight's default diffuse material (module docs): base colour
    /// `rgb`, opaque, metallic 0, roughness 1, no textures, no emission.
    pub fn diffuse(name: &str, rgb: [f32; 3]) -> Self {
        Material {
            name: name.into(),
            base_color: [rgb[0], rgb[1], rgb[2], 1.0],
            base_color_texture: None,
            metallic: 0.0,
            roughness: 1.0,
            metallic_roughness_texture: None,
            normal_texture: None,
            normal_scale: 1.0,
            emissive: [0.0; 3],
            emissive_texture: None,
        }
    }

    /// The texture slots, named as in glTF.
    pub fn textures(&self) -> [(&'static str, Option<u32>); 4] {
        [
            ("baseColorTexture", self.base_color_texture),
            ("metallicRoughnessTexture", self.metallic_roughness_texture),
            ("normalTexture", self.normal_texture),
            ("emissiveTexture", self.emissive_texture),
        ]
    }

    /// Mutable texture slots, in the order of [`textures`](Self::textures).
    pub(crate) fn textures_mut(&mut self) -> [&mut Option<u32>; 4] {
        [&mut self.base_color_texture, &mut self.metallic_roughness_texture, &mut self.normal_texture, &mut self.emissive_texture]
    }

    /// Checks the values against their ranges (module docs) and the texture
    /// indices against `textures` textures; the message names the field.
    pub fn check(&self, textures: usize) -> Result<(), MaterialError> {
        let bad = |field: &'static str, value: f32, range: &'static str| MaterialError::OutOfRange {
            material: self.name.clone(),
            field,
            value,
            range,
        };
        let unit = |field: &'static str, v: f32| if (0.0..=1.0).contains(&v) { Ok(()) } else { Err(bad(field, v, "[0, 1]")) };
        for (c, &v) in self.base_color.iter().enumerate() {
            unit(["baseColorFactor red", "baseColorFactor green", "baseColorFactor blue", "baseColorFactor alpha"][c], v)?;
        }
        unit("metallicFactor", self.metallic)?;
        unit("roughnessFactor", self.roughness)?;
        for (c, &v) in self.emissive.iter().enumerate() {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(["emissiveFactor red", "emissiveFactor green", "emissiveFactor blue"][c], v, "[0, ∞)"));
            }
        }
        if !self.normal_scale.is_finite() {
            return Err(bad("normalTexture scale", self.normal_scale, "finite values"));
        }
        for (slot, t) in self.textures() {
            if let Some(t) = t.filter(|&t| t as usize >= textures) {
                return Err(MaterialError::MissingTexture { material: self.name.clone(), slot, index: t, textures });
            }
        }
        Ok(())
    }
}

/// How a texture is sampled: glTF 2.0 sampler codes (the OpenGL enums).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sampler {
    /// Wrap mode along U: 33071 clamp to edge, 33648 mirrored repeat, 10497 repeat.
    pub wrap_s: u32,
    /// Wrap mode along V (same codes).
    pub wrap_t: u32,
    /// Magnification filter: 9728 nearest, 9729 linear, 0 unspecified.
    pub mag_filter: u32,
    /// Minification filter: 9728, 9729, 9984 ..= 9987 (mipmapped), 0 unspecified.
    pub min_filter: u32,
}

impl Default for Sampler {
    /// glTF's default: repeat, filters unspecified.
    fn default() -> Self {
        Sampler { wrap_s: 10497, wrap_t: 10497, mag_filter: 0, min_filter: 0 }
    }
}

impl Sampler {
    /// Whether every code is one glTF 2.0 allows.
    pub fn is_valid(&self) -> bool {
        let wrap = |w: u32| matches!(w, 33071 | 33648 | 10497);
        wrap(self.wrap_s)
            && wrap(self.wrap_t)
            && matches!(self.mag_filter, 0 | 9728 | 9729)
            && matches!(self.min_filter, 0 | 9728 | 9729 | 9984..=9987)
    }
}

/// A texture: RGBA8 texels as stored in the image (no colour conversion:
/// which slot uses it says what they mean, module docs) and a sampler.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    /// Name: the image's file name or glTF name, else `image N`.
    pub name: String,
    /// The texels ([`probelight_probe::io::texture::Rgba8`]: rows top to bottom).
    pub image: probelight_probe::io::texture::Rgba8,
    /// How it is sampled.
    pub sampler: Sampler,
}

/// The materials of a scene (or of one mesh while loading): one material
/// index and one UV per vertex, the materials, their textures.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Surface {
    /// `TEXCOORD_0` per vertex (`[0, 0]` where the mesh has none).
    pub uvs: Vec<[f32; 2]>,
    /// The material of each vertex (index into `materials`). Every triangle's
    /// three corners share it (readers split vertices where a file does not).
    pub vertex_materials: Vec<u32>,
    /// The materials.
    pub materials: Vec<Material>,
    /// The textures the materials refer to.
    pub textures: Vec<Texture>,
}

/// A material value that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MaterialError {
    /// A factor outside its range (or NaN).
    #[error("material \"{material}\": {field} {value} is outside {range}")]
    OutOfRange {
        /// The material.
        material: String,
        /// The glTF field.
        field: &'static str,
        /// The value.
        value: f32,
        /// The allowed range.
        range: &'static str,
    },
    /// A texture index past the textures.
    #[error("material \"{material}\": {slot} refers to texture {index}, but there are {textures} textures")]
    MissingTexture {
        /// The material.
        material: String,
        /// The glTF slot (`baseColorTexture` …).
        slot: &'static str,
        /// The index.
        index: u32,
        /// How many textures there are.
        textures: usize,
    },
    /// Anything else inconsistent (array lengths, indices, texture sizes).
    #[error("{0}")]
    Invalid(String),
}

impl Surface {
    /// Whether every material is probelight's plain diffuse one in all but
    /// its base colour factor ([`Material::diffuse`]: metallic 0, roughness
    /// 1, no base-colour, metallic-roughness or emissive texture, no
    /// emission): what `bake` gives a PLY mesh or a ground plane. Such a
    /// surface looks as its per-vertex albedo already says, so the
    /// renderers' `auto` shading draws it diffuse (normal maps, which no
    /// renderer applies yet, do not count).
    pub fn is_plain_diffuse(&self) -> bool {
        self.materials.iter().all(|m| {
            m.metallic == 0.0
                && m.roughness == 1.0
                && m.base_color_texture.is_none()
                && m.metallic_roughness_texture.is_none()
                && m.emissive_texture.is_none()
                && m.emissive == [0.0; 3]
        })
    }

    /// One material for all `vertices` vertices, no UVs.
    pub fn uniform(vertices: usize, material: Material) -> Self {
        Surface { uvs: vec![[0.0; 2]; vertices], vertex_materials: vec![0; vertices], materials: vec![material], textures: Vec::new() }
    }

    /// Checks every invariant the `.prt` format states for `vertices`
    /// vertices and `triangles` (lengths, indices, finite UVs, material
    /// values, texture sizes and samplers, one material per triangle).
    pub fn check(&self, vertices: usize, triangles: &[[u32; 3]]) -> Result<(), MaterialError> {
        let invalid = |m: String| Err(MaterialError::Invalid(m));
        if self.uvs.len() != vertices || self.vertex_materials.len() != vertices {
            return invalid(format!("{} UVs and {} vertex materials for {vertices} vertices", self.uvs.len(), self.vertex_materials.len()));
        }
        if let Some((v, uv)) = self.uvs.iter().enumerate().find(|(_, uv)| !uv.iter().all(|c| c.is_finite())) {
            return invalid(format!("the UV of vertex {v} is {uv:?} (not finite)"));
        }
        if let Some((v, m)) = self.vertex_materials.iter().enumerate().find(|(_, &m)| m as usize >= self.materials.len()) {
            return invalid(format!("vertex {v} has material {m}, but there are {} materials", self.materials.len()));
        }
        for m in &self.materials {
            m.check(self.textures.len())?;
        }
        for (i, t) in self.textures.iter().enumerate() {
            let (w, h) = (t.image.width as u64, t.image.height as u64);
            if w == 0 || h == 0 || w * h > MAX_TEXTURE_PIXELS || t.image.pixels.len() as u64 != 4 * w * h {
                return invalid(format!("texture {i} \"{}\" is {w}×{h} with {} bytes", t.name, t.image.pixels.len()));
            }
            if !t.sampler.is_valid() {
                return invalid(format!("texture {i} \"{}\" has an invalid sampler {:?}", t.name, t.sampler));
            }
        }
        for (f, t) in triangles.iter().enumerate() {
            let m = t.map(|i| self.vertex_materials.get(i as usize).copied());
            if m[0] != m[1] || m[1] != m[2] {
                return invalid(format!("the corners of triangle {f} have different materials {m:?}"));
            }
        }
        Ok(())
    }

    /// Appends `other` (a later mesh): its material and texture indices
    /// shift past this surface's.
    pub fn append(&mut self, other: &Surface) {
        let (m0, t0) = (self.materials.len() as u32, self.textures.len() as u32);
        self.uvs.extend_from_slice(&other.uvs);
        self.vertex_materials.extend(other.vertex_materials.iter().map(|m| m + m0));
        self.materials.extend(other.materials.iter().cloned().map(|mut m| {
            m.textures_mut().into_iter().for_each(|t| *t = t.map(|t| t + t0));
            m
        }));
        self.textures.extend_from_slice(&other.textures);
    }
}

/// Per-mesh material settings that replace the file's (`bake --base-color
/// --metallic --roughness`): each `Some` sets that factor of every material
/// of the mesh.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MaterialOverride {
    /// Base colour factor, linear RGB (alpha kept).
    pub base_color: Option<[f32; 3]>,
    /// Metallic factor.
    pub metallic: Option<f32>,
    /// Roughness factor.
    pub roughness: Option<f32>,
}

impl MaterialOverride {
    /// Applies the settings to `m`.
    pub fn apply(&self, m: &mut Material) {
        if let Some(c) = self.base_color {
            m.base_color[..3].copy_from_slice(&c);
        }
        if let Some(v) = self.metallic {
            m.metallic = v;
        }
        if let Some(v) = self.roughness {
            m.roughness = v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_values_are_named() {
        let mut m = Material::diffuse("gold", [1.0, 0.8, 0.3]);
        m.check(0).unwrap();
        m.metallic = 1.5;
        assert_eq!(m.check(0).unwrap_err().to_string(), "material \"gold\": metallicFactor 1.5 is outside [0, 1]");
        m.metallic = 1.0;
        m.roughness = f32::NAN;
        assert_eq!(m.check(0).unwrap_err().to_string(), "material \"gold\": roughnessFactor NaN is outside [0, 1]");
        m.roughness = 0.3;
        m.emissive[1] = -1.0;
        assert!(m.check(0).unwrap_err().to_string().contains("emissiveFactor green -1"));
        m.emissive = [0.0; 3];
        m.normal_texture = Some(2);
        assert_eq!(m.check(2).unwrap_err().to_string(), "material \"gold\": normalTexture refers to texture 2, but there are 2 textures");
    }

    #[test]
    fn append_shifts_indices_and_check_sees_mixed_triangles() {
        let tex = Texture {
            name: "t".into(),
            image: probelight_probe::io::texture::Rgba8 { width: 1, height: 1, pixels: vec![1, 2, 3, 4] },
            sampler: Sampler::default(),
        };
        let mut a = Surface::uniform(3, Material::diffuse("a", [0.5; 3]));
        let mut b = Surface::uniform(3, Material::diffuse("b", [0.5; 3]));
        b.materials[0].base_color_texture = Some(0);
        b.textures.push(tex.clone());
        a.textures.push(tex);
        a.materials[0].emissive_texture = Some(0);
        a.append(&b);
        assert_eq!(a.vertex_materials, [0, 0, 0, 1, 1, 1]);
        assert_eq!(a.materials[1].base_color_texture, Some(1));
        a.check(6, &[[0, 1, 2], [3, 4, 5]]).unwrap();
        let e = a.check(6, &[[0, 1, 3]]).unwrap_err();
        assert!(e.to_string().contains("triangle 0 have different materials"), "{e}");
        a.uvs[4] = [f32::INFINITY, 0.0];
        assert!(a.check(6, &[]).unwrap_err().to_string().contains("vertex 4"));
    }
}
