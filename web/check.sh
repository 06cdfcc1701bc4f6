#!/usr/bin/env bash
# Browser test for CI: builds web/dist, serves it on a free 127.0.0.1 port and
# checks the app in headless Debian Chromium (software WebGL):
#   default page renders (screenshot not blank) and starts (DOM), a link loads its
#   scenario, a bad link falls back to defaults, a Ukrainian link opens in Ukrainian,
#   no panic in the console, #bench,
#   the wasm32 build computes the same bits as the native one (#selftest against
#   `svme-lab digest`), the service worker serves the app with the server stopped,
#   (web/phone.mjs) a phone with touch, a 1280×720 desktop and an iframe embed, and
#   (web/figure.mjs) the side panel's "Download figure" on a 1280×720 desktop.
# Screenshots and logs go to $SVME_CHECK_OUT (default /tmp/svme-lab-check).
# SVME_CHECK_DIST=DIR tests an already built folder instead of building.
# Tools: web/setup.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
t0=$(date +%s)
out=${SVME_CHECK_OUT:-/tmp/svme-lab-check}
rm -rf "$out"
mkdir -p "$out"

passed=0
failed=0
pass() { echo "PASS $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1"; failed=$((failed + 1)); }
finish() {
    echo "check: artifacts in $out; took $(($(date +%s) - t0)) s"
    echo "$passed passed, $failed failed"
    [[ $failed -eq 0 ]]
}

dist=${SVME_CHECK_DIST:-web/dist}
if [[ -n "${SVME_CHECK_DIST:-}" ]]; then
    echo "check: testing $dist as it is (no build)"
elif ! web/build.sh; then
    fail "build (web/build.sh)"
    finish
    exit 1
fi
if ! command -v chromium >/dev/null; then
    fail "chromium not found (run web/setup.sh)"
    finish
    exit 1
fi

# Static server on a free port, stopped on exit.
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
python3 -m http.server --bind 127.0.0.1 --directory "$dist" "$port" >"$out/server.log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
base="http://127.0.0.1:$port/"
python3 - "$base" <<'EOF'
import sys, time, urllib.request
for _ in range(100):
    try:
        urllib.request.urlopen(sys.argv[1], timeout=1).close()
        sys.exit(0)
    except OSError:
        time.sleep(0.1)
sys.exit("check: the static server did not come up")
EOF
echo "check: serving $dist at $base"

# Headless Chromium with a throwaway profile. Virtual time runs the page until it
# is idle or the budget is spent; it also makes performance.now() virtual (0 ms
# for synchronous work), hence the real-time bench below.
budget=${SVME_CHECK_BUDGET:-20000}
chrome() {
    local profile rc=0
    profile=$(mktemp -d "$out/profile.XXXXXX")
    timeout 180 chromium --headless=new --no-sandbox --enable-unsafe-swiftshader --use-angle=swiftshader \
        --disable-background-networking --disable-component-update --disable-sync --no-first-run \
        --user-data-dir="$profile" --window-size=1440,900 "$@" || rc=$?
    rm -rf "$profile"
    return $rc
}
# Title of a page after it ran; retried once with double the budget if the app had
# not started yet and shows no error (slow machine).
title_of() {
    local name=$1 url=$2 b=$budget t
    for _ in 1 2; do
        chrome --virtual-time-budget="$b" --dump-dom "$url" >"$out/$name.html" 2>"$out/$name.log" || true
        t=$(sed -n 's:.*<title>\(.*\)</title>.*:\1:p' "$out/$name.html" | head -1)
        [[ "$t" == "SVME Lab" || -z "$t" ]] || break
        grep -q 'id="error_text"[^>]*display: block' "$out/$name.html" && break
        b=$((b * 2))
    done
    printf '%s' "$t"
}

# (a) + (d): the default page, screenshot and console log from one load.
chrome --virtual-time-budget="$budget" --enable-logging=stderr --v=0 \
    --screenshot="$out/default.png" "$base" >"$out/default-shot.out" 2>"$out/default-console.log" || true
if [[ -s "$out/default.png" ]] && python3 web/pngcheck.py "$out/default.png" 1000 0.85; then
    pass "(a) default page screenshot is not blank ($out/default.png)"
else
    fail "(a) default page screenshot is blank or missing ($out/default.png)"
fi
if grep -E 'CONSOLE.*(panicked|SVME Lab stopped|Uncaught)' "$out/default-console.log"; then
    fail "(d) console of the default load shows a panic or an uncaught error ($out/default-console.log)"
