//! Sorting by floating-point keys, written once.
//!
//! The standard library's stable sort is monomorphised for every element type and comparison
//! it is used with (about 3–5 KB of wasm each, with its small-sort networks); the core sorts
//! only short lists of records (modes, peaks, curves: tens of elements) and plain grids of
//! frequencies, so it uses one insertion sort for the former and one heapsort of `f64` for the
//! latter. Both order by IEEE 754 total order (`f64::total_cmp`), as the standard
//! sorts did here, and give exactly their results: the insertion sort is stable, and for plain
//! `f64` values stability is unobservable (total order tells −0 from +0 and NaNs apart).

/// Sorts `values` ascending in total order (NaNs last): heapsort (Williams 1964, Floyd's
/// heap construction), O(n log n) in every case, in a few hundred bytes of wasm where the
/// standard unstable sort (pattern-defeating quicksort with its small-sort networks) takes
/// about 5 KB: the page's first load keeps the difference.
pub fn sort_f64(values: &mut [f64]) {
    let n = values.len();
    // Builds a max-heap, then moves its top to the end of the shrinking heap.
    for start in (0..n / 2).rev() {
        sift_down(values, start, n);
    }
    for end in (1..n).rev() {
        values.swap(0, end);
        sift_down(values, 0, end);
    }
}

/// Restores the max-heap order of `v[..end]` below `root` (children of i at 2i + 1, 2i + 2).
fn sift_down(v: &mut [f64], mut root: usize, end: usize) {
    loop {
        let mut child = 2 * root + 1;
        if child >= end {
            return;
        }
        if child + 1 < end && v[child].total_cmp(&v[child + 1]).is_lt() {
            child += 1;
        }
        if v[root].total_cmp(&v[child]).is_ge() {
            return;
        }
        v.swap(root, child);
        root = child;
    }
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

        // Every length up to 40 (the heap's odd and even ends) and a longer list with runs
        // and repeats, against the standard sort.
        let mut x = 0.5_f64;
        for n in (0..=40).chain([1000]) {
            let mut v: Vec<f64> = (0..n)
                .map(|i| {
                    x = (x * 3.9 * (1.0 - x)).clamp(1e-9, 1.0 - 1e-9);
                    if i % 7 == 0 {
                        2.0
                    } else {
                        (x * 20.0).floor() - 10.0
                    }
                })
                .collect();
            let mut want = v.clone();
            want.sort_by(f64::total_cmp);
            sort_f64(&mut v);
            assert_eq!(bits(&v), bits(&want), "n = {n}");
        }
    }
}
