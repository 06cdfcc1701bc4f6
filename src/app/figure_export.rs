//! "Save figure": the controls (which plot, SVG or PNG, the size) and the saving itself:
//! a file in the export folder on the desktop, a download in the browser.

use egui::Ui;

use super::SvmeApp;
use super::figures::{self, FigureProblem, Sources};
use super::i18n::t;
use super::messages::{Arg, Message};
use super::param::number_ui;
use super::settings::{FigureFormat, PlotKey};
use super::style;
use super::views::{Action, Changes};
use crate::model::ranges;

/// The figure controls of the Files section.
pub(super) fn figure_ui(ui: &mut Ui, out: &mut Changes) {
    // Folded: the side panel stays short enough for a projector's 720 rows.
    egui::CollapsingHeader::new(t("Figure of one plot")).default_open(false).show(ui, |ui| figure_controls(ui, out));
}

fn figure_controls(ui: &mut Ui, out: &mut Changes) {
    let plot = out.settings.figure_plot();
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(t("Plot"));
        egui::ComboBox::from_id_salt("figure-plot")
            .selected_text(t(plot.label()))
            .show_ui(ui, |ui| {
                for p in PlotKey::of_view(out.settings.view) {
                    if ui.selectable_label(p == plot, t(p.label())).clicked() {
                        out.settings.figure.plot = p;
                    }
                }
            })
            .response
            .labelled_by(label.id);
        let f = &mut out.settings.figure.format;
        ui.radio_value(f, FigureFormat::Svg, "SVG")
            .on_hover_text(t("Vector: sharp at any size, for slides and papers"));
        let png_here = !cfg!(target_arch = "wasm32");
        ui.add_enabled_ui(png_here, |ui| {
            ui.radio_value(f, FigureFormat::Png, "PNG")
                .on_hover_text(t("Pixels, at the size below"))
                .on_disabled_hover_text(t(
                    "The browser saves SVG; PNG figures come from the desktop app or svme-lab figure",
                ));
        });
    });
    let fig = &mut out.settings.figure;
    for (range, label, value) in [
        (&ranges::FIGURE_WIDTH_PX, t("Figure width (px)"), &mut fig.width_px),
        (&ranges::FIGURE_HEIGHT_PX, t("Figure height (px)"), &mut fig.height_px),
    ] {
        let mut v = f64::from(*value);
        if number_ui(ui, range, label, t("The figure's size; the text scales with it"), &mut v) {
            // The range admits whole numbers from 16 to 16,384 only.
            *value = v as u32;
        }
    }
    let label = if cfg!(target_arch = "wasm32") { t("Download figure") } else { t("Save figure") };
    if ui
        .button(label)
        .on_hover_text(t(
            "The plot as the screen shows it (zoom included), with its title, axis titles, units and legend, on white",
        ))
        .clicked()
    {
        out.push(Action::SaveFigure);
    }
}

impl SvmeApp {
    /// Draws the chosen plot as a figure and saves it (desktop) or downloads it (browser).
    pub(super) fn save_figure(&mut self, ctx: &egui::Context) {
        let plot = self.settings.figure_plot();
        let how = self.settings.figure;
        let made = self.figure_bytes(plot, style::shown_bounds(ctx, plot));
        let name = figures::file_name(plot, how.format);
        let msg = match made.and_then(|bytes| deliver(&self.settings.export_dir, &name, how.format, &bytes)) {
            Ok(place) => Message::new("Saved {path}", vec![("path", Arg::Plain(place))]),
            Err(FigureProblem::NoData) => Message::error(
                "No figure: the {plot} plot has nothing to draw yet",
                vec![("plot", Arg::Key(plot.label()))],
            ),
            Err(FigureProblem::TooLarge) => Message::error(
                "No figure: a PNG is at most {n} megapixels in the app (use SVG, or the command line's figure)",
                vec![("n", Arg::Plain((figures::MAX_PNG_PIXELS / 1_000_000).to_string()))],
            ),
            Err(FigureProblem::NoPngHere) => Message::error(
                "The browser saves SVG; PNG figures come from the desktop app or svme-lab figure",
                vec![],
            ),
            Err(FigureProblem::Failed(e)) => Message::error("Figure failed: {e}", vec![("e", Arg::Plain(e))]),
        };
        self.messages.push(msg);
    }

    /// The figure of `plot` as the file's bytes.
    pub fn figure_bytes(&self, plot: PlotKey, bounds: Option<[f64; 4]>) -> Result<Vec<u8>, FigureProblem> {
        let src = Sources {
            settings: &self.settings,
            results: &self.results,
            tracks: &self.tracks,
            errors: &self.errors,
            sweep: &self.sweep,
            plan: &self.plan,
            paper: &self.paper,
            budget: &self.budget,
        };
        let fig = figures::figure_of(plot, &src, bounds)?;
        figures::encode(&fig, self.settings.figure)
    }
}

/// Writes the file into the export folder; returns its path.
#[cfg(not(target_arch = "wasm32"))]
fn deliver(dir: &str, name: &str, _format: FigureFormat, bytes: &[u8]) -> Result<String, FigureProblem> {
    let dir = std::path::PathBuf::from(dir);
    let path = dir.join(name);
    std::fs::create_dir_all(&dir)
        .and_then(|()| std::fs::write(&path, bytes))
        .map_err(|e| FigureProblem::Failed(format!("{}: {e}", path.display())))?;
    Ok(path.display().to_string())
}

/// Hands the file to the browser as a download; returns its name.
#[cfg(target_arch = "wasm32")]
fn deliver(_dir: &str, name: &str, format: FigureFormat, bytes: &[u8]) -> Result<String, FigureProblem> {
    let mime = match format {
        FigureFormat::Svg => "image/svg+xml",
        FigureFormat::Png => "image/png",
    };
    super::web::download(name, mime, bytes).map_err(FigureProblem::Failed)?;
    Ok(name.to_owned())
}
