//! Grids of evaluation points.

/// `count` points spaced evenly in log between `lo` and `hi` (both > 0).
pub fn log_space(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let (a, b) = (lo.ln(), hi.ln());
    let last = count.saturating_sub(1).max(1) as f64;
    (0..count)
        .map(|i| (a + (b - a) * i as f64 / last).exp())
        .collect()
}

/// `count` points spaced evenly between `lo` and `hi`.
pub fn lin_space(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let last = count.saturating_sub(1).max(1) as f64;
    (0..count)
        .map(|i| lo + (hi - lo) * i as f64 / last)
        .collect()
}
