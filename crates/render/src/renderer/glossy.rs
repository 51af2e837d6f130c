//! The glossy path on the device ([`crate::glossy`] is its CPU
//! specification): [`GlossyBinding`] — the scene's materials and textures,
//! the frame's GGX chain and the DFG table in storage buffers, the
//! per-vertex UV and material index in a second vertex buffer, bind group 1
//! and the `vs_glossy` / `fs_glossy` pipeline (`shaders/glossy.wgsl`).
//!
//! # Why storage buffers, not textures?
//!
//! The CPU samples every table with its own arithmetic — glTF wrap modes
//! and `NEAREST` per texture, no mips, sRGB decoded per texel before the
//! bilinear blend; the chain bilinear inside a face with indices clamped
//! to the face and linear between levels ([`SpecularCube::sample`]); the
//! DFG table bilinear with coordinates clamped to texel centres
//! ([`DfgLut::sample`]). A GPU sampler does none of these exactly (its
//! filter weights are 8-bit fixed point on many devices, a cube sampler
//! filters across seams, a texture array needs one size), so the shader
//! reads texels from storage buffers and repeats the CPU's arithmetic
//! operation for operation, in f32 on every adapter (no f16 rounding, no
//! filterable-format requirement). Textures stay RGBA8 (one `u32` per
//! texel) and are decoded through the CPU's own 256-entry tables (sRGB,
//! `byte / 255`), so a texel decodes bit for bit as on the CPU.
//!
//! The chain's two buffers are laid out as the GPU prefilter's
//! ([`GpuPrefilter`](probelight_gpu::GpuPrefilter): level 0 as `vec4<f32>`
//! texels at the start of its pyramid buffer, levels 1… concatenated in its
//! chain buffer), so [`Renderer::set_glossy_gpu_chain`](crate::Renderer::set_glossy_gpu_chain)
//! binds those buffers themselves: no read-back, no copy.
//!
//! # Limits
//!
//! All textures together, with the materials and the two decoding tables,
//! must fit one storage-buffer binding
//! (`max_storage_buffer_binding_size`, at least 128 MiB: 33 million
//! texels); a surface beyond it is refused with [`RenderError::TooLarge`]
//! and changes nothing. The number of textures is bounded only by that
//! size. The chain needs at most 16 levels (faces up to 32768); the
//! fragment stage binds 5 storage buffers (the lighting and 4 here), an
//! adapter with fewer is refused with [`RenderError::TooLarge`] at the
//! first [`set_materials`](crate::Renderer::set_materials).

use std::sync::Arc;

use bytemuck::{Pod, Zeroable};
use probelight_lighting::prefilter::dfg::DfgLut;
use probelight_lighting::prefilter::SpecularCube;
use probelight_transfer::Surface;
use wgpu::util::DeviceExt;

use super::buffers::uniform_buffer;
use crate::glossy::GlossyLighting;
use crate::RenderError;

/// Words per material record in the surface buffer (`MATERIAL_WORDS`).
const MATERIAL_WORDS: usize = 8;
/// Words per texture descriptor (`TEXTURE_WORDS`).
const TEXTURE_WORDS: usize = 8;
/// "No texture" in a material record (`NO_TEXTURE`).
const NO_TEXTURE: u32 = u32::MAX;
/// The most GGX levels [`GlossyUniform::level_offset`] holds.
pub const MAX_CHAIN_LEVELS: usize = 16;
/// Storage buffers the glossy fragment stage binds (the lighting + 4).
const FRAGMENT_STORAGE_BUFFERS: u32 = 5;

/// `#[repr(C)]` mirror of WGSL `struct GlossyParams` (96 bytes; layout
/// checked against naga's reflection in the tests).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct GlossyUniform {
    /// First word of the material records.
    pub material_start: u32,
    /// First word of the texture descriptors.
    pub texture_start: u32,
    /// DFG texels per side.
    pub dfg_size: u32,
    /// GGX levels.
    pub levels: u32,
    /// Face size of level 0.
    pub face: u32,
    /// Padding.
    pub pad: [u32; 3],
    /// Texel offset of level `ℓ ≥ 1` in the levels-1… buffer, `[ℓ / 4][ℓ % 4]`.
    pub level_offset: [[u32; 4]; 4],
}

