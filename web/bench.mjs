// Loads BASE#bench in Debian's Chromium in real time (under --virtual-time-budget
// performance.now() is virtual and the bench reads 0 ms) and prints the title the
// app writes: "SVME Lab bench: full recompute at defaults, median X ms (31 runs)".
// Usage: node web/bench.mjs http://127.0.0.1:PORT/
import { chromium } from "playwright-core";

const base = process.argv[2];
if (!base) {
  console.error("usage: node bench.mjs BASE_URL");
  process.exit(2);
}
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
  await page.goto(new URL("#bench", base).href);
  await waitForApp(page, () => document.title.startsWith("SVME Lab bench"));
  console.log(await page.title());
} finally {
  await browser.close();
}
