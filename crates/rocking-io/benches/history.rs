//! Writing `history.csv`: the 21,480 rows (plus the rows at the events) of the flexible
//! `paper-model` pier under a 0.2 g, 3 Hz harmonic for 53.7 s at dt = 0.0025 s, recorded
//! once in memory and then written to `std::io::sink()`, so that only the formatting is
//! timed.

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use rocking::prelude::*;
use rocking::samples;
use rocking_io::output::HistoryCsv;

fn history(c: &mut Criterion) {
    let frame = samples::paper_model();
    let g = frame.gravity;
    let ground = Harmonic::new(0.2 * g, 3.0, 53.7, 0.0).unwrap();
    let sys = System::new(&Structure::AFrame(frame), &Analysis::default()).unwrap();
    let mut h = History::default();
    simulate(&sys, &ground, Initial::AtRest, 53.7, &mut h).unwrap();
    let rows = h.samples;
    let mut group = c.benchmark_group("history_csv");
    group.throughput(Throughput::Elements(rows.len() as u64));
    group.bench_function("harmonic_0.2g_3Hz_53.7s_flexible", |b| {
        b.iter(|| {
            let mut w = HistoryCsv::new(std::io::sink(), g);
            for s in &rows {
                w.write_sample(black_box(s));
            }
            w.finish().unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, history);
criterion_main!(benches);
