//! Richardson's check of a time step: the peaks of a run against those of the same run at
//! dt/2.
//!
//! The relative change of a peak is |x(dt/2) − x(dt)| / |x(dt/2)| (0 when both are 0). For
//! a method of order q whose error is in its asymptotic range it is (1 − 2^−q) times the
//! error of the run at dt; a peak sampled on the grid converges at second order (its
//! sampling error is about (ω dt)²/8), so a change below 0.5 % bounds the error of the run
//! at dt by about 0.7 %.

use super::Peaks;

/// One peak at dt and at dt/2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakChange {
    /// Its label, as in the paper's Table II where it is there: `deck acceleration (g)`.
    pub label: &'static str,
    /// Its machine name, as in summary.json's `peaks`: `deck_accel_g`.
    pub key: &'static str,
    /// The value at dt, in the unit of its name.
    pub coarse: f64,
    /// The value at dt/2.
    pub fine: f64,
    /// |fine − coarse| / |fine| \[-\], ≥ 0 (0 when both are 0, infinite when only `fine` is).
    pub relative: f64,
}

/// |fine − coarse| / |fine| \[-\] (0 when both are 0).
pub fn relative_change(coarse: f64, fine: f64) -> f64 {
    if coarse == fine {
        0.0
    } else {
        (fine - coarse).abs() / fine.abs()
    }
}

type Getter = fn(&Peaks) -> Option<f64>;

/// The peaks compared: those of Table II and summary.json's raw maxima.
const COMPARED: [(&str, &str, Getter); 8] = [
    ("deck acceleration (g)", "deck_accel_g", |p| Some(p.deck_accel_g)),
    ("deck displacement (m)", "deck_disp_m", |p| Some(p.deck_disp_m)),
    ("θ/θcr", "theta_over_theta_cr", |p| Some(p.theta_over_theta_cr)),
    ("dθ/dt (rad/s)", "theta_dot_rad_s", |p| Some(p.theta_dot_rad_s)),
    ("v_p/v_cr", "v_over_v_cr", |p| p.v_over_v_cr),
    ("OM/OM_cr", "om_over_om_cr", |p| Some(p.om_over_om_cr)),
    ("(N_max−N0)/P_cr", "p_over_p_cr", |p| p.p_over_p_cr),
    ("(N0−N_min)/P_cr", "tension_over_p_cr", |p| p.tension_over_p_cr),
];

/// Every peak defined in both runs, at dt (`coarse`) and at dt/2 (`fine`), in a fixed order.
pub fn peak_changes(coarse: &Peaks, fine: &Peaks) -> Vec<PeakChange> {
    COMPARED
        .iter()
        .filter_map(|(label, key, get)| {
            let (c, f) = (get(coarse)?, get(fine)?);
            Some(PeakChange {
                label,
                key,
                coarse: c,
                fine: f,
                relative: relative_change(c, f),
            })
        })
        .collect()
}

/// The largest relative change of `changes` \[-\] (0 for none).
pub fn largest_change(changes: &[PeakChange]) -> f64 {
    changes.iter().fold(0.0, |m, c| m.max(c.relative))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn peaks(scale: f64) -> Peaks {
        Peaks {
            deck_accel_g: 0.2 * scale,
            deck_disp_m: 0.01,
            theta_rad: 0.0,
            theta_over_theta_cr: 0.0,
            theta_dot_rad_s: 0.0,
            v_over_v_cr: None,
            v_elongation_over_v_cr: None,
            v_shortening_over_v_cr: None,
            om_over_om_cr: 1.0,
            axial_force_max_n: None,
            p_over_p_cr: None,
            tension_over_p_cr: None,
            friction_demand: None,
            friction_demand_t_s: None,
            foot_friction_demand: None,
            impulse_h_n_s: None,
            impulse_v_n_s: None,
        }
    }

    #[test]
    fn changes_are_relative_to_the_finer_run_and_skip_undefined_peaks() {
        let c = peak_changes(&peaks(1.0), &peaks(1.01));
        // Undefined for a rigid frame: v_p/v_cr, P/P_cr, tension.
        assert_eq!(c.len(), 5);
        assert_eq!(c[0].key, "deck_accel_g");
        // |0.202 − 0.2| / 0.202 = 0.0099.
        assert!((c[0].relative - 0.01 / 1.01).abs() < 1e-12);
        assert_eq!(c[2].relative, 0.0, "0 against 0 is no change");
        assert!((largest_change(&c) - 0.01 / 1.01).abs() < 1e-12);
        assert_eq!(relative_change(1.0, 0.0), f64::INFINITY);
    }
}
