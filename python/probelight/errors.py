"""The exceptions probelight raises.

Every error from the library is a :class:`ProbelightError`; its message is
the one ``probelight`` (the CLI) prints for the same problem, after the
CLI's own context (``error: opening the probe frames: <message>``).
"""

from __future__ import annotations

__all__ = [
    "ProbelightError",
    "ConfigError",
    "ProbeError",
    "ProjectionError",
    "BakeError",
    "PrtError",
    "RenderError",
]


class ProbelightError(Exception):
    """Base class of every probelight error."""


class ConfigError(ProbelightError, ValueError):
    """A bad argument: out of range, wrong array shape, unknown name or a
    combination that does not go together (also a :class:`ValueError`)."""


class ProbeError(ProbelightError):
    """A probe image that cannot be read, decoded or written (the message
    names the file), or a sequence without frames."""


class ProjectionError(ProbelightError):
    """The lighting stage failed: a mapping that does not fit the frame,
    frames of different sizes in one sequence, a temporal filter error."""


class BakeError(ProbelightError):
    """A mesh that does not load or validate, or a bake that fails (e.g. a
    ray-casting backend that is not installed)."""


class PrtError(ProbelightError):
    """A ``.prt`` file that cannot be read (bad magic, version, checksum,
    truncation) or written."""


class RenderError(ProbelightError):
    """The renderer failed (invalid scene or size, GPU device errors), or
    ``device="gpu"`` without an adapter."""
