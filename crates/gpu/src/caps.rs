//! What the adapter can do with each texture format, and the formats the
//! GPU stages choose from it: [`Capabilities`], built once per
//! [`GpuContext`](crate::GpuContext).
//!
//! # Why formats are chosen, not assumed
//!
//! WebGPU guarantees little for 32-bit float textures: `Rgba32Float` is
//! neither filterable (without the `float32-filterable` feature) nor
//! blendable, and a *downlevel* adapter may not render to it at all. The
//! one that matters here is llvmpipe through GL (`WGPU_BACKEND=gl`, and what
//! wgpu picks on a machine without `mesa-vulkan-drivers`): it has no
//! `Rgba32Float` colour attachment (GL's `EXT_color_buffer_float` is missing),
//! no float32 filtering and no f16 arithmetic in shaders. lavapipe (Vulkan)
//! has all three. Each use below therefore names the usages and features it
//! needs and takes the first format of a preference list that has them, on
//! the features that the *device* validates against
//! ([`effective_format_features`]).
//!
//! | use | needs | preference | why the fallback is acceptable |
//! |---|---|---|---|
//! | renderer HDR colour target ([`Capabilities::color_target`]) | `RENDER_ATTACHMENT \| COPY_SRC \| TEXTURE_BINDING` (no blending: the renderer draws with `blend: None`) | `Rgba32Float`, `Rgba16Float` | linear radiance to 11 significant bits (relative error < 2⁻¹⁰ ≈ 9.8e-4, one ulp: a GPU may truncate; finite up to 65504): below one 8-bit display step after tone mapping, and EXR output is commonly f16 anyway |
//! | downsampled frame of the projector ([`Capabilities::storage_target`]) | `STORAGE_BINDING` write-only `\| TEXTURE_BINDING \| COPY_SRC` | `Rgba32Float`, `Rgba16Float` | the projection then sums f16-rounded texels: error < 2⁻¹⁰ of each texel, < 2⁻¹⁰·Σ\|L Y Ω\| in a coefficient |
//! | sampled HDR images: the projector's f32 frame upload, the renderer's probe and plate ([`Capabilities::sampled_f32`]) | `TEXTURE_BINDING \| COPY_DST \| COPY_SRC`, read with `textureLoad` (never filtered: the mapping's bilinear taps are computed in the shader, so float32 filtering is not needed) | `Rgba32Float`, `Rgba16Float` | as above, and it is exactly what [`UploadFormat::F16`](crate::UploadFormat::F16) does by choice |
//! | f16 frame upload ([`Capabilities::sampled_f16`]) | the same usages on `Rgba16Float` | `Rgba16Float`, `Rgba32Float` | an f32 texture holds every f16 value exactly: only bus traffic is lost |
//!
//! No shader uses f16 arithmetic (`enable f16;`): f16 textures are read as
//! f32 by `textureLoad`, so the `shader-f16` feature is reported
//! ([`Capabilities::shader_f16`]) but never required.

use wgpu::{TextureFormat as Tf, TextureFormatFeatureFlags as Ff, TextureUsages as Tu};

use crate::GpuError;

/// One texture use: the usages and feature flags it needs, and its
/// formats in order of preference.
#[derive(Debug, Clone, Copy)]
struct Use {
    usages: Tu,
    flags: Ff,
    preference: &'static [Tf],
}

const COLOR_TARGET: Use = Use {
    usages: Tu::RENDER_ATTACHMENT.union(Tu::COPY_SRC).union(Tu::TEXTURE_BINDING),
    flags: Ff::empty(),
    preference: &[Tf::Rgba32Float, Tf::Rgba16Float],
};
const STORAGE_TARGET: Use = Use {
    usages: Tu::STORAGE_BINDING.union(Tu::TEXTURE_BINDING).union(Tu::COPY_SRC),
    flags: Ff::STORAGE_WRITE_ONLY,
    preference: &[Tf::Rgba32Float, Tf::Rgba16Float],
};
const SAMPLED_F32: Use = Use {
    usages: Tu::TEXTURE_BINDING.union(Tu::COPY_DST).union(Tu::COPY_SRC),
    flags: Ff::empty(),
    preference: &[Tf::Rgba32Float, Tf::Rgba16Float],
};
const SAMPLED_F16: Use = Use { preference: &[Tf::Rgba16Float, Tf::Rgba32Float], ..SAMPLED_F32 };

