//! Vector figures: one plot (title, axis titles with units, ticks, grid, legend, series)
//! written as a standalone SVG 1.1 document or rasterised to a PNG, without egui and
//! without a GPU, for slides and papers.
//!
//! A [`Figure`] is a plain description of a plot: the app builds one from the series it
//! draws (same names, colours, patterns, markers), the command line from the core's
//! curves. [`Figure::layout`] places it at a size in px; [`Layout::to_px`] and
//! [`Layout::from_px`] are the mapping between data and drawing, the same for both formats.
//!
//! Drawing resolution: coordinates are written in px with two decimals, so a vertex is
//! within 0.005 px of where the layout puts its value; mapped back through
//! [`Layout::from_px`] it reproduces the value within 0.005 px × (data units per px).
//!
//! Text is laid out with the advances of the embedded DejaVu Sans ([`FONT_TTF`]), which
//! the SVG names first in its `font-family` and the PNG draws from its outlines (Latin,
//! Greek, Cyrillic).
//!
//! ```
//! use svme_lab::figure::{Figure, Pattern, Series};
//!
//! let t: Vec<f64> = (0..=100).map(|i| f64::from(i) * 0.6).collect();
//! let fig = Figure::new("Velocity error", "time (s)", "RMS error (u/s)")
//!     .with_series(Series::line("Fixed sample", [0x1f, 0x77, 0xb4], 2.0, Pattern::Solid,
//!         t.iter().map(|&t| [t, 1.0 / (1.0 + t)]).collect()))
//!     .with_series(Series::line("Kalman", [0xd6, 0x27, 0x28], 2.0, Pattern::Dashed,
//!         t.iter().map(|&t| [t, 0.5 / (1.0 + t)]).collect()));
//! let svg = fig.to_svg(1200, 800);
//! assert!(svg.contains("Velocity error"));
//! # #[cfg(feature = "png-figures")]
//! # {
//! let png = fig.to_png(600, 400).expect("a PNG");
//! assert_eq!(&png[1..4], b"PNG");
//! # }
//! ```
//!
//! PNG needs the feature `png-figures` (tiny-skia), which `gui` turns on, and a native
//! target (the browser build saves SVG only).

mod clip;
pub mod errors;
mod layout;
#[cfg(all(feature = "png-figures", not(target_arch = "wasm32")))]
mod png;
mod scene;
mod svg;
mod text;
pub mod ticks;

pub use layout::Layout;
pub use text::FONT_TTF;
pub use ticks::Tick;

/// The largest width or height of a figure, px.
pub const MAX_SIZE_PX: u32 = 16_384;

/// One plot, ready to be drawn at any size.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Shown on top; empty for none.
    pub title: String,
    /// Below the x axis, with its unit, e.g. `"time (s)"`; empty for none.
    pub x_label: String,
    /// Beside the y axis (rotated), with its unit, e.g. `"velocity error (u/s)"`; empty for none.
    pub y_label: String,
    /// A log10 x axis (points with x ≤ 0 are then skipped).
    pub x_log: bool,
    /// A log10 y axis (points with y ≤ 0 are then skipped).
    pub y_log: bool,
    /// Drawn in order: later series on top.
    pub series: Vec<Series>,
    /// The data shown, `[x0, x1, y0, y1]` in data units (values, not logarithms, on log
    /// axes); `None`, or an axis whose bounds are not finite, not increasing or not
    /// positive on a log axis: fit the data with a margin of 5 % of the span on each side.
    pub bounds: Option<[f64; 4]>,
    /// One data unit is as long on both axes (a map, a plan): the shorter range grows
    /// about its middle to the data area's shape (linear axes only).
    pub equal_aspect: bool,
    /// The y axis's ticks as given (a bar chart's categories); `None`: chosen for the range.
    pub y_ticks: Option<Vec<Tick>>,
}

/// One named series of a plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// The legend's text.
    pub name: String,
    /// sRGB colour.
    pub colour: [u8; 3],
    /// How it is drawn.
    pub kind: SeriesKind,
    /// `(x, y)` in data units; for a [`SeriesKind::Band`], `(x, lower)`. A point that is not
    /// finite (or not positive on a log axis) is skipped, and breaks a line there.
    pub points: Vec<[f64; 2]>,
    /// Listed in the legend (one entry per name: the first series of a name gives its sample).
    pub in_legend: bool,
}

