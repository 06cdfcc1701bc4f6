//! A scenario parameter's control: a slider over its practical span and a typed field that
//! takes any value of its valid range (from [`crate::model::ranges`]).
//!
//! Nothing is clamped silently: a value from a link or a file outside the slider's span
//! stays as it is; a typed value outside the valid range is refused, the field turns red,
//! keeps the text and says which range is valid, and the parameter keeps its last value.

use egui::{Slider, SliderClamping, TextEdit, Ui};

use super::i18n::{fill, t};
use super::style;
use crate::model::ranges::{ParamRange, quote};

/// Width of a parameter's name, so that the sliders line up.
const LABEL_W: f32 = 128.0;

/// Whether parameter names go above their sliders this frame ([`set_stacked`]).
fn stacked(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp::<bool>(stacked_id())).unwrap_or(false)
}

/// Puts parameter names above their sliders (a phone's drawer) or beside them (the side panel).
pub fn set_stacked(ctx: &egui::Context, on: bool) {
    ctx.data_mut(|d| d.insert_temp(stacked_id(), on));
}

fn stacked_id() -> egui::Id {
    egui::Id::unique("svme-param-names-above")
}

/// Dragging with Shift moves the value this much slower.
const FINE: f64 = 0.1;

/// The typed field's text while the user edits it, and a refusal.
#[derive(Clone, Debug, Default)]
struct FieldEdit {
    text: String,
    /// The value the text was last made from.
    shown: Option<f64>,
    /// Why the typed text was refused (in English; worded when drawn).
    refused: Option<String>,
}

/// The slider coordinate of a value (log₁₀ for a logarithmic slider).
fn coord(range: &ParamRange, v: f64) -> f64 {
    if range.log { v.max(smallest_positive(range)).log10() } else { v }
}

fn from_coord(range: &ParamRange, u: f64) -> f64 {
    if range.log { 10f64.powf(u) } else { u }
}

/// The smallest positive value a logarithmic slider that starts at 0 reaches.
fn smallest_positive(range: &ParamRange) -> f64 {
    if range.slider[0] > 0.0 { range.slider[0] } else { range.slider[1] * 1e-5 }
}

/// Draws a parameter's slider and typed field; `value` changes only to a valid value.
/// Returns whether it changed.
pub fn number_ui(ui: &mut Ui, range: &ParamRange, label: &str, hint: &str, value: &mut f64) -> bool {
    owned_number_ui(ui, range, None, label, hint, value)
}

/// [`number_ui`] of a parameter of one error source: a refusal names the source
/// (`owner`, its name).
pub fn source_number_ui(
    ui: &mut Ui,
    range: &ParamRange,
    owner: &str,
    label: &str,
    hint: &str,
    value: &mut f64,
) -> bool {
    owned_number_ui(ui, range, Some(owner), label, hint, value)
}

fn owned_number_ui(
    ui: &mut Ui,
    range: &ParamRange,
    owner: Option<&str>,
    label: &str,
    hint: &str,
    value: &mut f64,
) -> bool {
    let before = *value;
    // One id for the typed field's state, made here: the row's inner `Ui` has its own scope.
    let id = ui.scope_id().with(("param", range.field));
    // A phone's drawer puts the name above its slider: every slider then starts at the
    // same x, whatever the name's length in either language.
    let above = stacked(ui.ctx()).then(|| {
        // Room above the name: it belongs to the slider under it, not to the row above.
        ui.add_space(6.0);
        ui.label(label)
    });
    ui.horizontal(|ui| {
        let field_w = 78.0;
        // One label names both the slider and the typed field (for AccessKit too).
        let name = match &above {
            Some(name) => name.clone(),
            None => {
                ui.allocate_ui_with_layout(
                    egui::vec2(LABEL_W, 18.0),
                    egui::Layout::left_to_right(egui::Align::Center),
                    |ui| ui.label(label),
                )
                .inner
            }
        };
        ui.spacing_mut().slider_width = (ui.available_width() - field_w - 16.0).clamp(60.0, 260.0);
        let mut v = *value;
        let mut slider = Slider::new(&mut v, range.slider_span())
            .logarithmic(range.log)
            .clamping(SliderClamping::Never)
            .show_value(false);
        if range.log && range.slider[0] <= 0.0 {
            slider = slider.smallest_positive(smallest_positive(range));
        }
        if range.integer {
            slider = slider.integer();
        }
        let r = ui.add(slider).labelled_by(name.id).on_hover_text(fill(
            "{hint}\nValid: {range}. Type any value in the field; drag with Shift for fine steps.",
            &[("hint", &hint), ("range", &t(range.text))],
        ));
        if r.dragged() && ui.input(|i| i.modifiers.shift) {
            // Fine steps: the pointer's motion, not its position, at a tenth of the pace.
            let [a, b] = [coord(range, range.slider[0]), coord(range, range.slider[1])];
            let du = f64::from(r.drag_delta().x) / f64::from(r.rect.width().max(1.0)) * (b - a) * FINE;
            v = from_coord(range, coord(range, *value) + du);
        }
        if v != *value {
            if range.integer {
                v = v.round();
            }
            if range.contains(v) {
                *value = v;
            }
        }
        typed_field_ui(ui, id, range, (owner, label), name.id, field_w, value);
    });
    if let Some(why) = ui.data(|d| d.get_temp::<FieldEdit>(id)).and_then(|e| e.refused) {
        ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {why}"));
    }
    *value != before
}

/// The typed field of [`number_ui`].
fn typed_field_ui(
    ui: &mut Ui,
    id: egui::Id,
    range: &ParamRange,
    (owner, label): (Option<&str>, &str),
    label_id: egui::Id,
    width: f32,
    value: &mut f64,
) {
    let mut edit: FieldEdit = ui.data(|d| d.get_temp(id)).unwrap_or_default();
    let text_id = id.with("text");
    let focused = ui.memory(|m| m.has_focus(text_id));
    if !focused && edit.shown != Some(*value) {
        // The value changed elsewhere (slider, preset, link): show it, drop a refusal.
        edit.text = style::format_value(*value);
        edit.shown = Some(*value);
        edit.refused = None;
    }
    let mut te = TextEdit::singleline(&mut edit.text).id(text_id).desired_width(width);
    if edit.refused.is_some() {
        te = te.background_color(ui.visuals().error_fg_color.gamma_multiply(0.35));
    }
    let r = ui
        .add(te)
        .labelled_by(label_id)
        .on_hover_text(fill("{label}: type a value ({range})", &[("label", &label), ("range", &t(range.text))]));
    if r.lost_focus() {
        let text = edit.text.trim().replace(',', ".");
        match text.parse::<f64>() {
            Ok(x) if range.contains(x) => {
                *value = x;
                edit.shown = Some(x);
                edit.text = style::format_value(x);
                edit.refused = None;
            }
            _ => {
                let why = fill(
                    "{label} = '{value}': {range}",
                    &[("label", &label), ("value", &quote(&edit.text)), ("range", &t(range.text))],
                );
                edit.refused = Some(match owner {
                    Some(name) => fill("source “{name}”: {why}", &[("name", &quote(name)), ("why", &why)]),
                    None => why,
                });
            }
        }
    }
    ui.data_mut(|d| d.insert_temp(id, edit));
}

/// [`number_ui`] for a whole-number parameter.
pub fn whole_ui(ui: &mut Ui, range: &ParamRange, label: &str, hint: &str, value: &mut usize) -> bool {
    let mut v = *value as f64;
    let changed = number_ui(ui, range, label, hint, &mut v);
    if changed {
        *value = v as usize;
    }
    changed
}