/// The second vertex buffer's element (locations 3, 4).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct VertexMaterial {
    uv: [f32; 2],
    material: u32,
}

/// A surface packed for the shader: the words of binding 1 (module docs
/// of `glossy.wgsl`) and the per-vertex data.
struct PackedSurface {
    words: Vec<u32>,
    material_start: u32,
    texture_start: u32,
    vertices: Vec<VertexMaterial>,
}

/// Packs `surface` (already checked against the scene) for a device whose
/// storage bindings hold `max_bytes`.
fn pack_surface(surface: &Surface, max_bytes: u64) -> Result<PackedSurface, RenderError> {
    let material_start = 512usize;
    let texture_start = material_start + MATERIAL_WORDS * surface.materials.len();
    let texel_start = texture_start + TEXTURE_WORDS * surface.textures.len();
    let texels: u64 = surface.textures.iter().map(|t| u64::from(t.image.width) * u64::from(t.image.height)).sum();
    let total = texel_start as u64 + texels;
    if 4 * total > max_bytes || total > u64::from(u32::MAX) {
        return Err(RenderError::TooLarge(format!(
            "{} textures of {texels} texels in all: {} MB with the materials, beyond the device's storage-buffer binding of {} MB",
            surface.textures.len(),
            4 * total / 1_000_000,
            max_bytes / 1_000_000
        )));
    }
    let mut words = Vec::with_capacity(total as usize);
    words.extend(crate::glossy::srgb_table().iter().map(|x| x.to_bits()));
    words.extend((0..256u32).map(|i| (i as f32 / 255.0).to_bits()));
    let tex = |t: Option<u32>| t.unwrap_or(NO_TEXTURE);
    for m in &surface.materials {
        words.extend([m.metallic, m.roughness, m.emissive[0], m.emissive[1], m.emissive[2]].map(f32::to_bits));
        words.extend([tex(m.base_color_texture), tex(m.metallic_roughness_texture), tex(m.emissive_texture)]);
    }
    let mut start = texel_start as u32;
    for t in &surface.textures {
        let s = t.sampler;
        words.extend([start, t.image.width, t.image.height, s.wrap_s, s.wrap_t, u32::from(s.mag_filter == 9728), 0, 0]);
        start += t.image.width * t.image.height;
    }
    for t in &surface.textures {
        words.extend(t.image.pixels.chunks_exact(4).map(|p| u32::from_le_bytes([p[0], p[1], p[2], p[3]])));
    }
    debug_assert_eq!(words.len() as u64, total);
    let vertices = surface.uvs.iter().zip(&surface.vertex_materials).map(|(&uv, &material)| VertexMaterial { uv, material }).collect();
    Ok(PackedSurface { words, material_start: material_start as u32, texture_start: texture_start as u32, vertices })
}

/// The surface on the device.
struct SurfaceBuffers {
    words: wgpu::Buffer,
    vertices: wgpu::Buffer,
    material_start: u32,
    texture_start: u32,
}

/// The chain and the DFG table on the device.
struct ChainBuffers {
    level0: wgpu::Buffer,
    rest: wgpu::Buffer,
    /// `level0` and `rest` are a [`GpuPrefilter`](probelight_gpu::GpuPrefilter)'s
    /// (never written here), not the renderer's own.
    external: bool,
    dfg: wgpu::Buffer,
    face: usize,
    levels: usize,
    dfg_size: usize,
    /// The table last written to `dfg` (not written again while unchanged).
    dfg_source: Arc<DfgLut>,
    /// The chain last written to `level0` and `rest` (`None` for an
    /// external chain): a frame whose chain the lighting stage reused (the
    /// change detector's same `Arc`) is not uploaded again.
    cube_source: Option<Arc<SpecularCube>>,
}

