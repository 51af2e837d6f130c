"""Spherical-harmonic math on numpy arrays (probelight's conventions: see
:mod:`probelight`): basis evaluation, evaluation of lighting, rotation,
windows, the clamped-cosine convolution, conversion between engines'
conventions, and reconstruction of lighting into a probe image."""

from __future__ import annotations

from ._native import sh as _sh

eval_basis = _sh.eval_basis
evaluate = _sh.evaluate
rotate = _sh.rotate
window = _sh.window
irradiance = _sh.irradiance
convert = _sh.convert
to_radiance = _sh.to_radiance
reconstruct = _sh.reconstruct

__all__ = ["eval_basis", "evaluate", "rotate", "window", "irradiance", "convert", "to_radiance", "reconstruct"]
