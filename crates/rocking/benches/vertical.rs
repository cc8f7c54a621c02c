//! What the support's reactions and a vertical motion cost: the paper-model pier (rigid,
//! flexible, fixed) under the harmonic of `harmonic.rs` (0.2 g, 3 Hz, 53.7 s at dt =
//! 0.0025 s, 21,480 steps), keeping only the summary, (a) as it is, (b) with the reactions
//! asked for (`WithReactions`), (c) with a vertical harmonic of 0.13 g at 5 Hz beside it
//! (which computes the reactions too).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use rocking::analysis::observer::WithReactions;
use rocking::prelude::*;
use rocking::samples;

fn vertical(c: &mut Criterion) {
    let frame = samples::paper_model();
    let g = frame.gravity;
    let ground = Harmonic::new(0.2 * g, 3.0, 53.7, 0.0).unwrap();
    let both = WithVertical::new(ground, Harmonic::new(0.13 * g, 5.0, 53.7, 0.0).unwrap());
    let mut group = c.benchmark_group("vertical_0.2g_3Hz_53.7s");
    for kind in [Kind::Rigid, Kind::Flexible, Kind::Fixed] {
        let analysis = Analysis {
            kind,
            ..Analysis::default()
        };
        let sys = System::new(&Structure::AFrame(frame.clone()), &analysis).unwrap();
        group.bench_function(format!("{}/horizontal", kind.name()), |b| {
            b.iter(|| simulate(black_box(&sys), &ground, Initial::AtRest, 53.7, &mut NoHistory).unwrap())
        });
        group.bench_function(format!("{}/reactions", kind.name()), |b| {
            b.iter(|| {
                let mut obs = WithReactions(NoHistory);
                simulate(black_box(&sys), &ground, Initial::AtRest, 53.7, &mut obs).unwrap()
            })
        });
        group.bench_function(format!("{}/vertical", kind.name()), |b| {
            b.iter(|| simulate(black_box(&sys), &both, Initial::AtRest, 53.7, &mut NoHistory).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, vertical);
criterion_main!(benches);
