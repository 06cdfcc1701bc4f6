//! `svme-lab`: with no arguments the app (once built), otherwise a headless subcommand.

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    match svme_lab::cli::main_with_args(std::env::args_os()) {
        Some(code) => std::process::exit(code),
        None => svme_lab::cli::print_help(),
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {}
