// Offline check: serves DIST itself, visits once (running the app 3 s in real
// time), stops the server, then reloads a link: the service worker must serve the
// app from its cache. Console messages go to stderr.
// Usage: node web/offline.mjs web/dist
import { chromium } from "playwright-core";
import { createServer } from "node:http";
import { readFile } from "node:fs/promises";
import { extname, join, normalize } from "node:path";

const dist = process.argv[2];
const types = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".json": "application/json", ".png": "image/png" };
const server = createServer(async (req, res) => {
  const path = normalize(decodeURIComponent(new URL(req.url, "http://x").pathname)).replace(/^(\.\.[/\\])+/, "");
  try {
    const body = await readFile(join(dist, path.endsWith("/") ? path + "index.html" : path));
    res.writeHead(200, { "content-type": types[extname(path)] || (path.endsWith("/") ? "text/html" : "application/octet-stream") });
    res.end(body);
  } catch {
    res.writeHead(404).end();
  }
});
await new Promise((r) => server.listen(0, "127.0.0.1", r));
const base = `http://127.0.0.1:${server.address().port}/`;

// Waits for cond() in the page; fails at once if the page shows its error box.
async function waitForApp(page, cond) {
  const h = await page.waitForFunction(
    (c) => {
      const box = document.getElementById("error_text");
      if (box && box.style.display === "block") return "error: " + box.textContent;
      return new Function(`return (${c})()`)() ? "ok" : false;
    },
    cond.toString(),
    { timeout: 60000 }
  );
  const r = await h.jsonValue();
  if (r !== "ok") throw new Error(`page shows ${r}`);
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
});
try {
  const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
  page.on("console", (m) => console.error(`console.${m.type()}: ${m.text()}`));
  page.on("pageerror", (e) => console.error(`pageerror: ${e.message}`));
  await page.goto(base);
  await waitForApp(page, () => document.title.startsWith("SVME Lab —"));
  // Let it run a few seconds in real time (more frames than under virtual time;
  // web/check.sh reads this log for panics).
  await page.waitForTimeout(3000);
  // Wait until the worker is active and has cached the wasm.
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    for (let i = 0; i < 100; i++) {
      for (const key of await caches.keys()) {
        if (await (await caches.open(key)).match("svme-lab_bg.wasm")) return;
      }
      await new Promise((r) => setTimeout(r, 100));
    }
    throw new Error("the service worker did not cache svme-lab_bg.wasm");
  });
  server.closeAllConnections();
  await new Promise((r) => server.close(r));
  await page.goto(new URL("#v1&shape=linear&tn=120&rate=5", base).href);
  await page.reload();
  await waitForApp(page, () => document.title.includes("linear, Tn 120 s"));
  console.log(`offline reload, server stopped: ${await page.title()}`);
} finally {
  await browser.close();
  server.close();
}
