// SVME Lab service worker: cache-first, so the app works offline after the first
// visit. Bump VERSION to drop old caches by hand; web/build.sh also stamps BUILD
// with a hash of the build, so each new build gets a fresh cache.
const VERSION = "v1";
const BUILD = "__BUILD__";
const CACHE = `svme-lab-${VERSION}-${BUILD}`;
const FILES = [
  "./",
  "./index.html",
  "./svme-lab.js",
  "./svme-lab_bg.wasm",
  "./manifest.json",
  "./icon-192.png",
  "./icon-512.png",
];

self.addEventListener("install", (event) => {
  // Icons are optional: cache each file on its own so one miss does not stop the install.
  event.waitUntil(
    caches
      .open(CACHE)
      .then((cache) => Promise.all(FILES.map((f) => cache.add(f).catch(() => {}))))
      .then(() => self.skipWaiting())
  );
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((keys) =>
        Promise.all(keys.filter((k) => k.startsWith("svme-lab-") && k !== CACHE).map((k) => caches.delete(k)))
      )
      .then(() => self.clients.claim())
  );
});

self.addEventListener("fetch", (event) => {
  const req = event.request;
  if (req.method !== "GET" || new URL(req.url).origin !== self.location.origin) return;
  event.respondWith(
    caches.open(CACHE).then((cache) =>
      // The page itself is the same for every query; the fragment never reaches here.
      cache.match(req, { ignoreSearch: req.mode === "navigate" }).then(
        (hit) =>
          hit ||
          fetch(req).then((resp) => {
            if (resp.ok && resp.type === "basic") cache.put(req, resp.clone());
            return resp;
          })
      )
    )
  );
});
