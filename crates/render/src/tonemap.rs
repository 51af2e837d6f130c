//! Display transform: exposure, tone curve, sRGB encoding.
//!
//! ```text
//! display = srgb_oetf( curve( 2^EV · linear ) )
//! ```
//!
//! * Exposure `EV` in stops: the linear radiance is multiplied by `2^EV`.
//! * Curves ([`ToneCurve`]): `clamp` (none, values above 1 clip) or `filmic`,
//!   the ACES filmic fit of Narkowicz (*ACES Filmic Tone Mapping Curve*, 2015):
//!   `f(x) = x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14)`, applied per channel
//!   (it maps 0 → 0, is monotonic, and its asymptote is 2.51/2.43 ≈ 1.03, so
//!   the brightest highlights clip softly; note it
//!   folds in the ~0.6 exposure of the reference ACES RRT+ODT, so mid grey
//!   0.18 lands at 0.27 rather than 0.18).
//! * sRGB encoding (IEC 61966-2-1): `12.92·c` for `c ≤ 0.0031308`, else
//!   `1.055·c^(1/2.4) − 0.055`, then quantised with round-half-up to 8 bits.
//!
//! EXR output never goes through this: it stores linear radiance.

use std::str::FromStr;

use crate::RenderError;

/// The tone curve applied after exposure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ToneCurve {
    /// No curve: values clip at 1.
    #[default]
    Clamp,
    /// Narkowicz's ACES filmic fit (module docs).
    Filmic,
}

impl FromStr for ToneCurve {
    type Err = RenderError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "clamp" | "none" | "srgb" | "linear" => Ok(Self::Clamp),
            "filmic" | "aces" => Ok(Self::Filmic),
            _ => Err(RenderError::BadOption(format!("unknown tone curve {s:?}: expected clamp or filmic"))),
        }
    }
}

/// Exposure and tone curve.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DisplayTransform {
    /// Exposure in stops (EV): linear values are scaled by `2^exposure`.
    pub exposure: f32,
    /// Tone curve.
    pub curve: ToneCurve,
}

/// Narkowicz 2015 ACES filmic fit (module docs), for `x ≥ 0`.
#[inline]
pub fn aces_filmic(x: f32) -> f32 {
    let x = x.max(0.0);
    (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14)
}

/// The sRGB opto-electronic transfer function (IEC 61966-2-1) on `[0, 1]`.
#[inline]
pub fn srgb_oetf(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

impl DisplayTransform {
    /// One linear channel value to an encoded display value in `[0, 1]`.
    #[inline]
    pub fn apply(&self, linear: f32) -> f32 {
        let x = if linear.is_finite() {
            linear * self.exposure.exp2()
        } else if linear > 0.0 {
            f32::MAX
        } else {
            0.0
        };
        let t = match self.curve {
            ToneCurve::Clamp => x,
            ToneCurve::Filmic => aces_filmic(x),
        };
        srgb_oetf(t)
    }

    /// One linear channel to 8 bits (round half up).
    #[inline]
    pub fn apply_u8(&self, linear: f32) -> u8 {
        (self.apply(linear) * 255.0 + 0.5) as u8
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_reference_values() {
        // IEC 61966-2-1 table points; continuity at the knee
        assert_eq!(srgb_oetf(0.0), 0.0);
        assert!((srgb_oetf(1.0) - 1.0).abs() < 1e-6);
        assert!((srgb_oetf(0.18) - 0.461_356).abs() < 1e-5);
        let k = 0.003_130_8f32;
        assert!((12.92 * k - (1.055 * k.powf(1.0 / 2.4) - 0.055)).abs() < 1e-6);
    }

    #[test]
    fn exposure_is_stops() {
        let t = DisplayTransform { exposure: 1.0, curve: ToneCurve::Clamp };
        assert_eq!(t.apply(0.25), srgb_oetf(0.5));
        assert_eq!(DisplayTransform { exposure: -2.0, curve: ToneCurve::Clamp }.apply(2.0), srgb_oetf(0.5));
        assert_eq!(t.apply_u8(10.0), 255);
        assert_eq!(t.apply_u8(-1.0), 0);
        assert_eq!(t.apply_u8(f32::NAN), 0);
        assert_eq!(t.apply_u8(f32::INFINITY), 255);
    }

    #[test]
    fn filmic_is_monotonic_and_bounded() {
        assert_eq!(aces_filmic(0.0), 0.0);
        assert!((aces_filmic(0.18) - 0.2669).abs() < 1e-3, "{}", aces_filmic(0.18));
        let mut prev = 0.0;
        for k in 1..2000 {
            let v = aces_filmic(k as f32 * 0.05);
            assert!(v > prev && v < 1.04, "{v}");
            prev = v;
        }
        // asymptote 2.51 / 2.43
        assert!((aces_filmic(1e6) - 2.51 / 2.43).abs() < 1e-3);
    }
}
