//! How the window is laid out: from its size in points (after the UI scale: Ctrl+Plus,
//! the presentation mode) and the mode (normal, presentation, embed).

/// The mode the app is in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Mode {
    /// Top bar, side panel, status bar and the view.
    #[default]
    Normal,
    /// One plot fills the window at a large UI scale; the side panel is a slim strip.
    Presentation,
    /// Only one plot with its legend and a link to the app (`#embed&plot=…`).
    Embed,
}

/// The layout of one frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Layout {
    /// The mode.
    pub mode: Mode,
    /// Views show one plot at a time, with a selector (narrow or low windows, the
    /// presentation mode, embeds).
    pub single: bool,
    /// The side panel's controls are a drawer (narrow windows, presentation): shown in
    /// place of the view while open.
    pub drawer: bool,
    /// A phone's width: the top bar folds its buttons into a menu, the status bar leaves
    /// out the timings, the views put their options into menus.
    pub compact: bool,
}

/// Below this width (points) views show one plot at a time.
pub const NARROW_PX: f32 = 600.0;
/// Below this width (points) the controls become a drawer: the side panel would leave the
/// views too little room.
pub const DRAWER_PX: f32 = 800.0;
/// Below this height (points) views show one plot at a time.
pub const LOW_PX: f32 = 420.0;
/// Narrowest plot (points) of two side by side: below, plots stack in one column.
pub const MIN_PLOT_PX: f32 = 300.0;

impl Layout {
    /// The layout of a window of `size` points in `mode`.
    pub fn of(size: egui::Vec2, mode: Mode) -> Self {
        let single = mode != Mode::Normal || size.x < NARROW_PX || size.y < LOW_PX;
        Self {
            mode,
            single,
            drawer: size.x < DRAWER_PX || mode == Mode::Presentation,
            compact: size.x < NARROW_PX && mode == Mode::Normal,
        }
    }
}

/// How many plots fit side by side in `width` points: two, or one (stacked).
pub fn columns(width: f32) -> usize {
    if width >= 2.0 * MIN_PLOT_PX + 16.0 { 2 } else { 1 }
}
