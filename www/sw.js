// Offline cache: the first visit stores the app; later visits use the network when there is
// one (so a new build is picked up) and the cache when there is not.
// Both filled in at build time by tools/sw.mjs (dist/sw.js is what is served): the cache's name
// from a hash of the built files, and the list of every built file; these are placeholders.
const CACHE = 'railcar-dev'; // @build cache
// The page, and what it loads on demand (the profile worker, the module of import and SVG export),
// fetched here after the first visit so that both work offline.
const APP = ['./']; // @build files

self.addEventListener('install', (event) => {
  // Straight from the server, never the HTTP cache, so that one build's files go together.
  const fresh = APP.map((u) => new Request(u, { cache: 'reload' }));
  event.waitUntil(caches.open(CACHE).then((c) => c.addAll(fresh)).then(() => self.skipWaiting()));
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((k) => k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

self.addEventListener('fetch', (event) => {
  const req = event.request;
  if (req.method !== 'GET' || new URL(req.url).origin !== self.location.origin) return;
  event.respondWith(
    fetch(req, { cache: 'no-cache' })
      .then((res) => {
        if (res.ok) {
          const copy = res.clone();
          caches.open(CACHE).then((c) => c.put(req, copy));
        }
        return res;
      })
      .catch(() =>
        caches
          .match(req, { ignoreSearch: true })
          .then((hit) => hit || (req.mode === 'navigate' ? caches.match('index.html') : Response.error())),
      ),
  );
});
