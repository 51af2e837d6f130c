//! Errors of the probe crate.
//!
//! Every error about a file names the file (`path`) and says what is wrong
//! with it; errors about a stream (raw frames on stdin) name the stream.

use std::path::PathBuf;

/// Everything that can go wrong reading, mapping or generating a probe.
#[derive(Debug, thiserror::Error)]
pub enum ProbeError {
    /// Invalid mapping parameters.
    #[error(transparent)]
    Mapping(#[from] crate::mapping::MappingError),

    /// The file does not exist.
    #[error("{}: file not found", path.display())]
    NotFound {
        /// The file asked for.
        path: PathBuf,
    },

    /// Any other operating-system error while reading or writing the file.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file being read or written.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },

    /// Not a regular file (a directory, a device such as `/dev/zero`, a
    /// pipe): refused before it is opened.
    #[error("{}: not a regular file (a directory, a device or a pipe)", path.display())]
    NotAFile {
        /// The path given.
        path: PathBuf,
    },

    /// The file asks for more than a resource limit allows
    /// ([`ImageLimits`](crate::io::ImageLimits)) or than its own size can hold.
    #[error("{}: too large: {reason}", path.display())]
    TooLarge {
        /// The file being read.
        path: PathBuf,
        /// What was declared, and the limit.
        reason: String,
    },

    /// The file ends before the data its header announces.
    #[error("{}: truncated: {reason}", path.display())]
    Truncated {
        /// The file being read.
        path: PathBuf,
        /// What was missing (offsets, byte counts).
        reason: String,
    },

    /// The header cannot be parsed or is inconsistent.
    #[error("{}: corrupt header: {reason}", path.display())]
    CorruptHeader {
        /// The file being read.
        path: PathBuf,
        /// Which field is wrong and how.
        reason: String,
    },

    /// The header is fine but the pixel data cannot be decoded.
    #[error("{}: corrupt pixel data: {reason}", path.display())]
    CorruptData {
        /// The file being read.
        path: PathBuf,
        /// What failed to decode.
        reason: String,
    },

    /// The file uses a compression method this reader cannot decode.
    #[error("{}: unsupported compression: {compression}", path.display())]
    UnsupportedCompression {
        /// The file being read.
        path: PathBuf,
        /// The compression method (as the format names it) and what is supported.
        compression: String,
    },

    /// The image does not have the channels needed for an RGB frame.
    #[error(
        "{}: wrong channel set: found [{}]; need R, G, B (A and others are ignored) or Y (grey)",
        path.display(),
        found.join(", ")
    )]
    Channels {
        /// The file being read.
        path: PathBuf,
        /// The channel names present in the file.
        found: Vec<String>,
    },

    /// A valid file using a feature this reader does not handle
    /// (deep data, subsampled channels, XYZE colour, …).
    #[error("{}: unsupported: {reason}", path.display())]
    Unsupported {
        /// The file being read.
        path: PathBuf,
        /// The feature.
        reason: String,
    },

    /// The file's magic bytes match no supported format.
    #[error(
        "{}: not a supported image (expected OpenEXR, Radiance .hdr or PFM; first bytes {magic:02x?})",
        path.display()
    )]
    UnknownFormat {
        /// The file being read.
        path: PathBuf,
        /// Its first (up to 8) bytes.
        magic: Vec<u8>,
    },

    /// [`write_image`](crate::io::write_image) was given an extension it cannot write.
    #[error("{}: cannot write this extension (supported: .exr, .pfm)", path.display())]
    UnsupportedExtension {
        /// The file to be written.
        path: PathBuf,
    },

    /// The image cannot be written (zero size, say).
    #[error("{}: cannot write: {reason}", path.display())]
    Write {
        /// The file to be written.
        path: PathBuf,
        /// Why.
        reason: String,
    },

    /// A raw frame stream ended in the middle of a frame.
    #[error("frame {frame} of {stream} is truncated: got {got} of {expected} bytes")]
    RawTruncated {
        /// The stream's name (`"stdin"` or a file path).
        stream: String,
        /// Index of the truncated frame, from 0.
        frame: usize,
        /// Bytes read for that frame.
        got: usize,
        /// Bytes a full frame has.
        expected: usize,
    },

    /// A read error on a raw frame stream.
    #[error("{stream}: {source}")]
    StreamIo {
        /// The stream's name.
        stream: String,
        /// The underlying error.
        source: std::io::Error,
    },

    /// An unknown raw pixel format name or an unusable raw frame size.
    #[error("invalid raw frame format: {reason}")]
    RawFormat {
        /// What is wrong, and what is accepted.
        reason: String,
    },

    /// A frame of a sequence differs in size from the first frame.
    #[error("{source_name}: frame {index} is {width}x{height}, but the first frame is {first_width}x{first_height}")]
    FrameSize {
        /// The frame's file path or stream name.
        source_name: String,
        /// Its index in the sequence.
        index: usize,
        /// Its width.
        width: usize,
        /// Its height.
        height: usize,
        /// The first frame's width.
        first_width: usize,
        /// The first frame's height.
        first_height: usize,
    },

    /// A sequence has no frames.
    #[error("{what}: the sequence is empty ({why})")]
    EmptySequence {
        /// The pattern, directory or list.
        what: String,
        /// Why nothing matched.
        why: String,
    },

    /// A frame source that cannot be opened as specified (a frame rate that
    /// is not a positive number, a memory source without frames or with
    /// frames of mixed sizes, stdin named twice, …).
    #[error("{what}: {reason}")]
    Source {
        /// The source (file, pattern, stream or memory source name).
        what: String,
        /// What is wrong with it.
        reason: String,
    },

    /// A frame index the source does not have.
    #[error("{what}: no frame {index} (it has {len})")]
    NoFrame {
        /// The source.
        what: String,
        /// The index asked for.
        index: usize,
        /// The number of frames it has.
        len: usize,
    },

    /// A sequential source (a raw stream) has no more frames.
    #[error("the frame stream {stream} ended")]
    EndOfStream {
        /// The stream's name.
        stream: String,
    },

    /// A malformed printf frame pattern.
    #[error("frame pattern {pattern:?}: {reason}")]
    Pattern {
        /// The pattern as given.
        pattern: String,
        /// What is wrong with it.
        reason: String,
    },
}

impl ProbeError {
    /// An [`Io`](ProbeError::Io) error, or [`NotFound`](ProbeError::NotFound)
    /// when that is what the OS says.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        let path = path.into();
        if source.kind() == std::io::ErrorKind::NotFound {
            ProbeError::NotFound { path }
        } else {
            ProbeError::Io { path, source }
        }
    }
}
