// "Download figure" check for web/check.sh: on a 1280×720 desktop page, opens the side
// panel's "Figure of one plot" header, clicks "Download figure" and checks the file the
// browser downloads: at the defaults svme-velocity.svg (the error view's velocity plot),
// an SVG document (an <svg root) with the plot's title and x-axis title. Prints one
// "PASS …" or "FAIL …" line; saves figure-panel.png (the opened section) and the
// downloaded file into OUT.
// Console messages go to stderr.
// Usage: node web/figure.mjs DIST OUT
//
// How things are found on the canvas (the browser build has no AccessKit), from the
// screenshot after the side panel is scrolled to its end with the mouse wheel:
// * The side panel's lower edge is the status bar's separator, the first row below the
//   top bar whose pixel 3 px from the left edge is not the panel's background (the
//   panel's 8-point margin is background in every other row: sections' separators
//   start at the margin).
// * The Files section is the panel's last section, so its last widget is the lowest
//   block of rows with content (anything not the background) between x = 8 and the
//   panel's right part: first the "Figure of one plot" header, once open the "Download
//   figure" button. A click in the middle of that block's rows and ink hits it. (Rows
//   with only a thin vertical line, the open header's indent line, count as empty.)
import { launch, serve, waitForApp } from "./browser.mjs";
import { decode, at, dist } from "./png.mjs";
import { writeFile } from "node:fs/promises";
import { join } from "node:path";

const [dist_, out] = process.argv.slice(2);
if (!dist_ || !out) {
  console.error("usage: node web/figure.mjs DIST OUT");
  process.exit(2);
}
const server = await serve(dist_);
const base = `http://127.0.0.1:${server.address().port}/`;
const pass = (s) => console.log(`PASS ${s}`);
const fail = (s) => console.log(`FAIL ${s}`);

// Screenshots until two in a row are the same (the app is idle), at most `tries`.
async function settle(page, tries = 10) {
  let last = await page.screenshot();
  for (let i = 0; i < tries; i++) {
    await new Promise((r) => setTimeout(r, 300));
    const next = await page.screenshot();
    if (next.equals(last)) return next;
    last = next;
  }
  return last;
}

// The side panel's right edge: the first column from the left that is not the background
// in nearly all rows from the top bar to `bottom` (the separator between the panel and
// the view, or the panel's scroll bar).
function panelRight(img, bg, bottom) {
  for (let x = 8; x < img.w / 2; x++) {
    let n = 0;
    for (let y = 60; y < bottom; y++) if (dist(at(img, x, y), bg) > 10) n++;
    if (n >= 0.95 * (bottom - 60)) return x;
  }
  return Math.round(img.w / 3);
}

// The lowest block of rows with content in the side panel (see top), in CSS px.
function lastWidget(img) {
  const bg = at(img, 3, img.h >> 1);
  let bottom = img.h;
  for (let y = 60; y < img.h; y++) {
    if (dist(at(img, 3, y), bg) > 40) {
      bottom = y;
      break;
    }
  }
  const right = panelRight(img, bg, bottom) - 4;
  const ink = (y) => {
    let x0 = -1, x1 = -1;
    for (let x = 8; x < right; x++) {
      if (dist(at(img, x, y), bg) > 40) {
        if (x0 < 0) x0 = x;
        x1 = x;
      }
    }
    // A row of only a thin vertical line (an open header's indent line) is no content.
    return x1 - x0 > 4 ? [x0, x1] : [-1, -1];
  };
  let y1 = bottom - 1;
  while (y1 > 60 && ink(y1)[0] < 0) y1--;
  let y0 = y1, x0 = Infinity, x1 = -1;
  while (y0 > 60) {
    const [a, b] = ink(y0);
    if (a < 0) break;
    x0 = Math.min(x0, a);
    x1 = Math.max(x1, b);
    y0--;
  }
  return { x0, x1, y0: y0 + 1, y1, bottom, right, bg };
}

