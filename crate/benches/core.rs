//! Native medians of the core's hot paths (`./build.sh bench` collects them with the wasm ones).

use criterion::{criterion_group, criterion_main, Criterion};
use railcar::extended::ExtendedCar;
use railcar::figures::{all_plots, extended_all_plots};
use railcar::profile::{analyse_profile, synthesize_profile, ProfileOptions};
use railcar::reproduce_paper;
use railcar::Response;
use railcar::Units;
use railcar::{joint_optimise, pareto_front};
use railcar::{transfer_curves, FigureSettings};
use railcar::{Band, Input, PowerLawSpectrum, RandomInput, TrackInput, TrackSpectrum};
use railcar::{Bounds, Criterion as Objectives, Objective};
use railcar::{CarParameters, Location, Parameter};
use std::hint::black_box;
use std::time::Duration;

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
    // Issue 11: the paper's car with pitch and the trucks' delay on FRA class 4 at 110 mph,
    // every figure of the extended car (Figs. 3-14, the filters and the modes) at 201 values
    // per sweep, and the slider's draft of them (21 values, minimisers unrefined).
    let ext = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let fra4 = FigureSettings {
        spectrum: RandomInput::Track(TrackInput {
            spectrum: TrackSpectrum::Fra { class: 4 },
            speed_mph: 110.0,
        }),
        ..FigureSettings::default()
    };
    let draft = FigureSettings {
        points: 21,
        draft: true,
        ..fra4.clone()
    };
    slow.bench_function("extended_all_figures", |b| {
        b.iter(|| black_box(extended_all_plots(&ext, &fra4, Units::Us).expect("valid")))
    });
    slow.bench_function("extended_draft", |b| {
        b.iter(|| black_box(extended_all_plots(&ext, &draft, Units::Us).expect("valid")))
    });
    slow.finish();

    // Issue 5's design searches: f_g, n_g, n_s jointly on rms at the car centre (high estimate),
    // and the 21-point centre-versus-end front of that criterion.
    let free = [Parameter::Fg, Parameter::Ng, Parameter::Ns];
    let rms_centre = Objective::paper(
        Input::paper(PowerLawSpectrum::HIGH),
        Objectives::Rms,
        Location::Centre,
    );
    let mut design = c.benchmark_group("design");
    design.sample_size(10);
    design.bench_function("joint_rms_centre", |b| {
        b.iter(|| {
            black_box(joint_optimise(
                &rms_centre,
                &p,
                &free,
                &Bounds::PAPER,
                &mut |_| {},
            ))
            .expect("valid")
        })
    });
    design.bench_function("pareto_21", |b| {
        b.iter(|| {
            black_box(pareto_front(
                &rms_centre,
                &p,
                &free,
                &Bounds::PAPER,
                21,
                &mut |_| {},
            ))
            .expect("valid")
        })
    });
    design.finish();

    // A 1,000,000-point profile CSV (distance in ft to 3 decimals, elevation in inches to 5),
    // built once; the timed part is the page's whole import and analysis.
    let elevation_m = synthesize_profile(|nu| 1e-6 / (nu * nu) + 1e-8, 1_000_000, 0.3048, 1);
    let csv: String = elevation_m
        .iter()
        .enumerate()
        .map(|(i, e)| format!("{:.3},{:.5}\n", i as f64, e / 0.0254))
        .collect();
    let mut profile = c.benchmark_group("profile");
    profile.sample_size(10);
    profile.warm_up_time(Duration::from_secs(1));
    profile.measurement_time(Duration::from_secs(5));
    profile.bench_function("import_welch_1m", |b| {
        b.iter(|| {
            black_box(analyse_profile(
                black_box(csv.as_bytes()),
                &ProfileOptions::default(),
            ))
            .expect("a valid profile")
        })
    });
    profile.finish();
}

criterion_group!(core, benches);
criterion_main!(core);
