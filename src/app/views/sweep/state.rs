//! The sweep view's state: the running job, the last result, its grid in plot and colour
//! coordinates and its contour lines, rebuilt only when the result or the levels change.
//! Errors are kept as they came and put into words when drawn, in the current language.

use super::runner::SweepRunner;
use crate::analysis::contour::contour_lines;
use crate::analysis::sweep::{SweepError, SweepJob, SweepResult, SweepSpec};
use crate::app::i18n::fill;
use crate::app::settings::Settings;

/// Most contour levels drawn at once.
const MAX_LEVELS: usize = 8;

/// What a preview computed while a slider is dragged may take, ms: the map then refreshes
/// more than 10 times a second (issue 17), coarse first, and the full grid follows when
/// the drag stops.
pub const PREVIEW_BUDGET_MS: f64 = 60.0;

/// The coarsest preview axis.
const PREVIEW_MIN_POINTS: usize = 4;

/// Time per unit of [`SweepSpec::cost`] assumed before any sweep was timed, ms (a
/// bias-augmented grid on a slow machine: previews start small and grow once measured).
const DEFAULT_MS_PER_COST: f64 = 4e-4;

/// The sweep's state between frames.
#[derive(Default)]
pub struct SweepState {
    runner: SweepRunner,
    result: Option<SweepResult>,
    started_for: Option<SweepSpec>,
    generation: u64,
    /// Why the sweep could not start.
    pub error: Option<SweepError>,
    /// Why some grid points stay blank.
    pub notice: Option<SweepError>,
    contours: Vec<Contour>,
    contours_for: Option<(Vec<f64>, u64)>,
    grid: Option<Grid>,
    result_generation: u64,
    /// How long the last sweep took, ms.
    pub compute_ms: f64,
    started_at: Option<web_time::Instant>,
    /// The last sweep started was cancelled: the map is of the one before.
    pub cancelled: bool,
    /// The running (or last started) sweep is a coarse preview of `started_for`.
    started_preview: bool,
    /// The result shown is a coarse preview: the full grid `(nx, ny)` follows.
    preview_of: Option<(usize, usize)>,
    /// Measured time per unit of [`SweepSpec::cost`], ms (`None` before a sweep finished).
    ms_per_cost: Option<f64>,
    /// Cost of the running sweep's grid.
    started_cost: f64,
}

/// The spec on a coarser grid whose estimated time is within `budget_ms` at `ms_per_cost`
/// (each axis shrunk by the same factor, at least [`PREVIEW_MIN_POINTS`] points; never
/// finer than the spec itself). `None` when the full grid is already within the budget.
pub fn preview_spec(spec: &SweepSpec, ms_per_cost: f64, budget_ms: f64) -> Option<SweepSpec> {
    let full_ms = spec.cost() * ms_per_cost;
    // Also `None` for a NaN estimate (nothing to size a preview by).
    if full_ms.is_nan() || full_ms <= budget_ms {
        return None;
    }
    // A grid of cells computed on their own costs ∝ nx·ny: shrink both axes by
    // √(budget / estimate). Where lines are reused it shrinks more slowly, so shrink on
    // until the estimate is within the budget or both axes are at their least.
    let mut f = (budget_ms / full_ms).sqrt();
    let shrink = |n: usize, f: f64| ((n as f64 * f).floor() as usize).clamp(PREVIEW_MIN_POINTS.min(n), n);
    let mut coarse = spec.clone();
    for _ in 0..24 {
        coarse.x.n = shrink(spec.x.n, f);
        coarse.y.n = shrink(spec.y.n, f);
        let least = coarse.x.n == PREVIEW_MIN_POINTS.min(spec.x.n) && coarse.y.n == PREVIEW_MIN_POINTS.min(spec.y.n);
        if least || coarse.cost() * ms_per_cost <= budget_ms {
            break;
        }
        f *= 0.8;
    }
    (coarse.x.n < spec.x.n || coarse.y.n < spec.y.n).then_some(coarse)
}

/// The last result in plot and colour coordinates, rebuilt only for a new result or a
/// change of colour scale (not every frame).
pub struct Grid {
    generation: u64,
    log_wanted: bool,
    /// Plot coordinates of the grid columns and rows.
    pub cx: Vec<f64>,
    /// Rows.
    pub cy: Vec<f64>,
    /// Cell width and height in plot coordinates.
    pub cell: [f64; 2],
    /// Colour coordinate of every cell (the value, or its log10), `NaN` where undefined.
    pub coords: Vec<f64>,
    /// Colour-scale range.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
    /// The log scale is in use (it needs positive values).
    pub log: bool,
}

