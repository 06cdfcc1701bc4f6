//! The app's fonts, the only ones it carries (egui's bundled fonts are turned off, which
//! keeps ~0.6 MB out of the browser build):
//! * DejaVu Sans (subset: Latin, Greek, Cyrillic, combining marks, sub- and superscripts,
//!   arrows, mathematical operators, shapes, ✔ ✘ and the modifier letter ᵗ), so that
//!   `σ_am`, `ψ0₁₂`, `U̇`, `∫₀ᵗ`, `≤`, `⚠` and
//!   the Ukrainian interface render on every platform;
//! * Hack (subset of the same ranges) for monospace text, with DejaVu Sans behind it.
//!
//! Licences: `assets/fonts/DejaVu-LICENSE.txt`, `assets/fonts/Hack-LICENSE.txt`.

use std::sync::Arc;

// The same bytes as the exported figures use: one copy in the binary.
const DEJAVU: &[u8] = crate::figure::FONT_TTF;
const HACK: &[u8] = include_bytes!("../../assets/fonts/Hack-subset.ttf");

/// Installs the fonts; call once, before the first frame.
pub fn install(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::empty();
    fonts.font_data.insert("dejavu".to_owned(), Arc::new(egui::FontData::from_static(DEJAVU)));
    fonts.font_data.insert("hack".to_owned(), Arc::new(egui::FontData::from_static(HACK)));
    fonts.families.insert(egui::FontFamily::Proportional, vec!["dejavu".to_owned()]);
    fonts.families.insert(egui::FontFamily::Monospace, vec!["hack".to_owned(), "dejavu".to_owned()]);
    ctx.set_fonts(fonts);
}
