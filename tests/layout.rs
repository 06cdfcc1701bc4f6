//! Layouts, tried as a lecturer and a phone user would: the presentation mode fills the
//! window with one plot at a large UI scale, a zoomed window reflows, a phone screen gets
//! a drawer and one plot at a time, an embed shows only its plot.
#![cfg(feature = "gui")]

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use svme_lab::app::layout::Mode;
use svme_lab::app::settings::{PaperPage, PlotKey, Settings, View};
use svme_lab::app::{SvmeApp, style};

fn harness(size: [f32; 2], settings: Settings) -> Harness<'static, SvmeApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(size[0], size[1]))
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), SvmeApp::new(settings));
    h.run_steps(3);
    h
}

/// The plot's id name (as `style::Fit::apply` is given it) of each plot key.
fn plot_name(p: PlotKey) -> &'static str {
    match p {
        PlotKey::Tracks => "tracks",
        PlotKey::TrackErrors => "track-errors",
        PlotKey::Position => "errors-posn",
        PlotKey::Velocity => "errors-vel",
        PlotKey::Position0 => "errors-pos0",
        PlotKey::Cross => "errors-cross",
        PlotKey::Nees => "nees",
        PlotKey::Sweep => "sweep-map",
        PlotKey::Plan => "plan-overview",
        PlotKey::PlanZoom => "plan-zoom",
        PlotKey::Fig3 => "fig3",
        PlotKey::BudgetPosition => "budget-position",
        PlotKey::BudgetVelocity => "budget-velocity",
    }
}

/// The frame (data area) of a plot drawn in the last frame, in points; `None` if it was not drawn.
fn drawn_frame(h: &mut Harness<'static, SvmeApp>, p: PlotKey) -> Option<egui::Rect> {
    // Forget every plot, draw one frame: the plots in memory are this frame's.
    h.ctx.data_mut(|d| d.clear());
    h.run_steps(1);
    egui_plot::PlotMemory::load(&h.ctx, style::plot_id_of(plot_name(p))).map(|m| *m.transform().frame())
}

/// Steps until the sweep has a map (it runs on background threads).
fn wait_for_sweep(h: &mut Harness<'static, SvmeApp>) {
    for _ in 0..2000 {
        if h.state().sweep.result().is_some() && !h.state().sweep.is_running() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
        h.step();
    }
    h.run_steps(2);
}

#[test]
fn the_presentation_fills_a_projector_with_one_plot_at_scales_1_5_and_2() {
    for scale in [1.5f32, 2.0] {
        let mut st = Settings { present_scale: scale, mc_runs: 50, ..Settings::default() };
        st.sweep.study.x.n = 8;
        st.sweep.study.y.n = 6;
        let mut h = harness([1280.0, 720.0], st);
        h.key_press(egui::Key::F5);
        h.run_steps(3);
        assert_eq!(h.state().mode, Mode::Presentation);
        assert_eq!(h.ctx.zoom_factor(), scale, "the UI scale");
        let window = h.ctx.content_rect();
        assert!(window.width() < 1280.0 / scale + 1.0, "the layout reflows in points: {window:?}");
        for p in PlotKey::ALL {
            h.state_mut().settings.view = p.view();
            h.state_mut().settings.plot = p;
            h.state_mut().settings.paper_page = PaperPage::Figure;
            h.run_steps(3);
            if p == PlotKey::Sweep {
                wait_for_sweep(&mut h);
            }
            let frame = drawn_frame(&mut h, p).unwrap_or_else(|| panic!("{p:?} is drawn at {scale}"));
            assert!(
                window.expand(0.5).contains_rect(frame),
                "{p:?} at scale {scale}: the plot {frame:?} is inside the window {window:?}"
            );
            let min_w = if p == PlotKey::Fig3 { 0.4 } else { 0.6 };
            assert!(frame.width() > min_w * window.width(), "{p:?} at {scale} fills the window: {frame:?}");
            assert!(frame.height() > 0.3 * window.height(), "{p:?} at {scale} fills the window: {frame:?}");
        }
        h.key_press(egui::Key::Escape);
        h.run_steps(2);
        assert_eq!(h.state().mode, Mode::Normal);
        assert_eq!(h.ctx.zoom_factor(), 1.0, "Esc leaves and the scale comes back");
    }
}

