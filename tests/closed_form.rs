//! The paper's closed forms against values computed independently of them.
#![allow(clippy::excessive_precision, clippy::approx_constant)] // reference values keep the digits they were computed with

use svme_lab::analysis::closed_form::{
    eq4, eq12_corrected, eq12_printed, linear_corrected, linear_printed, sine_corrected, sine_printed,
};

/// (t/Tn, e0, v·Tn, en) from mpmath at 50 digits, evaluating the corrected closed forms
/// (their derivation is in docs/errata.md and is checked by docs/derive_errata.py).
const MPMATH: [(f64, f64, f64, f64); 9] = [
    (1e-7, 8.268_340_448_079_796_6e-21, 6.283_185_307_179_214_4, 6.283_185_307_179_297_1e-7),
    (1e-5, 8.268_340_446_525_566_3e-15, 6.283_185_303_458_833_3, 6.283_185_304_285_667_3e-5),
    (1e-3, 8.268_324_904_235_731_4e-9, 6.283_148_099_705_859_5, 0.006_283_156_368_030_763_8),
    (0.01, 8.266_786_190_216_437_5e-6, 6.279_465_136_827_845_2, 0.062_802_918_154_468_668),
    (0.1, 0.008_114_174_210_706_482_6, 5.916_894_394_140_744_3, 0.599_803_613_624_780_91),
    (0.25, 0.114_770_682_054_218_86, 4.174_792_722_506_899_9, 1.158_468_862_680_943_8),
    (0.5, 0.636_619_772_367_581_34, 0.0, 0.636_619_772_367_581_34),
    (0.816_378_4, 1.146_244_188_681_583_4, -2.523_984_848_392_696_2, -0.914_282_523_473_488_45),
    (1.0, 0.954_929_658_551_372_01, -1.909_859_317_102_744, -0.954_929_658_551_372_01),
];

fn close(got: f64, want: f64, rel: f64, abs: f64) -> bool {
    (got - want).abs() <= rel * want.abs() + abs
}

#[test]
fn corrected_sine_matches_high_precision_reference() {
    for tn in [1.0, 60.0, 3600.0] {
        for &(r, e0, v_tn, en) in &MPMATH {
            let cf = sine_corrected(r * tn, tn);
            assert!(close(cf.e0, e0, 1e-9, 0.0), "e0 at t/Tn = {r}: {} vs {e0}", cf.e0);
            assert!(close(cf.v * tn, v_tn, 1e-9, 1e-13), "v·Tn at t/Tn = {r}: {} vs {v_tn}", cf.v * tn);
            assert!(close(cf.en, en, 1e-9, 0.0), "en at t/Tn = {r}: {} vs {en}", cf.en);
        }
    }
}

/// `sin(y) − y`, summed as a series where it cancels.
fn sin_minus_id(y: f64) -> f64 {
    if y.abs() > 0.5 {
        return y.sin() - y;
    }
    let (mut term, mut sum, mut k) = (-y * y * y / 6.0, 0.0_f64, 1.0);
    while term.abs() > 1e-30 * sum.abs().max(1e-300) {
        sum += term;
        term *= -y * y / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
        k += 1.0;
    }
    sum
}

