// Builds the preview page into dist/: one bundled, minified ES module (three.js
// included) and one stylesheet, both with a content hash in their names, and
// dist/index.html pointing at them. `npm run build` (or `--watch`).
import * as esbuild from 'esbuild';
import { mkdir, readFile, rm, writeFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const dist = path.join(here, 'dist');
const PUBLIC_PATH = '/preview/assets/';

async function writeIndex(metafile) {
  const outputs = Object.entries(metafile.outputs);
  const js = outputs.find(([f, o]) => f.endsWith('.js') && o.entryPoint);
  const css = outputs.find(([f]) => f.endsWith('.css'));
  if (!js || !css) throw new Error('build produced no js/css entry');
  const template = await readFile(path.join(here, 'src', 'index.html'), 'utf8');
  const html = template
    .replace('%MAIN_JS%', PUBLIC_PATH + path.basename(js[0]))
    .replace('%MAIN_CSS%', PUBLIC_PATH + path.basename(css[0]));
  await writeFile(path.join(dist, 'index.html'), html);
}

const options = {
  absWorkingDir: here,
  entryPoints: ['src/main.js'],
  bundle: true,
  format: 'esm',
  target: ['es2020', 'chrome100', 'firefox100', 'safari15'],
  minify: true,
  outdir: 'dist/assets',
  entryNames: '[name]-[hash]',
  assetNames: '[name]-[hash]',
  metafile: true,
  legalComments: 'eof',
  logLevel: 'info',
};

if (process.argv.includes('--watch')) {
  const ctx = await esbuild.context({
    ...options,
    plugins: [{
      name: 'index-html',
      setup(build) {
        build.onEnd(async (r) => { if (r.metafile) await writeIndex(r.metafile); });
      },
    }],
  });
  await ctx.watch();
} else {
  await rm(path.join(dist, 'assets'), { recursive: true, force: true });
  await mkdir(dist, { recursive: true });
  const result = await esbuild.build(options);
  await writeIndex(result.metafile);
}
