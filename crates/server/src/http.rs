//! The router: the fixed endpoints of PROTOCOL.md.
//!
//! | path | handler |
//! |---|---|
//! | `/`, `/<file>` | the embedded web client ([`crate::web`]) |
//! | `/ws` | WebSocket upgrade → [`crate::client::run`] |
//! | `/scene.glb` | `probelight_transfer::export::gltf_bytes` of the scene (built once) |
//! | `/scene.json` | the [`Description`](crate::protocol::Description) |
//! | `/probe` | the latest `/probe` image (RGBE), `ETag` = its frame index |
//! | `/health` | `200 ok` while the pipeline runs (no token) |
//! | `/metrics` | [`crate::metrics`] |
//!
//! Every route but `/health` passes the token check ([`crate::auth`]);
//! `/ws` also the Origin check and the client limit.

use std::sync::Arc;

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

/// Hard cap on one WebSocket message/frame in the transport (bytes): far
/// above the protocol's 1 KiB, so that messages between the two are read
/// whole and refused with a clean close 1009 by the client task.
const TRANSPORT_MAX: usize = 64 * 1024;

/// The router on `state`.
pub fn router(state: Arc<AppState>) -> Router {
    let guarded = Router::new()
        .route("/ws", get(ws))
        .route("/scene.glb", get(scene_glb))
        .route("/scene.json", get(scene_json))
        .route("/probe", get(probe))
        .route("/metrics", get(metrics))
        .fallback(crate::web::serve)
        // `layer`, not `route_layer`: the fallback (static files) is guarded too
        .layer(middleware::from_fn_with_state(state.clone(), require_token));
    Router::new().route("/health", get(health)).merge(guarded).with_state(state)
}

async fn require_token(State(state): State<Arc<AppState>>, req: Request, next: Next) -> Response {
    if authorized(state.token.as_deref(), req.headers(), req.uri()) {
        next.run(req).await
    } else {
        state.metrics.rejected(Rejection::Unauthorized);
        let mut r = (StatusCode::UNAUTHORIZED, "401 unauthorized: give the token as ?token=… or Authorization: Bearer …\n").into_response();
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

async fn ws(State(state): State<Arc<AppState>>, headers: HeaderMap, upgrade: WebSocketUpgrade) -> Response {
    if !origin_allowed(&headers, &state.allowed_origins) {
        state.metrics.rejected(Rejection::Origin);
        return text(StatusCode::FORBIDDEN, "403 forbidden: this Origin may not open the stream (see --allow-origin)\n".into());
    }
    let Some(slot) = ClientSlot::acquire(&state.clients, state.limits.max_clients) else {
        state.metrics.rejected(Rejection::Full);
        return text(StatusCode::SERVICE_UNAVAILABLE, format!("503: {} clients connected, the maximum\n", state.limits.max_clients));
    };
    upgrade
        .max_message_size(TRANSPORT_MAX)
        .max_frame_size(TRANSPORT_MAX)
        .on_failed_upgrade(|_| ())
        .on_upgrade(move |socket| crate::client::run(socket, state, slot))
}
