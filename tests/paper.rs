//! The paper's equations (`core/src/paper/errata.rs`): one source for the Paper view and for
//! `docs/errata.md`, and the numbers their texts quote agree with the closed forms.

use svme_lab::analysis::closed_form::{eq4, eq12_corrected, eq12_printed, linear_corrected, sine_corrected};
use svme_lab::paper::errata::{EQUATIONS, MARKDOWN_BEGIN, MARKDOWN_END, markdown};

#[test]
fn docs_errata_holds_exactly_the_generated_equation_section() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/errata.md")).expect("errata.md");
    let start = doc.find(MARKDOWN_BEGIN).expect("begin marker");
    let end = doc.find(MARKDOWN_END).expect("end marker") + MARKDOWN_END.len();
    let generated = markdown();
    let first_diff = doc[start..end].lines().zip(generated.lines()).find(|(a, b)| a != b);
    assert!(
        doc[start..end] == generated,
        "docs/errata.md is out of date (first differing line: {first_diff:?}): paste \
         `cargo run --no-default-features -- errata` between its markers"
    );
}

#[test]
fn every_item_of_the_paper_is_there_once_with_both_languages() {
    let ids: Vec<&str> = EQUATIONS.iter().map(|e| e.id).collect();
    for n in 1..=13 {
        assert!(ids.contains(&format!("eq{n}").as_str()), "eq{n}");
    }
    for id in ["rate-line", "dun-line", "psin"] {
        assert!(ids.contains(&id), "{id}");
    }
    let mut unique = ids.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), ids.len(), "duplicate ids");
    let cyrillic = |s: &str| s.chars().any(|c| ('\u{0400}'..='\u{04FF}').contains(&c));
    for e in EQUATIONS {
        for text in [e.label, e.wrong, e.meaning] {
            assert!(!text.en.is_empty() && !cyrillic(text.en.trim_start_matches(|c: char| c != '“')) || e.id == "eq1");
            assert!(cyrillic(text.uk), "{}: Ukrainian text {:?}", e.id, text.uk);
        }
        assert!(e.corrected != Some(e.printed), "{}: a correction must differ", e.id);
        assert!(!e.printed.contains('\\') && !e.printed.contains('_') || e.id == "rate-line", "{}: no raw LaTeX", e.id);
    }
    // The nine misprints of docs/errata.md's summary.
    let wrong: Vec<&str> = EQUATIONS.iter().filter(|e| !e.is_correct()).map(|e| e.id).collect();
    assert_eq!(wrong, ["eq3", "rate-line", "eq5", "eq6", "eq8", "eq10", "eq12", "eq13", "dun-line"]);
}

/// Maximum of `f` on a fine grid of (0, 1] and where.
fn max_on(f: impl Fn(f64) -> f64) -> (f64, f64) {
    (1..=100_000)
        .map(|i| f64::from(i) / 100_000.0)
        .map(|x| (f(x), x))
        .fold((f64::MIN, 0.0), |a, b| if b.0 > a.0 { b } else { a })
}

#[test]
fn the_quoted_numbers_follow_from_the_closed_forms() {
    let tn = 1.0;
    // Eq. 9: largest 1.146 at 0.816 Tn, 3/π at Tn.
    let (e0_max, at) = max_on(|x| sine_corrected(x * tn, tn).e0);
    assert!((e0_max - 1.146).abs() < 5e-4 && (at - 0.816).abs() < 5e-4, "{e0_max} at {at}");
    assert!((sine_corrected(tn, tn).e0 - 3.0 / std::f64::consts::PI).abs() < 1e-12);
    // Eq. 10: 2π/Tn for a short track, 0 at Tn/2, −6/(π Tn) at Tn.
    assert!((sine_corrected(1e-6, tn).v - std::f64::consts::TAU).abs() < 1e-6);
    assert!(sine_corrected(0.5, tn).v.abs() < 1e-12);
    assert!((sine_corrected(tn, tn).v + 6.0 / std::f64::consts::PI).abs() < 1e-12);
    // ΔÛn line: largest +1.2008 at 0.301 Tn, −3/π at Tn.
    let (en_max, at) = max_on(|x| sine_corrected(x * tn, tn).en);
    assert!((en_max - 1.2008).abs() < 5e-5 && (at - 0.301).abs() < 1e-3, "{en_max} at {at}");
    // Eq. 12: the printed matrix is ψn(Tn), the corrected one ψ0(Tn); they differ in ψ12's sign only.
    let (p, c, n) = (eq12_printed(60.0), eq12_corrected(60.0), sine_corrected(60.0, 60.0).psin);
    assert!((p.p12 + c.p12).abs() < 1e-15 && (p.p12 - n.p12).abs() < 1e-12 && (p.p11 - c.p11).abs() < 1e-15);
    // Eq. 4 is the corrected eq. 3 at t = Tn; eq. 3's corrected Ψ12 is negative at t = 0.
    let (e4, l) = (eq4(60.0), linear_corrected(60.0, 60.0).psin);
    assert!((e4.p11 - l.p11).abs() < 1e-15 && (e4.p12 - l.p12).abs() < 1e-15 && (e4.p22 - l.p22).abs() < 1e-15);
    assert!((linear_corrected(0.0, 60.0).psin.p12 + 2.0 / 60.0).abs() < 1e-15);
}
