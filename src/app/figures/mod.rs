//! A plot of the app as a [`Figure`], to save as SVG or PNG for slides and papers: the
//! same series, names, colours, line patterns and markers the view draws, in the current
//! language, on a white page (so in the light theme's colours), over the data range the
//! plot shows now (the user's zoom included). No egui drawing here.

mod budget;
mod errors;
mod paper;
mod plan;
mod sweep;
mod tracks;

use egui::Color32;
use egui_plot::{LineStyle, MarkerShape, PlotPoint};

use super::results::Results;
use super::settings::{FigureFormat, FigureSettings, PlotKey, Settings};
use super::views;
use crate::figure::{Figure, Marker, Pattern, Series};

/// Most pixels of a PNG the app draws (the CLI draws up to 16,384 × 16,384).
pub const MAX_PNG_PIXELS: u64 = 64_000_000;

/// What the figures are drawn from: the settings and every view's state.
pub struct Sources<'a> {
    /// The settings of the frame.
    pub settings: &'a Settings,
    /// The scenario's results.
    pub results: &'a Results,
    /// The tracks view.
    pub tracks: &'a views::tracks::TracksState,
    /// The error view.
    pub errors: &'a views::errors::ErrorsState,
    /// The sweep view.
    pub sweep: &'a views::sweep::SweepState,
    /// The plan view.
    pub plan: &'a views::plan::PlanState,
    /// The Paper view.
    pub paper: &'a views::paper::PaperState,
    /// The budget view.
    pub budget: &'a views::budget::BudgetState,
}

/// Why a figure was not made (worded in the current language when shown).
#[derive(Clone, Debug, PartialEq)]
pub enum FigureProblem {
    /// The plot has nothing to draw yet (no sweep, an invalid radar scenario, …).
    NoData,
    /// A PNG larger than [`MAX_PNG_PIXELS`].
    TooLarge,
    /// PNG in the browser build (it saves SVG only).
    NoPngHere,
    /// The encoder failed.
    Failed(String),
}

/// The figure of `plot` as the app shows it, within `bounds` (`[x0, x1, y0, y1]` in the
/// plot's own units, as its last frame showed them; `None`: fitted to the data).
pub fn figure_of(plot: PlotKey, src: &Sources<'_>, bounds: Option<[f64; 4]>) -> Result<Figure, FigureProblem> {
    let fig = match plot {
        PlotKey::Tracks => tracks::tracks(src),
        PlotKey::TrackErrors => tracks::errors(src),
        PlotKey::Position => errors::quantity(src, views::errors::Quantity::PosN, bounds),
        PlotKey::Velocity => errors::quantity(src, views::errors::Quantity::Vel, bounds),
        PlotKey::Position0 => errors::quantity(src, views::errors::Quantity::Pos0, bounds),
        PlotKey::Cross => errors::quantity(src, views::errors::Quantity::Cross, bounds),
        PlotKey::Nees => errors::nees(src),
        PlotKey::Sweep => sweep::map(src),
        PlotKey::Plan => plan::overview(src),
        PlotKey::PlanZoom => plan::zoom(src),
        PlotKey::Fig3 => paper::fig3(src),
        PlotKey::BudgetPosition => budget::chart(src, false),
        PlotKey::BudgetVelocity => budget::chart(src, true),
    }
    .ok_or(FigureProblem::NoData)?;
    // The sweep's and the NEES plot's own axes are logarithms: the figure's are log axes of the values.
    let bounds = bounds.map(|b| match plot {
        PlotKey::Sweep => sweep::bounds_of(src, b),
        PlotKey::Nees => [b[0], b[1], 10f64.powf(b[2]), 10f64.powf(b[3])],
        _ => b,
    });
    Ok(match bounds {
        Some(b) if b.iter().all(|v| v.is_finite()) => fig.with_bounds(b),
        _ => fig,
    })
}

