//! The paper-model pier, rigid and flexible (and its fixed-base twin), under a 0.2 g, 3 Hz
//! harmonic for 53.7 s at dt = 0.0025 s (21,480 steps; it rocks throughout, about 300
//! impacts, no overturning), keeping only the summary.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use rocking::prelude::*;
use rocking::samples;

fn harmonic(c: &mut Criterion) {
    let frame = samples::paper_model();
    let ground = Harmonic::new(0.2 * frame.gravity, 3.0, 53.7, 0.0).unwrap();
    let mut group = c.benchmark_group("harmonic_0.2g_3Hz_53.7s");
    for kind in [Kind::Rigid, Kind::Flexible, Kind::Fixed] {
        let analysis = Analysis {
            kind,
            ..Analysis::default()
        };
        let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
        group.bench_function(kind.name(), |b| {
            b.iter(|| simulate(black_box(&sys), &ground, Initial::AtRest, 53.7, &mut NoHistory).unwrap())
        });
    }
    group.finish();
}

fn free_rocking(c: &mut Criterion) {
    // docs/model.md#cf-linear-rocking: rigid linear free rocking of MODEL_B032 to rest (376 impacts).
    let frame = samples::paper_model_wide();
    let analysis = Analysis {
        kind: Kind::Rigid,
        law: Law::Linear,
        ..Analysis::default()
    };
    let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
    let theta0 = 0.32 * frame.theta_cr();
    c.bench_function("free_rocking_rigid_linear_to_rest", |b| {
        b.iter(|| simulate(black_box(&sys), &Quiet, Initial::Free { theta0 }, 60.0, &mut NoHistory).unwrap())
    });
}

criterion_group!(benches, harmonic, free_rocking);
criterion_main!(benches);
