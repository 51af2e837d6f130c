//! One WebSocket client: a task that sends the hello, then the latest
//! frame whenever the publisher's slot changes, and reads the client's
//! control messages.
//!
//! ```text
//! loop select {
//!   frame slot changed (not paused) → take the latest Arc<PublishedFrame>, send its message
//!                                     (bounded by the send timeout; skipped = seq gap)
//!   client message                  → subscribe / pause / resume, else close 1008 / 1009
//!   ping timer (idle/3)             → ping; nothing received for the idle timeout → drop
//!   shutdown                        → close 1001
//! }
//! ```
//!
//! A slow client blocks only its own task, inside its own send: the slot
//! is overwritten meanwhile, so when the send finishes the task takes the
//! newest frame and the ones in between count as skipped. Nothing is ever
//! queued per client beyond the one message being written.

use std::sync::Arc;
use std::time::Instant;

use axum::extract::ws::{CloseFrame, Message, WebSocket};
use probelight_sh::convention::{Convention, Kind};
use tokio::sync::watch;
use tokio::time::{interval_at, timeout, MissedTickBehavior};

use crate::metrics::Disconnect;
use crate::protocol::{hello_json, parse_client, ClientMessage, Description};
use crate::server::AppState;

/// WebSocket close codes (RFC 6455 §7.4.1).
pub mod close_code {
    /// Going away: the server shuts down.
    pub const GOING_AWAY: u16 = 1001;
    /// Policy violation: a message that is not one of the control messages.
    pub const POLICY: u16 = 1008;
    /// Message too big.
    pub const TOO_BIG: u16 = 1009;
}

/// The description as one client sees it (its convention, kind, order).
fn description_for(base: &Description, order: usize, convention: Convention, kind: Kind) -> Description {
    Description {
        order: convention.output_order(kind, order),
        convention: convention.name().into(),
        kind: kind.name().into(),
        ..base.clone()
    }
}

/// Runs one client until it leaves, misbehaves or the server stops;
/// `_slot` (the client-count guard) is released when it returns.
pub async fn run(mut socket: WebSocket, state: Arc<AppState>, _slot: crate::server::ClientSlot) {
    state.metrics.client_connected();
    let why = session(&mut socket, &state).await;
    state.metrics.client_disconnected(why);
}

async fn close(socket: &mut WebSocket, state: &AppState, code: u16, reason: String) {
    let frame = CloseFrame { code, reason: reason.into() };
    let _ = timeout(state.limits.send_timeout, socket.send(Message::Close(Some(frame)))).await;
}

async fn session(socket: &mut WebSocket, state: &AppState) -> Disconnect {
    let limits = state.limits;
    let (mut convention, mut kind) = (state.default_convention, state.default_kind);
    let order = state.description.order;
    let mut frames = state.frames.clone();
    frames.mark_changed();
    let mut shutdown: watch::Receiver<bool> = state.shutdown.clone();
    let mut paused = false;
    let mut last_seq: Option<u64> = None;
    let mut last_heard = Instant::now();
    let ping_every = limits.idle_timeout / 3;
    let mut ping = interval_at(tokio::time::Instant::now() + ping_every, ping_every);
    ping.set_missed_tick_behavior(MissedTickBehavior::Delay);

    let hello = hello_json(&description_for(&state.description, order, convention, kind));
    match timeout(limits.send_timeout, socket.send(Message::Text(hello.into()))).await {
        Ok(Ok(())) => {}
        Ok(Err(_)) => return Disconnect::Error,
        Err(_) => return Disconnect::SendTimeout,
    }
    loop {
        tokio::select! {
            changed = frames.changed(), if !paused => {
                if changed.is_err() {
                    // the publisher is gone: the server is stopping
                    close(socket, state, close_code::GOING_AWAY, "server shutting down".into()).await;
                    return Disconnect::Shutdown;
                }
                let Some(frame) = frames.borrow_and_update().clone() else { continue };
                let skipped = last_seq.map_or(0, |s| frame.seq.saturating_sub(s + 1));
                last_seq = Some(frame.seq);
                let msg = frame.message(convention, kind);
                match timeout(limits.send_timeout, socket.send(Message::Binary(msg))).await {
                    Ok(Ok(())) => state.metrics.frame_sent(frame.published.elapsed(), skipped),
                    Ok(Err(_)) => return Disconnect::Closed,
                    Err(_) => return Disconnect::SendTimeout,
                }
            }
            msg = socket.recv() => {
                last_heard = Instant::now();
                let text = match msg {
                    None => return Disconnect::Closed,
                    Some(Err(e)) => {
                        let too_big = matches!(
                            std::error::Error::source(&e).and_then(|s| s.downcast_ref::<tungstenite::Error>()),
                            Some(tungstenite::Error::Capacity(_))
                        );
                        if too_big {
                            close(socket, state, close_code::TOO_BIG, format!("message over {} bytes", limits.max_message)).await;
                            return Disconnect::TooBig;
                        }
                        return Disconnect::Error;
                    }
                    Some(Ok(Message::Close(_))) => return Disconnect::Closed,
                    Some(Ok(Message::Ping(_) | Message::Pong(_))) => continue,
                    Some(Ok(Message::Binary(_))) => {
                        close(socket, state, close_code::POLICY, "binary messages are not accepted".into()).await;
                        return Disconnect::Policy;
                    }
                    Some(Ok(Message::Text(t))) => t,
                };
                if text.len() > limits.max_message {
                    close(socket, state, close_code::TOO_BIG, format!("message of {} bytes, at most {}", text.len(), limits.max_message)).await;
                    return Disconnect::TooBig;
                }
                match parse_client(text.as_str()) {
                    Ok(ClientMessage::Pause) => paused = true,
                    Ok(ClientMessage::Resume) => {
                        if paused {
                            paused = false;
                            frames.mark_changed();
                        }
                    }
                    Ok(ClientMessage::Subscribe { convention: c, kind: k }) => {
                        (convention, kind) = (c, k);
                        let hello = hello_json(&description_for(&state.description, order, convention, kind));
                        match timeout(limits.send_timeout, socket.send(Message::Text(hello.into()))).await {
                            Ok(Ok(())) => {}
                            Ok(Err(_)) => return Disconnect::Closed,
                            Err(_) => return Disconnect::SendTimeout,
                        }
                    }
                    Err(e) => {
                        let mut reason = e.to_string();
                        // a close reason is at most 123 bytes (RFC 6455 §5.5)
                        while reason.len() > 120 {
                            reason.pop();
                        }
                        close(socket, state, close_code::POLICY, reason).await;
                        return Disconnect::Policy;
                    }
                }
            }
            _ = ping.tick() => {
                if last_heard.elapsed() >= limits.idle_timeout {
                    close(socket, state, close_code::POLICY, "idle timeout".into()).await;
                    return Disconnect::Idle;
                }
                match timeout(limits.send_timeout, socket.send(Message::Ping(Default::default()))).await {
                    Ok(Ok(())) => {}
                    Ok(Err(_)) => return Disconnect::Closed,
                    Err(_) => return Disconnect::SendTimeout,
                }
            }
            _ = shutdown.changed() => {
                close(socket, state, close_code::GOING_AWAY, "server shutting down".into()).await;
                return Disconnect::Shutdown;
            }
        }
    }
}
