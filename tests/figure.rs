//! The figure writer (src/figure): the SVG parses, carries its texts, and its coordinates
//! reproduce the series' values; the PNG shows the same drawing.
//!
//! Expected px are computed here from the layout's data area and ranges with the plain
//! linear / log10 formula, not through `Layout::to_px`.

use roxmltree::{Document, Node};
#[cfg(feature = "png-figures")]
use svme_lab::figure::FigureError;
use svme_lab::figure::{Figure, Layout, Marker, Pattern, Series};

/// Half the drawing's resolution (two decimals in px), plus rounding slack.
const HALF_RES_PX: f64 = 0.005 + 1e-9;

fn texts_of(node: Node<'_, '_>) -> String {
    node.descendants().filter(|n| n.is_text()).filter_map(|n| n.text()).collect()
}

/// Every `<text>`'s characters (superscripts included), in document order.
fn all_texts(doc: &Document<'_>) -> Vec<String> {
    doc.descendants().filter(|n| n.has_tag_name("text")).map(texts_of).collect()
}

fn group<'a, 'i>(doc: &'a Document<'i>, class: &str) -> Vec<Node<'a, 'i>> {
    doc.descendants().filter(|n| n.has_tag_name("g") && n.attribute("class") == Some(class)).collect()
}

/// The polylines of the series group titled `name`, as px.
fn series_polylines(doc: &Document<'_>, name: &str) -> Vec<Vec<(f64, f64)>> {
    let g = group(doc, "series")
        .into_iter()
        .find(|g| g.children().any(|c| c.has_tag_name("title") && c.text() == Some(name)))
        .unwrap_or_else(|| panic!("no series group {name}"));
    g.children()
        .filter(|c| c.has_tag_name("polyline"))
        .map(|p| parse_points(p.attribute("points").expect("points")))
        .collect()
}

fn parse_points(s: &str) -> Vec<(f64, f64)> {
    s.split_whitespace()
        .map(|xy| {
            let (x, y) = xy.split_once(',').expect("present");
            (x.parse().expect("a number"), y.parse().expect("a number"))
        })
        .collect()
}

fn attr_f64(n: Node<'_, '_>, name: &str) -> f64 {
    n.attribute(name).unwrap_or_else(|| panic!("{name}")).parse().expect("a number")
}

/// The layout formula, written out: data → px.
fn expected_px(l: &Layout, x: f64, y: f64) -> (f64, f64) {
    let t = |v: f64, log: bool| if log { v.log10() } else { v };
    let [left, top, right, bottom] = l.plot_px;
    let (x0, x1) = (t(l.x_range[0], l.x_log), t(l.x_range[1], l.x_log));
    let (y0, y1) = (t(l.y_range[0], l.y_log), t(l.y_range[1], l.y_log));
    (
        left + (t(x, l.x_log) - x0) / (x1 - x0) * (right - left),
        bottom - (t(y, l.y_log) - y0) / (y1 - y0) * (bottom - top),
    )
}

fn velocity_figure() -> Figure {
    let t: Vec<f64> = (0..=240).map(|i| f64::from(i) * 0.25).collect();
    let total: Vec<[f64; 2]> = t.iter().map(|&t| [t, 0.8 / (1.0 + 0.2 * t) + 0.05 * (t / 7.0).sin()]).collect();
    let svme: Vec<[f64; 2]> = t.iter().map(|&t| [t, 0.3 * (t / 9.0).cos().abs() + 0.02]).collect();
    let noise: Vec<[f64; 2]> = t.iter().map(|&t| [t, 0.5 / (1.0 + t).sqrt()]).collect();
    let mc: Vec<[f64; 2]> = t.iter().step_by(20).map(|&t| [t, 0.8 / (1.0 + 0.2 * t)]).collect();
    let lower: Vec<[f64; 2]> = mc.iter().map(|p| [p[0], p[1] * 0.9]).collect();
    let upper: Vec<f64> = mc.iter().map(|p| p[1] * 1.1).collect();
    Figure::new("Velocity error, Kalman filter", "time t (s)", "RMS velocity error (u/s)")
        .with_series(Series::band("Monte Carlo 95 %", [0x1f, 0x77, 0xb4], 0.25, lower, upper))
        .with_series(Series::line("total", [0x1f, 0x77, 0xb4], 2.0, Pattern::Solid, total))
        .with_series(Series::line("SVME part", [0xe3, 0x77, 0xc2], 1.5, Pattern::Dashed, svme))
        .with_series(Series::line("noise part", [0x7f, 0x7f, 0x7f], 1.5, Pattern::Dotted, noise))
        .with_series(Series::markers("Monte Carlo", [0xd6, 0x27, 0x28], Marker::Diamond, 4.0, true, mc))
}