/// The face size and level count of `cube`, checked: every level `ℓ` of
/// face `n / 2^ℓ` with `6·face²` texels, at most [`MAX_CHAIN_LEVELS`].
fn chain_shape(cube: &SpecularCube) -> Result<(usize, usize), RenderError> {
    let levels = cube.levels.len();
    let face = cube.levels.first().map_or(0, |l| l.face);
    let bad = |why: String| Err(RenderError::BadOption(format!("GGX chain: {why}")));
    if levels == 0 || levels > MAX_CHAIN_LEVELS || face == 0 {
        return bad(format!("{levels} levels of face {face} (1 ..= {MAX_CHAIN_LEVELS} levels, face >= 1)"));
    }
    for (l, c) in cube.levels.iter().enumerate() {
        if c.face != face >> l || c.face == 0 || c.texels.len() != 6 * c.face * c.face {
            return bad(format!("level {l} has face {} and {} texels, expected face {}", c.face, c.texels.len(), face >> l));
        }
    }
    Ok((face, levels))
}

/// Texel offsets of levels `1…` in the levels-1… buffer and its length.
fn level_offsets(face: usize, levels: usize) -> ([[u32; 4]; 4], usize) {
    let mut out = [[0u32; 4]; 4];
    let mut off = 0usize;
    for l in 1..levels {
        out[l / 4][l % 4] = off as u32;
        off += 6 * (face >> l) * (face >> l);
    }
    (out, off)
}

/// Bind group 1 and the glossy pipeline (module docs).
pub(super) struct GlossyBinding {
    layout: wgpu::BindGroupLayout,
    /// Built by the first [`set_surface`](Self::set_surface).
    pipeline: Option<wgpu::RenderPipeline>,
    params: GlossyUniform,
    params_buf: wgpu::Buffer,
    surface: Option<SurfaceBuffers>,
    chain: Option<ChainBuffers>,
    /// Over `surface` and `chain` when both are set.
    bind_group: Option<wgpu::BindGroup>,
    /// Level 0 as `vec4` texels (reused per frame).
    scratch: Vec<[f32; 4]>,
}

fn storage_buffer(device: &wgpu::Device, label: &str, contents: &[u8]) -> wgpu::Buffer {
    // a binding must not be empty
    let contents: &[u8] = if contents.is_empty() { &[0; 16] } else { contents };
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
    })
}

fn to_vec4(texels: &[[f32; 3]], out: &mut Vec<[f32; 4]>) {
    out.clear();
    out.extend(texels.iter().map(|t| [t[0], t[1], t[2], 0.0]));
}

