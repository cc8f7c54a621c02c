//! Output writers: CSV histories that read back bit for bit, the summary JSON, and the
//! derived constants checked against docs/model.md#values.

use std::io::{self, Write};

use rocking::prelude::*;
use rocking_io::output::{
    constants, constants_json, constants_table, six_digits, summary_json, CsvObserver, EventsCsv, HistoryCsv,
    EVENTS_HEADER, HISTORY_HEADER,
};
use rocking_io::presets::preset;

/// The constant `key` of the preset `name`.
fn constant(name: &str, key: &str) -> f64 {
    let m = preset(name).unwrap();
    constants(&m.structure)
        .iter()
        .find(|c| c.key == key)
        .unwrap_or_else(|| panic!("{name} has no constant {key}"))
        .value
}

// The relative error |a − b|/|b| (0 when a = b): the one helper of the test suites.
use rocking::analysis::convergence::relative_change as rel;

#[test]
fn table_i_constants_of_the_scaled_model() {
    let k = |key| constant("paper-model", key);
    // docs/model.md#values: f1 = 5.533 Hz (Eq. 2), f2 = 55.3 Hz, fv = 39.2 Hz, to the digits quoted.
    assert!((k("f1_hz") - 5.533).abs() < 5e-4);
    assert!((k("f2_hz") - 55.3).abs() < 0.05);
    assert!((k("fv_hz") - 39.2).abs() < 0.05);
    // docs/model.md#cf-fixed-base: ω1 = 34.7625571372228 rad/s.
    assert!(rel(k("f1_hz") * 2.0 * std::f64::consts::PI, 34.7625571372228) < 1e-13);
    // docs/model.md#values: u_c = 8.18e-5 m, N0 = 9162 N, I_o = 7416 kg·m², a_up = 0.1009 g.
    assert!((k("u_c_m") - 8.18e-5).abs() < 0.005e-5);
    assert!((k("n0_n") - 9162.0).abs() < 0.5);
    assert!((k("i_o_kg_m2") - 7416.0).abs() < 0.5);
    assert!((k("a_up_g") - 0.1009).abs() < 5e-5);
    // docs/model.md#cf-uplift: a_up = 0.990298784133945 m/s² = 0.100947888290922 g.
    assert!(rel(k("a_up_m_s2"), 0.990298784133945) < 1e-13);
    assert!(rel(k("a_up_g"), 0.100947888290922) < 1e-13);
    // docs/model.md#cf-uplift: the mapped uplift state has v⁺ = −(u_c + u_s) = −1.628331097512112e-4 m.
    assert!(rel(k("u_c_m") + k("u_s_m"), 1.628331097512112e-4) < 1e-12);
    // docs/model.md#cf-linear-rocking: γ = 0.979950734196246 (MODEL); docs/model.md#restitution: printed Eq. 9 = 0.980139.
    assert!((k("restitution_momentum") - 0.979950734196246).abs() < 1e-14);
    assert!((k("restitution_paper") - 0.980139).abs() < 5e-7);
    // docs/model.md#overturning: α = 0.10061 rad against θcr = 0.09967 rad.
    assert!((k("alpha_rad") - 0.10061).abs() < 5e-6);
    assert!((k("theta_cr_rad") - 0.09967).abs() < 5e-6);
    // Table I as listed, and g.
    assert_eq!(k("column_stiffness_n_m"), 1.12e8);
    assert_eq!(k("column_capacity_n"), 3.36e5);
    assert_eq!(k("gravity_m_s2"), 9.81);
    // R = √(2² + 0.2²) = √4.04 m (docs/model.md#conventions).
    assert!(rel(k("r_m"), 4.04f64.sqrt()) < 1e-15);
    // v_land = Pc/(2k) with c = h/R (docs/model.md#constants).
    assert!(rel(k("v_land_m"), 171.2 * (2.0 / 4.04f64.sqrt()) / (2.0 * 1.12e8)) < 1e-14);
}