#[test]
fn svg_parses_with_title_axis_titles_with_units_and_every_legend_name() {
    let fig = velocity_figure();
    let svg = fig.to_svg(1200, 800);
    let doc = Document::parse(&svg).expect("the SVG parses");
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    assert_eq!(root.tag_name().namespace(), Some("http://www.w3.org/2000/svg"));
    assert_eq!(root.attribute("width"), Some("1200"));
    assert_eq!(root.attribute("height"), Some("800"));
    let texts = all_texts(&doc);
    for t in ["Velocity error, Kalman filter", "time t (s)", "RMS velocity error (u/s)"] {
        assert!(texts.iter().any(|x| x == t), "{t} missing from {texts:?}");
    }
    // The y title is turned.
    let y_title = doc
        .descendants()
        .find(|n| n.has_tag_name("text") && texts_of(*n) == "RMS velocity error (u/s)")
        .expect("present");
    assert!(y_title.attribute("transform").expect("present").starts_with("rotate(-90"));
    let legend = group(&doc, "legend");
    assert_eq!(legend.len(), 1);
    let legend_texts: Vec<String> = legend[0].descendants().filter(|n| n.has_tag_name("text")).map(texts_of).collect();
    assert_eq!(legend_texts, ["Monte Carlo 95 %", "total", "SVME part", "noise part", "Monte Carlo"]);
    // Each entry's sample: the dashed and dotted lines carry their dash arrays.
    let samples: Vec<Option<&str>> =
        legend[0].children().filter(|n| n.has_tag_name("polyline")).map(|n| n.attribute("stroke-dasharray")).collect();
    assert_eq!(samples.len(), 3);
    assert_eq!(samples[0], None);
    assert!(samples[1].is_some() && samples[2].is_some() && samples[1] != samples[2]);
    assert_eq!(legend[0].children().filter(|n| n.has_tag_name("polygon")).count(), 2, "band swatch and diamond");
}

#[test]
fn polyline_points_map_back_to_the_series_values_within_the_resolution() {
    let fig = velocity_figure();
    for (w, h) in [(1200, 800), (640, 480), (390, 844)] {
        let svg = fig.to_svg(w, h);
        let doc = Document::parse(&svg).expect("the SVG parses");
        let layout = fig.layout(w, h);
        let [left, top, right, bottom] = layout.plot_px;
        let units_per_px_x = (layout.x_range[1] - layout.x_range[0]) / (right - left);
        let units_per_px_y = (layout.y_range[1] - layout.y_range[0]) / (bottom - top);
        for s in fig.series.iter().filter(|s| matches!(s.kind, svme_lab::figure::SeriesKind::Line { .. })) {
            let lines = series_polylines(&doc, &s.name);
            assert_eq!(lines.len(), 1, "{}: one unbroken line", s.name);
            assert_eq!(lines[0].len(), s.points.len(), "{}: a vertex per point", s.name);
            for (&(px, py), p) in lines[0].iter().zip(&s.points) {
                let (ex, ey) = expected_px(&layout, p[0], p[1]);
                assert!(
                    (px - ex).abs() <= HALF_RES_PX && (py - ey).abs() <= HALF_RES_PX,
                    "{}: {px},{py} vs {ex},{ey}",
                    s.name
                );
                let (x, y) = layout.from_px(px, py);
                assert!((x - p[0]).abs() <= HALF_RES_PX * units_per_px_x, "{x} vs {}", p[0]);
                assert!((y - p[1]).abs() <= HALF_RES_PX * units_per_px_y, "{y} vs {}", p[1]);
                assert!(px >= left && px <= right && py >= top && py <= bottom, "fitted: inside the data area");
            }
        }
        // Markers: one per point, centred on its value.
        let markers: Vec<(f64, f64)> = group(&doc, "series")
            .into_iter()
            .find(|g| g.children().any(|c| c.has_tag_name("title") && c.text() == Some("Monte Carlo")))
            .expect("present")
            .children()
            .filter(|c| c.has_tag_name("polygon"))
            .map(|c| {
                let pts = parse_points(c.attribute("points").expect("points"));
                // A diamond: its top and bottom vertices share the centre's x, its left and right the centre's y.
                (pts[0].0, pts[1].1)
            })
            .collect();
        let mc = &fig.series[4].points;
        assert_eq!(markers.len(), mc.len());
        for (m, p) in markers.iter().zip(mc) {
            let e = expected_px(&layout, p[0], p[1]);
            assert!((m.0 - e.0).abs() <= HALF_RES_PX && (m.1 - e.1).abs() <= HALF_RES_PX);
        }
    }
}

