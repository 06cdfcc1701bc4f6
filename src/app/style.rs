//! Colours and labels shared by the views.

use egui::Color32;

use crate::estimate::EstimatorKind;

/// The colour of an estimator, the same in every view.
pub fn colour(kind: EstimatorKind) -> Color32 {
    match kind {
        EstimatorKind::FixedSample => Color32::from_rgb(0x1f, 0x77, 0xb4),
        EstimatorKind::Recursive => Color32::from_rgb(0xff, 0x7f, 0x0e),
        EstimatorKind::MemoryLimited => Color32::from_rgb(0x2c, 0xa0, 0x2c),
        EstimatorKind::Kalman => Color32::from_rgb(0xd6, 0x27, 0x28),
        EstimatorKind::Augmented => Color32::from_rgb(0x94, 0x67, 0xbd),
        EstimatorKind::Consider => Color32::from_rgb(0x8c, 0x56, 0x4b),
    }
}

/// Short legend name of an estimator, in English (the key of its translation: draw it through
/// `i18n::t`).
pub fn short(kind: EstimatorKind) -> &'static str {
    match kind {
        EstimatorKind::FixedSample => "fixed sample",
        EstimatorKind::Recursive => "recursive",
        EstimatorKind::MemoryLimited => "memory-limited",
        EstimatorKind::Kalman => "Kalman q",
        EstimatorKind::Augmented => "augmented",
        EstimatorKind::Consider => "consider",
    }
}

/// Colour of the truth and of the paper's curves.
pub fn ink(dark: bool) -> Color32 {
    if dark { Color32::from_gray(230) } else { Color32::from_gray(20) }
}

/// Colour of the SVME itself.
pub const SVME: Color32 = Color32::from_rgb(0xe3, 0x77, 0xc2);
/// Colour of measurement points.
pub const MEASUREMENT: Color32 = Color32::from_rgb(0x7f, 0x7f, 0x7f);

/// The legend of every plot: small, one entry per name, with its first item's colour.
pub fn legend(corner: egui_plot::Corner) -> egui_plot::Legend {
    egui_plot::Legend::default()
        .position(corner)
        .background_alpha(0.75)
        .text_style(egui::TextStyle::Small)
        .color_conflict_handling(egui_plot::ColorConflictHandling::PickFirst)
}

/// The hovered item's name (empty off the data) and position.
pub fn hovered(h: &egui_plot::HoverPosition<'_>) -> (String, egui_plot::PlotPoint) {
    match h {
        egui_plot::HoverPosition::NearDataPoint { plot_name, position, .. } => ((*plot_name).to_owned(), *position),
        egui_plot::HoverPosition::Elsewhere { position } => (String::new(), *position),
    }
}

/// A value shown on a log axis, from its base-10 logarithm: plain between 0.001 and 10⁴,
/// else in scientific notation.
pub fn format_pow10(log_value: f64) -> String {
    format_value(10f64.powf(log_value))
}

/// A value with about four significant digits: plain between 0.001 and 10⁴, else scientific.
pub fn format_value(v: f64) -> String {
    if v == 0.0 {
        "0".to_owned()
    } else if (1e-3..1e4).contains(&v.abs()) {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        format!("{v:.2e}")
    }
}

/// Grid marks for an axis whose coordinate is `log10` of the value: decades, then 2 and 5
/// (or every digit when zoomed in), so that tick labels read 1, 2, 5, 10, … instead of
/// 10^0.1 steps. Very narrow ranges fall back to egui_plot's own spacing.
pub fn log_grid(input: egui_plot::GridInput) -> Vec<egui_plot::GridMark> {
    let (a, b) = input.bounds;
    let span = b - a;
    if !(a.is_finite() && b.is_finite() && (0.5..=300.0).contains(&span)) {
        return egui_plot::log_grid_spacer(10)(input);
    }
    let mantissas: &[f64] = if span > 5.0 {
        &[1.0]
    } else if span > 1.5 {
        &[1.0, 2.0, 5.0]
    } else {
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
    };
    let mut marks = Vec::new();
    for k in (a.floor() as i64)..=(b.ceil() as i64) {
        for &m in mantissas {
            let value = k as f64 + m.log10();
            if (a..=b).contains(&value) {
                marks.push(egui_plot::GridMark { value, step_size: if m == 1.0 { 1.0 } else { 0.3 } });
            }
        }
    }
    marks
}
