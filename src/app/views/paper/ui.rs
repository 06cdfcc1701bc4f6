//! The Paper view: the paper's equations as printed and as corrected (from
//! `paper::errata`, the source of `docs/errata.md` too), and its Fig. 3 with the
//! conclusion's figures computed live for the current `Tn` and sample rate.

use std::sync::OnceLock;

use egui::text::{LayoutJob, TextFormat};
use egui::{Color32, FontId, RichText, Stroke, Ui};
use egui_plot::{Corner, Line, LineStyle, Plot, PlotPoints};

use super::state::{Fig3, PaperState};
use crate::analysis::conclusions::{
    Conclusions, PAPER_LATE_RATE, PAPER_LATE_S, PAPER_MAX_POSITION, PAPER_MAX_RATE, tn_for_rate_claim_s,
};
use crate::app::highlight::{self, Target};
use crate::app::i18n::{Lang, fill, lang, scenario_error, t};
use crate::app::settings::{PaperPage, PlotKey, Settings, View};
use crate::app::style;
use crate::app::views::{Changes, ViewCtx};
use crate::estimate::{EstimatorKind, EstimatorSet};
use crate::paper::diff::{Run, diff};
use crate::paper::errata::EQUATIONS;

/// Draws the view.
pub fn ui(ui: &mut Ui, cx: &ViewCtx<'_>, state: &PaperState, out: &mut Changes) {
    let settings = &mut out.settings;
    ui.horizontal(|ui| {
        ui.selectable_value(&mut settings.paper_page, PaperPage::Equations, t("Equations and errata"))
            .on_hover_text(t("Equations 1–13 and the ψn lines: as printed, as corrected, what was wrong"));
        ui.selectable_value(&mut settings.paper_page, PaperPage::Figure, t("Fig. 3 and the conclusion")).on_hover_text(
            t("The three curves of Fig. 3 and the conclusion's figures, computed for the current Tn and rate"),
        );
        ui.selectable_value(&mut settings.paper_page, PaperPage::Stability, t("When rounding decides a curve"))
            .on_hover_text(t(
                "Why the consider filter's curve is decided by rounding when σ_am ≫ σ_n, with two scenarios to compare",
            ));
    });
    ui.weak(t("I.O. Kovalenko, A.I. Kovalenko, O.M. Mykhailutin, S.M. Pyskunov, “The influence of measurement errors on the estimates of target trajectory parameters”. Every correction is derived in docs/errata.md."));
    ui.separator();
    match cx.settings.paper_page {
        PaperPage::Equations => equations_ui(ui),
        PaperPage::Figure => {
            if let Some(e) = &state.problem {
                ui.colored_label(
                    ui.visuals().error_fg_color,
                    fill(
                        "⚠ Fig. 3 (sine SVME over one Tn) is not drawn for these settings: {e}",
                        &[("e", &scenario_error(e))],
                    ),
                );
            }
            let fit = style::Fit::of(state.generation(), cx.reset);
            figure_ui(ui, state.fig3(), fit, cx.highlight, cx.layout.single);
        }
        PaperPage::Stability => stability_ui(ui, &mut out.settings),
    }
}

/// The teaching note on the consider filter's instability (`paper::stability`), with the
/// two lecture scenarios one click away.
fn stability_ui(ui: &mut Ui, settings: &mut Settings) {
    use crate::paper::stability;
    let uk = lang() == Lang::Uk;
    egui::ScrollArea::vertical().show(ui, |ui| {
        ui.heading(stability::TITLE.get(uk));
        for p in &stability::PARAGRAPHS {
            ui.add_space(4.0);
            ui.label(p.get(uk));
        }
        ui.add_space(8.0);
        ui.horizontal_wrapped(|ui| {
            for s in stability::lecture_scenarios() {
                let ratio = s.sigma_am / s.sigma_n;
                let text = fill("Show σ_am/σ_n = {ratio} in Error components", &[("ratio", &ratio)]);
                if ui.button(text).clicked() {
                    let keep = settings.preferences();
                    *settings = Settings {
                        scenario: s,
                        enabled: EstimatorSet::of(&[EstimatorKind::Kalman, stability::ESTIMATOR, EstimatorKind::Augmented]),
                        view: View::Errors,
                        ..Settings::default()
                    };
                    settings.restore(keep);
                }
            }
        });
        ui.weak(t("The shaded stretches of a curve are where its conditioning monitor finds it decided by rounding; docs/conditioning.md derives the monitor."));
    });
}

