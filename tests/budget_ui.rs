//! The error budget in the app: sources added, removed and refused in the side panel, the
//! budget view against the core's budget, the error view's "by source" mode, and every
//! source carried by links and the store (old ones loading unchanged).
#![cfg(feature = "gui")]

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use svme_lab::analysis::budget::{RowKind, budget};
use svme_lab::analysis::sources::sources_at;
use svme_lab::analysis::sweep::Metric;
use svme_lab::app::SvmeApp;
use svme_lab::app::link;
use svme_lab::app::settings::{Settings, View};
use svme_lab::estimate::EstimatorKind;
use svme_lab::model::presets;
use svme_lab::model::source::{Source, SourceModel};
use svme_lab::model::{Scenario, SvmeModel};

fn harness(settings: Settings) -> Harness<'static, SvmeApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1600.0, 1000.0))
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), SvmeApp::new(settings));
    h.run_steps(3);
    h
}

/// Three sources: a constant offset, a drift the augmented filter does not model, a
/// random-phase sine.
fn three_sources() -> Scenario {
    let mut s = Settings::default().scenario;
    s.sigma_n = 0.3;
    s.set_sources(vec![
        Source::new("alignment", SourceModel::Constant, 60.0, 1.0),
        Source::new("thermal drift", SourceModel::Linear, 120.0, 0.5).unmodelled(),
        Source::new("multipath", SourceModel::SinePhase, 20.0, 0.8),
    ]);
    s
}

fn budget_settings(scenario: Scenario) -> Settings {
    Settings { scenario, view: View::Budget, mc_runs: 0, ..Settings::default() }
}

/// The rows of the app's budget for one estimator.
fn app_rows(h: &Harness<'static, SvmeApp>, kind: EstimatorKind) -> usize {
    h.state().budget.rows_of(kind).count()
}

#[test]
fn sources_added_and_removed_are_followed_by_the_chart_and_the_table() {
    let mut h = harness(budget_settings(Settings::default().scenario));
    let kinds = h.state().settings.budget.estimators.to_vec();
    assert!(!kinds.is_empty());
    for &k in &kinds {
        assert_eq!(app_rows(&h, k), 3, "one source, the noise, the total");
    }
    assert_eq!(h.state().budget.position.rows.len(), 2, "a bar row for the source and the noise");
    for _ in 0..2 {
        h.get_by_label("+ Add error source").click();
        h.run_steps(3);
    }
    assert_eq!(h.state().settings.scenario.n_sources(), 3);
    for &k in &kinds {
        assert_eq!(app_rows(&h, k), 5, "three sources, the noise, the total");
    }
    assert_eq!(h.state().budget.position.rows.len(), 4);
    assert_eq!(h.state().budget.velocity.rows.len(), 4);
    // Each source is a row of every estimator's table, by name.
    for name in ["svme", "source 2", "source 3"] {
        let shown = h.query_all_by_label(name).filter(|n| n.accesskit_node().role() == Role::Button).count();
        assert!(shown >= kinds.len(), "{name}: {shown} table rows");
    }
    // Remove the second: the others keep their names and the budget follows.
    h.get_all_by_label("Remove").nth(1).expect("a second source").click();
    h.run_steps(3);
    let names: Vec<String> = h.state().settings.scenario.sources().into_iter().map(|s| s.name).collect();
    assert_eq!(names, ["svme", "source 3"]);
    for &k in &kinds {
        assert_eq!(app_rows(&h, k), 4);
    }
    assert!(h.query_by_label("source 2").is_none(), "the removed source's row went");
}

#[test]
fn a_bad_tn_in_one_source_is_refused_with_the_sources_name() {
    let mut h = harness(budget_settings(three_sources()));
    let before = h.state().settings.scenario.clone();
    // One "Tn (s)" field per source, in order: the second source's.
    let field = || 1;
    h.get_all_by_role_and_label(Role::TextInput, "Tn (s)").nth(field()).expect("Tn of the 2nd source").focus();
    h.run_steps(1);
    h.get_all_by_role_and_label(Role::TextInput, "Tn (s)")
        .nth(field())
        .expect("Tn of the 2nd source")
        .set_text_value_accesskit("-5");
    h.run_steps(1);
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
    assert_eq!(h.state().settings.scenario, before, "the scenario is unchanged");
    let refusal = h
        .query_by_label_contains("must be between 0.001 s and 1e7 s")
        .and_then(|n| n.accesskit_node().label().or(n.accesskit_node().value()))
        .expect("the refusal names the range");
    assert!(refusal.contains("thermal drift"), "the source is named: {refusal}");
    assert!(refusal.contains("Tn (s) = '-5'"), "the field and the text are named: {refusal}");
    assert!(!refusal.contains("alignment") && !refusal.contains("multipath"), "only that source: {refusal}");
    let kept =
        h.get_all_by_role_and_label(Role::TextInput, "Tn (s)").nth(field()).and_then(|n| n.accesskit_node().value());
    assert_eq!(kept.as_deref(), Some("-5"), "the field keeps its text");
}

