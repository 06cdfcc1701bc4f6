//! Colours and labels shared by the views.

use egui::Color32;

use crate::estimate::EstimatorKind;

/// The colour of an estimator, the same in every view: the Okabe–Ito palette, told apart
/// by colour-blind viewers and readable on a light and a dark background (its yellow, too
/// pale on white, is left out). Each estimator also has its own marker ([`marker`]), so a
/// grey-scale print tells them apart.
pub fn colour(kind: EstimatorKind) -> Color32 {
    // One table for the app and the exported figures.
    let [r, g, b] = crate::figure::errors::estimator_colour(kind);
    Color32::from_rgb(r, g, b)
}

/// The marker of an estimator, drawn along its lines every few points (circles mark
/// coinciding curves, diamonds the Monte Carlo: neither is an estimator's own).
pub fn marker(kind: EstimatorKind) -> egui_plot::MarkerShape {
    use egui_plot::MarkerShape as M;
    match kind {
        EstimatorKind::FixedSample => M::Square,
        EstimatorKind::Recursive => M::Up,
        EstimatorKind::MemoryLimited => M::Down,
        EstimatorKind::Kalman => M::Plus,
        EstimatorKind::Augmented => M::Asterisk,
        EstimatorKind::Consider => M::Cross,
    }
}

/// About a dozen points of an estimator's line, where its markers go.
pub fn marker_points(kind: EstimatorKind, points: &[egui_plot::PlotPoint]) -> Vec<egui_plot::PlotPoint> {
    let every = (points.len() / 12).max(1);
    // Each estimator starts at its own offset: markers of nearby curves do not overlap.
    let i = EstimatorKind::ALL.iter().position(|&k| k == kind).unwrap_or(0);
    points.iter().skip(every * (i + 1) / 7).step_by(every).copied().collect()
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

/// Colour of the SVME itself (drawn dashed): Okabe–Ito's yellow on a dark background, a
/// darker olive of it on a light one (4:1 contrast on white).
pub fn svme_colour(dark: bool) -> Color32 {
    if dark { Color32::from_rgb(0xf0, 0xe4, 0x42) } else { Color32::from_rgb(0x8f, 0x7e, 0x00) }
}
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
    // A whole decade from 10⁴ up reads as a power (a log axis's labels: 1, 100, 10⁴, 10⁶).
    if log_value.fract() == 0.0 && (4.0..=99.0).contains(&log_value) {
        let digits: String = (log_value as u32)
            .to_string()
            .chars()
            .map(|c| ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'][c.to_digit(10).unwrap_or(0) as usize])
            .collect();
        return format!("10{digits}");
    }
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
/// 10^0.1 steps. Where decades are too close for their labels (many decades on a short
/// axis, such as the NEES plot's 10⁰…10⁵), every 2nd, 5th or 10th decade is the labelled
/// step and the others are plain lines. Very narrow ranges fall back to egui_plot's own
/// spacing.
pub fn log_grid(input: egui_plot::GridInput) -> Vec<egui_plot::GridMark> {
    let (a, b) = input.bounds;
    let span = b - a;
    if !(a.is_finite() && b.is_finite() && (0.5..=300.0).contains(&span)) {
        return egui_plot::log_grid_spacer(10)(input);
    }
    // egui_plot's `base_step_size` is 8 points in axis units (its least grid spacing); a
    // y label shows in full from 30 points apart.
    let min_labelled = LABEL_POINTS / 8.0 * input.base_step_size;
    let decades = [1_i64, 2, 5, 10, 20, 50, 100].into_iter().find(|&d| d as f64 >= min_labelled).unwrap_or(100);
    if span > 5.0 && decades > 1 {
        return ((a.ceil() as i64)..=(b.floor() as i64))
            .map(|k| egui_plot::GridMark {
                value: k as f64,
                step_size: if k.rem_euclid(decades) == 0 { decades as f64 } else { 1.0 },
            })
            .collect();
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

/// Points between two labelled marks at which egui_plot shows a y tick label in full.
const LABEL_POINTS: f64 = 30.0;

/// The egui id of a plot drawn through [`Fit::apply`] (e.g. `"nees"`, `"sweep-map"`).
pub fn plot_id_of(plot_id: impl std::hash::Hash + std::fmt::Debug) -> egui::Id {
    egui::Id::unique(("svme-plot", plot_id))
}

/// When a plot refits its data: after the data it shows changed (a new `generation`), or on
/// "Reset view". Between data changes the user's zoom and pan stay.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Fit {
    /// Changes whenever the view's plotted data (or the language of its labels) changes.
    pub generation: u64,
    /// "Reset view" was pressed.
    pub reset: bool,
}

impl Fit {
    /// The plot, told to refit when its data changed since it was last drawn.
    pub fn apply<'a>(
        self,
        ui: &egui::Ui,
        plot_id: impl std::hash::Hash + std::fmt::Debug,
        plot: egui_plot::Plot<'a>,
    ) -> egui_plot::Plot<'a> {
        // A stable id, so that tests (and the fit memory) find the plot wherever it is drawn.
        let id = plot_id_of(plot_id);
        let plot = plot.id(id);
        let key = id.with("fit");
        let last = ui.data(|d| d.get_temp::<u64>(key));
        ui.data_mut(|d| d.insert_temp(key, self.generation));
        if self.reset || last != Some(self.generation) { plot.reset() } else { plot }
    }

    /// This fit for a view whose data changed `generation` times, in the current language.
    pub fn of(generation: u64, reset: bool) -> Self {
        // The language changes the labels' widths: refit then too.
        let lang = super::i18n::lang() as u64;
        Self { generation: generation.wrapping_mul(2).wrapping_add(lang), reset }
    }
}

/// The 1-2-5 value at or below `v` (> 0).
fn nice_floor(v: f64) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    let m = v / p;
    p * if m >= 5.0 {
        5.0
    } else if m >= 2.0 {
        2.0
    } else {
        1.0
    }
}

