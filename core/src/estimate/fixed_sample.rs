//! Fixed-sample least squares: the straight line fitted to all samples in `[0, t]`.
//!
//! With regressors `h(t) = [1, t]` the line's parameters at epoch 0 are
//! `θ = (HᵀH)⁻¹ Hᵀ z`; the position at the last sample is `θ₀ + θ₁·t`.

use nalgebra::{Matrix2, Vector2};

use super::filter::Sym2;

/// Running sums of the normal equations of a straight-line fit.
#[derive(Clone, Copy, Debug, Default)]
pub struct Gram {
    n: f64,
    st: f64,
    stt: f64,
}

impl Gram {
    /// Adds a sample at time `t_s`.
    pub fn add(&mut self, t_s: f64) {
        self.n += 1.0;
        self.st += t_s;
        self.stt += t_s * t_s;
    }

    /// The sums `(n, Σt, Σt²)` of the samples so far.
    pub fn sums(&self) -> (f64, f64, f64) {
        (self.n, self.st, self.stt)
    }

    /// `HᵀH` for the samples so far.
    pub fn matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.n, self.st, self.st, self.stt)
    }

    /// `(HᵀH)⁻¹` row by row, `[[i11, i12], [i21, i22]]`, by the same closed 2 × 2 formula
    /// as nalgebra's `try_inverse` (so the same bits), written out so that it stays fast
    /// where this crate is optimised for size; `None` when singular.
    #[inline(always)]
    pub fn inverse_rows(&self) -> Option<[[f64; 2]; 2]> {
        let det = self.n * self.stt - self.st * self.st;
        if det == 0.0 {
            return None;
        }
        Some([[self.stt / det, -self.st / det], [-self.st / det, self.n / det]])
    }

    /// `(HᵀH)⁻¹` (epoch-0 parameters), `None` before two distinct samples.
    pub fn inverse(&self) -> Option<Sym2> {
        self.matrix().try_inverse().map(|m| Sym2::from_matrix(&m))
    }
}

/// Least-squares line through `(t_i, z_i)`: `(value at epoch 0, slope)`.
///
/// `None` with fewer than two distinct times.
pub fn fit_line(t_s: &[f64], z: &[f64]) -> Option<(f64, f64)> {
    let mut gram = Gram::default();
    let mut rhs = Vector2::zeros();
    for (&t, &zi) in t_s.iter().zip(z) {
        gram.add(t);
        rhs += Vector2::new(zi, t * zi);
    }
    let theta = gram.matrix().try_inverse()? * rhs;
    Some((theta[0], theta[1]))
}

/// The fixed sample's running sums, fed one sample at a time (a track held whole by
/// [`run`], or streamed by the Monte Carlo).
#[derive(Clone, Copy, Debug, Default)]
pub struct Running {
    gram: Gram,
    rhs: [f64; 2],
    samples: usize,
}

impl Running {
    /// Adds the sample `(t_s, z)`; from the second sample on returns the estimate
    /// `[value at t_s, slope]` (`None` before, or while the normal equations are singular).
    #[inline(always)]
    pub fn add(&mut self, t_s: f64, z: f64) -> Option<[f64; 2]> {
        self.gram.add(t_s);
        self.rhs[0] += z;
        self.rhs[1] += t_s * z;
        self.samples += 1;
        if self.samples < 2 {
            return None;
        }
        let [a, b] = self.gram.inverse_rows()?;
        let theta = [a[0] * self.rhs[0] + a[1] * self.rhs[1], b[0] * self.rhs[0] + b[1] * self.rhs[1]];
        Some([theta[0] + theta[1] * t_s, theta[1]])
    }
}

/// The fixed-sample estimates after every sample from the second on, by running sums:
/// `[value at the last sample, slope]`, index 0 is sample 1.
pub fn run(t_s: &[f64], z: &[f64]) -> Vec<[f64; 2]> {
    let mut sums = Running::default();
    t_s.iter().zip(z).filter_map(|(&t, &zi)| sums.add(t, zi)).collect()
}
