//! The figure's one font, DejaVu Sans (the subset the app carries: Latin, Greek, Cyrillic,
//! sub- and superscripts, mathematical operators), for text widths in the layout (both
//! formats) and for the glyph outlines of the PNG.

use std::sync::OnceLock;

/// DejaVu Sans (subset), the font the figures are laid out with; the SVG names it first in
/// its `font-family`. Licence: `assets/fonts/DejaVu-LICENSE.txt`.
pub const FONT_TTF: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans-subset.ttf");

/// The SVG `font-family`: DejaVu Sans where installed, else a sans-serif of similar width.
pub(crate) const FONT_FAMILY: &str = "'DejaVu Sans', Verdana, 'Bitstream Vera Sans', sans-serif";

/// Ascent of a line of text, in font sizes (DejaVu Sans: 0.928 em).
pub(crate) const ASCENT_EM: f64 = 0.76;
/// Height of a line of text, in font sizes.
pub(crate) const LINE_EM: f64 = 1.17;
/// Average advance in font sizes, for characters the font lacks (or if it fails to parse).
const FALLBACK_ADVANCE_EM: f64 = 0.6;

/// The parsed font, once.
pub(crate) fn face() -> Option<&'static ttf_parser::Face<'static>> {
    static FACE: OnceLock<Option<ttf_parser::Face<'static>>> = OnceLock::new();
    FACE.get_or_init(|| ttf_parser::Face::parse(FONT_TTF, 0).ok()).as_ref()
}

/// The glyph of `c`, or of `?` where the font lacks it.
pub(crate) fn glyph(face: &ttf_parser::Face<'_>, c: char) -> Option<ttf_parser::GlyphId> {
    face.glyph_index(c).or_else(|| face.glyph_index('?'))
}

/// Advance of `c` in font sizes (em).
fn advance_em(c: char) -> f64 {
    let Some(face) = face() else { return FALLBACK_ADVANCE_EM };
    let upem = f64::from(face.units_per_em().max(1));
    glyph(face, c).and_then(|g| face.glyph_hor_advance(g)).map_or(FALLBACK_ADVANCE_EM, |a| f64::from(a) / upem)
}

/// Width of `text` set at `size_px`, in px (advances only, no kerning).
pub(crate) fn width_px(text: &str, size_px: f64) -> f64 {
    text.chars().map(advance_em).sum::<f64>() * size_px
}

/// One piece of a label: plain text, or a superscript (the exponent of `10^k`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Run {
    /// The characters.
    pub text: String,
    /// Set smaller and raised.
    pub superscript: bool,
}

/// Superscripts are set at this fraction of the font size...
pub(crate) const SUPERSCRIPT_SCALE: f64 = 0.7;
/// ... and raised by this fraction of the font size.
pub(crate) const SUPERSCRIPT_RISE: f64 = 0.4;

/// Width of a label made of runs, in px.
pub(crate) fn runs_width_px(runs: &[Run], size_px: f64) -> f64 {
    runs.iter().map(|r| width_px(&r.text, if r.superscript { size_px * SUPERSCRIPT_SCALE } else { size_px })).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_font_parses_and_has_cyrillic_and_the_minus_sign() {
        let face = face().expect("DejaVu parses");
        for c in ['A', 'ж', 'Ї', 'σ', '\u{2212}', '·'] {
            assert!(face.glyph_index(c).is_some(), "{c}");
        }
        // DejaVu Sans: "0" is 0.636 em wide.
        assert!((width_px("00", 10.0) - 12.72).abs() < 0.05, "{}", width_px("00", 10.0));
    }
}
