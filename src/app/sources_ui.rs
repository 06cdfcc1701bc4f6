//! The side panel's error sources: the list of the scenario's sources, each with its name,
//! model, `Tn`, `σ_am` and whether the bias-augmented filter models it; add and remove.
//!
//! A one-source scenario is the list of one, drawn as the single source's controls always
//! were. Values are checked by the range table as every parameter is ([`super::param`]);
//! a refusal names the source.

use egui::Ui;

use super::controls::model_label;
use super::i18n::{fill, t};
use super::param;
use crate::model::Scenario;
use crate::model::ranges::{self, quote};
use crate::model::source::{self, MAX_SOURCES, Source, SourceModel};

/// The English name of a source model (draw it through `t`).
pub(crate) fn source_model_label(m: SourceModel) -> &'static str {
    match m {
        SourceModel::SinePhase => "Sinusoidal, random phase",
        other => model_label(other.to_svme().0),
    }
}

/// The typed name's text while the user edits it, and a refusal.
#[derive(Clone, Debug, Default)]
struct NameEdit {
    text: String,
    /// The name the text was last made from.
    shown: Option<String>,
    /// Why the typed name was refused (worded).
    refused: Option<String>,
}

/// Draws the sources into the scenario being edited.
pub(super) fn sources_ui(ui: &mut Ui, sc: &mut Scenario) {
    let before = sc.sources();
    let names: Vec<String> = before.iter().map(|s| s.name.clone()).collect();
    let mut list = before.clone();
    let n = list.len();
    let mut remove = None;
    ui.strong(t("Error sources"));
    for (i, src) in list.iter_mut().enumerate() {
        ui.push_id(("source", i), |ui| {
            ui.horizontal(|ui| {
                ui.label(fill("Source {i}", &[("i", &(i + 1))]));
                name_ui(ui, i, src, &names);
                let button = egui::Button::new(t("Remove"));
                if ui.add_enabled(n > 1, button).on_hover_text(t("Remove this error source")).clicked() {
                    remove = Some(i);
                }
            });
            source_ui(ui, i, src, n > 1);
        });
        ui.add_space(4.0);
    }
    if let Some(i) = remove {
        list.remove(i);
    }
    let add = egui::Button::new(t("+ Add error source"));
    let hint = t("Another slowly varying error of the same channel, independent of the others");
    if ui.add_enabled(list.len() < MAX_SOURCES, add).on_hover_text(hint).clicked() {
        let name = (list.len() + 1..).map(|k| format!("source {k}")).find(|c| !list.iter().any(|s| &s.name == c));
        let name = name.unwrap_or_else(|| "source".to_owned());
        list.push(Source::new(name, SourceModel::Constant, sc.tn_s, sc.sigma_am));
    }
    if list != before {
        sc.set_sources(list);
    }
}

/// One source's model, `Tn`, `σ_am` and "modelled"; `named`: refusals name the source.
fn source_ui(ui: &mut Ui, i: usize, src: &mut Source, named: bool) {
    // A fixed id: the label changes with the language (the first keeps the id it always had).
    let id = if i == 0 { egui::IdSalt::new("svme-model") } else { egui::IdSalt::new(("source-model", i)) };
    egui::ComboBox::new(id, t("SVME model"))
        .selected_text(t(source_model_label(src.model)))
        .show_ui(ui, |ui| {
            for m in SourceModel::ALL {
                ui.selectable_value(&mut src.model, m, t(source_model_label(m)));
            }
        })
        .response
        .on_hover_text(t("Shape of the slowly varying error ΔU(t) = ΔUmax·s(t), or a random Gauss–Markov process"));
    let owner = src.name.clone();
    let fields = [
        (
            &ranges::TN_S,
            t("Tn (s)"),
            t("SVME correlation interval Tn (the paper takes it equal to the tracking interval)"),
            &mut src.tn_s,
        ),
        (
            &ranges::SIGMA_AM,
            t("σ_am (u)"),
            t("RMS of the SVME amplitude ΔUmax (u: the unit of the coordinate, e.g. m)"),
            &mut src.sigma_am,
        ),
    ];
    for (range, label, hint, value) in fields {
        if named {
            param::source_number_ui(ui, range, &owner, label, hint, value);
        } else {
            param::number_ui(ui, range, label, hint, value);
        }
    }
    ui.checkbox(&mut src.modelled, t("Modelled by the augmented filter")).on_hover_text(t(
        "The bias-augmented filter estimates this source (the consider filter considers it); off: both ignore it",
    ));
}

/// The source's name: typed, taken when the field loses focus if it is a good name and
/// no other source has it; else refused by name, the text kept.
fn name_ui(ui: &mut Ui, i: usize, src: &mut Source, names: &[String]) {
    let id = ui.scope_id().with("name");
    let mut edit: NameEdit = ui.data(|d| d.get_temp(id)).unwrap_or_default();
    let text_id = id.with("text");
    if !ui.memory(|m| m.has_focus(text_id)) && edit.shown.as_ref() != Some(&src.name) {
        edit.text = src.name.clone();
        edit.shown = Some(src.name.clone());
        edit.refused = None;
    }
    let mut te = egui::TextEdit::singleline(&mut edit.text).id(text_id).desired_width(120.0);
    if edit.refused.is_some() {
        te = te.background_color(ui.visuals().error_fg_color.gamma_multiply(0.35));
    }
    let label = ui.label(t("Name"));
    let r = ui.add(te).labelled_by(label.id).on_hover_text(t("The source's name, as in the budget and the legends"));
    if r.lost_focus() {
        let text = edit.text.trim().to_owned();
        let taken = names.iter().enumerate().any(|(j, other)| j != i && *other == text);
        let problem = source::name_problem(&text).or(taken.then_some("each source needs its own name"));
        match problem {
            None => {
                src.name = text.clone();
                edit.shown = Some(text);
                edit.refused = None;
            }
            Some(why) => {
                edit.refused = Some(fill(
                    "source “{name}”: name '{text}' {why}",
                    &[("name", &quote(&src.name)), ("text", &quote(&edit.text)), ("why", &t(why))],
                ));
            }
        }
    }
    let refused = edit.refused.clone();
    ui.data_mut(|d| d.insert_temp(id, edit));
    if let Some(why) = refused {
        ui.colored_label(ui.visuals().error_fg_color, format!("⚠ {why}"));
    }
}
