//! The error view's "by source" mode: each estimator's error from each error source alone
//! (exact, [`crate::analysis::sources`]), built in the update step when the mode is on
//! from the per-source points the recompute held (computing them there took 350 ms at
//! 1 kHz × 60 s with three sources).

use egui_plot::PlotPoint;

use super::state::{Quantity, Scale};
use crate::analysis::sources::SourcesPoint;
use crate::app::results::{Results, SOURCE_POINTS, on_line};
use crate::estimate::EstimatorKind;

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

/// The per-source curves of every estimator of the results (for their scenario), read from
/// what the recompute held: [`Results::sources`] for several sources, the curve's SVME part
/// for one (then that is the one source's part). The points [`on_line`]: the last among
/// them, the end of tracking, is where the budget is read.
pub fn source_series(results: &Results, sc: Scale) -> Vec<SourceSeries> {
    let s = &results.scenario;
    let names: Vec<String> = s.sources().into_iter().map(|src| src.name).collect();
    results
        .curves
        .iter()
        .enumerate()
        .map(|(j, c)| {
            let mut lines: Vec<SourceLines> =
                names.iter().map(|name| SourceLines { name: name.clone(), ..SourceLines::default() }).collect();
            if s.is_single_source() {
                let n = c.points.len();
                for (_, p) in c.points.iter().enumerate().filter(|&(i, _)| on_line(i, n, SOURCE_POINTS)) {
                    let one = SourcesPoint { t_s: p.t_s, sources: vec![p.svme_psin], ..SourcesPoint::default() };
                    push_point(&mut lines, &one, sc);
                }
            } else {
                for p in results.sources.get(j).into_iter().flatten() {
                    push_point(&mut lines, p, sc);
                }
            }
            SourceSeries { kind: Some(c.kind), sources: lines }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::sources::SourcesStream;
    use crate::app::results::compute;
    use crate::app::settings::Settings;
    use crate::estimate::EstimatorSet;
    use crate::model::{Source, SourceModel};

    /// The by-source lines read from the results are those of each estimator's per-source
    /// stream computed here whole (`SourcesStream`, every 1-in-`⌈n/3000⌉` point and the
    /// last), bit for bit: one source and several, tracks shorter and longer than a line.
    #[test]
    fn the_lines_held_are_the_per_source_streams() {
        let mut cases = Vec::new();
        for (rate_hz, t_max_s) in [(10.0, 60.0), (100.0, 60.0), (77.0, 91.0)] {
            let mut settings = Settings { enabled: EstimatorSet::ALL, ..Settings::default() };
            settings.scenario.rate_hz = rate_hz;
            settings.scenario.t_max_s = t_max_s;
            settings.scenario.sigma_n = 0.3;
            cases.push(settings.clone());
            settings.scenario.extra_sources = vec![
                Source::new("drift", SourceModel::GaussMarkov, 20.0, 0.5),
                Source::new("wobble", SourceModel::SinePhase, 9.0, 0.3),
            ];
            cases.push(settings);
        }
        for settings in &cases {
            let results = compute(settings);
            let s = &results.scenario;
            let sc = Scale::of(settings, &results);
            let got = source_series(&results, sc);
            assert_eq!(got.len(), results.curves.len());
            for (series, c) in got.iter().zip(&results.curves) {
                let n_points = s.n_samples() - 1;
                let step = n_points.div_ceil(3000).max(1);
                let mut want: Vec<SourceLines> = series
                    .sources
                    .iter()
                    .map(|l| SourceLines { name: l.name.clone(), ..SourceLines::default() })
                    .collect();
                let every: Vec<SourcesPoint> = SourcesStream::new(s, c.kind).collect();
                assert_eq!(every.len(), n_points);
                for (i, p) in every.iter().enumerate() {
                    if i % step == 0 || i + 1 == n_points {
                        push_point(&mut want, p, sc);
                    }
                }
                assert_eq!(series.sources.len(), s.n_sources());
                for (a, b) in series.sources.iter().zip(&want) {
                    assert_eq!(a.name, b.name);
                    for (la, lb) in a.lines.iter().zip(&b.lines) {
                        assert!(la.len() <= 3001 && la.len() == lb.len(), "{} against {}", la.len(), lb.len());
                        for (pa, pb) in la.iter().zip(lb) {
                            assert_eq!(
                                (pa.x.to_bits(), pa.y.to_bits()),
                                (pb.x.to_bits(), pb.y.to_bits()),
                                "{:?}",
                                c.kind
                            );
                        }
                    }
                }
            }
        }
    }
}
