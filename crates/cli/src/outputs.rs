//! The one check of a command's outputs, run before any work starts (no
//! mesh loaded, no frame projected, no sample cast), so that a long bake,
//! projection or render never ends in "cannot write" and never overwrites
//! what it reads:
//!
//! * an output that *is* an input — the same file, a hard link to it or a
//!   symbolic link resolving to it — is refused: existing files are
//!   compared by `(device, inode)` (POSIX `stat(2)`: two names of one file
//!   share both), so `-o scene.prt` for the input `./scene.prt`, a hard
//!   link or a symlink are all caught; a frame pattern (`out/f_%04d.exr`)
//!   is compared with the inputs by canonical directory and file name, since
//!   its files may not exist yet;
//! * an output path that is an existing directory is refused;
//! * the output's directory must exist (single files) or be creatable
//!   (patterns and output directories, which the commands create), and a
//!   file must be creatable in it: the check creates and removes an empty
//!   probe file, which catches read-only file systems, missing permissions
//!   and full inode tables (a full disk is only seen when the data is
//!   written; `write_atomic` then leaves the final path untouched).
//!
//! Outputs that exist and are not regular files (a FIFO, `/dev/stdout`)
//! are accepted as they are: nothing is read from them.

use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

use anyhow::{bail, Result};

