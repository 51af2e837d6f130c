//! Library errors as Python exceptions: the classes of
//! `probelight.errors` (`ProbelightError` and its subclasses, defined in
//! Python so that `ConfigError` can also be a `ValueError`), raised with the
//! library error's own message — the text the CLI prints after its context.

use std::fmt::Display;

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyType;

/// Which `probelight.errors` class an error becomes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorClass {
    /// A bad argument: out of range, wrong shape, unknown name (`ConfigError`, also a `ValueError`).
    Config,
    /// Reading, decoding or writing a probe image (`ProbeError`).
    Probe,
    /// The lighting stage: projection, window, temporal filter (`ProjectionError`).
    Projection,
    /// A mesh that does not load or a bake that fails (`BakeError`).
    Bake,
    /// A `.prt` file that does not read or write (`PrtError`).
    Prt,
    /// The renderer (GPU or CPU) (`RenderError`).
    Render,
}

impl ErrorClass {
    fn name(self) -> &'static str {
        match self {
            ErrorClass::Config => "ConfigError",
            ErrorClass::Probe => "ProbeError",
            ErrorClass::Projection => "ProjectionError",
            ErrorClass::Bake => "BakeError",
            ErrorClass::Prt => "PrtError",
            ErrorClass::Render => "RenderError",
        }
    }
}

/// The Python exception of class `class` with `error`'s message.
pub fn raise(class: ErrorClass, error: impl Display) -> PyErr {
    let message = error.to_string();
    Python::attach(|py| {
        let ty =
            py.import("probelight.errors").and_then(|m| m.getattr(class.name())).and_then(|c| c.cast_into::<PyType>().map_err(PyErr::from));
        match ty {
            Ok(ty) => PyErr::from_type(ty, message),
            // only when the extension is imported outside its package
            Err(_) => PyRuntimeError::new_err(message),
        }
    })
}

/// A `ConfigError` with `message`.
pub fn config(message: impl Display) -> PyErr {
    raise(ErrorClass::Config, message)
}
