use num_complex::Complex64;
use railcar::extended::{ExtendedCar, ExtendedResponse, ResponsePoint};
use railcar::PointEvaluator;
fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let car = if which == "m" {
        ExtendedCar::manchester_benchmark_1(110.0)
    } else {
        ExtendedCar::paper_with_pitch_and_delay(110.0)
    };
    let r = ExtendedResponse::new(&car).unwrap();
    let e = PointEvaluator::new(&r, &car, &ResponsePoint::MAIN);
    eprintln!("blocks {:?}", e.block_sizes());
    let mut out = [Complex64::new(0.0, 0.0); 4];
    let mut sink = 0.0;
    for i in 0..100_000 {
        e.accelerations(0.1 + i as f64 * 1e-4, &mut out);
        sink += out[0].re;
    }
    println!("{sink}");
}
