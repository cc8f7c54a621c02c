//! What an A-frame's columns do under its static load, checked before any analysis
//! (docs/model.md#static-checks): a column that would shorten by a sizeable part of its
//! length, or whose capacity is below its static force, is not a structure the model
//! describes.

use super::AFrame;
use crate::error::{ModelError, Parameter};

/// The static shortening u_s/R \[-\] above which a model is refused: a tenth of the
/// column's length (docs/model.md#static-checks).
pub const SHORTENING_REFUSED: f64 = 0.10;

/// The static shortening u_s/R \[-\] above which a model is accepted with a warning: the
/// equations assume deformations small against the geometry (docs/model.md#static-checks).
pub const SHORTENING_WARNED: f64 = 0.01;

/// The static shortening of a column over its length, u_s/R \[-\] with
/// u_s = (W + P)/(2kc) (docs/model.md#constants); `None` for a rigid frame.
pub fn shortening_ratio(f: &AFrame) -> Option<f64> {
    f.u_s().map(|u_s| u_s / f.r())
}

/// The warning for a static shortening above [`SHORTENING_WARNED`] of the column's length
/// (and not above [`SHORTENING_REFUSED`], which [`check`] refuses), without the
/// `warning: ` prefix; `None` below it or for a rigid frame.
pub fn shortening_warning(f: &AFrame) -> Option<String> {
    let ratio = shortening_ratio(f).filter(|r| *r > SHORTENING_WARNED)?;
    Some(format!(
        "the columns shorten by {} m under the static load (u_s = (W + P)/(2kc)), {:.2} % of their length R = {} m: \
         the model assumes deformations small against the geometry (below {} %); check column_stiffness",
        sig4(f.u_s()?),
        100.0 * ratio,
        sig4(f.r()),
        100.0 * SHORTENING_WARNED
    ))
}

/// Refuses a column stiffness under which a column would shorten by more than
/// [`SHORTENING_REFUSED`] of its length under the static load, and a column capacity at or
/// below the static column force N0 (docs/model.md#static-checks). The fields must already
/// be in their ranges.
pub(crate) fn check(f: &AFrame) -> Result<(), ModelError> {
    if let (Some(k), Some(ratio), Some(u_s)) = (f.column_stiffness, shortening_ratio(f), f.u_s()) {
        if ratio > SHORTENING_REFUSED {
            // u_s = (W + P)/(2kc) ≤ 0.1 R  ⇔  k ≥ (W + P)/(2c · 0.1 R).
            let k_min = (f.deck_weight + f.column_weight) / (2.0 * f.cos_cr() * SHORTENING_REFUSED * f.r());
            return Err(ModelError::Impossible {
                parameter: Parameter::structure("column_stiffness"),
                value: k,
                reason: format!(
                    "the columns would shorten by {} m under the static load (u_s = (W + P)/(2kc)), {:.1} % of \
                     their length R = {} m; expected at most {} % (column_stiffness >= {} N/m)",
                    sig4(u_s),
                    100.0 * ratio,
                    sig4(f.r()),
                    100.0 * SHORTENING_REFUSED,
                    sig4(k_min)
                ),
            });
        }
    }
    if let Some(cap) = f.column_capacity {
        let n0 = f.n0();
        if cap <= n0 {
            return Err(ModelError::Impossible {
                parameter: Parameter::structure("column_capacity"),
                value: cap,
                reason: format!(
                    "each column carries N0 = (W + 2P)/(2c) = {} N at rest, so it would fail under its own \
                     static load; expected column_capacity > {} N",
                    sig4(n0),
                    sig4(n0)
                ),
            });
        }
    }
    Ok(())
}

/// `x` to 4 significant digits, plain between 1e-3 and 1e6, in e-notation otherwise.
fn sig4(x: f64) -> String {
    let exp = if x == 0.0 { 0 } else { x.abs().log10().floor() as i32 };
    if (-3..6).contains(&exp) {
        format!("{:.*}", (3 - exp).max(0) as usize, x)
    } else {
        format!("{x:.3e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pier h = 8 m, b = 1 m, W = 2e6 N, P = 1e5 N with column stiffness `k`.
    fn pier(k: f64) -> AFrame {
        AFrame {
            column_stiffness: Some(k),
            ..AFrame::new(8.0, 1.0, 2e6, 1e5).unwrap()
        }
    }

    #[test]
    fn shortening_is_u_s_over_the_column_length() {
        // u_s = (W + P)/(2kc), c = h/R = 8/√65 (docs/model.md#constants): for k = 1e5 N/m,
        // 2.1e6·√65/(2e5·8) = 10.582 m against R = √65 = 8.0623 m.
        let f = pier(1e5);
        let r = 65f64.sqrt();
        let u_s = 2.1e6 * r / (2.0 * 1e5 * 8.0);
        assert!((u_s - 10.582).abs() < 1e-3);
        // A few roundings on the way: 1e-14 relative.
        assert!((shortening_ratio(&f).unwrap() - u_s / r).abs() < 1e-14 * u_s / r);
    }

    #[test]
    fn a_shortening_above_a_tenth_is_refused_above_a_hundredth_warned() {
        // u_s/R = (W + P)R/(2k h R) = (W + P)/(2kh) = 2.1e6/(16 k): 10 % at k = 1.3125e6 N/m,
        // 1 % at k = 1.3125e7 N/m.
        let e = pier(1.3e6).validate().unwrap_err();
        match &e {
            ModelError::Impossible {
                parameter,
                value,
                reason,
            } => {
                assert_eq!(parameter.name, "column_stiffness");
                assert_eq!(*value, 1.3e6);
                assert!(reason.contains("10.1 %"), "{reason}");
                assert!(reason.contains("(column_stiffness >= 1.31"), "{reason}");
            }
            other => panic!("{other:?}"),
        }
        assert!(pier(1.33e6).validate().is_ok());
        assert!(shortening_warning(&pier(1.33e6)).is_some());
        assert!(shortening_warning(&pier(1.30e7)).is_some());
        assert!(shortening_warning(&pier(1.33e7)).is_none());
        // The user's k = 5e9 N/m: 2.6e-5 of the length, nothing to say.
        assert!(shortening_warning(&pier(5e9)).is_none());
        // A rigid frame has no shortening.
        assert!(shortening_warning(&AFrame::new(8.0, 1.0, 2e6, 1e5).unwrap()).is_none());
    }

    #[test]
    fn a_capacity_below_the_static_force_is_refused() {
        // N0 = (W + 2P)/(2c) = 2.2e6·√65/16 = 1.10856e6 N.
        let n0 = 2.2e6 * 65f64.sqrt() / 16.0;
        let with_cap = |cap: f64| AFrame {
            column_capacity: Some(cap),
            ..pier(5e9)
        };
        let e = with_cap(0.999 * n0).validate().unwrap_err();
        assert!(
            matches!(&e, ModelError::Impossible { parameter, .. } if parameter.name == "column_capacity"),
            "{e:?}"
        );
        assert!(e.to_string().contains("N0 = (W + 2P)/(2c) = 1.109e6 N"), "{e}");
        assert!(with_cap(1.001 * n0).validate().is_ok());
    }

    #[test]
    fn four_significant_digits() {
        assert_eq!(sig4(10.5818), "10.58");
        assert_eq!(sig4(8.06226), "8.062");
        assert_eq!(sig4(0.0123456), "0.01235");
        assert_eq!(sig4(1.3126e6), "1.313e6");
        assert_eq!(sig4(123456.0), "123456");
    }
}
