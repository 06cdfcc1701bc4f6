#!/usr/bin/env python3
"""Derivation checks for docs/errata.md (SVME paper, Kovalenko et al.).

Run:  python3 docs/derive_errata.py      (needs sympy, numpy, scipy; mpmath comes with sympy)

Every check prints one line starting with PASS or FAIL.  A PASS means the statement in
docs/errata.md holds (for a "printed form is wrong" statement: the printed form differs from
the derivation AND the corrected form equals it).  Exit status is the number of FAILs.

Sign convention: error = estimate - truth.  Units: errors per unit ΔUmax; rates either per
unit ΔUmax/Tn (dimensionless v*Tn) or per unit ΔUmax per second for a stated Tn.
Notation: x = ω t = 2π t/Tn, c = cos x, s = sin x,
    e0 = ΔU0/ΔUmax,  v = ΔU̇0/ΔUmax,  en = ΔÛn/ΔUmax = e0 + v t.
"""

import math
import sys

try:
    import mpmath as mp
    import numpy as np
    import sympy as sp
    from scipy.optimize import brentq
except ImportError as exc:  # pragma: no cover
    sys.exit(f"missing dependency ({exc}); install with: pip install sympy numpy scipy")

FAILS = 0


def check(name, ok, detail=""):
    global FAILS
    if not ok:
        FAILS += 1
    print(f"{'PASS' if ok else 'FAIL'}  {name}" + (f"  [{detail}]" if detail else ""))


def zero(expr):
    """True if expr is identically 0: symbolic simplification, else 60-digit spot checks."""
    e = sp.simplify(sp.expand_trig(sp.expand(expr)))
    if e == 0:
        return True
    fs = sorted(e.free_symbols, key=str)
    rng = np.random.default_rng(1)
    for _ in range(8):
        vals = {f: sp.Float(rng.uniform(0.3, 3.0), 60) for f in fs}
        if abs(sp.N(e.subs(vals), 60)) > 1e-40:
            return False
    return True


def differs(expr):
    return not zero(expr)


# ----------------------------------------------------------------------------------------
print("== Symbolic checks (sympy) ==")
a, b, A, sig = sp.symbols("a b A sigma", real=True)      # A = ΔUmax, sig = σ_am
t, tau, w, Tn, x = sp.symbols("t tau omega T_n x", positive=True)
S, C = sp.sin(w * t), sp.cos(w * t)

# Eq. 5: two readings of the integrand.
F_minus = sp.integrate(sp.expand((a + b * tau - A * sp.sin(w * tau)) ** 2), (tau, 0, t))
F_plus = sp.integrate(sp.expand((a + b * tau + A * sp.sin(w * tau)) ** 2), (tau, 0, t))

def minimiser(F):
    sol = sp.solve([sp.diff(F, a), sp.diff(F, b)], [a, b], dict=True)[0]
    return sp.simplify(sol[a]), sp.simplify(sol[b])

a_m, b_m = minimiser(F_minus)
a_p, b_p = minimiser(F_plus)
check("eq.5: minimiser of the printed '+A sin' form is minus that of the '-A sin' form",
      zero(a_p + a_m) and zero(b_p + b_m))

# Eq. 6, term by term (coefficients of a^2, ab, b^2, aA, bA, A^2).
eq6_printed = (a**2 * t**2 + a * b * t**2 + b**2 * t**3 / 3
               + 2 * a * A * (C - 1) / w
               - 2 * b * A * (S / w**2 - t * C / w)
               + A**2 * (t / 2 - t * S / (4 * w)))
eq6_corrected = (a**2 * t + a * b * t**2 + b**2 * t**3 / 3
                 + 2 * a * A * (C - 1) / w
                 - 2 * b * A * (S / w**2 - t * C / w)
                 + A**2 * (t / 2 - sp.sin(2 * w * t) / (4 * w)))
check("eq.6 corrected (ΔU0²·t, sin(2ωt)/(4ω)) equals the integral of the '-' form of eq.5",
      zero(F_minus - eq6_corrected))
check("eq.6 printed differs from that integral", differs(F_minus - eq6_printed))
mono = {"ΔU0²": a**2, "ΔU0·ΔU̇0": a * b, "ΔU̇0²": b**2, "ΔU0·ΔUmax": a * A,
        "ΔU̇0·ΔUmax": b * A, "ΔUmax²": A**2}