/// One output of a command.
#[derive(Debug, Clone, Copy)]
pub enum Output<'a> {
    /// A file in a directory that must exist.
    File(&'a Path),
    /// A file in a directory the command creates when missing.
    FileInNewDir(&'a Path),
    /// A frame pattern (`out/f_%04d.exr`, `%d` in the file name); its
    /// directory is created when missing.
    Pattern(&'a Path),
    /// A directory the command creates when missing and writes files into.
    Dir(&'a Path),
}

/// The files a command reads, for [`check`].
#[derive(Debug, Default)]
pub struct Inputs {
    files: Vec<PathBuf>,
}

impl Inputs {
    /// No inputs yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds input files (missing ones are ignored: the command's own reader reports them).
    pub fn files<P: AsRef<Path>>(mut self, paths: impl IntoIterator<Item = P>) -> Self {
        self.files.extend(paths.into_iter().map(|p| p.as_ref().to_path_buf()));
        self
    }

    /// Adds the image files of probe inputs as `--probe` takes them (files,
    /// `%d` patterns, directories; `-` is stdin and adds nothing). An input
    /// that does not resolve adds nothing here: opening it reports why.
    pub fn probe_inputs(mut self, inputs: &[String]) -> Self {
        for input in inputs {
            if let Ok(probelight_probe::sequence::Input::Files { paths, .. }) = probelight_probe::sequence::resolve(input) {
                self.files.extend(paths);
            }
        }
        self
    }
}

/// Checks every output against every input and for writability (see the
/// [module docs](self)); the first problem is the error, naming the output.
pub fn check(inputs: &Inputs, outputs: &[Output<'_>]) -> Result<()> {
    let ids: Vec<(&Path, (u64, u64))> =
        inputs.files.iter().filter_map(|p| std::fs::metadata(p).ok().map(|m| (p.as_path(), (m.dev(), m.ino())))).collect();
    for out in outputs {
        match *out {
            Output::File(p) | Output::FileInNewDir(p) => {
                if let Ok(m) = std::fs::metadata(p) {
                    if m.is_dir() {
                        bail!("output \"{}\" is a directory: give a file name", p.display());
                    }
                    if let Some((input, _)) = ids.iter().find(|(_, id)| *id == (m.dev(), m.ino())) {
                        bail!("output \"{}\" is the input \"{}\": refusing to overwrite an input", p.display(), input.display());
                    }
                    if !m.is_file() {
                        // a FIFO or a device: written in place, no temp file beside it
                        continue;
                    }
                }
                writable_dir(p, &parent(p), matches!(out, Output::FileInNewDir(_)))?;
            }
            Output::Pattern(p) => {
                let dir = parent(p);
                writable_dir(p, &dir, true)?;
                let Some(name) = p.file_name().and_then(|n| n.to_str()) else { bail!("output \"{}\" has no file name", p.display()) };
                let Ok(pattern) = probelight_probe::sequence::FramePattern::parse(name) else {
                    // no frame number: one file
                    check(inputs, &[Output::FileInNewDir(p)])?;
                    continue;
                };
                let Ok(dir) = std::fs::canonicalize(&dir) else { continue };
                for input in &inputs.files {
                    let Ok(canonical) = std::fs::canonicalize(input) else { continue };
                    let same_dir = canonical.parent() == Some(dir.as_path());
                    let name = canonical.file_name().and_then(|n| n.to_str());
                    if same_dir && name.is_some_and(|n| pattern.index_of(n).is_some()) {
                        bail!("output pattern \"{}\" names the input \"{}\": refusing to overwrite an input", p.display(), input.display());
                    }
                }
            }
            Output::Dir(d) => {
                if d.exists() && !d.is_dir() {
                    bail!("output directory \"{}\" is not a directory", d.display());
                }
                writable_dir(d, d, true)?;
            }
        }
    }
    Ok(())
}

/// `p`'s directory (`.` for a bare file name).
fn parent(p: &Path) -> PathBuf {
    match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Checks that a file can be created in `dir` (for the output `out`): when
/// `dir` is missing and `create` is set, its nearest existing ancestor is
/// checked instead (the command creates the rest).
fn writable_dir(out: &Path, dir: &Path, create: bool) -> Result<()> {
    let mut probe_dir = dir.to_path_buf();
    if !probe_dir.exists() {
        if !create {
            bail!("output \"{}\": the directory \"{}\" does not exist", out.display(), dir.display());
        }
        while !probe_dir.exists() {
            match probe_dir.parent() {
                Some(p) if !p.as_os_str().is_empty() => probe_dir = p.to_path_buf(),
                _ => probe_dir = PathBuf::from("."),
            }
        }
    }
    if !probe_dir.is_dir() {
        bail!("output \"{}\": \"{}\" is not a directory", out.display(), probe_dir.display());
    }
    let probe = probe_dir.join(format!(".probelight-write-check.{}", std::process::id()));
    match std::fs::File::create_new(&probe) {
        Ok(_) => {
            let _ = std::fs::remove_file(&probe);
            Ok(())
        }
        Err(e) => {
            bail!("output \"{}\": cannot create files in \"{}\": {}", out.display(), probe_dir.display(), crate::errors::io_cause(&e))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_input_under_any_name_is_refused() {
        let d = tempfile::tempdir().unwrap();
        let input = d.path().join("scene.prt");
        std::fs::write(&input, b"x").unwrap();
        let hard = d.path().join("hard.prt");
        std::fs::hard_link(&input, &hard).unwrap();
        let soft = d.path().join("soft.prt");
        std::os::unix::fs::symlink(&input, &soft).unwrap();
        let inputs = Inputs::new().files([&input]);
        for out in [&input, &hard, &soft] {
            let e = check(&inputs, &[Output::File(out)]).unwrap_err().to_string();
            assert!(e.contains("is the input") && e.contains("scene.prt"), "{e}");
        }
        let fresh = d.path().join("other.prt");
        check(&inputs, &[Output::File(&fresh)]).unwrap();
        assert!(!fresh.exists(), "the check writes nothing");
    }

    #[test]
    fn a_pattern_matching_an_input_is_refused() {
        let d = tempfile::tempdir().unwrap();
        let input = d.path().join("f_0003.exr");
        std::fs::write(&input, b"x").unwrap();
        let inputs = Inputs::new().files([&input]);
        // through a different spelling of the same directory
        let pattern = d.path().join(".").join("f_%04d.exr");
        let e = check(&inputs, &[Output::Pattern(&pattern)]).unwrap_err().to_string();
        assert!(e.contains("names the input"), "{e}");
        check(&inputs, &[Output::Pattern(&d.path().join("g_%04d.exr"))]).unwrap();
        check(&inputs, &[Output::Pattern(&d.path().join("new/sub/f_%04d.exr"))]).unwrap();
    }

    #[test]
    fn directories_missing_or_in_the_way_are_refused() {
        let d = tempfile::tempdir().unwrap();
        let none = Inputs::new();
        let e = check(&none, &[Output::File(d.path())]).unwrap_err().to_string();
        assert!(e.contains("is a directory"), "{e}");
        let e = check(&none, &[Output::File(&d.path().join("no/x.prt"))]).unwrap_err().to_string();
        assert!(e.contains("does not exist"), "{e}");
        check(&none, &[Output::FileInNewDir(&d.path().join("no/x.prt")), Output::Dir(&d.path().join("a/b"))]).unwrap();
        let file = d.path().join("plain");
        std::fs::write(&file, b"").unwrap();
        assert!(check(&none, &[Output::Dir(&file)]).is_err());
        assert!(check(&none, &[Output::File(&file.join("x.prt"))]).is_err());
    }
}
