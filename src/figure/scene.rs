//! The drawing of a laid-out figure as a list of simple items, written by both the SVG
//! writer and the PNG rasteriser, so that the two formats show the same thing.

use super::clip::{self, P};
use super::layout::{Layout, SAMPLE_EM};
use super::text::{ASCENT_EM, LINE_EM, Run};
use super::{Figure, Marker, SeriesKind};

/// sRGB.
pub(crate) type Rgb = [u8; 3];

/// The frame, ticks and text.
pub(crate) const INK: Rgb = [0x22, 0x22, 0x22];
/// Major grid lines.
const GRID: Rgb = [0xd9, 0xd9, 0xd9];
/// Minor grid lines (log axes).
const GRID_MINOR: Rgb = [0xf0, 0xf0, 0xf0];
/// The legend's border.
const LEGEND_BORDER: Rgb = [0xb0, 0xb0, 0xb0];
/// Background.
pub(crate) const WHITE: Rgb = [0xff, 0xff, 0xff];

/// Where a text's `x` is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Anchor {
    /// Its left end.
    Start,
    /// Its middle.
    Middle,
    /// Its right end.
    End,
}

/// One thing to draw. Coordinates are px.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Item {
    /// Starts a group (an SVG `<g class=...>`), clipped to the data area if `clipped`;
    /// `title` names a series.
    Begin { class: &'static str, title: Option<String>, clipped: bool },
    /// Ends the last group.
    End,
    /// An axis-aligned rectangle `[left, top, right, bottom]`.
    Rect { rect: [f64; 4], fill: Option<Rgb>, stroke: Option<(Rgb, f64)> },
    /// An open line.
    Line { points: Vec<P>, colour: Rgb, width: f64, dash: Option<Vec<f64>> },
    /// A closed filled polygon.
    Polygon { points: Vec<P>, colour: Rgb, alpha: f64 },
    /// A marker centred at `at`.
    Marker { at: P, shape: Marker, radius: f64, colour: Rgb, filled: bool },
    /// Text with its baseline at `at.1`, turned by −90° about `at` if `vertical`.
    Text { at: P, runs: Vec<Run>, size: f64, anchor: Anchor, vertical: bool, bold: bool },
}

/// A drawing: its size, the data area, the items in painting order.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Scene {
    /// Width, px.
    pub width: f64,
    /// Height, px.
    pub height: f64,
    /// The data area `[left, top, right, bottom]`.
    pub clip: [f64; 4],
    /// What to draw, bottom first.
    pub items: Vec<Item>,
    /// The figure's title (the SVG's `<title>`).
    pub title: String,
}

/// A label's runs: the part after a `^` is a superscript.
pub(crate) fn runs(label: &str) -> Vec<Run> {
    match label.split_once('^') {
        Some((base, sup)) => {
            vec![Run { text: base.to_owned(), superscript: false }, Run { text: sup.to_owned(), superscript: true }]
        }
        None => vec![Run { text: label.to_owned(), superscript: false }],
    }
}

/// Plain text.
fn plain(s: &str) -> Vec<Run> {
    vec![Run { text: s.to_owned(), superscript: false }]
}

/// Outline of a marker: a circle, a polygon, or strokes.
pub(crate) enum Outline {
    /// Centre and radius.
    Circle(P, f64),
    /// A closed polygon.
    Polygon(Vec<P>),
    /// Separate segments.
    Strokes(Vec<[P; 2]>),
}

/// The outline of `shape` of radius `r` at `c`, shared by both writers.
pub(crate) fn marker_outline(shape: Marker, c: P, r: f64) -> Outline {
    let (x, y) = c;
    match shape {
        Marker::Circle => Outline::Circle(c, r),
        Marker::Square => {
            let h = r * 0.85;
            Outline::Polygon(vec![(x - h, y - h), (x + h, y - h), (x + h, y + h), (x - h, y + h)])
        }
        Marker::Diamond => Outline::Polygon(vec![(x, y - r), (x + r, y), (x, y + r), (x - r, y)]),
        Marker::Triangle => {
            let s = r * 3f64.sqrt() / 2.0;
            Outline::Polygon(vec![(x, y - r), (x + s, y + r / 2.0), (x - s, y + r / 2.0)])
        }
        Marker::TriangleDown => {
            let s = r * 3f64.sqrt() / 2.0;
            Outline::Polygon(vec![(x, y + r), (x + s, y - r / 2.0), (x - s, y - r / 2.0)])
        }
        Marker::Cross => {
            let h = r * 0.8;
            Outline::Strokes(vec![[(x - h, y - h), (x + h, y + h)], [(x - h, y + h), (x + h, y - h)]])
        }
        Marker::Plus => Outline::Strokes(vec![[(x - r, y), (x + r, y)], [(x, y - r), (x, y + r)]]),
        Marker::Asterisk => {
            let (c, s) = (r * 3f64.sqrt() / 2.0, r / 2.0);
            Outline::Strokes(vec![
                [(x, y - r), (x, y + r)],
                [(x - c, y - s), (x + c, y + s)],
                [(x - c, y + s), (x + c, y - s)],
            ])
        }
    }
}

