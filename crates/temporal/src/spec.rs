//! [`FilterSpec`]: the filter named on the command line.

use std::fmt;
use std::str::FromStr;

use crate::filters::{Ema, Linear, OneEuro, Passthrough, TemporalFilter};
use crate::TemporalError;

/// A temporal filter and its parameters, as written on the command line.
///
/// Grammar (`FromStr`; [`fmt::Display`] writes the same form back):
///
/// ```text
/// none
/// linear
/// ema:TAU                      TAU  > 0, seconds
/// one-euro[:MINCUTOFF[:BETA]]  MINCUTOFF > 0 Hz (default 1), BETA >= 0 (default 1)
/// gaussian:SIGMA               SIGMA > 0, seconds
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FilterSpec {
    /// No filtering.
    None,
    /// Mean of the previous and the current frame ([`Linear`]).
    Linear,
    /// Exponential smoothing with time constant `tau` seconds ([`Ema`]).
    Ema { tau: f64 },
    /// One-Euro filter ([`OneEuro`]).
    OneEuro { min_cutoff: f64, beta: f64, d_cutoff: f64 },
    /// Zero-phase Gaussian with standard deviation `sigma` seconds
    /// ([`gaussian_offline`](crate::gaussian_offline)); offline only.
    Gaussian { sigma: f64 },
}

impl FilterSpec {
    /// Default One-Euro parameters: `min_cutoff` 1 Hz, `beta` 1, `d_cutoff` 1 Hz.
    pub const ONE_EURO_DEFAULT: FilterSpec = FilterSpec::OneEuro { min_cutoff: 1.0, beta: 1.0, d_cutoff: 1.0 };

    /// Whether the filter can run frame by frame (all but `gaussian`).
    pub fn is_streaming(&self) -> bool {
        !matches!(self, FilterSpec::Gaussian { .. })
    }

    /// A fresh streaming filter, or [`TemporalError::NotStreaming`] for the
    /// zero-phase Gaussian (use [`filter_offline`](crate::filter_offline)).
    pub fn streaming(&self) -> Result<Box<dyn TemporalFilter>, TemporalError> {
        Ok(match *self {
            FilterSpec::None => Box::new(Passthrough::new()),
            FilterSpec::Linear => Box::new(Linear::new()),
            FilterSpec::Ema { tau } => Box::new(Ema::new(tau)?),
            FilterSpec::OneEuro { min_cutoff, beta, d_cutoff } => Box::new(OneEuro::new(min_cutoff, beta, d_cutoff)?),
            FilterSpec::Gaussian { .. } => return Err(TemporalError::NotStreaming("gaussian")),
        })
    }
}

fn param(filter: &'static str, name: &str, s: Option<&str>, default: Option<f64>) -> Result<f64, TemporalError> {
    match (s, default) {
        (None, Some(d)) => Ok(d),
        (None, None) => Err(TemporalError::BadParameter { filter, why: format!("missing {name}") }),
        (Some(s), _) => {
            s.trim().parse::<f64>().map_err(|e| TemporalError::BadParameter { filter, why: format!("{name} {s:?} is not a number ({e})") })
        }
    }
}

fn positive(filter: &'static str, name: &str, v: f64) -> Result<f64, TemporalError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(TemporalError::BadParameter { filter, why: format!("{name} must be a finite number > 0, got {v}") })
    }
}

impl FromStr for FilterSpec {
    type Err = TemporalError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let mut parts = s.trim().split(':');
        let name = parts.next().unwrap_or("").trim().to_ascii_lowercase();
        let a = parts.next();
        let b = parts.next();
        let extra = parts.next();
        let no_more = |filter: &'static str, n: usize, got: Option<&str>| match got {
            Some(x) => Err(TemporalError::BadParameter { filter, why: format!("takes at most {n} parameter(s), got extra {x:?}") }),
            None => Ok(()),
        };
        match name.as_str() {
            "none" | "off" => {
                no_more("none", 0, a)?;
                Ok(FilterSpec::None)
            }
            "linear" => {
                no_more("linear", 0, a)?;
                Ok(FilterSpec::Linear)
            }
            "ema" => {
                no_more("ema", 1, b)?;
                let tau = positive("ema", "time constant (s)", param("ema", "time constant in seconds (ema:SECONDS)", a, None)?)?;
                Ok(FilterSpec::Ema { tau })
            }
            "one-euro" | "oneeuro" | "1euro" => {
                no_more("one-euro", 2, extra)?;
                let min_cutoff = positive("one-euro", "MINCUTOFF (Hz)", param("one-euro", "MINCUTOFF", a, Some(1.0))?)?;
                let beta = param("one-euro", "BETA", b, Some(1.0))?;
                if !(beta.is_finite() && beta >= 0.0) {
                    return Err(TemporalError::BadParameter {
                        filter: "one-euro",
                        why: format!("BETA must be finite and >= 0, got {beta}"),
                    });
                }
                Ok(FilterSpec::OneEuro { min_cutoff, beta, d_cutoff: 1.0 })
            }
            "gaussian" | "gauss" => {
                no_more("gaussian", 1, b)?;
                let sigma = positive("gaussian", "SIGMA (s)", param("gaussian", "SIGMA in seconds (gaussian:SIGMA)", a, None)?)?;
                Ok(FilterSpec::Gaussian { sigma })
            }
            _ => Err(TemporalError::UnknownFilter(s.to_string())),
        }
    }
}

impl fmt::Display for FilterSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FilterSpec::None => write!(f, "none"),
            FilterSpec::Linear => write!(f, "linear"),
            FilterSpec::Ema { tau } => write!(f, "ema:{tau}"),
            FilterSpec::OneEuro { min_cutoff, beta, .. } => write!(f, "one-euro:{min_cutoff}:{beta}"),
            FilterSpec::Gaussian { sigma } => write!(f, "gaussian:{sigma}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_round_trips() {
        let cases = [
            ("none", FilterSpec::None),
            ("linear", FilterSpec::Linear),
            ("ema:0.25", FilterSpec::Ema { tau: 0.25 }),
            ("one-euro", FilterSpec::ONE_EURO_DEFAULT),
            ("one-euro:2", FilterSpec::OneEuro { min_cutoff: 2.0, beta: 1.0, d_cutoff: 1.0 }),
            ("one-euro:2:0.5", FilterSpec::OneEuro { min_cutoff: 2.0, beta: 0.5, d_cutoff: 1.0 }),
            ("gaussian:0.1", FilterSpec::Gaussian { sigma: 0.1 }),
        ];
        for (s, want) in cases {
            let got: FilterSpec = s.parse().unwrap();
            assert_eq!(got, want, "{s}");
            let again: FilterSpec = got.to_string().parse().unwrap();
            assert_eq!(again, want, "round trip of {s}");
        }
    }

    #[test]
    fn rejects_bad_input() {
        for s in [
            "",
            "box",
            "ema",
            "ema:",
            "ema:-1",
            "ema:0",
            "ema:nan",
            "ema:1:2",
            "linear:3",
            "one-euro:0",
            "one-euro:1:-1",
            "one-euro:1:1:1",
            "gaussian",
            "gaussian:x",
            "gaussian:inf",
        ] {
            assert!(s.parse::<FilterSpec>().is_err(), "{s:?} should be rejected");
        }
        assert_eq!(FilterSpec::Gaussian { sigma: 1.0 }.streaming().err(), Some(TemporalError::NotStreaming("gaussian")));
    }
}
