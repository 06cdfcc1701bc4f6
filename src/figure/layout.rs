//! Where a figure's parts go at a size, and the mapping between data and px.

use super::text::{self, LINE_EM};
use super::ticks::{self, Tick};
use super::{Figure, SeriesKind};

/// A figure placed at a size: the data area, the axis ranges and ticks, the legend.
///
/// px run right and down from the top-left corner of the drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// The drawing's width, px.
    pub width_px: f64,
    /// The drawing's height, px.
    pub height_px: f64,
    /// The data area (inside the frame), `[left, top, right, bottom]` in px.
    pub plot_px: [f64; 4],
    /// The x values at the left and right edges of the data area.
    pub x_range: [f64; 2],
    /// The y values at the bottom and top edges of the data area.
    pub y_range: [f64; 2],
    /// A log10 x axis.
    pub x_log: bool,
    /// A log10 y axis.
    pub y_log: bool,
    /// The x axis's ticks, left to right.
    pub x_ticks: Vec<Tick>,
    /// The y axis's ticks, bottom to top.
    pub y_ticks: Vec<Tick>,
    /// The tick labels' font size, px (the title is 1.3×, the axis titles 1.1×).
    pub font_px: f64,
    /// The legend's box, `[left, top, right, bottom]` in px, outside the data area; `None`
    /// without legend entries.
    pub legend_px: Option<[f64; 4]>,
    /// Each legend entry's sample centre `(x, y)`, px, in the order of [`Figure`]'s entries.
    pub(crate) legend_slots: Vec<(f64, f64)>,
}

/// A legend entry's sample, font sizes wide.
pub(crate) const SAMPLE_EM: f64 = 2.4;
/// A legend row, font sizes tall.
pub(crate) const ROW_EM: f64 = 1.5;

/// The axis coordinate of a value: itself, or its log10.
fn axis(v: f64, log: bool) -> f64 {
    if log { if v > 0.0 { v.log10() } else { f64::NAN } } else { v }
}

/// The value of an axis coordinate.
fn unaxis(a: f64, log: bool) -> f64 {
    if log { 10f64.powf(a) } else { a }
}

/// The range of one axis, in axis coordinates (log10 on a log axis).
fn fit(values: impl Iterator<Item = f64>, log: bool) -> [f64; 2] {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for a in values.map(|v| axis(v, log)).filter(|a| a.is_finite()) {
        lo = lo.min(a);
        hi = hi.max(a);
    }
    if !lo.is_finite() {
        return [0.0, 1.0];
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let half = if log { 0.5 } else { (lo.abs() * 0.1).max(0.5) };
        return [lo - half, hi + half];
    }
    [lo - 0.05 * span, hi + 0.05 * span]
}

/// A given range `[v0, v1]` in axis coordinates, if usable.
fn given(v0: f64, v1: f64, log: bool) -> Option<[f64; 2]> {
    let (a, b) = (axis(v0, log), axis(v1, log));
    (a.is_finite() && b.is_finite() && b > a).then_some([a, b])
}

/// Ticks of an axis over `[a, b]` in axis coordinates.
fn axis_ticks(range: [f64; 2], log: bool, target: usize) -> Vec<Tick> {
    if log {
        ticks::log(unaxis(range[0], true), unaxis(range[1], true), target)
    } else {
        ticks::linear(range[0], range[1], target)
    }
}

/// The widest tick label, px.
fn widest(ticks: &[Tick], font_px: f64) -> f64 {
    ticks
        .iter()
        .filter_map(|t| t.label.as_deref())
        .map(|l| text::runs_width_px(&super::scene::runs(l), font_px))
        .fold(0.0, f64::max)
}

