//! Bierman–Thornton `U·D·Uᵀ` factorisation of a 3 × 3 covariance, written out for the
//! recursive filters (no heap, no generic matrix code: a few dozen flops per step).
//!
//! `P = U·D·Uᵀ` with `U` unit upper triangular and `D ≥ 0` diagonal. The factor keeps the
//! small entries of a covariance whose entries span many orders of magnitude (the SVME
//! state's `σ_am²` beside the noise's `σ_n²`), which the plain `P ← (I − K·hᵀ)·P⁻·(…)ᵀ`
//! loses to cancellation.
//!
//! Index order inside the factor is `[β, U, U̇]` (the SVME state first): then the
//! transition `Φ` of a straight track is upper triangular, so the time update with no
//! process noise is exact in the factor, and adding variance to `β` alone (the
//! Gauss–Markov process noise, the consider filter's correction) touches only `D₀`.
//! Every algorithm here is from Bierman, *Factorization Methods for Discrete Sequential
//! Estimation* (1977): the measurement update (ch. V), the rank-one (Agee–Turner) update.

/// `P = U·D·Uᵀ` of a 3 × 3 covariance, state order `[β, U, U̇]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Ud3 {
    /// Above-diagonal entries of `U`: `u[0] = U₀₁`, `u[1] = U₀₂`, `u[2] = U₁₂`.
    pub u: [f64; 3],
    /// Diagonal `D`.
    pub d: [f64; 3],
}

impl Ud3 {
    #[inline(always)]
    fn get_u(&self, i: usize, j: usize) -> f64 {
        match (i, j) {
            (0, 1) => self.u[0],
            (0, 2) => self.u[1],
            (1, 2) => self.u[2],
            _ if i == j => 1.0,
            _ => 0.0,
        }
    }

    #[inline(always)]
    fn set_u(&mut self, i: usize, j: usize, v: f64) {
        match (i, j) {
            (0, 1) => self.u[0] = v,
            (0, 2) => self.u[1] = v,
            _ => self.u[2] = v,
        }
    }