P_m = sp.Poly(sp.expand(F_minus), a, b, A)
P_p = sp.Poly(sp.expand(F_plus), a, b, A)
P_pr = sp.Poly(sp.expand(eq6_printed), a, b, A)
expected_bad = {"ΔU0²", "ΔUmax²"}
for lab, m in mono.items():
    deg = sp.Poly(m, a, b, A).monoms()[0]
    cm, cp, cpr = P_m.coeff_monomial(deg), P_p.coeff_monomial(deg), P_pr.coeff_monomial(deg)
    ok_minus = zero(cm - cpr)
    if lab in expected_bad:
        check(f"eq.6 term {lab}: printed coefficient is wrong", not ok_minus,
              f"derived {sp.simplify(cm)}, printed {cpr}")
    else:
        check(f"eq.6 term {lab}: printed coefficient matches the '-' reading", ok_minus,
              f"{sp.simplify(cm)}")
check("eq.6 cross terms (ΔU0·ΔUmax, ΔU̇0·ΔUmax) do NOT match the printed '+' reading of eq.5",
      differs(P_p.coeff_monomial((1, 0, 1)) - P_pr.coeff_monomial((1, 0, 1)))
      and differs(P_p.coeff_monomial((0, 1, 1)) - P_pr.coeff_monomial((0, 1, 1))))

# Eq. 7 and eq. 8.
eq7_printed = 2 * a * t + b * t**2 + 2 * A * (C - 1) / w
eq8_printed = a * t + sp.Rational(2, 3) * b * t**3 + 2 * A * (S / w - t * C / w**2)
eq8_corrected = a * t**2 + sp.Rational(2, 3) * b * t**3 - 2 * A * (S / w**2 - t * C / w)
check("eq.7 printed equals dF/dΔU0 ('-' reading)", zero(sp.diff(F_minus, a) - eq7_printed))
check("eq.7 printed does NOT follow from printed eq.6 (its ΔU0²t² would give 2ΔU0 t²)",
      differs(sp.diff(eq6_printed, a) - eq7_printed))
check("eq.8 corrected equals dF/dΔU̇0 ('-' reading)", zero(sp.diff(F_minus, b) - eq8_corrected))
check("eq.8 printed differs from dF/dΔU̇0 under either reading",
      differs(sp.diff(F_minus, b) - eq8_printed) and differs(sp.diff(F_plus, b) - eq8_printed))
check("eq.8: only the ΔU0 t² power fix + ω-power swap + sign fix together reproduce dF/dΔU̇0",
      differs(sp.diff(F_minus, b) - (a * t**2 + sp.Rational(2, 3) * b * t**3
                                     + 2 * A * (S / w - t * C / w**2)))
      and differs(sp.diff(F_minus, b) - (a * t**2 + sp.Rational(2, 3) * b * t**3
                                         + 2 * A * (S / w**2 - t * C / w))))
sol_pr = sp.solve([eq7_printed, eq8_printed], [a, b], dict=True)[0]
check("solving printed eqs.7+8 as printed does NOT give eq.9", differs(sol_pr[a] - a_m))

# Eqs. 9, 10 in Tn form.
wT = 2 * sp.pi / Tn
ST, CT = sp.sin(wT * t), sp.cos(wT * t)
a_T = sp.simplify(a_m.subs(w, wT))
b_T = sp.simplify(b_m.subs(w, wT))
eq9_printed = 2 * Tn * A / (sp.pi * t) * (1 + CT / 2 - 3 * Tn * ST / (4 * sp.pi * t))
eq10_printed = 3 * Tn * A / (sp.pi * t) * (Tn * ST / (sp.pi * t) - CT - 1)
eq10_corrected = 3 * Tn * A / (sp.pi * t**2) * (Tn * ST / (sp.pi * t) - CT - 1)
check("eq.9 printed equals the LS solution ΔU0 ('-' reading = estimate - truth)",
      zero(a_T - eq9_printed))
check("eq.9 in x form: e0 = (4+2c)/x - 6s/x²",
      zero(a_m / A - ((4 + 2 * C) / (w * t) - 6 * S / (w * t) ** 2)))
check("eq.10 printed (1/t) differs from the LS solution ΔU̇0", differs(b_T - eq10_printed))
check("eq.10 corrected (1/t²) equals the LS solution ΔU̇0", zero(b_T - eq10_corrected))
check("eq.10 in x form: v·Tn = 12π(2s/x - 1 - c)/x²",
      zero((b_m / A) * (2 * sp.pi / w) - 12 * sp.pi * (2 * S / (w * t) - 1 - C) / (w * t) ** 2))

