//! Frame sources: where the frames of a light-probe sequence come from.
//!
//! A [`FrameSource`] yields [`Frame`]s, each decoded and sanitised (see
//! [`crate::sanitize`]), from one of:
//!
//! * an explicit list of files ([`FrameSource::files`]);
//! * a printf pattern such as `frame_%04d.exr` or `f%d.hdr`
//!   ([`FrameSource::pattern`]): the directory is listed, the file names the
//!   pattern produces exactly are collected (`%04d` matches `frame_0007` and
//!   `frame_12345`, not `frame_07`), and the frames run **from the lowest
//!   index found upwards until the first missing index**. Files after a gap
//!   are not read; [`FrameSource::skipped`] counts them so a caller can warn.
//!   (ffmpeg's image2 demuxer instead starts at 0–4; starting at the lowest
//!   index also accepts sequences numbered from 1 or 1001.)
//! * a directory ([`FrameSource::directory`]): every file with an image
//!   extension (`exr`, `hdr`, `pic`, `rgbe`, `pfm`; case-insensitive; dot
//!   files, such as the temporaries of [`crate::io::write_atomic`], skipped) in
//!   *natural* order ([`natural_cmp`]: `frame2` < `frame10`);
//! * a raw `f32` stream ([`FrameSource::raw`], [`FrameSource::stdin`]) of
//!   known frame size and [`RawFormat`].
//!
//! [`FrameSource::open`] picks one from a command-line argument.
//!
//! Errors name the file or stream: an empty sequence, a missing or
//! undecodable file, a frame whose size differs from the first frame's. A
//! source stops (yields `None`) after its first error.
//!
//! [`FrameSource::prefetch`] decodes ahead on a background thread through a
//! bounded channel, so decoding frame `n + 1` overlaps the caller's work
//! on frame `n`.

use std::cmp::Ordering;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::thread::JoinHandle;

use crate::io::raw::{RawFormat, RawReader};
use crate::io::{ImageFormat, ImageReader};
use crate::sanitize::{sanitize, SanitizeStats};
use crate::{HdrImage, ProbeError};

/// One decoded, sanitised frame.
#[derive(Debug, Clone)]
pub struct Frame {
    /// Position in the sequence, from 0.
    pub index: usize,
    /// The file path, or `"<stream>#<index>"` (e.g. `"stdin#17"`) for raw streams.
    pub source: String,
    /// The pixels, after [`sanitize`].
    pub image: HdrImage,
    /// What [`sanitize`] replaced.
    pub stats: SanitizeStats,
}

enum Kind {
    Files(Vec<PathBuf>),
    Raw(RawReader<Box<dyn Read + Send>>),
}

/// A sequence of frames; an [`Iterator`] of `Result<Frame, ProbeError>`.
pub struct FrameSource {
    kind: Kind,
    description: String,
    next: usize,
    first_size: Option<(usize, usize)>,
    done: bool,
    skipped: usize,
    reader: ImageReader,
    spares: Vec<HdrImage>,
}

/// Most recycled buffers a source keeps.
const MAX_SPARES: usize = 4;

impl FrameSource {
    fn new(kind: Kind, description: String) -> Self {
        FrameSource {
            kind,
            description,
            next: 0,
            first_size: None,
            done: false,
            skipped: 0,
            reader: ImageReader::new(),
            spares: Vec::new(),
        }
    }

    /// Frames from these files, in this order. Every file must exist.
    pub fn files(paths: Vec<PathBuf>) -> Result<Self, ProbeError> {
        if paths.is_empty() {
            return Err(ProbeError::EmptySequence { what: "file list".into(), why: "no files given".into() });
        }
        if let Some(p) = paths.iter().find(|p| !p.is_file()) {
            return Err(match std::fs::metadata(p) {
                Ok(_) => ProbeError::Io {
                    path: p.clone(),
                    source: std::io::Error::other("not a regular file"),
                },
                Err(e) => ProbeError::io(p, e),
            });
        }
        let description = if paths.len() == 1 { paths[0].display().to_string() } else { format!("{} files", paths.len()) };
        Ok(Self::new(Kind::Files(paths), description))
    }

    /// Frames named by a printf pattern (`%d`, `%0Nd`, `%Nd`; `%%` is a
    /// literal `%`), see the [module docs](self) for which indices are used.
    pub fn pattern(pattern: &str) -> Result<Self, ProbeError> {
        let p = FramePattern::parse(pattern)?;
        let (paths, skipped) = p.resolve()?;
        let mut s = Self::new(Kind::Files(paths), pattern.to_string());
        s.skipped = skipped;
        Ok(s)
    }

