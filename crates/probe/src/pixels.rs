//! Pixel storage of an [`HdrImage`](crate::HdrImage): an owned `Vec`, or one
//! frame of a private (copy-on-write) memory mapping of a raw frame file.
//!
//! [`Pixels`] dereferences to `[[f32; 3]]`, so code that reads or writes
//! pixels does not see the difference. A mapped frame is what makes
//! `probelight project - --raw WxH < frames.raw` zero-copy: the projection
//! reads the page cache directly instead of the kernel first copying every
//! frame into a buffer (measured: that copy alone was 44 % of the run's CPU
//! time on 2400×1200 frames; BENCHMARKS.md §3b).
//!
//! The mapping is `MAP_PRIVATE`: writing a pixel (the NaN/Inf policy of
//! [`crate::sanitize`], which rewrites only the 4 KiB blocks that hold a
//! bad sample) copies that page in memory and never reaches the file.
//! Cloning a mapped frame copies it into an owned `Vec`.

use std::fmt;
use std::ops::{Deref, DerefMut};
use std::ptr::NonNull;
use std::sync::Arc;

/// `width × height` pixels, row-major (see the [module docs](self)).
pub struct Pixels(Repr);

enum Repr {
    Owned(Vec<[f32; 3]>),
    Mapped(MappedFrame),
}

/// One frame's range of a shared private mapping.
struct MappedFrame {
    /// Keeps the mapping alive.
    _map: Arc<memmap2::MmapMut>,
    ptr: NonNull<[f32; 3]>,
    len: usize,
}

// SAFETY: a `MappedFrame` is the only handle to its range of the mapping
// (`MappedFrames` hands each range out once and `Pixels` is not `Clone`
// over the mapping), so it is owned memory like a `Vec`'s.
unsafe impl Send for MappedFrame {}
// SAFETY: as above; shared references only read.
unsafe impl Sync for MappedFrame {}

impl Pixels {
    /// Whether these pixels live in a file mapping (not an owned `Vec`).
    pub fn is_mapped(&self) -> bool {
        matches!(self.0, Repr::Mapped(_))
    }

    /// The pixels as an owned `Vec` (a copy for a mapped frame).
    pub fn into_vec(self) -> Vec<[f32; 3]> {
        match self.0 {
            Repr::Owned(v) => v,
            Repr::Mapped(m) => m.as_slice().to_vec(),
        }
    }
}

impl MappedFrame {
    fn as_slice(&self) -> &[[f32; 3]] {
        // SAFETY: `ptr .. ptr + len` is inside the live mapping (checked by
        // `MappedFrames::frame`) and aligned for f32 (the mapping is page
        // aligned and every frame offset is a multiple of 4).
        unsafe { std::slice::from_raw_parts(self.ptr.as_ptr(), self.len) }
    }
    fn as_mut_slice(&mut self) -> &mut [[f32; 3]] {
        // SAFETY: as `as_slice`, and this handle is the range's only one.
        unsafe { std::slice::from_raw_parts_mut(self.ptr.as_ptr(), self.len) }
    }
}

impl Deref for Pixels {
    type Target = [[f32; 3]];
    fn deref(&self) -> &[[f32; 3]] {
        match &self.0 {
            Repr::Owned(v) => v,
            Repr::Mapped(m) => m.as_slice(),
        }
    }
}

impl DerefMut for Pixels {
    fn deref_mut(&mut self) -> &mut [[f32; 3]] {
        match &mut self.0 {
            Repr::Owned(v) => v,
            Repr::Mapped(m) => m.as_mut_slice(),
        }
    }
}

impl From<Vec<[f32; 3]>> for Pixels {
    fn from(v: Vec<[f32; 3]>) -> Self {
        Pixels(Repr::Owned(v))
    }
}

impl FromIterator<[f32; 3]> for Pixels {
    fn from_iter<I: IntoIterator<Item = [f32; 3]>>(iter: I) -> Self {
        Pixels(Repr::Owned(iter.into_iter().collect()))
    }
}

