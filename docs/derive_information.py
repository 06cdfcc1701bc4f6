"""Checks the information form of the bias-augmented filter's end point
(core/src/analysis/information.rs, docs/information_form.md) symbolically.

For samples at times t_i with shape values s_i, design variance r, SVME prior variance
sigma_am^2 = v*r and true noise variance sigma_n^2, the batch estimate of (U(tbar), U_dot, beta)
with the prior has information A = (H^T H + e_b e_b^T / v) / r. The code's closed forms, with
G = sum [1, tau][1, tau]^T, w = G^-1 sum [1, tau] s, rho = sum (s - w0 - w1 tau)^2:

  SVME response of the line per unit beta:   w / (1 + v rho)
  noise covariance of the line:              sigma_n^2 (G^-1 + w w^T rho v^2 / (1 + v rho)^2)
  reported covariance of the line:           r (G^-1 + w w^T v / (1 + v rho))

are compared with the direct inverse for symbolic shape values at five sample times.
Run: python3 docs/derive_information.py  (prints each check; exits 1 on a failure).
"""

import sys

import sympy as sp

n = 5
t = [sp.Rational(k, 2) for k in range(n)]  # five samples, 0.5 s apart
s = sp.symbols("s0:%d" % n)  # the shape's values: arbitrary
v, r, sn2 = sp.symbols("v r sigma_n2", positive=True)

tbar = sum(t) / n
tau = [ti - tbar for ti in t]
H = sp.Matrix([[1, tau[i], s[i]] for i in range(n)])
prior = sp.diag(0, 0, 1 / v)
A = (H.T * H + prior) / r
P = A.inv()  # the posterior (reported) covariance of (U(tbar), U_dot, beta)
W = P * H.T / r  # the estimator: theta_hat = W z
# error = (W H - I) theta + W n: the response to beta is column 2, the noise W W^T sigma_n^2
resp = (W * H - sp.eye(3))[:, 2]
noise = W * W.T * sn2

G = sp.Matrix([[n, sum(tau)], [sum(tau), sum(x * x for x in tau)]])
Ginv = G.inv()
w = Ginv * sp.Matrix([sum(s), sum(tau[i] * s[i] for i in range(n))])
rho = sum((s[i] - w[0] - w[1] * tau[i]) ** 2 for i in range(n))
den = 1 + v * rho

checks = {
    "SVME response w/(1+v rho)": resp[:2, 0] - w / den,
    "beta's error -1/(1+v rho)": sp.Matrix([resp[2, 0] + 1 / den]),
    "noise sigma_n^2 (G^-1 + w w^T rho v^2/(1+v rho)^2)": noise[:2, :2] - sn2 * (Ginv + w * w.T * rho * v**2 / den**2),
    "reported r (G^-1 + w w^T v/(1+v rho))": P[:2, :2] - r * (Ginv + w * w.T * v / den),
}
ok = True
for name, diff in checks.items():
    zero = all(sp.simplify(sp.together(e)) == 0 for e in diff)
    print(("ok    " if zero else "FAIL  ") + name)
    ok &= zero
sys.exit(0 if ok else 1)
