//! Device errors become typed [`GpuError`]s, never a panic (wgpu's default
//! uncaptured-error handler panics), on every available backend; adapter
//! facts and format capabilities of each context.

use probelight_gpu::{GpuContext, GpuError, GpuProjector, ProjectorConfig};
use probelight_probe::mapping::{MappingKind, MappingSpec};

/// A fragment shader writing `vec4<f32>` into `format`: valid for float
/// formats the adapter can render to, a validation error otherwise.
fn color_pipeline(ctx: &GpuContext, format: wgpu::TextureFormat) -> Result<wgpu::RenderPipeline, GpuError> {
    ctx.scoped(&format!("a test pipeline into {format:?}"), || {
        let module = ctx.device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("test colour"),
            source: wgpu::ShaderSource::Wgsl(
                "@vertex fn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> { return vec4<f32>(f32(i), 0.0, 0.0, 1.0); }\n\
                 @fragment fn fs() -> @location(0) vec4<f32> { return vec4<f32>(1.0); }"
                    .into(),
            ),
        });
        Ok(ctx.device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("test colour"),
            layout: None,
            vertex: wgpu::VertexState { module: &module, entry_point: Some("vs"), compilation_options: Default::default(), buffers: &[] },
            primitive: Default::default(),
            depth_stencil: None,
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState { format, blend: None, write_mask: wgpu::ColorWrites::ALL })],
            }),
            multiview_mask: None,
            cache: None,
        }))
    })
}

/// Invalid WGSL and a pipeline into an integer target (a float output into
/// `Rgba32Uint`: invalid on every backend) come back as
/// `GpuError::Validation` naming what was built, and the context stays
/// usable: a projector built right after works.
#[test]
fn validation_errors_are_typed_errors() {
    for ctx in probelight_gpu::test_contexts() {
        let bad = ctx.scoped("a deliberately invalid shader", || {
            Ok::<_, GpuError>(ctx.device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("invalid"),
                source: wgpu::ShaderSource::Wgsl("fn main( { this is not WGSL".into()),
            }))
        });
        match bad {
            Err(GpuError::Validation { what, message }) => {
                assert_eq!(what, "a deliberately invalid shader");
                assert!(!message.is_empty() && !message.contains('\n'), "one line: {message:?}");
            }
            other => panic!("{}: expected a validation error, got {other:?}", ctx.describe()),
        }
        let e = color_pipeline(&ctx, wgpu::TextureFormat::Rgba32Uint).unwrap_err();
        assert!(matches!(e, GpuError::Validation { .. }), "{e}");
        assert!(e.to_string().contains("Rgba32Uint"), "{e}");
        // still usable
        ctx.check().unwrap();
        let spec = MappingSpec::new(MappingKind::Equirect);
        let mut p = GpuProjector::new(&ctx, ProjectorConfig::new(spec, 16, 8, 2)).unwrap();
        let img = probelight_probe::HdrImage { width: 16, height: 8, pixels: vec![[1.0; 3]; 128].into() };
        let l00 = p.project(&ctx, &img).unwrap().coeffs()[0][0];
        assert!((l00 - 2.0 * std::f64::consts::PI.sqrt()).abs() < 1e-4, "{l00}");
    }
}

/// An error outside any scope goes to the context's handler (wgpu's own
/// would panic): the next check returns it once, typed.
#[test]
fn uncaptured_errors_are_recorded_not_panics() {
    for ctx in probelight_gpu::test_contexts() {
        // MAP_READ with STORAGE is invalid without MAPPABLE_PRIMARY_BUFFERS
        let _b = ctx.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("invalid usage"),
            size: 16,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::STORAGE,
            mapped_at_creation: false,
        });
        let e = ctx.wait_idle().unwrap_err();
        assert!(matches!(&e, GpuError::Validation { what, .. } if what.contains("outside a checked scope")), "{e}");
        ctx.check().expect("taken by the first check");
    }
}

/// A lost device (here destroyed on purpose) is `GpuError::DeviceLost`
/// from then on: in waits and in constructors.
#[test]
fn a_lost_device_is_a_typed_error() {
    for ctx in probelight_gpu::test_contexts() {
        ctx.device.destroy();
        let _ = ctx.device.poll(wgpu::PollType::Poll);
        let e = ctx.check().unwrap_err();
        assert!(matches!(e, GpuError::DeviceLost { .. }), "{}: {e}", ctx.describe());
        let spec = MappingSpec::new(MappingKind::Equirect);
        let e = GpuProjector::new(&ctx, ProjectorConfig::new(spec, 16, 8, 2)).unwrap_err();
        assert!(matches!(e, GpuError::DeviceLost { .. }), "{e}");
        assert!(matches!(ctx.wait_idle(), Err(GpuError::DeviceLost { .. })));
    }
}

/// Adapter facts and the chosen formats are consistent with what the device
/// accepts: each chosen format creates its texture without a validation
/// error, and where `Rgba32Float` is not the colour target (llvmpipe
/// through GL) a pipeline into it is the validation error that used to be
/// the renderer's panic.
#[test]
fn adapter_facts_and_formats() {
    for ctx in probelight_gpu::test_contexts() {
        let d = ctx.describe();
        eprintln!("{d}\n  {}", ctx.caps.describe());
        assert!(d.starts_with(ctx.name()) && d.contains(&format!("{:?}", ctx.backend())), "{d}");
        let lower = ctx.name().to_lowercase();
        if lower.contains("llvmpipe") || lower.contains("lavapipe") {
            assert!(ctx.is_software(), "{d}");
            assert!(d.contains("software"), "{d}");
        }
        assert_eq!(ctx.is_software(), ctx.device_type() == wgpu::DeviceType::Cpu);
        let target = ctx.caps.require_color_target().unwrap();
        color_pipeline(&ctx, target).unwrap();
        if target != wgpu::TextureFormat::Rgba32Float {
            let e = color_pipeline(&ctx, wgpu::TextureFormat::Rgba32Float).unwrap_err();
            assert!(matches!(e, GpuError::Validation { .. }), "{e}");
        }
        if ctx.backend() == wgpu::Backend::Vulkan {
            assert_eq!(target, wgpu::TextureFormat::Rgba32Float, "{d}: a Vulkan device renders to Rgba32Float (WebGPU guarantees it)");
        }
        let usages = [
            (ctx.caps.require_storage_target().unwrap(), wgpu::TextureUsages::STORAGE_BINDING | wgpu::TextureUsages::TEXTURE_BINDING),
            (ctx.caps.require_sampled(false).unwrap(), wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST),
            (ctx.caps.require_sampled(true).unwrap(), wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST),
        ];
        for (format, usage) in usages {
            ctx.scoped("a texture in a chosen format", || {
                Ok::<_, GpuError>(probelight_gpu::texture_2d(&ctx.device, "t", (4, 4), format, usage))
            })
            .unwrap();
        }
    }
}

/// No adapter: the typed error says what was searched and what to install.
#[cfg(target_os = "linux")]
#[test]
fn no_adapter_is_a_typed_error_with_advice() {
    // DX12 does not exist on Linux
    match GpuContext::new_headless_with(wgpu::Backends::DX12) {
        Err(e @ GpuError::NoAdapter { .. }) => {
            let m = e.to_string();
            assert!(m.contains("DX12") && m.contains("mesa-vulkan-drivers") && m.contains("CPU path"), "{m}");
        }
        other => panic!("expected NoAdapter, got {other:?}"),
    }
}
