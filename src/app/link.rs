//! Shareable links: the scenario and the view in the URL fragment, and the page title.
//!
//! Fragment: `#v1&shape=sine&tn=60&sam=1&rate=10&noise=0.3&tmax=60&u0=0&udot=0.2&q=0&nmax=100
//! &cal=0.2,0.2&seed=1&runs=200&run=0&est=ls,recursive,memory,augmented,consider&view=errors&norm=0&lang=en`.
//! Every key is optional (missing ones take the defaults); a bad one is reported by name.
//! Several error sources: one `src=NAME:MODEL:TN:SIGMA_AM[:unmodelled]` each (see `link_sources.rs`).

use super::i18n::{Lang, fill, scenario_error};
use super::settings::{PlotKey, Settings, Theme, View};
use crate::estimate::{EstimatorKind, EstimatorSet};
use crate::model::ranges::{self, quote};
use crate::model::{Calibration, SvmeModel};

/// The fragment (without `#`) that reproduces these settings.
pub fn to_fragment(st: &Settings) -> String {
    let s = &st.scenario;
    let e = &s.estimators;
    let est: Vec<&str> = st.enabled_kinds().into_iter().map(EstimatorKind::name).collect();
    let mut f = format!(
        "v1&shape={}&tn={}&sam={}&rate={}&noise={}&tmax={}&u0={}&udot={}&q={}&nmax={}&seed={}&runs={}&run={}&est={}&view={}&norm={}&lang={}",
        s.svme.name(),
        s.tn_s,
        s.sigma_am,
        s.rate_hz,
        s.sigma_n,
        s.t_max_s,
        s.u0,
        s.u_dot,
        e.q,
        e.n_max,
        s.seed,
        st.mc_runs,
        st.highlighted_run,
        est.join(","),
        match st.view {
            View::Tracks => "tracks",
            View::Errors => "errors",
            View::Sweep => "sweep",
            View::Plan => "plan",
            View::Paper => "paper",
            View::Budget => "budget",
        },
        u8::from(st.normalised),
        st.lang.code(),
    );
    if let Some(c) = e.calibration {
        f.push_str(&format!("&cal={},{}", c.rate_hz, c.sigma));
    }
    f.push_str(&super::link_sources::sources_fragment(s));
    if st.by_source {
        f.push_str("&bysrc=1");
    }
    f.push_str(&format!("&plot={}", st.plot.code()));
    if st.theme != Theme::System {
        f.push_str(&format!("&theme={}", st.theme.code()));
    }
    f
}

/// Whether a fragment asks for an embed (`#embed&plot=velocity&…`): only that plot, with
/// its legend and a link to the app.
pub fn is_embed(fragment: &str) -> bool {
    fragment.trim_start_matches('#').split('&').any(|k| k == "embed")
}

fn num(key: &str, v: &str) -> Result<f64, String> {
    v.parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| fill("{key} = '{v}' is not a finite number", &[("key", &quote(key)), ("v", &quote(v))]))
}

fn whole(key: &str, v: &str) -> Result<u64, String> {
    v.parse::<u64>()
        .map_err(|_| fill("{key} = '{v}' is not a whole number ≥ 0", &[("key", &quote(key)), ("v", &quote(v))]))
}

/// A whole number of the range table, parsed as what it is (never through a cast that
/// wraps on a 32-bit target).
fn whole_in(range: &ranges::ParamRange, v: &str) -> Result<u64, String> {
    ranges::parse_whole(range, v).map_err(|e| scenario_error(&e))
}

