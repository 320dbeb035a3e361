//! Globally adaptive Gauss–Kronrod (7–15) quadrature of a vector of integrands, the scheme of
//! QUADPACK's QAG: bisect the interval with the largest error estimate until the total estimate
//! is below the tolerance.

use crate::numeric::sort_f64;

/// The damping ratio below which a resonance's pieces are nested ([`resonance_breaks`]).
const NESTED_BELOW: f64 = 1e-4;

/// Where to split a quadrature over [lo, hi] of a spectrum with resonance peaks, given each
/// mode as (natural frequency Hz, damping ratio ζ): the ends and f (1 ± 3ζ') around every mode
/// with ζ' = ζ clamped to [10⁻⁴, 0.3], so that each resonance gets pieces matched to its
/// half-power width 2ζf; for a mode damped less than 10⁻⁴, pieces nested inside that at
/// f (1 ± 3ζ 10^k), k = 0, 1, …, below 3·10⁻⁴: a peak of width 10⁻¹⁰ f is then resolved by a
/// few pieces per decade of distance instead of by some thirty bisections of one piece (each a
/// Gauss–Kronrod rule of 15 points, and the quadrature ran out of pieces before converging).
/// Sorted, without repeats.
pub fn resonance_breaks(modes: impl IntoIterator<Item = (f64, f64)>, lo: f64, hi: f64) -> Vec<f64> {
    let mut breaks = vec![lo, hi];
    let mut push = |x: f64| {
        if x > lo && x < hi {
            breaks.push(x);
        }
    };
    for (f_hz, zeta) in modes {
        let width = zeta.clamp(NESTED_BELOW, 0.3);
        for c in [-3.0, 3.0] {
            push(f_hz * (1.0 + c * width));
            let mut inner = zeta.max(0.0);
            // Nested pieces down to ζ ≥ 1e-14 (below that f (1 ± 3ζ) is f in floating point).
            while (1e-14..NESTED_BELOW).contains(&inner) {
                push(f_hz * (1.0 + c * inner));
                inner *= 10.0;
            }
        }
    }
    sort_f64(&mut breaks);
    breaks.dedup();
    breaks
}

/// Kronrod abscissae on [−1, 1] (the non-negative half), QUADPACK `qk15`.
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights for `XGK`.
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_18,
    0.140_653_259_715_525_92,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_83,
];
/// Gauss weights for the 7-point rule at XGK[1], XGK[3], XGK[5], XGK[7].
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// The result of [`integrate`]: one integral per component, and whether the tolerance was met.
#[derive(Clone, Debug, PartialEq)]
pub struct Integral<const N: usize> {
    pub value: [f64; N],
    pub error: [f64; N],
    pub converged: bool,
}

struct Piece<const N: usize> {
    a: f64,
    b: f64,
    value: [f64; N],
    error: [f64; N],
}

/// An integrand of [`integrate_values`]: its values at a Gauss–Kronrod rule's 15 abscissae
/// per call, so that an integrand can share work between them.
pub trait Integrand<const N: usize> {
    /// The integrand at each of `x` (at most [`MAX_NODES_PER_CALL`]) into `out[..x.len()]`.
    fn values(&mut self, x: &[f64], out: &mut [[f64; N]]);
}

/// Most abscissae an [`Integrand`] is asked for at once: one rule's.
pub const MAX_NODES_PER_CALL: usize = 15;

/// A function of one abscissa as an [`Integrand`].
pub struct OneAtATime<F>(pub F);

impl<const N: usize, F: FnMut(f64) -> [f64; N]> Integrand<N> for OneAtATime<F> {
    fn values(&mut self, x: &[f64], out: &mut [[f64; N]]) {
        for (o, &x) in out.iter_mut().zip(x) {
            *o = (self.0)(x);
        }
    }
}

/// A function of several abscissae at once, `f(x, out)` filling `out[..x.len()]`, as an
/// [`Integrand`].
pub struct Batched<F>(pub F);

