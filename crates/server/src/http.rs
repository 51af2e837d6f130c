//! The router: the fixed endpoints of PROTOCOL.md.
//!
//! | path | handler |
//! |---|---|
//! | `/`, `/<file>` | the embedded web client ([`crate::web`]) |
//! | `/ws` | WebSocket upgrade → [`crate::client::run`] |
//! | `/scene.glb` | `probelight_transfer::export::gltf_bytes` of the scene (built once) |
//! | `/scene-materials.glb` | `probelight_transfer::export::gltf_file_bytes`: the same with the scene's glTF materials (built once) |
//! | `/scene.json` | the [`Description`](crate::protocol::Description) |
//! | `/probe` | the latest `/probe` image (RGBE), `ETag` = its frame index |
//! | `/health` | `200 ok` while the pipeline runs (no token) |
//! | `/metrics` | [`crate::metrics`] |
//!
//! Every route but `/health` passes the `Host` check (without a token)
//! and the token check ([`crate::auth`]); `/ws` also the Origin check and
//! the client limit, before the upgrade is negotiated. Every route answers
//! `GET` and `HEAD` only (else `405` with `Allow`), and every response
//! carries `X-Content-Type-Options: nosniff` (a browser must not guess a
//! script or a page from a text body, WHATWG Fetch §3.5).

use std::sync::Arc;

use axum::extract::ws::rejection::WebSocketUpgradeRejection;
use axum::extract::ws::WebSocketUpgrade;
use axum::extract::{Request, State};
use axum::http::{header, HeaderMap, HeaderValue, StatusCode};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::Router;

use crate::auth::{authorized, origin_allowed};
use crate::metrics::Rejection;
use crate::publisher::PipelineState;
use crate::server::{AppState, ClientSlot};

/// Read chunk of a client's WebSocket (bytes). tungstenite zero-fills
/// this much of its input buffer before every read attempt
/// (`FrameCodec::read_in`), and a client task attempts one after every
/// frame it sends: at the default 128 KiB that memset was half the server's
/// CPU at 1000 clients (perf, BENCHMARKS.md §8). Client messages are ≤ 1 KiB.
const READ_BUFFER: usize = 4 * 1024;

/// The router on `state`.
pub fn router(state: Arc<AppState>) -> Router {
    let guarded = Router::new()
        .route("/ws", get(ws))
        .route("/scene.glb", get(scene_glb))
        .route("/scene-materials.glb", get(scene_materials_glb))
        .route("/scene.json", get(scene_json))
        .route("/probe", get(probe))
        .route("/metrics", get(metrics))
        .fallback(crate::web::serve)
        // `layer`, not `route_layer`: the fallback (static files) is guarded too
        .layer(middleware::from_fn_with_state(state.clone(), guard));
    Router::new().route("/health", get(health)).merge(guarded).layer(middleware::map_response(nosniff)).with_state(state)
}

async fn nosniff(mut r: Response) -> Response {
    r.headers_mut().insert(header::X_CONTENT_TYPE_OPTIONS, HeaderValue::from_static("nosniff"));
    r
}

/// What a refused request's log line says about it: method and path,
/// the path cut to 80 bytes (a log line must stay a line).
fn describe(req: &Request) -> String {
    let path = req.uri().path();
    let cut = (0..=path.len().min(80)).rev().find(|&i| path.is_char_boundary(i)).unwrap_or(0);
    format!("{} {}{}", req.method(), &path[..cut], if cut < path.len() { "…" } else { "" })
}

/// Logs one refusal (rate-limited, [`crate::log::Log`]) and counts it.
pub fn refused(state: &AppState, why: Rejection, line: impl FnOnce() -> String) {
    state.metrics.rejected(why);
    state.log.note(why.label(), || format!("refused ({}): {}", why.label(), line()));
}

/// The `Host` check (without a token) and the token check (module docs).
async fn guard(State(state): State<Arc<AppState>>, req: Request, next: Next) -> Response {
    if state.token.is_none() && !state.hosts.request_allowed(req.headers(), req.uri()) {
        let host = req.headers().get(header::HOST).map(|h| String::from_utf8_lossy(h.as_bytes()).chars().take(80).collect::<String>());
        refused(&state, Rejection::Host, || format!("{} with Host {host:?}: not a name of this server (--allow-host)", describe(&req)));
        return text(
            StatusCode::FORBIDDEN,
            "403 forbidden: the Host header names another server (DNS rebinding?); list real names with --allow-host\n".into(),
        );
    }
    if authorized(state.token.as_deref(), req.headers(), req.uri()) {
        next.run(req).await
    } else {
        refused(&state, Rejection::Unauthorized, || format!("{}: no or a wrong token", describe(&req)));
        let mut r = text(StatusCode::UNAUTHORIZED, "401 unauthorized: give the token as ?token=… or Authorization: Bearer …\n".into());
        r.headers_mut().insert(header::WWW_AUTHENTICATE, HeaderValue::from_static("Bearer realm=\"probelight\""));
        r
    }
}