/// The 1-2-5 value at or above `v` (> 0).
fn nice_ceil(v: f64) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    let m = v / p;
    p * if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    }
}

/// Grid marks of a linear axis on a 1-2-5 sequence, with at least three labelled ticks
/// wherever the axis is long enough for them. egui_plot labels a mark only when its step
/// spans more than its label spacing (60 px across, 20 px up), so `label_px` is a little
/// more than that: 62 for an x axis, 22 for a y axis.
pub fn nice_grid(label_px: f64) -> impl Fn(egui_plot::GridInput) -> Vec<egui_plot::GridMark> {
    move |input: egui_plot::GridInput| {
        let (a, b) = input.bounds;
        let span = b - a;
        // egui_plot's base step is the value spanned by its 8 px minimum grid spacing.
        let per_px = input.base_step_size / 8.0;
        if !(span.is_finite() && span > 0.0 && per_px.is_finite() && per_px > 0.0) {
            return Vec::new();
        }
        let ticks = |step: f64| (b / step).floor() - (a / step).ceil() + 1.0;
        // The largest 1-2-5 step with three ticks in range, if its labels fit; else the
        // smallest whose labels fit (a very short axis).
        let fits = label_px * per_px;
        let mut label = nice_floor(span / 2.0);
        while ticks(label) < 3.0 {
            label = nice_floor(label * 0.99);
        }
        if label < fits {
            label = nice_ceil(fits);
        }
        let minor = label / if (label / nice_floor(label) - 2.0).abs() < 1e-9 { 4.0 } else { 5.0 };
        let first = (a / minor).ceil() as i64;
        let last = (b / minor).floor() as i64;
        if last - first > 2000 {
            return Vec::new();
        }
        (first..=last)
            .map(|k| {
                let value = k as f64 * minor;
                let on_label = ((value / label).round() * label - value).abs() <= 1e-9 * label;
                let on_major =
                    on_label && ((value / (label * 10.0)).round() * label * 10.0 - value).abs() <= 1e-9 * label;
                let step_size = if on_major {
                    label * 10.0
                } else if on_label {
                    label
                } else {
                    minor
                };
                // Snap to the step so that labels read 0.3, not 0.30000000000000004.
                egui_plot::GridMark { value: (value / minor).round() * minor, step_size }
            })
            .collect()
    }
}

