//! [`Server`]: binds the socket, starts the publisher, serves until told
//! to stop.
//!
//! # The accept loop
//!
//! Connections are served by hyper's HTTP/1.1 connection directly (not
//! `axum::serve`, which sets no timer and no limits), each on its own
//! task, with the limits of [`Limits`]:
//!
//! * at most `max_connections` connections that are not (yet) WebSocket
//!   clients: a place ([`tokio::sync::Semaphore`] permit) is taken at
//!   accept and given back when the connection ends or is upgraded; a
//!   connection beyond is answered a fixed `503` and closed at once;
//! * `header_timeout`: hyper's header-read timer (on a keep-alive
//!   connection it runs while waiting for the next request too);
//! * `max_head`: hyper's read buffer, so a request head beyond is `431`;
//! * `send_timeout`: [`StallTimeout`] under every connection, so a
//!   response (or, after the upgrade, a WebSocket write) that makes no
//!   progress for that long fails and the connection is dropped;
//! * `send_buffer`: each socket's `SO_SNDBUF`, what a peer that stops
//!   reading can pin in the kernel;
//! * at shutdown every connection is told to finish (hyper's graceful
//!   shutdown, the clients' close 1001) and given `shutdown_grace`; then
//!   the server returns regardless.
//!
//! Each refusal and drop is counted (`/metrics`) and logged, rate-limited
//! ([`crate::log`]). The open-file limit is raised at bind
//! ([`crate::fdlimit`]).

use std::future::Future;
use std::net::SocketAddr;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use bytes::Bytes;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::service::TowerToHyperService;
use probelight_gpu::GpuContext;
use probelight_probe::source::FrameSource;
use probelight_sh::convention::{Convention, Kind};
use probelight_transfer::export::{gltf_bytes, gltf_file_bytes, GltfContainer};
use probelight_transfer::{PrtScene, Surface};
use tokio::sync::{watch, Semaphore};

use crate::auth::HostNames;
use crate::config::{Limits, ServerConfig};
use crate::log::Log;
use crate::metrics::{HttpDrop, Metrics, Rejection};
use crate::probe_image::ProbeImage;
use crate::protocol::{Bounds, Description, ProbeInfo, TransferInfo, VERSION};
use crate::publisher::{PipelineState, PublishedFrame, Publisher, PublisherConfig};
use crate::stall::{StallTimeout, STALLED};
use crate::ServerError;