#[test]
fn constants_of_the_wide_model() {
    let k = |key| constant("paper-model-wide", key);
    // docs/model.md#restitution: γ = 0.949469 (momentum) and 0.949944 (printed Eq. 9).
    assert!((k("restitution_momentum") - 0.949469).abs() < 5e-7);
    assert!((k("restitution_paper") - 0.949944).abs() < 5e-7);
    // docs/model.md#cf-linear-rocking: γ = 0.949469050859521, a = (W+2P)b/I_o = 0.774544704793904 rad/s².
    assert!((k("restitution_momentum") - 0.949469050859521).abs() < 1e-14);
    assert!(rel(k("om_cr_n_m") / k("i_o_kg_m2"), 0.774544704793904) < 1e-13);
    // docs/model.md#values: a_up = 0.1615 g; docs/model.md#cf-nonlinear-rocking: α = 0.160133676197176 rad.
    assert!((k("a_up_g") - 0.1615).abs() < 5e-5);
    assert!((k("alpha_rad") - 0.160133676197176).abs() < 1e-14);
    // docs/model.md#cf-nonlinear-rocking: from θ0 = 0.32θcr the first impact comes at |θ̇⁻| =
    // 0.25740064396475 rad/s, and θ̇² = 2p²(cos(α−θ0) − cos α) with p² = MgR_cm/I_o.
    let (alpha, theta0) = (0.160133676197176_f64, 0.0507696838996485_f64);
    let p = 0.25740064396475 / (2.0 * ((alpha - theta0).cos() - alpha.cos())).sqrt();
    assert!(rel(k("p_rad_s"), p) < 1e-10);
}

#[test]
fn constants_of_the_prototype() {
    let k = |key| constant("paper-prototype", key);
    // docs/model.md#values: f1 = 0.6110 Hz; vertical 6.11 Hz; axial rocking 3.68 Hz.
    assert!((k("f1_hz") - 0.6110).abs() < 5e-5);
    assert!((k("f2_hz") - 6.11).abs() < 5e-3);
    assert!((k("fv_hz") - 3.68).abs() < 5e-3);
    // docs/model.md#restitution: γ = 0.964968 (momentum), 0.976563 (printed Eq. 9).
    assert!((k("restitution_momentum") - 0.964968).abs() < 5e-7);
    assert!((k("restitution_paper") - 0.976563).abs() < 5e-7);
    // docs/model.md#overturning: α = 0.1484 rad, θcr = 0.0997 rad.
    assert!((k("alpha_rad") - 0.1484).abs() < 5e-5);
    assert!((k("theta_cr_rad") - 0.0997).abs() < 5e-5);
    // No capacity is given for the prototype.
    let m = preset("paper-prototype").unwrap();
    assert!(constants(&m.structure).iter().all(|c| c.key != "column_capacity_n"));
}

#[test]
fn constants_of_a_block() {
    let block = Structure::Block(Block::new(1000.0, 0.2, 1.0).unwrap());
    let list = constants(&block);
    let k = |key: &str| list.iter().find(|c| c.key == key).unwrap().value;
    // docs/model.md#cf-housner-block: α = 0.197395559849881, p = 2.68600489973417, γ = 0.942307692307692.
    assert!((k("alpha_rad") - 0.197395559849881).abs() < 1e-14);
    assert_eq!(k("theta_cr_rad"), k("alpha_rad"));
    assert!(rel(k("p_rad_s"), 2.68600489973417) < 1e-13);
    assert!((k("restitution_momentum") - 0.942307692307692).abs() < 1e-15);
    // a_up = g tan α = g b/h: 0.2 g; I_o = (4/3) m (b² + h²) = 1386.67 kg·m²; m g b = 1962 N·m.
    assert!((k("a_up_g") - 0.2).abs() < 1e-15);
    assert!(rel(k("i_o_kg_m2"), 4.0 / 3.0 * 1000.0 * 1.04) < 1e-15);
    assert!(rel(k("om_cr_n_m"), 1962.0) < 1e-15);
    for absent in ["restitution_paper", "f1_hz", "u_c_m", "n0_n", "y_c_m"] {
        assert!(list.iter().all(|c| c.key != absent), "{absent}");
    }
}

#[test]
fn a_rigid_frame_has_no_stiffness_constants() {
    let frame = Structure::AFrame(AFrame::new(2.0, 0.2, 1.789e4, 171.2).unwrap());
    let keys: Vec<&str> = constants(&frame).iter().map(|c| c.key).collect();
    for present in [
        "theta_cr_rad",
        "alpha_rad",
        "i_o_kg_m2",
        "restitution_momentum",
        "restitution_paper",
        "n0_n",
        "a_up_g",
        "om_cr_n_m",
        "r_m",
        "y_c_m",
        "r_cm_m",
        "total_mass_kg",
        "sticking_mass_kg",
        "a_up_m_s2",
        "p_rad_s",
        "gravity_m_s2",
    ] {
        assert!(keys.contains(&present), "{present}");
    }
    for absent in [
        "u_c_m",
        "u_s_m",
        "f1_hz",
        "f2_hz",
        "fv_hz",
        "k1_n_m",
        "k2_n_m",
        "column_stiffness_n_m",
        "v_land_m",
    ] {
        assert!(!keys.contains(&absent), "{absent}");
    }
}

