// The static file server the browser scripts (e2e, soak, throttle) serve dist/ with: plain files as
// any static server would (content-type, content-length, no caching), or with `gzip` the text and
// wasm files compressed once at level 9 for a browser that accepts gzip (what a school's web server
// typically does). Listens on 127.0.0.1 at a free port.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
/** dist/ (or $SHIMMY_DIST). */
export const dist = path.resolve(process.env.SHIMMY_DIST || path.join(here, '..', 'dist'));
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.svg': 'image/svg+xml', '.json': 'application/json' };
const compressible = new Set(['.html', '.js', '.wasm', '.svg', '.json']);
const gzCache = new Map();

/** Serves `root`; resolves to { server, base } with base = "http://127.0.0.1:PORT/". */
export function serveDist({ gzip = false, root = dist } = {}) {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://x');
    let file = path.join(root, decodeURIComponent(url.pathname));
    if (!file.startsWith(root)) { res.writeHead(403).end(); return; }
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    if (!fs.existsSync(file)) { res.writeHead(404).end(); return; }
    const ext = path.extname(file);
    const headers = { 'content-type': types[ext] || 'application/octet-stream', 'cache-control': 'no-store' };
    if (gzip && compressible.has(ext) && /\bgzip\b/.test(req.headers['accept-encoding'] || '')) {
      if (!gzCache.has(file)) gzCache.set(file, zlib.gzipSync(fs.readFileSync(file), { level: 9 }));
      const body = gzCache.get(file);
      res.writeHead(200, { ...headers, 'content-encoding': 'gzip', 'content-length': body.length, vary: 'Accept-Encoding' });
      res.end(body);
      return;
    }
    res.writeHead(200, { ...headers, 'content-length': fs.statSync(file).size });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((r) => server.listen(0, '127.0.0.1', () => r({ server, base: `http://127.0.0.1:${server.address().port}/` })));
}

/** Compresses every servable file of `root` now, so that a timed run does not wait for it. */
export function warmGzip(root = dist) {
  for (const f of fs.readdirSync(root)) {
    const file = path.join(root, f);
    if (compressible.has(path.extname(f)) && !gzCache.has(file)) gzCache.set(file, zlib.gzipSync(fs.readFileSync(file), { level: 9 }));
  }
}
