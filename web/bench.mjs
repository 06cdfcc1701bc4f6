// Loads BASE#bench in Debian's Chromium in real time (under --virtual-time-budget
// performance.now() is virtual and the bench reads 0 ms) and prints the title the
// app writes: "SVME Lab bench: full recompute at defaults, median X ms (31 runs); at
// 1 kHz × 60 s, median Y ms (7 runs)" (`svme-lab bench` prints the same natively).
// Usage: node web/bench.mjs http://127.0.0.1:PORT/
import { launch, newPage, waitForApp } from "./browser.mjs";

const base = process.argv[2];
if (!base) {
  console.error("usage: node bench.mjs BASE_URL");
  process.exit(2);
}
const browser = await launch();
try {
  const page = await newPage(browser);
  await page.goto(new URL("#bench", base).href);
  await waitForApp(page, () => document.title.startsWith("SVME Lab bench"));
  console.log(await page.title());
} finally {
  await browser.close();
}