fn equations_ui(ui: &mut Ui) {
    let uk = lang() == Lang::Uk;
    ui.label(t("Symbols: error = estimate − truth; ΔUₘₐₓ is the random SVME amplitude, M[ΔUₘₐₓ²] = σₐₘ² (M: expectation); Tₙ the correlation interval = tracking interval; ω = 2π/Tₙ; t, tₙ the tracking time; index 0: at the start (t = 0), n: now."));
    let (ok_col, wrong_col) = verdict_colours(ui.visuals().dark_mode);
    let wrong_count = EQUATIONS.iter().filter(|e| !e.is_correct()).count();
    ui.label(fill(
        "{wrong} of {all} items are misprinted; what each correction changes is underlined, and derived in docs/errata.md.",
        &[("wrong", &wrong_count), ("all", &EQUATIONS.len())],
    ));
    egui::ScrollArea::vertical().auto_shrink([false, false]).show(ui, |ui| {
        for (e, change) in EQUATIONS.iter().zip(changes()) {
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.set_width(ui.available_width());
                ui.horizontal(|ui| {
                    ui.label(RichText::new(e.label.get(uk)).strong().size(15.0));
                    if e.is_correct() {
                        ui.colored_label(ok_col, t("✔ correct as printed"));
                    } else {
                        ui.colored_label(wrong_col, t("✘ misprinted: corrected"));
                    }
                });
                let text_col = ui.visuals().text_color();
                ui.columns(2, |cols| {
                    if let [left, right] = cols {
                        left.weak(t("As printed"));
                        right.weak(t("As corrected"));
                        match change {
                            Some((printed, corrected)) => {
                                // What the correction changed, coloured on both sides.
                                left.label(formula(printed, text_col, wrong_col));
                                right.label(formula(corrected, text_col, ok_col));
                            }
                            None => {
                                left.label(RichText::new(e.printed).size(FORMULA_SIZE));
                                right.label(RichText::new(t("(as printed)")).italics());
                            }
                        }
                    }
                });
                ui.horizontal_wrapped(|ui| {
                    ui.label(RichText::new(t("What was wrong:")).strong());
                    ui.label(e.wrong.get(uk));
                });
                ui.horizontal_wrapped(|ui| {
                    ui.label(RichText::new(t("Meaning:")).strong());
                    ui.label(e.meaning.get(uk));
                });
            });
        }
    });
}

/// The printed and the corrected form of an equation as runs, changed or kept.
type Change = (Vec<Run>, Vec<Run>);

/// What each correction changed, in [`EQUATIONS`] order (`None`: printed correctly);
/// computed once, the equations being constants.
fn changes() -> &'static [Option<Change>] {
    static CHANGES: OnceLock<Vec<Option<Change>>> = OnceLock::new();
    CHANGES.get_or_init(|| EQUATIONS.iter().map(|e| e.corrected.map(|c| diff(e.printed, c))).collect())
}

/// Text size of the equations.
const FORMULA_SIZE: f32 = 15.0;

/// A formula with its changed runs in `changed_col`, underlined on a tint; the rest in `col`.
fn formula(runs: &[Run], col: Color32, changed_col: Color32) -> LayoutJob {
    let mut job = LayoutJob::default();
    for run in runs {
        let format = TextFormat {
            font_id: FontId::proportional(FORMULA_SIZE),
            color: if run.changed { changed_col } else { col },
            underline: if run.changed { Stroke::new(1.5, changed_col) } else { Stroke::NONE },
            background: if run.changed { changed_col.gamma_multiply(0.2) } else { Color32::TRANSPARENT },
            ..TextFormat::default()
        };
        job.append(&run.text, 0.0, format);
    }
    job
}

/// The names of Fig. 3's three curves, in English (the keys of their translations).
pub const CURVE_NAMES: [&str; 3] =
    ["1: rate error ΔU̇₀/ΔUₘₐₓ (1/s)", "2: current coordinate ΔÛₙ/ΔUₘₐₓ", "3: mixed moment 10·ΔÛ₀·ΔU̇₀/ΔUₘₐₓ² (1/s)"];

