//! The PNG rasteriser: a [`Scene`] drawn with tiny-skia (on the CPU), text from the
//! embedded font's outlines.

use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Mask, Paint, PathBuilder, Pixmap, Rect, Stroke, StrokeDash, Transform,
};

use super::FigureError;
use super::scene::{Anchor, INK, Item, Outline, Rgb, Scene, marker_outline, marker_stroke};
use super::text::{self, Run, SUPERSCRIPT_RISE, SUPERSCRIPT_SCALE};

/// A solid paint.
fn paint(c: Rgb, alpha: f64) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(Color::from_rgba8(c[0], c[1], c[2], (alpha.clamp(0.0, 1.0) * 255.0).round() as u8));
    p.anti_alias = true;
    p
}

/// A path through `points`, closed if `close`.
fn path(points: &[(f64, f64)], close: bool) -> Option<tiny_skia::Path> {
    let mut pb = PathBuilder::new();
    let (first, rest) = points.split_first()?;
    pb.move_to(first.0 as f32, first.1 as f32);
    for p in rest {
        pb.line_to(p.0 as f32, p.1 as f32);
    }
    if close {
        pb.close();
    }
    pb.finish()
}

/// A stroke `width` px wide, dashed by `dash`.
fn stroke(width: f64, dash: Option<&[f64]>) -> Stroke {
    Stroke {
        width: width as f32,
        line_join: LineJoin::Round,
        line_cap: LineCap::Butt,
        dash: dash.and_then(|d| StrokeDash::new(d.iter().map(|&v| v as f32).collect(), 0.0)),
        ..Stroke::default()
    }
}

/// Glyph outlines into a path builder: font units scaled and flipped, moved to the pen.
struct Glyphs {
    pb: PathBuilder,
    x: f32,
    y: f32,
    scale: f32,
}

impl ttf_parser::OutlineBuilder for Glyphs {
    fn move_to(&mut self, x: f32, y: f32) {
        self.pb.move_to(self.x + x * self.scale, self.y - y * self.scale);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.pb.line_to(self.x + x * self.scale, self.y - y * self.scale);
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let s = self.scale;
        self.pb.quad_to(self.x + x1 * s, self.y - y1 * s, self.x + x * s, self.y - y * s);
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let s = self.scale;
        self.pb.cubic_to(
            self.x + x1 * s,
            self.y - y1 * s,
            self.x + x2 * s,
            self.y - y2 * s,
            self.x + x * s,
            self.y - y * s,
        );
    }
    fn close(&mut self) {
        self.pb.close();
    }
}

/// The outlines of `runs` set at `size` px with the baseline's left end at (0, 0).
fn text_path(runs: &[Run], size: f64) -> Option<tiny_skia::Path> {
    let face = text::face()?;
    let upem = f32::from(face.units_per_em().max(1));
    let mut g = Glyphs { pb: PathBuilder::new(), x: 0.0, y: 0.0, scale: 1.0 };
    for r in runs {
        let (sz, rise) = if r.superscript { (size * SUPERSCRIPT_SCALE, size * SUPERSCRIPT_RISE) } else { (size, 0.0) };
        g.scale = sz as f32 / upem;
        g.y = -rise as f32;
        for c in r.text.chars() {
            let Some(id) = text::glyph(face, c) else { continue };
            face.outline_glyph(id, &mut g);
            g.x += f32::from(face.glyph_hor_advance(id).unwrap_or(0)) * g.scale;
        }
    }
    g.pb.finish()
}

/// Draws the scene and encodes it.
pub(crate) fn render(scene: &Scene) -> Result<Vec<u8>, FigureError> {
    let (w, h) = (scene.width.round() as u32, scene.height.round() as u32);
    let size_error = || FigureError::Size { width_px: w, height_px: h };
    let mut pixmap = Pixmap::new(w, h).ok_or_else(size_error)?;
    pixmap.fill(Color::WHITE);
    let [l, t, r, b] = scene.clip;
    let mut mask = Mask::new(w, h).ok_or_else(size_error)?;
    if let Some(rect) = Rect::from_ltrb(l as f32, t as f32, r as f32, b as f32) {
        mask.fill_path(&PathBuilder::from_rect(rect), FillRule::Winding, true, Transform::identity());
    }
    // Clipped groups open: clip while any is.
    let mut groups: Vec<bool> = Vec::new();
    let id = Transform::identity();
    for item in &scene.items {
        let clip = groups.iter().any(|&c| c).then_some(&mask);
        match item {
            Item::Begin { clipped, .. } => groups.push(*clipped),
            Item::End => {
                groups.pop();
            }
            Item::Rect { rect, fill, stroke: line } => {
                let Some(rr) = Rect::from_ltrb(rect[0] as f32, rect[1] as f32, rect[2] as f32, rect[3] as f32) else {
                    continue;
                };
                if let Some(c) = fill {
                    pixmap.fill_rect(rr, &paint(*c, 1.0), id, clip);
                }
                if let Some((c, width)) = line {
                    pixmap.stroke_path(&PathBuilder::from_rect(rr), &paint(*c, 1.0), &stroke(*width, None), id, clip);
                }
            }
            Item::Line { points, colour, width, dash } => {
                if let Some(p) = path(points, false) {
                    pixmap.stroke_path(&p, &paint(*colour, 1.0), &stroke(*width, dash.as_deref()), id, clip);
                }
            }
            Item::Polygon { points, colour, alpha } => {
                if let Some(p) = path(points, true) {
                    pixmap.fill_path(&p, &paint(*colour, *alpha), FillRule::Winding, id, clip);
                }
            }
            Item::Marker { at, shape, radius, colour, filled } => {
                let line = stroke(marker_stroke(*radius), None);
                let pen = paint(*colour, 1.0);
                match marker_outline(*shape, *at, *radius) {
                    Outline::Circle(c, rad) => {
                        if let Some(p) = PathBuilder::from_circle(c.0 as f32, c.1 as f32, rad as f32) {
                            if *filled {
                                pixmap.fill_path(&p, &pen, FillRule::Winding, id, clip);
                            }
                            pixmap.stroke_path(&p, &pen, &line, id, clip);
                        }
                    }
                    Outline::Polygon(points) => {
                        if let Some(p) = path(&points, true) {
                            if *filled {
                                pixmap.fill_path(&p, &pen, FillRule::Winding, id, clip);
                            }
                            pixmap.stroke_path(&p, &pen, &line, id, clip);
                        }
                    }
                    Outline::Strokes(segments) => {
                        for [a, b] in segments {
                            if let Some(p) = path(&[a, b], false) {
                                pixmap.stroke_path(&p, &pen, &line, id, clip);
                            }
                        }
                    }
                }
            }
            Item::Text { at, runs, size, anchor, vertical, bold } => {
                let Some(glyphs) = text_path(runs, *size) else { continue };
                let width = text::runs_width_px(runs, *size);
                let dx = match anchor {
                    Anchor::Start => 0.0,
                    Anchor::Middle => -width / 2.0,
                    Anchor::End => -width,
                };
                let mut transform = Transform::from_translate(at.0 as f32, at.1 as f32);
                if *vertical {
                    transform = transform.pre_rotate(-90.0);
                }
                let transform = transform.pre_translate(dx as f32, 0.0);
                let ink = paint(INK, 1.0);
                pixmap.fill_path(&glyphs, &ink, FillRule::Winding, transform, clip);
                if *bold {
                    pixmap.stroke_path(&glyphs, &ink, &stroke(*size * 0.045, None), transform, clip);
                }
            }
        }
    }
    pixmap.encode_png().map_err(|e| FigureError::Png(e.to_string()))
}
