// Offline check: serves DIST itself, visits once (running the app 3 s in real
// time), stops the server, then reloads a link: the service worker must serve the
// app from its cache. Console messages go to stderr.
// Usage: node web/offline.mjs web/dist
import { launch, newPage, serve, waitForApp } from "./browser.mjs";

const dist = process.argv[2];
const server = await serve(dist);
const base = `http://127.0.0.1:${server.address().port}/`;

const browser = await launch();
try {
  const page = await newPage(browser);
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
