//! Native medians of the core's hot paths (`./build.sh bench` collects them with the wasm ones).

use criterion::{criterion_group, criterion_main, Criterion};
use railcar::figures::all_plots;
use railcar::model::CarParameters;
use railcar::reproduce::reproduce_paper;
use railcar::response::Response;
use railcar::spectra::Band;
use railcar::sweeps::{transfer_curves, FigureSettings};
use railcar::units::Units;
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let p = CarParameters::PAPER;
    let r = Response::new(&p);
    let mut f = 0.0;
    c.bench_function("tf_eval", |b| {
        b.iter(|| {
            f = (f + 0.013) % 15.0;
            black_box(r.transfer_functions3(black_box(f)))
        })
    });
    c.bench_function("figure3", |b| {
        b.iter(|| black_box(transfer_curves(&p, Band::PEAKS, 1501)))
    });
    let mut slow = c.benchmark_group("slow");
    slow.sample_size(20);
    slow.bench_function("all_figures", |b| {
        b.iter(|| black_box(all_plots(&p, &FigureSettings::default(), Units::Us).expect("valid")))
    });
    slow.bench_function("reproduce", |b| b.iter(|| black_box(reproduce_paper())));
    slow.finish();
}

criterion_group!(core, benches);
criterion_main!(core);