#[test]
fn the_band_is_a_translucent_polygon_between_its_edges() {
    let fig = velocity_figure();
    let svg = fig.to_svg(1000, 700);
    let doc = Document::parse(&svg).expect("the SVG parses");
    let layout = fig.layout(1000, 700);
    let band = group(&doc, "series")
        .into_iter()
        .find(|g| g.children().any(|c| c.has_tag_name("title") && c.text() == Some("Monte Carlo 95 %")))
        .expect("present");
    let poly = band.children().find(|c| c.has_tag_name("polygon")).expect("present");
    assert_eq!(poly.attribute("fill-opacity"), Some("0.25"));
    let pts = parse_points(poly.attribute("points").expect("points"));
    let n = fig.series[0].points.len();
    assert_eq!(pts.len(), 2 * n);
    let svme_lab::figure::SeriesKind::Band { upper, .. } = &fig.series[0].kind else { panic!() };
    for (i, p) in fig.series[0].points.iter().enumerate() {
        let up = expected_px(&layout, p[0], upper[i]);
        let lo = expected_px(&layout, p[0], p[1]);
        assert!((pts[i].1 - up.1).abs() <= HALF_RES_PX, "upper edge first");
        assert!((pts[2 * n - 1 - i].1 - lo.1).abs() <= HALF_RES_PX, "lower edge back");
    }
}

#[test]
fn log_axes_put_decades_at_their_pixels() {
    let pts: Vec<[f64; 2]> =
        (0..=50).map(|i| 10f64.powf(-2.0 + f64::from(i) * 0.1)).map(|x| [x, 3.0 * x * x]).collect();
    let fig = Figure::new("log–log", "correlation interval Tn (s)", "bias (u)")
        .with_log_axes(true, true)
        .with_series(Series::line("bias", [0, 0x72, 0xb2], 2.0, Pattern::Solid, pts.clone()));
    let svg = fig.to_svg(900, 700);
    let doc = Document::parse(&svg).expect("the SVG parses");
    let layout = fig.layout(900, 700);
    let [left, top, right, bottom] = layout.plot_px;
    let (lx0, lx1) = (layout.x_range[0].log10(), layout.x_range[1].log10());
    let (ly0, ly1) = (layout.y_range[0].log10(), layout.y_range[1].log10());
    assert!(lx0 < -2.0 && lx1 > 3.0, "{:?}", layout.x_range);

    // x: every decade 10^-2 … 10^3 labelled `10` with a raised exponent, centred on its px.
    let labels: Vec<Node<'_, '_>> = doc.descendants().filter(|n| n.has_tag_name("text")).collect();
    for k in -2..=3 {
        let expect_x = left + (f64::from(k) - lx0) / (lx1 - lx0) * (right - left);
        let exponent = format!("{k}").replace('-', "\u{2212}");
        let label = labels
            .iter()
            .find(|n| {
                n.attribute("text-anchor") == Some("middle")
                    && n.children().next().and_then(|c| c.text()) == Some("10")
                    && n.children().any(|c| c.has_tag_name("tspan") && c.text() == Some(exponent.as_str()))
            })
            .filter(|n| (attr_f64(**n, "x") - expect_x).abs() <= HALF_RES_PX)
            .unwrap_or_else(|| panic!("no label 10^{k} at x = {expect_x}"));
        let sup = label.children().find(|c| c.has_tag_name("tspan")).expect("present");
        assert!(attr_f64(sup, "dy") < 0.0, "raised");
    }
    // y: the major grid lines at the decades.
    let grid: Vec<Vec<(f64, f64)>> = group(&doc, "grid")[0]
        .children()
        .filter(|c| c.has_tag_name("polyline") && c.attribute("stroke") == Some("#d9d9d9"))
        .map(|c| parse_points(c.attribute("points").expect("points")))
        .collect();
    let mut found = 0;
    for k in -4..=7 {
        let v = 10f64.powi(k);
        if v < layout.y_range[0] || v > layout.y_range[1] {
            continue;
        }
        let expect_y = bottom - (f64::from(k) - ly0) / (ly1 - ly0) * (bottom - top);
        assert!(
            grid.iter().any(|g| g[0].1 == g[1].1 && (g[0].1 - expect_y).abs() <= HALF_RES_PX),
            "no grid line at 10^{k}, y = {expect_y}"
        );
        found += 1;
    }
    assert!(found >= 3);
    // The line's vertices on log axes.
    let line = &series_polylines(&doc, "bias")[0];
    for (&(px, py), p) in line.iter().zip(&pts) {
        let (ex, ey) = expected_px(&layout, p[0], p[1]);
        assert!((px - ex).abs() <= HALF_RES_PX && (py - ey).abs() <= HALF_RES_PX);
    }
}

