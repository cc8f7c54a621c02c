//! The cases of the 10,000-case sweep (`examples/sweeps/elcentro-10000.toml`) run one by
//! one through the library, without the sweep's machinery: every 10th case (the cases of
//! `rocking sweep --shard 0/10`), each run as a single analysis. Its time per
//! case is the reference for the sweep's (benchmarks/README.md).
//!
//! Needs `elCentro.AT2` from `ROCKING_RECORDS_DIR`; says that it was skipped otherwise.

use criterion::{criterion_group, criterion_main, Criterion};
use rocking::analysis::timestep::{at_dt, auto_dt, ExcitationScales};
use rocking::analysis::{simulate, Initial, NoHistory};
use rocking::dynamics::System;
use rocking::excitation::{GroundMotion, Record};
use rocking_io::presets::preset_toml;
use rocking_io::records::{read_bytes, ReadOptions};
use rocking_io::sweep_model::variant;
use rocking_io::sweep_results::{row, Played};
use rocking_io::sweep_spec::{parse_spec, CaseMotion};
use std::path::Path;

const SPEC: &str = include_str!("../../../examples/sweeps/elcentro-10000.toml");

fn cases(c: &mut Criterion) {
    let Ok(dir) = std::env::var("ROCKING_RECORDS_DIR") else {
        eprintln!("sweep_cases: skipped, ROCKING_RECORDS_DIR is not set");
        return;
    };
    let bytes = std::fs::read(Path::new(&dir).join("elCentro.AT2")).unwrap();
    let spec = parse_spec(SPEC, "elcentro-10000.toml", Path::new(&dir)).unwrap();
    let model = preset_toml("paper-model").unwrap();
    // Each case as a single analysis: its model compiled and its motion scaled beforehand,
    // so that only the analysis is timed.
    let runs: Vec<(System, Record)> = (0..spec.count())
        .step_by(10)
        .map(|n| {
            let case = spec.case(n);
            let m = variant(&spec, &model, "paper-model", &case.vary, Some(case.kind)).unwrap();
            let sys = System::new(&m.structure, &m.analysis).unwrap();
            let CaseMotion::Record { pga_g: Some(pga), .. } = case.motion else {
                unreachable!()
            };
            let rec = read_bytes(&bytes, "elCentro.AT2", &ReadOptions::default())
                .unwrap()
                .to_record()
                .unwrap();
            let rec = rec
                .time_scaled(0.125)
                .unwrap()
                .scaled_to_pga(pga * sys.gravity())
                .unwrap();
            // At the step the sweep takes: the automatic one (the preset gives none).
            let sys = at_dt(&sys, auto_dt(&sys, &ExcitationScales::sampled(rec.dt())).dt).unwrap();
            (sys, rec)
        })
        .collect();
    let mut g = c.benchmark_group("sweep_cases");
    g.sample_size(10);
    g.bench_function("elcentro_every_10th_of_10020_serial", |b| {
        b.iter(|| {
            for (sys, rec) in &runs {
                let d = rec.end_time() + 5.0;
                criterion::black_box(simulate(sys, rec, Initial::AtRest, d, &mut NoHistory).unwrap());
            }
        })
    });
    // What a sweep adds to each case: its row of results.csv.
    let (sys, rec) = &runs[runs.len() / 2];
    let summary = simulate(sys, rec, Initial::AtRest, rec.end_time() + 5.0, &mut NoHistory).unwrap();
    let case = spec.case(5010);
    let played = Played {
        pga_g: Some(0.3),
        vertical_pga_g: None,
        dt_s: Some(sys.analysis().dt),
    };
    g.sample_size(50);
    // What a sweep adds to each case: its variant set to the case's automatic step.
    let scales = ExcitationScales::sampled(rec.dt());
    g.bench_function("automatic_step", |b| {
        b.iter(|| criterion::black_box(at_dt(sys, auto_dt(sys, &scales).dt).unwrap()))
    });
    g.bench_function("results_row", |b| {
        b.iter(|| criterion::black_box(row(&spec, &case, played, Ok(&summary))))
    });
    g.finish();
}

criterion_group!(benches, cases);
criterion_main!(benches);
