//! Load generator for `probelight serve`: N WebSocket clients on one tokio
//! runtime, ramped up, each reading every frame message and measuring
//! publish → receive latency from the message's own publish time (the
//! server's `SystemTime`; run on the same machine so the clocks agree).
//!
//! ```text
//! cargo run --release -p probelight-server --example probelight-loadgen -- \
//!     --url ws://127.0.0.1:8080/ws --clients 1000 --ramp 10 --duration 20 --server-pid PID
//! ```
//!
//! Reports, over the measuring window (after the ramp and a settle second):
//! latency p50/p95/p99/max, frames received per client vs frames the
//! server published (`/metrics`), frames skipped (server-side counter and
//! index gaps seen by clients), disconnects, and the server's CPU time
//! from `/proc/PID/stat` (`utime + stime`, fields 14–15, in clock ticks of
//! `getconf CLK_TCK`) over the window, with the load generator's own.

use std::net::SocketAddr;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering::Relaxed};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use futures_util::StreamExt;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio_tungstenite::tungstenite::client::IntoClientRequest;
use tokio_tungstenite::tungstenite::Message;

struct Args {
    url: String,
    token: Option<String>,
    clients: usize,
    ramp: f64,
    duration: f64,
    server_pid: Option<u32>,
    threads: usize,
    subscribe: Option<String>,
}

fn usage() -> ! {
    eprintln!(
        "usage: probelight-loadgen --url ws://HOST:PORT/ws [--token T] [--clients N=100] [--ramp S=5] [--duration S=10] \
         [--server-pid PID] [--threads N=2] [--subscribe CONVENTION]"
    );
    std::process::exit(2)
}

fn parse_args() -> Args {
    let mut a =
        Args { url: String::new(), token: None, clients: 100, ramp: 5.0, duration: 10.0, server_pid: None, threads: 2, subscribe: None };
    let mut it = std::env::args().skip(1);
    while let Some(k) = it.next() {
        let mut v = || it.next().unwrap_or_else(|| usage());
        match k.as_str() {
            "--url" => a.url = v(),
            "--token" => a.token = Some(v()),
            "--clients" => a.clients = v().parse().unwrap_or_else(|_| usage()),
            "--ramp" => a.ramp = v().parse().unwrap_or_else(|_| usage()),
            "--duration" => a.duration = v().parse().unwrap_or_else(|_| usage()),
            "--server-pid" => a.server_pid = Some(v().parse().unwrap_or_else(|_| usage())),
            "--threads" => a.threads = v().parse().unwrap_or_else(|_| usage()),
            "--subscribe" => a.subscribe = Some(v()),
            _ => usage(),
        }
    }
    if a.url.is_empty() {
        usage()
    }
    a
}

fn unix_ns() -> u64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_nanos() as u64)
}