#[test]
fn xml_specials_in_texts_are_escaped_and_the_document_parses() {
    let name = r#"a<b & "c" 'd'> ]]> &amp;"#;
    let fig = Figure::new("R&D <test>", "x \"quoted\" (m)", "y 'single' (m/s)").with_series(Series::line(
        name,
        [1, 2, 3],
        1.0,
        Pattern::Solid,
        vec![[0.0, 0.0], [1.0, 1.0]],
    ));
    let svg = fig.to_svg(800, 600);
    let doc = Document::parse(&svg).expect("parses");
    let texts = all_texts(&doc);
    for t in ["R&D <test>", "x \"quoted\" (m)", "y 'single' (m/s)", name] {
        assert!(texts.iter().any(|x| x == t), "{t} not in {texts:?}");
    }
    let _ = series_polylines(&doc, name);
}

#[test]
fn cyrillic_and_greek_texts_survive() {
    let fig = Figure::new("Похибка швидкості", "час t (с)", "σ швидкості (u/с)").with_series(Series::line(
        "повна",
        [0, 0, 0],
        1.0,
        Pattern::Solid,
        vec![[0.0, 1.0], [1.0, 2.0]],
    ));
    let doc_text = fig.to_svg(800, 600);
    let doc = Document::parse(&doc_text).expect("the SVG parses");
    let texts = all_texts(&doc);
    for t in ["Похибка швидкості", "час t (с)", "σ швидкості (u/с)", "повна"] {
        assert!(texts.iter().any(|x| x == t));
    }
}

#[test]
fn non_finite_points_break_the_line() {
    let pts = vec![
        [0.0, 1.0],
        [1.0, 2.0],
        [2.0, f64::NAN],
        [3.0, 1.0],
        [4.0, 3.0],
        [f64::INFINITY, 1.0],
        [6.0, 2.0],
        [7.0, 1.0],
        [8.0, 0.5],
    ];
    let fig = Figure::new("gaps", "x", "y").with_series(Series::line("s", [0, 0, 0], 1.0, Pattern::Solid, pts.clone()));
    let svg = fig.to_svg(800, 600);
    let doc = Document::parse(&svg).expect("the SVG parses");
    let layout = fig.layout(800, 600);
    let lines = series_polylines(&doc, "s");
    assert_eq!(lines.iter().map(Vec::len).collect::<Vec<_>>(), [2, 2, 3]);
    let finite: Vec<&[f64; 2]> = pts.iter().filter(|p| p[0].is_finite() && p[1].is_finite()).collect();
    for (&(px, py), p) in lines.iter().flatten().zip(finite) {
        let (ex, ey) = expected_px(&layout, p[0], p[1]);
        assert!((px - ex).abs() <= HALF_RES_PX && (py - ey).abs() <= HALF_RES_PX);
    }
    assert!(!svg.contains("NaN") && !svg.contains("inf"));
    // The fit ignores the non-finite points.
    assert!(layout.x_range[1] < 9.0 && layout.y_range[0] > 0.0);
}