elif [[ ! -s "$out/default-console.log" ]]; then
    fail "(d) no browser log captured ($out/default-console.log)"
else
    pass "(d) console of the default load: no panic"
fi

# Default page DOM: the app started (title set, loading text gone, no error box).
t=$(title_of default "$base")
if [[ "$t" == *"sine, Tn 60 s"* ]] && ! grep -q 'id="loading_text"' "$out/default.html" &&
    ! grep -q 'id="error_text"[^>]*display: block' "$out/default.html"; then
    pass "default page started: '$t'"
else
    fail "default page did not start: title '$t' ($out/default.html)"
fi

# (b) a shared link loads its scenario.
t=$(title_of link "${base}#v1&shape=linear&tn=120&rate=5")
if [[ "$t" == *"linear, Tn 120 s"* && "$t" == *"5 Hz"* ]]; then
    pass "(b) link #v1&shape=linear&tn=120&rate=5: '$t'"
else
    fail "(b) link #v1&shape=linear&tn=120&rate=5: title '$t', want 'linear, Tn 120 s' and '5 Hz'"
fi

# (c) an invalid link gives the defaults.
t=$(title_of invalid "${base}#v1&tn=-5")
if [[ "$t" == *"sine, Tn 60 s"* ]]; then
    pass "(c) invalid link #v1&tn=-5 gives defaults: '$t'"
else
    fail "(c) invalid link #v1&tn=-5: title '$t', want 'sine, Tn 60 s'"
fi

# (i) a link in Ukrainian opens the Paper view in Ukrainian (title and screenshot; the
# page is mostly text on a plain background, hence the looser colour share).
t=$(title_of uk "${base}#v1&lang=uk&view=paper&tn=50")
chrome --virtual-time-budget="$budget" --screenshot="$out/paper-uk.png" "${base}#v1&lang=uk&view=paper&tn=50" \
    >"$out/paper-uk-shot.out" 2>&1 || true
if [[ "$t" == *"Tn 50 с"* && "$t" == *"Гц"* ]] && [[ -s "$out/paper-uk.png" ]] &&
    python3 web/pngcheck.py "$out/paper-uk.png" 1000 0.95; then
    pass "(i) Ukrainian link #v1&lang=uk&view=paper&tn=50: '$t' ($out/paper-uk.png)"
else
    fail "(i) Ukrainian link: title '$t', want 'Tn 50 с' and 'Гц', and a screenshot that is not blank ($out/paper-uk.png)"
fi

# (h) size budget of the shipped .wasm: 4 MB raw, 1.5 MB gzip -9 (decimal megabytes).
wasm_file="$dist/svme-lab_bg.wasm"
raw=$(stat -c %s "$wasm_file")
gz=$(gzip -9 -c "$wasm_file" | wc -c)
if ((raw <= 4000000 && gz <= 1500000)); then
    pass "(h) wasm size: $raw bytes raw (≤ 4,000,000), $gz bytes gzip -9 (≤ 1,500,000)"
else
    fail "(h) wasm size: $raw bytes raw, $gz bytes gzip -9 (budget 4,000,000 / 1,500,000)"
fi

# (g) cross-target bits: Monte Carlo streams, statistics, exact curves, closed forms and
# a sweep hashed in the browser (#selftest) and natively (svme-lab digest).
# The native binary `cargo test` just built, when it is newer than the sources, the
# core's included (no rebuild: `cargo run` would recompile egui without the
# dev-dependencies' features).
bin=target/debug/svme-lab
if [[ -x "$bin" && -z "$(find src core Cargo.toml Cargo.lock -newer "$bin" -print -quit)" ]]; then
    digest_cmd=("$bin" digest)
else
    digest_cmd=(cargo run --quiet --no-default-features -- digest)
fi
if native=$("${digest_cmd[@]}" 2>"$out/digest.log"); then
    t=$(title_of selftest "${base}#selftest")
    if [[ "$t" == "SVME Lab selftest $native" ]]; then
        pass "(g) wasm32 and native compute the same bits: $native"
    else
        fail "(g) wasm32 selftest '$t' differs from native '$native'"
    fi
else
    fail "(g) native '${digest_cmd[*]}' failed ($out/digest.log)"
fi

# (e), (f): playwright-core (in web/node_modules) drives the same Chromium in real time.
node_ok=1
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
    node_ok=0
    fail "(e) bench: node/npm not found (run web/setup.sh)"
    fail "(f) offline: node/npm not found (run web/setup.sh)"