#[test]
fn the_budget_is_the_cores_and_its_shares_add_up_to_100_percent() {
    let mut h = harness(budget_settings(Settings::default().scenario));
    h.get_by_label(presets::RANGE_CHANNEL).click();
    h.run_steps(3);
    assert_eq!(h.state().settings.scenario, presets::range_channel(), "the preset sets the sources");
    assert!(h.query_by_label_contains("4 error sources").is_some(), "the status bar says so");
    let app = h.state();
    let kinds = app.settings.budget.estimators.to_vec();
    let want = budget(&app.results.scenario, &kinds, None).expect("the core's budget");
    let got = app.budget.budget.as_ref().expect("the app's budget");
    // The same numbers (NaN where nothing is removed: compared as text).
    assert_eq!(got.to_csv(), want.to_csv(), "the app shows the core's budget");
    assert_eq!(got.rows.len(), want.rows.len());
    for &kind in &kinds {
        let rows: Vec<_> = got.rows.iter().filter(|r| r.estimator == kind).collect();
        let parts = rows.iter().filter(|r| r.kind != RowKind::Total);
        let (pos, vel) = parts.fold((0.0, 0.0), |(p, v), r| (p + r.pos_share, v + r.vel_share));
        assert!((pos - 1.0).abs() < 1e-9 && (vel - 1.0).abs() < 1e-9, "{kind:?}: shares add to {pos}, {vel}");
        // The total against the per-source covariances computed directly.
        let p = sources_at(&app.results.scenario, kind, None).expect("end point");
        let total = p.sources.iter().map(|c| c.p11).sum::<f64>() + p.noise.p11;
        let total_row = rows.iter().find(|r| r.kind == RowKind::Total).expect("total row");
        assert!((total_row.pos_rms - total.sqrt()).abs() <= 1e-9 * total.sqrt());
    }
    // The bars are sorted, largest first, and sum to 100 %.
    for chart in [&app.budget.position, &app.budget.velocity] {
        let (_, first) = &chart.bars[0];
        assert!(first.windows(2).all(|w| w[0] >= w[1]), "sorted: {first:?}");
        for (kind, bars) in &chart.bars {
            let sum: f64 = bars.iter().sum();
            assert!((sum - 100.0).abs() < 1e-7, "{kind:?}: bars add to {sum} %");
        }
    }
}

#[test]
fn a_source_clicked_in_the_budget_is_highlighted_by_source_in_the_error_view() {
    let mut h = harness(budget_settings(three_sources()));
    let row =
        h.query_all_by_label("multipath").find(|n| n.accesskit_node().role() == Role::Button).expect("a table row");
    row.click();
    h.run_steps(3);
    assert_eq!(h.state().settings.budget.highlight.as_deref(), Some("multipath"));
    assert!(h.state().settings.by_source, "the error view shows the sources");
    h.get_by_label("Show its curves (Error components, by source)").click();
    h.run_steps(3);
    let app = h.state();
    assert_eq!(app.settings.view, View::Errors);
    let s = &app.results.scenario;
    assert_eq!(app.errors.by_source.len(), app.results.curves.len(), "an estimator's set per estimator");
    for series in &app.errors.by_source {
        let kind = series.kind.expect("kind");
        let names: Vec<&str> = series.sources.iter().map(|l| l.name.as_str()).collect();
        assert_eq!(names, ["alignment", "thermal drift", "multipath"], "{kind:?}: a curve per source");
        // Each curve ends at the source's RMS position error, computed directly.
        let end = sources_at(s, kind, None).expect("end point");
        for (lines, cov) in series.sources.iter().zip(&end.sources) {
            let last = lines.of(svme_lab::app::views::errors::Quantity::PosN).last().expect("points");
            assert!((last.y - cov.p11.sqrt()).abs() <= 1e-9 * (1.0 + cov.p11.sqrt()), "{kind:?} {}", lines.name);
        }
    }
    assert!(h.query_by_label_contains("★ multipath").is_some(), "the legend marks the highlighted source");
}

