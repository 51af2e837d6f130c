//! Frame sources of the live pipeline, decoded ahead on another thread.
//!
//! * [`SourceSpec::Files`] — a numbered sequence or file list (random
//!   access: the pipeline may skip or revisit frames);
//! * [`SourceSpec::Synthetic`] — the built-in synthetic probe sequence of
//!   [`probelight_probe::synth`], rendered on the fly (random access);
//! * [`SourceSpec::Memory`] — frames already in memory (shared, never
//!   copied: an application's own frames, or a benchmark that must not be
//!   bound by decoding; random access);
//! * [`SourceSpec::Stream`] — raw `f32` frames from a reader such as stdin
//!   (sequential: frames can be skipped by reading past them, never revisited),
//!   through [`probelight_probe::sequence::FrameSource::prefetch`].
//!
//! Random-access sources run a decode thread that keeps the frames
//! `k, k+1, …, k+depth−1` after the last requested frame `k` decoded (wrapping
//! around when looping), so a pipeline that plays in order never waits for a
//! decode that is shorter than its frame time, and one that drops frames
//! re-targets the thread at once instead of decoding frames nobody will see.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::PathBuf;
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::Instant;

use probelight_probe::io::raw::RawFormat;
use probelight_probe::io::ImageReader;
use probelight_probe::mapping::{Frame, MappingKind, MappingSpec};
use probelight_probe::sequence::{FrameSource, Prefetch};
use probelight_probe::synth::SynthParams;
use probelight_probe::{HdrImage, ProbeError};

use crate::LiveError;

/// Where frames come from.
pub enum SourceSpec {
    /// Image files in this order (EXR, Radiance `.hdr`, PFM), all of one size.
    Files {
        /// The files.
        paths: Vec<PathBuf>,
        /// Frames per second of the sequence.
        fps: f64,
    },
    /// The synthetic sequence as a lat-long of `width × height`.
    Synthetic {
        /// Sequence parameters (frame count, fps, …).
        params: SynthParams,
        /// Lat-long width (= 2·height for square pixels).
        width: usize,
        /// Lat-long height.
        height: usize,
    },
    /// Frames in memory, all of one size (handed out as shared
    /// references: no copy per frame).
    Memory {
        /// The frames (at least one).
        frames: Vec<Arc<HdrImage>>,
        /// Frames per second of the sequence.
        fps: f64,
        /// What they are, for messages.
        name: String,
    },
    /// Raw frames from a reader (e.g. stdin).
    Stream {
        /// The reader.
        reader: Box<dyn Read + Send>,
        /// Its name in messages (`"stdin"`).
        name: String,
        /// Frame width.
        width: usize,
        /// Frame height.
        height: usize,
        /// Sample layout of the stream.
        format: RawFormat,
        /// Nominal frames per second.
        fps: f64,
    },
}

impl std::fmt::Debug for SourceSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SourceSpec::Files { paths, fps } => write!(f, "Files({} files @ {fps} fps)", paths.len()),
            SourceSpec::Synthetic { params, width, height } => write!(f, "Synthetic({width}x{height}, {} frames)", params.frames),
            SourceSpec::Memory { frames, name, .. } => write!(f, "Memory({name}, {} frames)", frames.len()),
            SourceSpec::Stream { name, width, height, .. } => write!(f, "Stream({name}, {width}x{height})"),
        }
    }
}

/// One decoded frame handed to the pipeline.
#[derive(Debug)]
pub struct SourceFrame {
    /// Index in the sequence.
    pub index: usize,
    /// Its name (file path, `"synthetic #k"`, `"stdin#k"`).
    pub name: String,
    /// The sanitised pixels (shared: a memory source hands out its own).
    pub image: Arc<HdrImage>,
    /// Milliseconds the decode itself took (on the decode thread).
    pub decode_ms: f64,
    /// Milliseconds the caller waited for it (0 when it was decoded ahead).
    pub wait_ms: f64,
}

trait Loader: Send + 'static {
    fn load(&mut self, index: usize, into: &mut HdrImage) -> Result<String, ProbeError>;
}

struct FilesLoader {
    paths: Vec<PathBuf>,
    reader: ImageReader,
}

impl Loader for FilesLoader {
    fn load(&mut self, index: usize, into: &mut HdrImage) -> Result<String, ProbeError> {
        let path = &self.paths[index];
        self.reader.read_into(path, into)?;
        probelight_probe::sanitize::sanitize(into);
        Ok(path.display().to_string())
    }
}