#[test]
fn constants_json_is_one_flat_object_of_the_same_values() {
    let m = preset("paper-model").unwrap();
    let list = constants(&m.structure);
    let json = constants_json(&m.structure);
    let obj = json.as_object().unwrap();
    assert_eq!(obj.len(), list.len());
    for c in &list {
        assert_eq!(obj[c.key].as_f64(), Some(c.value), "{}", c.key);
    }
    // Keys are unique.
    let mut keys: Vec<&str> = list.iter().map(|c| c.key).collect();
    keys.sort_unstable();
    keys.dedup();
    assert_eq!(keys.len(), list.len());
}

#[test]
fn six_significant_digits() {
    // Fixed notation for 1e-4 <= |x| < 1e6, scientific otherwise; rounding can carry.
    assert_eq!(six_digits(1.12e8), "1.12000e8");
    assert_eq!(six_digits(8.18e-5), "8.18000e-5");
    assert_eq!(six_digits(0.000123456789), "0.000123457");
    assert_eq!(six_digits(9.999996), "10.0000");
    assert_eq!(six_digits(123456.7), "123457");
    assert_eq!(six_digits(1234567.0), "1.23457e6");
    assert_eq!(six_digits(-2.5), "-2.50000");
    assert_eq!(six_digits(0.0), "0");
}

#[test]
fn constants_table_is_aligned() {
    let m = preset("paper-model").unwrap();
    let list = constants(&m.structure);
    let table = constants_table(&m.structure);
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(lines.len(), list.len());
    let key_col = lines[0].find(list[0].key).unwrap();
    for (line, c) in lines.iter().zip(&list) {
        assert!(line.starts_with(c.description), "{line}");
        assert_eq!(line.find(c.key), Some(key_col), "{line}");
        assert!(line.contains(&six_digits(c.value)), "{line}");
        assert!(line.ends_with(c.unit), "{line}");
    }
    // docs/model.md#cf-fixed-base: ω1 = 34.7625571372228 rad/s, so f1 = ω1/2π = 5.53263 Hz (6 digits).
    let f1 = lines.iter().find(|l| l.contains("f1_hz")).unwrap();
    assert!(f1.contains(" 5.53263 "), "{f1}");
}

/// Sends everything to the in-memory history and to the CSV writers.
struct Tee<'a, H: Write, E: Write> {
    memory: History,
    csv: &'a mut CsvObserver<H, E>,
}

impl<H: Write, E: Write> Observer for Tee<'_, H, E> {
    fn sample(&mut self, s: &Sample) {
        self.memory.sample(s);
        self.csv.sample(s);
    }
    fn event(&mut self, e: &EventRecord) {
        self.memory.event(e);
        self.csv.event(e);
    }
}

/// Runs `sys` and returns the in-memory history, the summary and both CSV texts.
fn run<G: GroundMotion>(
    sys: &System,
    ground: &G,
    initial: Initial,
    duration: f64,
) -> (History, Summary, String, String) {
    let mut csv = CsvObserver::new(Vec::new(), Vec::new(), sys.gravity());
    let mut tee = Tee {
        memory: History::default(),
        csv: &mut csv,
    };
    let summary = simulate(sys, ground, initial, duration, &mut tee).unwrap();
    let memory = tee.memory;
    let (h, e) = csv.finish().unwrap();
    (
        memory,
        summary,
        String::from_utf8(h).unwrap(),
        String::from_utf8(e).unwrap(),
    )
}

/// An empty field for `None`, else the exact value.
fn same(field: &str, value: Option<f64>) -> bool {
    match value {
        None => field.is_empty(),
        Some(v) => field.parse::<f64>().unwrap().to_bits() == v.to_bits(),
    }
}