# Eq. 11 and eq. 12.
P1 = 1 + CT / 2 - 3 * Tn * ST / (4 * sp.pi * t)
P2 = Tn * ST / (sp.pi * t) - CT - 1
psi011_p = 4 * Tn**2 * sig**2 / (sp.pi**2 * t**2) * P1**2
psi022_p = 9 * Tn**2 * sig**2 / (sp.pi**2 * t**4) * P2**2
psi012_p = 6 * Tn**2 * sig**2 / (sp.pi**2 * t**3) * P1 * P2
e0T, vT_ = a_T / A, b_T / A
check("eq.11 ψ011 = σ²e0² (printed consistent)", zero(psi011_p - sig**2 * e0T**2))
check("eq.11 ψ022 = σ²v² (printed consistent, t⁴ ⇒ eq.10 needs t²)",
      zero(psi022_p - sig**2 * vT_**2))
check("eq.11 ψ012 = σ²e0·v (printed consistent)", zero(psi012_p - sig**2 * e0T * vT_))
at_Tn = lambda e: sp.simplify(sp.limit(e, t, Tn))
check("eq.12 ψ011(Tn) = 9σ²/π²", zero(at_Tn(sig**2 * e0T**2) - 9 * sig**2 / sp.pi**2))
check("eq.12 ψ022(Tn) = 36σ²/(π²Tn²)",
      zero(at_Tn(sig**2 * vT_**2) - 36 * sig**2 / (sp.pi**2 * Tn**2)))
p012 = at_Tn(sig**2 * e0T * vT_)
check("eq.12 ψ012(Tn) = -18σ²/(π²Tn), printed +18 is wrong",
      zero(p012 + 18 * sig**2 / (sp.pi**2 * Tn)) and differs(p012 - 18 * sig**2 / (sp.pi**2 * Tn)),
      f"derived {p012}")
check("eq.12 printed +18 is inconsistent with printed eq.11 itself at t=Tn (which gives -18)",
      differs(at_Tn(psi012_p) - 18 * sig**2 / (sp.pi**2 * Tn)))

check("eq.11 matrix has rank 1 (one random amplitude): det ψ0 = 0, correlation ±1",
      zero(psi011_p * psi022_p - psi012_p**2))

# Eq. 13, the ΔÛn line, ψn lines.
en_T = sp.simplify(a_T + b_T * t)
eq13_printed_val = a_T + en_T * t            # ΔÛn = ΔÛ0 + ΔÛn t  (as printed)
check("eq.13 printed (ΔÛ0 + ΔÛn·t) is not the position at t; ΔÛ0 + ΔU̇0·t is",
      differs(eq13_printed_val - en_T) and zero(a_T + b_T * t - en_T))
Q = 3 * Tn * ST / (2 * sp.pi * t) - 2 * CT - 1
en_printed = Tn * A / (2 * sp.pi * t) * (3 * Tn * ST / (4 * sp.pi * t) - 2 * CT - 1)
en_corrected = Tn * A / (sp.pi * t) * Q
check("ΔÛn line printed differs from ΔÛ0 + ΔU̇0·t", differs(en_T - en_printed))
check("ΔÛn line corrected: (Tn/(πt))(3Tn s/(2πt) - 2c - 1)", zero(en_T - en_corrected))
check("ΔÛn in x form: en = (2/x)(3s/x - 2c - 1)",
      zero((a_m + b_m * t) / A - (2 / (w * t)) * (3 * S / (w * t) - 2 * C - 1)))
psin11_p = Tn**2 * sig**2 / (sp.pi**2 * t**2) * Q**2
psin22_p = 9 * Tn**2 * sig**2 / (sp.pi**2 * t**4) * P2**2
psin12_p = 3 * Tn**2 * sig**2 / (sp.pi**2 * t**3) * Q * P2
enT = en_T / A
check("ψn11 printed = σ²en² (consistent with the corrected ΔÛn line)", zero(psin11_p - sig**2 * enT**2))
check("ψn11 printed ≠ σ²·(printed ΔÛn line)²", differs(psin11_p - sig**2 * (en_printed / A) ** 2))
check("ψn22 printed = σ²v² = ψ022", zero(psin22_p - sig**2 * vT_**2))
check("ψn12 printed = σ²en·v", zero(psin12_p - sig**2 * enT * vT_))
check("at Tn: ψn = [[9σ²/π², +18σ²/(π²Tn)], [·, 36σ²/(π²Tn²)]] = printed eq.12 exactly",
      zero(at_Tn(sig**2 * enT**2) - 9 * sig**2 / sp.pi**2)
      and zero(at_Tn(sig**2 * enT * vT_) - 18 * sig**2 / (sp.pi**2 * Tn)))