fn figure_ui(ui: &mut Ui, fig: &Fig3, fit: style::Fit, current: Option<Target>, single: bool) {
    let Some(s) = &fig.scenario else {
        ui.label(t("Fig. 3 needs a valid scenario: at least two samples within one Tn."));
        return;
    };
    let captions = |ui: &mut Ui| {
        ui.label(fill(
            "Sine SVME, fixed sample, 0 < t ≤ Tn, per unit ΔUmax, at Tn = {tn} s and {rate} Hz (Tn and the rate come from the side panel). Solid: the discrete least-squares solve at the actual samples; dashed white/black: the paper's continuous formulas (corrected).",
            &[("tn", &style::format_value(s.tn_s)), ("rate", &style::format_value(s.rate_hz))],
        ));
        ui.weak(t("The paper prints curve 1 “normalised by ΔUmax” and curve 3 without units: the conclusion's numbers fit rates in ΔUmax per second with Tn of about 50 s, so curves 1 and 3 are in 1/s here."));
    };
    if single {
        // One plot fills the window: the captions fold.
        egui::CollapsingHeader::new(t("What Fig. 3 shows")).default_open(false).show(ui, captions);
    } else {
        captions(ui);
    }
    let colours = [
        style::colour(EstimatorKind::FixedSample),
        style::colour(EstimatorKind::Recursive),
        style::svme_colour(ui.visuals().dark_mode),
    ];
    let avail = ui.available_size();
    let plot_h = if single { (avail.y - 8.0).max(120.0) } else { (avail.y * 0.62).clamp(200.0, 560.0) };
    let x_label = t("t / Tn");
    let y_label = t("per unit ΔUmax");
    let mut plot = style::linear_grids(Plot::new("fig3"))
        .height(plot_h)
        .legend(style::legend(Corner::RightTop))
        .x_axis_label(x_label)
        .y_axis_label(y_label)
        .label_formatter(move |h| {
            let (name, p) = style::hovered(h);
            Some(format!("{name}\nt / Tn = {:.4}\n{:.5}", p.x, p.y))
        });
    plot = fit.apply(ui, "fig3", plot);
    let ink = style::ink(ui.visuals().dark_mode);
    let shown = plot.show(ui, |pu| {
        for ((name, col), (discrete, continuous)) in
            CURVE_NAMES.iter().zip(colours).zip(fig.discrete.iter().zip(&fig.continuous))
        {
            pu.line(Line::new(t(name), PlotPoints::Borrowed(discrete)).color(col).width(2.5));
            // On top, thin: the continuous limit shows through where the rate makes a difference.
            pu.line(
                Line::new(t("paper's formulas (continuous, corrected)"), PlotPoints::Borrowed(continuous))
                    .color(ink)
                    .width(1.2)
                    .style(LineStyle::dashed_dense()),
            );
        }
    });
    style::remember_bounds(ui, PlotKey::Fig3, &shown);
    highlight::outline(ui, current, Target::Fig3, shown.response.rect);
    if let Some(c) = &fig.conclusions {
        conclusions_ui(ui, c, fig.continuous_conclusions.as_ref(), fig.mixed_range);
    }
}

/// How a claim of the conclusion fares on the current curves.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Verdict {
    Holds,
    Fails,
    NotApplicable,
    /// Not a bound: a remark on the figure.
    Remark,
}

/// One claim of the conclusion with what the curves say about it.
struct Claim {
    paper: String,
    now: String,
    verdict: Verdict,
    why: String,
}