    /// The covariance `U·D·Uᵀ`, state order `[β, U, U̇]`.
    pub fn cov(&self) -> [[f64; 3]; 3] {
        let mut p = [[0.0; 3]; 3];
        for (i, row) in p.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                let mut acc = 0.0;
                for k in i.max(j)..3 {
                    acc += self.get_u(i, k) * self.d[k] * self.get_u(j, k);
                }
                *x = acc;
            }
        }
        p
    }

    /// `P ← P + c·a·aᵀ` for `c ≥ 0` (Agee–Turner rank-one update; every step adds
    /// non-negative terms to `D`, so it cannot lose positivity).
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // Index arithmetic over U's entries, as in Bierman's listing.
    pub fn rank_one(&mut self, c: f64, a: [f64; 3]) {
        let mut a = a;
        let mut c = c;
        for j in (1..3).rev() {
            let s = a[j];
            let dj = self.d[j];
            let d_new = dj + c * s * s;
            let (b, c_next) = if d_new > 0.0 { (c / d_new, c * dj / d_new) } else { (0.0, c) };
            let beta = s * b;
            for i in 0..j {
                let uij = self.get_u(i, j);
                a[i] -= s * uij;
                self.set_u(i, j, uij + beta * a[i]);
            }
            self.d[j] = d_new;
            c = c_next;
        }
        self.d[0] += c * a[0] * a[0];
    }

    /// [`Ud3::rank_one`] of `a = [a₀, 0, 0]` (the consider filter's correction for the β
    /// gain it does not apply): `a` is `U`'s first column times `a₀`, so only `D₀` changes.
    /// The zero pivots of [`Ud3::rank_one`] would divide `c` by `D_j` and multiply it
    /// back, which in exact arithmetic is `c`; here `c` is exact.
    #[inline(always)]
    pub fn rank_one_bias(&mut self, c: f64, a0: f64) {
        self.d[0] += c * a0 * a0;
    }

    /// Time update of a straight track with a constant or Gauss–Markov SVME state:
    /// `P ← Φ·P·Φᵀ` with `Φ = [[φ, 0, 0], [0, 1, Δt], [0, 0, 1]]` (state order `[β, U, U̇]`),
    /// exact in the factor (`Φ·U` is upper triangular).
    #[inline(always)]
    pub fn predict(&mut self, dt_s: f64, phi_bias: f64) {
        // Row 1 of Φ·U: [0, 1, U₁₂ + Δt]; row 0 scaled by φ, which moves into D₀.
        self.u[2] += dt_s;
        if phi_bias != 1.0 {
            // Φ·U = diag(φ,1,1)·U' with U'₀ⱼ = U₀ⱼ; then diag(φ,1,1)·U'·D·U'ᵀ·diag(φ,1,1) =
            // U''·D''·U''ᵀ with U''₀ⱼ = φ·U₀ⱼ and D''₀ = φ²·D₀.
            self.u[0] *= phi_bias;
            self.u[1] *= phi_bias;
            self.d[0] *= phi_bias * phi_bias;
        }
    }

    /// Bierman's measurement update for a scalar measurement `z = h·x + n`, `Var n = r > 0`,
    /// with the optimal gain. Returns the gain `K` and the innovation variance `hᵀ·P·h + r`.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // Index arithmetic over U's entries, as in Bierman's listing.
    pub fn update(&mut self, h: [f64; 3], r: f64) -> ([f64; 3], f64) {
        // f = Uᵀh, v = D·f.
        let f = [h[0], self.u[0] * h[0] + h[1], self.u[1] * h[0] + self.u[2] * h[1] + h[2]];
        let v = [self.d[0] * f[0], self.d[1] * f[1], self.d[2] * f[2]];
        let mut alpha = r + v[0] * f[0];
        self.d[0] *= r / alpha;
        let mut b = [v[0], 0.0, 0.0];
        for j in 1..3 {
            let alpha_prev = alpha;
            alpha += v[j] * f[j];
            self.d[j] *= alpha_prev / alpha;
            let lambda = -f[j] / alpha_prev;
            for i in 0..j {
                let uij = self.get_u(i, j);
                self.set_u(i, j, uij + b[i] * lambda);
                b[i] += uij * v[j];
            }
            b[j] = v[j];
        }
        ([b[0] / alpha, b[1] / alpha, b[2] / alpha], alpha)
    }

    /// [`Ud3::rank_one`] for a factor whose SVME state is absent (`U₀₁ = U₀₂ = D₀ = 0`, the
    /// plain filters) and `a = [0, a₁, a₂]`: the same operations without the terms of the
    /// absent state, which are exact zeros there, so the same bits.
    #[inline(always)]
    pub fn rank_one_uv(&mut self, c: f64, a1: f64, a2: f64) {
        // j = 2.
        let (s, dj) = (a2, self.d[2]);
        let d_new = dj + c * s * s;
        let (b, c) = if d_new > 0.0 { (c / d_new, c * dj / d_new) } else { (0.0, c) };
        let u12 = self.u[2];
        let a1 = a1 - s * u12;
        self.u[2] = u12 + s * b * a1;
        self.d[2] = d_new;
        // j = 1: only D₁ changes (what is left of c goes to the absent state's D₀ · 0²).
        self.d[1] += c * a1 * a1;
    }

    /// [`Ud3::update`] of a measurement of `U` alone (`h = [0, 1, 0]`) for a factor whose
    /// SVME state is absent (as [`Ud3::rank_one_uv`]): the same bits. Returns the gain's
    /// `[U, U̇]` entries (its β entry is 0) and the innovation variance.
    #[inline(always)]
    pub fn update_u(&mut self, r: f64) -> ([f64; 2], f64) {
        let (u12, d1, d2) = (self.u[2], self.d[1], self.d[2]);
        let v2 = d2 * u12;
        let alpha1 = r + d1;
        self.d[1] = d1 * (r / alpha1);
        let alpha2 = alpha1 + v2 * u12;
        self.d[2] = d2 * (alpha1 / alpha2);
        let lambda = -u12 / alpha1;
        self.u[2] = u12 + d1 * lambda;
        let b1 = d1 + u12 * v2;
        ([b1 / alpha2, v2 / alpha2], alpha2)
    }
}