# Eqs. 1, 3, 4: linear SVME.
lin = A * (1 - 2 * tau / Tn)
F_lin = sp.integrate(sp.expand((a + b * tau - lin) ** 2), (tau, 0, t))
al, bl = minimiser(F_lin)
check("eq.3: LS line reproduces the linear SVME exactly: ΔU0 = ΔUmax, ΔU̇ = -2ΔUmax/Tn",
      zero(al - A) and zero(bl + 2 * A / Tn))
pos_t = al + bl * t
L = 1 - 2 * t / Tn
Psi11, Psi12, Psi22 = sig**2 * (pos_t / A) ** 2, sig**2 * (pos_t / A) * (bl / A), sig**2 * (bl / A) ** 2
check("eq.3 Ψ11 = σ²(1-2t/Tn)² (printed consistent)", zero(Psi11 - sig**2 * L**2))
check("eq.3 Ψ22 = 4σ²/Tn² (printed consistent)", zero(Psi22 - 4 * sig**2 / Tn**2))
check("eq.3 Ψ12 = -2σ²(1-2t/Tn)/Tn; printed +2σ²(1-2t/Tn)²/Tn is wrong",
      zero(Psi12 + 2 * sig**2 * L / Tn) and differs(Psi12 - 2 * sig**2 * L**2 / Tn))
check("corrected eq.3 has rank 1 (det = 0); printed eq.3 does not",
      zero(Psi11 * Psi22 - Psi12**2)
      and differs(sig**2 * L**2 * 4 * sig**2 / Tn**2 - (2 * sig**2 * L**2 / Tn) ** 2))
check("eq.4 = corrected eq.3 at t=Tn: [[σ², 2σ²/Tn], [·, 4σ²/Tn²]]",
      zero(Psi11.subs(t, Tn) - sig**2) and zero(Psi12.subs(t, Tn) - 2 * sig**2 / Tn)
      and zero(Psi22.subs(t, Tn) - 4 * sig**2 / Tn**2))
check("eq.4 cannot tell printed eq.3 from corrected (both give +2σ²/Tn at t=Tn; differ at t=0)",
      zero((2 * sig**2 * L**2 / Tn).subs(t, Tn) - Psi12.subs(t, Tn))
      and differs((2 * sig**2 * L**2 / Tn).subs(t, 0) - Psi12.subs(t, 0)))

# Series at x -> 0.
N = 9
e0x = (4 + 2 * sp.cos(x)) / x - 6 * sp.sin(x) / x**2
vTx = 12 * sp.pi * (2 * sp.sin(x) / x - 1 - sp.cos(x)) / x**2
enx = (2 / x) * (3 * sp.sin(x) / x - 2 * sp.cos(x) - 1)
k = sp.symbols("k", integer=True, positive=True)
ser_e0 = sum((-1) ** kk * 4 * (kk - 1) * x ** (2 * kk - 1) / sp.factorial(2 * kk + 1) for kk in range(2, N + 1))
ser_vT = 12 * sp.pi * sum((-1) ** kk * (1 - 2 * kk) * x ** (2 * kk - 2) / sp.factorial(2 * kk + 1) for kk in range(1, N + 1))
ser_en = sum((-1) ** kk * (2 - 8 * kk) * x ** (2 * kk - 1) / sp.factorial(2 * kk + 1) for kk in range(1, N + 1))
order = 2 * N
check("series e0 = Σ_{k≥2} (-1)^k 4(k-1) x^(2k-1)/(2k+1)!  (leading x³/30)",
      sp.expand(sp.series(e0x, x, 0, order).removeO() - ser_e0.series(x, 0, order).removeO()) == 0)
check("series v·Tn = 12π Σ_{k≥1} (-1)^k (1-2k) x^(2k-2)/(2k+1)!  (leading 2π)",
      sp.expand(sp.series(vTx, x, 0, order - 1).removeO() - ser_vT.series(x, 0, order - 1).removeO()) == 0)
check("series en = Σ_{k≥1} (-1)^k (2-8k) x^(2k-1)/(2k+1)!  (leading x)",
      sp.expand(sp.series(enx, x, 0, order).removeO() - ser_en.series(x, 0, order).removeO()) == 0)
check("leading terms: e0 ~ x³/30 - x⁵/630, v·Tn ~ 2π - 3πx²/10, en ~ x - 7x³/60",
      sp.expand(sp.series(e0x, x, 0, 6).removeO() - (x**3 / 30 - x**5 / 630)) == 0
      and sp.expand(sp.series(vTx, x, 0, 3).removeO() - (2 * sp.pi - 3 * sp.pi * x**2 / 10)) == 0
      and sp.expand(sp.series(enx, x, 0, 4).removeO() - (x - 7 * x**3 / 60)) == 0)