impl Layout {
    /// Lays `figure` out at `width_px` × `height_px` (see [`Figure::layout`]).
    pub(crate) fn new(figure: &Figure, width_px: u32, height_px: u32) -> Self {
        let (w, h) = (f64::from(width_px.max(1)), f64::from(height_px.max(1)));
        let font = (w.min(h) / 55.0).clamp(10.0, 28.0);
        let (title_font, label_font) = (font * 1.3, font * 1.1);
        let pad = font * 0.8;
        let gap = font * 0.4;
        let tick_len = font * 0.4;

        let xs = figure.series.iter().flat_map(|s| {
            let edges: &[f64] = match &s.kind {
                SeriesKind::Cells { x_edges, .. } => x_edges,
                _ => &[],
            };
            s.points.iter().map(|p| p[0]).chain(edges.iter().copied())
        });
        let ys = figure.series.iter().flat_map(|s| {
            let more: &[f64] = match &s.kind {
                SeriesKind::Band { upper, .. } => upper,
                SeriesKind::Cells { y_edges, .. } => y_edges,
                _ => &[],
            };
            s.points.iter().map(|p| p[1]).chain(more.iter().copied())
        });
        let given_x = figure.bounds.and_then(|b| given(b[0], b[1], figure.x_log));
        let given_y = figure.bounds.and_then(|b| given(b[2], b[3], figure.y_log));
        let xr = given_x.unwrap_or_else(|| fit(xs, figure.x_log));
        let yr = given_y.unwrap_or_else(|| fit(ys, figure.y_log));

        // The legend: a column right of the data area when it takes at most 30 % of a
        // landscape-ish drawing, else rows between the title and the data area.
        let entries = figure.legend_entries();
        let inner = font * 0.5;
        let entry_w: Vec<f64> =
            entries.iter().map(|s| SAMPLE_EM * font + gap + text::width_px(&s.name, font)).collect();
        let row_h = ROW_EM * font;
        let column_w = entry_w.iter().copied().fold(0.0, f64::max) + 2.0 * inner;
        let legend_right = !entries.is_empty() && column_w <= 0.3 * w && w >= 0.8 * h;

        let mut top = pad;
        if !figure.title.is_empty() {
            top += title_font * LINE_EM + gap;
        }
        let mut legend_px = None;
        let mut legend_slots = Vec::new();
        if !entries.is_empty() && !legend_right {
            // Rows across the drawing, wrapped.
            let (left, right) = (pad, w - pad);
            let (mut x, mut y) = (left + inner, top + inner);
            for &ew in &entry_w {
                if x > left + inner && x + ew > right - inner {
                    x = left + inner;
                    y += row_h;
                }
                legend_slots.push((x + SAMPLE_EM * font / 2.0, y + row_h / 2.0));
                x += ew + font * 1.2;
            }
            let bottom = y + row_h + inner;
            legend_px = Some([left, top, right, bottom]);
            top = bottom + gap;
        }
        // Room for the top y label (half a line and a superscript) without a title above.
        top = top.max(pad + font * 0.6);

        let mut bottom = h - pad - tick_len - gap - font * LINE_EM;
        if !figure.x_label.is_empty() {
            bottom -= label_font * LINE_EM + gap;
        }
        let mut right = w - pad - font * 1.5;
        if legend_right {
            right = w - pad - column_w - pad;
        }

        // The y ticks (their labels' width sets the left margin), then the x ticks, thinned
        // until their labels fit.
        let y_target = (((bottom - top) / (font * 3.5)).floor() as usize).clamp(3, 10);
        let y_ticks = match &figure.y_ticks {
            // Given ticks inside the range (in data units, as the range is on a linear axis).
            Some(given) => given.iter().filter(|t| in_range(t.value, yr, figure.y_log)).cloned().collect(),
            None => axis_ticks(yr, figure.y_log, y_target),
        };
        let mut left = pad + widest(&y_ticks, font) + gap + tick_len;
        if !figure.y_label.is_empty() {
            left += label_font * LINE_EM + gap;
        }
        let (mut left, mut right) = (left.min(w - 2.0), right.max(left.min(w - 2.0) + 1.0));
        let (top, bottom) = (top.min(h - 2.0), bottom.max(top.min(h - 2.0) + 1.0));
        let mut x_target = (((right - left) / (font * 6.0)).floor() as usize).clamp(3, 12);
        let mut x_ticks = axis_ticks(xr, figure.x_log, x_target);
        for _ in 0..6 {
            let labelled = x_ticks.iter().filter(|t| t.label.is_some()).count() as f64;
            if x_target <= 3 || (widest(&x_ticks, font) + font) * labelled <= right - left {
                break;
            }
            x_target -= 1;
            x_ticks = axis_ticks(xr, figure.x_log, x_target);
        }
        // The end x labels, centred on their ticks, stay inside the drawing: the data area
        // narrows where one would stick out (the ticks' values stay).
        let label_half = |t: &Tick| t.label.as_deref().map(|l| text::runs_width_px(&super::scene::runs(l), font) / 2.0);
        let frac = |v: f64| (axis(v, figure.x_log) - xr[0]) / (xr[1] - xr[0]);
        for _ in 0..3 {
            let (l0, r0) = (left, right);
            if let Some((t, half)) = x_ticks.iter().rev().find_map(|t| label_half(t).map(|h| (t, h))) {
                let over = l0 + frac(t.value) * (r0 - l0) + half - (w - pad);
                if over > 0.0 && !legend_right {
                    right = (right - over).max(left + 1.0);
                }
            }
            if let Some((t, half)) = x_ticks.iter().find_map(|t| label_half(t).map(|h| (t, h))) {
                let over = pad - (l0 + frac(t.value) * (r0 - l0) - half);
                if over > 0.0 {
                    left = (left + over).min(right - 1.0);
                }
            }
        }

        if legend_right {
            let (l, t) = (right + pad, top);
            for (i, _) in entries.iter().enumerate() {
                legend_slots.push((l + inner + SAMPLE_EM * font / 2.0, t + inner + (i as f64 + 0.5) * row_h));
            }
            legend_px = Some([l, t, l + column_w, t + 2.0 * inner + entries.len() as f64 * row_h]);
        }

        Self {
            width_px: w,
            height_px: h,
            plot_px: [left, top, right, bottom],
            x_range: [unaxis(xr[0], figure.x_log), unaxis(xr[1], figure.x_log)],
            y_range: [unaxis(yr[0], figure.y_log), unaxis(yr[1], figure.y_log)],
            x_log: figure.x_log,
            y_log: figure.y_log,
            x_ticks,
            y_ticks,
            font_px: font,
            legend_px,
            legend_slots,
        }
    }