/// The figure as a file of `how.format` at `how`'s size.
pub fn encode(fig: &Figure, how: FigureSettings) -> Result<Vec<u8>, FigureProblem> {
    let (w, h) = (how.width_px, how.height_px);
    match how.format {
        FigureFormat::Svg => Ok(fig.to_svg(w, h).into_bytes()),
        FigureFormat::Png if u64::from(w) * u64::from(h) > MAX_PNG_PIXELS => Err(FigureProblem::TooLarge),
        FigureFormat::Png => png(fig, w, h),
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn png(fig: &Figure, w: u32, h: u32) -> Result<Vec<u8>, FigureProblem> {
    fig.to_png(w, h).map_err(|e| FigureProblem::Failed(e.to_string()))
}

/// The browser build has no rasteriser (its size budget): SVG only.
#[cfg(target_arch = "wasm32")]
fn png(_fig: &Figure, _w: u32, _h: u32) -> Result<Vec<u8>, FigureProblem> {
    Err(FigureProblem::NoPngHere)
}

/// The file name of a plot's figure: `svme-velocity.svg`.
pub fn file_name(plot: PlotKey, format: FigureFormat) -> String {
    format!("svme-{}.{}", plot.code(), format.extension())
}

/// An egui colour as sRGB on white: a translucent one blended with the page.
pub(crate) fn rgb(c: Color32) -> [u8; 3] {
    let [r, g, b, a] = c.to_srgba_unmultiplied();
    let a = f32::from(a) / 255.0;
    let on_white = |v: u8| (f32::from(v) * a + 255.0 * (1.0 - a)).round() as u8;
    [on_white(r), on_white(g), on_white(b)]
}

/// `c` faded towards the page by `alpha` (0: the page, 1: `c`).
pub(crate) fn faded(c: Color32, alpha: f32) -> [u8; 3] {
    let [r, g, b] = rgb(c);
    let mix = |v: u8| (f32::from(v) * alpha + 255.0 * (1.0 - alpha)).round() as u8;
    [mix(r), mix(g), mix(b)]
}

/// An egui marker as the figure's.
pub(crate) fn marker(m: MarkerShape) -> Marker {
    match m {
        MarkerShape::Diamond => Marker::Diamond,
        MarkerShape::Square => Marker::Square,
        MarkerShape::Up | MarkerShape::Left | MarkerShape::Right => Marker::Triangle,
        MarkerShape::Down => Marker::TriangleDown,
        MarkerShape::Cross => Marker::Cross,
        MarkerShape::Plus => Marker::Plus,
        MarkerShape::Asterisk => Marker::Asterisk,
        MarkerShape::Circle => Marker::Circle,
    }
}

/// An egui line style as the figure's pattern.
pub(crate) fn pattern(s: LineStyle) -> Pattern {
    match s {
        LineStyle::Solid => Pattern::Solid,
        LineStyle::Dashed { .. } => Pattern::Dashed,
        LineStyle::Dotted { .. } => Pattern::Dotted,
    }
}

/// Plot points as the figure's.
pub(crate) fn pts(points: &[PlotPoint]) -> Vec<[f64; 2]> {
    points.iter().map(|p| [p.x, p.y]).collect()
}

/// A marker series left out of the legend (the line of the same name names it).
pub(crate) fn marks(name: &str, colour: Color32, shape: MarkerShape, radius: f32, points: &[PlotPoint]) -> Series {
    let filled = !matches!(shape, MarkerShape::Cross | MarkerShape::Plus | MarkerShape::Asterisk);
    Series::markers(name, rgb(colour), marker(shape), radius, filled, pts(points)).hidden_from_legend()
}

/// A vertical line at `x` over the y range of `fig`'s data (the cursor).
pub(crate) fn v_line(fig: &Figure, name: &str, x: f64, colour: [u8; 3]) -> Series {
    let ys = fig.series.iter().flat_map(|s| s.points.iter().map(|p| p[1])).filter(|y| y.is_finite());
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| (a.min(y), b.max(y)));
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (0.0, 1.0) };
    let pad = 0.05 * (hi - lo).max(1e-300);
    Series::line(name, colour, 1.0, Pattern::Solid, vec![[x, lo - pad], [x, hi + pad]])
}