/// The texture formats the GPU stages use on one device (module docs), and
/// the facts behind them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Capabilities {
    /// The renderer's linear HDR colour target (`None`: no float format is
    /// renderable).
    pub color_target: Option<Tf>,
    /// The projector's downsampled frame (write-only storage).
    pub storage_target: Option<Tf>,
    /// Sampled HDR images uploaded as f32 (projector frames, renderer probe
    /// and plate).
    pub sampled_f32: Option<Tf>,
    /// Sampled HDR images uploaded as f16.
    pub sampled_f16: Option<Tf>,
    /// Whether `Rgba32Float` can be filtered (reported; nothing filters).
    pub float32_filterable: bool,
    /// Whether shaders may use f16 arithmetic (reported; nothing does).
    pub shader_f16: bool,
}

impl Capabilities {
    /// The capabilities of `device` (created from `adapter`).
    pub fn new(adapter: &wgpu::Adapter, device: &wgpu::Device) -> Self {
        Self::from_lookup(|f| effective_format_features(adapter, device, f), device.features())
    }

    /// The capabilities given the format features a device validates
    /// against (`features(format)`) and its enabled features; the selection
    /// logic of [`Capabilities::new`], separate so that it can be tested
    /// without an adapter.
    pub fn from_lookup(features: impl Fn(Tf) -> wgpu::TextureFormatFeatures, device_features: wgpu::Features) -> Self {
        let pick = |u: Use| {
            u.preference.iter().copied().find(|&f| {
                let ff = features(f);
                ff.allowed_usages.contains(u.usages) && ff.flags.contains(u.flags)
            })
        };
        Self {
            color_target: pick(COLOR_TARGET),
            storage_target: pick(STORAGE_TARGET),
            sampled_f32: pick(SAMPLED_F32),
            sampled_f16: pick(SAMPLED_F16),
            float32_filterable: features(Tf::Rgba32Float).flags.contains(Ff::FILTERABLE),
            shader_f16: device_features.contains(wgpu::Features::SHADER_F16),
        }
    }

    /// [`color_target`](Self::color_target), or the typed error naming what
    /// is missing.
    pub fn require_color_target(&self) -> Result<Tf, GpuError> {
        self.color_target.ok_or_else(|| unsupported("an HDR colour render target", COLOR_TARGET))
    }

    /// [`storage_target`](Self::storage_target), or the typed error.
    pub fn require_storage_target(&self) -> Result<Tf, GpuError> {
        self.storage_target.ok_or_else(|| unsupported("a float storage texture (downsampling)", STORAGE_TARGET))
    }

    /// [`sampled_f32`](Self::sampled_f32) (`f16 = false`) or
    /// [`sampled_f16`](Self::sampled_f16), or the typed error.
    pub fn require_sampled(&self, f16: bool) -> Result<Tf, GpuError> {
        let (f, u) = if f16 { (self.sampled_f16, SAMPLED_F16) } else { (self.sampled_f32, SAMPLED_F32) };
        f.ok_or_else(|| unsupported("a sampled float texture", u))
    }

    /// One line for logs: `target Rgba16Float, storage Rgba32Float, ...`.
    pub fn describe(&self) -> String {
        let f = |f: Option<Tf>| f.map_or("none".to_string(), |f| format!("{f:?}"));
        format!(
            "colour target {}, storage {}, f32 images {}, f16 images {}, float32 filtering {}, shader f16 {}",
            f(self.color_target),
            f(self.storage_target),
            f(self.sampled_f32),
            f(self.sampled_f16),
            yes(self.float32_filterable),
            yes(self.shader_f16)
        )
    }
}

fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

fn unsupported(what: &str, u: Use) -> GpuError {
    GpuError::Unsupported {
        what: what.to_string(),
        needs: format!("one of {:?} with usages {:?} and {:?}", u.preference, u.usages, u.flags),
    }
}

