//! "Save figure" in the app: every plot of every view becomes an SVG that parses, with its
//! title, axis titles with units and legend, whose lines reproduce the values computed
//! independently of the app; PNGs decode at the size asked for; a bad size is refused by
//! name; the plan's figures keep one scale on both axes.
#![cfg(feature = "gui")]

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use roxmltree::{Document, Node};
use svme_lab::analysis::exact::exact_curves;
use svme_lab::app::figures::{self, FigureProblem, Sources};
use svme_lab::app::i18n::{self, Lang};
use svme_lab::app::settings::{FigureFormat, PlotKey, Settings, View};
use svme_lab::app::{SvmeApp, style};
use svme_lab::estimate::EstimatorKind;

fn harness(settings: Settings) -> Harness<'static, SvmeApp> {
    harness_of([1600.0, 1000.0], settings)
}

/// A window of `size` points: tall ones show the whole side panel, Files included.
fn harness_of(size: [f32; 2], settings: Settings) -> Harness<'static, SvmeApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(size[0], size[1]))
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), SvmeApp::new(settings));
    h.run_steps(3);
    h
}

/// Steps until the background work of the view (Monte Carlo, sweep) is done.
fn settle(h: &mut Harness<'static, SvmeApp>) {
    for _ in 0..3000 {
        let app = h.state();
        let sweep_done = app.settings.view != View::Sweep || (app.sweep.result().is_some() && !app.sweep.is_running());
        if sweep_done && app.mc.result.is_some() && !app.mc.is_stale() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
        h.step();
    }
    h.run_steps(2);
}

fn sources(app: &SvmeApp) -> Sources<'_> {
    Sources {
        settings: &app.settings,
        results: &app.results,
        tracks: &app.tracks,
        errors: &app.errors,
        sweep: &app.sweep,
        plan: &app.plan,
        paper: &app.paper,
        budget: &app.budget,
    }
}

fn texts_of(node: Node<'_, '_>) -> String {
    node.descendants().filter(|n| n.is_text()).filter_map(|n| n.text()).collect()
}

fn all_texts(doc: &Document<'_>) -> Vec<String> {
    doc.descendants().filter(|n| n.has_tag_name("text")).map(texts_of).collect()
}

/// The first polyline of the series group titled `name`, as px.
fn first_polyline(doc: &Document<'_>, name: &str) -> Vec<(f64, f64)> {
    let g = doc
        .descendants()
        .find(|g| {
            g.has_tag_name("g")
                && g.attribute("class") == Some("series")
                && g.children().any(|c| c.has_tag_name("title") && c.text() == Some(name))
        })
        .unwrap_or_else(|| panic!("no series {name}"));
    let line = g.children().find(|c| c.has_tag_name("polyline")).expect("a polyline");
    line.attribute("points")
        .expect("points")
        .split(' ')
        .map(|p| {
            let (x, y) = p.split_once(',').expect("x,y");
            (x.parse().expect("x"), y.parse().expect("y"))
        })
        .collect()
}

/// Unfolds the side panel's "Figure of one plot".
fn open_figure_controls(h: &mut Harness<'static, SvmeApp>) {
    h.get_by_label("Figure of one plot").click();
    h.run_steps(3);
}

#[test]
fn every_plot_of_every_view_makes_an_svg_with_its_titles_and_a_png_of_its_size() {
    for view in [View::Tracks, View::Errors, View::Sweep, View::Plan, View::Paper, View::Budget] {
        let mut h = harness(Settings { view, mc_runs: 50, ..Settings::default() });
        settle(&mut h);
        let app = h.state();
        for plot in PlotKey::of_view(view) {
            let fig = figures::figure_of(plot, &sources(app), style::shown_bounds(&h.ctx, plot))
                .unwrap_or_else(|e| panic!("{plot:?}: {e:?}"));
            assert!(!fig.title.is_empty() && !fig.x_label.is_empty() && !fig.y_label.is_empty(), "{plot:?}");
            // A unit in parentheses, or a ratio without one (t / Tn, per unit ΔUmax, NEES).
            let unit = |s: &str| {
                s.contains('(')
                    || s.contains("per unit")
                    || s.contains("NEES")
                    || s.contains("/ Tn")
                    || s == "error source"
            };
            assert!(
                unit(&fig.x_label) && unit(&fig.y_label),
                "{plot:?}: units on both axes: {} | {}",
                fig.x_label,
                fig.y_label
            );
            let svg = fig.to_svg(900, 600);
            let doc = Document::parse(&svg).unwrap_or_else(|e| panic!("{plot:?}: {e}"));
            let texts = all_texts(&doc);
            for want in [&fig.title, &fig.x_label, &fig.y_label] {
                assert!(texts.iter().any(|t| t == want), "{plot:?}: {want} missing");
            }
            assert!(doc.descendants().any(|n| n.attribute("class") == Some("legend")), "{plot:?}: a legend");
            let png = fig.to_png(320, 200).expect("a PNG");
            let decoder = png::Decoder::new(std::io::Cursor::new(png));
            let info = decoder.read_info().expect("the PNG decodes");
            assert_eq!((info.info().width, info.info().height), (320, 200), "{plot:?}");
        }
    }
}

