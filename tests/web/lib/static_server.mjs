// A tiny static file server for the web demo and its browser test (loopback only). It lives in
// lib/ so that scripts/test.sh, which runs every tests/web/*.mjs as a test, does not start it.
//
//   node tests/web/lib/static_server.mjs [--port 8000] [--wasm DIR]
//
// Serves the repository root, so the demo is at http://127.0.0.1:PORT/web/, and DIR (default
// build-wasm) also under /build-wasm/, where the page looks for smap.mjs and smap_core.wasm.
// Sends .mjs/.js as JavaScript and .wasm as application/wasm, which module scripts and
// WebAssembly streaming need. Only GET and HEAD, no directory listings, nothing outside the
// served folders.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import path from 'node:path';
import process from 'node:process';
import { fileURLToPath } from 'node:url';

const TYPES = {
    '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
    '.css': 'text/css; charset=utf-8', '.json': 'application/json', '.wasm': 'application/wasm', '.png': 'image/png',
    '.jpg': 'image/jpeg', '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json', '.svg': 'image/svg+xml',
};

export const repositoryRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..');

// mounts: {'/build-wasm/': '/abs/dir'}; everything else resolves under root. headers: sent with
// every file (the threaded module's test needs cross-origin isolation headers).
export function startServer({ root = repositoryRoot, mounts = {}, port = 0, host = '127.0.0.1', headers = {} } = {}) {
    const resolve = (urlPath) => {
        for (const [prefix, dir] of Object.entries(mounts))
            if (urlPath.startsWith(prefix)) return [path.resolve(dir), urlPath.slice(prefix.length)];
        return [path.resolve(root), urlPath.slice(1)];
    };
    const server = createServer(async (request, response) => {
        try {
            if (request.method !== 'GET' && request.method !== 'HEAD') {
                response.writeHead(405).end();
                return;
            }
            let urlPath = decodeURIComponent(new URL(request.url, 'http://localhost').pathname);
            if (urlPath.endsWith('/')) urlPath += 'index.html';
            const [base, relative] = resolve(urlPath);
            const file = path.resolve(base, relative);
            if (file !== base && !file.startsWith(base + path.sep)) {
                response.writeHead(403).end();
                return;
            }
            if (!(await stat(file)).isFile()) throw new Error('not a file');
            const body = await readFile(file);
            response.writeHead(200, {
                'Content-Type': TYPES[path.extname(file).toLowerCase()] ?? 'application/octet-stream',
                'Content-Length': body.length,
                'Cache-Control': 'no-store',
                ...headers,
            });
            response.end(request.method === 'HEAD' ? undefined : body);
        } catch {
            response.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found');
        }
    });
    return new Promise((resolvePromise, reject) => {
        server.once('error', reject);
        server.listen(port, host, () => {
            const { port: actual } = server.address();
            resolvePromise({ url: `http://${host}:${actual}`, close: () => new Promise((r) => server.close(r)) });
        });
    });
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
    const args = process.argv.slice(2);
    const option = (name, fallback) => {
        const i = args.indexOf(name);
        return i >= 0 && i + 1 < args.length ? args[i + 1] : fallback;
    };
    const wasm = path.resolve(option('--wasm', path.join(repositoryRoot, 'build-wasm')));
    const { url } = await startServer({ port: Number(option('--port', '8000')), mounts: { '/build-wasm/': wasm } });
    console.log(`smap demo: ${url}/web/  (wasm from ${wasm}; Ctrl-C stops)`);
}