#[test]
fn non_positive_values_on_a_log_axis_are_skipped() {
    let pts = vec![[1.0, 1.0], [2.0, 10.0], [3.0, 0.0], [4.0, -1.0], [5.0, 100.0], [6.0, 1000.0]];
    let fig = Figure::new("", "x", "y").with_log_axes(false, true).with_series(Series::line(
        "s",
        [0, 0, 0],
        1.0,
        Pattern::Solid,
        pts,
    ));
    let doc_text = fig.to_svg(800, 600);
    let doc = Document::parse(&doc_text).expect("the SVG parses");
    assert_eq!(series_polylines(&doc, "s").iter().map(Vec::len).collect::<Vec<_>>(), [2, 2]);
}

#[test]
fn given_bounds_are_respected_and_the_series_clipped_to_the_data_area() {
    let pts: Vec<[f64; 2]> = (0..=200).map(|i| f64::from(i) * 0.1).map(|x| [x, x.sin() * 3.0]).collect();
    let fig = Figure::new("zoomed", "x (s)", "y (u)").with_bounds([2.0, 18.0, -1.0, 1.0]).with_series(Series::line(
        "s",
        [0, 0, 0],
        1.0,
        Pattern::DashDot,
        pts.clone(),
    ));
    let layout = fig.layout(800, 600);
    assert_eq!(layout.x_range, [2.0, 18.0]);
    assert_eq!(layout.y_range, [-1.0, 1.0]);
    let svg = fig.to_svg(800, 600);
    let doc = Document::parse(&svg).expect("the SVG parses");
    // The clip path is the data area, and the series' group uses it.
    let clip = doc.descendants().find(|n| n.has_tag_name("clipPath")).expect("present");
    let id = clip.attribute("id").expect("present");
    let rect = clip.children().find(|n| n.has_tag_name("rect")).expect("present");
    let [left, top, right, bottom] = layout.plot_px;
    assert!((attr_f64(rect, "x") - left).abs() <= HALF_RES_PX && (attr_f64(rect, "y") - top).abs() <= HALF_RES_PX);
    assert!((attr_f64(rect, "width") - (right - left)).abs() <= 2.0 * HALF_RES_PX);
    assert!((attr_f64(rect, "height") - (bottom - top)).abs() <= 2.0 * HALF_RES_PX);
    let g = group(&doc, "series")[0];
    assert_eq!(g.attribute("clip-path"), Some(format!("url(#{id})").as_str()));
    // Vertices stay near the data area (far-off parts are cut before writing); those of
    // points inside the bounds are the points.
    let lines = series_polylines(&doc, "s");
    assert!(lines.len() > 1, "the line leaves and re-enters the y range");
    let font = layout.font_px;
    for &(px, py) in lines.iter().flatten() {
        assert!(px >= left - 4.0 * font - 0.01 && px <= right + 4.0 * font + 0.01);
        assert!(py >= top - 4.0 * font - 0.01 && py <= bottom + 4.0 * font + 0.01);
    }
    let dash = g
        .children()
        .find(|c| c.has_tag_name("polyline"))
        .expect("present")
        .attribute("stroke-dasharray")
        .expect("present");
    assert_eq!(dash.split_whitespace().count(), 4, "dash-dot");
    for p in pts.iter().filter(|p| (2.0..=18.0).contains(&p[0]) && (-1.0..=1.0).contains(&p[1])) {
        let e = expected_px(&layout, p[0], p[1]);
        assert!(
            lines.iter().flatten().any(|v| (v.0 - e.0).abs() <= HALF_RES_PX && (v.1 - e.1).abs() <= HALF_RES_PX),
            "{p:?}"
        );
    }
}

#[test]
fn the_legend_never_covers_the_data_area_and_every_axis_has_three_labels() {
    let fig = velocity_figure();
    for (w, h) in [(1200, 800), (1920, 1080), (640, 480), (390, 844), (300, 200)] {
        let l = fig.layout(w, h);
        let [pl, pt, pr, pb] = l.plot_px;
        let [ll, lt, lr, lb] = l.legend_px.expect("a legend");
        let apart = lr <= pl || ll >= pr || lb <= pt || lt >= pb;
        assert!(apart, "{w}×{h}: legend {:?} over data {:?}", l.legend_px, l.plot_px);
        assert!(
            ll >= 0.0 && lt >= 0.0 && lr <= f64::from(w) && lb <= f64::from(h),
            "{w}×{h}: legend inside the drawing"
        );
        assert!(pl > 0.0 && pr < f64::from(w) && pt > 0.0 && pb < f64::from(h) && pr > pl && pb > pt);
        for ticks in [&l.x_ticks, &l.y_ticks] {
            assert!(ticks.iter().filter(|t| t.label.is_some()).count() >= 3, "{w}×{h}: {ticks:?}");
        }
    }
}

