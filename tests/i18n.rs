//! The interface in both languages: every view, page, tour step and option is drawn in
//! English and in Ukrainian, and no text may be left untranslated.
#![cfg(feature = "gui")]

use std::collections::BTreeSet;

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _, by};
use svme_lab::analysis::sweep::{Metric, SweepParam};
use svme_lab::app::SvmeApp;
use svme_lab::app::i18n::{self, Lang};
use svme_lab::app::settings::PaperPage;
use svme_lab::app::settings::{Settings, View};
use svme_lab::app::tour::STEPS;
use svme_lab::estimate::EstimatorKind;
use svme_lab::model::source::{Source, SourceModel};
use svme_lab::model::{Calibration, SvmeModel};

fn harness(settings: Settings) -> Harness<'static, SvmeApp> {
    Harness::builder()
        .with_size(egui::vec2(1600.0, 1000.0))
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), SvmeApp::new(settings))
}

/// Every combination of view and option the walk visits.
fn variants(lang: Lang) -> Vec<Settings> {
    let base = Settings { lang, enabled: svme_lab::estimate::EstimatorSet::ALL, ..Settings::default() };
    let mut out = Vec::new();
    for view in [View::Tracks, View::Errors, View::Sweep, View::Plan, View::Paper, View::Budget] {
        out.push(Settings { view, ..base.clone() });
    }
    out.push(Settings { view: View::Errors, normalised: true, ..base.clone() });
    out.push(Settings { view: View::Paper, paper_page: PaperPage::Figure, ..base.clone() });
    out.push(Settings { view: View::Paper, paper_page: PaperPage::Stability, ..base.clone() });
    // A curve decided by rounding: the shading's caption.
    out.push(Settings {
        view: View::Errors,
        scenario: svme_lab::paper::stability::lecture_scenario(300.0),
        ..base.clone()
    });
    // Tracking shorter than 40 s: the conclusion table's other branch.
    let mut short = Settings { view: View::Paper, paper_page: PaperPage::Figure, ..base.clone() };
    short.scenario.tn_s = 20.0;
    out.push(short.clone());
    // One Tn shorter than two samples: the figure is refused with the reason.
    short.scenario.tn_s = 1.0;
    short.scenario.rate_hz = 0.5;
    out.push(short);
    for svme in SvmeModel::ALL {
        let mut s = Settings { view: View::Errors, ..base.clone() };
        s.scenario.svme = svme;
        out.push(s.clone());
        s.view = View::Tracks;
        out.push(s);
    }
    let mut cal = Settings { view: View::Errors, ..base.clone() };
    cal.scenario.estimators.calibration = Some(Calibration::default());
    out.push(cal);
    for metric in Metric::ALL {
        let mut s = Settings { view: View::Sweep, ..base.clone() };
        s.sweep.study.metric = metric;
        out.push(s);
    }
    for param in SweepParam::ALL {
        let mut s = Settings { view: View::Sweep, ..base.clone() };
        s.sweep.study.x.param = param;
        out.push(s);
    }
    for kind in EstimatorKind::ALL {
        let mut s = Settings { view: View::Sweep, ..base.clone() };
        s.sweep.study.estimator = kind;
        out.push(s.clone());
        s.view = View::Plan;
        s.radar.estimator = kind;
        out.push(s);
    }
    // Several error sources (named in Ukrainian, as a Ukrainian user would): the side
    // panel's list, the budget at the end and at the cursor, the error view by source, the
    // sweep's share metric.
    let mut sources = base.scenario.clone();
    sources.set_sources(vec![
        Source::new("зсув", SourceModel::Constant, 60.0, 1.0),
        Source::new("дрейф", SourceModel::Linear, 120.0, 0.5).unmodelled(),
        Source::new("багатопроменевість", SourceModel::SinePhase, 20.0, 0.8),
        Source::new("тропосфера", SourceModel::GaussMarkov, 300.0, 0.3),
    ]);
    let several = Settings { scenario: sources, ..base.clone() };
    out.push(Settings { view: View::Budget, ..several.clone() });
    let mut at_cursor = Settings { view: View::Budget, ..several.clone() };
    at_cursor.budget.at_cursor = true;
    at_cursor.budget.highlight = Some("дрейф".to_owned());
    out.push(at_cursor.clone());
    out.push(Settings { view: View::Errors, by_source: true, ..at_cursor });
    let mut share = Settings { view: View::Sweep, ..several };
    share.sweep.study.metric = Metric::SourceSharePos(1);
    share.sweep.study.x.n = 6;
    share.sweep.study.y.n = 5;
    out.push(share);
    out.push(Settings { view: View::Budget, ..base.clone() });
    // Bad input shown in the status bar and in the sweep view.
    let mut bad = Settings { view: View::Errors, ..base.clone() };
    bad.scenario.tn_s = -1.0;
    out.push(bad);
    let bad_sweep = Settings { view: View::Sweep, ..base.clone() };
    out.push(bad_sweep.clone());
    for (lo, hi, n) in
        [(700.0, 600.0, 40), (-1.0, 600.0, 40), (10.0, 600.0, 1), (10.0, 600.0, 1000), (f64::NAN, 1.0, 4)]
    {
        let mut s = bad_sweep.clone();
        (s.sweep.study.x.lo, s.sweep.study.x.hi, s.sweep.study.x.n) = (lo, hi, n);
        s.sweep.study.y.n = 1000;
        out.push(s);
    }
    // A course through the radar, and too many revisits.
    let mut bad_plan = Settings { view: View::Plan, ..base.clone() };
    bad_plan.radar.scenario.heading_deg = 216.87;
    out.push(bad_plan);
    let mut long_plan = Settings { view: View::Plan, ..base };
    long_plan.radar.scenario.t_max_s = 1e5;
    out.push(long_plan);
    out
}

