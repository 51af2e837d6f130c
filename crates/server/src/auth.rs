//! Who may connect: the token (every endpoint but `/health`) and the
//! WebSocket's Origin check.
//!
//! * **Token** — `Authorization: Bearer T` (RFC 6750 §2.1) or the query
//!   parameter `token=T` (RFC 6750 §2.3; browsers cannot set headers on a
//!   WebSocket). Compared in constant time ([`constant_time_eq`]), so the
//!   response time does not tell how many leading bytes were right.
//! * **Origin** — a browser sends `Origin` on every WebSocket handshake
//!   (RFC 6455 §4.1, §10.2): a page from another site must not be able to
//!   open the stream with the user's network position (cross-site
//!   WebSocket hijacking). The upgrade is accepted when the Origin's
//!   `host[:port]` is the request's own `Host`, or the origin is listed
//!   (`--allow-origin`, `*` for any). Requests without `Origin` (non-browser
//!   clients) pass: they are not a browser acting for someone else.

use axum::http::{header, HeaderMap, Uri};

/// `a == b`, in time that depends only on the lengths.
pub fn constant_time_eq(a: &[u8], b: &[u8]) -> bool {
    let mut diff = (a.len() ^ b.len()) as u64;
    for i in 0..a.len().max(b.len()) {
        let x = a.get(i).copied().unwrap_or(0);
        let y = b.get(i).copied().unwrap_or(0);
        diff |= (x ^ y) as u64;
    }
    diff == 0
}

/// The `token` query parameter of `uri`, percent-decoded.
fn query_token(uri: &Uri) -> Option<String> {
    uri.query()?;
    let axum::extract::Query(params) = axum::extract::Query::<Vec<(String, String)>>::try_from_uri(uri).ok()?;
    params.into_iter().find(|(k, _)| k == "token").map(|(_, v)| v)
}

/// Whether the request carries `token` (module docs). With no token
/// configured, every request passes.
pub fn authorized(expected: Option<&str>, headers: &HeaderMap, uri: &Uri) -> bool {
    let Some(expected) = expected else { return true };
    let bearer = headers
        .get_all(header::AUTHORIZATION)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .filter_map(|v| v.strip_prefix("Bearer ").or_else(|| v.strip_prefix("bearer ")))
        .any(|t| constant_time_eq(t.trim().as_bytes(), expected.as_bytes()));
    bearer || query_token(uri).is_some_and(|t| constant_time_eq(t.as_bytes(), expected.as_bytes()))
}

/// Whether a WebSocket upgrade's Origin is acceptable (module docs).
pub fn origin_allowed(headers: &HeaderMap, allowed: &[String]) -> bool {
    let Some(origin) = headers.get(header::ORIGIN) else { return true };
    let Ok(origin) = origin.to_str() else { return false };
    let origin = origin.trim();
    if allowed.iter().any(|a| a == "*" || a.trim_end_matches('/').eq_ignore_ascii_case(origin)) {
        return true;
    }
    let Some(authority) = origin.strip_prefix("http://").or_else(|| origin.strip_prefix("https://")) else { return false };
    let host = headers.get(header::HOST).and_then(|h| h.to_str().ok());
    host.is_some_and(|h| h.eq_ignore_ascii_case(authority))
}

/// A random token: 32 hex digits (128 bits) from the operating system's
/// generator (`/dev/urandom`), or, where that cannot be read, from std's
/// randomly keyed SipHash over the time and process id.
pub fn random_token() -> String {
    use std::io::Read;
    let mut b = [0u8; 16];
    let ok = std::fs::File::open("/dev/urandom").and_then(|mut f| f.read_exact(&mut b)).is_ok();
    if !ok {
        use std::hash::{BuildHasher, Hasher};
        for (k, chunk) in b.chunks_mut(8).enumerate() {
            let mut h = std::collections::hash_map::RandomState::new().build_hasher();
            h.write_u128(std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos()));
            h.write_u32(std::process::id());
            h.write_usize(k);
            chunk.copy_from_slice(&h.finish().to_le_bytes());
        }
    }
    b.iter().map(|x| format!("{x:02x}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use axum::http::HeaderValue;

    #[test]
    fn constant_time_compare() {
        assert!(constant_time_eq(b"abc", b"abc"));
        assert!(!constant_time_eq(b"abc", b"abd"));
        assert!(!constant_time_eq(b"abc", b"abcd"));
        assert!(!constant_time_eq(b"", b"a"));
        assert!(constant_time_eq(b"", b""));
    }

    #[test]
    fn token_by_header_or_query() {
        let uri = |s: &str| s.parse::<Uri>().unwrap();
        let none = HeaderMap::new();
        assert!(authorized(None, &none, &uri("/scene.json")));
        assert!(!authorized(Some("secret-token"), &none, &uri("/scene.json")));
        assert!(authorized(Some("secret-token"), &none, &uri("/scene.json?token=secret-token")));
        assert!(authorized(Some("secret-token"), &none, &uri("/ws?x=1&token=secret%2Dtoken")));
        assert!(!authorized(Some("secret-token"), &none, &uri("/ws?token=secret-toke")));
        let mut h = HeaderMap::new();
        h.insert(header::AUTHORIZATION, HeaderValue::from_static("Bearer secret-token"));
        assert!(authorized(Some("secret-token"), &h, &uri("/metrics")));
        h.insert(header::AUTHORIZATION, HeaderValue::from_static("Basic secret-token"));
        assert!(!authorized(Some("secret-token"), &h, &uri("/metrics")));
    }

    #[test]
    fn origin_rules() {
        let mut h = HeaderMap::new();
        h.insert(header::HOST, HeaderValue::from_static("127.0.0.1:8080"));
        assert!(origin_allowed(&h, &[]), "no Origin: not a browser");
        h.insert(header::ORIGIN, HeaderValue::from_static("http://127.0.0.1:8080"));
        assert!(origin_allowed(&h, &[]));
        h.insert(header::ORIGIN, HeaderValue::from_static("http://evil.example"));
        assert!(!origin_allowed(&h, &[]));
        assert!(origin_allowed(&h, &["http://evil.example".into()]));
        assert!(origin_allowed(&h, &["*".into()]));
        h.insert(header::ORIGIN, HeaderValue::from_static("null"));
        assert!(!origin_allowed(&h, &[]));
    }

    #[test]
    fn tokens_are_random_hex() {
        let (a, b) = (random_token(), random_token());
        assert_eq!(a.len(), 32);
        assert!(a.bytes().all(|c| c.is_ascii_hexdigit()));
        assert_ne!(a, b);
    }
}
