//! `probelight serve`: the live lighting of a light probe streamed to any
//! number of clients over HTTP and WebSocket. The wire format is specified
//! in `crates/server/PROTOCOL.md` (version 1) and implemented by
//! [`protocol`]; [`vectors`] are its test vectors. [`publisher`] runs the
//! one lighting pipeline on its own thread and publishes the latest frame
//! into a `tokio::sync::watch`; [`probe_image`] makes the `/probe` lat-long;
//! [`metrics`] counts.

#![deny(rustdoc::broken_intra_doc_links)]

pub mod metrics;
pub mod probe_image;
pub mod protocol;
pub mod publisher;
pub mod vectors;

pub use probe_image::ProbeImageConfig;

/// Errors of the server.
#[derive(Debug, thiserror::Error)]
pub enum ServerError {
    /// An invalid setting (names it).
    #[error("{0}")]
    Config(String),
    /// The listening socket could not be bound.
    #[error("binding {addr}: {source}")]
    Bind {
        /// The address asked for.
        addr: std::net::SocketAddr,
        /// Why.
        source: std::io::Error,
    },
    /// The lighting pipeline could not start.
    #[error("lighting pipeline: {0}")]
    Pipeline(String),
    /// A socket or serving error.
    #[error("{0}")]
    Io(String),
}