    /// Every image file of a directory, in natural order.
    pub fn directory(dir: impl AsRef<Path>) -> Result<Self, ProbeError> {
        let dir = dir.as_ref();
        let mut names = Vec::new();
        for entry in std::fs::read_dir(dir).map_err(|e| ProbeError::io(dir, e))? {
            let entry = entry.map_err(|e| ProbeError::io(dir, e))?;
            let name = entry.file_name().to_string_lossy().into_owned();
            let path = entry.path();
            if !name.starts_with('.') && ImageFormat::from_extension(&path).is_some() && path.is_file() {
                names.push(name);
            }
        }
        if names.is_empty() {
            return Err(ProbeError::EmptySequence {
                what: dir.display().to_string(),
                why: "no .exr, .hdr, .pic, .rgbe or .pfm files in the directory".into(),
            });
        }
        names.sort_by(|a, b| natural_cmp(a, b));
        let paths = names.into_iter().map(|n| dir.join(n)).collect();
        Ok(Self::new(Kind::Files(paths), dir.display().to_string()))
    }

    /// Raw frames of `width × height` in `format` from `reader`; `name`
    /// (`"stdin"`, a path) names the stream in errors and frame sources.
    pub fn raw(
        reader: impl Read + Send + 'static,
        name: impl Into<String>,
        width: usize,
        height: usize,
        format: RawFormat,
    ) -> Result<Self, ProbeError> {
        let name = name.into();
        let reader = RawReader::new(Box::new(reader) as Box<dyn Read + Send>, name.clone(), width, height, format)?;
        Ok(Self::new(Kind::Raw(reader), name))
    }

    /// Raw frames from standard input.
    pub fn stdin(width: usize, height: usize, format: RawFormat) -> Result<Self, ProbeError> {
        Self::raw(std::io::stdin(), "stdin", width, height, format)
    }

    /// The source a command-line argument names: `-` is stdin (needs
    /// `raw = Some((width, height, format))`), an argument containing `%` a
    /// pattern, a directory a directory, anything else a single file.
    pub fn open(input: &str, raw: Option<(usize, usize, RawFormat)>) -> Result<Self, ProbeError> {
        if input == "-" {
            let Some((w, h, f)) = raw else {
                return Err(ProbeError::RawFormat { reason: "reading frames from stdin (-) needs the frame size".into() });
            };
            return Self::stdin(w, h, f);
        }
        if input.contains('%') {
            return Self::pattern(input);
        }
        let path = Path::new(input);
        if path.is_dir() {
            Self::directory(path)
        } else {
            Self::files(vec![path.to_path_buf()])
        }
    }

    /// Number of frames, where known (not for raw streams).
    pub fn len(&self) -> Option<usize> {
        match &self.kind {
            Kind::Files(p) => Some(p.len()),
            Kind::Raw(_) => None,
        }
    }

    /// Whether the source is known to have no frames (never, once built:
    /// empty sequences are errors).
    pub fn is_empty(&self) -> bool {
        self.len() == Some(0)
    }

    /// The files of a file-based source, in order.
    pub fn paths(&self) -> Option<&[PathBuf]> {
        match &self.kind {
            Kind::Files(p) => Some(p),
            Kind::Raw(_) => None,
        }
    }

    /// Matching files of a pattern that lie beyond the first gap in the
    /// numbering and are therefore not read (0 for other sources).
    pub fn skipped(&self) -> usize {
        self.skipped
    }

    /// What the source reads (pattern, directory, file, stream name).
    pub fn description(&self) -> &str {
        &self.description
    }

    /// Hands a frame's image back when done with it: the next frames are
    /// decoded into it instead of into fresh memory (see [`ImageReader`]).
    pub fn recycle(&mut self, image: HdrImage) {
        if self.spares.len() < MAX_SPARES {
            self.spares.push(image);
        }
    }

    /// Decodes ahead on a background thread, keeping at most `depth`
    /// decoded frames (clamped to 1..=8; 2–3 is enough to hide decode
    /// jitter) waiting in a bounded channel, plus one being decoded.
    /// Dropping the returned iterator stops the thread.
    /// [`Prefetch::recycle`] hands images back to the decode thread.
    pub fn prefetch(mut self, depth: usize) -> Prefetch {
        let len = self.len();
        let (tx, rx) = mpsc::sync_channel(depth.clamp(1, 8));
        let (recycle_tx, recycle_rx) = mpsc::channel::<HdrImage>();
        let handle = std::thread::Builder::new()
            .name("probe-decode".into())
            .spawn(move || loop {
                while let Ok(img) = recycle_rx.try_recv() {
                    self.recycle(img);
                }
                let Some(frame) = self.next() else { break };
                if tx.send(frame).is_err() {
                    break; // receiver dropped
                }
            })
            .expect("spawning the decode thread");
        Prefetch { rx: Some(rx), recycle_tx, len, handle: Some(handle) }
    }