/// `P = U·D·Uᵀ` of an `n × n` covariance (`n ≥ 2`), for the filters with several error
/// sources: state order `[β₁ … β_m, U, U̇]` (the sources' states first, as in [`Ud3`]).
///
/// The measurement update and the rank-one update are [`Ud3`]'s, for any size; the time
/// update is Thornton's modified weighted Gram–Schmidt (Bierman, ch. VI), which takes the
/// transition and any process noise in one pass and never divides by a transition entry
/// (a Gauss–Markov state's `exp(−Δt/Tn)` may underflow to 0).
#[derive(Clone, Debug, PartialEq)]
pub struct UdN {
    n: usize,
    /// `U`, row-major `n × n` (unit diagonal, zeros below it).
    u: Vec<f64>,
    /// Diagonal `D`.
    d: Vec<f64>,
    /// Work space of the time update: `W`, row-major `n × (n + extra)`, and its weights.
    w: Vec<f64>,
    weights: Vec<f64>,
}

// Index arithmetic over U's entries, as in Bierman's listings.
#[allow(clippy::needless_range_loop)]
impl UdN {
    /// The zero covariance of `n` states.
    pub fn zeros(n: usize) -> Self {
        let mut u = vec![0.0; n * n];
        for i in 0..n {
            u[i * n + i] = 1.0;
        }
        Self { n, u, d: vec![0.0; n], w: Vec::new(), weights: Vec::new() }
    }

    /// Number of states.
    pub fn len(&self) -> usize {
        self.n
    }

    /// True for no states.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Entry `(i, j)` of `U`.
    #[inline(always)]
    pub fn u(&self, i: usize, j: usize) -> f64 {
        self.u[i * self.n + j]
    }

    /// Entry `i` of `D`.
    #[inline(always)]
    pub fn d(&self, i: usize) -> f64 {
        self.d[i]
    }