impl GlossyBinding {
    /// The layout of group 1 and the uniform; no surface, no chain.
    pub fn new(device: &wgpu::Device) -> Self {
        let storage = |binding| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only: true },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let uniform = wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Buffer { ty: wgpu::BufferBindingType::Uniform, has_dynamic_offset: false, min_binding_size: None },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("glossy"),
            entries: &[uniform, storage(1), storage(2), storage(3), storage(4)],
        });
        let params_buf = uniform_buffer(device, "glossy params", std::mem::size_of::<GlossyUniform>());
        GlossyBinding {
            layout,
            pipeline: None,
            params: GlossyUniform::zeroed(),
            params_buf,
            surface: None,
            chain: None,
            bind_group: None,
            scratch: Vec::new(),
        }
    }

    /// The layout of group 1.
    pub fn layout(&self) -> &wgpu::BindGroupLayout {
        &self.layout
    }

    /// Whether the pipeline is built.
    pub fn has_pipeline(&self) -> bool {
        self.pipeline.is_some()
    }

    /// Sets the pipeline (built by the renderer inside an error scope).
    pub fn set_pipeline(&mut self, pipeline: wgpu::RenderPipeline) {
        self.pipeline = Some(pipeline);
    }

    /// Checks that the device can run the glossy fragment stage.
    pub fn check_device(device: &wgpu::Device) -> Result<(), RenderError> {
        let n = device.limits().max_storage_buffers_per_shader_stage;
        if n < FRAGMENT_STORAGE_BUFFERS {
            return Err(RenderError::TooLarge(format!(
                "the glossy path binds {FRAGMENT_STORAGE_BUFFERS} storage buffers in the fragment stage; the device allows {n}"
            )));
        }
        Ok(())
    }

    /// Packs and uploads `surface` (checked against the scene by the
    /// caller); on an error nothing changes.
    pub fn set_surface(&mut self, device: &wgpu::Device, surface: &Surface) -> Result<(), RenderError> {
        let max = device.limits().max_storage_buffer_binding_size.min(device.limits().max_buffer_size);
        let p = pack_surface(surface, max)?;
        let words = storage_buffer(device, "glossy surface", bytemuck::cast_slice(&p.words));
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("glossy vertices"),
            contents: bytemuck::cast_slice(&p.vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        self.surface = Some(SurfaceBuffers { words, vertices, material_start: p.material_start, texture_start: p.texture_start });
        self.rebind(device);
        Ok(())
    }

    /// Drops the surface (the diffuse shading).
    pub fn clear_surface(&mut self) {
        self.surface = None;
        self.bind_group = None;
    }

    /// Uploads the chain and the DFG table, into the buffers held when
    /// their sizes match (no allocation per frame; the DFG table only
    /// when it is another table); `None` drops them. A malformed chain is
    /// refused and changes nothing.
    pub fn set_lighting(
        &mut self,
        (device, queue): (&wgpu::Device, &wgpu::Queue),
        lighting: Option<&GlossyLighting>,
    ) -> Result<(), RenderError> {
        let Some(lighting) = lighting else {
            self.chain = None;
            self.bind_group = None;
            return Ok(());
        };
        let (face, levels) = chain_shape(&lighting.cube)?;
        let dfg = &lighting.dfg;
        let dfg_size = dfg.size();
        if dfg_size < 2 || dfg.data().len() != dfg_size * dfg_size {
            return Err(RenderError::BadOption(format!("DFG table of size {dfg_size} with {} texels", dfg.data().len())));
        }
        let (offsets, rest_len) = level_offsets(face, levels);
        let rest_texels = || lighting.cube.levels[1..].iter().flat_map(|c| c.texels.iter().map(|t| [t[0], t[1], t[2], 0.0]));
        match &mut self.chain {
            Some(c) if c.face == face && c.levels == levels && !c.external => {
                if !c.cube_source.as_ref().is_some_and(|held| Arc::ptr_eq(held, &lighting.cube)) {
                    to_vec4(&lighting.cube.levels[0].texels, &mut self.scratch);
                    queue.write_buffer(&c.level0, 0, bytemuck::cast_slice(&self.scratch));
                    if rest_len > 0 {
                        self.scratch.clear();
                        self.scratch.extend(rest_texels());
                        queue.write_buffer(&c.rest, 0, bytemuck::cast_slice(&self.scratch));
                    }
                    c.cube_source = Some(Arc::clone(&lighting.cube));
                }
                if !Arc::ptr_eq(&c.dfg_source, dfg) {
                    if c.dfg_size == dfg_size {
                        queue.write_buffer(&c.dfg, 0, bytemuck::cast_slice(dfg.data()));
                    } else {
                        c.dfg = storage_buffer(device, "glossy DFG", bytemuck::cast_slice(dfg.data()));
                        c.dfg_size = dfg_size;
                        self.bind_group = None;
                    }
                    c.dfg_source = Arc::clone(dfg);
                }
            }
            _ => {
                to_vec4(&lighting.cube.levels[0].texels, &mut self.scratch);
                let level0 = storage_buffer(device, "glossy chain level 0", bytemuck::cast_slice(&self.scratch));
                self.scratch.clear();
                self.scratch.extend(rest_texels());
                let rest = storage_buffer(device, "glossy chain levels 1…", bytemuck::cast_slice(&self.scratch));
                let (dfg_buf, _) = self.dfg_buffer((device, queue), dfg);
                self.chain = Some(ChainBuffers {
                    level0,
                    rest,
                    external: false,
                    dfg: dfg_buf,
                    face,
                    levels,
                    dfg_size,
                    dfg_source: Arc::clone(dfg),
                    cube_source: Some(Arc::clone(&lighting.cube)),
                });
                self.bind_group = None;
            }
        }
        self.params.face = face as u32;
        self.params.levels = levels as u32;
        self.params.dfg_size = dfg_size as u32;
        self.params.level_offset = offsets;
        if self.bind_group.is_none() {
            self.rebind(device);
        }
        Ok(())
    }

    /// The DFG buffer for `dfg`: the one held when it holds this table, or
    /// it rewritten when the size matches, else a new one (`true`: a new
    /// buffer, the bind group must be rebuilt).
    fn dfg_buffer(&self, (device, queue): (&wgpu::Device, &wgpu::Queue), dfg: &Arc<DfgLut>) -> (wgpu::Buffer, bool) {
        match &self.chain {
            Some(c) if Arc::ptr_eq(&c.dfg_source, dfg) => (c.dfg.clone(), false),
            Some(c) if c.dfg_size == dfg.size() => {
                queue.write_buffer(&c.dfg, 0, bytemuck::cast_slice(dfg.data()));
                (c.dfg.clone(), false)
            }
            _ => (storage_buffer(device, "glossy DFG", bytemuck::cast_slice(dfg.data())), true),
        }
    }

    /// Binds a GGX chain already on the device: `level0` holds level 0 of
    /// face `face` as `vec4<f32>` texels from offset 0, `rest` levels
    /// `1 … levels − 1` concatenated (a
    /// [`GpuPrefilter`](probelight_gpu::GpuPrefilter)'s pyramid and chain
    /// buffers); the DFG table is uploaded as by
    /// [`set_lighting`](Self::set_lighting). Buffers too small for the
    /// shape, or without `STORAGE` usage, are refused and change nothing.
    pub fn set_external_chain(
        &mut self,
        gpu: (&wgpu::Device, &wgpu::Queue),
        (level0, rest): (&wgpu::Buffer, &wgpu::Buffer),
        (face, levels): (usize, usize),
        dfg: &Arc<DfgLut>,
    ) -> Result<(), RenderError> {
        if levels == 0 || levels > MAX_CHAIN_LEVELS || face == 0 || (face >> (levels - 1)) == 0 {
            return Err(RenderError::BadOption(format!("GGX chain: {levels} levels of face {face}")));
        }
        let dfg_size = dfg.size();
        if dfg_size < 2 || dfg.data().len() != dfg_size * dfg_size {
            return Err(RenderError::BadOption(format!("DFG table of size {dfg_size} with {} texels", dfg.data().len())));
        }
        let (offsets, rest_len) = level_offsets(face, levels);
        let texel = std::mem::size_of::<[f32; 4]>() as u64;
        for (what, b, texels) in [("level 0", level0, 6 * face * face), ("levels 1…", rest, rest_len)] {
            if !b.usage().contains(wgpu::BufferUsages::STORAGE) || b.size() < texel * texels as u64 {
                return Err(RenderError::BadOption(format!(
                    "GGX chain {what}: a buffer of {} bytes ({:?}) for {texels} vec4 texels",
                    b.size(),
                    b.usage()
                )));
            }
        }
        let (dfg_buf, new_dfg) = self.dfg_buffer(gpu, dfg);
        let same = self.chain.as_ref().is_some_and(|c| c.external && c.level0 == *level0 && c.rest == *rest);
        self.chain = Some(ChainBuffers {
            level0: level0.clone(),
            rest: rest.clone(),
            external: true,
            dfg: dfg_buf,
            face,
            levels,
            dfg_size,
            dfg_source: Arc::clone(dfg),
            cube_source: None,
        });
        self.params.face = face as u32;
        self.params.levels = levels as u32;
        self.params.dfg_size = dfg_size as u32;
        self.params.level_offset = offsets;
        if new_dfg || !same || self.bind_group.is_none() {
            self.rebind(gpu.0);
        }
        Ok(())
    }

    /// Whether both the surface and the chain are set.
    pub fn active(&self) -> bool {
        self.bind_group.is_some() && self.pipeline.is_some()
    }

    /// Rebuilds the bind group over the surface and the chain (none
    /// unless both are set).
    fn rebind(&mut self, device: &wgpu::Device) {
        self.bind_group = match (&self.surface, &self.chain) {
            (Some(s), Some(c)) => {
                self.params.material_start = s.material_start;
                self.params.texture_start = s.texture_start;
                let buffers = [&self.params_buf, &s.words, &c.level0, &c.rest, &c.dfg];
                let entries: Vec<wgpu::BindGroupEntry> = buffers
                    .iter()
                    .enumerate()
                    .map(|(i, b)| wgpu::BindGroupEntry { binding: i as u32, resource: b.as_entire_binding() })
                    .collect();
                Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("glossy"),
                    layout: &self.layout,
                    entries: &entries,
                }))
            }
            _ => None,
        };
    }

    /// Before a draw: writes the uniform and returns what the pass binds
    /// (pipeline, group 1, the second vertex buffer), `None` when the
    /// glossy path is off.
    pub fn prepare(&self, queue: &wgpu::Queue) -> Option<(&wgpu::RenderPipeline, &wgpu::BindGroup, &wgpu::Buffer)> {
        let (pipeline, bind_group, surface) = (self.pipeline.as_ref()?, self.bind_group.as_ref()?, self.surface.as_ref()?);
        queue.write_buffer(&self.params_buf, 0, bytemuck::bytes_of(&self.params));
        Some((pipeline, bind_group, &surface.vertices))
    }
}