check("identity d(v·Tn)/dx = -(6π/x)·de0/dx  (e0 and v have the same stationary points)",
      zero(sp.diff(vTx, x) + 6 * sp.pi / x * sp.diff(e0x, x)))

# ----------------------------------------------------------------------------------------
print("\n== Numerical checks (numpy: direct discrete LS on fine grids) ==")


def e0f(X):
    return (4 + 2 * np.cos(X)) / X - 6 * np.sin(X) / X**2


def vTf(X):
    return 12 * np.pi * (2 * np.sin(X) / X - 1 - np.cos(X)) / X**2


def enf(X):
    return (2 / X) * (3 * np.sin(X) / X - 2 * np.cos(X) - 1)


def discrete_ls(tn_s, t_end, n, amp=1.0, model="sine", from_zero=True):
    """LS line a + b·τ fitted to amp·s(τ) at τ_i = i·t_end/n, i = 0..n (i = 1..n if not
    from_zero). Returns (a, b, a + b t)."""
    tau_i = np.linspace(0.0, t_end, n + 1)
    if not from_zero:
        tau_i = tau_i[1:]
    sv = np.sin(2 * np.pi * tau_i / tn_s) if model == "sine" else 1 - 2 * tau_i / tn_s
    u = tau_i / t_end - 0.5                      # well-conditioned basis
    H = np.column_stack([np.ones_like(u), u])
    (p, q), *_ = np.linalg.lstsq(H, amp * sv, rcond=None)
    bb = q / t_end
    aa = p - 0.5 * q
    return aa, bb, aa + bb * t_end


tn_s, amp = 50.0, 1.7
worst = 0.0
for frac in (0.05, 0.2, 0.3014, 0.5, 0.8164, 1.0):
    te = frac * tn_s
    X = 2 * np.pi * frac
    ref = np.array([amp * e0f(X), amp * vTf(X) / tn_s, amp * enf(X)])
    n = 20000
    d1 = np.array(discrete_ls(tn_s, te, n, amp))
    d2 = np.array(discrete_ls(tn_s, te, 2 * n, amp))
    rich = 2 * d2 - d1                              # removes the O(Δ) term
    scale = np.array([amp, amp / te, amp])
    worst = max(worst, float(np.max(np.abs(rich - ref) / scale)))
check("closed forms (eqs.9, 10 corrected, ΔÛn corrected) = Richardson-extrapolated discrete LS",
      worst < 1e-8, f"Tn=50 s, ΔUmax=1.7, t/Tn in 0.05..1, max scaled error {worst:.1e}")

# The printed eq.10 and printed ΔÛn line against the same numerics.
X = 2 * np.pi * 0.3
te = 0.3 * tn_s
d = np.array(discrete_ls(tn_s, te, 40000, 1.0))
pr10 = 3 * tn_s / (np.pi * te) * (tn_s * np.sin(X) / (np.pi * te) - np.cos(X) - 1)
prn = tn_s / (2 * np.pi * te) * (3 * tn_s * np.sin(X) / (4 * np.pi * te) - 2 * np.cos(X) - 1)
check("printed eq.10 and printed ΔÛn line disagree with the discrete LS",
      abs(pr10 - d[1]) > 1e-2 * abs(d[1]) and abs(prn - d[2]) > 1e-2,
      f"t=0.3Tn: LS rate {d[1]:.5f}/s vs printed {pr10:.5f}; LS ΔÛn {d[2]:.5f} vs printed {prn:.5f}")

# Linear SVME: exact for any sampling.
dl = discrete_ls(80.0, 30.0, 7, 2.0, model="linear")
check("eq.3 numerically: discrete LS of the linear SVME is exact (n=7 samples)",
      abs(dl[0] - 2.0) < 1e-12 and abs(dl[1] + 4.0 / 80.0) < 1e-14
      and abs(dl[2] - 2.0 * (1 - 60.0 / 80.0)) < 1e-12)

# Monte Carlo over the random amplitude: ψ0 and ψn.
rng = np.random.default_rng(7)
sigma = 3.0
amps = rng.normal(0.0, sigma, 200000)
frac = 0.6
te, X = frac * tn_s, 2 * np.pi * frac
unit = np.array(discrete_ls(tn_s, te, 40000, 1.0))   # linear in amplitude
err = amps[:, None] * unit[None, :]
C0 = np.cov(err[:, [0, 1]].T)
Cn = np.cov(err[:, [2, 1]].T)
th0 = sigma**2 * np.outer([e0f(X), vTf(X) / tn_s], [e0f(X), vTf(X) / tn_s])
thn = sigma**2 * np.outer([enf(X), vTf(X) / tn_s], [enf(X), vTf(X) / tn_s])
check("eq.11 and ψn lines vs Monte Carlo over ΔUmax ~ N(0, σ²) (2% tolerance)",
      np.allclose(C0, th0, rtol=0.02, atol=0) and np.allclose(Cn, thn, rtol=0.02, atol=0))

