//! `--convention` / `--kind`: which engine's SH numbers a coefficient file
//! holds (`probelight_sh::convention::{Convention, Kind}`; the table and the
//! engines' sources are in `probelight_sh::convention::engine`).

use anyhow::{Context, Result};
use clap::Args;
use probelight_coeffs::{CoeffsFile, Format};
use probelight_sh::convention::{convert, Convention, Kind};
use probelight_sh::RadianceSh;

/// The convention options of `project` (what to write) and `probe
/// reconstruct` (what a CSV/npy file holds).
#[derive(Args, Debug, Clone, Copy, Default)]
pub struct ConventionArgs {
    /// SH convention of the coefficients: probelight, threejs (ready for
    /// `LightProbe.sh.fromArray`, oriented as three's own loaders see the
    /// image), unity (SphericalHarmonicsL2, Skybox/Panoramic orientation),
    /// webxr (XRLightEstimate / ARCore), filament (cmgen), rh
    /// (Ramamoorthi–Hanrahan). All but probelight and filament radiance
    /// have 3 bands (9 coefficients).
    #[arg(long, default_value = "probelight")]
    pub convention: Convention,
    /// radiance (L_lm in that convention) or irradiance (pre-convolved by
    /// the clamped cosine, with 1/π and the basis constants folded in where
    /// the engine's shader expects them: unity, webxr, filament).
    #[arg(long, default_value = "radiance")]
    pub kind: Kind,
}

impl ConventionArgs {
    /// Converts every frame of `file` (probelight radiance) to this
    /// convention and kind, in place, and says on stderr what changed
    /// shape or cannot be recorded (unless `quiet`).
    pub fn apply(&self, file: &mut CoeffsFile, format: Format, quiet: bool) -> Result<()> {
        let (c, k) = (self.convention, self.kind);
        let order = c.output_order(k, file.order);
        for f in &mut file.frames {
            let sh = RadianceSh::from_vec(std::mem::take(&mut f.coefficients)).context("projected coefficients")?;
            f.coefficients = convert(&sh, c, k);
        }
        if !quiet && order != file.order {
            eprintln!(
                "note: --convention {c} --kind {k} has {order} bands: order {} {} to {order}",
                file.order,
                if order < file.order { "truncated" } else { "zero-padded" }
            );
        }
        if !quiet && (c, k) != (Convention::Probelight, Kind::Radiance) && !format.records_convention() {
            eprintln!(
                "note: .csv/.npy files do not record the convention: read them back with `probe reconstruct --convention {c} --kind {k}`"
            );
        }
        (file.order, file.convention, file.kind) = (order, c, k);
        Ok(())
    }
}
