#!/usr/bin/env bash
# Builds the browser version into web/dist/: index.html, svme-lab.js,
# svme-lab_bg.wasm, manifest.json, sw.js (+ icons).
# Uses rustup's wasm32 target when installed, else Debian's rustc-web with std
# built from source (see WASM.md). Tools come from web/setup.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$PWD
dist=web/dist
target_dir=target/web
wasm=$target_dir/wasm32-unknown-unknown/web/svme-lab.wasm

die() { echo "build: error: $*" >&2; echo "build: run web/setup.sh to install the tools" >&2; exit 1; }
need() { command -v "$1" >/dev/null 2>&1 || die "'$1' not found ($2)"; }

need gzip "gzip"
need wasm-bindgen "wasm-bindgen-cli"
want=$(awk '/^name = "wasm-bindgen"$/ {getline; gsub(/version = |"/, ""); print; exit}' Cargo.lock)
have=$(wasm-bindgen --version | awk '{print $2}')
[[ "$have" == "$want" ]] || die "wasm-bindgen is $have but Cargo.lock has wasm-bindgen $want"

if command -v rustup >/dev/null 2>&1 && rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
    echo "build: path: rustup target wasm32-unknown-unknown (cargo build --target wasm32-unknown-unknown)"
    cargo build --profile web --target wasm32-unknown-unknown --lib --bin svme-lab --target-dir "$target_dir"
else
    echo "build: path: no rustup wasm32 target; Debian rustc-web with -Z build-std (WASM.md recipe)"
    [[ -x /usr/bin/cargo && -x /usr/bin/rustc ]] || die "Debian cargo/rustc (/usr/bin) not found (apt packages rustc-web, cargo-web)"
    /usr/bin/rustc --version | grep -q . || die "/usr/bin/rustc does not run"
    [[ -d /usr/lib/rustlib/src/rust/library ]] || die "Rust std source /usr/lib/rustlib/src/rust not found (apt package rust-web-src)"
    need wasm-ld "apt package lld"
    # Debian's cargo must see Debian's rustc first; wasm-ld links.
    PATH=/usr/bin:/bin RUSTC_BOOTSTRAP=1 CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_LINKER=wasm-ld \
        /usr/bin/cargo build --profile web --target wasm32-unknown-unknown --lib --bin svme-lab \
        -Z build-std=std,panic_abort --target-dir "$target_dir"
fi
[[ -f "$wasm" ]] || die "cargo did not produce $wasm"

# JS glue + processed wasm.
rm -rf "$dist"
mkdir -p "$dist"
# No name section (~1 MB of function names): panic messages still reach the page and
# the console. (Stripping in cargo instead would also drop the target_features section
# that wasm-bindgen reads.)
wasm-bindgen --target web --no-typescript --remove-name-section --remove-producers-section \
    --out-dir "$dist" --out-name svme-lab "$wasm"

# Optional size/speed pass, only when binaryen's wasm-opt >= 116 is installed
# (tried: 116 and 132 work; Debian bookworm's 108 breaks the externref table).
out=$dist/svme-lab_bg.wasm
opt_ver=$(wasm-opt --version 2>/dev/null | sed -n 's/^wasm-opt version \([0-9]*\).*/\1/p' || true)
if ! command -v wasm-opt >/dev/null 2>&1; then
    echo "build: wasm-opt not installed; skipped (optional: binaryen >= 116, e.g. npm's binaryen)"
elif [[ -z "$opt_ver" || "$opt_ver" -lt 116 ]]; then
    echo "build: wasm-opt ${opt_ver:-of unknown version} is older than 116; skipped (it breaks the wasm)"
else
    echo "build: wasm-opt -O2 (wasm-opt version $opt_ver)"
    if wasm-opt -O2 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
        --enable-mutable-globals --enable-reference-types --enable-multivalue \
        "$out" -o "$out.opt"; then
        mv "$out.opt" "$out"
    else
        echo "build: wasm-opt failed; keeping the unoptimised wasm" >&2
        rm -f "$out.opt"
    fi
fi

# Static files. The service worker's cache name gets a content hash, so each
# new build replaces the old offline cache.
cp web/index.html assets/manifest.json "$dist/"
cp assets/icon-192.png assets/icon-512.png "$dist/" 2>/dev/null || true
hash=$(cat "$dist/index.html" "$dist/svme-lab.js" "$out" assets/manifest.json | sha256sum | cut -c1-12)
sed "s/__BUILD__/$hash/" assets/sw.js >"$dist/sw.js"

raw=$(stat -c %s "$out")
gz=$(gzip -9 -c "$out" | wc -c)
echo "build: $root/$out: $raw bytes raw ($((raw / 1024)) KiB), $gz bytes gzip -9 ($((gz / 1024)) KiB)"
echo "build: done: $root/$dist ($(ls "$dist" | tr '\n' ' '))"