/// Settings from a fragment (with or without `#`), checked like a saved scenario.
pub fn from_fragment(fragment: &str) -> Result<Settings, String> {
    let mut st = Settings::default();
    let mut sources = Vec::new();
    let body = fragment.trim_start_matches('#');
    for pair in body.split('&').filter(|p| !p.is_empty()) {
        let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
        let sc = &mut st.scenario;
        match key {
            "v1" => {}
            "shape" => {
                sc.svme = SvmeModel::from_name(value).ok_or_else(|| {
                    fill("shape = '{value}': one of sine, linear, constant, gauss-markov", &[("value", &quote(value))])
                })?
            }
            "tn" => sc.tn_s = num(key, value)?,
            "sam" => sc.sigma_am = num(key, value)?,
            "rate" => sc.rate_hz = num(key, value)?,
            "noise" => sc.sigma_n = num(key, value)?,
            "tmax" => sc.t_max_s = num(key, value)?,
            "u0" => sc.u0 = num(key, value)?,
            "udot" => sc.u_dot = num(key, value)?,
            "q" => sc.estimators.q = num(key, value)?,
            "nmax" => {
                let n = whole_in(&ranges::N_MAX, value)?;
                sc.estimators.n_max = usize::try_from(n).map_err(|_| scenario_error(&ranges::N_MAX.error(n as f64)))?;
            }
            "seed" => sc.seed = whole(key, value)?,
            "cal" => {
                let (r, s) = value
                    .split_once(',')
                    .ok_or_else(|| fill("cal = '{value}': rate,noise (Hz,u)", &[("value", &quote(value))]))?;
                sc.estimators.calibration =
                    Some(Calibration { rate_hz: num("cal rate", r)?, sigma: num("cal noise", s)? });
            }
            "runs" => st.mc_runs = whole_in(&ranges::MC_RUNS, value)? as usize,
            "run" => st.highlighted_run = whole_in(&ranges::HIGHLIGHTED_RUN, value)?,
            "est" => {
                let mut enabled = EstimatorSet::NONE;
                for name in value.split(',').filter(|n| !n.is_empty()) {
                    let kind = EstimatorKind::from_name(name).ok_or_else(|| {
                        fill(
                            "est: unknown estimator '{name}' (ls, recursive, memory, kalman, augmented, consider)",
                            &[("name", &quote(name))],
                        )
                    })?;
                    enabled.set(kind, true);
                }
                st.enabled = enabled;
            }
            "view" => {
                st.view = match value {
                    "tracks" => View::Tracks,
                    "errors" => View::Errors,
                    "sweep" => View::Sweep,
                    "plan" => View::Plan,
                    "paper" => View::Paper,
                    "budget" => View::Budget,
                    _ => {
                        return Err(fill(
                            "view = '{value}': tracks, errors, sweep, plan, paper or budget",
                            &[("value", &quote(value))],
                        ));
                    }
                }
            }
            "norm" => st.normalised = value == "1",
            "bysrc" => st.by_source = value == "1",
            "src" => sources.push(super::link_sources::parse_source(sources.len(), value)?),
            "plot" => {
                st.plot = PlotKey::from_code(value).ok_or_else(|| {
                    let all: Vec<&str> = PlotKey::ALL.iter().map(|p| p.code()).collect();
                    fill("plot = '{value}': one of {all}", &[("value", &quote(value)), ("all", &all.join(", "))])
                })?
            }
            "theme" => {
                st.theme = Theme::from_code(value)
                    .ok_or_else(|| fill("theme = '{value}': light, dark or system", &[("value", &quote(value))]))?
            }
            "embed" => {}
            "lang" => {
                st.lang = Lang::from_code(value)
                    .ok_or_else(|| fill("lang = '{value}': en or uk", &[("value", &quote(value))]))?
            }
            _ => return Err(fill("unknown key '{key}'", &[("key", &quote(key))])),
        }
    }
    st.scenario.set_sources(sources);
    st.validate().map_err(|e| scenario_error(&e))?;
    Ok(st)
}

