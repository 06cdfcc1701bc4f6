//! The error budget: several error sources at once (issue 16). Every expected value is
//! computed here independently (the single-source filters, a direct sum, quadrature over
//! the phase, a Monte Carlo), never read back from the code under test's own output.

use svme_lab::analysis::exact::{CurveStream, exact_curves};
use svme_lab::analysis::sources::{SourcesStream, sources_at};
use svme_lab::estimate::EstimatorKind;
use svme_lab::estimate::filter::Sym2;
use svme_lab::model::{Calibration, Scenario, Source, SourceModel, SvmeModel};

fn close(a: f64, b: f64, rel: f64, scale: f64) -> bool {
    (a - b).abs() <= rel * scale.abs().max(a.abs()).max(b.abs()) + 1e-300
}

/// Entry by entry within `rel` of a scale `[s11, s22]` (an envelope of the curve: entries
/// cross zero, where a change relative to the entry itself means nothing).
fn sym_close_to(a: &Sym2, b: &Sym2, rel: f64, scale: [f64; 2]) -> bool {
    let s12 = (scale[0] * scale[1]).sqrt();
    close(a.p11, b.p11, rel, scale[0]) && close(a.p22, b.p22, rel, scale[1]) && close(a.p12, b.p12, rel, s12)
}

fn envelope<'a>(points: impl IntoIterator<Item = &'a Sym2>) -> [f64; 2] {
    points.into_iter().fold([0.0, 0.0], |e, p| [e[0].max(p.p11.abs()), e[1].max(p.p22.abs())])
}

fn base(svme: SvmeModel) -> Scenario {
    Scenario { svme, sigma_n: 0.4, tn_s: 30.0, t_max_s: 30.0, rate_hz: 4.0, ..Scenario::default() }
}

/// The multi-source filters and propagation, given one classic source, agree with the
/// single-source code (an independent implementation: 3-state UD filter, its own propagation).
#[test]
fn general_path_with_one_source_matches_the_single_source_code() {
    for svme in SvmeModel::ALL {
        for (q, cal) in [(0.0, None), (1e-3, Some(Calibration { rate_hz: 0.5, sigma: 0.1 }))] {
            let mut s = base(svme);
            s.estimators.q = q;
            s.estimators.calibration = cal;
            for kind in EstimatorKind::ALL {
                let old: Vec<_> = CurveStream::new(&s, kind).map(|p| p.point).collect();
                let new: Vec<_> = SourcesStream::general(&s, kind).collect();
                assert_eq!(old.len(), new.len());
                // Against the total's envelope: an unobservable direction (a constant SVME in
                // the augmented filter) leaves an SVME part of rounding size.
                let totals: Vec<Sym2> = old.iter().map(|p| p.total_psin()).collect();
                let (es, en, er) =
                    (envelope(&totals), envelope(&totals), envelope(old.iter().map(|p| &p.reported_psin)));
                for (o, n) in old.iter().zip(&new) {
                    assert_eq!(o.t_s, n.t_s);
                    let svme_part = n.sources[0];
                    let what = format!("{svme:?} {kind:?} q={q} t={}", o.t_s);
                    assert!(
                        sym_close_to(&o.svme_psin, &svme_part, 1e-9, es),
                        "{what}: {:?} vs {svme_part:?}",
                        o.svme_psin
                    );
                    assert!(sym_close_to(&o.noise_psin, &n.noise, 1e-9, en), "{what}: noise");
                    assert!(sym_close_to(&o.reported_psin, &n.reported, 1e-9, er), "{what}: reported");
                }
            }
        }
    }
}