    /// The px of a data point `(x, y)`; NaN where it has none (not finite, or not positive
    /// on a log axis). Points outside the ranges map outside the data area.
    pub fn to_px(&self, x: f64, y: f64) -> (f64, f64) {
        let [left, top, right, bottom] = self.plot_px;
        let (x0, x1) = (axis(self.x_range[0], self.x_log), axis(self.x_range[1], self.x_log));
        let (y0, y1) = (axis(self.y_range[0], self.y_log), axis(self.y_range[1], self.y_log));
        let px = left + (axis(x, self.x_log) - x0) / (x1 - x0) * (right - left);
        let py = bottom - (axis(y, self.y_log) - y0) / (y1 - y0) * (bottom - top);
        (px, py)
    }

    /// The data point at px `(px, py)`: the inverse of [`Layout::to_px`].
    pub fn from_px(&self, px: f64, py: f64) -> (f64, f64) {
        let [left, top, right, bottom] = self.plot_px;
        let (x0, x1) = (axis(self.x_range[0], self.x_log), axis(self.x_range[1], self.x_log));
        let (y0, y1) = (axis(self.y_range[0], self.y_log), axis(self.y_range[1], self.y_log));
        let x = x0 + (px - left) / (right - left) * (x1 - x0);
        let y = y0 + (bottom - py) / (bottom - top) * (y1 - y0);
        (unaxis(x, self.x_log), unaxis(y, self.y_log))
    }
}

/// Whether `v` (data units) lies in the axis range `r` (log₁₀ units on a log axis).
fn in_range(v: f64, r: [f64; 2], log: bool) -> bool {
    let c = if log { v.log10() } else { v };
    c.is_finite() && c >= r[0].min(r[1]) && c <= r[0].max(r[1])
}

#[cfg(test)]
mod tests {
    use super::super::{Pattern, Series};
    use super::*;

    #[test]
    fn to_px_and_from_px_are_inverse_on_linear_and_log_axes() {
        for (xl, yl) in [(false, false), (true, false), (false, true), (true, true)] {
            let fig = Figure::new("t", "x", "y").with_log_axes(xl, yl).with_series(Series::line(
                "a",
                [0, 0, 0],
                1.0,
                Pattern::Solid,
                vec![[0.1, 0.2], [100.0, 5000.0]],
            ));
            let l = fig.layout(800, 600);
            for &(x, y) in &[(0.1, 0.2), (3.0, 7.0), (100.0, 5000.0)] {
                let (px, py) = l.to_px(x, y);
                let (bx, by) = l.from_px(px, py);
                assert!((bx - x).abs() <= 1e-9 * x.abs() && (by - y).abs() <= 1e-9 * y.abs(), "{xl} {yl}");
            }
        }
    }

    #[test]
    fn a_wide_legend_goes_above_the_data_area() {
        let long = "a very long legend entry name that takes more than a third of the width";
        let fig = Figure::new("t", "x", "y").with_series(Series::line(
            long,
            [0, 0, 0],
            1.0,
            Pattern::Solid,
            vec![[0.0, 0.0], [1.0, 1.0]],
        ));
        let l = fig.layout(600, 400);
        let legend = l.legend_px.expect("a legend");
        assert!(legend[3] <= l.plot_px[1], "{legend:?} {:?}", l.plot_px);
    }
}
