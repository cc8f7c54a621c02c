//! The data of the report's animation: one or more runs resampled on a common clock, with
//! the exaggeration factors of the drawing and the ground displacement.
//!
//! The history is resampled at [`FRAME_RATE`] frames per simulated second by linear
//! interpolation between its rows (phases from the row at or before the frame), numbers to
//! 4 significant digits: about 30 bytes per frame per pier. Impacts keep their exact times.
//! The ground displacement is integrated from the recorded ground acceleration
//! (trapezoidal rule), with a 2 s moving average taken off the velocity and off the
//! displacement against the drift of a double integration, for drawing only.

use rocking::dynamics::{Phase, Side};
use serde_json::{json, Value};

use crate::results::{History, Run};

/// Frames per simulated second \[1/s\].
pub const FRAME_RATE: f64 = 100.0;

/// `x` to 4 significant digits (0 for non-finite), as JSON.
fn num(x: f64) -> Value {
    if !x.is_finite() {
        return json!(0);
    }
    let r: f64 = format!("{x:.3e}").parse().unwrap_or(0.0);
    json!(r)
}

fn nums(v: &[f64]) -> Value {
    Value::Array(v.iter().map(|x| num(*x)).collect())
}

/// The window of the moving average taken off the ground velocity and displacement \[s\]:
/// motions of longer periods are drawn attenuated, the drift of a double integration is
/// gone.
pub const HIGH_PASS_WINDOW: f64 = 2.0;

/// `y` minus its centred moving average over `HIGH_PASS_WINDOW` (shorter at the ends);
/// `y` is sampled at `FRAME_RATE`.
fn high_pass(y: &mut [f64]) {
    let n = y.len();
    let half = (HIGH_PASS_WINDOW * FRAME_RATE / 2.0).round() as usize;
    let mut prefix = vec![0.0; n + 1];
    for i in 0..n {
        prefix[i + 1] = prefix[i] + y[i];
    }
    for (i, yi) in y.iter_mut().enumerate() {
        // 2·half samples: a whole number of periods of a harmonic sums to zero exactly.
        let (a, b) = (i.saturating_sub(half), (i + half).min(n).max(i + 1));
        *yi -= (prefix[b] - prefix[a]) / (b - a) as f64;
    }
}

/// Ground displacement \[m\] at the frames `k / FRAME_RATE`, k < `frames`, from the ground
/// acceleration \[g\] of the history and g \[m/s²\]: the velocity integrated at every row
/// (trapezoidal rule), sampled at the frames and high-passed, integrated again and
/// high-passed again. For drawing only.
pub fn ground_displacement(h: &History, g: f64, frames: usize) -> Vec<f64> {
    let n = h.len();
    let mut vel_rows = vec![0.0; n];
    for i in 1..n {
        let dt = h.t[i] - h.t[i - 1];
        vel_rows[i] = vel_rows[i - 1] + 0.5 * dt * g * (h.ground_accel_g[i] + h.ground_accel_g[i - 1]);
    }
    let mut vel = sample(&h.t, &vel_rows, frames);
    high_pass(&mut vel);
    let mut disp = vec![0.0; frames];
    for k in 1..frames {
        disp[k] = disp[k - 1] + 0.5 / FRAME_RATE * (vel[k] + vel[k - 1]);
    }
    high_pass(&mut disp);
    disp
}

