//! Which estimators' exact curves coincide to rounding. One then hides the other on the
//! screen, so the error view names them together ("A = B") and draws the later one with
//! markers. It is found with the results, off the frame: deciding it reads every point of
//! two curves, ~15 MB at the live views' largest tracks. Each curve's [`scale`] is taken
//! beside its computation (on its own core), so that what is left is the comparisons.

use crate::analysis::exact::{CurvePoint, ErrorCurves};
use crate::estimate::EstimatorKind;

/// Two curves coincide when every quantity agrees within this fraction of the earlier
/// curve's largest |value| of that quantity, at every sample.
const RELATIVE: f64 = 1e-7;

/// The quantities compared: current and epoch-0 position, velocity, and the total and
/// noise variances of the current position.
fn quantities(p: &CurvePoint) -> [f64; 6] {
    let t = p.total_psin();
    [p.en, p.v, p.e0, t.p11, t.p22, p.noise_psin.p11]
}

/// The largest |value| of each quantity a comparison reads, over a curve.
pub type Scale = [f64; 6];

/// The [`Scale`] of a curve's points.
pub fn scale(points: &[CurvePoint]) -> Scale {
    let mut scale = [0.0f64; 6];
    for p in points {
        for (s, v) in scale.iter_mut().zip(quantities(p)) {
            *s = s.max(v.abs());
        }
    }
    scale
}

/// Whether `b` agrees with `a` (of largest values `scale`) at every sample.
fn agree(a: &[CurvePoint], b: &[CurvePoint], scale: &Scale) -> bool {
    a.len() == b.len()
        && !a.is_empty()
        && a.iter().zip(b).all(|(p, q)| {
            quantities(p)
                .iter()
                .zip(quantities(q))
                .zip(scale)
                .all(|((x, y), s)| (x - y).abs() <= RELATIVE * s + f64::MIN_POSITIVE)
        })
}

/// For each curve, the first earlier one it coincides with, if any.
///
/// `scales[i]` is the [`scale`] of curve `i` (read only for curves that are not copies).
/// `copy_of[j]` is the index of an earlier curve whose points curve `j`'s are a copy of
/// (the same filter computed once, the same bits): its answer follows from that curve's
/// without reading the points again.
pub fn same_as(curves: &[ErrorCurves], scales: &[Scale], copy_of: &[Option<usize>]) -> Vec<Option<EstimatorKind>> {
    let copy = |j: usize| copy_of.get(j).copied().flatten().filter(|&i| i < j);
    let mut out: Vec<Option<EstimatorKind>> = Vec::with_capacity(curves.len());
    for j in 0..curves.len() {
        // A copy coincides with what its original does, else with the original itself
        // (an estimator between the two that coincides with the copy would coincide with
        // the original, and the original's answer is the first such).
        if let Some(i) = copy(j) {
            out.push(out[i].or(Some(curves[i].kind)));
            continue;
        }
        let mut found = None;
        for i in 0..j {
            let original = copy(i).unwrap_or(i);
            let Some(s) = scales.get(original) else { continue };
            if agree(&curves[original].points, &curves[j].points, s) {
                found = Some(curves[i].kind);
                break;
            }
        }
        out.push(found);
    }
    out
}

/// The definition itself, every pair read in full (for tests).
#[cfg(test)]
pub fn by_definition(curves: &[ErrorCurves]) -> Vec<Option<EstimatorKind>> {
    (0..curves.len())
        .map(|j| {
            (0..j)
                .find(|&i| {
                    let s = scale(&curves[i].points);
                    agree(&curves[i].points, &curves[j].points, &s)
                })
                .map(|i| curves[i].kind)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::exact::exact_curves;
    use crate::model::Scenario;

    fn curves(s: &Scenario, kinds: &[EstimatorKind]) -> Vec<ErrorCurves> {
        kinds.iter().map(|&k| exact_curves(s, k)).collect()
    }

    fn scales(curves: &[ErrorCurves]) -> Vec<Scale> {
        curves.iter().map(|c| scale(&c.points)).collect()
    }

    #[test]
    fn the_fixed_sample_and_its_recursion_coincide_and_nothing_else_does() {
        use EstimatorKind::*;
        let s = Scenario::default();
        let kinds = [FixedSample, Recursive, MemoryLimited, Kalman, Augmented, Consider];
        let c = curves(&s, &kinds);
        let got = same_as(&c, &scales(&c), &[None; 6]);
        assert_eq!(got, by_definition(&c));
        // The recursive least-squares fit is the fixed sample computed sample by sample.
        assert_eq!(got[1], Some(FixedSample));
        // The memory-limited filter departs after n_max samples.
        assert_eq!(got[2], None);
    }

    #[test]
    fn a_copy_answers_as_its_original_without_reading_its_points() {
        use EstimatorKind::*;
        let s = Scenario::default();
        let mut c = curves(&s, &[FixedSample, Recursive, MemoryLimited]);
        // Two copies: of the recursive fit (which coincides with the fixed sample) and of
        // the memory-limited filter (which coincides with nothing before it).
        c.push(ErrorCurves { kind: Kalman, points: c[1].points.clone() });
        c.push(ErrorCurves { kind: Consider, points: c[2].points.clone() });
        let copy_of = [None, None, None, Some(1), Some(2)];
        let got = same_as(&c, &scales(&c), &copy_of);
        assert_eq!(got, by_definition(&c));
        assert_eq!(got, vec![None, Some(FixedSample), None, Some(FixedSample), Some(MemoryLimited)]);
        // The copy's points and scale are not read: emptied, the answer is the same.
        let mut hollow = c.clone();
        hollow[3].points.clear();
        hollow[4].points.clear();
        let mut sc = scales(&c);
        sc[3] = [f64::NAN; 6];
        sc[4] = [f64::NAN; 6];
        assert_eq!(same_as(&hollow, &sc, &copy_of), got);
    }

    #[test]
    fn curves_of_different_lengths_or_none_never_coincide() {
        use EstimatorKind::*;
        let s = Scenario::default();
        let c = curves(&s, &[FixedSample, Recursive]);
        let short = ErrorCurves { kind: Recursive, points: c[1].points[..10].to_vec() };
        let two = [c[0].clone(), short];
        assert_eq!(same_as(&two, &scales(&two), &[]), vec![None, None]);
        let empty = ErrorCurves { kind: Recursive, points: Vec::new() };
        let empty0 = ErrorCurves { kind: FixedSample, points: Vec::new() };
        let two = [empty0, empty];
        assert_eq!(same_as(&two, &scales(&two), &[]), vec![None, None]);
    }

    #[test]
    fn a_departure_beyond_the_tolerance_anywhere_is_found() {
        use EstimatorKind::*;
        let s = Scenario::default();
        let c = curves(&s, &[FixedSample, Recursive]);
        let sc = scale(&c[0].points);
        for (at, factor, coincides) in [(0, 2.0, false), (c[1].points.len() - 1, 2.0, false), (5, 0.5e-7, true)] {
            let mut b = c[1].clone();
            // Move one velocity value by `factor` of the scale.
            b.points[at].v += factor * sc[1];
            let two = [c[0].clone(), b];
            let got = same_as(&two, &scales(&two), &[]);
            assert_eq!(got[1].is_some(), coincides, "at {at}, by {factor} of the scale");
        }
    }
}
