//! The headless wgpu device every GPU stage shares.

use crate::GpuError;

/// A wgpu adapter, device and queue without a window.
///
/// One context is shared by all GPU stages (projection, rendering): a frame
/// uploaded by the projector is bound by the renderer on the same device,
/// so it crosses the bus once.
///
/// The backend follows `WGPU_BACKEND` (`vulkan`, `gl`, `metal`, `dx12`;
/// wgpu's default set when unset) and the adapter `WGPU_ADAPTER_NAME` /
/// `WGPU_POWER_PREF` (wgpu's own variables). On a machine without a GPU
/// the software Vulkan driver lavapipe (Debian/Ubuntu package
/// `mesa-vulkan-drivers`) provides an adapter; llvmpipe through GL
/// (`WGPU_BACKEND=gl`) also works for compute but lacks float32 filtering.
#[derive(Debug)]
pub struct GpuContext {
    /// The adapter the device was created on.
    pub adapter: wgpu::Adapter,
    /// The logical device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// Name, backend, driver of the adapter.
    pub info: wgpu::AdapterInfo,
}

impl GpuContext {
    /// Creates a headless context on the first adapter wgpu finds
    /// (high-performance preference, `WGPU_*` environment honoured, software
    /// adapters allowed), requesting the adapter's own limits and, where
    /// available, timestamp queries (used by the benchmark).
    pub fn new_headless() -> Result<Self, GpuError> {
        pollster::block_on(Self::new_headless_async())
    }

    /// Async form of [`GpuContext::new_headless`].
    pub async fn new_headless_async() -> Result<Self, GpuError> {
        ensure_runtime_dir();
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let power_preference =
            wgpu::PowerPreference::from_env().unwrap_or(wgpu::PowerPreference::HighPerformance);
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                power_preference,
                force_fallback_adapter: false,
                compatible_surface: None,
                ..Default::default()
            })
            .await
            .map_err(|e| GpuError::NoAdapter {
                backend: std::env::var("WGPU_BACKEND").unwrap_or_else(|_| "<unset: all>".into()),
                reason: e.to_string(),
            })?;
        let info = adapter.get_info();
        let wanted = wgpu::Features::TIMESTAMP_QUERY | wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS;
        let required_features = adapter.features() & wanted;
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("probelight"),
                required_features,
                required_limits: adapter.limits(),
                ..Default::default()
            })
            .await
            .map_err(|e| GpuError::RequestDevice { adapter: info.name.clone(), reason: e.to_string() })?;
        Ok(Self { adapter, device, queue, info })
    }

    /// Whether the device records GPU timestamps (`TIMESTAMP_QUERY`).
    pub fn has_timestamps(&self) -> bool {
        self.device.features().contains(wgpu::Features::TIMESTAMP_QUERY)
    }

    /// One line describing the adapter: `name (backend, driver driver_info, type)`.
    pub fn describe(&self) -> String {
        let i = &self.info;
        format!("{} ({:?}, {} {}, {:?})", i.name, i.backend, i.driver, i.driver_info, i.device_type)
    }

    /// Copies a whole buffer (usage must include `COPY_SRC`) to the CPU:
    /// a staging copy, one submit, and a blocking map. For tests, the
    /// benchmark and the once-per-frame coefficient readback (small).
    pub fn read_buffer(&self, buffer: &wgpu::Buffer) -> Result<Vec<u8>, GpuError> {
        let size = buffer.size();
        let staging = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("probelight readback"),
            size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut enc = self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("readback") });
        enc.copy_buffer_to_buffer(buffer, 0, &staging, 0, size);
        self.queue.submit([enc.finish()]);
        self.map_read(&staging)
    }

    /// Maps a `MAP_READ` buffer, waits, and returns its bytes (the buffer is
    /// unmapped again).
    pub fn map_read(&self, staging: &wgpu::Buffer) -> Result<Vec<u8>, GpuError> {
        let (tx, rx) = std::sync::mpsc::channel();
        staging.map_async(wgpu::MapMode::Read, .., move |r| {
            let _ = tx.send(r);
        });
        self.wait_idle()?;
        rx.recv()
            .map_err(|e| GpuError::Device(format!("buffer map callback dropped: {e}")))?
            .map_err(|e| GpuError::Device(format!("buffer map failed: {e}")))?;
        let bytes = staging
            .get_mapped_range(..)
            .map_err(|e| GpuError::Device(format!("mapped range: {e}")))?
            .to_vec();
        staging.unmap();
        Ok(bytes)
    }

    /// Blocks until all submitted work has finished.
    pub fn wait_idle(&self) -> Result<(), GpuError> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| GpuError::Device(e.to_string()))
    }
}

/// A context for tests and benchmarks: `None` (after printing why) when this
/// machine has no adapter, but a **panic** when the environment variable
/// `CI` is `true` or `1`, so that CI (which installs lavapipe) can never
/// pass by skipping the GPU tests.
///
/// Enabled by the `test-util` feature.
#[cfg(feature = "test-util")]
pub fn test_context() -> Option<GpuContext> {
    let ci = matches!(std::env::var("CI").as_deref(), Ok("true") | Ok("1"));
    match GpuContext::new_headless() {
        Ok(c) => Some(c),
        Err(e) if ci => panic!("CI=true but no GPU adapter: {e}"),
        Err(e) => {
            eprintln!("skipping GPU test: {e}");
            None
        }
    }
}

/// Mesa's Vulkan drivers (lavapipe included) print "XDG_RUNTIME_DIR is
/// invalid or not set" on every start when the variable is missing, as in
/// containers and CI. A headless process needs no session directory, so
/// point it at a private (mode 700) temporary one, once, before any driver
/// is loaded. [`GpuContext::new_headless`] calls it; a windowed application
/// that creates its own `wgpu::Instance` calls it first.
pub fn ensure_runtime_dir() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let valid = std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|d| std::path::Path::new(&d).is_dir());
        if valid {
            return;
        }
        // one per user, reused by later runs (not one per process)
        let user = std::env::var("USER").unwrap_or_else(|_| "user".into());
        let dir = std::env::temp_dir().join(format!("probelight-runtime-{user}"));
        #[cfg(unix)]
        let made = {
            use std::os::unix::fs::DirBuilderExt;
            std::fs::DirBuilder::new().recursive(true).mode(0o700).create(&dir).is_ok()
        };
        #[cfg(not(unix))]
        let made = std::fs::create_dir_all(&dir).is_ok();
        if made {
            // Called once, before wgpu loads any driver thread of ours.
            std::env::set_var("XDG_RUNTIME_DIR", &dir);
        }
    });
}
