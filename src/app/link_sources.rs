//! The error sources in a link: `src=NAME:MODEL:TN:SIGMA_AM[:unmodelled]`, one key per
//! source in order (the name percent-encoded), as the CLI's `--source`. A link with `src`
//! keys sets every source from them (the first replaces `shape`, `tn`, `sam`, which are
//! written too, mirroring it); a link without them is the one source of `shape`, `tn`,
//! `sam`, as links always were.

use super::i18n::{fill, scenario_error};
use crate::model::ranges::{self, quote};
use crate::model::scenario::source_field;
use crate::model::source::{self, Source, SourceModel};
use crate::model::{Scenario, ScenarioError};

/// Characters a name keeps as they are in a link (RFC 3986's unreserved).
fn unreserved(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.' | '~')
}

/// A name percent-encoded (UTF-8 bytes) for a link.
fn encode(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    for c in name.chars() {
        if unreserved(c) {
            out.push(c);
        } else {
            let mut buf = [0u8; 4];
            for b in c.encode_utf8(&mut buf).bytes() {
                out.push_str(&format!("%{b:02X}"));
            }
        }
    }
    out
}

/// A percent-encoded text decoded; `None` when it is not valid (a bad escape, not UTF-8).
fn decode(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = text.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The `&src=…` keys of a scenario: none for the plain one-source scenario.
pub fn sources_fragment(s: &Scenario) -> String {
    if s.is_plain_single() {
        return String::new();
    }
    s.sources()
        .iter()
        .map(|src| {
            let tail = if src.modelled { "" } else { ":unmodelled" };
            format!("&src={}:{}:{}:{}{tail}", encode(&src.name), src.model.name(), src.tn_s, src.sigma_am)
        })
        .collect()
}

/// Parses the value of the `index`-th `src` key, checking its numbers against the range
/// table; a refusal names the source and the field.
pub fn parse_source(index: usize, value: &str) -> Result<Source, String> {
    let form = || fill("src = '{value}': NAME:MODEL:TN:SIGMA_AM[:unmodelled]", &[("value", &quote(value))]);
    let parts: Vec<&str> = value.split(':').collect();
    if !(4..=5).contains(&parts.len()) {
        return Err(form());
    }
    let name = decode(parts[0]).ok_or_else(form)?;
    if let Some(problem) = source::name_problem(&name) {
        let e = ScenarioError { field: source_field(index, &name, "name"), value: quote(&name), range: problem };
        return Err(scenario_error(&e));
    }
    let model = SourceModel::from_name(parts[1]).ok_or_else(|| {
        fill(
            "src “{name}”: model '{model}' is not one of linear, sine, sine-phase, constant, gauss-markov",
            &[("name", &quote(&name)), ("model", &quote(parts[1]))],
        )
    })?;
    let mut numbers = [0.0; 2];
    for ((range, text), out) in [(&ranges::TN_S, parts[2]), (&ranges::SIGMA_AM, parts[3])].into_iter().zip(&mut numbers)
    {
        let field = source_field(index, &name, range.field);
        let v = text
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| fill("{key} = '{v}' is not a finite number", &[("key", &field), ("v", &quote(text))]))?;
        if !range.contains(v) {
            return Err(scenario_error(&ScenarioError { field, ..range.error(v) }));
        }
        *out = v;
    }
    let modelled = match parts.get(4) {
        None => true,
        Some(&"unmodelled") => false,
        Some(other) => {
            return Err(fill(
                "src “{name}”: '{other}' must be 'unmodelled' (or absent)",
                &[("name", &quote(&name)), ("other", &quote(other))],
            ));
        }
    };
    Ok(Source { name, model, tn_s: numbers[0], sigma_am: numbers[1], modelled })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_survive_encoding() {
        for name in ["thermal drift", "a&b=c#d%e", "лобування", "x~y.z-_"] {
            assert_eq!(decode(&encode(name)).as_deref(), Some(name));
            assert!(!encode(name).contains(['&', '=', '#', ' ', ':']));
        }
        assert_eq!(decode("%zz"), None);
        assert_eq!(decode("%4"), None);
    }

    #[test]
    fn bad_values_name_the_source_and_field() {
        let e = parse_source(1, "thermal%20drift:linear:-5:1").expect_err("bad Tn");
        assert!(e.contains("thermal drift") && e.contains("tn_s"), "{e}");
        let e = parse_source(2, "multipath:sine-phase:60:abc").expect_err("bad σ_am");
        assert!(e.contains("multipath") && e.contains("sigma_am"), "{e}");
        let e = parse_source(0, "lobing:square:60:1").expect_err("bad model");
        assert!(e.contains("lobing") && e.contains("square"), "{e}");
        let ok = parse_source(0, "north%20alignment:constant:300:1:unmodelled").expect("good");
        assert_eq!(ok, Source::new("north alignment", SourceModel::Constant, 300.0, 1.0).unmodelled());
    }
}