/// Every row of `history.csv` reads back to its sample bit for bit.
fn check_history(text: &str, samples: &[Sample], g: f64) {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(HISTORY_HEADER));
    assert_eq!(
        HISTORY_HEADER,
        "t_s,ground_accel_g,ground_accel_v_g,phase,theta_rad,theta_dot_rad_s,u1_m,u2_m,v_m,deck_disp_m,deck_accel_g,axial_force_left_n,axial_force_right_n,overturning_moment_n_m,reaction_h_n,reaction_v_n,friction_demand,foot_friction_demand"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), samples.len());
    for (row, s) in rows.iter().zip(samples) {
        let f: Vec<&str> = row.split(',').collect();
        assert_eq!(f.len(), 18, "{row}");
        assert!(same(f[0], Some(s.t)), "{row}");
        assert!(same(f[1], Some(s.ground_accel / g)), "{row}");
        assert!(same(f[2], Some(s.ground_accel_v / g)), "{row}");
        assert_eq!(f[3], s.phase.name());
        assert!(same(f[4], Some(s.theta)), "{row}");
        assert!(same(f[5], Some(s.theta_dot)), "{row}");
        assert!(same(f[6], Some(s.u1)), "{row}");
        assert!(same(f[7], Some(s.u2)), "{row}");
        assert!(same(f[8], s.v), "{row}");
        assert!(same(f[9], Some(s.u1)), "{row}");
        assert!(same(f[10], Some(s.deck_accel / g)), "{row}");
        assert!(same(f[11], s.axial_force_left), "{row}");
        assert!(same(f[12], s.axial_force_right), "{row}");
        assert!(same(f[13], Some(s.overturning_moment)), "{row}");
        let r = s.reaction;
        assert!(same(f[14], r.map(|r| r.h)), "{row}");
        assert!(same(f[15], r.map(|r| r.v)), "{row}");
        assert!(same(f[16], r.and_then(|r| r.friction_demand())), "{row}");
        assert!(same(f[17], r.and_then(|r| r.foot_friction_demand())), "{row}");
    }
}

/// The rigid wide model, linear law, free rocking from 0.32 θcr (docs/model.md#cf-linear-rocking).
fn free_rocking_system() -> (System, f64) {
    let m = preset("paper-model-wide").unwrap();
    let analysis = Analysis {
        kind: Kind::Rigid,
        law: Law::Linear,
        ..m.analysis
    };
    let sys = System::new(&m.structure, &analysis).unwrap();
    let theta0 = 0.32 * m.structure.theta_cr();
    (sys, theta0)
}

#[test]
fn free_rocking_history_and_events_read_back_exactly() {
    let (sys, theta0) = free_rocking_system();
    // docs/model.md#cf-linear-rocking: θ0 = 0.32θcr = 0.0507696838996485 rad.
    assert!(rel(theta0, 0.0507696838996485) < 1e-14);
    let (memory, _, history, events) = run(&sys, &Quiet, Initial::Free { theta0 }, 1.5);
    check_history(&history, &memory.samples, 9.81);
    // A rigid frame has no v and no column forces: empty fields.
    let first = history.lines().nth(1).unwrap();
    let f: Vec<&str> = first.split(',').collect();
    assert_eq!((f[8], f[11], f[12]), ("", "", ""));
    assert_eq!(f[3], "rock+");
    // No vertical motion: a_v = 0 in every row.
    let a_v = |r: &str| r.split(',').nth(2).and_then(|x| x.parse::<f64>().ok());
    assert!(history.lines().skip(1).all(|r| a_v(r) == Some(0.0)));

    let mut lines = events.lines();
    assert_eq!(lines.next(), Some(EVENTS_HEADER));
    assert_eq!(
        EVENTS_HEADER,
        "t_s,event,theta_dot_before_rad_s,theta_dot_after_rad_s,outcome,impulse_h_n_s,impulse_v_n_s"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), memory.events.len());
    for (row, e) in rows.iter().zip(&memory.events) {
        assert!(same(row[0], Some(e.t)));
        assert_eq!(row[1], e.kind.name());
        assert!(same(row[2], Some(e.theta_dot_before)));
        assert!(same(row[3], Some(e.theta_dot_after)));
        assert_eq!(row[4], e.outcome.name());
        // The impulses on the impacts' rows, bit for bit; empty on the others.
        let impact = e.kind == EventKind::Impact;
        assert!(same(row[5], e.impulse_h.filter(|_| impact)), "{row:?}");
        assert!(same(row[6], e.impulse_v.filter(|_| impact)), "{row:?}");
    }
    // docs/model.md#cf-linear-rocking, MODEL_B032: impacts at t1 = 0.362071201297421 s and
    // t2 = 1.04962200097628 s with θ̇⁻ = −0.280440331723285 and +0.266269415584036 rad/s;
    // after the first the frame rocks about O' (θ < 0), after the second about O.
    let impacts: Vec<&Vec<&str>> = rows.iter().filter(|r| r[1] == "impact").collect();
    assert_eq!(impacts.len(), 2);
    let num = |s: &str| s.parse::<f64>().unwrap();
    assert!(rel(num(impacts[0][0]), 0.362071201297421) < 1e-9);
    assert!(rel(num(impacts[1][0]), 1.04962200097628) < 1e-9);
    assert!(rel(num(impacts[0][2]), -0.280440331723285) < 1e-9);
    assert!(rel(num(impacts[1][2]), 0.266269415584036) < 1e-9);
    assert_eq!((impacts[0][4], impacts[1][4]), ("rock-", "rock+"));
}

