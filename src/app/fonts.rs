//! The app's font: DejaVu Sans (subset: Latin, Greek, Cyrillic, combining marks, sub- and
//! superscripts, arrows, mathematical operators), ahead of egui's own fonts, so that
//! `σ_am`, `ψ0₁₂`, `U̇`, `≤` and the Ukrainian interface render on every platform.
//! Licence: `assets/fonts/DejaVu-LICENSE.txt`.

const DEJAVU: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans-subset.ttf");

/// Installs the fonts; call once, before the first frame.
pub fn install(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    fonts.font_data.insert("dejavu".to_owned(), std::sync::Arc::new(egui::FontData::from_static(DEJAVU)));
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional) {
        family.insert(0, "dejavu".to_owned());
    }
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Monospace) {
        family.push("dejavu".to_owned());
    }
    ctx.set_fonts(fonts);
}
