//! Two f64 lanes for the fast evaluator's two frequencies at a time
//! ([`crate::study::PointEvaluator::accelerations_many`]): a wasm simd128 `f64x2` in the
//! on-demand module (built with `-C target-feature=+simd128`), else a pair of f64 (natively
//! LLVM may put it in one SSE2 register; the crate has no unsafe code for x86's intrinsics). Every operation is IEEE's lane by lane, so lane j
//! of a computation gives the bits the same scalar operations in the same order give; the
//! comparisons give masks, and [`F2::select`] picks by them lane by lane.

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod imp {
    use core::arch::wasm32::{
        f64x2, f64x2_abs, f64x2_add, f64x2_div, f64x2_eq, f64x2_extract_lane, f64x2_gt, f64x2_le,
        f64x2_mul, f64x2_neg, f64x2_splat, f64x2_sub, i64x2_bitmask, v128, v128_and, v128_andnot,
        v128_bitselect,
    };

    /// Two f64.
    #[derive(Clone, Copy, Debug)]
    pub struct F2(v128);

    /// Two lanes' booleans (all ones or all zeros per lane).
    #[derive(Clone, Copy, Debug)]
    pub struct M2(v128);

    impl F2 {
        pub const ZERO: F2 = F2(f64x2(0.0, 0.0));
        #[inline(always)]
        pub fn new(a: f64, b: f64) -> F2 {
            F2(f64x2(a, b))
        }
        #[inline(always)]
        pub fn splat(a: f64) -> F2 {
            F2(f64x2_splat(a))
        }
        #[inline(always)]
        pub fn lane(self, j: usize) -> f64 {
            if j == 0 {
                f64x2_extract_lane::<0>(self.0)
            } else {
                f64x2_extract_lane::<1>(self.0)
            }
        }
        #[inline(always)]
        pub fn add(self, o: F2) -> F2 {
            F2(f64x2_add(self.0, o.0))
        }
        #[inline(always)]
        pub fn sub(self, o: F2) -> F2 {
            F2(f64x2_sub(self.0, o.0))
        }
        #[inline(always)]
        pub fn mul(self, o: F2) -> F2 {
            F2(f64x2_mul(self.0, o.0))
        }
        #[inline(always)]
        pub fn div(self, o: F2) -> F2 {
            F2(f64x2_div(self.0, o.0))
        }
        #[inline(always)]
        pub fn neg(self) -> F2 {
            F2(f64x2_neg(self.0))
        }
        #[inline(always)]
        pub fn abs(self) -> F2 {
            F2(f64x2_abs(self.0))
        }
        #[inline(always)]
        pub fn gt(self, o: F2) -> M2 {
            M2(f64x2_gt(self.0, o.0))
        }
        #[inline(always)]
        pub fn le(self, o: F2) -> M2 {
            M2(f64x2_le(self.0, o.0))
        }
        /// Where the lane is finite: x − x = 0 (NaN for ±∞ and NaN).
        #[inline(always)]
        pub fn finite(self) -> M2 {
            M2(f64x2_eq(f64x2_sub(self.0, self.0), f64x2_splat(0.0)))
        }
        /// `a` where `m` holds, else `b`.
        #[inline(always)]
        pub fn select(m: M2, a: F2, b: F2) -> F2 {
            F2(v128_bitselect(a.0, b.0, m.0))
        }
    }

    impl M2 {
        #[inline(always)]
        pub fn and(self, o: M2) -> M2 {
            M2(v128_and(self.0, o.0))
        }
        /// `self` and not `o`.
        #[inline(always)]
        pub fn and_not(self, o: M2) -> M2 {
            M2(v128_andnot(self.0, o.0))
        }
        /// Bit j set where lane j holds.
        #[inline(always)]
        pub fn bits(self) -> u8 {
            i64x2_bitmask(self.0)
        }
    }
}

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
mod imp {
    /// Two f64.
    #[derive(Clone, Copy, Debug)]
    #[repr(align(16))]
    pub struct F2([f64; 2]);

    /// Two lanes' booleans.
    #[derive(Clone, Copy, Debug)]
    pub struct M2([bool; 2]);

