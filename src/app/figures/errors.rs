//! The error view's plots as figures: per estimator the total (solid), SVME (dashed) and
//! noise (dotted) parts with its marker, the paper's curve, the Monte Carlo with its band,
//! the stretches rounding decides; and the NEES plot.

use egui::Color32;

use super::{Sources, faded, marks, pts, rgb};
use crate::app::i18n::{fill, t};
use crate::app::style;
use crate::app::views::errors::{NEES_TITLE, Quantity, titles};
use crate::figure::{Figure, Pattern, Series};

/// Ink of the pattern key and of the paper's curve on white.
const INK: Color32 = Color32::from_gray(20);
/// The key's grey.
const KEY: [u8; 3] = [0x44, 0x44, 0x44];

/// One of the four error plots.
pub(super) fn quantity(src: &Sources<'_>, q: Quantity, bounds: Option<[f64; 4]>) -> Option<Figure> {
    let state = src.errors;
    let sc = state.scale?;
    let st = src.settings;
    let (title, _) = titles(q, sc);
    let x_label = if sc.normalised { t("t / Tn") } else { t("tracking time t (s)") };
    let mut fig = Figure::new(t(title), x_label, t(y_title(q, sc.normalised)));
    let series = &state.series;
    let shown = |k: crate::estimate::EstimatorKind| !st.hidden.contains(&k);
    for es in &series.estimators {
        let Some(kind) = es.kind.filter(|&k| shown(k)) else { continue };
        let c = es.of(q);
        let col = style::colour(kind);
        let name = match es.same_as {
            Some(other) => fill("{a} = {b} (rings)", &[("a", &t(style::short(kind))), ("b", &t(style::short(other)))]),
            None => t(style::short(kind)).to_owned(),
        };
        for (on, data, width, pattern) in [
            (st.show_total, &c.total, 2.0, Pattern::Solid),
            (st.show_svme, &c.svme, 1.5, Pattern::Dashed),
            (st.show_noise, &c.noise, 1.5, Pattern::Dotted),
        ] {
            if on {
                fig.series.push(Series::line(&name, rgb(col), width, pattern, pts(data)));
            }
        }
        fig.series.push(marks(&name, col, style::marker(kind), 4.0, &c.markers));
        if es.same_as.is_some() {
            let on = if st.show_total { &c.total } else { &c.svme };
            let every = (on.len() / 24).max(1);
            let rings: Vec<[f64; 2]> = on.iter().step_by(every).map(|p| [p.x, p.y]).collect();
            let ring = Series::markers(&name, rgb(col), crate::figure::Marker::Circle, 4.5, false, rings);
            fig.series.push(ring.hidden_from_legend());
        }
    }
    let paper = &series.paper[q as usize];
    if st.show_paper && !paper.is_empty() {
        fig.series.push(Series::line(t("paper (continuous, SVME)"), rgb(INK), 1.5, Pattern::Solid, pts(paper)));
    }
    if matches!(q, Quantity::PosN | Quantity::Vel) {
        mc_series(&mut fig, src, q);
    }
    unreliable(&mut fig, src, bounds.map_or(state.y_range[q as usize], |b| [b[2], b[3]]));
    for (on, name, width, pattern) in [
        (st.show_total, "total", 2.0, Pattern::Solid),
        (st.show_svme, "SVME part", 1.5, Pattern::Dashed),
        (st.show_noise, "noise part", 1.5, Pattern::Dotted),
    ] {
        if on {
            fig.series.push(Series::line(t(name), KEY, width, pattern, Vec::new()));
        }
    }
    Some(fig)
}

/// The y axis's title with its unit (the view shows the unit alone, under the plot's title).
fn y_title(q: Quantity, normalised: bool) -> &'static str {
    match (q, normalised) {
        (_, true) => "normalised error (per unit, see the title)",
        (Quantity::Pos0, false) => "RMS position error at epoch 0 (u)",
        (Quantity::PosN, false) => "RMS position error (u)",
        (Quantity::Vel, false) => "RMS velocity error (u/s)",
        (Quantity::Cross, false) => "cross term ψ0₁₂ (u²/s)",
    }
}