/// The outline stroke of a marker of radius `r`, px.
pub(crate) fn marker_stroke(r: f64) -> f64 {
    (r * 0.3).clamp(1.0, 3.0)
}

/// A series' px, `None` where a point has none.
fn px_points(layout: &Layout, points: impl Iterator<Item = (f64, f64)>) -> Vec<Option<P>> {
    points
        .map(|(x, y)| {
            let p = layout.to_px(x, y);
            (p.0.is_finite() && p.1.is_finite()).then_some(p)
        })
        .collect()
}

/// A heat map's cells as rectangles (in a clipped group: the drawing cuts them to the
/// data area); a cell without a colour or with an edge that has no px is left out.
fn cells(items: &mut Vec<Item>, layout: &Layout, [xe, ye]: [&Vec<f64>; 2], colours: &[Rgb]) {
    let nx = xe.len().saturating_sub(1);
    for (j, y) in ye.windows(2).enumerate() {
        for (i, x) in xe.windows(2).enumerate() {
            let Some(&fill) = colours.get(j * nx + i) else { continue };
            let (x0, y0) = layout.to_px(x[0], y[0]);
            let (x1, y1) = layout.to_px(x[1], y[1]);
            if [x0, y0, x1, y1].iter().all(|v| v.is_finite()) {
                // Half a px of overlap: no hairline seams between neighbours.
                let rect = [x0.min(x1) - 0.25, y0.min(y1) - 0.25, x0.max(x1) + 0.25, y0.max(y1) + 0.25];
                items.push(Item::Rect { rect, fill: Some(fill), stroke: None });
            }
        }
    }
}

