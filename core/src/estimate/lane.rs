//! `f64` in [`LANES`] lanes: the same operation on several independent numbers at once.
//!
//! Each operation is the scalar IEEE operation lane by lane (no fused multiply–add, no
//! reassociation), so a computation written once for [`Lanes`] gives in every lane the
//! bits of the same computation on `f64`. The compiler turns the fixed-size loops into
//! SIMD instructions (SSE2 on x86_64, simd128 in the browser build), so the lanes cost
//! little more than one scalar computation; the sweep's propagation loop also has a copy
//! compiled for AVX2, two registers a value (`analysis::exact::lanes::propagate`).

use std::ops::{Add, Div, Mul, Neg, Sub};

/// Lanes per value on x86_64: eight `f64` (two AVX2 registers, whose two chains of
/// divisions overlap in the sweep's AVX2 copy: the consider sweep ~20 % faster than with
/// four, README issue 17 stop 30). A CPU without AVX2 runs them as four SSE2 registers.
#[cfg(target_arch = "x86_64")]
pub const LANES: usize = 8;

/// Lanes per value elsewhere (the browser's simd128): four `f64`, two 128-bit registers;
/// eight measured slower on 128-bit SIMD (README, issue 17 stop 28).
#[cfg(not(target_arch = "x86_64"))]
pub const LANES: usize = 4;

/// [`LANES`] independent `f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes(pub [f64; LANES]);

impl Lanes {
    /// Every lane `x`.
    #[inline(always)]
    pub fn splat(x: f64) -> Self {
        Self([x; LANES])
    }

    /// Lane by lane, `if mask { a } else { b }`.
    #[inline(always)]
    pub fn select(mask: [bool; LANES], a: Self, b: Self) -> Self {
        let mut out = b;
        for ((o, &m), &x) in out.0.iter_mut().zip(&mask).zip(&a.0) {
            if m {
                *o = x;
            }
        }
        out
    }

    /// Lane by lane, `x > 0.0`.
    #[inline(always)]
    pub fn positive(self) -> [bool; LANES] {
        self.0.map(|x| x > 0.0)
    }

    /// Lane by lane, `x != 0.0` (true for NaN, false for −0).
    #[inline(always)]
    pub fn nonzero(self) -> [bool; LANES] {
        self.0.map(|x| x != 0.0)
    }

    /// Lane by lane, `x.max(0.0)` as `f64::max` computes it.
    #[inline(always)]
    pub fn max0(self) -> Self {
        Self(self.0.map(|x| x.max(0.0)))
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident, $assign:tt) => {
        impl $tr for Lanes {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                let mut out = self;
                for (x, y) in out.0.iter_mut().zip(&o.0) {
                    *x $assign *y;
                }
                out
            }
        }
    };
}

lane_op!(Add, add, +=);
lane_op!(Sub, sub, -=);
lane_op!(Mul, mul, *=);
lane_op!(Div, div, /=);

impl Neg for Lanes {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self(self.0.map(|x| -x))
    }
}

/// Lane by lane, `a[l] || b[l]`.
#[inline(always)]
pub fn or(a: [bool; LANES], b: [bool; LANES]) -> [bool; LANES] {
    std::array::from_fn(|l| a[l] || b[l])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `values` repeated to fill the lanes, whatever their number.
    fn lanes_of<T: Copy>(values: [T; 4]) -> [T; LANES] {
        std::array::from_fn(|l| values[l % 4])
    }

    #[test]
    fn each_lane_is_the_scalar_operation() {
        let a = Lanes(lanes_of([1.0, -0.0, 3.0e300, f64::MIN_POSITIVE]));
        let b = Lanes(lanes_of([3.0, 0.0, 1.0e-300, 0.1]));
        // The same bits, or both NaN (a NaN's sign and payload are not specified).
        let same = |u: f64, v: f64| u.to_bits() == v.to_bits() || (u.is_nan() && v.is_nan());
        for l in 0..LANES {
            let (x, y) = (a.0[l], b.0[l]);
            assert!(same((a + b).0[l], x + y));
            assert!(same((a - b).0[l], x - y));
            assert!(same((a * b).0[l], x * y));
            assert!(same((a / b).0[l], x / y));
            assert!(same((-a).0[l], -x));
        }
        assert!((a / b).0[1].is_nan(), "−0/0");
        assert_eq!(a.positive(), lanes_of([true, false, true, true]));
        assert_eq!(a.nonzero(), lanes_of([true, false, true, true]));
        let picked = Lanes::select(lanes_of([true, false, false, true]), a, b);
        assert_eq!(picked.0.map(f64::to_bits), lanes_of([1.0, 0.0, 1.0e-300, f64::MIN_POSITIVE]).map(f64::to_bits));
        assert_eq!(
            Lanes(lanes_of([-1.0, 2.0, f64::NAN, -3.0])).max0().0.map(f64::to_bits),
            lanes_of([0.0, 2.0, 0.0, 0.0]).map(f64::to_bits)
        );
        assert_eq!(
            or(lanes_of([true, false, false, true]), lanes_of([false, false, true, true])),
            lanes_of([true, false, true, true])
        );
    }
}