impl<const N: usize, F: FnMut(&[f64], &mut [[f64; N]])> Integrand<N> for Batched<F> {
    fn values(&mut self, x: &[f64], out: &mut [[f64; N]]) {
        (self.0)(x, out)
    }
}

impl<const N: usize, I: Integrand<N> + ?Sized> Integrand<N> for &mut I {
    fn values(&mut self, x: &[f64], out: &mut [[f64; N]]) {
        (**self).values(x, out)
    }
}

/// The 15 Kronrod abscissae of [a, b] in the order [`combine`] takes their values:
/// c − h x_j and c + h x_j for j = 0 … 6, then the centre c (c = (a + b)/2, h = (b − a)/2).
fn kronrod_nodes(a: f64, b: f64) -> [f64; 15] {
    let centre = 0.5 * (a + b);
    let half = 0.5 * (b - a);
    let mut x = [centre; 15];
    for j in 0..7 {
        let dx = half * XGK[j];
        x[2 * j] = centre - dx;
        x[2 * j + 1] = centre + dx;
    }
    x
}

/// The Gauss–Kronrod piece of [a, b], its 15 values from one call of `f`.
fn gauss_kronrod<const N: usize, I>(f: &mut I, a: f64, b: f64) -> Piece<N>
where
    I: Integrand<N> + ?Sized,
{
    let mut samples = [[0.0; N]; 15];
    f.values(&kronrod_nodes(a, b), &mut samples);
    combine(a, b, &samples)
}

/// The Gauss–Kronrod (7–15) piece of [a, b] from the integrand's values at
/// [`kronrod_nodes`]: K = h Σ w_k f(x_k), the Gauss rule G on every second node, and
/// QUADPACK's error estimate from |K − G|.
fn combine<const N: usize>(a: f64, b: f64, samples: &[[f64; N]; 15]) -> Piece<N> {
    let half = 0.5 * (b - a);
    let fc = samples[14];
    let mut kronrod = fc.map(|v| v * WGK[7]);
    let mut gauss = fc.map(|v| v * WG[3]);
    for j in 0..7 {
        let (f1, f2) = (samples[2 * j], samples[2 * j + 1]);
        for c in 0..N {
            let s = f1[c] + f2[c];
            kronrod[c] += WGK[j] * s;
            if j % 2 == 1 {
                gauss[c] += WG[j / 2] * s;
            }
        }
    }
    let value = kronrod.map(|v| v * half);
    let mut error = [0.0; N];
    for c in 0..N {
        // QUADPACK's estimate: |K − G| scaled by the size of f about its mean, (200 e / s)^1.5,
        // which is realistic for a converged rule where |K − G| alone is far too pessimistic.
        let mean = kronrod[c] * 0.5;
        let mut asc = WGK[7] * (fc[c] - mean).abs();
        for j in 0..7 {
            asc +=
                WGK[j] * ((samples[2 * j][c] - mean).abs() + (samples[2 * j + 1][c] - mean).abs());
        }
        asc *= half.abs();
        let raw = ((kronrod[c] - gauss[c]) * half).abs();
        error[c] = if asc > 0.0 && raw > 0.0 {
            // x^1.5 as x √x: a square root (one instruction in wasm) for libm's pow.
            let x = 200.0 * raw / asc;
            asc * (x * x.sqrt()).min(1.0)
        } else {
            raw
        };
        error[c] = error[c].max(50.0 * f64::EPSILON * value[c].abs());
    }
    Piece { a, b, value, error }
}

/// ∫ f over [breaks[0], breaks.last()], each component to a relative tolerance `rel_tol` of its
/// own integral, starting from the pieces between consecutive `breaks` (put them at peaks).
/// Stops after `max_pieces` pieces with `converged = false`, and likewise when round-off
/// keeps the tolerance out of reach, by QUADPACK's tests in QAG (Piessens et al., *QUADPACK*,
/// 1983, §4.1, `qage`: `iroff1`, `iroff2`): a bisection that leaves the integral unchanged to
/// 1e-5 while its error estimate stays at 99 % or more of the piece's, six times, or (past ten
/// pieces) one whose estimate exceeds the piece's, twenty times, means the integrand is known
/// only to the level of its round-off there (a nearly undamped resonance in badly scaled
/// coordinates: the amplitudes scatter between neighbouring frequencies), and further pieces
/// only spend evaluations. The error then returned is the estimate reached.
pub fn integrate<const N: usize>(
    f: impl FnMut(f64) -> [f64; N],
    breaks: &[f64],
    rel_tol: f64,
    max_pieces: usize,
) -> Integral<N> {
    integrate_values(OneAtATime(f), breaks, rel_tol, max_pieces)
}