#[test]
fn forced_rigid_history_has_the_ground_in_g_and_the_uplift_event() {
    // docs/model.md#cf-uplift: rigid MODEL, ẍg = 0.2 g sin(4πt) from rest: first uplift at
    // t = 0.0421028575487967 s, about O' (σ = −1).
    let m = preset("paper-model").unwrap();
    let analysis = Analysis {
        kind: Kind::Rigid,
        ..m.analysis
    };
    let sys = System::new(&m.structure, &analysis).unwrap();
    let ground = Harmonic::new(0.2 * 9.81, 2.0, 0.5, 0.0).unwrap();
    let (memory, _, history, events) = run(&sys, &ground, Initial::AtRest, 0.5);
    check_history(&history, &memory.samples, 9.81);
    // The ground column is 0.2 sin(4πt) [g] (the run's input, in multiples of g).
    for row in history.lines().skip(1) {
        let f: Vec<f64> = row.split(',').take(2).map(|x| x.parse().unwrap()).collect();
        let expected = 0.2 * (4.0 * std::f64::consts::PI * f[0]).sin();
        assert!((f[1] - expected).abs() < 1e-12, "{row}");
    }
    let first = events.lines().nth(1).unwrap();
    let f: Vec<&str> = first.split(',').collect();
    assert_eq!((f[1], f[4]), ("uplift-", "rock-"));
    assert!(rel(f[0].parse().unwrap(), 0.0421028575487967) < 1e-9);
}

#[test]
fn flexible_history_writes_v_and_column_forces() {
    // Free rocking of the flexible scaled model: rows carry v while rocking and both column
    // forces; everything reads back exactly.
    let m = preset("paper-model").unwrap();
    let analysis = Analysis {
        dt: 2.5e-4,
        ..m.analysis
    };
    let sys = System::new(&m.structure, &analysis).unwrap();
    let theta0 = 0.1 * m.structure.theta_cr();
    let (memory, _, history, _) = run(&sys, &Quiet, Initial::Free { theta0 }, 1.0);
    check_history(&history, &memory.samples, 9.81);
    let rocking = memory.samples.iter().filter(|s| s.phase.is_rocking()).count();
    assert!(rocking > 0);
    assert!(memory.samples.iter().all(|s| s.axial_force_left.is_some()));
    assert!(memory
        .samples
        .iter()
        .filter(|s| s.phase.is_rocking())
        .all(|s| s.v.is_some()));
}

/// Fails from the `after`-th byte on: first with "disk full", then "later".
#[derive(Debug)]
struct Failing {
    written: usize,
    after: usize,
    failures: usize,
}

impl Write for Failing {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        if self.written + buf.len() > self.after {
            self.failures += 1;
            let msg = if self.failures == 1 { "disk full" } else { "later" };
            return Err(io::Error::other(msg));
        }
        self.written += buf.len();
        Ok(buf.len())
    }
    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

#[test]
fn the_first_io_error_is_kept_and_returned() {
    let (sys, theta0) = free_rocking_system();
    let out = Failing {
        written: 0,
        after: 1000,
        failures: 0,
    };
    let mut history = HistoryCsv::new(out, sys.gravity());
    simulate(&sys, &Quiet, Initial::Free { theta0 }, 1.0, &mut history).unwrap();
    let err = history.finish().unwrap_err();
    assert_eq!(err.to_string(), "disk full");

    let mut events = EventsCsv::new(Failing {
        written: 0,
        after: 10,
        failures: 0,
    });
    simulate(&sys, &Quiet, Initial::Free { theta0 }, 1.0, &mut events).unwrap();
    assert_eq!(events.finish().unwrap_err().to_string(), "disk full");

    // A writer that works is returned with everything in it.
    let ok = HistoryCsv::new(Vec::new(), 9.81).finish().unwrap();
    assert_eq!(ok, format!("{HISTORY_HEADER}\n").into_bytes());
}

