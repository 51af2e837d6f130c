//! The display pass: the renderer's linear target, exposed, tone-mapped and
//! encoded into the window's surface (`shaders/display.wgsl`).

use bytemuck::{Pod, Zeroable};
use probelight_render::ToneCurve;

/// The WGSL of the display pass.
pub const DISPLAY_WGSL: &str = include_str!("../shaders/display.wgsl");

/// `#[repr(C)]` mirror of WGSL `struct Display` (48 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct DisplayUniform {
    /// `2^EV`.
    pub scale: f32,
    /// 0 clamp, 1 filmic.
    pub curve: u32,
    /// 1: sRGB-encode in the shader (non-sRGB surface).
    pub encode: u32,
    /// 1: checkerboard behind transparent pixels.
    pub checker: u32,
    /// Render target size, texels.
    pub target_size: [f32; 2],
    /// Viewport origin, surface pixels.
    pub viewport_origin: [f32; 2],
    /// Viewport size, surface pixels.
    pub viewport_size: [f32; 2],
    /// Padding.
    pub pad: [f32; 2],
}

impl DisplayUniform {
    /// The uniform for exposure `ev` stops and `curve`.
    pub fn new(ev: f32, curve: ToneCurve, encode: bool, checker: bool) -> Self {
        DisplayUniform {
            scale: ev.exp2(),
            curve: matches!(curve, ToneCurve::Filmic) as u32,
            encode: encode as u32,
            checker: checker as u32,
            ..Zeroable::zeroed()
        }
    }
}

pub struct DisplayPass {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    uniform: wgpu::Buffer,
    bind: Option<(wgpu::BindGroup, wgpu::Texture)>,
}

impl DisplayPass {
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("display.wgsl"),
            source: wgpu::ShaderSource::Wgsl(DISPLAY_WGSL.into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("display"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: false },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
            ],
        });
        let pl = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("display"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("display"),
            layout: Some(&pl),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: Default::default(),
            depth_stencil: None,
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState { format, blend: None, write_mask: wgpu::ColorWrites::ALL })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("display uniform"),
            size: std::mem::size_of::<DisplayUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        DisplayPass { pipeline, layout, uniform, bind: None }
    }

    /// Records the pass into `view` (cleared), showing `target` in the
    /// viewport given in `u`.
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        enc: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        target: &wgpu::Texture,
        mut u: DisplayUniform,
    ) {
        u.target_size = [target.width() as f32, target.height() as f32];
        queue.write_buffer(&self.uniform, 0, bytemuck::bytes_of(&u));
        let stale = self.bind.as_ref().is_none_or(|(_, t)| t != target);
        if stale {
            let tv = target.create_view(&Default::default());
            let bg = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("display"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: self.uniform.as_entire_binding() },
                    wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::TextureView(&tv) },
                ],
            });
            self.bind = Some((bg, target.clone()));
        }
        let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("display"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::BLACK), store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind.as_ref().expect("bound above").0, &[]);
        pass.draw(0..3, 0..1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shader validates, and `DisplayUniform` matches naga's layout.
    #[test]
    fn display_shader_validates_and_uniform_layout_matches() {
        let expected = [
            ("scale", std::mem::offset_of!(DisplayUniform, scale)),
            ("curve", std::mem::offset_of!(DisplayUniform, curve)),
            ("encode", std::mem::offset_of!(DisplayUniform, encode)),
            ("checker", std::mem::offset_of!(DisplayUniform, checker)),
            ("target_size", std::mem::offset_of!(DisplayUniform, target_size)),
            ("viewport_origin", std::mem::offset_of!(DisplayUniform, viewport_origin)),
            ("viewport_size", std::mem::offset_of!(DisplayUniform, viewport_size)),
        ];
        probelight_gpu::assert_struct_layout(DISPLAY_WGSL, "Display", std::mem::size_of::<DisplayUniform>(), &expected);
    }

    /// The shader's constants are the CPU tone curve's (Narkowicz fit, sRGB OETF).
    #[test]
    fn shader_uses_the_cpu_tone_curve_constants() {
        for c in ["2.51 * y + 0.03", "2.43 * y + 0.59) + 0.14", "12.92 * x", "1.055 * pow(x, vec3<f32>(1.0 / 2.4)) - 0.055", "0.0031308"] {
            assert!(DISPLAY_WGSL.contains(c), "{c}");
        }
        assert!((probelight_render::tonemap::aces_filmic(1.0) - 2.54 / 3.16).abs() < 1e-6);
    }
}