    /// The next frame, sanitised, with the counts of replaced samples.
    fn read_next(&mut self) -> Option<Result<(String, HdrImage, SanitizeStats), ProbeError>> {
        let index = self.next;
        match &mut self.kind {
            Kind::Files(paths) => {
                let path = paths.get(index)?;
                let mut img = self.spares.pop().unwrap_or_else(|| HdrImage::new(0, 0));
                // EXR: the policy fused into the decoder's conversion
                Some(self.reader.read_sanitized_into(path, &mut img).map(|stats| (path.display().to_string(), img, stats)))
            }
            Kind::Raw(reader) => {
                let mut img = self.spares.pop().unwrap_or_else(|| HdrImage::new(0, 0));
                match reader.read_into(&mut img) {
                    Ok(true) => {
                        let stats = sanitize(&mut img);
                        Some(Ok((format!("{}#{index}", reader.name()), img, stats)))
                    }
                    Ok(false) => None,
                    Err(e) => Some(Err(e)),
                }
            }
        }
    }
}

impl Iterator for FrameSource {
    type Item = Result<Frame, ProbeError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        let result = match self.read_next() {
            None => {
                self.done = true;
                if self.next == 0 {
                    return Some(Err(ProbeError::EmptySequence {
                        what: self.description.clone(),
                        why: "the stream ended before the first frame".into(),
                    }));
                }
                return None;
            }
            Some(r) => r,
        };
        let index = self.next;
        let item = result.and_then(|(source, image, stats)| {
            let size = (image.width, image.height);
            match self.first_size {
                None => self.first_size = Some(size),
                Some((fw, fh)) if (fw, fh) != size => {
                    return Err(ProbeError::FrameSize {
                        source_name: source,
                        index,
                        width: size.0,
                        height: size.1,
                        first_width: fw,
                        first_height: fh,
                    })
                }
                Some(_) => {}
            }
            Ok(Frame { index, source, image, stats })
        });
        self.next += 1;
        if item.is_err() {
            self.done = true;
        }
        Some(item)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        match self.len() {
            Some(n) => (n.saturating_sub(self.next), Some(n.saturating_sub(self.next))),
            None => (0, None),
        }
    }
}

/// Frames decoded ahead on a background thread; see [`FrameSource::prefetch`].
pub struct Prefetch {
    rx: Option<mpsc::Receiver<Result<Frame, ProbeError>>>,
    recycle_tx: mpsc::Sender<HdrImage>,
    len: Option<usize>,
    handle: Option<JoinHandle<()>>,
}

impl Prefetch {
    /// Number of frames, where known.
    pub fn len(&self) -> Option<usize> {
        self.len
    }
    /// Whether the source is known to be empty.
    pub fn is_empty(&self) -> bool {
        self.len == Some(0)
    }
    /// Hands a frame's image back to the decode thread for reuse
    /// ([`FrameSource::recycle`]).
    pub fn recycle(&self, image: HdrImage) {
        let _ = self.recycle_tx.send(image);
    }
}

impl Iterator for Prefetch {
    type Item = Result<Frame, ProbeError>;
    fn next(&mut self) -> Option<Self::Item> {
        self.rx.as_ref()?.recv().ok()
    }
}

impl Drop for Prefetch {
    fn drop(&mut self) {
        // Dropping the receiver makes the thread's next send fail, so it ends
        // after at most the frame it is decoding.
        self.rx.take();
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

/// A parsed printf frame pattern: `prefix`, the index padded to `width`
/// with zeros (`%0Nd`) or spaces (`%Nd`), `suffix`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FramePattern {
    pattern: String,
    prefix: String,
    width: usize,
    zero_pad: bool,
    suffix: String,
}

impl FramePattern {
    /// Parses a pattern with exactly one `%d` / `%0Nd` / `%Nd` conversion.
    pub fn parse(pattern: &str) -> Result<Self, ProbeError> {
        let err = |reason: &str| ProbeError::Pattern { pattern: pattern.into(), reason: reason.into() };
        let mut prefix = String::new();
        let mut suffix = String::new();
        let mut conv: Option<(usize, bool)> = None;
        let mut chars = pattern.chars().peekable();
        while let Some(c) = chars.next() {
            let out = if conv.is_some() { &mut suffix } else { &mut prefix };
            if c != '%' {
                out.push(c);
                continue;
            }
            if chars.peek() == Some(&'%') {
                chars.next();
                out.push('%');
                continue;
            }
            if conv.is_some() {
                return Err(err("more than one frame-number conversion"));
            }
            let mut spec = String::new();
            while let Some(&d) = chars.peek().filter(|d| d.is_ascii_digit()) {
                spec.push(d);
                chars.next();
            }
            if chars.next() != Some('d') {
                return Err(err("only %d, %0Nd and %Nd conversions are supported"));
            }
            let zero_pad = spec.starts_with('0');
            let width = if spec.is_empty() { 0 } else { spec.parse().map_err(|_| err("bad field width"))? };
            if width > 32 {
                return Err(err("field width above 32"));
            }
            conv = Some((width, zero_pad));
        }
        let Some((width, zero_pad)) = conv else {
            return Err(err("no %d conversion for the frame number"));
        };
        if suffix.contains('/') || suffix.contains(std::path::MAIN_SEPARATOR) {
            return Err(err("the frame number must be in the file name, not in a directory"));
        }
        Ok(FramePattern { pattern: pattern.into(), prefix, width, zero_pad, suffix })
    }

