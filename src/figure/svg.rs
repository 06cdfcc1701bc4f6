//! The SVG writer: a standalone SVG 1.1 document of a [`Scene`].

use std::fmt::Write as _;

use super::scene::{Anchor, Item, Outline, Rgb, Scene, marker_outline, marker_stroke};
use super::text::{FONT_FAMILY, Run, SUPERSCRIPT_RISE, SUPERSCRIPT_SCALE};

/// The id of the data area's `<clipPath>`.
pub(crate) const CLIP_ID: &str = "svme-plot-area";

/// A coordinate or length in px, with two decimals (the drawing's resolution), trailing
/// zeros dropped.
pub(crate) fn num(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".to_owned() } else { s.to_owned() }
}

/// `#rrggbb`.
fn hex(c: Rgb) -> String {
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// `text` escaped for XML character data and attribute values; characters XML 1.0 does
/// not allow are dropped.
pub(crate) fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' => out.push(c),
            c if (c as u32) < 0x20 || c == '\u{fffe}' || c == '\u{ffff}' => {}
            c => out.push(c),
        }
    }
    out
}

/// `x,y x,y …`.
fn points_attr(points: &[(f64, f64)]) -> String {
    let mut s = String::with_capacity(points.len() * 14);
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            s.push(' ');
        }
        s.push_str(&num(p.0));
        s.push(',');
        s.push_str(&num(p.1));
    }
    s
}

/// ` stroke-dasharray="…"`, or nothing.
fn dash_attr(dash: Option<&[f64]>) -> String {
    match dash {
        Some(d) => format!(" stroke-dasharray=\"{}\"", d.iter().map(|&v| num(v)).collect::<Vec<_>>().join(" ")),
        None => String::new(),
    }
}

/// The text of runs: superscripts in `<tspan>`s raised by `dy`, lowered again after.
fn runs_markup(runs: &[Run], size: f64) -> String {
    let mut s = String::new();
    let mut raised = false;
    for r in runs {
        match (r.superscript, raised) {
            (true, _) => {
                let dy = if raised { String::new() } else { format!(" dy=\"{}\"", num(-SUPERSCRIPT_RISE * size)) };
                let _ =
                    write!(s, "<tspan{dy} font-size=\"{}\">{}</tspan>", num(SUPERSCRIPT_SCALE * size), escape(&r.text));
                raised = true;
            }
            (false, true) => {
                let _ = write!(s, "<tspan dy=\"{}\">{}</tspan>", num(SUPERSCRIPT_RISE * size), escape(&r.text));
                raised = false;
            }
            (false, false) => s.push_str(&escape(&r.text)),
        }
    }
    s
}

/// The document.
pub(crate) fn write(scene: &Scene) -> String {
    let (w, h) = (num(scene.width), num(scene.height));
    let [l, t, r, b] = scene.clip;
    let mut s = String::with_capacity(16_384);
    let _ = writeln!(s, "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>");
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"{}\">",
        escape(FONT_FAMILY)
    );
    if !scene.title.is_empty() {
        let _ = writeln!(s, "<title>{}</title>", escape(&scene.title));
    }
    let _ = writeln!(
        s,
        "<defs><clipPath id=\"{CLIP_ID}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath></defs>",
        num(l),
        num(t),
        num(r - l),
        num(b - t)
    );
    for item in &scene.items {
        match item {
            Item::Begin { class, title, clipped } => {
                let clip = if *clipped { format!(" clip-path=\"url(#{CLIP_ID})\"") } else { String::new() };
                let _ = write!(s, "<g class=\"{class}\"{clip}>");
                if let Some(title) = title {
                    let _ = write!(s, "<title>{}</title>", escape(title));
                }
                s.push('\n');
            }
            Item::End => s.push_str("</g>\n"),
            Item::Rect { rect, fill, stroke } => {
                let fill = fill.map_or_else(|| "none".to_owned(), hex);
                let stroke = stroke
                    .map_or_else(String::new, |(c, w)| format!(" stroke=\"{}\" stroke-width=\"{}\"", hex(c), num(w)));
                let _ = writeln!(
                    s,
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{fill}\"{stroke}/>",
                    num(rect[0]),
                    num(rect[1]),
                    num(rect[2] - rect[0]),
                    num(rect[3] - rect[1])
                );
            }
            Item::Line { points, colour, width, dash } => {
                let _ = writeln!(
                    s,
                    "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" stroke-linejoin=\"round\"{}/>",
                    points_attr(points),
                    hex(*colour),
                    num(*width),
                    dash_attr(dash.as_deref())
                );
            }
            Item::Polygon { points, colour, alpha } => {
                let _ = writeln!(
                    s,
                    "<polygon points=\"{}\" fill=\"{}\" fill-opacity=\"{}\" stroke=\"none\"/>",
                    points_attr(points),
                    hex(*colour),
                    num(*alpha)
                );
            }
            Item::Marker { at, shape, radius, colour, filled } => {
                let c = hex(*colour);
                let sw = num(marker_stroke(*radius));
                let paint = if *filled {
                    format!("fill=\"{c}\" stroke=\"{c}\" stroke-width=\"{sw}\"")
                } else {
                    format!("fill=\"none\" stroke=\"{c}\" stroke-width=\"{sw}\"")
                };
                match marker_outline(*shape, *at, *radius) {
                    Outline::Circle(p, r) => {
                        let _ =
                            writeln!(s, "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {paint}/>", num(p.0), num(p.1), num(r));
                    }
                    Outline::Polygon(points) => {
                        let _ = writeln!(s, "<polygon points=\"{}\" {paint}/>", points_attr(&points));
                    }
                    Outline::Strokes(segments) => {
                        let d: Vec<String> = segments
                            .iter()
                            .map(|[a, b]| format!("M{},{} L{},{}", num(a.0), num(a.1), num(b.0), num(b.1)))
                            .collect();
                        let _ = writeln!(
                            s,
                            "<path d=\"{}\" fill=\"none\" stroke=\"{c}\" stroke-width=\"{sw}\"/>",
                            d.join(" ")
                        );
                    }
                }
            }
            Item::Text { at, runs, size, anchor, vertical, bold } => {
                let anchor = match anchor {
                    Anchor::Start => "start",
                    Anchor::Middle => "middle",
                    Anchor::End => "end",
                };
                let (x, y) = (num(at.0), num(at.1));
                let rotate = if *vertical { format!(" transform=\"rotate(-90 {x} {y})\"") } else { String::new() };
                let weight = if *bold { " font-weight=\"bold\"" } else { "" };
                let _ = writeln!(
                    s,
                    "<text x=\"{x}\" y=\"{y}\" font-size=\"{}\" text-anchor=\"{anchor}\" fill=\"{}\"{weight}{rotate}>{}</text>",
                    num(*size),
                    hex(super::scene::INK),
                    runs_markup(runs, *size)
                );
            }
        }
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_two_decimals_at_most() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(1.234_56), "1.23");
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(12.5), "12.5");
    }

    #[test]
    fn escapes_the_xml_specials_and_drops_control_characters() {
        assert_eq!(escape("a<b & \"c\" 'd'>\u{1}"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
    }
}
