//! `svme-lab`: with no arguments the app, otherwise a headless subcommand.

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    match svme_lab::cli::main_with_args(std::env::args_os()) {
        Some(code) => std::process::exit(code),
        None => open_app(),
    }
}

#[cfg(all(not(target_arch = "wasm32"), feature = "gui"))]
fn open_app() {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default().with_inner_size([1440.0, 900.0]).with_title("SVME Lab"),
        ..Default::default()
    };
    let result = eframe::run_native(
        "SVME Lab",
        options,
        Box::new(|cc| {
            svme_lab::app::fonts::install(&cc.egui_ctx);
            Ok(Box::new(svme_lab::app::SvmeApp::from_storage(cc.storage)))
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

#[cfg(target_arch = "wasm32")]
fn main() {}