# Discrete vs continuous: first-order correction, O(Δ²) remainder.
print("  discrete vs continuous (Tn = 50 s, ΔUmax = 1):")
print("    t/Tn   f[Hz]   |θd-θc|_max      after O(Δ) corr.   ratio(f→2f) raw / corrected")
ok_raw, ok_cor, ok_closed = True, True, True
for frac in (0.1, 0.3, 0.8164, 1.0):
    te = frac * tn_s
    X = 2 * np.pi * frac
    th_c = np.array([e0f(X), vTf(X) / tn_s])
    r0 = 0.0 - th_c[0]
    rt = np.sin(X) - (th_c[0] + th_c[1] * te)
    Minv = np.array([[4 / te, -6 / te**2], [-6 / te**2, 12 / te**3]])
    prev = None
    for f in (2.0, 4.0, 8.0, 16.0):
        n = int(round(te * f))
        dlt = te / n
        d = np.array(discrete_ls(tn_s, te, n, 1.0)[:2])
        corr = (dlt / 2) * Minv @ (np.array([1.0, 0.0]) * r0 + np.array([1.0, te]) * rt)
        # explicit forms of the same correction
        ca = (dlt / te) * (2 * r0 - rt)
        cb = (3 * dlt / te**2) * (rt - r0)
        cn = (dlt / te) * (2 * rt - r0)                      # δ(ΔÛn) = δa + t·δb
        ok_closed &= (abs(ca - corr[0]) < 1e-14 and abs(cb - corr[1]) < 1e-16
                      and abs(cn - (corr[0] + te * corr[1])) < 1e-14)
        raw = np.abs(d - th_c) * np.array([1.0, te])
        cor = np.abs(d - th_c - corr) * np.array([1.0, te])
        line = f"    {frac:<6} {f:<7} {raw.max():<16.3e} {cor.max():<18.3e}"
        if prev is not None:
            rr, rc = prev[0] / raw.max(), prev[1] / cor.max()
            line += f" {rr:6.2f} / {rc:6.2f}"
            ok_raw &= 1.8 < rr < 2.2
            ok_cor &= 3.5 < rc < 4.5
        print(line)
        prev = (raw.max(), cor.max())
check("discrete LS - continuous LS = O(Δ) (error halves when f doubles)", ok_raw)
check("after δθ = (Δ/2)M⁻¹[h(0)r(0) + h(t)r(t)] the remainder is O(Δ²) (quarters)", ok_cor)
# Variant: samples at i = 1..n only (no sample at τ = 0): boundary term h(0)r(0) flips sign.
ok_v = True
for frac in (0.3, 1.0):
    te, X = frac * tn_s, 2 * np.pi * frac
    th_c = np.array([e0f(X), vTf(X) / tn_s])
    r0, rt = -th_c[0], np.sin(X) - (th_c[0] + th_c[1] * te)
    Minv = np.array([[4 / te, -6 / te**2], [-6 / te**2, 12 / te**3]])
    rems = []
    for f in (4.0, 8.0, 16.0):
        n = int(round(te * f))
        dlt = te / n
        d = np.array(discrete_ls(tn_s, te, n, 1.0, from_zero=False)[:2])
        corr = (dlt / 2) * Minv @ (np.array([1.0, te]) * rt - np.array([1.0, 0.0]) * r0)
        rems.append(np.max(np.abs(d - th_c - corr) * np.array([1.0, te])))
    ok_v &= all(3.5 < rems[j] / rems[j + 1] < 4.5 for j in range(2))
check("samples i = 1..n (none at τ=0): δθ = (Δ/2)M⁻¹[h(t)r(t) - h(0)r(0)], remainder O(Δ²)", ok_v)
check("δa = (Δ/t)(2r0 - rt), δb = (3Δ/t²)(rt - r0), δÛn = (Δ/t)(2rt - r0) equal the matrix form",
      ok_closed)

# Near t -> 0: closed form vs series vs 50-digit reference.
mp.mp.dps = 50