#[test]
fn linear_ticks_fall_on_one_two_five_steps_at_their_pixels() {
    let fig = Figure::new("", "x", "y").with_bounds([0.0, 10.0, -0.5, 2.5]).with_series(Series::line(
        "s",
        [0, 0, 0],
        1.0,
        Pattern::Solid,
        vec![[0.0, 0.0], [10.0, 2.0]],
    ));
    let l = fig.layout(1000, 600);
    let xs: Vec<f64> = l.x_ticks.iter().map(|t| t.value).collect();
    let step = xs[1] - xs[0];
    let mantissa = step / 10f64.powf(step.log10().floor());
    assert!([1.0, 2.0, 5.0].iter().any(|m| (mantissa - m).abs() < 1e-9), "{step}");
    let svg = fig.to_svg(1000, 600);
    let doc = Document::parse(&svg).expect("the SVG parses");
    for t in &l.x_ticks {
        let label = t.label.as_deref().expect("present");
        let node = doc
            .descendants()
            .find(|n| n.has_tag_name("text") && n.attribute("text-anchor") == Some("middle") && texts_of(*n) == label)
            .unwrap_or_else(|| panic!("{label}"));
        let expect = l.plot_px[0] + (t.value - 0.0) / 10.0 * (l.plot_px[2] - l.plot_px[0]);
        assert!((attr_f64(node, "x") - expect).abs() <= HALF_RES_PX);
        assert!((label.replace('\u{2212}', "-").parse::<f64>().expect("present") - t.value).abs() < 1e-9);
    }
}

#[test]
fn an_empty_figure_still_draws() {
    let fig = Figure::new("", "", "");
    let doc_text = fig.to_svg(200, 100);
    let doc = Document::parse(&doc_text).expect("the SVG parses");
    assert!(group(&doc, "legend").is_empty());
    #[cfg(feature = "png-figures")]
    assert!(fig.to_png(200, 100).is_ok());
}

#[cfg(feature = "png-figures")]
#[test]
fn png_is_the_asked_size_and_draws_the_series_in_its_colour() {
    let colour = [0xd6, 0x27, 0x28];
    let pts: Vec<[f64; 2]> = (0..=10).map(|i| [f64::from(i), 1.0]).collect();
    let fig = Figure::new("Похибка (PNG)", "time (s)", "error (u)")
        .with_bounds([0.0, 10.0, 0.0, 2.0])
        .with_series(Series::line("flat", colour, 6.0, Pattern::Solid, pts));
    let png = fig.to_png(640, 400).expect("a PNG");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let pixmap = tiny_skia::Pixmap::decode_png(&png).expect("decodes");
    assert_eq!((pixmap.width(), pixmap.height()), (640, 400));
    let layout = fig.layout(640, 400);
    let at = |x: f64, y: f64| {
        let p = pixmap.pixel(x.round() as u32, y.round() as u32).expect("present").demultiply();
        [p.red(), p.green(), p.blue()]
    };
    assert_eq!(at(1.0, 1.0), [255, 255, 255], "white background");
    let (x, y) = expected_px(&layout, 5.0, 1.0);
    let c = at(x, y);
    assert!(c.iter().zip(colour).all(|(a, b)| a.abs_diff(b) <= 8), "{c:?} on the line");
    let (x_off, y_off) = expected_px(&layout, 5.3, 1.7);
    assert_eq!(at(x_off, y_off), [255, 255, 255], "off the line, between grid lines");
    // The title's band has ink (the Cyrillic glyphs were drawn).
    let font = layout.font_px;
    let band_top = (font * 0.8) as u32;
    let band_bottom = (font * 0.8 + font * 1.3) as u32;
    let inked = (band_top..band_bottom)
        .flat_map(|y| (0..640).map(move |x| (x, y)))
        .filter(|&(x, y)| pixmap.pixel(x, y).is_some_and(|p| p.red() < 100))
        .count();
    assert!(inked > 100, "{inked} dark pixels in the title");
}