    impl F2 {
        pub const ZERO: F2 = F2([0.0, 0.0]);
        #[inline(always)]
        pub fn new(a: f64, b: f64) -> F2 {
            F2([a, b])
        }
        #[inline(always)]
        pub fn splat(a: f64) -> F2 {
            F2([a, a])
        }
        #[inline(always)]
        pub fn lane(self, j: usize) -> f64 {
            self.0[j & 1]
        }
        #[inline(always)]
        fn map2(self, o: F2, f: impl Fn(f64, f64) -> f64) -> F2 {
            F2([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
        }
        #[inline(always)]
        pub fn add(self, o: F2) -> F2 {
            self.map2(o, |a, b| a + b)
        }
        #[inline(always)]
        pub fn sub(self, o: F2) -> F2 {
            self.map2(o, |a, b| a - b)
        }
        #[inline(always)]
        pub fn mul(self, o: F2) -> F2 {
            self.map2(o, |a, b| a * b)
        }
        #[inline(always)]
        pub fn div(self, o: F2) -> F2 {
            self.map2(o, |a, b| a / b)
        }
        #[inline(always)]
        pub fn neg(self) -> F2 {
            F2([-self.0[0], -self.0[1]])
        }
        #[inline(always)]
        pub fn abs(self) -> F2 {
            F2([self.0[0].abs(), self.0[1].abs()])
        }
        #[inline(always)]
        pub fn gt(self, o: F2) -> M2 {
            M2([self.0[0] > o.0[0], self.0[1] > o.0[1]])
        }
        #[inline(always)]
        pub fn le(self, o: F2) -> M2 {
            M2([self.0[0] <= o.0[0], self.0[1] <= o.0[1]])
        }
        /// Where the lane is finite.
        #[inline(always)]
        pub fn finite(self) -> M2 {
            M2([self.0[0].is_finite(), self.0[1].is_finite()])
        }
        /// `a` where `m` holds, else `b`.
        #[inline(always)]
        pub fn select(m: M2, a: F2, b: F2) -> F2 {
            F2([
                if m.0[0] { a.0[0] } else { b.0[0] },
                if m.0[1] { a.0[1] } else { b.0[1] },
            ])
        }
    }

    impl M2 {
        #[inline(always)]
        pub fn and(self, o: M2) -> M2 {
            M2([self.0[0] && o.0[0], self.0[1] && o.0[1]])
        }
        /// `self` and not `o`.
        #[inline(always)]
        pub fn and_not(self, o: M2) -> M2 {
            M2([self.0[0] && !o.0[0], self.0[1] && !o.0[1]])
        }
        /// Bit j set where lane j holds.
        #[inline(always)]
        pub fn bits(self) -> u8 {
            self.0[0] as u8 | (self.0[1] as u8) << 1
        }
    }
}

pub use imp::{F2, M2};

/// Two complex numbers, lane j the pair (re.lane(j), im.lane(j)).
#[derive(Clone, Copy, Debug)]
pub struct C2 {
    pub re: F2,
    pub im: F2,
}

impl C2 {
    pub const ZERO: C2 = C2 {
        re: F2::ZERO,
        im: F2::ZERO,
    };
    /// (a + ib)(c + id) = (ac − bd) + i(ad + bc), as num-complex's `Mul` (the same order).
    #[inline(always)]
    pub fn mul(self, o: C2) -> C2 {
        C2 {
            re: self.re.mul(o.re).sub(self.im.mul(o.im)),
            im: self.re.mul(o.im).add(self.im.mul(o.re)),
        }
    }
    #[inline(always)]
    pub fn sub(self, o: C2) -> C2 {
        C2 {
            re: self.re.sub(o.re),
            im: self.im.sub(o.im),
        }
    }
    /// |re| + |im|: the pivots' size (no square root).
    #[inline(always)]
    pub fn size(self) -> F2 {
        self.re.abs().add(self.im.abs())
    }
    /// 1/z = z̄/|z|² with one division, as the scalar `reciprocal`.
    #[inline(always)]
    pub fn recip(self) -> C2 {
        let d = F2::splat(1.0).div(self.re.mul(self.re).add(self.im.mul(self.im)));
        C2 {
            re: self.re.mul(d),
            im: self.im.neg().mul(d),
        }
    }
    /// `a` where `m` holds, else `b`.
    #[inline(always)]
    pub fn select(m: M2, a: C2, b: C2) -> C2 {
        C2 {
            re: F2::select(m, a.re, b.re),
            im: F2::select(m, a.im, b.im),
        }
    }
}