#[test]
fn the_velocity_figure_reproduces_the_exact_total_rms_within_the_drawing_resolution() {
    let settings = Settings {
        mc_runs: 0,
        enabled: svme_lab::estimate::EstimatorSet::of(&[EstimatorKind::Recursive]),
        ..Settings::default()
    };
    let h = harness(settings);
    let app = h.state();
    let fig = figures::figure_of(PlotKey::Velocity, &sources(app), None).expect("a figure");
    let (w, h_px) = (1000, 700);
    let layout = fig.layout(w, h_px);
    let doc_text = fig.to_svg(w, h_px);
    let doc = Document::parse(&doc_text).expect("parses");
    // Independently: the exact curves of the scenario, total RMS velocity error per sample.
    let exact = exact_curves(&app.settings.scenario, EstimatorKind::Recursive);
    let per_px_y = (layout.y_range[1] - layout.y_range[0]) / (layout.plot_px[3] - layout.plot_px[1]);
    let per_px_x = (layout.x_range[1] - layout.x_range[0]) / (layout.plot_px[2] - layout.plot_px[0]);
    let line = first_polyline(&doc, "recursive");
    assert!(line.len() > 50, "{} vertices", line.len());
    let mut checked = 0;
    for (px, py) in line {
        let (t, v) = layout.from_px(px, py);
        let p = exact.points.iter().min_by(|a, b| (a.t_s - t).abs().total_cmp(&(b.t_s - t).abs())).expect("points");
        assert!((p.t_s - t).abs() <= 0.006 * per_px_x + 1e-12, "t {t} vs sample {}", p.t_s);
        let want = (p.svme_psin.p22 + p.noise_psin.p22).sqrt();
        assert!((v - want).abs() <= 0.006 * per_px_y + 1e-12, "at t = {t}: {v} vs exact {want}");
        checked += 1;
    }
    assert!(checked > 50);
}

#[test]
fn the_figure_shows_the_range_the_screen_shows() {
    let h = harness(Settings { mc_runs: 0, ..Settings::default() });
    let mem = egui_plot::PlotMemory::load(&h.ctx, style::plot_id_of("errors-vel")).expect("drawn");
    let b = mem.bounds();
    let fig =
        figures::figure_of(PlotKey::Velocity, &sources(h.state()), style::shown_bounds(&h.ctx, PlotKey::Velocity))
            .expect("a figure");
    assert_eq!(fig.bounds, Some([b.min()[0], b.max()[0], b.min()[1], b.max()[1]]));
    // A plot not on the screen (another view's) fits its data.
    assert_eq!(style::shown_bounds(&h.ctx, PlotKey::Sweep), None);
}

#[test]
fn the_plan_figures_keep_one_scale_on_both_axes() {
    let h = harness(Settings { view: View::Plan, ..Settings::default() });
    for plot in [PlotKey::Plan, PlotKey::PlanZoom] {
        let fig = figures::figure_of(plot, &sources(h.state()), None).expect("a figure");
        for (w, hh) in [(1200, 800), (600, 900)] {
            let l = fig.layout(w, hh);
            let sx = (l.x_range[1] - l.x_range[0]) / (l.plot_px[2] - l.plot_px[0]);
            let sy = (l.y_range[1] - l.y_range[0]) / (l.plot_px[3] - l.plot_px[1]);
            assert!((sx / sy - 1.0).abs() < 1e-9, "{plot:?} at {w}×{hh}: {sx} vs {sy} units per px");
        }
    }
}

#[test]
fn the_sweep_figure_has_a_cell_per_grid_point_in_the_maps_colours() {
    let mut h = harness(Settings { view: View::Sweep, mc_runs: 0, ..Settings::default() });
    settle(&mut h);
    let app = h.state();
    let r = app.sweep.result().expect("a sweep");
    let fig = figures::figure_of(PlotKey::Sweep, &sources(app), None).expect("a figure");
    let cells = fig
        .series
        .iter()
        .find_map(|s| match &s.kind {
            svme_lab::figure::SeriesKind::Cells { x_edges, y_edges, colours } if !x_edges.is_empty() => {
                Some((x_edges.clone(), y_edges.clone(), colours.len()))
            }
            _ => None,
        })
        .expect("cells");
    assert_eq!((cells.0.len(), cells.1.len(), cells.2), (r.xs.len() + 1, r.ys.len() + 1, r.xs.len() * r.ys.len()));
    // Each grid value lies inside its cell (log axes: edges are geometric means of neighbours).
    for (i, &x) in r.xs.iter().enumerate() {
        assert!(cells.0[i] < x && x < cells.0[i + 1], "x {x} in [{}, {}]", cells.0[i], cells.0[i + 1]);
    }
    let svg = fig.to_svg(800, 600);
    let doc = Document::parse(&svg).expect("parses");
    let rects = doc.descendants().filter(|n| n.has_tag_name("rect")).count();
    assert!(rects >= r.xs.len() * r.ys.len(), "{rects} rects");
}