    /// The covariance `U·D·Uᵀ`, row-major.
    pub fn cov(&self) -> Vec<f64> {
        let n = self.n;
        let mut p = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                let mut acc = 0.0;
                for k in i.max(j)..n {
                    acc += self.u(i, k) * self.d[k] * self.u(j, k);
                }
                p[i * n + j] = acc;
            }
        }
        p
    }

    /// `P ← P + c·a·aᵀ` for `c ≥ 0` (Agee–Turner, as [`Ud3::rank_one`]).
    pub fn rank_one(&mut self, c: f64, a: &[f64]) {
        let n = self.n;
        let mut a = a.to_vec();
        let mut c = c;
        for j in (1..n).rev() {
            let s = a[j];
            let dj = self.d[j];
            let d_new = dj + c * s * s;
            let (b, c_next) = if d_new > 0.0 { (c / d_new, c * dj / d_new) } else { (0.0, c) };
            let beta = s * b;
            for i in 0..j {
                let uij = self.u[i * n + j];
                a[i] -= s * uij;
                self.u[i * n + j] = uij + beta * a[i];
            }
            self.d[j] = d_new;
            c = c_next;
        }
        self.d[0] += c * a[0] * a[0];
    }

    /// Time update `P ← Φ·P·Φᵀ + Σ cₖ·gₖ·gₖᵀ` with `Φ = diag(φ₁ … φ_m) ⊕ [[1, Δt], [0, 1]]`
    /// (`phi` holds the `m` source-state transitions) and process-noise terms `(cₖ, gₖ)`.
    pub fn predict(&mut self, dt_s: f64, phi: &[f64], noise: &[(f64, &[f64])]) {
        let n = self.n;
        let m = n - 2;
        let cols = n + noise.len();
        self.w.clear();
        self.w.resize(n * cols, 0.0);
        self.weights.clear();
        self.weights.extend_from_slice(&self.d);
        self.weights.extend(noise.iter().map(|(c, _)| *c));
        // W = [Φ·U | g₁ g₂ …].
        for i in 0..n {
            for j in i..n {
                let v = if i < m {
                    phi[i] * self.u[i * n + j]
                } else if i == m {
                    self.u[i * n + j] + dt_s * self.u[(i + 1) * n + j]
                } else {
                    self.u[i * n + j]
                };
                self.w[i * cols + j] = v;
            }
            for (k, (_, g)) in noise.iter().enumerate() {
                self.w[i * cols + n + k] = g[i];
            }
        }
        // Modified weighted Gram–Schmidt, last row first.
        for j in (0..n).rev() {
            let mut dj = 0.0;
            for k in 0..cols {
                let x = self.w[j * cols + k];
                dj += x * x * self.weights[k];
            }
            self.d[j] = dj;
            self.u[j * n + j] = 1.0;
            for i in 0..j {
                let mut acc = 0.0;
                for k in 0..cols {
                    acc += self.w[i * cols + k] * self.weights[k] * self.w[j * cols + k];
                }
                let uij = if dj > 0.0 { acc / dj } else { 0.0 };
                self.u[i * n + j] = uij;
                if uij != 0.0 {
                    for k in 0..cols {
                        self.w[i * cols + k] -= uij * self.w[j * cols + k];
                    }
                }
            }
        }
    }

    /// Bierman's measurement update (as [`Ud3::update`]): returns the optimal gain and the
    /// innovation variance `hᵀ·P·h + r`.
    pub fn update(&mut self, h: &[f64], r: f64) -> (Vec<f64>, f64) {
        let n = self.n;
        let mut f = vec![0.0; n];
        for (j, fj) in f.iter_mut().enumerate() {
            let mut acc = h[j];
            for i in 0..j {
                acc += self.u[i * n + j] * h[i];
            }
            *fj = acc;
        }
        let v: Vec<f64> = (0..n).map(|j| self.d[j] * f[j]).collect();
        let mut alpha = r + v[0] * f[0];
        self.d[0] *= r / alpha;
        let mut b = vec![0.0; n];
        b[0] = v[0];
        for j in 1..n {
            let alpha_prev = alpha;
            alpha += v[j] * f[j];
            self.d[j] *= alpha_prev / alpha;
            let lambda = -f[j] / alpha_prev;
            for i in 0..j {
                let uij = self.u[i * n + j];
                self.u[i * n + j] = uij + b[i] * lambda;
                b[i] += uij * v[j];
            }
            b[j] = v[j];
        }
        (b.iter().map(|x| x / alpha).collect(), alpha)
    }
}

#[cfg(test)]
mod tests {
    use super::Ud3;

    fn close(a: f64, b: f64, scale: f64) -> bool {
        (a - b).abs() <= 1e-13 * scale
    }

    fn plain_add(p: &mut [[f64; 3]; 3], c: f64, a: [f64; 3]) {
        for i in 0..3 {
            for j in 0..3 {
                p[i][j] += c * a[i] * a[j];
            }
        }
    }

    #[test]
    fn rank_one_updates_sum_to_the_plain_matrix() {
        let mut ud = Ud3::default();
        let mut p = [[0.0; 3]; 3];
        for (c, a) in
            [(2.0, [1.0, -0.5, 0.25]), (0.5, [0.0, 1.0, 3.0]), (1.5, [0.3, 0.0, -1.0]), (0.0, [9.0, 9.0, 9.0])]
        {
            ud.rank_one(c, a);
            plain_add(&mut p, c, a);
        }
        let q = ud.cov();
        for i in 0..3 {
            for j in 0..3 {
                assert!(close(q[i][j], p[i][j], 10.0), "{i}{j}: {} vs {}", q[i][j], p[i][j]);
            }
        }
    }