/// A plot with 1-2-5 grids on both (linear) axes, their ticks labelled with as many
/// decimals as the step needs.
pub fn linear_grids(plot: egui_plot::Plot<'_>) -> egui_plot::Plot<'_> {
    plot.x_grid_spacer(nice_grid(62.0))
        .y_grid_spacer(nice_grid(22.0))
        .x_axis_formatter(|m, _| tick_label(m))
        .y_axis_formatter(|m, _| tick_label(m))
}

/// A tick's label: decimals from its step (0.5 → "0.5", 20 → "20"), the short
/// scientific form for very large or very fine steps.
pub fn tick_label(m: egui_plot::GridMark) -> String {
    let step = m.step_size.abs();
    if m.value == 0.0 {
        return "0".to_owned();
    }
    if !(1e-4..1e6).contains(&step) || m.value.abs() >= 1e7 {
        return format_value(m.value);
    }
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    format!("{:.*}", decimals, m.value)
}

/// A short sample of a line pattern, for a legend drawn outside a plot.
pub fn pattern_sample(ui: &mut egui::Ui, pattern: egui_plot::LineStyle, colour: Color32) -> egui::Rect {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(30.0, 14.0), egui::Sense::hover());
    let y = rect.center().y;
    let (a, b) = (egui::pos2(rect.left(), y), egui::pos2(rect.right(), y));
    let stroke = egui::Stroke::new(2.0, colour);
    match pattern {
        egui_plot::LineStyle::Solid => {
            ui.painter().line_segment([a, b], stroke);
        }
        egui_plot::LineStyle::Dashed { length } => {
            ui.painter().extend(egui::Shape::dashed_line(&[a, b], stroke, length, length * 0.6));
        }
        egui_plot::LineStyle::Dotted { spacing } => {
            ui.painter().extend(egui::Shape::dotted_line(&[a, b], colour, spacing.max(3.0), 1.2));
        }
    }
    rect
}

/// Paints a plot marker of `radius` at `c` (the legend's sample of a series' marker).
pub fn paint_marker(
    painter: &egui::Painter,
    c: egui::Pos2,
    shape: egui_plot::MarkerShape,
    radius: f32,
    colour: Color32,
) {
    use egui::pos2;
    use egui_plot::MarkerShape as M;
    let r = radius;
    let stroke = egui::Stroke::new(1.5, colour);
    let segments: &[[[f32; 2]; 2]] = match shape {
        M::Plus => &[[[-1.0, 0.0], [1.0, 0.0]], [[0.0, -1.0], [0.0, 1.0]]],
        M::Cross => &[[[-0.8, -0.8], [0.8, 0.8]], [[-0.8, 0.8], [0.8, -0.8]]],
        M::Asterisk => &[[[-1.0, 0.0], [1.0, 0.0]], [[-0.5, -0.87], [0.5, 0.87]], [[-0.5, 0.87], [0.5, -0.87]]],
        _ => &[],
    };
    for [a, b] in segments {
        painter.line_segment([pos2(c.x + a[0] * r, c.y + a[1] * r), pos2(c.x + b[0] * r, c.y + b[1] * r)], stroke);
    }
    let polygon = |pts: &[[f32; 2]]| {
        let pts = pts.iter().map(|p| pos2(c.x + p[0] * r, c.y + p[1] * r)).collect();
        egui::Shape::convex_polygon(pts, colour, egui::Stroke::NONE)
    };
    match shape {
        M::Square => {
            painter.add(polygon(&[[-0.8, -0.8], [0.8, -0.8], [0.8, 0.8], [-0.8, 0.8]]));
        }
        M::Up => {
            painter.add(polygon(&[[0.0, -1.0], [0.87, 0.5], [-0.87, 0.5]]));
        }
        M::Down => {
            painter.add(polygon(&[[0.0, 1.0], [-0.87, -0.5], [0.87, -0.5]]));
        }
        M::Diamond => {
            painter.add(polygon(&[[0.0, -1.0], [1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]]));
        }
        M::Circle => {
            painter.circle_stroke(c, r, stroke);
        }
        _ => {}
    }
}