/// [`integrate`] of an [`Integrand`] asked for a rule's 15 values at once: the
/// same pieces, nodes and sums, so the same integral to the bit when its values are.
pub fn integrate_values<const N: usize>(
    mut f: impl Integrand<N>,
    breaks: &[f64],
    rel_tol: f64,
    max_pieces: usize,
) -> Integral<N> {
    // The page's wasm module takes the integrand as `dyn`: one copy of the rule and its
    // bisection per N instead of one per integrand (three there), 1.5 KB gzipped of its first
    // load for 1.7 % more instructions in drawing its figures (session 10, docs/benchmarks.md);
    // every other build keeps each integrand inlined into the rule.
    #[cfg(all(target_arch = "wasm32", not(feature = "extra")))]
    let f: &mut dyn Integrand<N> = &mut f;
    #[cfg(not(all(target_arch = "wasm32", not(feature = "extra"))))]
    let f = &mut f;
    integrate_in(f, breaks, rel_tol, max_pieces)
}

/// [`integrate`] of the integrand `f`, an [`Integrand`] or (in the page's module) a `dyn` one.
fn integrate_in<const N: usize, F>(
    f: &mut F,
    breaks: &[f64],
    rel_tol: f64,
    max_pieces: usize,
) -> Integral<N>
where
    F: Integrand<N> + ?Sized,
{
    // Room for the bisections a figure's integral typically takes, so that the list is not
    // regrown piece by piece (the same pieces in the same order).
    let mut pieces: Vec<Piece<N>> = Vec::with_capacity(breaks.len() + 32);
    pieces.extend(
        breaks
            .windows(2)
            .filter(|w| w[1] > w[0])
            .map(|w| gauss_kronrod(f, w[0], w[1])),
    );
    let (mut round_off_same, mut round_off_worse) = (0, 0);
    loop {
        let mut value = [0.0; N];
        let mut error = [0.0; N];
        for p in &pieces {
            for c in 0..N {
                value[c] += p.value[c];
                error[c] += p.error[c];
            }
        }
        // The component furthest from its tolerance decides which piece to split.
        let ratio = |c: usize| error[c] / (rel_tol * value[c].abs()).max(f64::MIN_POSITIVE);
        let worst = (0..N).max_by(|&i, &j| ratio(i).total_cmp(&ratio(j)));
        let done = worst.is_none_or(|c| ratio(c) <= 1.0);
        let round_off = round_off_same >= 6 || round_off_worse >= 20;
        if done || round_off || pieces.len() >= max_pieces {
            return Integral {
                value,
                error,
                converged: done,
            };
        }
        let c = worst.unwrap_or(0);
        let (k, _) = pieces
            .iter()
            .enumerate()
            .max_by(|x, y| x.1.error[c].total_cmp(&y.1.error[c]))
            .expect("at least one piece");
        let p = pieces.swap_remove(k);
        let mid = 0.5 * (p.a + p.b);
        if mid <= p.a || mid >= p.b {
            // The piece cannot be split further in floating point.
            return Integral {
                value,
                error,
                converged: false,
            };
        }
        let (left, right) = (gauss_kronrod(f, p.a, mid), gauss_kronrod(f, mid, p.b));
        let (v2, e2) = (
            left.value[c] + right.value[c],
            left.error[c] + right.error[c],
        );
        if (p.value[c] - v2).abs() <= 1e-5 * v2.abs() && e2 >= 0.99 * p.error[c] {
            round_off_same += 1;
        }
        if pieces.len() > 10 && e2 > p.error[c] {
            round_off_worse += 1;
        }
        pieces.push(left);
        pieces.push(right);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn closed_forms() {
        // ∫₀^π sin = 2, ∫₀¹ x⁴ = 1/5, and a sharp Lorentzian ∫ 1/(x² + ε²) = (2/ε) atan(1/ε).
        let eps = 1e-3;
        let r = integrate(
            |x| {
                [
                    x.sin(),
                    x.powi(4),
                    1.0 / ((x - 0.5) * (x - 0.5) + eps * eps),
                ]
            },
            &[0.0, 0.5, 1.0],
            1e-11,
            2000,
        );
        assert!(r.converged);
        // The first two components run over [0, 1]: sin gives 1 − cos 1.
        assert!((r.value[0] - (1.0 - 1f64.cos())).abs() < 1e-12);
        assert!((r.value[1] - 0.2).abs() < 1e-13);
        let lorentz = 2.0 / eps * (0.5 / eps).atan();
        assert!(
            (r.value[2] / lorentz - 1.0).abs() < 1e-10,
            "{}",
            r.value[2] / lorentz
        );
    }

    #[test]
    fn a_nearly_undamped_resonance_is_resolved_by_nested_pieces() {
        // |1/(1 − r² + 2iζr)|² of one mode (f₀ = 3.5 Hz, ζ = 4e-9: the implausible car of
        // tests/browser/plausible.test.mjs at n_s = 0) over 0–10 Hz: ∫ ≈ (π/4) f₀/ζ (the
        // half-power integral, to O(ζ) and the tails' (f₀/10)⁴). Pieces nested at
        // f₀(1 ± 3ζ·10^k) converge in a few hundred evaluations; the clamped f₀(1 ± 3e-4)
        // alone ran out of pieces.
        let (f0, zeta) = (3.5, 4e-9);
        let h2 = |f: f64| {
            let r = f / f0;
            1.0 / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2))
        };
        let breaks = resonance_breaks([(f0, zeta)], 0.0, 10.0);
        assert_eq!(breaks.len(), 2 + 2 * 5 + 2, "{breaks:?}");
        let mut calls = 0;
        let r = integrate(
            |f| {
                calls += 1;
                [h2(f)]
            },
            &breaks,
            1e-9,
            4000,
        );
        assert!(r.converged);
        assert!(calls < 2500, "{calls} evaluations");
        // Off the peak, the exact ∫ of the rest: the principal value of the two tails.
        let lorentzian = std::f64::consts::FRAC_PI_4 * f0 / zeta;
        assert!(
            (r.value[0] / lorentzian - 1.0).abs() < 1e-6,
            "{} vs {lorentzian}",
            r.value[0]
        );
        // A mode damped 1e-4 or more keeps its two breaks (the reproduction's pieces).
        let kept = resonance_breaks([(f0, 0.05)], 0.0, 10.0);
        assert_eq!(kept, vec![0.0, f0 * (1.0 - 0.15), f0 * (1.0 + 0.15), 10.0]);
    }

    #[test]
    fn round_off_stops_the_subdivision() {
        // A smooth integrand known only to 1e-3 (a deterministic scatter from the abscissa's
        // bits, as a solve in badly scaled coordinates gives): the tolerance 1e-9 is out of
        // reach; QUADPACK's round-off tests stop it at a sixth of the 4000 pieces allowed
        // (120,000 evaluations), with the value within its scatter and not converged.
        let mut calls = 0;
        let r = integrate(
            |x: f64| {
                calls += 1;
                let bits = x.to_bits().wrapping_mul(0x9E37_79B9_7F4A_7C15);
                let noise = (bits >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                [x.exp() * (1.0 + 2e-3 * noise)]
            },
            &[0.0, 1.0],
            1e-9,
            4000,
        );
        assert!(!r.converged);
        assert!(calls < 20_000, "{calls} evaluations");
        let exact = 1f64.exp() - 1.0;
        assert!((r.value[0] / exact - 1.0).abs() < 1e-3, "{}", r.value[0]);
    }
}