/// The Monte Carlo RMS (diamonds) with its 95 % band, faded when it is of earlier settings.
fn mc_series(fig: &mut Figure, src: &Sources<'_>, q: Quantity) {
    let series = &src.errors.series;
    let mut any = false;
    for m in &series.mc {
        let Some(kind) = m.kind.filter(|k| !src.settings.hidden.contains(k)) else { continue };
        let col = style::colour(kind);
        let alpha = if series.mc_stale { 0.35 } else { 1.0 };
        let (points, lo, hi) = match q {
            Quantity::PosN => (&m.pos, &m.pos_lo, &m.pos_hi),
            _ => (&m.vel, &m.vel_lo, &m.vel_hi),
        };
        let name = t(style::short(kind));
        let lower: Vec<[f64; 2]> = m.t.iter().zip(lo).map(|(&t, &y)| [t, y]).collect();
        fig.series.push(Series::band(name, faded(col, alpha), 0.18, lower, hi.clone()).hidden_from_legend());
        let dots = Series::markers(name, faded(col, alpha), crate::figure::Marker::Diamond, 3.0, true, pts(points));
        fig.series.push(dots.hidden_from_legend());
        any = true;
    }
    if any {
        let key = t("Monte Carlo RMS with its 95 % band");
        fig.series.push(Series::markers(key, KEY, crate::figure::Marker::Diamond, 3.0, true, Vec::new()));
    }
}

/// Shades the stretches where rounding decides a shown estimator's curve, over `y`.
fn unreliable(fig: &mut Figure, src: &Sources<'_>, [y0, y1]: [f64; 2]) {
    for u in src.errors.series.unreliable.iter().filter(|u| !src.settings.hidden.contains(&u.kind)) {
        let name = fill("rounding decides the shaded part ({name})", &[("name", &t(style::short(u.kind)))]);
        for &[a, b] in &u.spans {
            let band = Series::band(&name, rgb(style::colour(u.kind)), 0.12, vec![[a, y0], [b, y0]], vec![y1, y1]);
            fig.series.push(band);
        }
    }
}

/// The mean NEES of every Monte Carlo with its χ² band, on a log axis.
pub(super) fn nees(src: &Sources<'_>) -> Option<Figure> {
    let series = &src.errors.series;
    let sc = src.errors.scale?;
    let x_label = if sc.normalised { t("t / Tn") } else { t("tracking time t (s)") };
    let mut fig = Figure::new(t(NEES_TITLE), x_label, t("mean NEES")).with_log_axes(false, true);
    let pow = |v: &f64| 10f64.powf(*v);
    for m in &series.mc {
        let Some(kind) = m.kind.filter(|k| !src.settings.hidden.contains(k)) else { continue };
        let alpha = if series.mc_stale { 0.35 } else { 1.0 };
        // The χ² limits depend on the number of runs alone: one band for all.
        if !fig.series.iter().any(|s| matches!(s.kind, crate::figure::SeriesKind::Band { .. })) {
            let lower: Vec<[f64; 2]> = m.t.iter().zip(&m.nees_lo).map(|(&t, y)| [t, pow(y)]).collect();
            let upper: Vec<f64> = m.nees_hi.iter().map(pow).collect();
            fig.series.push(Series::band(t("χ² 95 % band"), [0x80; 3], 0.25, lower, upper));
        }
        let line: Vec<[f64; 2]> = m.nees.iter().map(|p| [p.x, pow(&p.y)]).collect();
        let col = faded(style::colour(kind), alpha);
        fig.series.push(Series::line(t(style::short(kind)), col, 2.0, Pattern::Solid, line));
    }
    if series.mc.is_empty() {
        return None;
    }
    Some(fig)
}