#[test]
fn the_arrow_keys_step_the_presets_in_the_presentation() {
    let mut h = harness([1280.0, 720.0], Settings::default());
    h.key_press(egui::Key::P);
    h.run_steps(2);
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(2);
    let first = svme_lab::app::PRESETS[0].name;
    assert!(h.state().settings.normalised, "{first}: the first preset is Fig. 3, normalised");
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(2);
    assert_eq!(h.state().settings.view, View::Tracks, "the second preset (linear drift) is in the tracks view");
    // With the tour open, the arrows step it instead.
    h.state_mut().tour.step = Some(0);
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(2);
    assert_eq!(h.state().tour.step, Some(1));
}

#[test]
fn a_zoomed_window_reflows_without_cutting_a_plot() {
    for zoom in [0.75f32, 1.0, 1.5, 2.0] {
        let mut h = harness([1280.0, 720.0], Settings { mc_runs: 0, ..Settings::default() });
        h.ctx.set_zoom_factor(zoom);
        h.run_steps(3);
        let window = h.ctx.content_rect();
        for view in [View::Tracks, View::Errors, View::Plan] {
            h.state_mut().settings.view = view;
            h.run_steps(3);
            let drawn: Vec<(PlotKey, egui::Rect)> =
                PlotKey::of_view(view).into_iter().filter_map(|p| Some((p, drawn_frame(&mut h, p)?))).collect();
            assert!(!drawn.is_empty(), "{view:?} at zoom {zoom} draws a plot");
            for (p, frame) in drawn {
                // Across: inside the window; down: the view scrolls, each plot keeps a readable height.
                assert!(
                    frame.left() >= window.left() - 0.5 && frame.right() <= window.right() + 0.5,
                    "{p:?} at zoom {zoom}: {frame:?} across the window {window:?}"
                );
                assert!(frame.height() >= 100.0, "{p:?} at zoom {zoom} is readable: {frame:?}");
            }
        }
    }
}

#[test]
fn a_phone_screen_gets_a_drawer_and_one_plot_at_a_time() {
    let mut h = harness([390.0, 844.0], Settings { mc_runs: 0, ..Settings::default() });
    let window = h.ctx.content_rect();
    assert!(h.state().layout().single && h.state().layout().drawer);
    assert!(h.query_by_label("☰ Controls").is_some(), "the drawer's button");
    assert!(h.query_all_by_label("Tn (s)").next().is_none(), "the controls are in the closed drawer");
    let frame = drawn_frame(&mut h, PlotKey::Position).expect("one plot is drawn");
    assert!(window.expand(0.5).contains_rect(frame), "the plot {frame:?} fits the phone {window:?}");
    assert!(drawn_frame(&mut h, PlotKey::Velocity).is_none(), "one plot at a time");
    // Most of the screen is the plot: the bar, the options and the legend stay short.
    assert!(frame.height() >= 0.45 * window.height(), "the plot {frame:?} has most of the phone {window:?}");
    // The top bar keeps to one row: its buttons are folded into a menu.
    let (controls, more) = (h.get_by_label("☰ Controls").rect(), h.get_by_label("⋯").rect());
    assert!((controls.center().y - more.center().y).abs() < 4.0, "one row: {controls:?} {more:?}");
    assert!(h.query_by_label_contains("computed in").is_none(), "no timings on a phone");
    // The plot menu shows another plot.
    h.get_by_label("Plot").click();
    h.run_steps(2);
    h.get_by_label("Velocity").click();
    h.run_steps(2);
    assert!(drawn_frame(&mut h, PlotKey::Velocity).is_some());
    // Nothing wider than the screen.
    use egui::accesskit::Role;
    for role in [Role::Button, Role::CheckBox, Role::Slider, Role::TextInput, Role::Label, Role::ComboBox] {
        for node in h.root().query_all(egui_kittest::kittest::by().role(role)) {
            let r = node.rect();
            assert!(r.right() <= window.right() + 1.0, "a {role:?} at {r:?} runs off the phone");
        }
    }
    // The drawer opens by a tap, with the controls at finger size.
    h.get_by_label("☰ Controls").click();
    h.run_steps(2);
    assert!(h.query_all_by_label("Tn (s)").next().is_some(), "the drawer shows the controls");
    let button = h.get_by_label("Reset to defaults").rect();
    assert!(button.height() >= 38.0, "a finger-sized button: {button:?}");
    let tn = h.get_by_label("= Tn").rect();
    assert!(tn.height() >= 38.0, "a finger-sized '= Tn': {tn:?}");
    // Every slider starts at the same x (the names sit above them).
    let lefts: Vec<f32> =
        h.root().query_all(egui_kittest::kittest::by().role(Role::Slider)).map(|n| n.rect().left()).collect();
    assert!(lefts.len() >= 5 && lefts.iter().all(|x| (x - lefts[0]).abs() < 1.0), "slider lefts {lefts:?}");
    h.get_by_label("× Close the controls").click();
    h.run_steps(2);
    assert!(h.query_all_by_label("Tn (s)").next().is_none());
}