def ref(fn, X):
    Xm = mp.mpf(X)
    c, s = mp.cos(Xm), mp.sin(Xm)
    if fn == "e0":
        return (4 + 2 * c) / Xm - 6 * s / Xm**2
    if fn == "vT":
        return 12 * mp.pi * (2 * s / Xm - 1 - c) / Xm**2
    return (2 / Xm) * (3 * s / Xm - 2 * c - 1)


def series_eval(fn, X, K=12):
    """Truncated t -> 0 series (k ≤ K), numpy-vectorised."""
    X = np.asarray(X, dtype=float)
    tot = np.zeros_like(X)
    for kk in range(1, K + 1):
        fct = float(math.factorial(2 * kk + 1))
        if fn == "e0" and kk >= 2:
            tot += (-1) ** kk * 4 * (kk - 1) * X ** (2 * kk - 1) / fct
        elif fn == "vT":
            tot += 12 * np.pi * (-1) ** kk * (1 - 2 * kk) * X ** (2 * kk - 2) / fct
        elif fn == "en":
            tot += (-1) ** kk * (2 - 8 * kk) * X ** (2 * kk - 1) / fct
    return tot


closed = {"e0": e0f, "vT": vTf, "en": enf}
X_SWITCH = 1.0


def stable(fn, X):
    """Hybrid evaluation: series for x < 1 (12 terms), closed form otherwise."""
    X = np.asarray(X, dtype=float)
    out = np.empty_like(X)
    m = X < X_SWITCH
    out[~m] = closed[fn](X[~m])
    out[m] = series_eval(fn, X[m])
    return out if out.ndim else float(out)


for fn in ("e0", "vT", "en"):
    rel = {X: float(abs(closed[fn](X) - float(ref(fn, X))) / abs(ref(fn, X))) for X in (1e-2, 1e-3, 1e-5)}
    grid = np.concatenate([np.geomspace(1e-8, 1.0, 200), np.linspace(1.0, 2 * np.pi, 200)])
    worst_h = max(abs(stable(fn, X) - float(ref(fn, X))) / abs(float(ref(fn, X))) for X in grid)
    check(f"{fn}: closed-form rel. err at x=1e-2/1e-3/1e-5: "
          + "/".join(f"{v:.0e}" for v in rel.values())
          + f"; hybrid (series for x<1, 12 terms) max rel. err {worst_h:.1e} on 1e-8 ≤ x ≤ 2π",
          rel[1e-5] > 1e-8 and worst_h < 1e-13)

# ----------------------------------------------------------------------------------------
print("\n== The conclusion's figures (sine SVME, fixed sample, 0 < t ≤ Tn) ==")
xs = sp.symbols("xs", positive=True)
d_e0 = sp.lambdify(xs, sp.diff(e0x.subs(x, xs), xs), "numpy")
d_en = sp.lambdify(xs, sp.diff(enx.subs(x, xs), xs), "numpy")


def root(fun, lo, hi):
    return brentq(fun, lo, hi, xtol=1e-15)


x_e0 = root(d_e0, 4.0, 6.0)       # common stationary point of e0 and v
x_en1 = root(d_en, 1.0, 3.0)
x_en2 = root(d_en, 5.0, 6.2)
x_en0 = root(enf, 3.0, 4.5)
e0_max, vT_ext = e0f(x_e0), vTf(x_e0)
en_max, en_min = enf(x_en1), enf(x_en2)
P = lambda X: X / (2 * np.pi)
print(f"  coordinate at the current time, en = ΔÛn/ΔUmax (curve 2):")
print(f"    max  en = {en_max:+.6f} at t/Tn = {P(x_en1):.6f}")
print(f"    min  en = {en_min:+.6f} at t/Tn = {P(x_en2):.6f};  en(Tn) = -3/π = {enf(2*np.pi):+.6f};"
      f" zero at t/Tn = {P(x_en0):.6f}")
print(f"  coordinate at t = 0, e0 = ΔU0/ΔUmax:")
print(f"    max  e0 = {e0_max:+.6f} at t/Tn = {P(x_e0):.6f};  e0 > 0 on (0, Tn];  e0(Tn) = 3/π = {e0f(2*np.pi):.6f}")
print(f"  rate, v·Tn = ΔU̇0·Tn/ΔUmax (curve 1):")
print(f"    sup |v|·Tn = 2π = {2*np.pi:.6f} (t → 0+, not attained); v·Tn(Tn/2) = 0;"
      f" local extreme {vT_ext:+.6f} at t/Tn = {P(x_e0):.6f}; v·Tn(Tn) = -6/π = {vTf(2*np.pi):+.6f}")