/// Draws `figure` as laid out.
pub(crate) fn build(figure: &Figure, layout: &Layout) -> Scene {
    let [left, top, right, bottom] = layout.plot_px;
    let font = layout.font_px;
    let mut items =
        vec![Item::Rect { rect: [0.0, 0.0, layout.width_px, layout.height_px], fill: Some(WHITE), stroke: None }];

    // Grid.
    items.push(Item::Begin { class: "grid", title: None, clipped: false });
    for (minor, colour) in [(true, GRID_MINOR), (false, GRID)] {
        for t in layout.x_ticks.iter().filter(|t| t.major != minor) {
            let x = layout.to_px(t.value, layout.y_range[0]).0;
            items.push(Item::Line { points: vec![(x, top), (x, bottom)], colour, width: 1.0, dash: None });
        }
        for t in layout.y_ticks.iter().filter(|t| t.major != minor) {
            let y = layout.to_px(layout.x_range[0], t.value).1;
            items.push(Item::Line { points: vec![(left, y), (right, y)], colour, width: 1.0, dash: None });
        }
    }
    items.push(Item::End);

    // Series, cut to the data area grown by a margin (the drawing clips exactly).
    let margin = 4.0 * font;
    let cut = [left - margin, top - margin, right + margin, bottom + margin];
    for s in &figure.series {
        items.push(Item::Begin { class: "series", title: Some(s.name.clone()), clipped: true });
        match &s.kind {
            SeriesKind::Line { width, pattern } => {
                let width = f64::from(*width).max(0.1);
                let pts = px_points(layout, s.points.iter().map(|p| (p[0], p[1])));
                for run in clip::polyline(&pts, cut) {
                    items.push(Item::Line { points: run, colour: s.colour, width, dash: pattern.dash_array(width) });
                }
            }
            SeriesKind::Markers { shape, radius, filled } => {
                let radius = f64::from(*radius).max(0.5);
                for p in px_points(layout, s.points.iter().map(|p| (p[0], p[1]))).into_iter().flatten() {
                    if p.0 >= cut[0] && p.0 <= cut[2] && p.1 >= cut[1] && p.1 <= cut[3] {
                        items.push(Item::Marker { at: p, shape: *shape, radius, colour: s.colour, filled: *filled });
                    }
                }
            }
            SeriesKind::Band { upper, alpha } => {
                let lower = px_points(layout, s.points.iter().map(|p| (p[0], p[1])));
                let upper = px_points(layout, s.points.iter().zip(upper).map(|(p, &u)| (p[0], u)));
                let both: Vec<Option<(P, P)>> = lower.iter().zip(&upper).map(|(l, u)| l.zip(*u)).collect();
                for run in both.split(Option::is_none) {
                    let pairs: Vec<(P, P)> = run.iter().flatten().copied().collect();
                    if pairs.len() < 2 {
                        continue;
                    }
                    let ring: Vec<P> = pairs.iter().map(|p| p.1).chain(pairs.iter().rev().map(|p| p.0)).collect();
                    let points = clip::polygon(&ring, cut);
                    if points.len() >= 3 {
                        items.push(Item::Polygon {
                            points,
                            colour: s.colour,
                            alpha: f64::from(*alpha).clamp(0.0, 1.0),
                        });
                    }
                }
            }
            SeriesKind::Cells { x_edges, y_edges, colours } => cells(&mut items, layout, [x_edges, y_edges], colours),
        }
        items.push(Item::End);
    }

    // Frame, ticks and their labels.
    items.push(Item::Begin { class: "axes", title: None, clipped: false });
    items.push(Item::Rect { rect: [left, top, right, bottom], fill: None, stroke: Some((INK, 1.0)) });
    let tick_len = font * 0.4;
    let gap = font * 0.4;
    for t in &layout.x_ticks {
        let x = layout.to_px(t.value, layout.y_range[0]).0;
        let len = if t.major { tick_len } else { tick_len * 0.5 };
        items.push(Item::Line { points: vec![(x, bottom), (x, bottom + len)], colour: INK, width: 1.0, dash: None });
        if let Some(label) = &t.label {
            let baseline = bottom + tick_len + gap + ASCENT_EM * font;
            items.push(Item::Text {
                at: (x, baseline),
                runs: runs(label),
                size: font,
                anchor: Anchor::Middle,
                vertical: false,
                bold: false,
            });
        }
    }
    for t in &layout.y_ticks {
        let y = layout.to_px(layout.x_range[0], t.value).1;
        let len = if t.major { tick_len } else { tick_len * 0.5 };
        items.push(Item::Line { points: vec![(left - len, y), (left, y)], colour: INK, width: 1.0, dash: None });
        if let Some(label) = &t.label {
            let at = (left - tick_len - gap, y + (ASCENT_EM - 0.5 * 0.72) * font);
            items.push(Item::Text {
                at,
                runs: runs(label),
                size: font,
                anchor: Anchor::End,
                vertical: false,
                bold: false,
            });
        }
    }
    items.push(Item::End);

    // Titles.
    items.push(Item::Begin { class: "titles", title: None, clipped: false });
    let pad = font * 0.8;
    let centre_x = (left + right) / 2.0;
    if !figure.title.is_empty() {
        let size = font * 1.3;
        let at = (layout.width_px / 2.0, pad + ASCENT_EM * size);
        items.push(Item::Text {
            at,
            runs: plain(&figure.title),
            size,
            anchor: Anchor::Middle,
            vertical: false,
            bold: true,
        });
    }
    if !figure.x_label.is_empty() {
        let size = font * 1.1;
        let at = (centre_x, layout.height_px - pad - (LINE_EM - ASCENT_EM) * size);
        items.push(Item::Text {
            at,
            runs: plain(&figure.x_label),
            size,
            anchor: Anchor::Middle,
            vertical: false,
            bold: false,
        });
    }
    if !figure.y_label.is_empty() {
        let size = font * 1.1;
        let at = (pad + ASCENT_EM * size, (top + bottom) / 2.0);
        items.push(Item::Text {
            at,
            runs: plain(&figure.y_label),
            size,
            anchor: Anchor::Middle,
            vertical: true,
            bold: false,
        });
    }
    items.push(Item::End);

    // Legend.
    if let Some(rect) = layout.legend_px {
        items.push(Item::Begin { class: "legend", title: None, clipped: false });
        items.push(Item::Rect { rect, fill: Some(WHITE), stroke: Some((LEGEND_BORDER, 1.0)) });
        let half = SAMPLE_EM * font / 2.0;
        for (s, &(cx, cy)) in figure.legend_entries().into_iter().zip(&layout.legend_slots) {
            match &s.kind {
                SeriesKind::Line { width, pattern } => {
                    let width = f64::from(*width).max(0.1);
                    let dash = pattern.dash_array(width);
                    let points = vec![(cx - half, cy), (cx + half, cy)];
                    items.push(Item::Line { points, colour: s.colour, width, dash });
                }
                SeriesKind::Markers { shape, radius, filled } => {
                    let radius = f64::from(*radius).clamp(2.0, font * 0.5);
                    items.push(Item::Marker { at: (cx, cy), shape: *shape, radius, colour: s.colour, filled: *filled });
                }
                SeriesKind::Band { alpha, .. } => {
                    let h = font * 0.4;
                    let points =
                        vec![(cx - half, cy - h), (cx + half, cy - h), (cx + half, cy + h), (cx - half, cy + h)];
                    items.push(Item::Polygon { points, colour: s.colour, alpha: f64::from(*alpha).clamp(0.0, 1.0) });
                }
                SeriesKind::Cells { .. } => {
                    let h = font * 0.4;
                    let rect = [cx - half, cy - h, cx + half, cy + h];
                    items.push(Item::Rect { rect, fill: Some(s.colour), stroke: None });
                }
            }
            let at = (cx + half + gap, cy + (ASCENT_EM - 0.36) * font);
            items.push(Item::Text {
                at,
                runs: plain(&s.name),
                size: font,
                anchor: Anchor::Start,
                vertical: false,
                bold: false,
            });
        }
        items.push(Item::End);
    }
    Scene { width: layout.width_px, height: layout.height_px, clip: layout.plot_px, items, title: figure.title.clone() }
}