/// The LS functional minimised by quadrature: fit `a + b'u` to `sin(xu)` on `u ∈ [0, 1]`
/// (τ = t·u). The linear part `xu` is fitted exactly, so only the remainder is integrated,
/// by 40-point composite Gauss–Legendre (5 nodes × 8 panels).
fn ls_by_quadrature(x: f64) -> (f64, f64) {
    const NODES: [(f64, f64); 5] = [
        (0.0, 0.568_888_888_888_888_9),
        (-0.538_469_310_105_683, 0.478_628_670_499_366_5),
        (0.538_469_310_105_683, 0.478_628_670_499_366_5),
        (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
        (0.906_179_845_938_664, 0.236_926_885_056_189_1),
    ];
    let panels = 8;
    let (mut i0, mut i1) = (0.0, 0.0);
    for p in 0..panels {
        let (lo, hi) = (p as f64 / panels as f64, (p + 1) as f64 / panels as f64);
        for (xi, w) in NODES {
            let u = 0.5 * (lo + hi) + 0.5 * (hi - lo) * xi;
            let r = sin_minus_id(x * u);
            i0 += 0.5 * (hi - lo) * w * r;
            i1 += 0.5 * (hi - lo) * w * u * r;
        }
    }
    // Normal equations on [0, 1]: a = 4 I0 − 6 I1, b' = 12 I1 − 6 I0.
    (4.0 * i0 - 6.0 * i1, x + 12.0 * i1 - 6.0 * i0)
}

#[test]
fn corrected_sine_solves_the_least_squares_functional() {
    let tn = 60.0;
    let mut r = 1e-7;
    while r <= 1.0 {
        let t = r * tn;
        let x = std::f64::consts::TAU * r;
        let (a, b_unit) = ls_by_quadrature(x);
        let cf = sine_corrected(t, tn);
        let v = b_unit / t;
        assert!(close(cf.e0, a, 1e-9, 0.0), "e0 at t/Tn = {r}: {} vs quadrature {a}", cf.e0);
        assert!(close(cf.v, v, 1e-9, 1e-13 / tn), "v at t/Tn = {r}: {} vs quadrature {v}", cf.v);
        assert!(close(cf.en, a + b_unit, 1e-9, 1e-15), "en at t/Tn = {r}: {} vs {}", cf.en, a + b_unit);
        r *= 1.37;
    }
}

#[test]
fn series_and_direct_forms_join_smoothly() {
    // Either side of x = 1, where the evaluation switches.
    let tn = 2.0 * std::f64::consts::PI;
    let (a, b) = (sine_corrected(1.0 - 1e-14, tn), sine_corrected(1.0 + 1e-14, tn));
    assert!((a.e0 - b.e0).abs() < 1e-12 && (a.v - b.v).abs() < 1e-12 && (a.en - b.en).abs() < 1e-12);
}

#[test]
fn known_limits() {
    let tn = 60.0;
    // t → 0: the fit of a vanishing arc of sine is its tangent: slope ω, value sin(ωt) ≈ ωt.
    let cf = sine_corrected(1e-9, tn);
    assert!((cf.v - std::f64::consts::TAU / tn).abs() < 1e-15);
    // t = Tn: e0 = 3/π, v = −6/(π Tn), en = −3/π (eq. 12 and the ψn lines).
    let cf = sine_corrected(tn, tn);
    let pi = std::f64::consts::PI;
    assert!((cf.e0 - 3.0 / pi).abs() < 1e-14);
    assert!((cf.v + 6.0 / (pi * tn)).abs() < 1e-15);
    assert!((cf.en + 3.0 / pi).abs() < 1e-14);
    // Corrected eq. 12 is ψ0(Tn); the printed eq. 12 is in fact ψn(Tn).
    let c12 = eq12_corrected(tn);
    assert!((cf.psi0.p12 - c12.p12).abs() < 1e-15 && (cf.psi0.p11 - c12.p11).abs() < 1e-14);
    let p12 = eq12_printed(tn);
    assert!((cf.psin.p12 - p12.p12).abs() < 1e-15);
}

#[test]
fn printed_and_corrected_differ_exactly_where_the_errata_say() {
    let tn = 60.0;
    for t in [5.0, 17.0, 33.0, 60.0] {
        let (c, p) = (sine_corrected(t, tn), sine_printed(t, tn));
        // Eq. 9, eq. 11 and the ψn lines are right as printed.
        assert!((c.e0 - p.e0).abs() < 1e-12 * c.e0.abs().max(1.0));
        for (a, b) in [(c.psi0.p11, p.psi0.p11), (c.psi0.p12, p.psi0.p12), (c.psi0.p22, p.psi0.p22)] {
            assert!((a - b).abs() <= 1e-10 * a.abs().max(1e-12));
        }
        for (a, b) in [(c.psin.p11, p.psin.p11), (c.psin.p12, p.psin.p12)] {
            assert!((a - b).abs() <= 1e-10 * a.abs().max(1e-12));
        }
        // Eq. 10 printed has t where t² belongs.
        assert!((p.v - c.v * t).abs() <= 1e-10 * p.v.abs().max(1e-12));
    }
    // Linear SVME: eq. 4 agrees with corrected eq. 3 at Tn, the printed eq. 3 cross term does not elsewhere.
    let (c, p) = (linear_corrected(15.0, tn), linear_printed(15.0, tn));
    assert!((c.psin.p12 - (-2.0 * 0.5 / tn)).abs() < 1e-15);
    assert!((p.psin.p12 - 2.0 * 0.25 / tn).abs() < 1e-15);
    assert!((linear_corrected(tn, tn).psin.p12 - eq4(tn).p12).abs() < 1e-15);
}

#[test]
fn conclusion_figures_from_the_closed_forms() {
    use svme_lab::analysis::conclusions::{Conclusions, tn_for_rate_claim_s};
    // Independent values: docs/derive_errata.py (scipy optimisation of the same closed forms).
    let tn = 60.0;
    let pts = (1..=200_000).map(|k| {
        let t = tn * k as f64 / 200_000.0;
        let cf = sine_corrected(t, tn);
        (t, cf.en, cf.v)
    });
    let c = Conclusions::from_points(tn, pts).expect("points");
    assert!((c.max_abs_en.0 - 1.200_791).abs() < 1e-6, "{:?}", c.max_abs_en);
    assert!((c.max_abs_en.1 / tn - 0.301_436).abs() < 1e-5);
    assert!((c.max_abs_v.0 * tn - std::f64::consts::TAU).abs() < 1e-3, "sup |v|·Tn → 2π as t → 0");
    assert!((c.max_abs_v_late.expect("late") - 0.0421).abs() < 1e-4);
    assert!(c.position_claim_holds());
    assert!(!c.rate_claim_holds_per_tn(), "0.13·ΔUmax/Tn cannot hold as printed");
    assert!(c.rate_claim_holds_per_second(), "Tn = 60 s ≥ 48.33 s");
    assert_eq!(c.late_claim_holds_per_second(), Some(true));
    assert!((tn_for_rate_claim_s() - 48.332).abs() < 1e-3);
}