impl Grid {
    fn of(r: &SweepResult, generation: u64, log_wanted: bool) -> Self {
        let cx: Vec<f64> = r.xs.iter().map(|&v| r.spec.x.coord(v)).collect();
        let cy: Vec<f64> = r.ys.iter().map(|&v| r.spec.y.coord(v)).collect();
        let step = |c: &[f64]| match (c.first(), c.last()) {
            (Some(a), Some(b)) if c.len() > 1 => (b - a) / (c.len() - 1) as f64,
            _ => 1.0,
        };
        let cell = [step(&cx), step(&cy)];
        // The log scale needs positive values; fall back to linear otherwise.
        let log = log_wanted && r.values.iter().any(|&v| v > 0.0);
        let coords: Vec<f64> = r.values.iter().map(|&v| colour_coord(v, log)).collect();
        let finite = coords.iter().copied().filter(|v| v.is_finite());
        let (mut lo, mut hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
        if !(lo.is_finite() && hi.is_finite()) {
            (lo, hi) = (0.0, 1.0);
        }
        if hi - lo < 1e-12 * hi.abs().max(1e-300) {
            (lo, hi) = (lo - 0.5, hi + 0.5);
        }
        Self { generation, log_wanted, cx, cy, cell, coords, lo, hi, log }
    }

    /// The grid point `(ix, iy)` whose cell holds a plot position.
    pub fn cell_at(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        let (x0, y0) = (*self.cx.first()?, *self.cy.first()?);
        let ix = ((x - x0) / self.cell[0]).round();
        let iy = ((y - y0) / self.cell[1]).round();
        let inside = (0.0..self.cx.len() as f64).contains(&ix) && (0.0..self.cy.len() as f64).contains(&iy);
        inside.then_some((ix as usize, iy as usize))
    }
}

/// The lines of one contour level.
pub struct Contour {
    /// The level, in the metric's unit.
    pub level: f64,
    /// Its lines, in plot coordinates.
    pub lines: Vec<Vec<[f64; 2]>>,
}

/// The sweep of these settings. Sweeping `Tn` moves the tracking time with it when the
/// scenario tracks over exactly one `Tn` (the paper's setting).
pub fn spec_of(settings: &Settings) -> SweepSpec {
    let sc = &settings.scenario;
    settings.sweep.study.spec(sc, (sc.t_max_s - sc.tn_s).abs() <= 1e-9 * sc.tn_s)
}

/// The spec with the swept parameters of the base set to fixed values: two specs with the
/// same key give the same grid (clicking a grid point then does not recompute).
fn key_of(spec: &SweepSpec) -> SweepSpec {
    SweepSpec { base: spec.scenario_at(spec.x.lo, spec.y.lo), ..spec.clone() }
}

impl SweepState {
    /// Counts the results received (the map refits when it changes).
    pub fn results_received(&self) -> u64 {
        self.result_generation
    }

    /// Starts a sweep when its description changed, collects finished results, and
    /// rebuilds the grid and the contours they need. While a widget is dragged (a
    /// side-panel slider), the sweep is a coarse preview sized to refresh the map at least
    /// 10 times a second; the full grid follows when the drag stops.
    pub fn update(&mut self, settings: &Settings, ctx: &egui::Context) {
        self.update_with(settings, ctx, ctx.dragged_id().is_some());
    }

    /// [`Self::update`] with the drag state given (the tests drive it).
    pub fn update_with(&mut self, settings: &Settings, ctx: &egui::Context, dragging: bool) {
        let key = key_of(&spec_of(settings));
        let changed = self.started_for.as_ref() != Some(&key);
        let preview_running = self.started_preview && self.runner.is_running();
        if changed && dragging {
            // A running preview finishes first (restarting it every frame of a drag would
            // never show anything); the next one takes the latest settings.
            if !preview_running {
                self.start(key, true);
            }
        } else if changed || (!dragging && self.started_preview) {
            self.start(key, false);
        }
        if let Some((generation, result)) = self.runner.poll(8.0) {
            if generation == self.generation {
                self.compute_ms = self.started_at.map_or(0.0, |t| t.elapsed().as_secs_f64() * 1e3);
                if self.started_cost > 0.0 && self.compute_ms > 0.0 {
                    self.ms_per_cost = Some(self.compute_ms / self.started_cost);
                }
                let full = self.started_for.as_ref().map(|k| (k.x.n, k.y.n));
                let grid = (result.xs.len(), result.ys.len());
                self.preview_of = full.filter(|&f| self.started_preview && f != grid);
                self.result = Some(result);
                self.result_generation += 1;
            }
        }
        if self.runner.is_running() || (self.started_preview && !dragging) {
            ctx.request_repaint();
        }
        self.refresh_grid(settings.sweep.log_colour);
        self.refresh_contours(&settings.sweep.study.levels);
    }

