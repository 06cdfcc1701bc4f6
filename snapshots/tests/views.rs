//! Rendered snapshots of every view (and the Paper view's Fig. 3 page) at 1280×720 and
//! 1920×1080, in English and Ukrainian:
//! the app as eframe starts it (its own fonts, default settings but the view and the
//! language, dark theme, 1 point = 1 pixel), rendered with wgpu and compared with
//! `tests/snapshots/{view}_{width}x{height}_{lang}.png` at the repository's root.
//!
//! `UPDATE_SNAPSHOTS=1 cargo test -p svme-lab-snapshots` rewrites the pictures that
//! differ (`UPDATE_SNAPSHOTS=force`: all of them). A failing comparison leaves
//! `{name}.new.png` and `{name}.diff.png` beside the snapshot.
//!
//! Determinism: the pictures are taken once the app has no background work (Monte Carlo,
//! sweep, recompute, budget), its plots have fitted their data, and two renders some frames apart agree. The
//! only text that depends on the machine, the timings ("computed in … ms · frame … ms" in
//! the status bar, "… grid points in … ms" in the sweep view), is masked (magenta) together
//! with what follows it on its row, which shifts with the timings' digit count.

use std::time::Duration;

use egui::accesskit::Role;
use egui_kittest::kittest::{By, Queryable as _};
use egui_kittest::{Harness, SnapshotOptions};
use svme_lab::app::SvmeApp;
use svme_lab::app::i18n::{self, Lang};
use svme_lab::app::results::McStatus;
use svme_lab::app::settings::{PaperPage, Settings, View};

/// The window sizes of the issue: a projector and a full-HD screen.
const SIZES: [(u32, u32); 2] = [(1280, 720), (1920, 1080)];

/// Most frames to wait for the background work (10 ms of wall time between frames).
const MAX_BUSY_FRAMES: usize = 6000;

/// Frames after the background work ends, for plots to fit and the layout to settle.
const SETTLE_FRAMES: usize = 6;

/// Most attempts at two equal renders.
const MAX_RENDER_ATTEMPTS: usize = 6;

/// Templates of the labels that show timings: masked, with the rest of their row.
const TIMING_TEMPLATES: [&str; 2] =
    ["computed in {compute} ms · frame {frame} ms", "{nx} × {ny} grid points in {ms} ms"];

/// The tolerance of the comparison.
///
/// A pixel fails when its weighted squared YIQ distance to the snapshot's exceeds 0.6
/// (kittest's default; antialiasing and rasteriser rounding differences between software
/// and hardware renderers stay below it). Up to [`MAX_FAILED_PIXELS`] failing pixels are
/// allowed: a few glyph edges moved by a rounding difference. Three renders on one machine
/// were identical to the byte. Erasing parts of `errors_1280x720_en` gave 214 failing
/// pixels for the tick label "20", 126 for "0", 132 for one legend word and 12 for a part of
/// the one-letter axis unit "u": a missing label or curve fails.
fn options() -> SnapshotOptions {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/snapshots");
    SnapshotOptions::new().threshold(0.6).max_failed_pixels(MAX_FAILED_PIXELS).output_path(root)
}

/// See [`options`].
const MAX_FAILED_PIXELS: usize = 10;

/// The app as eframe builds it: from saved settings (JSON) and with its own fonts.
fn harness(settings: &Settings, (width, height): (u32, u32)) -> Harness<'static, SvmeApp> {
    Harness::builder()
        .with_size(egui::vec2(width as f32, height as f32))
        .with_pixels_per_point(1.0)
        .with_render_cursor(false)
        .with_context_setup(svme_lab::app::fonts::install)
        .wgpu()
        .build_ui_state(|ui, app: &mut SvmeApp| app.ui_root(ui), SvmeApp::from_saved(Some(settings.to_json())))
}

/// Is the app computing something that will change the picture?
fn busy(app: &SvmeApp) -> bool {
    app.mc.status == McStatus::Updating || app.sweep.is_running() || app.is_recomputing() || app.budget.is_updating()
}

