//! A legend strip above a view's plots: it never covers data. Each entry shows its line
//! pattern and marker in its colour; an estimator's entry hides or shows its curves.

use egui::{Color32, Ui};
use egui_plot::{LineStyle, MarkerShape};

use crate::app::i18n::t;
use crate::app::style;
use crate::estimate::EstimatorKind;

/// What an entry's sample looks like.
#[derive(Clone, Copy, Debug)]
pub enum Sample {
    /// A line of a pattern, with an optional marker on it.
    Line(LineStyle, Option<MarkerShape>),
    /// A marker alone.
    Marker(MarkerShape),
    /// A shaded band.
    Band,
}

/// One entry of a legend strip.
pub struct Entry {
    /// Its name, in the current language.
    pub name: String,
    /// Its colour.
    pub colour: Color32,
    /// Its sample.
    pub sample: Sample,
    /// The estimator a click hides or shows, if it is one.
    pub toggles: Option<EstimatorKind>,
}

impl Entry {
    /// An entry that does not toggle.
    pub fn key(name: &str, colour: Color32, sample: Sample) -> Self {
        Self { name: t(name).to_owned(), colour, sample, toggles: None }
    }

    /// An estimator's entry: its colour, a solid line with its marker; a click toggles it.
    pub fn estimator(kind: EstimatorKind) -> Self {
        Self {
            name: t(style::short(kind)).to_owned(),
            colour: style::colour(kind),
            sample: Sample::Line(LineStyle::Solid, Some(style::marker(kind))),
            toggles: Some(kind),
        }
    }
}

/// Draws the strip; a click on an estimator's entry adds it to or removes it from `hidden`.
pub fn strip(ui: &mut Ui, entries: &[Entry], hidden: &mut Vec<EstimatorKind>) {
    ui.horizontal_wrapped(|ui| {
        for e in entries {
            // A sample and its name stay together when the strip wraps: the entry asks for
            // its whole width, so the row breaks before it, not inside it.
            let size = entry_size(ui, e);
            ui.allocate_ui_with_layout(size, egui::Layout::left_to_right(egui::Align::Center), |ui| {
                entry_ui(ui, e, hidden);
            });
            ui.add_space(6.0);
        }
    });
}

/// The room an entry takes: its sample, the spacing, its name with a button's padding.
fn entry_size(ui: &Ui, e: &Entry) -> egui::Vec2 {
    let sample_w = match e.sample {
        Sample::Line(..) => 30.0,
        Sample::Marker(_) => 14.0,
        Sample::Band => 22.0,
    };
    let font = egui::TextStyle::Button.resolve(ui.style());
    let text_w = ui.fonts_mut(|f| f.layout_no_wrap(e.name.clone(), font, Color32::WHITE).size().x);
    let spacing = ui.spacing();
    egui::vec2(
        sample_w + spacing.item_spacing.x + text_w + 2.0 * spacing.button_padding.x + 2.0,
        spacing.interact_size.y,
    )
}

/// One entry: its sample and its name (a toggle for an estimator).
fn entry_ui(ui: &mut Ui, e: &Entry, hidden: &mut Vec<EstimatorKind>) {
    let off = e.toggles.is_some_and(|k| hidden.contains(&k));
    let colour = if off { e.colour.gamma_multiply(0.3) } else { e.colour };
    sample_ui(ui, e.sample, colour);
    let text = if off { egui::RichText::new(&e.name).strikethrough().weak() } else { egui::RichText::new(&e.name) };
    let Some(kind) = e.toggles else {
        ui.label(text);
        return;
    };
    let clicked = ui
        .selectable_label(false, text)
        .on_hover_text(t("Click to hide or show this estimator's curves in every plot"))
        .clicked();
    if clicked && off {
        hidden.retain(|k| *k != kind);
    } else if clicked {
        hidden.push(kind);
    }
}

/// The sample of an entry: 30 × 14 points.
fn sample_ui(ui: &mut Ui, sample: Sample, colour: Color32) {
    match sample {
        Sample::Line(pattern, marker) => {
            let rect = style::pattern_sample(ui, pattern, colour);
            if let Some(m) = marker {
                style::paint_marker(ui.painter(), rect.center(), m, 4.5, colour);
            }
        }
        Sample::Marker(m) => {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
            style::paint_marker(ui.painter(), rect.center(), m, 4.5, colour);
        }
        Sample::Band => {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(22.0, 12.0), egui::Sense::hover());
            ui.painter().rect_filled(rect, 2.0, colour.gamma_multiply(0.3));
        }
    }
}