    /// Starts the sweep of `key`, or while dragging a coarse preview of it.
    fn start(&mut self, key: SweepSpec, preview: bool) {
        self.started_for = Some(key.clone());
        self.runner.cancel();
        let coarse = if preview {
            preview_spec(&key, self.ms_per_cost.unwrap_or(DEFAULT_MS_PER_COST), PREVIEW_BUDGET_MS)
        } else {
            None
        };
        self.started_preview = preview;
        let spec = coarse.unwrap_or_else(|| key.clone());
        self.started_cost = spec.cost();
        match SweepJob::new(spec) {
            Ok(job) => {
                self.error = None;
                // Grid points outside the scenario's ranges stay blank; say why.
                self.notice = key.validate().err();
                self.generation += 1;
                self.started_at = Some(web_time::Instant::now());
                self.cancelled = false;
                self.runner.start(job, self.generation);
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// The map shown is a coarse preview (computed while dragging) of a full grid of
    /// `(nx, ny)` points, which follows when the drag stops.
    pub fn preview_of(&self) -> Option<(usize, usize)> {
        self.preview_of
    }

    /// Sets the measured time per unit of sweep cost, ms (the tests size previews with it).
    #[doc(hidden)]
    pub fn set_ms_per_cost(&mut self, ms: f64) {
        self.ms_per_cost = Some(ms);
    }

    /// The running sweep is a preview.
    pub fn is_preview_running(&self) -> bool {
        self.started_preview && self.runner.is_running()
    }

    /// Stops the running sweep; the last complete map stays, marked as of earlier settings.
    pub fn cancel(&mut self) {
        if self.runner.is_running() {
            self.runner.cancel();
            self.cancelled = true;
        }
    }

    /// The last finished sweep.
    pub fn result(&self) -> Option<&SweepResult> {
        self.result.as_ref()
    }

    /// The last finished sweep in plot and colour coordinates.
    pub fn grid(&self) -> Option<&Grid> {
        self.grid.as_ref()
    }

    /// The contour lines of the valid levels.
    pub fn contours(&self) -> &[Contour] {
        &self.contours
    }

    /// Is a sweep being computed?
    pub fn is_running(&self) -> bool {
        self.runner.is_running()
    }

    /// Grid points done and in all, of the running sweep.
    pub fn progress(&self) -> (usize, usize) {
        self.runner.progress()
    }

    fn refresh_grid(&mut self, log_wanted: bool) {
        let fresh =
            self.grid.as_ref().is_some_and(|g| g.generation == self.result_generation && g.log_wanted == log_wanted);
        if !fresh {
            self.grid = self.result.as_ref().map(|r| Grid::of(r, self.result_generation, log_wanted));
        }
    }

    fn refresh_contours(&mut self, levels: &[f64]) {
        let key = (levels.to_vec(), self.result_generation);
        if self.contours_for.as_ref() == Some(&key) {
            return;
        }
        let values = levels;
        self.contours = match (&self.result, &self.grid) {
            (Some(r), Some(g)) => values
                .iter()
                .map(|&level| Contour { level, lines: contour_lines(&g.cx, &g.cy, &r.values, level) })
                .collect(),
            _ => Vec::new(),
        };
        self.contours_for = Some(key);
    }
}

/// Parses the contour levels: numbers separated by commas, semicolons or spaces. Returns
/// the valid levels (at most [`MAX_LEVELS`]) and a message for each bad entry.
pub fn parse_levels(text: &str) -> (Vec<f64>, Vec<String>) {
    let mut levels = Vec::new();
    let mut bad = Vec::new();
    for token in text.split([',', ';', ' ']).map(str::trim).filter(|t| !t.is_empty()) {
        match token.parse::<f64>() {
            Ok(v) if v.is_finite() && levels.len() < MAX_LEVELS => levels.push(v),
            Ok(v) if v.is_finite() => {
                bad.push(fill("'{token}': at most {max} levels", &[("token", &token), ("max", &MAX_LEVELS)]));
            }
            _ => bad.push(fill("'{token}' is not a number", &[("token", &token)])),
        }
    }
    (levels, bad)
}

/// Colour-scale coordinate of a value: the value, or its logarithm (`NaN` if not positive).
pub(super) fn colour_coord(v: f64, log: bool) -> f64 {
    if !log {
        v
    } else if v > 0.0 {
        v.log10()
    } else {
        f64::NAN
    }
}