/// The page title for these settings, e.g. `SVME Lab — sine, Tn 60 s, σ_am 1, 10 Hz`.
pub fn title(st: &Settings) -> String {
    let s = &st.scenario;
    fill(
        "SVME Lab — {shape}, Tn {tn} s, σ_am {sam}, {rate} Hz",
        &[("shape", &s.svme.name()), ("tn", &s.tn_s), ("sam", &s.sigma_am), ("rate", &s.rate_hz)],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fragments_round_trip() {
        let mut st = Settings::default();
        st.scenario.tn_s = 123.5;
        st.scenario.svme = SvmeModel::GaussMarkov;
        st.scenario.estimators.calibration = Some(Calibration { rate_hz: 0.5, sigma: 0.25 });
        st.view = View::Tracks;
        st.normalised = true;
        st.lang = Lang::Uk;
        st.theme = Theme::Light;
        st.plot = PlotKey::Nees;
        st.enabled = EstimatorSet::of(&[EstimatorKind::Recursive, EstimatorKind::Kalman, EstimatorKind::Augmented]);
        let back = from_fragment(&to_fragment(&st)).expect("round trip");
        assert_eq!(back.scenario, st.scenario);
        assert_eq!(back.enabled, st.enabled);
        assert_eq!(back.view, st.view);
        assert!(back.normalised);
        assert_eq!(back.lang, Lang::Uk);
        assert_eq!((back.theme, back.plot), (Theme::Light, PlotKey::Nees));
        assert!(is_embed("#embed&plot=velocity") && !is_embed("#v1&plot=velocity") && !is_embed("#embedded"));
    }

    #[test]
    fn bad_fragments_name_the_field() {
        for (frag, field) in [
            ("#v1&tn=-5", "tn_s"),
            ("#v1&rate=abc", "rate"),
            ("#v1&shape=square", "shape"),
            ("#v1&est=ls,oracle", "oracle"),
            ("#v1&runs=99999", "runs"),
            ("#v1&colour=red", "colour"),
            ("#v1&tn=inf", "tn"),
            ("#v1&lang=fr", "lang"),
            ("#v1&nmax=4294967298", "n_max"),
            ("#v1&nmax=4294967297", "n_max"),
            ("#v1&nmax=1e9", "n_max"),
            ("#v1&runs=10001", "mc_runs"),
            ("#benchmark", "benchmark"),
        ] {
            let err = from_fragment(frag).expect_err(frag);
            assert!(err.contains(field), "{frag}: '{err}' should name {field}");
        }
        assert_eq!(from_fragment("").expect("empty is the defaults"), Settings::default());
        // A long bad value is quoted short, so the notice fits the status bar.
        let long = format!("#v1&{}=1", "k".repeat(100_000));
        assert!(from_fragment(&long).expect_err("unknown key").chars().count() < 120);
    }

    #[test]
    fn values_valid_anywhere_are_taken_as_they_are() {
        // Outside the sliders' spans but inside the range table: kept exactly, not clamped.
        let st = from_fragment("#v1&tn=1e7&tmax=1e7&rate=0.001&sam=1e5&q=1e12&u0=1e12&nmax=1000000000")
            .expect("valid everywhere");
        let s = &st.scenario;
        assert_eq!((s.tn_s, s.t_max_s, s.rate_hz, s.sigma_am, s.u0), (1e7, 1e7, 0.001, 1e5, 1e12));
        assert_eq!((s.estimators.q, s.estimators.n_max), (1e12, 1_000_000_000));
        assert_eq!(from_fragment("#v1&tn=0.001&tmax=0.001&rate=1e5").expect("valid").scenario.tn_s, 0.001);
    }

    #[test]
    fn title_names_the_scenario() {
        assert_eq!(title(&Settings::default()), "SVME Lab — sine, Tn 60 s, σ_am 1, 10 Hz");
        crate::app::i18n::set_lang(Lang::Uk);
        let uk = title(&Settings::default());
        crate::app::i18n::set_lang(Lang::En);
        assert_eq!(uk, "SVME Lab — sine, Tn 60 с, σ_ам 1, 10 Гц");
    }
}