#[test]
fn by_source_mode_draws_a_curve_per_source() {
    let mut st = budget_settings(three_sources());
    st.view = View::Errors;
    let mut h = harness(st);
    assert!(h.state().errors.by_source.is_empty(), "off by default");
    h.get_by_label("By source").click();
    h.run_steps(3);
    let app = h.state();
    assert!(app.settings.by_source);
    assert!(!app.errors.by_source.is_empty());
    for series in &app.errors.by_source {
        assert_eq!(series.sources.len(), 3);
        assert!(series.sources.iter().all(|l| l.lines.iter().all(|line| line.iter().all(|p| p.y.is_finite()))));
    }
    for name in ["alignment", "thermal drift", "multipath"] {
        assert!(h.query_by_label(name).is_some(), "{name} in the legend");
    }
}

#[test]
fn a_link_and_a_store_with_three_sources_round_trip() {
    let mut st = budget_settings(three_sources());
    st.scenario.set_sources({
        let mut list = three_sources().sources();
        list[2].name = "multi&path #2".to_owned();
        list
    });
    let frag = link::to_fragment(&st);
    assert_eq!(frag.matches("&src=").count(), 3, "{frag}");
    let back = link::from_fragment(&frag).expect("round trip");
    assert_eq!(back.scenario, st.scenario);
    assert_eq!(back.scenario.sources(), st.scenario.sources());
    assert_eq!(back.view, View::Budget);
    // The store: saved and restored by the app.
    let app = SvmeApp::from_saved(Some(st.to_json()));
    assert_eq!(app.settings.scenario.sources(), st.scenario.sources());
    assert!(app.messages.last().is_none(), "no notice");
}

#[test]
fn old_single_source_links_and_stores_load_unchanged() {
    let old = "#v1&shape=linear&tn=120&sam=2&rate=10&noise=0.3&tmax=60&u0=0&udot=0.2&q=0&nmax=100&seed=1&runs=200&run=0&est=ls,recursive&view=errors&norm=0&lang=en";
    let st = link::from_fragment(old).expect("an old link loads");
    let s = &st.scenario;
    assert_eq!((s.svme, s.tn_s, s.sigma_am, s.n_sources()), (SvmeModel::Linear, 120.0, 2.0, 1));
    assert!(s.is_plain_single(), "the one source of before");
    let mut want = Settings::default().scenario;
    (want.svme, want.tn_s, want.sigma_am) = (SvmeModel::Linear, 120.0, 2.0);
    assert_eq!(s, &want);
    assert!(!link::to_fragment(&st).contains("src="), "a plain scenario's link is as it was");
    let store = r#"{"scenario":{"tn_s":90.0,"sigma_am":1.5,"rate_hz":10.0,"sigma_n":0.3,"t_max_s":60.0,"u0":0.0,"u_dot":0.2,"svme":"gauss-markov","estimators":{"n_max":100,"q":0.0,"calibration":null},"seed":1},"view":"Errors","mc_runs":0}"#;
    let app = SvmeApp::from_saved(Some(store.to_owned()));
    assert!(app.messages.last().is_none(), "an old store loads without a notice");
    let s = &app.settings.scenario;
    assert_eq!((s.svme, s.tn_s, s.sigma_am, s.n_sources()), (SvmeModel::GaussMarkov, 90.0, 1.5, 1));
    assert_eq!(app.settings.budget, Default::default());
    assert!(!app.settings.by_source);
}

#[test]
fn bad_sources_in_a_link_are_refused_by_name_and_field() {
    for (frag, source, field) in [
        ("#v1&src=alignment:constant:60:1&src=thermal%20drift:linear:-5:1", "thermal drift", "tn_s"),
        ("#v1&src=alignment:constant:60:1&src=lobing:sine-phase:40:x", "lobing", "sigma_am"),
        ("#v1&src=a:constant:60:1&src=a:linear:60:1", "\"a\"", "each source needs its own name"),
        ("#v1&src=lobing:square:40:1", "lobing", "square"),
        ("#v1&src=total:constant:60:1", "total", "budget's own rows"),
    ] {
        let e = link::from_fragment(frag).expect_err(frag);
        assert!(e.contains(source) && e.contains(field), "{frag}: '{e}' should name {source} and {field}");
    }
}

#[test]
fn the_sweep_offers_each_sources_share_by_name() {
    let st = Settings { view: View::Sweep, ..budget_settings(three_sources()) };
    let mut h = harness(st);
    h.get_by_label("Metric").click();
    h.run_steps(2);
    h.get_by_label("share of source “thermal drift” in the velocity error variance (fraction)").click_accesskit();
    h.run_steps(2);
    assert_eq!(h.state().settings.sweep.study.metric, Metric::SourceShareVel(1));
}

