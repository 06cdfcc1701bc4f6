//! `svme-lab`: with no arguments the app, otherwise a headless subcommand; in the
//! browser, the app in the page's canvas.

/// mimalloc keeps freed memory for the next recompute (see Cargo.toml); the browser's
/// allocator never returns memory anyway.
#[cfg(not(target_arch = "wasm32"))]
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    match svme_lab::cli::main_with_args(std::env::args_os()) {
        Some(code) => std::process::exit(code),
        None => open_app(),
    }
}

#[cfg(all(not(target_arch = "wasm32"), feature = "gui"))]
fn open_app() {
    // Before anything uses rayon: the Monte Carlo's and sweeps' threads below the frames.
    svme_lab::app::priority::lower_rayon_pool();
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default().with_inner_size([1440.0, 900.0]).with_title("SVME Lab"),
        ..Default::default()
    };
    let result = eframe::run_native(
        "SVME Lab",
        options,
        Box::new(|cc| {
            svme_lab::app::fonts::install(&cc.egui_ctx);
            let mut app = svme_lab::app::SvmeApp::from_storage(cc.storage);
            // eframe drops a store it cannot parse and hands over an empty one: say so.
            let ours = cc.storage.and_then(|st| st.get_string(svme_lab::app::STORAGE_KEY));
            let file = eframe::storage_dir("SVME Lab").map(|d| d.join("app.ron"));
            if ours.is_none() && file.as_ref().is_some_and(|f| f.metadata().is_ok_and(|m| m.len() > 0)) {
                app.notice_unreadable_store();
            }
            Ok(Box::new(app))
        }),
    );
    if let Err(e) = result {
        eprintln!("error: cannot open the app window: {e}");
        std::process::exit(1);
    }
}

#[cfg(all(not(target_arch = "wasm32"), not(feature = "gui")))]
fn open_app() {
    svme_lab::cli::print_help();
}

/// Shows a message in the page in place of the canvas (start failure or panic).
#[cfg(target_arch = "wasm32")]
fn show_page_error(text: &str) {
    let Some(doc) = web_sys::window().and_then(|w| w.document()) else { return };
    if let Some(el) = doc.get_element_by_id("loading_text") {
        el.remove();
    }
    if let Some(el) = doc.get_element_by_id("error_text") {
        el.set_text_content(Some(text));
        let _ = el.set_attribute("style", "display: block");
    }
    if let Some(el) = doc.get_element_by_id("svme_canvas") {
        let _ = el.set_attribute("style", "display: none");
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {
    use wasm_bindgen::JsCast as _;

    // Our hook runs first; eframe's, installed by WebRunner::new, chains to it.
    std::panic::set_hook(Box::new(|info| {
        let text = format!("SVME Lab stopped: {info}");
        web_sys::console::error_1(&text.clone().into());
        show_page_error(&format!("{text}\n\nReload the page to start again; the console has the details."));
    }));
    let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
    wasm_bindgen_futures::spawn_local(async {
        let Some(doc) = web_sys::window().and_then(|w| w.document()) else { return };
        let Some(canvas) =
            doc.get_element_by_id("svme_canvas").and_then(|c| c.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_page_error("SVME Lab could not start: the page has no canvas 'svme_canvas'.");
            return;
        };
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| {
                    svme_lab::app::fonts::install(&cc.egui_ctx);
                    Ok(Box::new(svme_lab::app::SvmeApp::from_web()))
                }),
            )
            .await;
        match started {
            Ok(()) => {
                if let Some(el) = doc.get_element_by_id("loading_text") {
                    el.remove();
                }
            }
            Err(e) => {
                let text = format!("SVME Lab could not start: {e:?}");
                web_sys::console::error_1(&text.clone().into());
                show_page_error(&text);
            }
        }
    });
}