struct SynthLoader {
    params: SynthParams,
    mapping: Box<dyn probelight_probe::Mapping>,
}

impl Loader for SynthLoader {
    fn load(&mut self, index: usize, into: &mut HdrImage) -> Result<String, ProbeError> {
        *into = self.params.render_frame(self.mapping.as_ref(), index);
        Ok(format!("synthetic #{index}"))
    }
}

type Slot = Result<(String, HdrImage, f64), ProbeError>;

#[derive(Default)]
struct Shared {
    /// Frame the consumer wants next (the window starts here).
    want: usize,
    looping: bool,
    done: BTreeMap<usize, Slot>,
    stop: bool,
}

struct AheadDecoder {
    len: usize,
    depth: usize,
    shared: Arc<(Mutex<Shared>, Condvar)>,
    handle: Option<JoinHandle<()>>,
}

impl AheadDecoder {
    fn new(mut loader: Box<dyn Loader>, len: usize, depth: usize) -> Self {
        let shared = Arc::new((Mutex::new(Shared::default()), Condvar::new()));
        let sh = Arc::clone(&shared);
        let handle = std::thread::Builder::new()
            .name("probe-decode-ahead".into())
            .spawn(move || {
                let (lock, cv) = &*sh;
                let mut spare = HdrImage::new(0, 0);
                loop {
                    let index = {
                        let mut s = lock.lock().expect("decode state");
                        loop {
                            if s.stop {
                                return;
                            }
                            if let Some(i) = window(s.want, depth, len, s.looping).find(|i| !s.done.contains_key(i)) {
                                break i;
                            }
                            s = cv.wait(s).expect("decode state");
                        }
                    };
                    let t0 = Instant::now();
                    let slot = loader.load(index, &mut spare).map(|name| (name, std::mem::replace(&mut spare, HdrImage::new(0, 0)), ms_since(t0)));
                    let mut s = lock.lock().expect("decode state");
                    // keep only the window (frames behind `want` will not be asked for)
                    let keep: Vec<usize> = window(s.want, depth, len, s.looping).collect();
                    s.done.retain(|k, _| keep.contains(k));
                    if keep.contains(&index) {
                        s.done.insert(index, slot);
                    }
                    cv.notify_all();
                }
            })
            .expect("spawning the decode thread");
        AheadDecoder { len, depth, shared, handle: Some(handle) }
    }

    fn get(&self, index: usize, looping: bool) -> Result<SourceFrame, LiveError> {
        let t0 = Instant::now();
        let (lock, cv) = &*self.shared;
        let mut s = lock.lock().expect("decode state");
        s.want = index;
        s.looping = looping;
        let keep: Vec<usize> = window(index, self.depth, self.len, looping).collect();
        s.done.retain(|k, _| keep.contains(k));
        cv.notify_all();
        let slot = loop {
            if let Some(slot) = s.done.remove(&index) {
                break slot;
            }
            s = cv.wait(s).expect("decode state");
        };
        drop(s);
        self.taken(index, looping, slot, t0)
    }

    /// Frame `index` if it is decoded already, without waiting.
    fn try_get(&self, index: usize, looping: bool) -> Option<Result<SourceFrame, LiveError>> {
        let t0 = Instant::now();
        let (lock, _) = &*self.shared;
        let slot = lock.lock().expect("decode state").done.remove(&index)?;
        Some(self.taken(index, looping, slot, t0))
    }

    /// Moves the window past `index` (decoding the next frames at once) and
    /// unpacks its slot.
    fn taken(&self, index: usize, looping: bool, slot: Slot, t0: Instant) -> Result<SourceFrame, LiveError> {
        let (lock, cv) = &*self.shared;
        let mut s = lock.lock().expect("decode state");
        s.want = if looping { (index + 1) % self.len } else { (index + 1).min(self.len - 1) };
        s.looping = looping;
        cv.notify_all();
        drop(s);
        let (name, image, decode_ms) = slot?;
        Ok(SourceFrame { index, name, image: Arc::new(image), decode_ms, wait_ms: ms_since(t0) })
    }
}

