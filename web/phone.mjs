// Phone, desktop and embed checks for web/check.sh: serves DIST itself (plus an
// iframe test page), drives Debian's Chromium through playwright-core, saves the
// screenshots into OUT and prints one "PASS …" or "FAIL …" line per check.
// Console messages go to stderr.
// Usage: node web/phone.mjs web/dist OUT
//
// How things are found on the canvas (the browser build has no AccessKit):
// * "☰ Controls" is the top bar's first widget: the panel's margin is 8 × 2 points and
//   narrow layouts make widgets 40 points tall, so (28, 22) CSS px is on it.
// * A slider is found in the drawer's screenshot as its rail: a bar of one flat colour
//   (not the background), 4–12 points tall with other colours above and below it, at
//   least 40 points long, in one or two pieces (the handle interrupts it). The first rail from the top is the first
//   slider (Tn); the drag runs along it from 25 % to 60 % of its length.
// * "Nothing cut off": every panel has a margin of 8 points at the left and right, so
//   in each row the rightmost and leftmost 4 points of the screen must be one colour
//   (the row's background; a full-width separator line is one colour too). A widget,
//   text or plot running past the margin, i.e. out of the screen, breaks that.
import { launch, serve, waitForApp } from "./browser.mjs";
import { decode, blankness, changedShare, at, dist } from "./png.mjs";
import { writeFile } from "node:fs/promises";
import { join } from "node:path";

const [dist_, out] = process.argv.slice(2);
if (!dist_ || !out) {
  console.error("usage: node web/phone.mjs DIST OUT");
  process.exit(2);
}

// The iframe page the embed check loads (served from memory, not written into DIST).
const embedPage = `<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Embed test</title>
<style>body { font: 16px system-ui, sans-serif; margin: 16px; background: #fff; color: #222; }
iframe { border: 1px solid #888; display: block; }</style></head>
<body><p>A course page with one SVME Lab plot:</p>
<iframe id="lab" src="./#embed&plot=velocity&tn=120&lang=en" width="640" height="400" title="SVME Lab: velocity error"></iframe>
<p>Text after the plot.</p></body></html>`;
const server = await serve(dist_, { "/embed-test.html": embedPage });
const base = `http://127.0.0.1:${server.address().port}/`;

const pass = (s) => console.log(`PASS ${s}`);
const fail = (s) => console.log(`FAIL ${s}`);
const secs = (t0) => `${((Date.now() - t0) / 1000).toFixed(1)} s`;

function hashKeys(hash) {
  const m = new Map();
  for (const p of hash.replace(/^#/, "").split("&")) {
    const [k, v = ""] = p.split("=");
    if (k) m.set(k, v);
  }
  return m;
}

// Waits until the page has drawn two more frames (and at least 60 ms), so that the app
// has read the touch events sent so far. Then a slow machine cannot deliver a whole
// gesture in one frame (egui reads a press and release in one frame as a tap). A
// gesture's first move is sent with its press, without this wait: egui reads a touch
// that has not moved for 0.8 s as a long press (a context menu, not a drag), and a busy
// machine can take that long for a frame.
async function nextFrames(page) {
  await Promise.all([
    page.waitForTimeout(60),
    page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r())))),
  ]);
}

// Screenshots until two in a row are the same (the app is idle), at most `tries`.
async function settle(target, tries = 8) {
  let last = await target.screenshot();
  for (let i = 0; i < tries; i++) {
    await new Promise((r) => setTimeout(r, 300));
    const next = await target.screenshot();
    if (next.equals(last)) return next;
    last = next;
  }
  return last;
}

function notBlank(img, minColours, maxShare) {
  const b = blankness(img);
  const ok = b.colours >= minColours && b.share <= maxShare;
  return { ok, text: `${img.w}×${img.h}, ${b.colours} colours, commonest covers ${(100 * b.share).toFixed(1)} %` };
}

// Rows whose outer `band` points at the left or right edge are not one colour (see top).
function cutOffRows(img, scale, band = 4) {
  const bw = Math.round(band * scale);
  const rows = [];
  for (let y = 0; y < img.h; y++) {
    const ref = at(img, 0, y);
    let bad = false;
    for (let x = 0; x < bw && !bad; x++) {
      if (dist(at(img, x, y), ref) > 40 || dist(at(img, img.w - 1 - x, y), ref) > 40) bad = true;
    }
    if (bad) rows.push(y);
  }
  return rows;
}