/// The second vertex buffer's layout (locations 3, 4).
pub(super) fn vertex_layout(attributes: &[wgpu::VertexAttribute]) -> wgpu::VertexBufferLayout<'_> {
    wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<VertexMaterial>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use probelight_probe::io::texture::Rgba8;
    use probelight_transfer::material::{Material, Sampler, Texture};

    fn surface(textures: &[(u32, u32)]) -> Surface {
        let textures = textures
            .iter()
            .map(|&(w, h)| Texture {
                name: "t".into(),
                image: Rgba8 { width: w, height: h, pixels: (0..w * h * 4).map(|k| (k % 251) as u8).collect() },
                sampler: Sampler { mag_filter: 9728, ..Sampler::default() },
            })
            .collect();
        let m = Material { base_color_texture: Some(0), emissive: [0.5, 0.25, 2.0], ..Material::diffuse("m", [1.0; 3]) };
        Surface { uvs: vec![[0.25, 0.5]; 3], vertex_materials: vec![0; 3], materials: vec![m], textures }
    }

    /// The packed words are what `glossy.wgsl` reads: the CPU's decoding
    /// tables bit for bit, the material record, the descriptors with
    /// consecutive texel starts, the texels as little-endian RGBA8.
    #[test]
    fn packing_is_the_shaders_layout() {
        let s = surface(&[(3, 2), (1, 1)]);
        let p = pack_surface(&s, u64::MAX).unwrap();
        let srgb = crate::glossy::srgb_table();
        assert!((0..256).all(|i| p.words[i] == srgb[i].to_bits() && p.words[256 + i] == (i as f32 / 255.0).to_bits()));
        let m = p.material_start as usize;
        assert_eq!(
            &p.words[m..m + 8],
            &[0.0f32.to_bits(), 1.0f32.to_bits(), 0.5f32.to_bits(), 0.25f32.to_bits(), 2.0f32.to_bits(), 0, NO_TEXTURE, NO_TEXTURE]
        );
        let t = p.texture_start as usize;
        let first = t + 2 * TEXTURE_WORDS;
        assert_eq!(&p.words[t..t + 6], &[first as u32, 3, 2, 10497, 10497, 1]);
        assert_eq!(&p.words[t + 8..t + 11], &[first as u32 + 6, 1, 1]);
        assert_eq!(p.words[first + 1], u32::from_le_bytes([4, 5, 6, 7]));
        assert_eq!(p.words.len(), first + 7);
        assert_eq!(p.vertices.len(), 3);
    }

    /// Textures beyond one storage binding are refused with `TooLarge`.
    #[test]
    fn textures_beyond_the_binding_are_too_large() {
        let s = surface(&[(64, 64), (64, 64)]);
        let words = 512 + 8 + 16 + 2 * 64 * 64;
        assert!(pack_surface(&s, 4 * words as u64).is_ok());
        assert!(matches!(pack_surface(&s, 4 * words as u64 - 4), Err(RenderError::TooLarge(_))));
    }

    /// The level offsets of a 16² chain of 5 levels: 0, 6·8², +6·4², +6·2².
    #[test]
    fn level_offsets_concatenate_the_levels() {
        let (o, len) = level_offsets(16, 5);
        assert_eq!((o[0][1], o[0][2], o[0][3], o[1][0]), (0, 384, 480, 504));
        assert_eq!(len, 510);
    }
}