/// `utime + stime` of a process, in clock ticks.
fn cpu_ticks(pid: &str) -> Option<u64> {
    let s = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // the command name (field 2) is in parentheses and may hold spaces
    let rest = &s[s.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split(' ').collect();
    // rest starts at field 3: utime is field 14 → index 11, stime 15 → 12
    Some(f.get(11)?.parse::<u64>().ok()? + f.get(12)?.parse::<u64>().ok()?)
}

fn clk_tck() -> f64 {
    std::process::Command::new("getconf")
        .arg("CLK_TCK")
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or(100.0)
}

/// Scrapes one counter from `/metrics` (HTTP/1.1 over a plain socket).
async fn scrape(addr: SocketAddr, token: Option<&str>, name: &str) -> Option<f64> {
    let mut s = tokio::net::TcpStream::connect(addr).await.ok()?;
    let auth = token.map(|t| format!("Authorization: Bearer {t}\r\n")).unwrap_or_default();
    s.write_all(format!("GET /metrics HTTP/1.1\r\nHost: {addr}\r\n{auth}Connection: close\r\n\r\n").as_bytes()).await.ok()?;
    let mut body = String::new();
    s.read_to_string(&mut body).await.ok()?;
    body.lines().find_map(|l| l.strip_prefix(name).and_then(|r| r.strip_prefix(' '))).and_then(|v| v.parse().ok())
}

#[derive(Default)]
struct Shared {
    /// Latencies (µs) inside the window.
    latencies: Mutex<Vec<u32>>,
    received: AtomicU64,
    gaps: AtomicU64,
    connected: AtomicUsize,
    failed: AtomicUsize,
    dropped: AtomicUsize,
    measuring: std::sync::atomic::AtomicBool,
}

async fn client(url: String, token: Option<String>, subscribe: Option<String>, shared: Arc<Shared>, stop: Instant) {
    let mut req = url.into_client_request().expect("a ws:// URL");
    if let Some(t) = token {
        req.headers_mut().insert("authorization", format!("Bearer {t}").parse().expect("header"));
    }
    // a 4 KiB read chunk: tungstenite zero-fills the whole chunk before each read (128 KiB by default)
    let config = tokio_tungstenite::tungstenite::protocol::WebSocketConfig::default().read_buffer_size(4096);
    let mut ws = match tokio_tungstenite::connect_async_with_config(req, Some(config), true).await {
        Ok((ws, _)) => ws,
        Err(_) => {
            shared.failed.fetch_add(1, Relaxed);
            return;
        }
    };
    shared.connected.fetch_add(1, Relaxed);
    if let Some(c) = subscribe {
        use futures_util::SinkExt;
        let _ = ws.send(Message::Text(format!(r#"{{"type":"subscribe","convention":"{c}"}}"#).into())).await;
    }
    let mut local = Vec::with_capacity(1024);
    let mut last_index: Option<u64> = None;
    let stop = tokio::time::Instant::from_std(stop);
    loop {
        match tokio::time::timeout_at(stop, ws.next()).await {
            Err(_) => break,
            Ok(None) | Ok(Some(Err(_))) => {
                shared.dropped.fetch_add(1, Relaxed);
                break;
            }
            Ok(Some(Ok(Message::Binary(b)))) if b.len() >= 40 => {
                let now = unix_ns();
                let index = u64::from_le_bytes(b[8..16].try_into().expect("8 bytes"));
                let publish = u64::from_le_bytes(b[24..32].try_into().expect("8 bytes"));
                if shared.measuring.load(Relaxed) {
                    local.push((now.saturating_sub(publish) / 1000).min(u32::MAX as u64) as u32);
                    shared.received.fetch_add(1, Relaxed);
                    if let Some(l) = last_index {
                        shared.gaps.fetch_add(index.saturating_sub(l + 1), Relaxed);
                    }
                }
                last_index = Some(index);
            }
            Ok(Some(Ok(_))) => {}
        }
    }
    shared.latencies.lock().expect("lock").extend(local);
    let _ = ws.close(None).await;
}

fn pct(sorted: &[u32], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let k = ((p / 100.0) * (sorted.len() - 1) as f64).round() as usize;
    sorted[k] as f64 / 1000.0
}

fn main() {
    let a = parse_args();
    let rt = tokio::runtime::Builder::new_multi_thread().worker_threads(a.threads).enable_all().build().expect("runtime");
    rt.block_on(run(a));
}

async fn run(a: Args) {
    let host = a.url.trim_start_matches("ws://").split('/').next().expect("host").to_string();
    let addr: SocketAddr = tokio::net::lookup_host(&host).await.expect("resolvable").next().expect("an address");
    let shared = Arc::new(Shared::default());
    let t0 = Instant::now();
    let settle = Duration::from_secs(1);
    let window_start = t0 + Duration::from_secs_f64(a.ramp) + settle;
    let stop = window_start + Duration::from_secs_f64(a.duration);
    let mut tasks = Vec::with_capacity(a.clients);
    for i in 0..a.clients {
        let at = t0 + Duration::from_secs_f64(a.ramp * i as f64 / a.clients.max(1) as f64);
        tokio::time::sleep_until(tokio::time::Instant::from_std(at)).await;
        tasks.push(tokio::spawn(client(a.url.clone(), a.token.clone(), a.subscribe.clone(), shared.clone(), stop)));
    }
    tokio::time::sleep_until(tokio::time::Instant::from_std(window_start)).await;
    let pid = a.server_pid.map(|p| p.to_string());
    let (cpu0, self0) = (pid.as_deref().and_then(cpu_ticks), cpu_ticks("self"));
    let pub0 = scrape(addr, a.token.as_deref(), "probelight_frames_published_total").await;
    let skip0 = scrape(addr, a.token.as_deref(), "probelight_client_frames_skipped_total").await;
    let w0 = Instant::now();
    shared.measuring.store(true, Relaxed);
    tokio::time::sleep_until(tokio::time::Instant::from_std(stop)).await;
    shared.measuring.store(false, Relaxed);
    let wall = w0.elapsed().as_secs_f64();
    let (cpu1, self1) = (pid.as_deref().and_then(cpu_ticks), cpu_ticks("self"));
    let pub1 = scrape(addr, a.token.as_deref(), "probelight_frames_published_total").await;
    let skip1 = scrape(addr, a.token.as_deref(), "probelight_client_frames_skipped_total").await;
    for t in tasks {
        let _ = t.await;
    }
    let mut lat = std::mem::take(&mut *shared.latencies.lock().expect("lock"));
    lat.sort_unstable();
    let connected = shared.connected.load(Relaxed);
    let received = shared.received.load(Relaxed) as f64;
    let published = match (pub0, pub1) {
        (Some(a), Some(b)) => b - a,
        _ => f64::NAN,
    };
    let tck = clk_tck();
    let cpu = |a: Option<u64>, b: Option<u64>| match (a, b) {
        (Some(a), Some(b)) => 100.0 * (b - a) as f64 / tck / wall,
        _ => f64::NAN,
    };
    let server_cpu = cpu(cpu0, cpu1);
    println!(
        "clients: {} asked, {connected} connected, {} failed, {} dropped",
        a.clients,
        shared.failed.load(Relaxed),
        shared.dropped.load(Relaxed)
    );
    println!("window: {wall:.1} s; server published {published} frames ({:.1} fps)", published / wall);
    println!(
        "received: {received} frames = {:.1} per client per s ({:.1}% of published); index gaps {}; server-side skipped {}",
        received / connected.max(1) as f64 / wall,
        100.0 * received / (connected as f64 * published),
        shared.gaps.load(Relaxed),
        match (skip0, skip1) {
            (Some(a), Some(b)) => format!("{}", b - a),
            _ => "?".into(),
        }
    );
    println!(
        "latency publish->receive ms: p50 {:.2}  p95 {:.2}  p99 {:.2}  max {:.2}  (n = {})",
        pct(&lat, 50.0),
        pct(&lat, 95.0),
        pct(&lat, 99.0),
        lat.last().map_or(f64::NAN, |&v| v as f64 / 1000.0),
        lat.len()
    );
    println!(
        "cpu: server {server_cpu:.1}% of one core ({:.3}% per client), load generator {:.1}%",
        server_cpu / connected.max(1) as f64,
        cpu(self0, self1)
    );
}