/// The features of `format` that `device` validates against: the adapter's
/// own ([`wgpu::Adapter::get_texture_format_features`]) where the device
/// has `TEXTURE_ADAPTER_SPECIFIC_FORMAT_FEATURES` or the adapter is
/// downlevel (no `WEBGPU_TEXTURE_FORMAT_SUPPORT`: GL), else WebGPU's
/// guaranteed set. This is wgpu-core's `Device::describe_format_features`
/// (wgpu-core 30, `device/resource.rs`): a format is usable here exactly
/// when pipeline and texture creation will accept it.
pub fn effective_format_features(adapter: &wgpu::Adapter, device: &wgpu::Device, format: Tf) -> wgpu::TextureFormatFeatures {
    let empty = wgpu::TextureFormatFeatures { allowed_usages: Tu::empty(), flags: Ff::empty() };
    if !device.features().contains(format.required_features()) {
        return empty;
    }
    let adapter_specific = device.features().contains(wgpu::Features::TEXTURE_ADAPTER_SPECIFIC_FORMAT_FEATURES)
        || !adapter.get_downlevel_capabilities().flags.contains(wgpu::DownlevelFlags::WEBGPU_TEXTURE_FORMAT_SUPPORT);
    if adapter_specific {
        adapter.get_texture_format_features(format)
    } else {
        format.guaranteed_format_features(device.features())
    }
}

/// Bytes per texel of the float formats chosen here (`Rgba32Float` 16,
/// `Rgba16Float` 8).
pub fn bytes_per_texel(format: Tf) -> Result<u32, GpuError> {
    match format {
        Tf::Rgba32Float => Ok(16),
        Tf::Rgba16Float => Ok(8),
        f => Err(GpuError::Unsupported { what: format!("reading texels of {f:?}"), needs: "Rgba32Float or Rgba16Float".into() }),
    }
}

/// Decodes one row of `format` texels (`Rgba32Float` or `Rgba16Float`,
/// tightly packed) into RGBA f32: exact, since every f16 value is an f32
/// value. `out.len()` texels are read.
pub fn decode_rgba_f32(format: Tf, bytes: &[u8], out: &mut [[f32; 4]]) -> Result<(), GpuError> {
    let n = out.len() * bytes_per_texel(format)? as usize;
    let bytes = &bytes[..n];
    match format {
        Tf::Rgba32Float => {
            // the mapped range may not be 4-byte aligned for a cast: copy bytewise
            bytemuck::cast_slice_mut::<[f32; 4], u8>(out).copy_from_slice(bytes);
        }
        _ => {
            for (o, t) in out.iter_mut().zip(bytes.chunks_exact(8)) {
                *o = [0, 1, 2, 3].map(|c| half::f16::from_le_bytes([t[2 * c], t[2 * c + 1]]).to_f32());
            }
        }
    }
    Ok(())
}