/// How a series is drawn.
#[derive(Clone, Debug, PartialEq)]
pub enum SeriesKind {
    /// A line through the points.
    Line {
        /// Stroke width, px.
        width: f32,
        /// Solid or broken.
        pattern: Pattern,
    },
    /// A marker at each point.
    Markers {
        /// Its shape.
        shape: Marker,
        /// Radius, px.
        radius: f32,
        /// Filled, or outlined only.
        filled: bool,
    },
    /// A filled band between `points` (x, lower) and `upper` (one per point).
    Band {
        /// The upper edge, `upper[i]` above `points[i]`; a band is drawn where both are finite.
        upper: Vec<f64>,
        /// Fill opacity, 0…1.
        alpha: f32,
    },
    /// A grid of filled cells (a heat map): cell `(i, j)` spans `x_edges[i] … x_edges[i+1]`
    /// by `y_edges[j] … y_edges[j+1]` and is filled with `colours[j * nx + i]`, where
    /// `nx = x_edges.len() − 1`. The series' `points` are not used.
    Cells {
        /// Cell edges along x, increasing, data units.
        x_edges: Vec<f64>,
        /// Cell edges along y, increasing, data units.
        y_edges: Vec<f64>,
        /// One colour per cell, row by row (x fastest).
        colours: Vec<[u8; 3]>,
    },
}

/// A line's pattern: dash lengths scale with its width.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Pattern {
    /// Unbroken.
    Solid,
    /// Long dashes.
    Dashed,
    /// Dots.
    Dotted,
    /// Dash, dot, dash.
    DashDot,
}

/// A marker's shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Marker {
    /// ●
    Circle,
    /// ◆
    Diamond,
    /// ■
    Square,
    /// ▲
    Triangle,
    /// ▼
    TriangleDown,
    /// ✕ (always outlined)
    Cross,
    /// ＋ (always outlined)
    Plus,
    /// ✳, three strokes (always outlined)
    Asterisk,
}

/// Why a figure could not be rasterised ([`Figure::to_png`], feature `png-figures`).
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum FigureError {
    /// A width or height of zero or above [`MAX_SIZE_PX`].
    #[error("figure size {width_px}×{height_px} px is outside 1…{MAX_SIZE_PX} px")]
    Size {
        /// The width asked for, px.
        width_px: u32,
        /// The height asked for, px.
        height_px: u32,
    },
    /// The PNG encoder failed.
    #[error("PNG encoding failed: {0}")]
    Png(String),
}

impl Pattern {
    /// The SVG `stroke-dasharray` (px, on and off) of a line `width_px` wide; `None` for solid.
    pub fn dash_array(self, width_px: f64) -> Option<Vec<f64>> {
        let w = width_px.max(1.0);
        match self {
            Pattern::Solid => None,
            Pattern::Dashed => Some(vec![5.0 * w, 3.0 * w]),
            Pattern::Dotted => Some(vec![w, 2.0 * w]),
            Pattern::DashDot => Some(vec![5.0 * w, 2.0 * w, w, 2.0 * w]),
        }
    }
}

impl Series {
    /// A line.
    pub fn line(name: impl Into<String>, colour: [u8; 3], width: f32, pattern: Pattern, points: Vec<[f64; 2]>) -> Self {
        Self { name: name.into(), colour, kind: SeriesKind::Line { width, pattern }, points, in_legend: true }
    }

    /// Markers.
    pub fn markers(
        name: impl Into<String>,
        colour: [u8; 3],
        shape: Marker,
        radius: f32,
        filled: bool,
        points: Vec<[f64; 2]>,
    ) -> Self {
        Self { name: name.into(), colour, kind: SeriesKind::Markers { shape, radius, filled }, points, in_legend: true }
    }

    /// A band between `lower` (points `(x, lower)`) and `upper`.
    pub fn band(name: impl Into<String>, colour: [u8; 3], alpha: f32, lower: Vec<[f64; 2]>, upper: Vec<f64>) -> Self {
        Self { name: name.into(), colour, kind: SeriesKind::Band { upper, alpha }, points: lower, in_legend: true }
    }

