//! Shared by the server's integration tests: a server on an ephemeral
//! port (synthetic 64×32 source at 30 fps, a small unshadowed sphere),
//! a raw HTTP/1.1 GET over a TcpStream, WebSocket clients.

#![allow(dead_code)]

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use futures_util::StreamExt;
use probelight_probe::source::{FrameSource, SourceSpec};
use probelight_probe::synth::SynthParams;
use probelight_server::metrics::Metrics;
use probelight_server::{Server, ServerConfig, ServerParts};
use probelight_transfer::{bake, BakeOptions, Progress, PrtScene, Scene, TransferKind};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;
use tokio_tungstenite::tungstenite::client::IntoClientRequest;
use tokio_tungstenite::tungstenite::Message;

pub type Ws = tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<TcpStream>>;

/// A unit sphere, unshadowed transfer of order 3 (closed form, milliseconds).
pub fn scene() -> PrtScene {
    let mesh = probelight_transfer::procedural::uv_sphere([0.0, 1.0, 0.0], 1.0, 6, 12, Some([0.8, 0.8, 0.8]));
    let scene = Scene::build(&[mesh], None, [0.8; 3], None);
    let opts = BakeOptions { kind: TransferKind::Unshadowed, order: 3, ..BakeOptions::default() };
    let t = bake(&scene, None, &opts, &Progress::default()).unwrap();
    PrtScene::new(&scene, t, "{}".into())
}

pub fn source(fps: f64) -> FrameSource {
    let params = SynthParams { frames: 60, fps, ..SynthParams::default() };
    FrameSource::open(SourceSpec::synthetic_latlong(params, 64, 32)).unwrap()
}

/// A running server; stopped (and waited for) on drop.
pub struct Running {
    pub addr: SocketAddr,
    pub metrics: Arc<Metrics>,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    task: Option<tokio::task::JoinHandle<()>>,
}

impl Running {
    pub fn url(&self, path: &str) -> String {
        format!("ws://{}{path}", self.addr)
    }

    pub async fn shutdown(mut self) {
        if let Some(s) = self.stop.take() {
            let _ = s.send(());
        }
        if let Some(t) = self.task.take() {
            tokio::time::timeout(Duration::from_secs(10), t).await.expect("the server stops").unwrap();
        }
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        if let Some(s) = self.stop.take() {
            let _ = s.send(());
        }
    }
}

/// A bound (not yet serving) server with `edit` applied to the default
/// test configuration (127.0.0.1:0, order 4 CPU), its source at `fps`.
pub async fn bind(fps: f64, edit: impl FnOnce(&mut ServerConfig)) -> Server {
    let mut config = ServerConfig::new("127.0.0.1:0".parse().unwrap());
    config.lighting.backend = probelight_lighting::Backend::Cpu;
    config.lighting.order = 4;
    edit(&mut config);
    let parts = ServerParts { scene: scene(), surface: None, source: source(fps), gpu: None };
    Server::bind(config, parts).await.unwrap()
}

/// A server with `edit` applied to the default test configuration (127.0.0.1:0, order 4 CPU, 30 fps).
pub async fn start(edit: impl FnOnce(&mut ServerConfig)) -> Running {
    start_at(30.0, edit).await
}

/// [`start`] with the source at `fps`.
pub async fn start_at(fps: f64, edit: impl FnOnce(&mut ServerConfig)) -> Running {
    let server = bind(fps, edit).await;
    let addr = server.local_addr().unwrap();
    let metrics = server.metrics();
    let (tx, rx) = tokio::sync::oneshot::channel();
    let task = tokio::spawn(async move {
        server
            .serve_until(async move {
                let _ = rx.await;
            })
            .await
            .unwrap()
    });
    Running { addr, metrics, stop: Some(tx), task: Some(task) }
}

/// A response: status, headers (lower-case names), body.
#[derive(Debug)]
pub struct HttpResponse {
    pub status: u16,
    pub headers: Vec<(String, String)>,
    pub body: Vec<u8>,
}

impl HttpResponse {
    pub fn header(&self, name: &str) -> Option<&str> {
        self.headers.iter().find(|(k, _)| k == name).map(|(_, v)| v.as_str())
    }
    pub fn text(&self) -> String {
        String::from_utf8_lossy(&self.body).into_owned()
    }
}

/// `GET path` with extra header lines, HTTP/1.1, `Connection: close`.
pub async fn get(addr: SocketAddr, path: &str, extra: &[(&str, &str)]) -> HttpResponse {
    let mut s = TcpStream::connect(addr).await.unwrap();
    let mut req = format!("GET {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n");
    for (k, v) in extra {
        req.push_str(&format!("{k}: {v}\r\n"));
    }
    req.push_str("\r\n");
    s.write_all(req.as_bytes()).await.unwrap();
    let mut raw = Vec::new();
    tokio::time::timeout(Duration::from_secs(10), s.read_to_end(&mut raw)).await.expect("response in time").unwrap();
    parse_response(&raw)
}

pub fn parse_response(raw: &[u8]) -> HttpResponse {
    let end = raw.windows(4).position(|w| w == b"\r\n\r\n").expect("end of headers");
    let head = String::from_utf8_lossy(&raw[..end]).into_owned();
    let mut lines = head.split("\r\n");
    let status: u16 = lines.next().unwrap().split(' ').nth(1).unwrap().parse().unwrap();
    let headers: Vec<(String, String)> =
        lines.filter_map(|l| l.split_once(':')).map(|(k, v)| (k.trim().to_ascii_lowercase(), v.trim().to_string())).collect();
    let mut body = raw[end + 4..].to_vec();
    if headers.iter().any(|(k, v)| k == "transfer-encoding" && v.contains("chunked")) {
        body = dechunk(&body);
    }
    HttpResponse { status, headers, body }
}