/// The conclusion's claims checked on the discrete curves `c` (and the continuous `cc`).
fn claims(c: &Conclusions, cc: Option<&Conclusions>, mixed: [f64; 2]) -> Vec<Claim> {
    let tn = c.tn_s;
    let (en_max, en_at) = c.max_abs_en;
    let (v_max, v_at) = c.max_abs_v;
    let verdict = |ok: bool| if ok { Verdict::Holds } else { Verdict::Fails };
    let continuous = |v: Option<f64>| match v {
        Some(v) => fill("(continuous formula: {v})", &[("v", &format!("{v:.4}"))]),
        None => String::new(),
    };
    let mut out = vec![
        Claim {
            paper: fill("coordinate error ≤ {v}·ΔUmax", &[("v", &PAPER_MAX_POSITION)]),
            now: format!(
                "{} {}",
                fill(
                    "max |ΔÛn|/ΔUmax = {v} at t = {at}·Tn",
                    &[("v", &format!("{en_max:.4}")), ("at", &format!("{:.3}", en_at / tn))],
                ),
                continuous(cc.map(|k| k.max_abs_en.0)),
            ),
            verdict: verdict(c.position_claim_holds()),
            why: t("Holds to the two digits printed (curve 2, the current coordinate).").to_owned(),
        },
        Claim {
            paper: fill("rate error ≤ {v}·ΔUmax/Tn (as printed)", &[("v", &PAPER_MAX_RATE)]),
            now: fill(
                "max |ΔU̇0|·Tn/ΔUmax = {v} at t = {at}·Tn",
                &[("v", &format!("{:.4}", v_max * tn)), ("at", &format!("{:.3}", v_at / tn))],
            ),
            verdict: verdict(c.rate_claim_holds_per_tn()),
            why: t("In units of ΔUmax/Tn the rate error starts at 2π for any Tn: the bound cannot hold as printed.")
                .to_owned(),
        },
        Claim {
            paper: fill("rate error ≤ {v}·ΔUmax per second", &[("v", &PAPER_MAX_RATE)]),
            now: fill("max |ΔU̇0|/ΔUmax = {v} 1/s", &[("v", &format!("{v_max:.4}"))]),
            verdict: verdict(c.rate_claim_holds_per_second()),
            why: fill(
                "Read per second it holds exactly when Tn ≥ 2π/0.13 = {tn} s (now Tn = {now} s).",
                &[("tn", &format!("{:.2}", tn_for_rate_claim_s())), ("now", &style::format_value(tn))],
            ),
        },
    ];
    let late_paper = fill(
        "after {s} s of tracking, rate error < {v}·ΔUmax per second",
        &[("s", &PAPER_LATE_S), ("v", &PAPER_LATE_RATE)],
    );
    out.push(match (c.max_abs_v_late, c.late_claim_holds_per_second()) {
        (Some(late), Some(ok)) => Claim {
            paper: late_paper,
            now: fill("max |ΔU̇0|/ΔUmax for t ≥ 40 s = {v} 1/s", &[("v", &format!("{late:.4}"))]),
            verdict: verdict(ok),
            why: t("Holds for every Tn ≥ 40 s, but the bound is never tight (at most 0.054 1/s, at Tn = 45 s).")
                .to_owned(),
        },
        _ => Claim {
            paper: late_paper,
            now: t("tracking ends before 40 s").to_owned(),
            verdict: Verdict::NotApplicable,
            why: t("Set Tn ≥ 40 s: the figure tracks over one Tn.").to_owned(),
        },
    });
    out.push(Claim {
        paper: t("curve 3 drawn without units").to_owned(),
        now: fill(
            "10·ΔÛ0·ΔU̇0/ΔUmax² from {lo} to {hi} 1/s",
            &[("lo", &format!("{:.3}", mixed[0])), ("hi", &format!("{:.3}", mixed[1]))],
        ),
        verdict: Verdict::Remark,
        why: t("Its unit is 1/s; on the scale of curves 1 and 2 only for Tn of some tens of seconds.").to_owned(),
    });
    out
}

fn conclusions_ui(ui: &mut Ui, c: &Conclusions, cc: Option<&Conclusions>, mixed: [f64; 2]) {
    ui.add_space(6.0);
    ui.label(RichText::new(t("The conclusion, checked on these curves")).strong().size(15.0));
    let dark = ui.visuals().dark_mode;
    let (ok, bad) = verdict_colours(dark);
    for claim in claims(c, cc, mixed) {
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.set_width(ui.available_width());
            ui.horizontal_wrapped(|ui| {
                let (text, col) = match claim.verdict {
                    Verdict::Holds => (t("✔ holds"), ok),
                    Verdict::Fails => (t("✘ does not hold"), bad),
                    Verdict::NotApplicable => (t("not applicable"), ui.visuals().weak_text_color()),
                    Verdict::Remark => (t("remark"), ui.visuals().weak_text_color()),
                };
                ui.label(RichText::new(text).strong().color(col));
                ui.label(RichText::new(t("The paper says:")).weak());
                ui.label(RichText::new(&claim.paper).strong());
                ui.label(RichText::new(t("Computed now:")).weak());
                ui.label(&claim.now);
            });
            ui.label(&claim.why);
        });
    }
}

/// Colours of "holds"/"correct" and "does not hold"/"misprinted".
fn verdict_colours(dark: bool) -> (Color32, Color32) {
    if dark {
        (Color32::from_rgb(0x81, 0xc7, 0x84), Color32::from_rgb(0xff, 0x8a, 0x65))
    } else {
        (Color32::from_rgb(0x2e, 0x7d, 0x32), Color32::from_rgb(0xc0, 0x39, 0x2b))
    }
}
