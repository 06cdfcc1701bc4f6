//! Browser glue: the URL fragment and the page title follow the settings; `#bench` times
//! the full recompute (`super::bench`).

use super::settings::Settings;
use super::{SvmeApp, link};

fn window() -> Option<web_sys::Window> {
    web_sys::window()
}

/// The fragment of the page's URL, without `#`.
pub fn fragment() -> String {
    window().and_then(|w| w.location().hash().ok()).unwrap_or_default().trim_start_matches('#').to_owned()
}

/// Key of the settings in the page's localStorage.
const LOCAL_KEY: &str = "svme-lab-settings";

fn local_storage() -> Option<web_sys::Storage> {
    window()?.local_storage().ok().flatten()
}

/// The settings this browser saved last, as JSON.
fn load_local() -> Option<String> {
    local_storage()?.get_item(LOCAL_KEY).ok().flatten()
}

/// Remembers the settings in this browser (best effort: private modes may refuse).
fn save_local(settings: &Settings) {
    if let Some(s) = local_storage() {
        let _ = s.set_item(LOCAL_KEY, &settings.to_json());
    }
}

/// The page's full URL.
pub fn href() -> String {
    window().and_then(|w| w.location().href().ok()).unwrap_or_default()
}

/// The page's URL with the embed keys taken out: the full app on the same scenario.
pub fn app_href() -> String {
    let href = href();
    let (base, fragment) = href.split_once('#').unwrap_or((href.as_str(), ""));
    let keys: Vec<&str> = fragment.split('&').filter(|k| *k != "embed").collect();
    format!("{base}#{}", keys.join("&"))
}

/// Writes the settings into the URL (without adding history entries) and the title.
pub fn publish(settings: &Settings, embed: bool) {
    save_local(settings);
    let Some(w) = window() else { return };
    if let Some(doc) = w.document() {
        doc.set_title(&link::title(settings));
    }
    if let Ok(history) = w.history() {
        let url = if embed {
            format!("#embed&{}", link::to_fragment(settings))
        } else {
            format!("#{}", link::to_fragment(settings))
        };
        let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&url));
    }
}

/// Times the recomputes of [`super::bench::cases`], to the title and the console; returns
/// the median at the defaults, ms.
pub fn bench() -> f64 {
    let (msg, medians) = super::bench::run();
    web_sys::console::log_1(&msg.clone().into());
    if let Some(doc) = window().and_then(|w| w.document()) {
        doc.set_title(&msg);
    }
    medians.first().copied().unwrap_or(f64::NAN)
}

impl SvmeApp {
    /// The app for a web page: settings from the URL fragment when there is one (a bad
    /// one gives the defaults and a notice naming the field), else from this browser's
    /// localStorage.
    pub fn from_web() -> Self {
        let frag = fragment();
        // Exact keys: `#benchmark` is a (bad) link, not the benchmark.
        let key = frag.split('&').next().unwrap_or_default();
        if key == "bench" {
            let mut app = Self::new(Settings::default());
            let median = bench();
            app.messages.push_text(format!("Benchmark: full recompute median {median:.3} ms"));
            app.bench_mode = true;
            return app;
        }
        if key == "selftest" {
            // The same fingerprint as `svme-lab digest`, for web/check.sh to compare.
            let msg = format!("SVME Lab selftest {}", crate::analysis::digest::reference_digest());
            web_sys::console::log_1(&msg.clone().into());
            if let Some(doc) = window().and_then(|w| w.document()) {
                doc.set_title(&msg);
            }
            let mut app = Self::new(Settings::default());
            app.messages.push_text(msg);
            app.bench_mode = true;
            return app;
        }
        let saved = load_local();
        if frag.is_empty() {
            return Self::from_saved(saved);
        }
        // A link without `lang=` keeps the language this browser remembers.
        let remembered =
            saved.and_then(|text| Settings::from_json(&text).ok()).map_or_else(Default::default, |s| s.lang);
        let has_lang = frag.split('&').any(|p| p.starts_with("lang="));
        match link::from_fragment(&frag) {
            Ok(mut settings) => {
                if !has_lang {
                    settings.lang = remembered;
                }
                let embed = link::is_embed(&frag);
                if embed {
                    settings.view = settings.plot.view();
                    if settings.plot == crate::app::settings::PlotKey::Fig3 {
                        settings.paper_page = crate::app::settings::PaperPage::Figure;
                    }
                }
                let mut app = Self::new(settings);
                if embed {
                    app.mode = super::layout::Mode::Embed;
                }
                app
            }
            Err(e) => {
                let mut app = Self::new(Settings { lang: remembered, ..Settings::default() });
                super::i18n::set_lang(remembered);
                app.messages.push(super::messages::Message::error(
                    "Link not loaded ({e}): defaults shown",
                    vec![("e", super::messages::Arg::Plain(e))],
                ));
                app
            }
        }
    }
}

/// Offers `bytes` to the user as a file download named `name`.
pub fn download(name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    use wasm_bindgen::JsCast as _;
    let fail = |e: wasm_bindgen::JsValue| format!("{e:?}");
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).map_err(fail)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
    let doc = window().and_then(|w| w.document()).ok_or("no document")?;
    let a: web_sys::HtmlAnchorElement = doc.create_element("a").map_err(fail)?.dyn_into().map_err(|_| "no anchor")?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    web_sys::Url::revoke_object_url(&url).map_err(fail)
}