fn text(status: StatusCode, body: String) -> Response {
    (status, [(header::CONTENT_TYPE, "text/plain; charset=utf-8")], body).into_response()
}

async fn health(State(state): State<Arc<AppState>>) -> Response {
    let s = state.pipeline.lock().expect("state lock").clone();
    match s {
        PipelineState::Running => text(StatusCode::OK, "ok\n".into()),
        PipelineState::Finished => text(StatusCode::OK, "ok (the probe sequence ended; the last frame stays published)\n".into()),
        PipelineState::Failed(why) => text(StatusCode::SERVICE_UNAVAILABLE, format!("pipeline stopped: {why}\n")),
    }
}

async fn scene_glb(State(state): State<Arc<AppState>>) -> Response {
    ([(header::CONTENT_TYPE, "model/gltf-binary"), (header::CACHE_CONTROL, "no-cache")], state.glb.clone()).into_response()
}

async fn scene_materials_glb(State(state): State<Arc<AppState>>) -> Response {
    ([(header::CONTENT_TYPE, "model/gltf-binary"), (header::CACHE_CONTROL, "no-cache")], state.materials_glb.clone()).into_response()
}

async fn scene_json(State(state): State<Arc<AppState>>) -> Response {
    ([(header::CONTENT_TYPE, "application/json"), (header::CACHE_CONTROL, "no-cache")], state.description_json.clone()).into_response()
}

async fn probe(State(state): State<Arc<AppState>>, headers: HeaderMap) -> Response {
    let Some(p) = state.probe.borrow().clone() else {
        return text(StatusCode::SERVICE_UNAVAILABLE, "no probe frame yet\n".into());
    };
    let etag = format!("\"{}\"", p.index);
    if headers.get(header::IF_NONE_MATCH).and_then(|v| v.to_str().ok()) == Some(etag.as_str()) {
        return (StatusCode::NOT_MODIFIED, [(header::ETAG, etag)]).into_response();
    }
    (
        [(header::CONTENT_TYPE, "image/vnd.radiance".to_string()), (header::ETAG, etag), (header::CACHE_CONTROL, "no-cache".to_string())],
        p.hdr.clone(),
    )
        .into_response()
}

async fn metrics(State(state): State<Arc<AppState>>) -> Response {
    ([(header::CONTENT_TYPE, "text/plain; version=0.0.4; charset=utf-8")], state.metrics.render()).into_response()
}

/// The upgrade: Origin, then a client place, then the handshake itself
/// (whose errors, such as a plain `GET /ws`, axum answers: 400, 426).
async fn ws(
    State(state): State<Arc<AppState>>,
    headers: HeaderMap,
    upgrade: Result<WebSocketUpgrade, WebSocketUpgradeRejection>,
) -> Response {
    if !origin_allowed(&headers, &state.allowed_origins) {
        let origin = headers.get(header::ORIGIN).map(|h| String::from_utf8_lossy(h.as_bytes()).chars().take(80).collect::<String>());
        refused(&state, Rejection::Origin, || format!("WebSocket from Origin {origin:?} (--allow-origin)"));
        return text(StatusCode::FORBIDDEN, "403 forbidden: this Origin may not open the stream (see --allow-origin)\n".into());
    }
    let Some(slot) = ClientSlot::acquire(&state.clients, state.limits.max_clients) else {
        let max = state.limits.max_clients;
        refused(&state, Rejection::Full, || format!("WebSocket: {max} clients connected (--max-clients)"));
        return text(StatusCode::SERVICE_UNAVAILABLE, format!("503: {max} clients connected, the maximum\n"));
    };
    let upgrade = match upgrade {
        Ok(u) => u,
        Err(e) => return e.into_response(),
    };
    // the transport's own limit is the protocol's: a longer message is never buffered whole, and
    // the client task closes with 1009 (RFC 6455 §7.4.1)
    let max = state.limits.max_message;
    upgrade
        .read_buffer_size(READ_BUFFER)
        .max_message_size(max)
        .max_frame_size(max)
        .on_failed_upgrade(|_| ())
        .on_upgrade(move |socket| crate::client::run(socket, state, slot))
}
