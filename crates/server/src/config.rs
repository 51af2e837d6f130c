//! The server's configuration: where it listens, who may connect, and the
//! limits that keep one client from hurting the others.

use std::net::SocketAddr;
use std::time::Duration;

use probelight_lighting::LightingConfig;
use probelight_sh::convention::{Convention, Kind};

use crate::probe_image::ProbeImageConfig;
use crate::protocol::MAX_CLIENT_MESSAGE;
use crate::ServerError;

/// Per-connection limits (PROTOCOL.md, "Delivery").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Most WebSocket clients at once; an upgrade beyond is answered `503`.
    pub max_clients: usize,
    /// Largest client message (bytes); larger closes the connection with 1009.
    pub max_message: usize,
    /// A send that takes longer (the client's socket accepts nothing) drops the client.
    pub send_timeout: Duration,
    /// A client from which nothing (not even a pong to the server's pings,
    /// sent every third of this) arrives for this long is dropped.
    pub idle_timeout: Duration,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_clients: 4096,
            max_message: MAX_CLIENT_MESSAGE,
            send_timeout: Duration::from_secs(10),
            idle_timeout: Duration::from_secs(60),
        }
    }
}

/// Everything [`crate::Server::bind`] needs besides the scene and the source.
#[derive(Debug, Clone)]
pub struct ServerConfig {
    /// Address to listen on (port 0: an ephemeral port, see [`crate::Server::local_addr`]).
    pub addr: SocketAddr,
    /// Token every endpoint but `/health` requires (`None`: open).
    pub token: Option<String>,
    /// Origins (`scheme://host[:port]`, or `*`) allowed to open the
    /// WebSocket besides the server's own.
    pub allowed_origins: Vec<String>,
    /// Connection limits.
    pub limits: Limits,
    /// The lighting stage.
    pub lighting: LightingConfig,
    /// Convention of the published default (clients may subscribe to another).
    pub convention: Convention,
    /// Kind of the published default.
    pub kind: Kind,
    /// The `/probe` image.
    pub probe: ProbeImageConfig,
    /// Loop a finite probe sequence (a server runs until stopped).
    pub looping: bool,
}

impl ServerConfig {
    /// A configuration on `addr` with every other field at its default.
    pub fn new(addr: SocketAddr) -> Self {
        ServerConfig {
            addr,
            token: None,
            allowed_origins: Vec::new(),
            limits: Limits::default(),
            lighting: LightingConfig::default(),
            convention: Convention::Probelight,
            kind: Kind::Radiance,
            probe: ProbeImageConfig::default(),
            looping: true,
        }
    }

    /// Checks what does not need the network: a token is required off
    /// loopback, token characters, limits' ranges.
    pub fn check(&self) -> Result<(), ServerError> {
        if !self.addr.ip().is_loopback() && self.token.is_none() {
            return Err(ServerError::Config(format!("listening on {} (not loopback) needs a token", self.addr.ip())));
        }
        if let Some(t) = &self.token {
            if t.len() < 8 || !t.bytes().all(|b| b.is_ascii_alphanumeric() || b"-._~".contains(&b)) {
                return Err(ServerError::Config(
                    "the token must be at least 8 characters of A-Z a-z 0-9 - . _ ~ (it travels in URLs)".into(),
                ));
            }
        }
        let l = &self.limits;
        if l.max_clients == 0 {
            return Err(ServerError::Config("max clients must be at least 1".into()));
        }
        if l.max_message < 64 {
            return Err(ServerError::Config(format!("max message size {} is below 64 bytes", l.max_message)));
        }
        if l.send_timeout.is_zero() || l.idle_timeout.is_zero() {
            return Err(ServerError::Config("timeouts must be positive".into()));
        }
        self.probe.check()
    }
}