// Scrolls the side panel to its end (the wheel over the panel) and finds its last widget.
async function scrollToEnd(page) {
  await page.mouse.move(150, 360);
  for (let i = 0; i < 8; i++) {
    await page.mouse.wheel(0, 800);
    await page.waitForTimeout(60);
  }
  // Away from the widgets: no hover highlight in the screenshot.
  await page.mouse.move(640, 700);
  const shot = await settle(page);
  return { shot, w: lastWidget(decode(shot)) };
}

const where = (w) => `x ${w.x0}–${w.x1}, y ${w.y0}–${w.y1} CSS px`;

const browser = await launch();
let step = "load";
try {
  const t0 = Date.now();
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 720 }, acceptDownloads: true });
  const page = await ctx.newPage();
  page.on("console", (m) => console.error(`figure console.${m.type()}: ${m.text()}`));
  page.on("pageerror", (e) => console.error(`figure pageerror: ${e.message}`));
  await page.goto(base);
  await waitForApp(page, () => document.title.startsWith("SVME Lab —"));
  // The section's plot: at the defaults the error view's velocity plot, as SVG.
  const want = "svme-velocity.svg";

  // The folded header is the panel's last widget.
  step = "open 'Figure of one plot'";
  const closed = await scrollToEnd(page);
  const h = closed.w;
  if (h.x0 === Infinity || h.y1 - h.y0 > 30) throw new Error(`no header-sized last widget in the side panel (${where(h)})`);
  await page.mouse.click(h.x0 + 40, (h.y0 + h.y1) / 2);
  await page.waitForTimeout(400);

  // Open: the panel is longer and its last widget is the button, lower in the panel
  // once scrolled to the end.
  step = "click 'Download figure'";
  const open = await scrollToEnd(page);
  await writeFile(join(out, "figure-panel.png"), open.shot);
  const b = open.w;
  if (b.x0 === Infinity || b.y1 - b.y0 > 40) throw new Error(`no button-sized last widget after the header was clicked (${where(b)}; figure-panel.png)`);
  if (closed.shot.equals(open.shot)) throw new Error("the header did not open (the panel did not change)");
  const downloaded = page.waitForEvent("download", { timeout: 20000 });
  await page.mouse.click((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2);
  const dl = await downloaded;

  step = "check the file";
  const name = dl.suggestedFilename();
  const chunks = [];
  for await (const c of await dl.createReadStream()) chunks.push(c);
  const text = Buffer.concat(chunks).toString("utf8");
  await writeFile(join(out, name.replace(/[^\w.-]/g, "_")), text);
  const axis = "tracking time t (s)";
  const problems = [];
  if (name !== want) problems.push(`named '${name}', want '${want}'`);
  if (!/^\s*(<\?xml[^>]*>\s*)?(<!--[\s\S]*?-->\s*)*<svg[\s>]/.test(text)) problems.push(`does not begin with an <svg root ('${text.slice(0, 40)}…')`);
  if (!/<\/svg>\s*$/.test(text)) problems.push("does not end with </svg>");
  if (!text.includes(axis)) problems.push(`has no '${axis}' text`);
  if (!text.includes("<title>Velocity error, RMS</title>")) problems.push("has no <title>Velocity error, RMS</title>");
  const msg = `header at ${where(h)}, button at ${where(b)}; ${text.length} bytes; ${((Date.now() - t0) / 1000).toFixed(1)} s`;
  if (problems.length) {
    fail(`(p) Download figure on a 1280×720 desktop: the file ${problems.join(", ")} (${msg})`);
  } else {
    pass(`(p) Download figure on a 1280×720 desktop downloads ${name}, an SVG document titled 'Velocity error, RMS' with '${axis}' (${msg})`);
  }
  await ctx.close();
} catch (e) {
  fail(`(p) Download figure, ${step}: ${e.message.split("\n")[0]}`);
} finally {
  await browser.close();
  server.close();
}