lo_b = root(lambda X: vTf(X) - 0.13, 2.5, np.pi)
hi_b = root(lambda X: vTf(X) + 0.13, np.pi, 3.8)
print(f"    |v|·Tn ≤ 0.13 only for {P(lo_b):.5f} ≤ t/Tn ≤ {P(hi_b):.5f}")
check("coordinate bound 1.2: max|en| = 1.2008 rounds to 1.2 (exceeds 1.2 by < 0.1 %)",
      1.2 < en_max < 1.2 * 1.001, f"{en_max:.6f}")
check("coordinate bound 1.2 holds strictly for e0 (max 1.1462)", e0_max < 1.2)
check("rate bound 0.13·ΔUmax/Tn is false in those units (sup |v|Tn = 2π)", 2 * np.pi > 0.13)

tn_min = 2 * np.pi / 0.13
print(f"  rate in ΔUmax per second (divide v·Tn by Tn): sup|v| = 2π/Tn ≤ 0.13/s  ⇔  Tn ≥ 2π/0.13 = {tn_min:.4f} s")


def max_after(tn, t0=40.0):
    """max |v| [1/s] over t0 ≤ t ≤ tn (None if empty)."""
    if tn < t0:
        return None
    X0, X1 = 2 * np.pi * t0 / tn, 2 * np.pi
    cand = [X0, X1] + ([x_e0] if X0 <= x_e0 <= X1 else [])
    return max(abs(vTf(X)) for X in cand) / tn


def last_above(tn, thr=0.06):
    """Time after which |v| stays below thr [s] on (0, tn] (first-branch crossing)."""
    if 2 * np.pi / tn <= thr:
        return 0.0
    return P(root(lambda X: stable("vT", X) - thr * tn, 1e-9, np.pi)) * tn


_XS = np.linspace(1e-6, 2 * np.pi, 400001)
_MIX = 10 * stable("e0", _XS) * stable("vT", _XS)      # 10·e0·(v·Tn), ΔUmax²/Tn units


def mixed_extremes(tn):
    """(max, min) of 10·ΔU0·ΔU̇0/ΔUmax² in 1/s for a given Tn."""
    return _MIX.max() / tn, _MIX.min() / tn


print("    Tn[s]   sup|v|[/s]  ≤0.13?  max|v| t≥40s  <0.06?  |v|<0.06 for t>[s]  10·e0·v range [/s]")
for tn in (30.0, 40.0, tn_min, 50.0, 60.0, 100.0, 120.0, 200.0, 300.0):
    m40 = max_after(tn)
    mx, mn = mixed_extremes(tn)
    m40s = "   (t≤Tn<40)" if m40 is None else f"{m40:12.5f}"
    ok40 = "-" if m40 is None else ("yes" if m40 < 0.06 else "no")
    print(f"    {tn:7.3f} {2*np.pi/tn:10.5f}  {'yes' if 2*np.pi/tn <= 0.13 + 1e-12 else 'no':6}"
          f" {m40s}  {ok40:6}  {last_above(tn):8.2f}            {mn:+.4f} .. {mx:+.4f}")
tns = np.linspace(40.0, 400.0, 36001)
g40 = np.array([max_after(tn) for tn in tns])
i = int(np.argmax(g40))
print(f"  max over Tn ≥ 40 s of max_(40≤t≤Tn)|v| = {g40[i]:.5f}/s, at Tn = {tns[i]:.2f} s"
      f" (t = 40 s = {40/tns[i]:.4f} Tn)")
check("'below 0.06 after 40 s' holds for every Tn ≥ 40 s (never tight within t ≤ Tn)",
      g40.max() < 0.06)
check(f"both rate statements hold in ΔUmax/s iff Tn ≥ {tn_min:.2f} s (0.13 sets the bound; 0.06 holds for all Tn ≥ 40 s)",
      all((max_after(tn) is not None and max_after(tn) < 0.06) for tn in tns[tns >= tn_min]))
mx, mn = mixed_extremes(1.0)
print(f"  mixed moment 10·e0·(v·Tn) (ΔUmax²/Tn units): max {mx:+.4f} at t/Tn = {P(_XS[np.argmax(_MIX)]):.4f},"
      f" min {mn:+.4f} at t/Tn = {P(x_e0):.4f}")
print(f"    in ΔUmax²/s for Tn = {tn_min:.2f} s: {mn/tn_min:+.4f} .. {mx/tn_min:+.4f};"
      f" for Tn = 50 s: {mn/50:+.4f} .. {mx/50:+.4f}")

print(f"\n{FAILS} FAIL(s)")
sys.exit(FAILS)