/// What the server serves: the baked scene, the probe source, the GPU (if any).
#[derive(Debug)]
pub struct ServerParts {
    /// The baked scene (`/scene.glb`, bounds and transfer in the description).
    pub scene: PrtScene,
    /// The scene's materials (`/scene-materials.glb`; `None`: a scene
    /// without, served as `/scene.glb`).
    pub surface: Option<Surface>,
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
    /// The names `Host` may give without a token.
    pub hosts: HostNames,
    /// The rate-limited log of refusals and drops.
    pub log: Log,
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
    /// `/scene-materials.glb` bytes (`gltf_file_bytes`: with the materials).
    pub materials_glb: Bytes,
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
    pub async fn bind(mut config: ServerConfig, parts: ServerParts) -> Result<Server, ServerError> {
        config.check()?;
        let log = Log::default();
        let l = &mut config.limits;
        let (clients, connections, note) = crate::fdlimit::apply(l.max_clients, l.max_connections);
        (l.max_clients, l.max_connections) = (clients, connections);
        if let Some(note) = note {
            log.note("fdlimit", || note);
        }
        let metrics = Arc::new(Metrics::default());
        let pconfig = PublisherConfig {
            lighting: config.lighting.clone(),
            convention: config.convention,
            kind: config.kind,
            probe: config.probe,
            looping: config.looping,
        };
        let ServerParts { scene, surface, source, gpu } = parts;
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
            lights: config.lighting.lights.max_lights(),
            materials: surface.as_ref().map_or(0, |s| s.materials.len()),
        };
        let description_json = Bytes::from(serde_json::to_vec_pretty(&description).expect("a description serialises"));
        let glb = Bytes::from(gltf_bytes(&scene, GltfContainer::Glb));
        // with the materials (the same bytes for a scene without): a primitive
        // may lack COLOR_0 there, which a client of before requires of /scene.glb
        let file = probelight_transfer::PrtFile { scene, surface };
        let materials_glb = Bytes::from(gltf_file_bytes(&file, GltfContainer::Glb));
        let listener = tokio::net::TcpListener::bind(config.addr).await.map_err(|e| ServerError::Bind { addr: config.addr, source: e })?;
        let bound = listener.local_addr().map_err(ServerError::LocalAddr)?;
        let (shutdown, shutdown_rx) = watch::channel(false);
        let feeds = publisher.feeds().clone();
        let state = Arc::new(AppState {
            token: config.token.clone(),
            allowed_origins: config.allowed_origins.clone(),
            hosts: HostNames::new(bound, &config.allowed_hosts),
            log,
            limits: config.limits,
            default_convention: config.convention,
            default_kind: config.kind,
            description,
            description_json,
            glb,
            materials_glb,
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
        self.listener.local_addr().map_err(ServerError::LocalAddr)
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

    /// The router and the state (tests: requests in-process, with
    /// `tower::ServiceExt::oneshot`).
    pub fn router(&self) -> axum::Router {
        crate::http::router(self.state.clone())
    }

    /// Serves until `signal` completes, then tells every connection to
    /// finish (clients get close 1001), waits for them up to the shutdown
    /// grace time, stops the publisher and returns (module docs).
    pub async fn serve_until<F>(self, signal: F) -> Result<(), ServerError>
    where
        F: Future<Output = ()> + Send + 'static,
    {
        let Server { listener, state, mut publisher, shutdown } = self;
        let limits = state.limits;
        let app = crate::http::router(state.clone());
        let places = Arc::new(Semaphore::new(limits.max_connections));
        let mut http = hyper::server::conn::http1::Builder::new();
        http.timer(TokioTimer::new()).header_read_timeout(limits.header_timeout).max_buf_size(limits.max_head);
        tokio::pin!(signal);
        loop {
            let (tcp, peer) = tokio::select! {
                _ = &mut signal => break,
                accepted = listener.accept() => match accepted {
                    Ok(a) => a,
                    Err(e) => {
                        // out of descriptors (EMFILE) or memory: the connection stays in the backlog; retry shortly
                        state.log.note("accept", || format!("accepting a connection: {e} (retrying)"));
                        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
                        continue;
                    }
                },
            };
            let Ok(place) = places.clone().try_acquire_owned() else {
                refuse_full(&tcp);
                crate::http::refused(&state, Rejection::Connections, || {
                    format!("connection from {peer}: {} connections open (--max-connections)", limits.max_connections)
                });
                continue;
            };
            // TCP_NODELAY: a frame message is one small write that must leave at once; with Nagle's
            // algorithm it could wait for the ACK of the previous one (RFC 896; up to the peer's
            // delayed-ACK time, 40 ms on Linux)
            let _ = tcp.set_nodelay(true);
            let _ = socket2::SockRef::from(&tcp).set_send_buffer_size(limits.send_buffer);
            let io = StallTimeout::new(tcp, limits.send_timeout);
            let activity = io.activity();
            let io = TokioIo::new(io);
            let service = TowerToHyperService::new(app.clone());
            let conn = http.serve_connection(io, service).with_upgrades();
            let (state, mut stop) = (state.clone(), state.shutdown.clone());
            tokio::spawn(async move {
                state.metrics.http_connections_add(1);
                tokio::pin!(conn);
                let ended = tokio::select! {
                    r = conn.as_mut() => Some(r),
                    _ = async { let _ = stop.wait_for(|s| *s).await; } => {
                        conn.as_mut().graceful_shutdown();
                        tokio::time::timeout(limits.shutdown_grace, conn.as_mut()).await.ok()
                    }
                };
                state.metrics.http_connections_add(-1);
                drop(place);
                match ended {
                    None => connection_dropped(&state, peer, HttpDrop::Shutdown, "still open at the end of the shutdown grace time".into()),
                    Some(Err(e)) => connection_error(&state, peer, &e, activity.idle_after_response()),
                    Some(Ok(())) => {}
                }
            });
        }
        drop(listener);
        let _ = shutdown.send(true);
        // connection tasks and clients were told (the shutdown channel); each has the grace time
        let t0 = std::time::Instant::now();
        let open = || places.available_permits() < limits.max_connections || state.clients.load(Ordering::Acquire) > 0;
        while open() && t0.elapsed() < limits.shutdown_grace {
            tokio::time::sleep(std::time::Duration::from_millis(10)).await;
        }
        publisher.stop();
        Ok(())
    }
}

/// The fixed answer to a connection over `max_connections`: written
/// without waiting (a fresh socket's send buffer takes it; if not, the
/// peer sees the connection close).
fn refuse_full(tcp: &tokio::net::TcpStream) {
    let _ = tcp.try_write(BUSY);
}

/// [`refuse_full`]'s bytes.
const BUSY: &[u8] = b"HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: 31\r\n\
        Retry-After: 1\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n503: too many open connections\n";

fn connection_dropped(state: &AppState, peer: SocketAddr, why: HttpDrop, what: String) {
    state.metrics.http_dropped(why);
    state.log.note(why.label(), || format!("dropped connection from {peer} ({}): {what}", why.label()));
}

/// Sorts a connection's end: the limits' drops are counted and logged;
/// a peer that simply went away is not, nor a keep-alive connection closed
/// for sending no further request (`idle_keep_alive`: answered, nothing
/// read since).
fn connection_error(state: &AppState, peer: SocketAddr, e: &hyper::Error, idle_keep_alive: bool) {
    let stalled = || {
        let mut s: Option<&(dyn std::error::Error + 'static)> = std::error::Error::source(e);
        while let Some(x) = s {
            if x.downcast_ref::<std::io::Error>().is_some_and(|io| io.kind() == STALLED) {
                return true;
            }
            s = x.source();
        }
        false
    };
    if e.is_timeout() && idle_keep_alive {
        // the normal end of a browser's keep-alive connection
    } else if e.is_timeout() {
        connection_dropped(state, peer, HttpDrop::HeaderTimeout, "no complete request head in time (--header-timeout)".into());
    } else if e.is_parse_too_large() {
        connection_dropped(state, peer, HttpDrop::HeadTooLarge, "request head over the limit (answered 431)".into());
    } else if stalled() {
        connection_dropped(state, peer, HttpDrop::WriteStall, "the response made no progress (--send-timeout)".into());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_busy_answer_is_a_complete_response() {
        let text = std::str::from_utf8(BUSY).unwrap();
        let (head, body) = text.split_once("\r\n\r\n").unwrap();
        assert!(head.starts_with("HTTP/1.1 503 "));
        let len: usize = head.lines().find_map(|l| l.strip_prefix("Content-Length: ")).unwrap().parse().unwrap();
        assert_eq!(len, body.len());
    }
}