impl Drop for AheadDecoder {
    fn drop(&mut self) {
        let (lock, cv) = &*self.shared;
        if let Ok(mut s) = lock.lock() {
            s.stop = true;
        }
        cv.notify_all();
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

/// The indices `want, want+1, …` (at most `depth`, wrapped when looping).
fn window(want: usize, depth: usize, len: usize, looping: bool) -> impl Iterator<Item = usize> {
    let n = if looping { depth.min(len) } else { depth.min(len.saturating_sub(want)) };
    (0..n).map(move |k| if looping { (want + k) % len } else { want + k })
}

fn ms_since(t0: Instant) -> f64 {
    t0.elapsed().as_secs_f64() * 1e3
}

enum Inner {
    Random(AheadDecoder),
    Memory { frames: Vec<Arc<HdrImage>>, name: String },
    Stream { frames: Prefetch, next: usize, name: String },
}

/// An opened frame source (module docs).
pub struct LiveSource {
    inner: Inner,
    len: Option<usize>,
    fps: f64,
    size: (usize, usize),
    mapping: Option<MappingSpec>,
    frame: Frame,
    description: String,
    first: Option<SourceFrame>,
}

/// How many frames a random-access source decodes ahead.
pub const DECODE_AHEAD: usize = 3;

impl LiveSource {
    /// Opens `spec`: reads the first frame (for the size) and starts the
    /// decode thread.
    pub fn open(spec: SourceSpec) -> Result<Self, LiveError> {
        let (inner, len, fps, mapping, description) = match spec {
            SourceSpec::Files { paths, fps } => {
                check_fps(fps)?;
                // FrameSource::files validates existence and gives the error messages
                let src = FrameSource::files(paths)?;
                let paths = src.paths().expect("file source").to_vec();
                let n = paths.len();
                let d = src.description().to_string();
                let loader = FilesLoader { paths, reader: ImageReader::new() };
                (Inner::Random(AheadDecoder::new(Box::new(loader), n, DECODE_AHEAD)), Some(n), fps, None, d)
            }
            SourceSpec::Synthetic { params, width, height } => {
                check_fps(params.fps)?;
                if params.frames == 0 {
                    return Err(LiveError::BadSetting("the synthetic sequence needs at least one frame".into()));
                }
                let spec = MappingSpec::new(MappingKind::Equirect);
                let mapping = spec.build(width, height, &Frame::Default)?;
                let (n, fps) = (params.frames, params.fps);
                let d = format!("synthetic probe sequence ({width}x{height} lat-long, {n} frames)");
                let loader = SynthLoader { params, mapping };
                (Inner::Random(AheadDecoder::new(Box::new(loader), n, DECODE_AHEAD)), Some(n), fps, Some(spec), d)
            }
            SourceSpec::Memory { frames, fps, name } => {
                check_fps(fps)?;
                let Some(first) = frames.first() else {
                    return Err(LiveError::BadSetting(format!("{name}: a memory source needs at least one frame")));
                };
                let size = (first.width, first.height);
                if let Some((k, f)) = frames.iter().enumerate().find(|(_, f)| (f.width, f.height) != size || f.pixels.len() != size.0 * size.1) {
                    return Err(LiveError::BadSetting(format!(
                        "{name}: frame {k} is {}x{} but frame 0 is {}x{}",
                        f.width, f.height, size.0, size.1
                    )));
                }
                let n = frames.len();
                let d = format!("{n} frames of {}x{} in memory ({name})", size.0, size.1);
                (Inner::Memory { frames, name }, Some(n), fps, None, d)
            }
            SourceSpec::Stream { reader, name, width, height, format, fps } => {
                check_fps(fps)?;
                let src = FrameSource::raw(reader, name.clone(), width, height, format)?;
                let d = format!("raw {width}x{height} stream from {name}");
                (Inner::Stream { frames: src.prefetch(DECODE_AHEAD), next: 0, name }, None, fps, None, d)
            }
        };
        let mut s = LiveSource {
            inner,
            len,
            fps,
            size: (0, 0),
            mapping,
            frame: Frame::Default,
            description,
            first: None,
        };
        let first = s.fetch(0, false)?;
        s.size = (first.image.width, first.image.height);
        s.first = Some(first);
        Ok(s)
    }

    /// Number of frames (`None` for streams).
    pub fn len(&self) -> Option<usize> {
        self.len
    }

    /// Whether the source is known to be empty (never once opened).
    pub fn is_empty(&self) -> bool {
        self.len == Some(0)
    }

    /// Frames per second.
    pub fn fps(&self) -> f64 {
        self.fps
    }

    /// Frame size (width, height).
    pub fn size(&self) -> (usize, usize) {
        self.size
    }

    /// The mapping the source implies (lat-long for the synthetic sequence),
    /// `None` when the caller must give or guess it.
    pub fn mapping(&self) -> Option<MappingSpec> {
        self.mapping
    }

    /// The probe frame of the synthetic source ([`Frame::Default`]).
    pub fn probe_frame(&self) -> &Frame {
        &self.frame
    }

    /// What is being read.
    pub fn description(&self) -> &str {
        &self.description
    }

    /// Whether frames can be revisited (scrubbing).
    pub fn seekable(&self) -> bool {
        matches!(self.inner, Inner::Random(_) | Inner::Memory { .. })
    }

    /// Frame `index` (blocking until decoded). Streams return the next
    /// frame at or after `index` (skipping older ones), or
    /// [`LiveError::EndOfStream`].
    pub fn fetch(&mut self, index: usize, looping: bool) -> Result<SourceFrame, LiveError> {
        if let Some(f) = self.first.take() {
            if f.index == index {
                return Ok(f);
            }
        }
        match &mut self.inner {
            Inner::Random(d) => d.get(index, looping),
            Inner::Memory { frames, name } => memory_frame(frames, name, index),
            Inner::Stream { frames, next, name } => {
                let t0 = Instant::now();
                loop {
                    let Some(frame) = frames.next() else {
                        return Err(LiveError::EndOfStream(name.clone()));
                    };
                    let frame = frame?;
                    *next = frame.index + 1;
                    if frame.index >= index {
                        return Ok(SourceFrame {
                            index: frame.index,
                            name: frame.source,
                            image: Arc::new(frame.image),
                            decode_ms: 0.0,
                            wait_ms: ms_since(t0),
                        });
                    }
                    frames.recycle(frame.image);
                }
            }
        }
    }
}

impl LiveSource {
    /// Frame `index` if it can be had without waiting: decoded ahead
    /// already (files, synthetic). `None` when it is not ready yet, and
    /// always for streams (their next frame may be a frame time away).
    pub fn try_fetch(&mut self, index: usize, looping: bool) -> Option<Result<SourceFrame, LiveError>> {
        if self.first.as_ref().is_some_and(|f| f.index == index) {
            return self.first.take().map(Ok);
        }
        match &self.inner {
            Inner::Random(d) => d.try_get(index, looping),
            Inner::Memory { frames, name } => Some(memory_frame(frames, name, index)),
            Inner::Stream { .. } => None,
        }
    }
}

fn memory_frame(frames: &[Arc<HdrImage>], name: &str, index: usize) -> Result<SourceFrame, LiveError> {
    let image = frames.get(index).ok_or_else(|| LiveError::BadSetting(format!("{name}: no frame {index} (of {})", frames.len())))?;
    Ok(SourceFrame { index, name: format!("{name} #{index}"), image: Arc::clone(image), decode_ms: 0.0, wait_ms: 0.0 })
}

fn check_fps(fps: f64) -> Result<(), LiveError> {
    if fps.is_finite() && fps > 0.0 {
        Ok(())
    } else {
        Err(LiveError::BadSetting(format!("frame rate {fps} must be a number > 0")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_wraps_only_when_looping() {
        assert_eq!(window(3, 3, 5, false).collect::<Vec<_>>(), [3, 4]);
        assert_eq!(window(3, 3, 5, true).collect::<Vec<_>>(), [3, 4, 0]);
        assert_eq!(window(0, 8, 2, true).collect::<Vec<_>>(), [0, 1]);
    }

    fn synth(frames: usize) -> LiveSource {
        let params = SynthParams { frames, supersample: 1, ..SynthParams::default() };
        LiveSource::open(SourceSpec::Synthetic { params, width: 32, height: 16 }).unwrap()
    }

    /// Frames come back in any order (skips, revisits, wrap-around) and equal
    /// a direct render of the same frame.
    #[test]
    fn random_access_synthetic_frames_match_direct_rendering() {
        let mut s = synth(10);
        assert_eq!((s.len(), s.size(), s.seekable()), (Some(10), (32, 16), true));
        let params = SynthParams { frames: 10, supersample: 1, ..SynthParams::default() };
        let m = MappingSpec::new(MappingKind::Equirect).build(32, 16, &Frame::Default).unwrap();
        for &(i, looping) in &[(0, false), (1, false), (5, false), (2, false), (9, true), (0, true), (3, false)] {
            let f = s.fetch(i, looping).unwrap();
            assert_eq!(f.index, i);
            assert_eq!(f.image.pixels, params.render_frame(m.as_ref(), i).pixels, "frame {i}");
        }
    }

    /// `try_fetch` never waits: it returns a frame the decode thread has
    /// finished (the one after a fetched frame, once decoded) and `None`
    /// for one outside the decode-ahead window.
    #[test]
    fn try_fetch_returns_only_decoded_frames() {
        let mut s = synth(10);
        assert_eq!(s.fetch(0, false).unwrap().index, 0);
        assert!(s.try_fetch(8, false).is_none(), "frame 8 is beyond the window");
        let t0 = Instant::now();
        let next = loop {
            if let Some(f) = s.try_fetch(1, false) {
                break f.unwrap();
            }
            assert!(t0.elapsed().as_secs() < 20, "frame 1 never decoded");
            std::thread::sleep(std::time::Duration::from_millis(1));
        };
        assert_eq!(next.index, 1);
        // the window moved on: frame 2 comes next, by either call
        assert_eq!(s.fetch(2, false).unwrap().index, 2);
    }

    /// A memory source hands out its own frames (the same allocation),
    /// in any order, and refuses empty or mixed-size frame lists.
    #[test]
    fn memory_source_shares_its_frames() {
        let frames: Vec<Arc<HdrImage>> = (0..3).map(|k| Arc::new(HdrImage { width: 2, height: 1, pixels: vec![[k as f32; 3]; 2] })).collect();
        let mut s = LiveSource::open(SourceSpec::Memory { frames: frames.clone(), fps: 25.0, name: "test".into() }).unwrap();
        assert_eq!((s.len(), s.size(), s.seekable()), (Some(3), (2, 1), true));
        for i in [2, 0, 1, 1] {
            let f = s.fetch(i, false).unwrap();
            assert!(Arc::ptr_eq(&f.image, &frames[i]), "frame {i} was copied");
        }
        assert!(Arc::ptr_eq(&s.try_fetch(2, false).unwrap().unwrap().image, &frames[2]));
        assert!(s.fetch(3, false).is_err());
        let e = LiveSource::open(SourceSpec::Memory { frames: vec![], fps: 25.0, name: "empty".into() }).err().unwrap();
        assert!(e.to_string().contains("at least one frame"), "{e}");
        let mixed = vec![Arc::clone(&frames[0]), Arc::new(HdrImage::new(4, 2))];
        let e = LiveSource::open(SourceSpec::Memory { frames: mixed, fps: 25.0, name: "mixed".into() }).err().unwrap();
        assert!(e.to_string().contains("frame 1 is 4x2"), "{e}");
    }

    #[test]
    fn missing_files_and_bad_rates_are_errors() {
        let e = LiveSource::open(SourceSpec::Files { paths: vec!["/nonexistent/probe.exr".into()], fps: 30.0 }).err().unwrap();
        assert!(e.to_string().contains("/nonexistent/probe.exr"), "{e}");
        let params = SynthParams { fps: 0.0, ..SynthParams::default() };
        assert!(LiveSource::open(SourceSpec::Synthetic { params, width: 32, height: 16 }).is_err());
    }

    #[test]
    fn stream_skips_forward_and_ends() {
        // three 2x1 frames of f32 RGB, each pixel = frame number
        let mut bytes = Vec::new();
        for k in 0..3 {
            for _ in 0..6 {
                bytes.extend_from_slice(&(k as f32).to_le_bytes());
            }
        }
        let spec = SourceSpec::Stream {
            reader: Box::new(std::io::Cursor::new(bytes)),
            name: "test".into(),
            width: 2,
            height: 1,
            format: RawFormat::default(),
            fps: 30.0,
        };
        let mut s = LiveSource::open(spec).unwrap();
        assert!(!s.seekable());
        assert_eq!(s.fetch(0, false).unwrap().image.pixels[0], [0.0; 3]);
        let f = s.fetch(2, false).unwrap(); // frame 1 skipped
        assert_eq!((f.index, f.image.pixels[1]), (2, [2.0; 3]));
        assert!(matches!(s.fetch(3, false), Err(LiveError::EndOfStream(_))));
    }
}