function cutOffCheck(name, img, scale) {
  const rows = cutOffRows(img, scale);
  // A row or two of anti-aliasing where a full-width line meets the edge is not a widget.
  if (rows.length <= Math.ceil(scale)) {
    pass(`${name}: nothing cut off at the left and right edges (outer 4 points of every row one colour)`);
  } else {
    const pts = [...new Set(rows.map((y) => Math.floor(y / scale)))];
    fail(`${name}: ${rows.length} pixel rows have content in the outer 4 points of the screen (y ≈ ${pts.slice(0, 8).join(", ")}${pts.length > 8 ? ", …" : ""} points): cut off`);
  }
}

// Rails of sliders (see top): [{ x0, x1, y }] in CSS px, top to bottom.
function findRails(img, scale, bg, yFrom) {
  const minRun = Math.round(20 * scale);
  // Per row: runs of one colour, not the background, at least 20 points long.
  const runs = [];
  for (let y = yFrom; y < img.h; y++) {
    let x = 0;
    while (x < img.w) {
      const c = at(img, x, y);
      let e = x + 1;
      while (e < img.w && at(img, e, y) === c) e++;
      if (e - x >= minRun && dist(c, bg) > 6) runs.push({ y, x0: x, x1: e, c });
      x = e;
    }
  }
  // Bars: runs of the same colour stacked in consecutive rows with about the same extent
  // (ends within 6 points: rounded corners).
  const bars = [];
  const open = [];
  for (const r of runs) {
    const b = open.find((b) => b.c === r.c && b.y1 === r.y - 1 && Math.abs(b.x0 - r.x0) <= 6 * scale && Math.abs(b.x1 - r.x1) <= 6 * scale && b.lastY !== r.y);
    if (b) {
      b.y1 = r.y;
      b.lastY = r.y;
      b.x0 = Math.min(b.x0, r.x0);
      b.x1 = Math.max(b.x1, r.x1);
    } else {
      const nb = { c: r.c, x0: r.x0, x1: r.x1, y0: r.y, y1: r.y, lastY: r.y };
      open.push(nb);
      bars.push(nb);
    }
  }
  // Thin, and a bar on its own: above and below its middle the colour is another one
  // (the rounded corner rows of a button continue into the button's full rows).
  const thin = bars.filter((b) => {
    const hPt = (b.y1 - b.y0 + 1) / scale;
    const xm = (b.x0 + b.x1) >> 1;
    return hPt >= 4 && hPt <= 12 && b.y0 > 0 && b.y1 + 1 < img.h && at(img, xm, b.y0 - 1) !== b.c && at(img, xm, b.y1 + 1) !== b.c;
  });
  // One rail: the pieces of one colour on the same rows, split by the handle (a gap of
  // at most 40 points).
  const rails = [];
  for (const b of thin) {
    const r = rails.find((r) => r.c === b.c && Math.abs(r.y0 - b.y0) <= 2 * scale && Math.abs(r.y1 - b.y1) <= 2 * scale && Math.max(b.x0 - r.x1, r.x0 - b.x1) <= 40 * scale);
    if (r) {
      r.x0 = Math.min(r.x0, b.x0);
      r.x1 = Math.max(r.x1, b.x1);
    } else rails.push({ ...b });
  }
  return rails
    .filter((r) => (r.x1 - r.x0) / scale >= 40)
    .map((r) => ({ x0: r.x0 / scale, x1: r.x1 / scale, y: (r.y0 + r.y1 + 1) / 2 / scale }))
    .sort((a, b) => a.y - b.y);
}

