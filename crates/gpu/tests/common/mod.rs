//! Shared helpers of the GPU tests.
#![allow(dead_code)]

use probelight_gpu::GpuContext;
use wgpu::util::DeviceExt;

/// A storage buffer initialised with `data`, readable back.
pub fn storage<T: bytemuck::Pod>(ctx: &GpuContext, data: &[T]) -> wgpu::Buffer {
    // zero-sized bindings are invalid: keep at least 16 bytes
    let mut bytes = bytemuck::cast_slice::<T, u8>(data).to_vec();
    bytes.resize(bytes.len().max(16), 0);
    ctx.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: None,
        contents: &bytes,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST,
    })
}

/// A uniform buffer holding `bytes`.
pub fn uniform(ctx: &GpuContext, bytes: &[u8]) -> wgpu::Buffer {
    ctx.device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: None, contents: bytes, usage: wgpu::BufferUsages::UNIFORM })
}

/// Runs entry point `main` of `source` once over `invocations` threads of a
/// 64-wide workgroup (2-D dispatch above 65535 groups), binding `buffers`
/// to group 0 in order.
pub fn run_compute(ctx: &GpuContext, source: &str, buffers: &[&wgpu::Buffer], invocations: usize) {
    let module = ctx
        .device
        .create_shader_module(wgpu::ShaderModuleDescriptor { label: Some("test kernel"), source: wgpu::ShaderSource::Wgsl(source.into()) });
    let pipeline = ctx.device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("test kernel"),
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    });
    let entries: Vec<_> =
        buffers.iter().enumerate().map(|(i, b)| wgpu::BindGroupEntry { binding: i as u32, resource: b.as_entire_binding() }).collect();
    let bind = ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &pipeline.get_bind_group_layout(0),
        entries: &entries,
    });
    let mut enc = ctx.device.create_command_encoder(&Default::default());
    {
        let mut pass = enc.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind, &[]);
        let groups = invocations.div_ceil(64) as u32;
        pass.dispatch_workgroups(groups.min(1024), groups.div_ceil(1024), 1);
    }
    ctx.queue.submit([enc.finish()]);
    ctx.wait_idle().expect("GPU work failed");
}

/// Reads a buffer back as `T`s.
pub fn read<T: bytemuck::Pod>(ctx: &GpuContext, b: &wgpu::Buffer, n: usize) -> Vec<T> {
    let bytes = ctx.read_buffer(b).expect("readback");
    bytemuck::cast_slice::<u8, T>(&bytes)[..n].to_vec()
}

/// Deterministic test inputs: [`probelight_sh::SplitMix64`].
pub type Rng = probelight_sh::SplitMix64;

/// `n` points of a Fibonacci spiral on the unit sphere.
pub fn fibonacci_sphere(n: usize) -> Vec<[f64; 3]> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|k| {
            let z = 1.0 - 2.0 * (k as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let phi = golden * k as f64;
            [r * phi.cos(), r * phi.sin(), z]
        })
        .collect()
}

/// Reads an `Rgba32Float` or `Rgba16Float` texture back as RGB rows (top
/// to bottom), converted to f32 (exactly).
pub fn read_rgba_texture(ctx: &GpuContext, tex: &wgpu::Texture) -> Vec<[f32; 3]> {
    let (w, h) = (tex.width() as usize, tex.height() as usize);
    let texel = probelight_gpu::caps::bytes_per_texel(tex.format()).expect("a float texture") as usize;
    let row = (w * texel).next_multiple_of(256);
    let buf = ctx.device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: (row * h) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut enc = ctx.device.create_command_encoder(&Default::default());
    enc.copy_texture_to_buffer(
        tex.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buf,
            layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(row as u32), rows_per_image: Some(h as u32) },
        },
        tex.size(),
    );
    ctx.queue.submit([enc.finish()]);
    let bytes = ctx.map_read(&buf).expect("texture readback");
    let mut out = Vec::with_capacity(w * h);
    let mut rgba = vec![[0.0f32; 4]; w];
    for j in 0..h {
        probelight_gpu::caps::decode_rgba_f32(tex.format(), &bytes[j * row..], &mut rgba).expect("decodable");
        out.extend(rgba.iter().map(|p| [p[0], p[1], p[2]]));
    }
    out
}

/// A random HDR image: uniform radiance in [0, 2) per channel plus a few
/// bright texels up to 200 (a small "sun").
pub fn random_image(w: usize, h: usize, seed: u64) -> probelight_probe::HdrImage {
    let mut rng = Rng::new(seed);
    let mut img = probelight_probe::HdrImage::new(w, h);
    for p in &mut img.pixels {
        *p = [0, 1, 2].map(|_| (2.0 * rng.next_f64()) as f32);
    }
    for _ in 0..(w * h / 500).max(1) {
        let k = (rng.next_f64() * (w * h) as f64) as usize;
        img.pixels[k] = [200.0, 150.0, 100.0];
    }
    img
}