impl Clone for Pixels {
    fn clone(&self) -> Self {
        Pixels(Repr::Owned(self.to_vec()))
    }
}

impl PartialEq for Pixels {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl PartialEq<Vec<[f32; 3]>> for Pixels {
    fn eq(&self, other: &Vec<[f32; 3]>) -> bool {
        **self == other[..]
    }
}

impl PartialEq<[[f32; 3]]> for Pixels {
    fn eq(&self, other: &[[f32; 3]]) -> bool {
        **self == *other
    }
}

impl fmt::Debug for Pixels {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&**self, f)
    }
}

impl<'a> IntoIterator for &'a Pixels {
    type Item = &'a [f32; 3];
    type IntoIter = std::slice::Iter<'a, [f32; 3]>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl<'a> IntoIterator for &'a mut Pixels {
    type Item = &'a mut [f32; 3];
    type IntoIter = std::slice::IterMut<'a, [f32; 3]>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter_mut()
    }
}

// SAFETY: `base` points into the mapping the `Arc` owns; the reader moves
// to its decode-ahead thread with it.
unsafe impl Send for MappedFrames {}

/// Consecutive raw `rgbf32le` frames of a private mapping of a file,
/// handed out once each as [`Pixels`].
pub(crate) struct MappedFrames {
    map: Arc<memmap2::MmapMut>,
    /// The mapping's base address, taken once from `&mut` (writes through
    /// the frames' pointers derive from it, not from a shared reference).
    base: NonNull<u8>,
    /// Byte offset of the next frame.
    next: usize,
    frame_bytes: usize,
}

impl MappedFrames {
    /// Maps `file` privately from byte `start` (its read position), for
    /// frames of `frame_bytes` bytes; `None` where it cannot be mapped
    /// usefully (not a regular file, empty, `start` not a multiple of 4 so
    /// samples would be misaligned, or `mmap` refused): read it instead.
    pub(crate) fn new(file: &std::fs::File, start: u64, frame_bytes: usize) -> Option<Self> {
        let meta = file.metadata().ok()?;
        if !meta.is_file() || meta.len() <= start || !start.is_multiple_of(4) || frame_bytes == 0 || !frame_bytes.is_multiple_of(12) {
            return None;
        }
        let len = usize::try_from(meta.len() - start).ok()?;
        // SAFETY: a private mapping: our writes never reach the file. The
        // file changing underneath (another process truncating it while we
        // read) is outside what the mapping can guard against, as for any
        // reader of a mapped file; `PROBELIGHT_NO_MMAP=1` reads instead.
        let mut map = unsafe { memmap2::MmapOptions::new().offset(start).len(len).map_copy(file) }.ok()?;
        #[cfg(unix)]
        {
            // frames are read front to back, once
            let _ = map.advise(memmap2::Advice::Sequential);
        }
        let base = NonNull::new(map.as_mut_ptr())?;
        Some(Self { map: Arc::new(map), base, next: 0, frame_bytes })
    }

    /// Bytes left after the frames handed out so far.
    pub(crate) fn remaining(&self) -> usize {
        self.map.len() - self.next
    }

    /// The next whole frame, or `None` when fewer than `frame_bytes` bytes
    /// are left (see [`remaining`](Self::remaining)).
    pub(crate) fn next_frame(&mut self) -> Option<Pixels> {
        if self.remaining() < self.frame_bytes {
            return None;
        }
        // SAFETY: `next + frame_bytes <= len`, so the pointer stays inside
        // the mapping, which the frame's `Arc` keeps alive; ranges never
        // overlap since `next` only grows.
        let ptr = unsafe { self.base.add(self.next) }.cast::<[f32; 3]>();
        self.next += self.frame_bytes;
        Some(Pixels(Repr::Mapped(MappedFrame { _map: Arc::clone(&self.map), ptr, len: self.frame_bytes / 12 })))
    }
}
