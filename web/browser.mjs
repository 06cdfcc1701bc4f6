// Shared by web/bench.mjs, web/offline.mjs and web/phone.mjs: Debian's Chromium driven
// by playwright-core (no browser download), a static server, and a wait for the app.
import { chromium } from "playwright-core";
import { createServer } from "node:http";
import { readFile } from "node:fs/promises";
import { extname, join, normalize } from "node:path";

// Headless Chromium with software WebGL.
export function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
  });
}

// A 1440 × 900 page whose console messages and errors go to stderr.
export async function newPage(browser) {
  const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
  page.on("console", (m) => console.error(`console.${m.type()}: ${m.text()}`));
  page.on("pageerror", (e) => console.error(`pageerror: ${e.message}`));
  return page;
}

// Serves the folder DIST on a free 127.0.0.1 port, plus `extra` pages from memory
// ({ "/path": "html" }). Resolves to the listening server.
export async function serve(dist, extra = {}) {
  const types = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".json": "application/json", ".png": "image/png" };
  const server = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, "http://x").pathname)).replace(/^(\.\.[/\\])+/, "");
    if (Object.hasOwn(extra, path)) {
      res.writeHead(200, { "content-type": "text/html" });
      res.end(extra[path]);
      return;
    }
    try {
      const body = await readFile(join(dist, path.endsWith("/") ? path + "index.html" : path));
      res.writeHead(200, { "content-type": types[extname(path)] || (path.endsWith("/") ? "text/html" : "application/octet-stream") });
      res.end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  await new Promise((r) => server.listen(0, "127.0.0.1", r));
  return server;
}

// Waits for cond() in the page (or frame); fails at once if the page shows its error box.
export async function waitForApp(page, cond) {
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
