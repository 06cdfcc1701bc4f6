// Shared by web/bench.mjs and web/offline.mjs: Debian's Chromium driven by
// playwright-core (no browser download), and a wait for the app.
import { chromium } from "playwright-core";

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

// Waits for cond() in the page; fails at once if the page shows its error box.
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
