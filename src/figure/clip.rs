//! Clipping of lines and polygons to a rectangle (Liang–Barsky, Sutherland–Hodgman), so
//! that far-off points never reach the writer as huge coordinates. The drawing clips
//! again to the data area exactly (an SVG `<clipPath>`, the PNG's mask).

/// A point in px.
pub(crate) type P = (f64, f64);

/// `[left, top, right, bottom]`, px.
pub(crate) type Rect = [f64; 4];

/// The part of the segment `a`–`b` inside `r`, as parameters `(t0, t1)` along it.
fn segment(a: P, b: P, r: Rect) -> Option<(f64, f64)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-dx, a.0 - r[0]), (dx, r[2] - a.0), (-dy, a.1 - r[1]), (dy, r[3] - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

/// A line through `points` (`None`: a gap) cut to `r`: the runs of at least two vertices
/// inside. Vertices inside are kept exactly; a run entering or leaving `r` gets the
/// crossing point.
pub(crate) fn polyline(points: &[Option<P>], r: Rect) -> Vec<Vec<P>> {
    let mut runs = Vec::new();
    let mut run: Vec<P> = Vec::new();
    let flush = |run: &mut Vec<P>, runs: &mut Vec<Vec<P>>| {
        if run.len() >= 2 {
            runs.push(std::mem::take(run));
        } else {
            run.clear();
        }
    };
    let mut prev: Option<P> = None;
    for &p in points {
        match (prev, p) {
            (Some(a), Some(b)) => match segment(a, b, r) {
                Some((t0, t1)) => {
                    let at = |t: f64| {
                        if t == 0.0 {
                            a
                        } else if t == 1.0 {
                            b
                        } else {
                            (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
                        }
                    };
                    if t0 > 0.0 {
                        flush(&mut run, &mut runs);
                    }
                    if run.is_empty() {
                        run.push(at(t0));
                    }
                    run.push(at(t1));
                    if t1 < 1.0 {
                        flush(&mut run, &mut runs);
                    }
                }
                None => flush(&mut run, &mut runs),
            },
            _ => flush(&mut run, &mut runs),
        }
        prev = p;
    }
    flush(&mut run, &mut runs);
    runs
}

/// The polygon `points` cut to `r` (Sutherland–Hodgman); empty if nothing is inside.
pub(crate) fn polygon(points: &[P], r: Rect) -> Vec<P> {
    let mut poly = points.to_vec();
    // Each edge: is a point inside, and where the segment a–b crosses it.
    type Inside = fn(P, Rect) -> bool;
    type Cross = fn(P, P, Rect) -> P;
    let edges: [(Inside, Cross); 4] = [
        (|p, r| p.0 >= r[0], |a, b, r| (r[0], a.1 + (b.1 - a.1) * (r[0] - a.0) / (b.0 - a.0))),
        (|p, r| p.0 <= r[2], |a, b, r| (r[2], a.1 + (b.1 - a.1) * (r[2] - a.0) / (b.0 - a.0))),
        (|p, r| p.1 >= r[1], |a, b, r| (a.0 + (b.0 - a.0) * (r[1] - a.1) / (b.1 - a.1), r[1])),
        (|p, r| p.1 <= r[3], |a, b, r| (a.0 + (b.0 - a.0) * (r[3] - a.1) / (b.1 - a.1), r[3])),
    ];
    for (inside, cross) in edges {
        let Some(&last) = poly.last() else { return poly };
        let mut out = Vec::with_capacity(poly.len() + 4);
        let mut a = last;
        for &b in &poly {
            match (inside(a, r), inside(b, r)) {
                (true, true) => out.push(b),
                (true, false) => out.push(cross(a, b, r)),
                (false, true) => {
                    out.push(cross(a, b, r));
                    out.push(b);
                }
                (false, false) => {}
            }
            a = b;
        }
        poly = out;
    }
    poly
}

#[cfg(test)]
mod tests {
    use super::*;

    const R: Rect = [0.0, 0.0, 10.0, 10.0];

    #[test]
    fn a_line_inside_is_kept_exactly_and_gaps_break_it() {
        let pts = [Some((1.0, 1.0)), Some((2.0, 3.0)), None, Some((4.0, 4.0)), Some((5.0, 5.0))];
        assert_eq!(polyline(&pts, R), vec![vec![(1.0, 1.0), (2.0, 3.0)], vec![(4.0, 4.0), (5.0, 5.0)]]);
    }

    #[test]
    fn a_line_leaving_and_reentering_is_cut_at_the_edge() {
        let pts = [Some((5.0, 5.0)), Some((5.0, 15.0)), Some((7.0, 5.0))];
        let runs = polyline(&pts, R);
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0], vec![(5.0, 5.0), (5.0, 10.0)]);
        assert_eq!(runs[1][1], (7.0, 5.0));
        assert!((runs[1][0].1 - 10.0).abs() < 1e-12);
    }

    #[test]
    fn a_polygon_is_cut_to_the_rectangle() {
        let poly = polygon(&[(-5.0, 5.0), (5.0, -5.0), (15.0, 5.0), (5.0, 15.0)], R);
        assert!(poly.iter().all(|p| (0.0..=10.0).contains(&p.0) && (0.0..=10.0).contains(&p.1)));
        assert!(polygon(&[(20.0, 20.0), (30.0, 20.0), (30.0, 30.0)], R).is_empty());
    }
}