fn dechunk(mut b: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    loop {
        let nl = b.windows(2).position(|w| w == b"\r\n").expect("chunk size line");
        let size = usize::from_str_radix(std::str::from_utf8(&b[..nl]).unwrap().split(';').next().unwrap().trim(), 16).unwrap();
        b = &b[nl + 2..];
        if size == 0 {
            return out;
        }
        out.extend_from_slice(&b[..size]);
        b = &b[size + 2..];
    }
}

/// Reads an HTTP response off `s` until the peer closes (10 s at most).
pub async fn read_response(s: &mut TcpStream) -> Option<HttpResponse> {
    let mut raw = Vec::new();
    tokio::time::timeout(Duration::from_secs(10), s.read_to_end(&mut raw)).await.expect("closed in time").ok()?;
    raw.windows(4).any(|w| w == b"\r\n\r\n").then(|| parse_response(&raw))
}

/// A WebSocket on a socket whose receive buffer is `rcvbuf` bytes (the
/// kernel doubles it): a client that stops reading fills it at once.
pub async fn connect_small_buffer(addr: SocketAddr, path: &str, rcvbuf: u32) -> Ws {
    let sock = tokio::net::TcpSocket::new_v4().unwrap();
    sock.set_recv_buffer_size(rcvbuf).unwrap();
    let tcp = sock.connect(addr).await.unwrap();
    let req = format!("ws://{addr}{path}").into_client_request().unwrap();
    tokio_tungstenite::client_async(req, tokio_tungstenite::MaybeTlsStream::Plain(tcp)).await.unwrap().0
}

/// Opens a WebSocket on `path` with extra headers.
pub async fn connect(addr: SocketAddr, path: &str, headers: &[(&str, &str)]) -> Result<Ws, tokio_tungstenite::tungstenite::Error> {
    let mut req = format!("ws://{addr}{path}").into_client_request().unwrap();
    for (k, v) in headers {
        req.headers_mut().insert(axum::http::HeaderName::from_bytes(k.as_bytes()).unwrap(), axum::http::HeaderValue::from_str(v).unwrap());
    }
    tokio_tungstenite::connect_async(req).await.map(|(ws, _)| ws)
}

/// The next message (10 s at most).
pub async fn next(ws: &mut Ws) -> Message {
    tokio::time::timeout(Duration::from_secs(10), ws.next()).await.expect("a message in time").expect("open").expect("no error")
}

/// The hello, as JSON.
pub async fn hello(ws: &mut Ws) -> serde_json::Value {
    match next(ws).await {
        Message::Text(t) => serde_json::from_str(t.as_str()).unwrap(),
        m => panic!("expected the hello, got {m:?}"),
    }
}

/// The next binary frame, decoded (skipping text messages).
pub async fn frame(ws: &mut Ws) -> probelight_server::protocol::FrameMessage {
    loop {
        match next(ws).await {
            Message::Binary(b) => return probelight_server::protocol::decode_frame(&b).unwrap(),
            Message::Text(_) | Message::Ping(_) | Message::Pong(_) => continue,
            m => panic!("expected a frame, got {m:?}"),
        }
    }
}

/// How long a test waits for frames that must come (generous: a loaded
/// 2-vCPU machine; how fast they come is the benchmark's business).
pub const FRAMES_DEADLINE: Duration = Duration::from_secs(60);

/// Receives binary frames until `n` came or [`FRAMES_DEADLINE`] passed (or
/// the connection ended); returns how many came. A test asserts it equals
/// `n`: no bound on the time they take.
pub async fn wait_frames(ws: &mut Ws, n: usize) -> usize {
    let end = tokio::time::Instant::now() + FRAMES_DEADLINE;
    let mut got = 0;
    while got < n {
        match tokio::time::timeout_at(end, ws.next()).await {
            Ok(Some(Ok(Message::Binary(_)))) => got += 1,
            Ok(Some(Ok(_))) => {}
            _ => break,
        }
    }
    got
}

/// Frames received within `d`.
pub async fn count_frames(ws: &mut Ws, d: Duration) -> usize {
    let end = tokio::time::Instant::now() + d;
    let mut n = 0;
    while let Ok(Some(m)) = tokio::time::timeout_at(end, ws.next()).await {
        if let Ok(Message::Binary(_)) = m {
            n += 1;
        }
    }
    n
}

/// Waits (up to 10 s) until `cond` holds on the scraped metrics text.
pub async fn wait_metrics(addr: SocketAddr, auth: &[(&str, &str)], cond: impl Fn(&str) -> bool) -> String {
    let t0 = std::time::Instant::now();
    loop {
        let m = get(addr, "/metrics", auth).await.text();
        if cond(&m) || t0.elapsed() > Duration::from_secs(10) {
            return m;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

/// The value of one sample line of the metrics text.
pub fn metric(text: &str, key: &str) -> f64 {
    text.lines().find_map(|l| l.strip_prefix(key).and_then(|r| r.strip_prefix(' '))).unwrap_or_else(|| panic!("no {key}")).parse().unwrap()
}
