//! The plan view's own controls, above its plots: the target, the two channels, the
//! ellipses' estimator and time, the Monte Carlo runs. The fields take any number (no
//! silent clamping): a value outside its valid range is named by the view, which keeps
//! its last plan.

use egui::{ComboBox, DragValue, Slider, Ui};

use crate::app::controls::model_label;
use crate::app::i18n::{fill, t};
use crate::app::style;
use crate::estimate::EstimatorKind;
use crate::model::SvmeModel;
use crate::radar::Channel;
use crate::study::PlanSettings;

/// A channel's controls; `name` and `unit` are English (shown through the table).
fn channel_ui(ui: &mut Ui, name: &str, unit: &str, c: &mut Channel) {
    let unit = t(unit);
    ui.horizontal_wrapped(|ui| {
        ui.strong(t(name));
        let m = ui.label(t("SVME"));
        ComboBox::from_id_salt(("plan-model", name))
            .selected_text(t(model_label(c.svme)))
            .show_ui(ui, |ui| {
                for s in SvmeModel::ALL {
                    ui.selectable_value(&mut c.svme, s, t(model_label(s)));
                }
            })
            .response
            .labelled_by(m.id);
        let tn = ui.label(t("Tn (s)"));
        ui.add(DragValue::new(&mut c.tn_s).speed(1.0)).labelled_by(tn.id);
        let am = ui.label(fill("σ_am ({unit})", &[("unit", &unit)]));
        ui.add(DragValue::new(&mut c.sigma_am).speed(0.1)).labelled_by(am.id);
        let n = ui.label(fill("σ_n ({unit})", &[("unit", &unit)]));
        ui.add(DragValue::new(&mut c.sigma_n).speed(0.1)).labelled_by(n.id);
    });
}

/// The radar scenario, the channels, the ellipses' estimator, the cursor and the runs.
pub(super) fn controls_ui(ui: &mut Ui, r: &mut PlanSettings) {
    let s = &mut r.scenario;
    ui.horizontal_wrapped(|ui| {
        ui.strong(t("Target"));
        let mut km = [s.x0_m / 1e3, s.y0_m / 1e3];
        let x = ui.label(t("start east (km)"));
        if ui.add(DragValue::new(&mut km[0]).speed(0.1)).labelled_by(x.id).changed() {
            s.x0_m = km[0] * 1e3;
        }
        let y = ui.label(t("north (km)"));
        if ui.add(DragValue::new(&mut km[1]).speed(0.1)).labelled_by(y.id).changed() {
            s.y0_m = km[1] * 1e3;
        }
        let h = ui.label(t("heading (° from north)"));
        ui.add(DragValue::new(&mut s.heading_deg).speed(1.0)).labelled_by(h.id);
        let v = ui.label(t("speed (m/s)"));
        ui.add(DragValue::new(&mut s.speed_mps).speed(1.0)).labelled_by(v.id);
        let rate = ui.label(t("revisit rate (Hz)"));
        ui.add(DragValue::new(&mut s.rate_hz).speed(0.01)).labelled_by(rate.id);
        let t = ui.label(t("tracking time (s)"));
        ui.add(DragValue::new(&mut s.t_max_s).speed(1.0)).labelled_by(t.id);
    });
    channel_ui(ui, "Range", "m", &mut s.range);
    channel_ui(ui, "Azimuth", "mrad", &mut s.azimuth);
    ui.horizontal_wrapped(|ui| {
        let e = ui.label(t("Ellipses of"));
        ComboBox::from_id_salt("plan-estimator")
            .selected_text(t(style::short(r.estimator)))
            .show_ui(ui, |ui| {
                for k in [
                    EstimatorKind::FixedSample,
                    EstimatorKind::Recursive,
                    EstimatorKind::Augmented,
                    EstimatorKind::Consider,
                ] {
                    ui.selectable_value(&mut r.estimator, k, t(k.label()));
                }
            })
            .response
            .labelled_by(e.id);
        let t_max = r.scenario.t_max_s.max(1.0);
        // No cursor set means the end of tracking.
        let mut cursor_s = r.cursor_s.unwrap_or(r.scenario.t_max_s);
        if ui.add(Slider::new(&mut cursor_s, 0.0..=t_max).text(t("cursor (s)"))).changed() {
            r.cursor_s = Some(cursor_s);
        }
        let runs = ui.label(t("Monte Carlo runs"));
        ui.add(DragValue::new(&mut r.runs)).labelled_by(runs.id);
    });
}