#[test]
fn a_click_on_a_bar_row_highlights_its_source() {
    let mut h = harness(budget_settings(three_sources()));
    let chart = &h.state().budget.position;
    let n = chart.rows.len();
    let rank = chart.rows.iter().position(|(name, _)| name == "thermal drift").expect("a row");
    let mem = egui_plot::PlotMemory::load(&h.ctx, svme_lab::app::style::plot_id_of("budget-position"))
        .expect("the chart was drawn");
    let pos = mem.transform().position_from_point(&egui_plot::PlotPoint::new(50.0, (n - 1 - rank) as f64));
    h.hover_at(pos);
    h.run_steps(1);
    h.drag_at(pos);
    h.run_steps(1);
    h.drop_at(pos);
    h.run_steps(3);
    assert_eq!(h.state().settings.budget.highlight.as_deref(), Some("thermal drift"));
    // A second click on it clears the highlight.
    h.hover_at(pos);
    h.run_steps(1);
    h.drag_at(pos);
    h.run_steps(1);
    h.drop_at(pos);
    h.run_steps(3);
    assert_eq!(h.state().settings.budget.highlight, None);
}

/// Types `text` into the `nth` field labelled `label` and presses Enter.
fn type_into_nth(h: &mut Harness<'static, SvmeApp>, label: &str, nth: usize, text: &str) {
    h.get_all_by_role_and_label(Role::TextInput, label).nth(nth).expect("the field").focus();
    h.run_steps(1);
    h.get_all_by_role_and_label(Role::TextInput, label).nth(nth).expect("the field").set_text_value_accesskit(text);
    h.run_steps(1);
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
}

#[test]
fn a_source_is_renamed_and_a_name_taken_is_refused_by_the_sources_name() {
    let mut h = harness(budget_settings(three_sources()));
    let before = h.state().settings.scenario.clone();
    type_into_nth(&mut h, "Name", 1, "alignment");
    assert_eq!(h.state().settings.scenario, before, "a name taken changes nothing");
    let refusal = h
        .query_by_label_contains("each source needs its own name")
        .and_then(|n| n.accesskit_node().label().or(n.accesskit_node().value()))
        .expect("the refusal");
    assert!(refusal.contains("thermal drift"), "the source is named: {refusal}");
    type_into_nth(&mut h, "Name", 1, "drift");
    let names: Vec<String> = h.state().settings.scenario.sources().into_iter().map(|s| s.name).collect();
    assert_eq!(names, ["alignment", "drift", "multipath"]);
    assert!(h.query_by_label_contains("each source needs its own name").is_none(), "the refusal went");
    let rows: Vec<String> = h.state().budget.rows_of(EstimatorKind::Recursive).map(|r| r.name.clone()).collect();
    assert_eq!(rows, ["alignment", "drift", "multipath", "noise", "total"], "the budget follows the name");
}

#[test]
fn one_source_stays_the_scenario_of_before_the_lists() {
    let mut h = harness(budget_settings(Settings::default().scenario));
    let before = h.state().settings.scenario.clone();
    assert!(before.is_plain_single());
    h.get_by_label("+ Add error source").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.scenario.n_sources(), 2);
    h.get_all_by_label("Remove").nth(1).expect("the added source").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.scenario, before, "added and removed: the one source as it was");
    // Saved in the flat form of before the lists.
    let json = h.state().settings.to_json();
    assert!(json.contains("\"svme\":\"sine\"") && !json.contains("\"sources\":"), "{json}");
}

#[test]
fn a_part_that_is_rounding_reads_about_zero_not_its_digits() {
    // The augmented filter estimates a constant offset it models: the offset's part of the
    // velocity error is rounding (about 1e-16 u/s beside a total of about 0.03 u/s).
    let mut s = Settings::default().scenario;
    s.sigma_n = 0.3;
    s.set_sources(vec![
        Source::new("alignment", SourceModel::Constant, 60.0, 0.5),
        Source::new("thermal drift", SourceModel::Linear, 60.0, 1.0),
    ]);
    let kind = EstimatorKind::Augmented;
    let b = budget(&s, &[kind], None).expect("a budget");
    let total = b.rows.iter().find(|r| r.estimator == kind && r.kind == RowKind::Total).expect("total").vel_rms;
    let tiny: Vec<f64> = b
        .rows
        .iter()
        .filter(|r| r.estimator == kind && r.vel_rms.is_finite() && r.vel_rms > 0.0 && r.vel_rms < 1e-7 * total)
        .map(|r| r.vel_rms)
        .collect();
    assert!(!tiny.is_empty(), "the scenario has a part that is rounding: {:?}", b.rows);
    let mut st = budget_settings(s);
    st.budget.estimators = svme_lab::estimate::EstimatorSet::of(&[kind]);
    let h = harness(st);
    assert!(h.query_all_by_label("≈ 0").next().is_some(), "shown as ≈ 0");
    for v in tiny {
        let digits = svme_lab::app::style::format_value(v);
        assert!(h.query_all_by_label(&digits).next().is_none(), "{digits} is not shown");
    }
}
