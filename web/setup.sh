#!/usr/bin/env bash
# Installs the browser-build tools a fresh machine lacks (idempotent):
# Debian's rustc-web/cargo-web + std source, lld (wasm-ld), Chromium,
# wasm-bindgen-cli at the exact version of the wasm-bindgen crate in Cargo.lock,
# and playwright-core in web/node_modules for web/check.sh's real-time #bench.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# apt packages: skip apt entirely when all are installed.
pkgs=(rustc-web cargo-web rust-web-src lld chromium)
missing=()
for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    echo "setup: installing apt packages: ${missing[*]}"
    sudo=""; [[ $(id -u) -ne 0 ]] && sudo="sudo"
    $sudo apt-get update
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y "${pkgs[@]}"
else
    echo "setup: apt packages present (${pkgs[*]})"
fi

# wasm-bindgen-cli must match the wasm-bindgen crate version in Cargo.lock.
want=$(awk '/^name = "wasm-bindgen"$/ {getline; gsub(/version = |"/, ""); print; exit}' Cargo.lock)
if [[ -z "$want" ]]; then
    echo "setup: cannot find the wasm-bindgen version in Cargo.lock" >&2
    exit 1
fi
have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)
if [[ "$have" == "$want" ]]; then
    echo "setup: wasm-bindgen $want present"
else
    echo "setup: installing wasm-bindgen-cli $want (have: ${have:-none}); takes a few minutes"
    # No --locked: one of its locked dependencies is not in the registry.
    cargo install wasm-bindgen-cli --version "$want"
fi
# playwright-core (drives /usr/bin/chromium; downloads no browser). Needs Node >= 20.
if [[ -d web/node_modules/playwright-core ]]; then
    echo "setup: playwright-core present"
elif command -v npm >/dev/null 2>&1; then
    echo "setup: npm ci in web/ (playwright-core)"
    (cd web && npm ci --no-audit --no-fund --loglevel=error)
else
    echo "setup: warning: node/npm not found; web/check.sh's #bench test needs Node >= 20" >&2
fi
echo "setup: done"
