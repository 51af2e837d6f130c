//! The server's HTTP rules in-process: requests go straight into the
//! router (`tower::ServiceExt::oneshot`, as axum's own testing example),
//! no socket: the token, the `Host` check (DNS rebinding), the Origin
//! check, methods, status codes, headers and `/health`. The server is
//! bound (its publisher runs, so `/health` and `/probe` are real) but
//! never accepts.

mod common;

use axum::body::Body;
use axum::http::{header, Method, Request, StatusCode};
use axum::response::Response;
use axum::Router;
use tower::ServiceExt;

const TOKEN: &str = "s3cret-token-1234";

struct App {
    router: Router,
    host: String,
    // keeps the publisher running
    _server: probelight_server::Server,
}

async fn app(edit: impl FnOnce(&mut probelight_server::ServerConfig)) -> App {
    let server = common::bind(30.0, edit).await;
    let host = server.local_addr().unwrap().to_string();
    App { router: server.router(), host, _server: server }
}

impl App {
    /// `method path` with `Host` set to `host` (`None`: no Host) and extra headers.
    async fn send(&self, method: Method, path: &str, host: Option<&str>, extra: &[(&str, &str)]) -> Response {
        let mut req = Request::builder().method(method).uri(path);
        if let Some(h) = host {
            req = req.header(header::HOST, h);
        }
        for (k, v) in extra {
            req = req.header(*k, *v);
        }
        let r = self.router.clone().oneshot(req.body(Body::empty()).unwrap()).await.unwrap();
        // every answer, whatever it is, forbids content sniffing
        assert_eq!(r.headers().get(header::X_CONTENT_TYPE_OPTIONS).map(|v| v.to_str().unwrap()), Some("nosniff"), "{path}");
        r
    }

    async fn get(&self, path: &str, extra: &[(&str, &str)]) -> Response {
        self.send(Method::GET, path, Some(&self.host.clone()), extra).await
    }
}

async fn body(r: Response) -> String {
    String::from_utf8_lossy(&axum::body::to_bytes(r.into_body(), 1 << 20).await.unwrap()).into_owned()
}

const GUARDED: [&str; 7] = ["/scene.json", "/scene.glb", "/scene-materials.glb", "/probe", "/metrics", "/", "/index.html"];

