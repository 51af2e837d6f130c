//! How the binary reports an error: one line, `error: ` and the anyhow
//! chain joined by `: ` (what was being done, then why), with
//!
//! * repetition removed: a library error whose `Display` already includes
//!   its source (`"x.prt": No such file …` over the `io::Error` itself) is
//!   not followed by the source again, and a path the line already named
//!   is not named again at the start of a deeper message;
//! * the operating system's `(os error N)` suffix dropped (the text before
//!   it is the cause);
//! * control characters escaped (`\x1b`, `\n`, `\u{9b}`): bytes quoted
//!   from a hostile input file never reach the terminal raw, and the
//!   message stays on one line.
//!
//! A closed standard output (`probe info … | head`) is not an error: see
//! [`is_broken_pipe`].

/// The one-line message of `e` (without the `error: ` prefix).
pub fn one_line(e: &anyhow::Error) -> String {
    let chain: Vec<String> = e.chain().map(|c| strip_os_error(&c.to_string())).collect();
    let mut line = String::new();
    let mut previous: Option<&str> = None;
    for msg in &chain {
        // the source is already part of the message above it
        if previous.is_some_and(|p| p.ends_with(msg.as_str()) || p.contains(&format!(": {msg}"))) {
            previous = Some(msg.as_str());
            continue;
        }
        let mut shown = msg.as_str();
        // `"x.prt": cause` below `writing "x.prt"`: the path once
        while let Some((head, rest)) = shown.split_once(": ") {
            let bare = head.trim_matches('"');
            // or `frame pattern "x": cause` below `output pattern "x"`: the quoted name is known
            let quoted = head.split('"').nth(1).filter(|q| !q.is_empty() && head.matches('"').count() == 2);
            if (!bare.is_empty() && line.contains(bare)) || quoted.is_some_and(|q| line.contains(&format!("\"{q}\""))) {
                shown = rest;
            } else {
                break;
            }
        }
        if !line.is_empty() {
            line.push_str(": ");
        }
        line.push_str(shown);
        previous = Some(msg.as_str());
    }
    escape_controls(&line)
}

/// The cause of an I/O error, without `(os error N)`.
pub fn io_cause(e: &std::io::Error) -> String {
    strip_os_error(&e.to_string())
}

/// `s` without the ` (os error N)` the standard library appends.
fn strip_os_error(s: &str) -> String {
    let mut out = s.to_string();
    while let Some(start) = out.find(" (os error ") {
        let Some(len) = out[start..].find(')') else { break };
        out.replace_range(start..start + len + 1, "");
    }
    out
}

/// `s` with every control character (C0, DEL, C1) written as an escape.
pub fn escape_controls(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
            if (c as u32) < 0x80 && !matches!(c, '\n' | '\r' | '\t') {
                // escape_default writes \u{1b}: say \x1b, as terminals document it
                let n = out.rfind("\\u{").expect("just written");
                out.truncate(n);
                out.push_str(&format!("\\x{:02x}", c as u32));
            }
        } else {
            out.push(c);
        }
    }
    out
}

/// Whether `e` comes from writing to a closed pipe (`EPIPE`): the reader
/// went away (`| head`), which ends the command quietly with status 0.
pub fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| c.downcast_ref::<std::io::Error>().is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe))
}

#[cfg(test)]
mod tests {
    use super::*;
    use anyhow::Context;

    #[test]
    fn a_path_and_a_cause_appear_once() {
        let io = std::io::Error::from_raw_os_error(2);
        // the library error names the path and includes its source
        let lib = probelight_probe::ProbeError::Io { path: "x.prt".into(), source: io };
        let e = Err::<(), _>(lib).context("writing \"x.prt\"").unwrap_err();
        assert_eq!(one_line(&e), "writing \"x.prt\": No such file or directory");
        let e = anyhow::anyhow!("out of memory").context("out of memory");
        assert_eq!(one_line(&e), "out of memory");
        let e = anyhow::anyhow!("frame pattern \"f.exr\": no %d conversion").context("output pattern \"f.exr\"");
        assert_eq!(one_line(&e), "output pattern \"f.exr\": no %d conversion");
        let e = anyhow::anyhow!("bad magic").context("reading \"a b.prt\"");
        assert_eq!(one_line(&e), "reading \"a b.prt\": bad magic");
    }

    #[test]
    fn control_characters_are_escaped() {
        let e = anyhow::anyhow!("bad header line \"\u{1b}[31mred\nnext\u{9b}\u{7f}\"");
        assert_eq!(one_line(&e), "bad header line \"\\x1b[31mred\\nnext\\u{9b}\\x7f\"");
    }
}
