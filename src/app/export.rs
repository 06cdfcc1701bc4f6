//! Files out and in: curves as CSV (the CLI's columns), the study (scenario and every
//! view's settings) as JSON, a PNG of the window.

use std::path::{Path, PathBuf};

use super::results::Results;
use crate::analysis::csv;
use crate::analysis::monte_carlo::McResult;
use crate::study::{FileKind, Study};

/// Writes one CSV per estimator (and per Monte Carlo), returns the files written.
pub fn write_curves(dir: &Path, results: &Results, mc: Option<&[McResult]>) -> std::io::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir)?;
    let mut written = Vec::new();
    for c in &results.curves {
        let path = dir.join(format!("svme-curves-{}.csv", c.kind.name()));
        std::fs::write(&path, csv::curves_csv(c, 1))?;
        written.push(path);
    }
    for r in mc.unwrap_or_default() {
        let path = dir.join(format!("svme-mc-{}.csv", r.kind.name()));
        std::fs::write(&path, csv::mc_csv(r))?;
        written.push(path);
    }
    Ok(written)
}

/// Writes the study (everything a design study needs) as JSON.
pub fn write_study(path: &Path, study: &Study) -> std::io::Result<()> {
    std::fs::write(path, study.to_json())
}

/// Reads and checks a study or a plain scenario file; the message names the bad field.
pub fn read_study(path: &Path) -> Result<(Study, FileKind), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    Study::from_json_kind(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Encodes an egui screenshot as PNG.
pub fn write_png(path: &Path, image: &egui::ColorImage) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let [w, h] = image.size;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), w as u32, h as u32);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(image.as_raw()).map_err(|e| e.to_string())
}
