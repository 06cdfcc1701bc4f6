//! The guided tour's highlight: which plot a step points at, and its outline. The tour
//! sets the target in the update step; the views draw the outline from their context.

use egui::{Color32, Rect, Stroke, Ui};

/// A plot a tour step can point at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The tracks view's error plot of the highlighted run.
    TrackErrors,
    /// The error view's current-position plot.
    PositionNow,
    /// The error view's velocity plot.
    Velocity,
    /// The error view's NEES plot.
    Nees,
    /// The Paper view's Fig. 3.
    Fig3,
}

/// Colour of the tour's outline and its "Look at" label.
pub const HIGHLIGHT: Color32 = Color32::from_rgb(0xff, 0xc1, 0x07);

/// Outlines `rect` when `current` (the tour's target this frame) is `target`.
pub fn outline(ui: &Ui, current: Option<Target>, target: Target, rect: Rect) {
    if current == Some(target) {
        ui.painter().rect_stroke(rect.expand(3.0), 4.0, Stroke::new(3.0, HIGHLIGHT), egui::StrokeKind::Outside);
    }
}
