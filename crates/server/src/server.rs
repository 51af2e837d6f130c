//! [`Server`]: binds the socket, starts the publisher, serves until told
//! to stop.

use std::future::Future;
use std::net::SocketAddr;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use bytes::Bytes;
use probelight_gpu::GpuContext;
use probelight_probe::source::FrameSource;
use probelight_sh::convention::{Convention, Kind};
use probelight_transfer::export::{gltf_bytes, GltfContainer};
use probelight_transfer::PrtScene;
use tokio::sync::watch;

use crate::config::{Limits, ServerConfig};
use crate::metrics::Metrics;
use crate::probe_image::ProbeImage;
use crate::protocol::{Bounds, Description, ProbeInfo, TransferInfo, VERSION};
use crate::publisher::{PipelineState, PublishedFrame, Publisher, PublisherConfig};
use crate::ServerError;

/// What the server serves: the baked scene, the probe source, the GPU (if any).
#[derive(Debug)]
pub struct ServerParts {
    /// The baked scene (`/scene.glb`, bounds and transfer in the description).
    pub scene: PrtScene,
    /// The probe frames (moved to the publisher thread).
    pub source: FrameSource,
    /// An open GPU context for the projection (`None`: CPU).
    pub gpu: Option<Arc<GpuContext>>,
}

/// A place among `max_clients`, released on drop.
#[derive(Debug)]
pub struct ClientSlot(Arc<AtomicUsize>);

impl ClientSlot {
    /// Takes a place if fewer than `max` are taken.
    pub fn acquire(count: &Arc<AtomicUsize>, max: usize) -> Option<ClientSlot> {
        count.fetch_update(Ordering::AcqRel, Ordering::Acquire, |n| (n < max).then_some(n + 1)).ok().map(|_| ClientSlot(count.clone()))
    }
}

impl Drop for ClientSlot {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::AcqRel);
    }
}

/// The state shared by the handlers and client tasks.
#[derive(Debug)]
pub struct AppState {
    /// The token, if required.
    pub token: Option<String>,
    /// Extra allowed origins.
    pub allowed_origins: Vec<String>,
    /// Limits.
    pub limits: Limits,
    /// The published default.
    pub default_convention: Convention,
    /// The published default.
    pub default_kind: Kind,
    /// The description (`/scene.json`, hello).
    pub description: Description,
    /// `/scene.json` bytes.
    pub description_json: Bytes,
    /// `/scene.glb` bytes.
    pub glb: Bytes,
    /// The latest frame.
    pub frames: watch::Receiver<Option<Arc<PublishedFrame>>>,
    /// The latest probe image.
    pub probe: watch::Receiver<Option<Arc<ProbeImage>>>,
    /// The pipeline's state.
    pub pipeline: Arc<std::sync::Mutex<PipelineState>>,
    /// Counters.
    pub metrics: Arc<Metrics>,
    /// Client places taken.
    pub clients: Arc<AtomicUsize>,
    /// Becomes `true` at shutdown.
    pub shutdown: watch::Receiver<bool>,
}

/// A bound server (module docs of the crate).
#[derive(Debug)]
pub struct Server {
    listener: tokio::net::TcpListener,
    state: Arc<AppState>,
    publisher: Publisher,
    shutdown: watch::Sender<bool>,
}

fn bounds(scene: &PrtScene) -> Bounds {
    let mut min = [f32::INFINITY; 3];
    let mut max = [f32::NEG_INFINITY; 3];
    for p in &scene.positions {
        for k in 0..3 {
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    if scene.positions.is_empty() {
        (min, max) = ([0.0; 3], [0.0; 3]);
    }
    Bounds { min, max }
}

impl Server {
    /// Checks `config`, starts the publisher on `parts.source` and binds
    /// `config.addr` (must run inside a tokio runtime).
    pub async fn bind(config: ServerConfig, parts: ServerParts) -> Result<Server, ServerError> {
        config.check()?;
        let metrics = Arc::new(Metrics::default());
        let pconfig = PublisherConfig {
            lighting: config.lighting.clone(),
            convention: config.convention,
            kind: config.kind,
            probe: config.probe,
            looping: config.looping,
        };
        let ServerParts { scene, source, gpu } = parts;
        let publisher = Publisher::start(pconfig, source, gpu, metrics.clone())?;
        let info = publisher.info().clone();
        let t = &scene.transfer;
        let (pw, ph) = config.probe.size();
        let description = Description {
            protocol: VERSION,
            order: info.order,
            convention: config.convention.name().into(),
            kind: config.kind.name().into(),
            fps: info.fps,
            source: info.source.clone(),
            mapping: info.mapping.kind.name().into(),
            bounds: bounds(&scene),
            transfer: TransferInfo { order: t.order, channels: t.channels, kind: t.kind.name().into(), vertices: scene.num_vertices() },
            probe: ProbeInfo { width: pw, height: ph, format: "rgbe".into(), refresh_hz: config.probe.refresh_hz },
        };
        let description_json = Bytes::from(serde_json::to_vec_pretty(&description).expect("a description serialises"));
        let glb = Bytes::from(gltf_bytes(&scene, GltfContainer::Glb));
        let listener = tokio::net::TcpListener::bind(config.addr).await.map_err(|e| ServerError::Bind { addr: config.addr, source: e })?;
        let (shutdown, shutdown_rx) = watch::channel(false);
        let feeds = publisher.feeds().clone();
        let state = Arc::new(AppState {
            token: config.token.clone(),
            allowed_origins: config.allowed_origins.clone(),
            limits: config.limits,
            default_convention: config.convention,
            default_kind: config.kind,
            description,
            description_json,
            glb,
            frames: feeds.frames,
            probe: feeds.probe,
            pipeline: feeds.state,
            metrics,
            clients: Arc::new(AtomicUsize::new(0)),
            shutdown: shutdown_rx,
        });
        Ok(Server { listener, state, publisher, shutdown })
    }

    /// The bound address (the real port when bound to port 0).
    pub fn local_addr(&self) -> Result<SocketAddr, ServerError> {
        self.listener.local_addr().map_err(|e| ServerError::Io(format!("the bound address: {e}")))
    }

    /// The server's counters.
    pub fn metrics(&self) -> Arc<Metrics> {
        self.state.metrics.clone()
    }

    /// The description served as `/scene.json`.
    pub fn description(&self) -> &Description {
        &self.state.description
    }

    /// What the pipeline runs on (`cpu` / `gpu`).
    pub fn backend(&self) -> &'static str {
        self.publisher.info().backend
    }

    /// Serves until `signal` completes, then closes every client (1001),
    /// stops the publisher and returns.
    pub async fn serve_until<F>(self, signal: F) -> Result<(), ServerError>
    where
        F: Future<Output = ()> + Send + 'static,
    {
        let Server { listener, state, mut publisher, shutdown } = self;
        let app = crate::http::router(state.clone());
        let graceful = async move {
            signal.await;
            let _ = shutdown.send(true);
        };
        let served = axum::serve(listener, app).with_graceful_shutdown(graceful).await;
        // client tasks were told (the shutdown channel) and send their close frames: give them a moment
        let t0 = std::time::Instant::now();
        while state.clients.load(Ordering::Acquire) > 0 && t0.elapsed() < std::time::Duration::from_secs(2) {
            tokio::time::sleep(std::time::Duration::from_millis(10)).await;
        }
        publisher.stop();
        served.map_err(|e| ServerError::Io(format!("serving: {e}")))
    }
}
