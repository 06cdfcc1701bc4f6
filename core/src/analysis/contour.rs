//! Contour lines of a grid by marching squares, joined into polylines.
//!
//! The grid is `values[iy * nx + ix]` at plot coordinates `(xs[ix], ys[iy])`; a contour
//! vertex lies on a grid edge where linear interpolation between the edge's two values
//! equals the level. Cells with a `NaN` corner are skipped; a saddle cell is resolved by
//! the mean of its corners.

use std::collections::HashMap;

/// A grid edge: horizontal from `(ix, iy)` to `(ix + 1, iy)`, or vertical from `(ix, iy)` to `(ix, iy + 1)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Edge {
    H(usize, usize),
    V(usize, usize),
}

/// The contour lines of `values` at `level`, as polylines of `[x, y]` plot coordinates.
/// A closed line repeats its first point at the end.
pub fn contour_lines(xs: &[f64], ys: &[f64], values: &[f64], level: f64) -> Vec<Vec<[f64; 2]>> {
    let (nx, ny) = (xs.len(), ys.len());
    if nx < 2 || ny < 2 || values.len() != nx * ny || !level.is_finite() {
        return Vec::new();
    }
    let v = |ix: usize, iy: usize| values[iy * nx + ix];
    let point = |e: Edge| -> [f64; 2] {
        let ((ax, ay), (bx, by)) = match e {
            Edge::H(ix, iy) => ((ix, iy), (ix + 1, iy)),
            Edge::V(ix, iy) => ((ix, iy), (ix, iy + 1)),
        };
        let (va, vb) = (v(ax, ay), v(bx, by));
        let t = if vb == va { 0.5 } else { ((level - va) / (vb - va)).clamp(0.0, 1.0) };
        [xs[ax] + t * (xs[bx] - xs[ax]), ys[ay] + t * (ys[by] - ys[ay])]
    };

    let mut segments: Vec<(Edge, Edge)> = Vec::new();
    for iy in 0..ny - 1 {
        for ix in 0..nx - 1 {
            let c = [v(ix, iy), v(ix + 1, iy), v(ix + 1, iy + 1), v(ix, iy + 1)];
            if c.iter().any(|x| !x.is_finite()) {
                continue;
            }
            let bits = c.iter().enumerate().fold(0u8, |acc, (i, &x)| acc | (u8::from(x >= level) << i));
            let (b, r, t, l) = (Edge::H(ix, iy), Edge::V(ix + 1, iy), Edge::H(ix, iy + 1), Edge::V(ix, iy));
            let saddle_high = (c.iter().sum::<f64>() / 4.0) >= level;
            match bits {
                0 | 15 => {}
                1 | 14 => segments.push((l, b)),
                2 | 13 => segments.push((b, r)),
                3 | 12 => segments.push((l, r)),
                4 | 11 => segments.push((r, t)),
                6 | 9 => segments.push((b, t)),
                7 | 8 => segments.push((l, t)),
                // Saddles: corners 0 and 2 high (5) or 1 and 3 high (10).
                5 if saddle_high => segments.extend([(l, t), (b, r)]),
                5 => segments.extend([(l, b), (r, t)]),
                10 if saddle_high => segments.extend([(l, b), (r, t)]),
                _ => segments.extend([(l, t), (b, r)]),
            }
        }
    }
    join(&segments).into_iter().map(|chain| chain.into_iter().map(point).collect()).collect()
}

/// Joins segments that share an edge into chains (each edge has at most two segments).
fn join(segments: &[(Edge, Edge)]) -> Vec<Vec<Edge>> {
    let mut at: HashMap<Edge, Vec<usize>> = HashMap::new();
    for (i, &(a, b)) in segments.iter().enumerate() {
        at.entry(a).or_default().push(i);
        at.entry(b).or_default().push(i);
    }
    let mut used = vec![false; segments.len()];
    let next_from = |e: Edge, used: &[bool]| at.get(&e).and_then(|ids| ids.iter().copied().find(|&i| !used[i]));
    let mut chains = Vec::new();
    // Open chains first (start at an edge with one segment), then closed loops.
    let mut starts: Vec<Edge> = at.iter().filter(|(_, ids)| ids.len() == 1).map(|(&e, _)| e).collect();
    starts.sort_by_key(|e| match *e {
        Edge::H(x, y) => (0, y, x),
        Edge::V(x, y) => (1, y, x),
    });
    let loop_starts: Vec<Edge> = segments.iter().map(|s| s.0).collect();
    for start in starts.into_iter().chain(loop_starts) {
        let Some(mut seg) = next_from(start, &used) else { continue };
        let mut chain = vec![start];
        let mut here = start;
        loop {
            used[seg] = true;
            let (a, b) = segments[seg];
            here = if a == here { b } else { a };
            chain.push(here);
            match next_from(here, &used) {
                Some(s) => seg = s,
                None => break,
            }
        }
        chains.push(chain);
    }
    chains
}