    /// A bias-only rank-one update is `P + c·a₀²·e₀·e₀ᵀ` (checked on the plain matrix) and
    /// leaves `U`, `D₁`, `D₂` as they were, bit for bit; the whole update of the same
    /// vector agrees to rounding.
    #[test]
    fn the_bias_rank_one_adds_to_the_bias_variance_alone() {
        let mut start = Ud3::default();
        for (c, a) in [(2.0, [1.0, -0.5, 0.25]), (0.5, [0.0, 1.0, 3.0]), (1.5, [0.3, 0.2, -1.0])] {
            start.rank_one(c, a);
        }
        for (c, a0) in [(0.7, -0.3), (3.0e5, 2.0e-4), (1.0, 0.0)] {
            let mut p = start.cov();
            plain_add(&mut p, c, [a0, 0.0, 0.0]);
            let mut ud = start;
            ud.rank_one_bias(c, a0);
            assert_eq!(ud.u.map(f64::to_bits), start.u.map(f64::to_bits));
            assert_eq!([ud.d[1], ud.d[2]].map(f64::to_bits), [start.d[1], start.d[2]].map(f64::to_bits));
            let mut whole = start;
            whole.rank_one(c, [a0, 0.0, 0.0]);
            let (q, w) = (ud.cov(), whole.cov());
            for i in 0..3 {
                for j in 0..3 {
                    let scale = 10.0 * (1.0 + p[i][j].abs());
                    assert!(close(q[i][j], p[i][j], scale), "{i}{j}: {} vs {}", q[i][j], p[i][j]);
                    assert!(close(q[i][j], w[i][j], scale), "{i}{j}: {} vs {}", q[i][j], w[i][j]);
                }
            }
        }
    }

    #[test]
    fn update_matches_the_textbook_kalman_update() {
        let mut ud = Ud3::default();
        for (c, a) in [(2.0, [1.0, -0.5, 0.25]), (0.5, [0.0, 1.0, 3.0]), (1.5, [0.3, 0.0, -1.0])] {
            ud.rank_one(c, a);
        }
        ud.predict(0.1, 0.9);
        let p = ud.cov();
        // Plain: P⁻ = Φ P Φᵀ computed from the factor before predict, checked below via the
        // update only: K = P h / S, P⁺ = P − K S Kᵀ.
        let h = [0.7, 1.0, 0.0];
        let r = 0.3;
        let ph: Vec<f64> = (0..3).map(|i| (0..3).map(|j| p[i][j] * h[j]).sum()).collect();
        let s: f64 = r + (0..3).map(|i| h[i] * ph[i]).sum::<f64>();
        let (k, s_ud) = ud.update(h, r);
        assert!(close(s, s_ud, 10.0));
        let post = ud.cov();
        for i in 0..3 {
            assert!(close(k[i], ph[i] / s, 10.0));
            for j in 0..3 {
                assert!(close(post[i][j], p[i][j] - ph[i] * ph[j] / s, 10.0), "{i}{j}");
            }
        }
    }

    #[test]
    fn predict_is_phi_p_phi_transposed() {
        let mut ud = Ud3::default();
        for (c, a) in [(2.0, [1.0, -0.5, 0.25]), (0.5, [0.0, 1.0, 3.0]), (1.5, [0.3, 0.0, -1.0])] {
            ud.rank_one(c, a);
        }
        let p = ud.cov();
        let (dt, phi) = (0.25, 0.8);
        let f = [[phi, 0.0, 0.0], [0.0, 1.0, dt], [0.0, 0.0, 1.0]];
        ud.predict(dt, phi);
        let q = ud.cov();
        for i in 0..3 {
            for j in 0..3 {
                let mut acc = 0.0;
                for k in 0..3 {
                    for l in 0..3 {
                        acc += f[i][k] * p[k][l] * f[j][l];
                    }
                }
                assert!(close(q[i][j], acc, 10.0), "{i}{j}");
            }
        }
    }