const browser = await launch();
const log = (page, tag) => {
  page.on("console", (m) => console.error(`${tag} console.${m.type()}: ${m.text()}`));
  page.on("pageerror", (e) => console.error(`${tag} pageerror: ${e.message}`));
};
try {
  // ---- Phone: 390 × 844 CSS px, device scale 3, touch.
  {
    let t0 = Date.now();
    const scale = 3;
    const ctx = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: scale, hasTouch: true, isMobile: true });
    // Headless Chromium's device-scale emulation reports the canvas's
    // devicePixelContentBoxSize in CSS px (390, not 1170), so eframe would draw at
    // 3 device px a pixel (the UI three times too large: 130 points across). Without
    // that property eframe takes contentBoxSize × devicePixelRatio, what a real phone's
    // devicePixelContentBoxSize says.
    await ctx.addInitScript(() => {
      delete ResizeObserverEntry.prototype.devicePixelContentBoxSize;
    });
    const page = await ctx.newPage();
    log(page, "phone");
    let step = "(j) phone";
    try {
      await page.goto(base);
      await waitForApp(page, () => document.title.startsWith("SVME Lab —"));
      const shot = await settle(page);
      await writeFile(join(out, "phone.png"), shot);
      const img = decode(shot);
      const nb = notBlank(img, 1000, 0.85);
      (nb.ok ? pass : fail)(`(j) phone 390×844 ×3 with touch renders: phone.png ${nb.text} (${secs(t0)})`);
      cutOffCheck("(m) phone.png", img, scale);

      // Tap "☰ Controls".
      t0 = Date.now();
      step = "(k) drawer";
      await page.touchscreen.tap(28, 22);
      const shot2 = await settle(page);
      await writeFile(join(out, "phone-drawer.png"), shot2);
      const img2 = decode(shot2);
      // Below the top bar (its first row is 44 points): how much of the view changed.
      const changed = changedShare(img, img2, 0, 60 * scale, img.w, img.h - 40 * scale);
      const bg = blankness(img2).commonest;
      const rails = findRails(img2, scale, bg, 50 * scale);
      if (changed > 0.05 && rails.length >= 3) {
        pass(`(k) a tap on ☰ Controls opens the drawer: ${(100 * changed).toFixed(0)} % of the view changed, ${rails.length} slider rails shown (phone-drawer.png; ${secs(t0)})`);
      } else {
        fail(`(k) a tap on ☰ Controls: ${(100 * changed).toFixed(0)} % of the view changed (want > 5 %), ${rails.length} slider rails found (want ≥ 3) (phone-drawer.png)`);
      }
      cutOffCheck("(m) phone-drawer.png", img2, scale);

      // A touch drag along the first slider.
      t0 = Date.now();
      step = "(l) slider";
      if (!rails.length) throw new Error("no slider rail found in the drawer");
      const r = rails[0];
      const before = hashKeys(await page.evaluate(() => location.hash));
      const cdp = await ctx.newCDPSession(page);
      const xa = r.x0 + 0.25 * (r.x1 - r.x0), xb = r.x0 + 0.6 * (r.x1 - r.x0);
      await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x: xa, y: r.y, id: 1 }] });
      for (let i = 1; i <= 4; i++) {
        if (i > 1) await nextFrames(page);
        await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x: xa + ((xb - xa) * i) / 4, y: r.y, id: 1 }] });
      }
      await nextFrames(page);
      await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
      // The app publishes the new value into the fragment on its next frames.
      let after = before;
      for (let i = 0; i < 50; i++) {
        await page.waitForTimeout(100);
        after = hashKeys(await page.evaluate(() => location.hash));
        if ([...after].some(([k, v]) => before.get(k) !== v)) break;
      }
      const diff = [...after].filter(([k, v]) => before.get(k) !== v).map(([k, v]) => `${k}: ${before.get(k)} → ${v}`);
      const where = `rail at x ${r.x0.toFixed(0)}–${r.x1.toFixed(0)}, y ${r.y.toFixed(0)} CSS px`;
      if (diff.length) {
        pass(`(l) a touch drag on the first slider (${where}) changes the link: ${diff.join(", ")} (${secs(t0)})`);
      } else {
        fail(`(l) a touch drag on the first slider (${where}) changed nothing in location.hash`);
      }

      // Close the drawer again (the same toggle) and keep the phone view of the new value.
      step = "(k) close";
      await page.touchscreen.tap(28, 22);
      const shot3 = await settle(page);
      const back = changedShare(img2, decode(shot3), 0, 60 * scale, img.w, img.h - 40 * scale);
      if (back > 0.05 && findRails(decode(shot3), scale, bg, 50 * scale).length < 3) {
        pass(`(k) a second tap closes the drawer: ${(100 * back).toFixed(0)} % of the view changed (phone-closed.png)`);
      } else {
        fail(`(k) a second tap did not close the drawer (${(100 * back).toFixed(0)} % changed; phone-closed.png)`);
      }
      await writeFile(join(out, "phone-closed.png"), shot3);

      // (q) One finger pans the plot, (r) two fingers spread zoom it. The phone layout
      // gives the plot most of the screen: (220, 520) CSS px is inside it. Compared after
      // the fingers are lifted (no readout then), within the plot's part of the screen.
      const cdp2 = await ctx.newCDPSession(page);
      const inPlot = (a, b) => changedShare(a, b, 40 * scale, 300 * scale, img.w - 10 * scale, 730 * scale);
      const touches = async (from, to) => {
        const pts = (f) => from.map((p, i) => ({ x: p[0] + (to[i][0] - p[0]) * f, y: p[1] + (to[i][1] - p[1]) * f, id: i + 1 }));
        await cdp2.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: pts(0) });
        for (let i = 1; i <= 6; i++) {
          if (i > 1) await nextFrames(page);
          await cdp2.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: pts(i / 6) });
        }
        await nextFrames(page);
        await cdp2.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
      };
      step = "(q) pan";
      let t1 = Date.now();
      const p0 = decode(shot3);
      // Under the heaviest load seen (issue 17, stop 26: Chromium's 1 kHz bench at 346 ms
      // against ~100), a first drag once changed nothing, for a cause not found. So a drag
      // that pans nothing is tried once more, and said; a pan that never works still fails.
      let p1 = null;
      let panned = 0;
      let tries = 0;
      while (tries < 2 && panned <= 0.02) {
        tries += 1;
        await touches([[220, 520]], [[140, 560]]);
        const shot = await settle(page);
        p1 = decode(shot);
        panned = inPlot(p0, p1);
        if (tries === 1 && panned <= 0.02) {
          await writeFile(join(out, "phone-pan-first.png"), shot);
          console.log(`note (q): the first drag changed ${(100 * panned).toFixed(1)} % of the plot (phone-pan-first.png); once more`);
        }
      }
      (panned > 0.02 ? pass : fail)(`(q) a one-finger drag on the plot pans it: ${(100 * panned).toFixed(1)} % of the plot changed (want > 2 %; ${tries === 1 ? "first drag" : "second drag"}; ${secs(t1)})`);
      step = "(r) pinch";
      t1 = Date.now();
      await touches([[190, 520], [250, 520]], [[90, 520], [350, 520]]);
      const shot4 = await settle(page);
      await writeFile(join(out, "phone-pinched.png"), shot4);
      const zoomed = inPlot(p1, decode(shot4));
      (zoomed > 0.02 ? pass : fail)(`(r) a two-finger spread on the plot zooms it: ${(100 * zoomed).toFixed(1)} % of the plot changed (want > 2 %; phone-pinched.png; ${secs(t1)})`);
    } catch (e) {
      fail(`${step}: ${e.message.split("\n")[0]}`);
    }
    await ctx.close();
  }

  // ---- Desktop 1280 × 720.
  {
    const t0 = Date.now();
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await ctx.newPage();
    log(page, "desktop");
    try {
      await page.goto(base);
      await waitForApp(page, () => document.title.startsWith("SVME Lab —"));
      const shot = await settle(page);
      await writeFile(join(out, "desktop-1280x720.png"), shot);
      const img = decode(shot);
      const nb = notBlank(img, 1000, 0.85);
      (nb.ok ? pass : fail)(`(n) desktop 1280×720 renders: desktop-1280x720.png ${nb.text} (${secs(t0)})`);
      cutOffCheck("(m) desktop-1280x720.png", img, 1);
    } catch (e) {
      fail(`(n) desktop 1280×720: ${e.message.split("\n")[0]}`);
    }
    await ctx.close();
  }

  // ---- Embed: #embed&plot=velocity&tn=120 in an iframe of a course page.
  {
    const t0 = Date.now();
    const ctx = await browser.newContext({ viewport: { width: 680, height: 520 } });
    const page = await ctx.newPage();
    log(page, "embed");
    try {
      await page.goto(new URL("embed-test.html", base).href);
      const el = await page.waitForSelector("#lab");
      const frame = await el.contentFrame();
      await waitForApp(frame, () => document.title.startsWith("SVME Lab —"));
      await settle(el);
      await writeFile(join(out, "embed.png"), await page.screenshot());
      const img = decode(await el.screenshot());
      const nb = notBlank(img, 500, 0.9);
      const hash = await frame.evaluate(() => location.hash);
      const keys = hashKeys(hash);
      const size = await frame.evaluate(() => [innerWidth, innerHeight, document.querySelector("canvas").getBoundingClientRect().width]);
      if (nb.ok && keys.has("embed") && keys.get("tn") === "120" && keys.get("plot") === "velocity") {
        pass(`(o) embed in a 640×400 iframe renders (${nb.text}; canvas ${size[2]} px wide) and keeps '${hash.slice(0, 40)}…' (embed.png; ${secs(t0)})`);
      } else {
        fail(`(o) embed in an iframe: ${nb.text}, hash '${hash}' (want embed, plot=velocity, tn=120) (embed.png)`);
      }
    } catch (e) {
      fail(`(o) embed in an iframe: ${e.message.split("\n")[0]}`);
    }
    await ctx.close();
  }
} finally {
  await browser.close();
  server.close();
}
