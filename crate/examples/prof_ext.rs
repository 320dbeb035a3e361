use railcar::extended::ExtendedCar;
use railcar::figures::extended_all_plots;
use railcar::{FigureSettings, RandomInput, TrackInput, TrackSpectrum, Units};
fn main() {
    let draft = std::env::args().nth(1).as_deref() == Some("draft");
    let ext = ExtendedCar::paper_with_pitch_and_delay(110.0);
    let mut s = FigureSettings {
        spectrum: RandomInput::Track(TrackInput {
            spectrum: TrackSpectrum::Fra { class: 4 },
            speed_mph: 110.0,
        }),
        ..FigureSettings::default()
    };
    if draft {
        s.points = 21;
        s.draft = true;
    }
    let n: usize = std::env::args()
        .nth(2)
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let t = std::time::Instant::now();
    for _ in 0..n {
        std::hint::black_box(extended_all_plots(&ext, &s, Units::Us).unwrap());
    }
    eprintln!("{:.1} ms each", t.elapsed().as_secs_f64() * 1e3 / n as f64);
}