    /// A factor without the SVME state, from a simple deterministic generator.
    fn plain_factors() -> Vec<(Ud3, [f64; 4])> {
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = move || {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            // A value spread over several decades, either sign.
            let m = (x >> 11) as f64 / (1u64 << 53) as f64;
            let e = ((x >> 3) % 13) as i32 - 6;
            (m - 0.5) * 10f64.powi(e)
        };
        (0..500)
            .map(|_| {
                let ud = Ud3 { u: [0.0, 0.0, next()], d: [0.0, next().abs(), next().abs()] };
                (ud, [next().abs(), next(), next(), next().abs() + 1e-9])
            })
            .collect()
    }

    #[test]
    fn the_plain_factor_steps_give_the_generic_steps_bits() {
        for (ud, [c, a1, a2, r]) in plain_factors() {
            let (mut fast, mut generic) = (ud, ud);
            fast.rank_one_uv(c, a1, a2);
            generic.rank_one(c, [0.0, a1, a2]);
            assert_eq!(fast, generic, "rank one of {ud:?}");
            let (k, s) = fast.update_u(r);
            let (kg, sg) = generic.update([0.0, 1.0, 0.0], r);
            assert_eq!(fast, generic, "update of {ud:?}");
            assert_eq!((k[0].to_bits(), k[1].to_bits(), s.to_bits()), (kg[1].to_bits(), kg[2].to_bits(), sg.to_bits()));
            assert_eq!(kg[0], 0.0);
        }
    }

    #[test]
    fn ud_n_of_three_states_matches_ud3() {
        use super::UdN;
        let terms = [(2.0, [1.0, -0.5, 0.25]), (0.5, [0.0, 1.0, 3.0]), (1.5, [0.3, 0.0, -1.0])];
        let mut a = Ud3::default();
        let mut b = UdN::zeros(3);
        for (c, v) in terms {
            a.rank_one(c, v);
            b.rank_one(c, &v);
        }
        a.predict(0.1, 0.9);
        b.predict(0.1, &[0.9], &[]);
        let (ka, sa) = a.update([0.7, 1.0, 0.0], 0.3);
        let (kb, sb) = b.update(&[0.7, 1.0, 0.0], 0.3);
        assert!(close(sa, sb, 10.0));
        let (pa, pb) = (a.cov(), b.cov());
        for i in 0..3 {
            assert!(close(ka[i], kb[i], 10.0));
            for j in 0..3 {
                assert!(close(pa[i][j], pb[i * 3 + j], 10.0), "{i}{j}");
            }
        }
    }

    #[test]
    fn ud_n_predict_with_noise_is_phi_p_phi_t_plus_q() {
        use super::UdN;
        let mut b = UdN::zeros(4);
        for (c, v) in [(2.0, [1.0, -0.5, 0.25, 0.1]), (0.5, [0.0, 1.0, 3.0, -2.0]), (1.5, [0.3, 0.0, -1.0, 0.5])] {
            b.rank_one(c, &v);
        }
        let p = b.cov();
        let (dt, phi) = (0.25, [0.8, 0.0]);
        let f = [[0.8, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, dt], [0.0, 0.0, 0.0, 1.0]];
        let g = [0.0, 1.0, 0.5, 1.0];
        b.predict(dt, &phi, &[(0.7, &g)]);
        let q = b.cov();
        for i in 0..4 {
            for j in 0..4 {
                let mut acc = 0.7 * g[i] * g[j];
                for k in 0..4 {
                    for l in 0..4 {
                        acc += f[i][k] * p[k * 4 + l] * f[j][l];
                    }
                }
                assert!(close(q[i * 4 + j], acc, 10.0), "{i}{j}: {} vs {acc}", q[i * 4 + j]);
            }
        }
    }
}