#[test]
fn every_figure_text_is_translated() {
    for view in [View::Tracks, View::Errors, View::Sweep, View::Plan, View::Paper, View::Budget] {
        let mut h = harness(Settings { view, lang: Lang::Uk, mc_runs: 50, ..Settings::default() });
        settle(&mut h);
        let _ = i18n::take_missing();
        i18n::set_lang(Lang::Uk);
        for plot in PlotKey::of_view(view) {
            figures::figure_of(plot, &sources(h.state()), None).expect("a figure");
        }
        let missing = i18n::take_missing();
        assert!(missing.is_empty(), "untranslated in the {view:?} figures: {missing:?}");
    }
}

#[test]
fn a_figure_size_outside_its_range_is_refused_by_name_and_changes_nothing() {
    let mut h = harness_of([1600.0, 2400.0], Settings::default());
    open_figure_controls(&mut h);
    h.get_by_role_and_label(Role::TextInput, "Figure width (px)").focus();
    h.run_steps(1);
    h.get_by_role_and_label(Role::TextInput, "Figure width (px)").set_text_value_accesskit("20000");
    h.run_steps(1);
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
    assert_eq!(h.state().settings.figure.width_px, 1200, "the width keeps its value");
    assert!(h.query_by_label_contains("must be a whole number between 16 and 16,384 px").is_some());
    // A stored size outside the range is refused the same way.
    let mut s = Settings::default();
    s.figure.height_px = 0;
    let e = Settings::from_json(&s.to_json()).expect_err("refused");
    assert!(e.contains("figure.height_px") && e.contains("16,384"), "{e}");
}

#[test]
fn a_huge_png_is_refused_with_a_reason_and_svg_still_works() {
    let mut s = Settings::default();
    s.figure.format = FigureFormat::Png;
    s.figure.width_px = 16_384;
    s.figure.height_px = 16_384;
    let mut h = harness(s);
    assert_eq!(h.state().figure_bytes(PlotKey::Velocity, None), Err(FigureProblem::TooLarge));
    h.state_mut().settings.figure.format = FigureFormat::Svg;
    let svg = h.state().figure_bytes(PlotKey::Velocity, None).expect("an SVG");
    Document::parse(std::str::from_utf8(&svg).expect("UTF-8")).expect("parses");
}

#[test]
fn save_figure_writes_the_file_into_the_export_folder() {
    let dir = std::env::temp_dir().join(format!("svme-figure-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let s = Settings { export_dir: dir.display().to_string(), ..Settings::default() };
    let mut h = harness_of([1600.0, 2400.0], s);
    open_figure_controls(&mut h);
    h.get_by_label("Save figure").click();
    h.run_steps(3);
    let path = dir.join("svme-velocity.svg");
    let text = std::fs::read_to_string(&path).expect("written");
    Document::parse(&text).expect("parses");
    assert!(h.query_by_label_contains("svme-velocity.svg").is_some(), "the status bar says where");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_sweep_of_tn_over_several_sources_says_which_source_it_moves() {
    use svme_lab::model::source::{Source, SourceModel};
    let mut st = Settings { view: View::Sweep, mc_runs: 0, ..Settings::default() };
    st.scenario.set_sources(vec![
        Source::new("alignment", SourceModel::Sine, 60.0, 1.0),
        Source::new("drift", SourceModel::Linear, 60.0, 0.5),
    ]);
    st.sweep.study.x.n = 6;
    st.sweep.study.y.n = 5;
    let mut h = harness(st);
    settle(&mut h);
    let fig = figures::figure_of(PlotKey::Sweep, &sources(h.state()), None).expect("a figure");
    assert!(fig.x_label.contains("of source 1 “alignment”"), "{}", fig.x_label);
    assert!(!fig.y_label.contains("source"), "the rate is the scenario's: {}", fig.y_label);
    // What the axis moves: the first source's Tn, the second's stays.
    let r = h.state().sweep.result().expect("a sweep");
    let s = r.spec.scenario_at(r.xs[2], r.ys[0]);
    assert_eq!(s.sources()[0].tn_s, r.xs[2]);
    assert_eq!(s.sources()[1].tn_s, 60.0);
}
