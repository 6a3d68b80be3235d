// The single-file build (`npm run build:single` → dist-single/index.html): one self-contained HTML
// file with every script, the styles and the solver worker inlined, that runs from a USB stick with
// `file://` (no server, no network). The content security policy stays strict: instead of
// 'unsafe-inline', the page's inline scripts are allowed by their SHA-256 hashes (computed after
// inlining, by `cspHashes` below), and the worker, started from a blob: URL
// (src/ui/solverWorker.inline.ts, a classic worker), by `worker-src blob:`. No service worker: a page on disk needs none.
import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { defineConfig } from 'vite';
import type { Plugin } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { baseConfig } from './vite.config.ts';

const OUT_DIR = 'dist-single';

/**
 * Rewrites the built page's content security policy for inline code: `script-src` lists the hash of
 * every inline `<script>` (and nothing else), `worker-src` allows blob: workers. Fails the build when
 * the page has no policy to rewrite, so the single file can never ship without one.
 */
function cspHashes(): Plugin {
  return {
    name: 'spacetime:csp-hashes',
    apply: 'build',
    enforce: 'post',
    writeBundle(options) {
      const file = join(options.dir ?? OUT_DIR, 'index.html');
      const html = readFileSync(file, 'utf8');
      const hashes = [...html.matchAll(/<script\b[^>]*>([\s\S]*?)<\/script>/g)]
        .map((m) => m[1] ?? '')
        .filter((code) => code.length > 0)
        .map((code) => `'sha256-${createHash('sha256').update(code, 'utf8').digest('base64')}'`);
      const policy = /(<meta\s+http-equiv="Content-Security-Policy"\s+content=")([^"]*)(")/;
      if (!policy.test(html))
        throw new Error('single-file build: index.html has no Content-Security-Policy meta');
      const rewritten = html.replace(policy, (_, open: string, content: string, close: string) => {
        const directives = content
          .split(';')
          .map((d) => d.trim())
          .filter((d) => d.length > 0 && !/^(script-src|worker-src|connect-src)\b/.test(d));
        directives.push(`script-src ${hashes.join(' ')}`, 'worker-src blob:', "connect-src 'none'");
        return `${open}${directives.join('; ')}${close}`;
      });
      writeFileSync(file, rewritten);
    },
  };
}

export default defineConfig({
  ...baseConfig,
  resolve: {
    alias: [
      {
        // The worker's code goes inside the page (see src/ui/solverWorker.inline.ts).
        find: /^\.\/solverWorker\.ts$/,
        replacement: resolve(import.meta.dirname, 'src/ui/solverWorker.inline.ts'),
      },
    ],
  },
  // A classic worker: Chromium refuses a module worker from a blob: URL on a `file://` page (its
  // origin is opaque), and starts a classic one; the worker has no imports left to need modules.
  worker: { ...baseConfig.worker, format: 'iife' },
  // The page's icons are inline (index.html); the public folder's copies are for the installed app.
  publicDir: false,
  plugins: [...(baseConfig.plugins ?? []), viteSingleFile(), cspHashes()],
  build: { ...baseConfig.build, outDir: OUT_DIR, sourcemap: false, emptyOutDir: true },
});