/// Bound on the relative error of storing a value in `format` on the GPU:
/// one unit in the last place of its `p` significant bits, `2^(1-p)`:
/// `2⁻¹⁰` for f16 (11 bits), `2⁻²³` for f32. Not half of it: the Vulkan and
/// OpenGL specifications let a conversion to a narrower float round to
/// nearest *or toward zero*, and llvmpipe truncates (1.5·(1 − 1e-7)
/// stored as f16 reads back as 1.5 − 2⁻¹⁰). For values in the normal range
/// (f16: ≥ 2⁻¹⁴ ≈ 6.1e-5; below it the absolute error is < 2⁻²⁴).
pub fn unit_roundoff(format: Tf) -> f32 {
    match format {
        Tf::Rgba16Float => 2f32.powi(-10),
        _ => 2f32.powi(-23),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(entries: &[(Tf, Tu, Ff)]) -> impl Fn(Tf) -> wgpu::TextureFormatFeatures + '_ {
        move |f| {
            let (u, fl) = entries.iter().find(|e| e.0 == f).map_or((Tu::empty(), Ff::empty()), |e| (e.1, e.2));
            wgpu::TextureFormatFeatures { allowed_usages: u, flags: fl }
        }
    }

    /// WebGPU's guaranteed features (a full Vulkan device such as lavapipe
    /// without adapter-specific features) give f32 everywhere.
    #[test]
    fn guaranteed_webgpu_features_choose_f32() {
        let c = Capabilities::from_lookup(|f| f.guaranteed_format_features(wgpu::Features::empty()), wgpu::Features::empty());
        assert_eq!(c.color_target, Some(Tf::Rgba32Float));
        assert_eq!(c.storage_target, Some(Tf::Rgba32Float));
        assert_eq!(c.sampled_f32, Some(Tf::Rgba32Float));
        assert_eq!(c.sampled_f16, Some(Tf::Rgba16Float));
        assert!(!c.float32_filterable && !c.shader_f16);
    }

    /// llvmpipe through GL as wgpu-hal's GLES adapter reports it without
    /// `EXT_color_buffer_float` (wgpu-hal 30, `gles/adapter.rs`: Rgba32Float
    /// is `unfilterable | storage`, Rgba16Float adds `half_float_renderable`):
    /// the colour target falls back to Rgba16Float, the rest stays f32.
    #[test]
    fn gl_without_float_color_buffer_falls_back_to_f16_target() {
        let copy = Tu::COPY_SRC | Tu::COPY_DST;
        let unfilterable = Tu::TEXTURE_BINDING | copy;
        let storage = Tu::STORAGE_BINDING;
        let entries = [
            (Tf::Rgba32Float, unfilterable | storage, Ff::STORAGE_WRITE_ONLY | Ff::STORAGE_READ_WRITE),
            (Tf::Rgba16Float, unfilterable | storage | Tu::RENDER_ATTACHMENT, Ff::FILTERABLE | Ff::BLENDABLE | Ff::STORAGE_WRITE_ONLY),
        ];
        let c = Capabilities::from_lookup(table(&entries), wgpu::Features::empty());
        assert_eq!(c.color_target, Some(Tf::Rgba16Float));
        assert_eq!(c.storage_target, Some(Tf::Rgba32Float));
        assert_eq!(c.sampled_f32, Some(Tf::Rgba32Float));
        assert_eq!(c.sampled_f16, Some(Tf::Rgba16Float));
        assert!(!c.float32_filterable);
        // only f16 storage: the downsampled frame is f16 too
        let entries = [(Tf::Rgba16Float, unfilterable | storage, Ff::STORAGE_WRITE_ONLY)];
        let c = Capabilities::from_lookup(table(&entries), wgpu::Features::SHADER_F16);
        assert_eq!(c.storage_target, Some(Tf::Rgba16Float));
        assert_eq!(c.sampled_f32, Some(Tf::Rgba16Float));
        assert_eq!(c.color_target, None);
        assert!(c.shader_f16);
        assert!(matches!(c.require_color_target(), Err(GpuError::Unsupported { .. })));
        assert!(c.describe().contains("colour target none"), "{}", c.describe());
    }

    /// f16 texels decode exactly (values at the f16 edges), f32 bit for bit.
    #[test]
    fn texel_decoding() {
        let v = [1.0f32, -2.5, 65504.0, 6.0e-8];
        let h: Vec<u8> = v.iter().flat_map(|&x| half::f16::from_f32(x).to_le_bytes()).collect();
        let mut out = [[0.0f32; 4]];
        decode_rgba_f32(Tf::Rgba16Float, &h, &mut out).unwrap();
        assert_eq!(out[0], v.map(|x| half::f16::from_f32(x).to_f32()));
        assert_eq!(out[0][..3], v[..3]);
        let f: Vec<u8> = v.iter().flat_map(|x| x.to_le_bytes()).collect();
        decode_rgba_f32(Tf::Rgba32Float, &f, &mut out).unwrap();
        assert_eq!(out[0], v);
        assert!(decode_rgba_f32(Tf::Rgba8Unorm, &f, &mut out).is_err());
        assert_eq!(unit_roundoff(Tf::Rgba16Float), 1.0 / 1024.0);
    }
}
