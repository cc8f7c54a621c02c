//! Similitude against the paper's Table I (docs/model.md#values) and against the simulator: a
//! prototype and its exactly scaled model respond identically in scaled time.

use rocking::excitation::synthetic::Synthetic;
use rocking::prelude::*;
use rocking::samples::paper_prototype;
use rocking::similitude::{scale_frame, Materials};
// The relative error |a − b|/|b|: the one helper of the test suites.
use rocking::analysis::convergence::relative_change as rel;

/// λ = 1/50, steel (203 GPa, 7850 kg/m³) for concrete (30.44 GPa, 2400 kg/m³): force
/// 1/375, stiffness 0.133, area 4e-4, time 1/√50 (docs/model.md#values, Table I).
#[test]
fn paper_prototype_at_one_fiftieth_reproduces_table_i() {
    let m = Materials {
        prototype: (30.44e9, 2400.0),
        model: (203e9, 7850.0),
    };
    let s = scale_frame(&paper_prototype(), 1.0 / 50.0, 1.0, Some(m)).unwrap();
    let f = s.factors;
    // docs/model.md#values quotes 1/375 and 0.133 (three digits): E_r λ² = 6.6689/2500, E_r λ = 0.13338.
    assert!(rel(f.force, 1.0 / 375.0) < 1e-3, "{}", f.force);
    assert!(rel(f.stiffness, 0.1333) < 1e-3, "{}", f.stiffness);
    assert!(rel(f.area, 4e-4) < 1e-14);
    assert!(rel(f.time, 1.0 / 50f64.sqrt()) < 1e-14);
    assert!(rel(f.frequency, 50f64.sqrt()) < 1e-14);
    assert!(rel(f.acceleration, 1.0) < 1e-14);
    // Table I: deck 1.789e4 N, column stiffness 1.12e8 N/m, column weight 171.2 N
    // (ρgAR, docs/model.md#values: 171.8 N), quoted to 3-4 digits.
    assert!(rel(s.model.deck_weight, 1.789e4) < 2e-3);
    assert!(rel(s.model.column_stiffness.unwrap(), 1.12e8) < 1e-3);
    assert!(rel(s.model.column_weight, 171.5) < 3e-3);
    // The unscaled column weight is the distortion, and it moves f1 from 4.32 Hz (the
    // value with P scaled, docs/model.md#values) to 5.53 Hz.
    let d = &s.distortions[0];
    assert!(d.quantity.starts_with("column weight"));
    let f1 = |fr: &AFrame| fr.omega1().unwrap() / std::f64::consts::TAU;
    assert!(rel(f1(&s.exact), 4.32) < 1e-3, "{}", f1(&s.exact));
    assert!(rel(f1(&s.model), 5.53) < 2e-3, "{}", f1(&s.model));
}

/// The same record, time-scaled by √λ, on the prototype and on its exact model: the same θ
/// history and the same deck acceleration in g, to 1e-9 of their peaks.
#[test]
fn an_exactly_scaled_model_responds_identically_in_scaled_time() {
    let proto = paper_prototype();
    let s = scale_frame(&proto, 1.0 / 50.0, 1.0, None).unwrap();
    assert!(s.distortions.is_empty());
    let rec = Synthetic::new(3, 0.3 * 9.81, 20.0).unwrap().generate().unwrap();
    let run = |frame: &AFrame, rec: &Record, dt: f64| {
        let analysis = Analysis {
            dt,
            ..Analysis::default()
        };
        let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
        let mut h = History::default();
        let duration = 25.0 * dt / 0.005;
        let summary = simulate(&sys, rec, Initial::AtRest, duration, &mut h).unwrap();
        (h, summary)
    };
    let (hp, sp) = run(&proto, &rec, 0.005);
    let tf = s.factors.time;
    let (hm, sm) = run(&s.model, &rec.clone().time_scaled(tf).unwrap(), 0.005 * tf);
    assert!(sp.impacts > 0, "the prototype rocks");
    assert_eq!(sp.impacts, sm.impacts);
    assert_eq!(hp.samples.len(), hm.samples.len());
    let peak = |h: &History, f: fn(&Sample) -> f64| h.samples.iter().fold(0.0f64, |m, s| m.max(f(s).abs()));
    let (pt, pa) = (peak(&hp, |s| s.theta), peak(&hp, |s| s.deck_accel));
    let (mut et, mut ea, mut etime) = (0.0f64, 0.0f64, 0.0f64);
    for (a, b) in hp.samples.iter().zip(&hm.samples) {
        etime = etime.max((a.t * tf - b.t).abs() / (20.0 * tf));
        et = et.max((a.theta - b.theta).abs() / pt);
        ea = ea.max((a.deck_accel / proto.gravity - b.deck_accel / s.model.gravity).abs() / (pa / proto.gravity));
    }
    println!("θ {et:.1e}, deck acceleration {ea:.1e}, time {etime:.1e}");
    assert!(et < 1e-9 && ea < 1e-9 && etime < 1e-9);
}