    /// A heat map of `(x_edges.len() − 1) × (y_edges.len() − 1)` cells, left out of the
    /// legend (a key of swatches names its colours).
    pub fn cells(name: impl Into<String>, x_edges: Vec<f64>, y_edges: Vec<f64>, colours: Vec<[u8; 3]>) -> Self {
        let colour = colours.get(colours.len() / 2).copied().unwrap_or([0x80; 3]);
        Self {
            name: name.into(),
            colour,
            kind: SeriesKind::Cells { x_edges, y_edges, colours },
            points: Vec::new(),
            in_legend: false,
        }
    }

    /// The same series, left out of the legend.
    pub fn hidden_from_legend(mut self) -> Self {
        self.in_legend = false;
        self
    }

    /// The same series, listed in the legend.
    pub fn shown_in_legend(mut self) -> Self {
        self.in_legend = true;
        self
    }
}

impl Figure {
    /// An empty plot with linear axes, fitted to its data.
    pub fn new(title: impl Into<String>, x_label: impl Into<String>, y_label: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_log: false,
            y_log: false,
            series: Vec::new(),
            bounds: None,
            equal_aspect: false,
            y_ticks: None,
        }
    }

    /// The same figure with one more series (drawn on top).
    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// The same figure with log10 axes.
    pub fn with_log_axes(mut self, x_log: bool, y_log: bool) -> Self {
        self.x_log = x_log;
        self.y_log = y_log;
        self
    }

    /// The same figure showing `[x0, x1, y0, y1]`.
    pub fn with_bounds(mut self, bounds: [f64; 4]) -> Self {
        self.bounds = Some(bounds);
        self
    }

    /// Where everything goes at `width_px` × `height_px`, and the data ↔ px mapping.
    pub fn layout(&self, width_px: u32, height_px: u32) -> Layout {
        let first = Layout::new(self, width_px, height_px);
        if !self.equal_aspect || self.x_log || self.y_log {
            return first;
        }
        // Grow the shorter range to the data area's shape; the tick labels of the new
        // ranges move the area by a few px at most, so a second pass settles it.
        let mut fig = self.clone();
        let mut layout = first;
        for _ in 0..2 {
            let [l, t, r, b] = layout.plot_px;
            let (w, h) = ((r - l).max(1.0), (b - t).max(1.0));
            let (xr, yr) = (layout.x_range, layout.y_range);
            let per_px = ((xr[1] - xr[0]) / w).max((yr[1] - yr[0]) / h);
            let (xm, ym) = ((xr[0] + xr[1]) / 2.0, (yr[0] + yr[1]) / 2.0);
            let (hx, hy) = (per_px * w / 2.0, per_px * h / 2.0);
            fig.bounds = Some([xm - hx, xm + hx, ym - hy, ym + hy]);
            layout = Layout::new(&fig, width_px, height_px);
        }
        layout
    }

    /// A standalone SVG 1.1 document of the figure at `width_px` × `height_px`.
    pub fn to_svg(&self, width_px: u32, height_px: u32) -> String {
        let layout = self.layout(width_px, height_px);
        svg::write(&scene::build(self, &layout))
    }

    /// A PNG (8-bit RGBA) of the same drawing as [`Figure::to_svg`] (feature `png-figures`,
    /// on with `gui`).
    #[cfg(all(feature = "png-figures", not(target_arch = "wasm32")))]
    pub fn to_png(&self, width_px: u32, height_px: u32) -> Result<Vec<u8>, FigureError> {
        if !(1..=MAX_SIZE_PX).contains(&width_px) || !(1..=MAX_SIZE_PX).contains(&height_px) {
            return Err(FigureError::Size { width_px, height_px });
        }
        let layout = self.layout(width_px, height_px);
        png::render(&scene::build(self, &layout))
    }

    /// The series named in the legend, one per name, in order.
    pub(crate) fn legend_entries(&self) -> Vec<&Series> {
        let mut seen = std::collections::HashSet::new();
        self.series.iter().filter(|s| s.in_legend && !s.name.is_empty() && seen.insert(s.name.as_str())).collect()
    }
}
