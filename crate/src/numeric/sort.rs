//! Sorting by floating-point keys, written once.
//!
//! The standard library's stable sort is monomorphised for every element type and comparison
//! it is used with (about 3–5 KB of wasm each, with its small-sort networks); the core sorts
//! only short lists of records (modes, peaks, curves: tens of elements) and plain grids of
//! frequencies, so it uses one insertion sort for the former and one unstable sort of `f64`
//! for the latter. Both order by IEEE 754 total order (`f64::total_cmp`), as the standard
//! sorts did here, and give exactly their results: the insertion sort is stable, and for plain
//! `f64` values stability is unobservable (total order tells −0 from +0 and NaNs apart).

/// Sorts `values` ascending in total order (NaNs last).
pub fn sort_f64(values: &mut [f64]) {
    values.sort_unstable_by(f64::total_cmp);
}

/// Sorts `items` ascending by `key` in total order, stably (equal keys keep their order).
/// Quadratic: for the short lists of records the core sorts (tens of elements).
pub fn sort_by_f64_key<T>(items: &mut [T], key: impl Fn(&T) -> f64) {
    for i in 1..items.len() {
        let mut j = i;
        while j > 0 && key(&items[j - 1]).total_cmp(&key(&items[j])).is_gt() {
            items.swap(j - 1, j);
            j -= 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// Against the standard library's stable sort, on records with repeated keys (stability)
    /// and on plain values with ±0 and NaN.
    #[test]
    fn agrees_with_the_standard_stable_sort() {
        let keys = [3.0, -1.0, 2.5, 3.0, 0.0, -0.0, 2.5, 1e-300, -7.0, 3.0];
        let mut records: Vec<(f64, usize)> = keys.iter().copied().zip(0..).collect();
        let mut expected = records.clone();
        expected.sort_by(|a, b| a.0.total_cmp(&b.0));
        sort_by_f64_key(&mut records, |r| r.0);
        assert_eq!(records, expected);

        let mut values = vec![f64::NAN, 2.0, -0.0, 0.0, -3.5, f64::INFINITY, 2.0];
        let mut std_sorted = values.clone();
        std_sorted.sort_by(f64::total_cmp);
        sort_f64(&mut values);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&values), bits(&std_sorted));
    }
}