#[test]
fn an_embed_shows_only_its_plot() {
    let mut app = SvmeApp::new(Settings { view: View::Errors, plot: PlotKey::Velocity, ..Settings::default() });
    app.mode = Mode::Embed;
    let mut h = Harness::builder()
        .with_size(egui::vec2(640.0, 400.0))
        .with_context_setup(svme_lab::app::fonts::install)
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), app);
    h.run_steps(3);
    let frame = drawn_frame(&mut h, PlotKey::Velocity).expect("the plot of the link");
    assert!(drawn_frame(&mut h, PlotKey::Position).is_none(), "and no other");
    // The legend's rows stay compact (no finger-sized rows): the plot keeps most of the frame.
    assert!(frame.height() >= 0.45 * 400.0, "the plot {frame:?} has most of the 640×400 embed");
    for absent in ["Tn (s)", "⟲ Reset view", "Guided tour", "Position now", "Normalised (Fig. 3)"] {
        assert!(h.query_by_label(absent).is_none(), "no {absent} in an embed");
    }
    assert!(h.query_by_label_contains("recursive").is_some(), "its legend");
}

#[test]
fn the_theme_follows_its_setting() {
    use svme_lab::app::settings::Theme;
    let mut h = harness([1280.0, 720.0], Settings { theme: Theme::Light, ..Settings::default() });
    assert!(!h.ctx.global_style().visuals.dark_mode, "light");
    h.state_mut().settings.theme = Theme::Dark;
    h.run_steps(2);
    assert!(h.ctx.global_style().visuals.dark_mode, "dark");
    let link = svme_lab::app::link::to_fragment(&h.state().settings);
    assert!(link.contains("theme=dark"), "the link carries it: {link}");
}

#[test]
fn the_narrow_and_presentation_layouts_are_translated() {
    use svme_lab::app::i18n::{self, Lang};
    let _ = i18n::take_missing();
    for view in [View::Tracks, View::Errors, View::Sweep, View::Plan, View::Paper, View::Budget] {
        let st = Settings { lang: Lang::Uk, view, mc_runs: 0, ..Settings::default() };
        // A phone, with the drawer closed and open.
        let mut h = harness([390.0, 844.0], st.clone());
        h.get_by_label("☰ Керування").click();
        h.run_steps(2);
        // The presentation on a projector.
        let mut h = harness([1280.0, 720.0], st);
        h.key_press(egui::Key::F5);
        h.run_steps(3);
        assert_eq!(h.state().mode, Mode::Presentation);
    }
    let missing = i18n::take_missing();
    assert!(missing.is_empty(), "no Ukrainian text for:\n{}", missing.into_iter().collect::<Vec<_>>().join("\n"));
}