/// Remembers the data range `[x0, x1, y0, y1]` a plot shows this frame, so that "Save
/// figure" draws what the screen shows (the user's zoom included).
pub fn remember_bounds<R>(ui: &egui::Ui, key: crate::app::settings::PlotKey, shown: &egui_plot::PlotResponse<R>) {
    let b = shown.transform.bounds();
    let bounds = [b.min()[0], b.max()[0], b.min()[1], b.max()[1]];
    let pass = ui.ctx().cumulative_pass_nr();
    ui.ctx().data_mut(|d| d.insert_temp(egui::Id::unique(("figure-bounds", key.code())), (pass, bounds)));
}

/// The data range a plot showed in this frame or the last one ([`remember_bounds`]);
/// `None` for a plot not on the screen (its figure fits its data).
pub fn shown_bounds(ctx: &egui::Context, key: crate::app::settings::PlotKey) -> Option<[f64; 4]> {
    let (pass, bounds) =
        ctx.data(|d| d.get_temp::<(u64, [f64; 4])>(egui::Id::unique(("figure-bounds", key.code()))))?;
    (pass + 1 >= ctx.cumulative_pass_nr()).then_some(bounds)
}

/// The colour of error source `i` in the error view's "by source" mode: Paul Tol's muted
/// palette (without its darkest, unreadable on a dark background), the hues furthest from
/// the estimators' first, cycling after eight.
pub fn source_colour(i: usize) -> Color32 {
    const PALETTE: [[u8; 3]; 8] = [
        [0x88, 0x22, 0x55],
        [0x44, 0xaa, 0x99],
        [0xdd, 0xcc, 0x77],
        [0x99, 0x99, 0x33],
        [0xcc, 0x66, 0x77],
        [0x11, 0x77, 0x33],
        [0x88, 0xcc, 0xee],
        [0xaa, 0x44, 0x99],
    ];
    let [r, g, b] = PALETTE[i % PALETTE.len()];
    Color32::from_rgb(r, g, b)
}

#[cfg(test)]
mod tests {
    use super::{LABEL_POINTS, log_grid};
    use egui_plot::GridInput;

    #[test]
    fn whole_decades_from_10_000_up_read_as_powers() {
        assert_eq!(super::format_pow10(4.0), "10⁴");
        assert_eq!(super::format_pow10(12.0), "10¹²");
        assert_eq!(super::format_pow10(3.0), "1000");
        assert_eq!(super::format_pow10(0.0), "1");
        assert_eq!(super::format_pow10(-2.0), "0.01");
        // Between decades (a hover's value): the number itself.
        assert_eq!(super::format_pow10(4.5), super::format_value(10f64.powf(4.5)));
    }

    /// On a short axis over many decades (the NEES plot's 10⁰…10⁵), the labelled marks are
    /// decades far enough apart for egui_plot to show their labels, and every decade keeps
    /// its line; on a tall one every decade is labelled.
    #[test]
    fn log_grid_labels_the_decades_that_fit() {
        let (a, b) = (0.26, 5.3);
        for height in [60.0, 100.0, 150.0, 250.0, 400.0, 1000.0] {
            // Axis units per point; egui_plot's base step is 8 points.
            let per_point = (b - a) / height;
            let marks = log_grid(GridInput { bounds: (a, b), base_step_size: 8.0 * per_point });
            let values: Vec<f64> = marks.iter().map(|m| m.value).collect();
            assert_eq!(values, [1.0, 2.0, 3.0, 4.0, 5.0], "height {height}");
            let top = marks.iter().map(|m| m.step_size).fold(0.0, f64::max);
            let labelled: Vec<f64> = marks.iter().filter(|m| m.step_size == top).map(|m| m.value).collect();
            assert!(top / per_point >= LABEL_POINTS, "height {height}: labels {} points apart", top / per_point);
            assert!(labelled.len() >= if height >= 100.0 { 2 } else { 1 }, "height {height}: {labelled:?}");
            // No coarser step than needed: half of it would be too close.
            if top > 1.0 {
                assert!(1.0 / per_point < LABEL_POINTS, "height {height}: every decade would fit");
            }
            assert_eq!(top == 1.0, height >= 250.0, "height {height}");
        }
    }
}