#[cfg(feature = "png-figures")]
#[test]
fn png_refuses_an_empty_or_huge_size() {
    let fig = velocity_figure();
    assert_eq!(fig.to_png(0, 100), Err(FigureError::Size { width_px: 0, height_px: 100 }));
    assert!(matches!(fig.to_png(100, 100_000), Err(FigureError::Size { .. })));
}

#[test]
fn the_figure_command_writes_the_velocity_plot_as_svg() {
    let dir = std::env::temp_dir().join(format!("svme-figure-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("present");
    let out = dir.join("velocity.svg");
    let args = ["svme-lab", "figure", "--plot", "velocity", "--estimators", "ls,kalman", "--size", "900x600", "--out"];
    let code = svme_lab::cli::main_with_args(args.iter().map(Into::into).chain([out.clone().into_os_string()]));
    assert_eq!(code, Some(0));
    let svg = std::fs::read_to_string(&out).expect("present");
    let doc = Document::parse(&svg).expect("the SVG parses");
    assert_eq!(doc.root_element().attribute("width"), Some("900"));
    let texts = all_texts(&doc);
    for t in ["Velocity error, RMS", "time t (s)", "RMS velocity error (u/s)", "total", "SVME part", "noise part"] {
        assert!(texts.iter().any(|x| x == t), "{t}");
    }
    assert_eq!(group(&doc, "series").len(), 2 * 3 + 3);
    let bad = svme_lab::cli::main_with_args(["svme-lab", "figure", "--plot", "speed", "--out", "-"].map(Into::into));
    assert_eq!(bad, Some(2));
    let bad = svme_lab::cli::main_with_args(["svme-lab", "figure", "--size", "10x10", "--out", "-"].map(Into::into));
    assert_eq!(bad, Some(2));
    std::fs::remove_dir_all(&dir).expect("present");
}

#[test]
fn heat_map_cells_fill_their_edges_on_log_axes() {
    let (xe, ye) = (vec![1.0, 10.0, 100.0], vec![0.5, 5.0, 50.0]);
    let colours = vec![[10, 0, 0], [20, 0, 0], [30, 0, 0], [40, 0, 0]];
    let fig = Figure::new("cells", "x (s)", "y (Hz)").with_log_axes(true, true).with_series(Series::cells(
        "map",
        xe.clone(),
        ye.clone(),
        colours,
    ));
    let l = fig.layout(800, 600);
    // The fit spans the edges (with its margin), so every cell is inside.
    assert!(l.x_range[0] <= 1.0 && l.x_range[1] >= 100.0 && l.y_range[0] <= 0.5 && l.y_range[1] >= 50.0);
    let svg = fig.to_svg(800, 600);
    let doc = Document::parse(&svg).expect("parses");
    let g = group(&doc, "series").into_iter().next().expect("the map's group");
    let rects: Vec<Node<'_, '_>> = g.children().filter(|n| n.has_tag_name("rect")).collect();
    assert_eq!(rects.len(), 4);
    // Row by row, x fastest: cell (i, j) has colour j·2 + i and spans its edges' px (± the
    // quarter-px overlap that hides seams).
    for (k, r) in rects.iter().enumerate() {
        let (i, j) = (k % 2, k / 2);
        assert_eq!(r.attribute("fill"), Some(format!("#{:02x}0000", 10 * (k + 1)).as_str()));
        let (x0, y1) = expected_px(&l, xe[i], ye[j]);
        let (x1, y0) = expected_px(&l, xe[i + 1], ye[j + 1]);
        assert!((attr_f64(*r, "x") - (x0 - 0.25)).abs() < 0.01, "cell {k}");
        assert!((attr_f64(*r, "y") - (y0 - 0.25)).abs() < 0.01, "cell {k}");
        assert!((attr_f64(*r, "width") - (x1 - x0 + 0.5)).abs() < 0.02, "cell {k}");
        assert!((attr_f64(*r, "height") - (y1 - y0 + 0.5)).abs() < 0.02, "cell {k}");
    }
    // A heat map is named by its key, not in the legend.
    assert!(group(&doc, "legend").is_empty());
}