/// `y(t)` linearly interpolated at the frames `k / FRAME_RATE`, k < `frames` (held after
/// the last row).
fn sample(t: &[f64], y: &[f64], frames: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(frames);
    let mut i = 0;
    for k in 0..frames {
        let tk = k as f64 / FRAME_RATE;
        while i + 1 < t.len() && t[i + 1] <= tk {
            i += 1;
        }
        let j = (i + 1).min(t.len().saturating_sub(1));
        let span = t.get(j).copied().unwrap_or(0.0) - t.get(i).copied().unwrap_or(0.0);
        let w = if span > 0.0 {
            ((tk - t[i]) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(match (y.get(i), y.get(j)) {
            (Some(a), Some(b)) => a + w * (b - a),
            _ => 0.0,
        });
    }
    out
}

/// A run resampled at the frames `k / FRAME_RATE`, k = 0..frames.
struct Frames {
    theta: Vec<f64>,
    u1: Vec<f64>,
    u2: Vec<f64>,
    v: Vec<f64>,
    xg: Vec<f64>,
    accel: Vec<f64>,
    phase: Vec<u8>,
}

/// Phase codes: 0 stick or rest, 1 rock+, 2 rock-, 3 overturned.
fn phase_code(p: Phase) -> u8 {
    match p {
        Phase::Rock(Side::Plus) => 1,
        Phase::Rock(Side::Minus) => 2,
        Phase::Overturned => 3,
        Phase::Stick | Phase::Rest => 0,
    }
}

fn resample(run: &Run, frames: usize) -> Frames {
    let h = &run.history;
    let g = run.summary["gravity_m_s2"].as_f64().unwrap_or(9.81);
    let v0: Vec<f64> = h.v.iter().map(|x| if x.is_finite() { *x } else { 0.0 }).collect();
    let mut phase = Vec::with_capacity(frames);
    let mut i = 0;
    for k in 0..frames {
        let t = k as f64 / FRAME_RATE;
        while i + 1 < h.len() && h.t[i + 1] <= t {
            i += 1;
        }
        phase.push(h.phase.get(i).map_or(0, |p| phase_code(*p)));
    }
    Frames {
        theta: sample(&h.t, &h.theta, frames),
        u1: sample(&h.t, &h.u1, frames),
        u2: sample(&h.t, &h.u2, frames),
        v: sample(&h.t, &v0, frames),
        xg: ground_displacement(h, g, frames),
        accel: sample(&h.t, &h.deck_accel_g, frames),
        phase,
    }
}

/// A round factor ≥ 1 (1, 2, 5, 10, 20, ...) that draws `peak` at about `target`.
fn factor(peak: f64, target: f64) -> f64 {
    if peak.is_nan() || peak <= 0.0 || peak >= target {
        return 1.0;
    }
    let raw = target / peak;
    let mag = 10f64.powf(raw.log10().floor());
    let m = raw / mag;
    let step = if m >= 5.0 {
        5.0
    } else if m >= 2.0 {
        2.0
    } else {
        1.0
    };
    (step * mag).min(1e6)
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().filter(|x| x.is_finite()).fold(0.0, |a, x| a.max(x.abs()))
}

/// The geometry of a run's structure: (type, h, b) \[m\]; a block's h is its full height.
fn geometry(run: &Run) -> (String, f64, f64) {
    let m = &run.summary["model"];
    let t = m["type"].as_str().unwrap_or("a-frame").to_string();
    let b = m["half_width_m"].as_f64().unwrap_or(0.2);
    let h = match t.as_str() {
        "block" => 2.0 * m["half_height_m"].as_f64().unwrap_or(1.0),
        _ => m["height_m"].as_f64().unwrap_or(2.0),
    };
    (t, h, b)
}

/// The animation's JSON for `runs` (label, run), on one clock: `rate` \[1/s\], `frames`,
/// `t_end` \[s\], the factors `rotation`, `deformation`, `ground` (drawn = true × factor,
/// common to all piers), and per pier `label`, `kind`, `type`, `h`, `b` \[m\], the frame
/// arrays `theta` \[rad\], `u1`, `u2`, `v`, `xg` \[m\], `accel` \[g\], `phase` (codes), and
/// `impacts` (time \[s\], θ̇ before \[rad/s\]).
pub fn animation_json(runs: &[(String, &Run)]) -> Value {
    let t_end = runs
        .iter()
        .filter_map(|(_, r)| r.history.t.last().copied())
        .fold(0.0_f64, f64::max);
    let frames = (t_end * FRAME_RATE).floor() as usize + 1;
    let data: Vec<(String, &Run, Frames)> = runs.iter().map(|(l, r)| (l.clone(), *r, resample(r, frames))).collect();
    let h_max = runs.iter().map(|(_, r)| geometry(r).1).fold(0.0_f64, f64::max);
    let rot_ratio = data
        .iter()
        .map(|(_, r, f)| max_abs(&f.theta) / r.theta_cr())
        .fold(0.0_f64, f64::max);
    let rotation = factor(rot_ratio, 0.4);
    let def = data
        .iter()
        .map(|(_, r, f)| {
            let rigid_u1 = if r.kind() == "fixed" { max_abs(&f.u1) } else { 0.0 };
            max_abs(&f.v)
                .max(rigid_u1)
                .max(if r.kind() == "flexible" { max_abs(&f.u2) } else { 0.0 })
        })
        .fold(0.0_f64, f64::max);
    let deformation = factor(def, 0.04 * h_max);
    let ground = factor(
        data.iter().map(|(_, _, f)| max_abs(&f.xg)).fold(0.0, f64::max),
        0.1 * h_max,
    );
    let piers: Vec<Value> = data
        .iter()
        .map(|(label, r, f)| {
            let (ty, h, b) = geometry(r);
            let impacts: Vec<Value> = r
                .events
                .iter()
                .filter(|e| e.kind == "impact")
                .map(|e| json!([num(e.t), num(e.theta_dot_before)]))
                .collect();
            json!({
                "label": label, "kind": r.kind(), "type": ty, "h": h, "b": b, "theta_cr": r.theta_cr(),
                "theta": nums(&f.theta), "u1": nums(&f.u1), "u2": nums(&f.u2), "v": nums(&f.v),
                "xg": nums(&f.xg), "accel": nums(&f.accel), "phase": f.phase, "impacts": impacts,
                "overturn_t": r.summary["overturn_time_s"],
            })
        })
        .collect();
    json!({
        "rate": FRAME_RATE, "frames": frames, "t_end": t_end,
        "rotation": rotation, "deformation": deformation, "ground": ground, "piers": piers,
    })
}
