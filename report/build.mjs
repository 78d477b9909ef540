// Bundles the report page into plain files (index.html, report.js, report.css) that work offline.
// Default output: ../data/report (committed; the C++ CLI copies it into every report folder).
// `node build.mjs --outdir DIR` writes elsewhere (the browser test builds into a temporary folder
// and compares with the committed copy, so the bundle cannot go stale silently).
import * as esbuild from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const i = args.indexOf('--outdir');
const outdir = resolve(i >= 0 ? args[i + 1] : join(here, '..', 'data', 'report'));
mkdirSync(outdir, { recursive: true });

await esbuild.build({
  entryPoints: { report: join(here, 'src', 'main.js') },
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  outdir,
  legalComments: 'eof',
  logLevel: 'warning',
  absWorkingDir: here,
});
copyFileSync(join(here, 'src', 'index.html'), join(outdir, 'index.html'));
console.log(`report page built into ${outdir}`);