elif [[ ! -d web/node_modules/playwright-core ]]; then
    if ! (cd web && npm ci --no-audit --no-fund --loglevel=error); then
        node_ok=0
        fail "(e) bench: npm ci in web/ failed (playwright-core)"
        fail "(f) offline: npm ci in web/ failed (playwright-core)"
    fi
fi

# (e) #bench: the medians of 31 default full recomputes and of 7 at 1 kHz × 60 s, and the
# consider filter's sweep stepped as in the browser (its time and longest step), from the
# title (`svme-lab bench` runs the same cases natively, for the ratio in README).
if ((node_ok)); then
    if t=$(node web/bench.mjs "$base" 2>"$out/bench-console.log") \
        && [[ "$t" =~ defaults,\ median\ ([0-9.]+)\ ms.*kHz[^\;]*median\ ([0-9.]+)\ ms.*sweep[^\;]*browser,\ ([0-9.]+)\ ms[^\;]*step\ ([0-9.]+)\ ms ]]; then
        if grep -E 'panicked|SVME Lab stopped' "$out/bench-console.log"; then
            fail "(e) bench panicked ($out/bench-console.log)"
        else
            pass "(e) bench: full recompute at defaults, median ${BASH_REMATCH[1]} ms; at 1 kHz × 60 s, median ${BASH_REMATCH[2]} ms; consider sweep 100 × 100 stepped, ${BASH_REMATCH[3]} ms (longest step ${BASH_REMATCH[4]} ms) in Chromium"
        fi
    else
        fail "(e) bench: no result ('$t'; $out/bench-console.log)"
    fi

    # (f) after one visit the app starts with the server gone (service worker cache).
    if t=$(node web/offline.mjs "$dist" 2>"$out/offline-console.log"); then
        pass "(f) $t"
    else
        fail "(f) offline reload failed ($out/offline-console.log)"
    fi

    # (j)-(o) phone (390×844, device scale 3, touch): renders, a tap opens the drawer, a
    # touch drag on a slider changes the link, nothing cut off; desktop 1280×720; an
    # embed in an iframe. web/phone.mjs prints one PASS/FAIL line per check and saves
    # phone.png, phone-drawer.png, phone-closed.png, desktop-1280x720.png, embed.png.
    t1=$(date +%s)
    n_before=$((passed + failed))
    while IFS= read -r line; do
        case $line in
        "PASS "*) pass "${line#PASS }" ;;
        "FAIL "*) fail "${line#FAIL }" ;;
        esac
    done < <(timeout 300 node web/phone.mjs "$dist" "$out" 2>"$out/phone-console.log" || echo "FAIL (j)-(o) web/phone.mjs stopped ($out/phone-console.log)")
    if ((passed + failed - n_before < 9)); then
        fail "(j)-(o) web/phone.mjs reported $((passed + failed - n_before)) of 9 checks ($out/phone-console.log)"
    fi
    echo "check: phone, desktop and embed checks took $(($(date +%s) - t1)) s"

    # (p) "Download figure" on a 1280×720 desktop: the side panel's "Figure of one plot"
    # header opened, the button clicked, the download an SVG named svme-velocity.svg with
    # the plot's axis title (web/figure.mjs; figure-panel.png and the file in $out).
    t1=$(date +%s)
    n_before=$((passed + failed))
    while IFS= read -r line; do
        case $line in
        "PASS "*) pass "${line#PASS }" ;;
        "FAIL "*) fail "${line#FAIL }" ;;
        esac
    done < <(timeout 180 node web/figure.mjs "$dist" "$out" 2>"$out/figure-console.log" || echo "FAIL (p) web/figure.mjs stopped ($out/figure-console.log)")
    if ((passed + failed == n_before)); then
        fail "(p) web/figure.mjs reported no check ($out/figure-console.log)"
    fi
    echo "check: figure download check took $(($(date +%s) - t1)) s"

    # (d) again, for the real-time loads above (many more frames than virtual time).
    if grep -E 'panicked|SVME Lab stopped|pageerror' "$out/bench-console.log" "$out/offline-console.log" "$out/phone-console.log" "$out/figure-console.log"; then
        fail "(d) real-time console shows a panic or a page error"
    else
        pass "(d) real-time console (bench, offline, phone, desktop, embed, figure loads): no panic"
    fi
fi

finish