#[test]
fn summary_json_of_free_rocking_to_rest() {
    let (sys, theta0) = free_rocking_system();
    let summary = simulate(&sys, &Quiet, Initial::Free { theta0 }, 60.0, &mut NoHistory).unwrap();
    let j = summary_json(&summary, &sys);
    assert_eq!(j["outcome"], "at_rest");
    // docs/model.md#cf-linear-rocking: t∞ = 13.968599702621 s; the 1e-9 rad/s rest threshold ends the
    // geometric series about 5e-8 s early.
    assert!((j["rest_time_s"].as_f64().unwrap() - 13.968599702621).abs() < 1e-7);
    assert!(j["overturn_time_s"].is_null());
    // docs/model.md#cf-linear-rocking: γ = 0.949469050859521.
    assert!((j["restitution"].as_f64().unwrap() - 0.949469050859521).abs() < 1e-14);
    // The largest rotation of free rocking is the release angle, 0.32 θcr.
    let peaks = &j["peaks"];
    assert!(rel(peaks["theta_rad"].as_f64().unwrap(), 0.0507696838996485) < 1e-12);
    assert!((peaks["theta_over_theta_cr"].as_f64().unwrap() - 0.32).abs() < 1e-12);
    // A rigid frame: no column forces.
    for key in [
        "v_over_v_cr",
        "v_elongation_over_v_cr",
        "v_shortening_over_v_cr",
        "axial_force_max_n",
        "p_over_p_cr",
        "tension_over_p_cr",
    ] {
        assert!(peaks[key].is_null(), "{key}");
    }
    for key in ["deck_accel_g", "deck_disp_m", "theta_dot_rad_s", "om_over_om_cr"] {
        assert!(peaks[key].is_f64(), "{key}");
    }
    assert_eq!(j["kind"], "rigid");
    assert_eq!(j["law"], "linear");
    assert_eq!(j["dt_s"], 0.0025);
    assert_eq!(j["impacts"].as_u64(), Some(summary.impacts));
    assert_eq!(j["uplifts"].as_u64(), Some(summary.uplifts));
    assert!(summary.impacts > 3);
    // A rigid frame rocking freely on the ground never asks it to pull.
    assert!(j["lift_off_first_s"].is_null());
    assert!(j["rocking_time_fraction"].is_f64());
    assert!(j["simulated_time_s"].is_f64());
    assert!(j["excitation_end_s"].is_f64());
    assert_eq!(j["stats"]["steps"].as_u64(), Some(summary.stats.steps));
    assert_eq!(
        j["stats"]["rhs_evaluations"].as_u64(),
        Some(summary.stats.rhs_evaluations)
    );
    assert_eq!(
        j["stats"]["events_located"].as_u64(),
        Some(summary.stats.events_located)
    );
}

#[test]
fn summary_json_of_a_run_that_is_cut_short() {
    // Stopped after 1 s, before the first rest: neither rest nor overturn time.
    let (sys, theta0) = free_rocking_system();
    let summary = simulate(&sys, &Quiet, Initial::Free { theta0 }, 1.0, &mut NoHistory).unwrap();
    let j = summary_json(&summary, &sys);
    assert_eq!(j["outcome"], "duration_reached");
    assert!(j["rest_time_s"].is_null());
    assert!(j["overturn_time_s"].is_null());
}

/// The full header is the names of every column, in order.
#[test]
fn the_history_header_names_every_column() {
    let names: Vec<&str> = rocking_io::history_columns::ALL.iter().map(|c| c.name()).collect();
    assert_eq!(names.join(","), rocking_io::output::HISTORY_HEADER);
    let cols = rocking_io::history_columns::parse_columns("t_s, theta_rad").unwrap();
    assert_eq!(cols.len(), 2);
    let e = rocking_io::history_columns::parse_columns("t_s,theta").unwrap_err();
    assert!(e.to_string().contains("`theta`") && e.to_string().contains("theta_dot_rad_s"));
}
