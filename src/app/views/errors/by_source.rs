//! The error view's "by source" mode: each estimator's error from each error source alone
//! (exact, [`crate::analysis::sources`]), built in the update step when the mode is on.

use egui_plot::PlotPoint;

use super::state::{Quantity, Scale};
use crate::analysis::sources::{SourcesPoint, SourcesStream};
use crate::app::results::Results;
use crate::estimate::EstimatorKind;

/// Most points of a plotted line.
const MAX_LINE_POINTS: usize = 3000;

/// One source's curves of one estimator.
#[derive(Clone, Debug, Default)]
pub struct SourceLines {
    /// The source's name.
    pub name: String,
    /// Its RMS error of each quantity (the cross term: its covariance), in
    /// [`Quantity::ALL`] order, in the plots' units.
    pub lines: [Vec<PlotPoint>; 4],
}

impl SourceLines {
    /// The line of one quantity.
    pub fn of(&self, q: Quantity) -> &[PlotPoint] {
        &self.lines[q as usize]
    }
}

/// One estimator's curves per source.
#[derive(Clone, Debug, Default)]
pub struct SourceSeries {
    /// The estimator.
    pub kind: Option<EstimatorKind>,
    /// Per source, in the scenario's order.
    pub sources: Vec<SourceLines>,
}

fn rms(var: f64) -> f64 {
    var.max(0.0).sqrt()
}

/// Appends one point of every source's four lines.
fn push_point(lines: &mut [SourceLines], p: &SourcesPoint, sc: Scale) {
    let x = p.t_s / sc.t;
    for (l, cov) in lines.iter_mut().zip(&p.sources) {
        let at0 = cov.to_epoch0(p.t_s);
        let values = [rms(at0.p11) / sc.pos, rms(cov.p11) / sc.pos, rms(cov.p22) / sc.vel, at0.p12 * sc.cross];
        for (line, v) in l.lines.iter_mut().zip(values) {
            line.push(PlotPoint::new(x, v));
        }
    }
}

/// The per-source curves of every estimator of the results (for their scenario).
pub fn source_series(results: &Results, sc: Scale) -> Vec<SourceSeries> {
    let s = &results.scenario;
    let names: Vec<String> = s.sources().into_iter().map(|src| src.name).collect();
    let n_points = s.n_samples().saturating_sub(1);
    let step = n_points.div_ceil(MAX_LINE_POINTS).max(1);
    results
        .curves
        .iter()
        .map(|c| {
            let mut lines: Vec<SourceLines> =
                names.iter().map(|name| SourceLines { name: name.clone(), ..SourceLines::default() }).collect();
            let mut last = None;
            for (i, p) in SourcesStream::new(s, c.kind).enumerate() {
                if i % step == 0 {
                    push_point(&mut lines, &p, sc);
                    last = None;
                } else {
                    last = Some(p);
                }
            }
            // The last sample always: the end of tracking is where the budget is read.
            if let Some(p) = last {
                push_point(&mut lines, &p, sc);
            }
            SourceSeries { kind: Some(c.kind), sources: lines }
        })
        .collect()
}