/// Words of ≥ 4 Latin letters allowed in the Ukrainian interface: names, symbols, code names.
/// "Close window" and "Resize panel" are egui's own labels of its window and panel handles.
const LATIN_ALLOWED: &[&str] = &[
    "Close",
    "window",
    "Resize",
    "panel",
    "n_max",
    "const",
    "SVME",
    "Lab",
    "NEES",
    "English",
    "Umax",
    "json",
    "scenario",
    "consider",
    "Schmidt",
    "Kovalenko",
    "Mykhailutin",
    "Pyskunov",
    "errata",
    "docs",
    "conditioning",
    "reliable",
    "Gauss",
    "Markov",
    "tn_s",
    "sigma_am",
    "rate_hz",
    "sigma_n",
    "t_max_s",
    // The default name of the one source of before the lists (data, not a word).
    "svme",
];

/// Latin words of four letters or more in `text` that are not allowed.
fn english_words(text: &str) -> Vec<String> {
    text.split(|c: char| !(c.is_ascii_alphabetic() || c == '_'))
        .filter(|w| w.chars().filter(char::is_ascii_alphabetic).count() >= 4)
        .filter(|w| !LATIN_ALLOWED.contains(w))
        .map(str::to_owned)
        .collect()
}

/// Draws `settings`, the tour's every step, and returns the texts of the accessibility tree.
fn walk(settings: Settings, texts: &mut BTreeSet<String>) {
    let mut h = harness(settings);
    h.run_steps(4);
    for node in h.query_all(by().include_labels().predicate(|_| true)) {
        let n = node.accesskit_node();
        texts.extend(n.label());
        texts.extend(n.value().filter(|v| v.parse::<f64>().is_err()));
    }
}

#[test]
fn every_view_in_both_languages_has_every_key() {
    for lang in Lang::ALL {
        let _ = i18n::take_missing();
        let mut texts = BTreeSet::new();
        for settings in variants(lang) {
            walk(settings, &mut texts);
        }
        // Every step of the guided tour, with its window open.
        let mut h = harness(Settings { lang, ..Settings::default() });
        for i in 0..STEPS.len() {
            let app = h.state_mut();
            let mut s = app.settings.clone();
            app.tour.go(i, &mut s);
            app.settings = s;
            h.run_steps(3);
            assert_eq!(h.state().settings.lang, lang, "step {i} changed the language");
            for node in h.query_all(by().include_labels().predicate(|_| true)) {
                texts.extend(node.accesskit_node().label());
            }
        }
        let missing = i18n::take_missing();
        if lang == Lang::Uk {
            assert!(
                missing.is_empty(),
                "{} keys have no Ukrainian text:\n{}",
                missing.len(),
                missing.into_iter().collect::<Vec<_>>().join("\n")
            );
            let english: Vec<String> = texts.iter().filter(|t| !english_words(t).is_empty()).cloned().collect();
            assert!(english.is_empty(), "English text left in the Ukrainian interface:\n{}", english.join("\n"));
            assert!(texts.iter().any(|t| t.contains("ПВПЗ")), "the paper's term ПВПЗ is used");
        } else {
            assert!(missing.is_empty(), "English never misses");
        }
    }
}

#[test]
fn the_tables_have_one_translation_per_key_and_none_empty() {
    let mut seen = std::collections::HashMap::new();
    for (en, uk) in i18n::uk_entries() {
        assert!(!uk.trim().is_empty(), "empty translation of {en:?}");
        assert!(
            uk.chars().any(|c| ('а'..='я').contains(&c.to_lowercase().next().unwrap_or(c)) || "іїєґ".contains(c))
                || en == uk,
            "{en:?} → {uk:?} is not Ukrainian"
        );
        if let Some(prev) = seen.insert(en, uk) {
            assert_eq!(prev, uk, "two translations of {en:?}");
        }
        // A template's holes survive translation.
        let holes = |s: &str| {
            let mut h: Vec<String> =
                s.split('{').skip(1).filter_map(|p| p.split_once('}').map(|(n, _)| n.to_owned())).collect();
            h.sort();
            h
        };
        assert_eq!(holes(en), holes(uk), "holes of {en:?} and {uk:?}");
    }
}

#[test]
fn the_language_switch_is_remembered_and_presets_keep_it() {
    let mut h = harness(Settings::default());
    h.run_steps(2);
    h.state_mut().settings.lang = Lang::Uk;
    h.run_steps(2);
    let saved = h.state().settings.to_json();
    let back = SvmeApp::from_saved(Some(saved));
    assert_eq!(back.settings.lang, Lang::Uk, "restored from storage");
    // Presets and the reset button rebuild the settings but keep the language.
    h.get_by_label("Усе за замовчуванням").click();
    h.run_steps(2);
    assert_eq!(h.state().settings.lang, Lang::Uk);
    assert!(h.query_by_label("Tracks").is_none() && h.query_by_label("Траєкторії").is_some());
}