    /// The path of frame `index`.
    pub fn format(&self, index: u64) -> String {
        let n = if self.zero_pad {
            format!("{index:0w$}", w = self.width)
        } else {
            format!("{index:w$}", w = self.width)
        };
        format!("{}{n}{}", self.prefix, self.suffix)
    }

    /// The frame index of a path the pattern produces exactly, if any.
    pub fn index_of(&self, path: &str) -> Option<u64> {
        let mid = path.strip_prefix(&self.prefix)?.strip_suffix(&self.suffix)?;
        let digits = mid.trim_start_matches(' ');
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) || digits.len() > 19 {
            return None;
        }
        let index: u64 = digits.parse().ok()?;
        (self.format(index) == path).then_some(index)
    }

    /// Lists the pattern's directory: the paths of the consecutive run from
    /// the lowest index, and how many matching files lie beyond its end.
    pub fn resolve(&self) -> Result<(Vec<PathBuf>, usize), ProbeError> {
        let (dir, file_prefix) = match self.prefix.rfind(['/', std::path::MAIN_SEPARATOR]) {
            Some(i) => (&self.prefix[..=i], &self.prefix[i + 1..]),
            None => ("", self.prefix.as_str()),
        };
        let list_dir = if dir.is_empty() { Path::new(".") } else { Path::new(dir) };
        let file_pattern = FramePattern { prefix: file_prefix.into(), ..self.clone() };
        let mut indices = Vec::new();
        let entries = std::fs::read_dir(list_dir).map_err(|e| ProbeError::io(list_dir, e))?;
        for entry in entries {
            let entry = entry.map_err(|e| ProbeError::io(list_dir, e))?;
            if let Some(i) = entry.file_name().to_str().and_then(|n| file_pattern.index_of(n)) {
                if entry.path().is_file() {
                    indices.push(i);
                }
            }
        }
        indices.sort_unstable();
        let Some(&first) = indices.first() else {
            return Err(ProbeError::EmptySequence {
                what: self.pattern.clone(),
                why: format!("no file in {} matches", list_dir.display()),
            });
        };
        let run = indices.iter().enumerate().take_while(|&(k, &i)| i == first + k as u64).count();
        let paths = indices[..run].iter().map(|&i| PathBuf::from(self.format(i))).collect();
        Ok((paths, indices.len() - run))
    }
}

/// `s` without leading `'0'`s.
fn strip_zeros(s: &[u8]) -> &[u8] {
    let z = s.iter().take_while(|&&c| c == b'0').count();
    &s[z..]
}

/// Natural ("human") order of file names: runs of ASCII digits compare as
/// numbers (`frame2` < `frame10`, `a01` = `a1` numerically), everything else
/// byte by byte; names equal in that order fall back to plain byte order
/// (so `a01` and `a1` still have a fixed order).
pub fn natural_cmp(a: &str, b: &str) -> Ordering {
    let (x, y) = (a.as_bytes(), b.as_bytes());
    let (mut i, mut j) = (0, 0);
    while i < x.len() && j < y.len() {
        if x[i].is_ascii_digit() && y[j].is_ascii_digit() {
            let (si, sj) = (i, j);
            while i < x.len() && x[i].is_ascii_digit() {
                i += 1;
            }
            while j < y.len() && y[j].is_ascii_digit() {
                j += 1;
            }
            let (na, nb) = (strip_zeros(&x[si..i]), strip_zeros(&y[sj..j]));
            let ord = na.len().cmp(&nb.len()).then_with(|| na.cmp(nb));
            if ord != Ordering::Equal {
                return ord;
            }
        } else {
            if x[i] != y[j] {
                return x[i].cmp(&y[j]);
            }
            i += 1;
            j += 1;
        }
    }
    (x.len() - i).cmp(&(y.len() - j)).then_with(|| a.cmp(b))
}