/// The handshake headers of a WebSocket upgrade (RFC 6455 §4.1).
const UPGRADE: [(&str, &str); 4] = [
    ("connection", "upgrade"),
    ("upgrade", "websocket"),
    ("sec-websocket-version", "13"),
    ("sec-websocket-key", "dGhlIHNhbXBsZSBub25jZQ=="),
];

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn health_is_open_to_anyone() {
    let a = app(|c| c.token = Some(TOKEN.into())).await;
    for host in [Some(a.host.as_str()), Some("evil.example:1"), None] {
        let r = a.send(Method::GET, "/health", host, &[]).await;
        assert_eq!(r.status(), StatusCode::OK, "{host:?}");
        assert!(body(r).await.starts_with("ok"));
    }
    let r = a.send(Method::DELETE, "/health", None, &[]).await;
    assert_eq!(r.status(), StatusCode::METHOD_NOT_ALLOWED);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_token_is_needed_everywhere_but_health() {
    let a = app(|c| c.token = Some(TOKEN.into())).await;
    for path in GUARDED {
        let r = a.get(path, &[]).await;
        assert_eq!(r.status(), StatusCode::UNAUTHORIZED, "{path}");
        assert!(r.headers()[header::WWW_AUTHENTICATE].to_str().unwrap().starts_with("Bearer"));
        assert_eq!(a.get(&format!("{path}?token=wrong-token-0000"), &[]).await.status(), StatusCode::UNAUTHORIZED, "{path}");
        assert_eq!(a.get(path, &[("authorization", "Bearer wrong")]).await.status(), StatusCode::UNAUTHORIZED, "{path}");
        assert_eq!(a.get(path, &[("authorization", &format!("Basic {TOKEN}"))]).await.status(), StatusCode::UNAUTHORIZED, "{path}");
    }
    assert_eq!(a.get(&format!("/scene.json?token={TOKEN}"), &[]).await.status(), StatusCode::OK);
    for scheme in ["Bearer", "bearer", "BEARER"] {
        let r = a.get("/scene.json", &[("authorization", &format!("{scheme} {TOKEN}"))]).await;
        assert_eq!(r.status(), StatusCode::OK, "{scheme}");
    }
    // the upgrade: 401 before anything else
    assert_eq!(a.get("/ws", &UPGRADE).await.status(), StatusCode::UNAUTHORIZED);
    // with a token, any Host (the token is what a rebinding page cannot know)
    let r = a.send(Method::GET, &format!("/scene.json?token={TOKEN}"), Some("probe.example.org"), &[]).await;
    assert_eq!(r.status(), StatusCode::OK);
    let m = body(a.get(&format!("/metrics?token={TOKEN}"), &[]).await).await;
    // 4 per guarded path, and the upgrade
    assert_eq!(common::metric(&m, "probelight_rejected_total{reason=\"unauthorized\"}"), (4 * GUARDED.len() + 1) as f64, "{m}");
}

/// Without a token, a request must name the server: DNS rebinding (Host
/// and Origin both the attacker's name) gets 403 on every path but /health.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn without_a_token_only_the_servers_own_names_pass() {
    let a = app(|c| c.allowed_hosts = vec!["probe.lan".into()]).await;
    let port = a.host.rsplit_once(':').unwrap().1.to_string();
    let evil = format!("evil.example:{port}");
    for path in GUARDED.iter().chain(&["/ws"]) {
        let r = a.send(Method::GET, path, Some(&evil), &[("origin", &format!("http://{evil}"))]).await;
        assert_eq!(r.status(), StatusCode::FORBIDDEN, "{path}");
        assert!(body(r).await.contains("--allow-host"));
        assert_eq!(a.send(Method::GET, path, None, &[]).await.status(), StatusCode::FORBIDDEN, "{path} without Host");
    }
    // an absolute-form target naming another server, under a good Host
    assert_eq!(a.get(&format!("http://{evil}/scene.json"), &[]).await.status(), StatusCode::FORBIDDEN);
    for host in [format!("127.0.0.1:{port}"), format!("localhost:{port}"), format!("[::1]:{port}"), format!("PROBE.lan:{port}")] {
        assert_eq!(a.send(Method::GET, "/scene.json", Some(&host), &[]).await.status(), StatusCode::OK, "{host}");
    }
    for host in [format!("localhost:{}", port.parse::<u16>().unwrap() ^ 1), "localhost".into(), format!("localhost.:{port}")] {
        assert_eq!(a.send(Method::GET, "/scene.json", Some(&host), &[]).await.status(), StatusCode::FORBIDDEN, "{host}");
    }
    let m = body(a.get("/metrics", &[]).await).await;
    // 2 per guarded path and /ws, the absolute-form target, 3 wrong hosts
    assert_eq!(common::metric(&m, "probelight_rejected_total{reason=\"host\"}"), (2 * (GUARDED.len() + 1) + 1 + 3) as f64, "{m}");
}