/// Does `label` read as `template` with its holes (`{name}`) filled in?
fn fills(template: &str, label: &str) -> bool {
    let mut rest = label;
    let mut first = true;
    for (i, piece) in template.split('{').enumerate() {
        let literal = if i == 0 { piece } else { piece.split_once('}').map_or(piece, |(_, lit)| lit) };
        if literal.is_empty() {
            first = false;
            continue;
        }
        match rest.find(literal) {
            Some(at) if !first || at == 0 => rest = &rest[at + literal.len()..],
            _ => return false,
        }
        first = false;
    }
    true
}

/// Masks the timing labels and the rest of their rows, then renders.
fn masked_render(h: &mut Harness<'static, SvmeApp>) -> image::RgbaImage {
    let right = h.ctx.content_rect().right();
    let mut rects = Vec::new();
    for template in TIMING_TEMPLATES {
        // The app set this thread's language in its last frame.
        let template = i18n::t(template).to_owned();
        let by = By::new().role(Role::Label).predicate(move |n| n.value().is_some_and(|v| fills(&template, &v)));
        for node in h.query_all(by) {
            let r = node.rect();
            rects.push(egui::Rect::from_min_max(r.min, egui::pos2(right, r.max.y)));
        }
    }
    assert!(!rects.is_empty(), "the status bar's timings were found");
    for r in rects {
        h.mask(r);
    }
    h.render().expect("wgpu renders (lavapipe: apt-get install mesa-vulkan-drivers)")
}

/// Steps until the background work is done and the picture stops changing.
fn settle(h: &mut Harness<'static, SvmeApp>) -> image::RgbaImage {
    h.run_steps(3);
    for _ in 0..MAX_BUSY_FRAMES {
        if !busy(h.state()) {
            break;
        }
        std::thread::sleep(Duration::from_millis(10));
        h.step();
    }
    assert!(!busy(h.state()), "the background work finished");
    h.run_steps(SETTLE_FRAMES);
    let mut last = masked_render(h);
    for _ in 0..MAX_RENDER_ATTEMPTS {
        h.run_steps(2);
        let now = masked_render(h);
        if now == last {
            return now;
        }
        last = now;
    }
    panic!("the picture keeps changing");
}

/// Snapshots of the default settings but `settings`' view and page: both sizes, both
/// languages, named `{stem}_{width}x{height}_{lang}`.
fn snapshots_of(stem: &str, settings: Settings) {
    let mut failures = Vec::new();
    for size in SIZES {
        for lang in Lang::ALL {
            let mut h = harness(&Settings { lang, ..settings.clone() }, size);
            let image = settle(&mut h);
            let name = format!("{stem}_{}x{}_{}", size.0, size.1, lang.code());
            if let Err(e) = egui_kittest::try_image_snapshot_options(&image, name, &options()) {
                failures.push(e.to_string());
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn view(view: View) -> Settings {
    Settings { view, ..Settings::default() }
}

#[test]
fn tracks() {
    snapshots_of("tracks", view(View::Tracks));
}

#[test]
fn errors() {
    snapshots_of("errors", view(View::Errors));
}

#[test]
fn sweep() {
    snapshots_of("sweep", view(View::Sweep));
}

#[test]
fn plan() {
    snapshots_of("plan", view(View::Plan));
}

/// The Paper view opens on its equations; Fig. 3, the plot a lecture shows, is a page of it.
#[test]
fn paper() {
    snapshots_of("paper", view(View::Paper));
    snapshots_of("paper-fig3", Settings { paper_page: PaperPage::Figure, ..view(View::Paper) });
}

#[test]
fn templates_match_their_filled_labels() {
    assert!(fills("computed in {compute} ms · frame {frame} ms", "computed in 1.25 ms · frame 13.0 ms"));
    assert!(fills("сітка {nx} × {ny} за {ms} мс", "сітка 40 × 30 за 812 мс"));
    assert!(!fills("computed in {compute} ms · frame {frame} ms", "Monte Carlo: 200 runs"));
    assert!(!fills("{nx} × {ny} grid points in {ms} ms", "3 × 4 grid points"));
}