/// The Origin check and the client place come before the handshake: a
/// foreign Origin is 403, the server's own reaches the upgrade (which an
/// in-process request cannot complete: 426, no upgradable connection).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_origin_is_checked_before_the_upgrade() {
    let a = app(|c| c.allowed_origins = vec!["http://allowed.example:3000".into()]).await;
    let own = format!("http://{}", a.host);
    for (origin, want) in [
        (Some("http://evil.example"), StatusCode::FORBIDDEN),
        (Some("null"), StatusCode::FORBIDDEN),
        (Some(&format!("http://{}.evil.example", a.host)[..]), StatusCode::FORBIDDEN),
        (Some(&own[..]), StatusCode::UPGRADE_REQUIRED),
        (Some("HTTP://ALLOWED.example:3000"), StatusCode::UPGRADE_REQUIRED),
        (None, StatusCode::UPGRADE_REQUIRED),
    ] {
        let mut h = UPGRADE.to_vec();
        if let Some(o) = origin {
            h.push(("origin", o));
        }
        assert_eq!(a.get("/ws", &h).await.status(), want, "{origin:?}");
    }
    // a plain GET of /ws is not an upgrade
    assert_eq!(a.get("/ws", &[]).await.status().as_u16() / 100, 4);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn methods_status_codes_and_headers() {
    let a = app(|_| {}).await;
    let host = a.host.clone();
    for path in ["/scene.json", "/scene.glb", "/scene-materials.glb", "/metrics", "/ws", "/", "/client.js", "/no-such-file"] {
        for m in [Method::POST, Method::PUT, Method::DELETE] {
            let r = a.send(m.clone(), path, Some(&host), &[]).await;
            assert_eq!(r.status(), StatusCode::METHOD_NOT_ALLOWED, "{m} {path}");
            assert!(r.headers()[header::ALLOW].to_str().unwrap().contains("GET"), "{m} {path}");
        }
    }
    let r = a.send(Method::HEAD, "/scene.json", Some(&host), &[]).await;
    assert_eq!(r.status(), StatusCode::OK);
    let d: serde_json::Value = serde_json::from_str(&body(a.get("/scene.json", &[]).await).await).unwrap();
    assert_eq!(d["protocol"], 1);
    let glb = a.get("/scene.glb", &[]).await;
    assert_eq!(glb.headers()[header::CONTENT_TYPE], "model/gltf-binary");
    // a scene without materials: no `materials` in the description, and /scene-materials.glb
    // is /scene.glb byte for byte (export.rs: a version-1 scene is written as gltf_bytes does)
    assert!(d.get("materials").is_none(), "{d}");
    let with = a.get("/scene-materials.glb", &[]).await;
    assert_eq!(with.headers()[header::CONTENT_TYPE], "model/gltf-binary");
    let (plain, with) =
        (axum::body::to_bytes(glb.into_body(), 1 << 24).await.unwrap(), axum::body::to_bytes(with.into_body(), 1 << 24).await.unwrap());
    assert!(!plain.is_empty() && plain == with, "/scene.glb {} bytes, /scene-materials.glb {}", plain.len(), with.len());
    // the 404 does not echo the path (a page cannot make the server say its words)
    let path = format!("/%3Cscript%3Ealert(1)%3C/script%3E{}", "x".repeat(5000));
    let r = a.get(&path, &[]).await;
    let (status, missing) = (r.status(), probelight_server::web::missing());
    let text = body(r).await;
    match missing {
        None => assert_eq!(status, StatusCode::NOT_FOUND),
        Some(_) => assert_eq!(status, StatusCode::SERVICE_UNAVAILABLE),
    }
    assert!(!text.contains("script") && text.len() < 200, "{text}");
    if missing.is_none() {
        let r = a.get("/", &[]).await;
        assert_eq!(r.status(), StatusCode::OK);
        assert!(r.headers()[header::CONTENT_TYPE].to_str().unwrap().starts_with("text/html"));
    }
    // /probe: 503 until the first frame is lit (milliseconds), then the image and its ETag
    let t0 = std::time::Instant::now();
    let r = loop {
        let r = a.get("/probe", &[]).await;
        if r.status() != StatusCode::SERVICE_UNAVAILABLE || t0.elapsed() > std::time::Duration::from_secs(10) {
            break r;
        }
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    };
    assert_eq!(r.status(), StatusCode::OK);
    let etag = r.headers()[header::ETAG].to_str().unwrap().to_string();
    let again = a.get("/probe", &[("if-none-match", &etag)]).await;
    assert!(again.status() == StatusCode::NOT_MODIFIED || again.headers()[header::ETAG] != etag.as_str());
}
