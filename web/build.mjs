// Builds the web client into dist/ (committed; `probelight serve` embeds it):
//   dist/index.html, dist/client.css  copied from src/
//   dist/client.js                    src/main.ts and three.js, one minified IIFE
//   dist/webxr.js                     src/webxr.ts as a minified ES module (for AR pages)
//   dist/lighting.js                  src/probelightLighting.ts as a minified ES module importing
//                                     "three" (the page's own copy: an import map or a bundler)
// Deterministic: the same sources and lockfile give the same bytes (no
// timestamps, no absolute paths, no source maps).
//
//   node build.mjs                 build into dist/
//   node build.mjs --outdir DIR    build into DIR (the up-to-date check)
//   node build.mjs --tests         bundle test/*.test.ts into .test-build/ for `node --test`
import { build } from "esbuild";
import { copyFile, mkdir, readdir, rm } from "node:fs/promises";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const common = { absWorkingDir: here, bundle: true, minify: true, legalComments: "none", target: "es2022", logLevel: "warning", charset: "utf8" };

if (args.includes("--tests")) {
  const out = join(here, ".test-build");
  await rm(out, { recursive: true, force: true });
  const tests = (await readdir(join(here, "test"))).filter((f) => f.endsWith(".test.ts")).map((f) => join("test", f));
  await build({ ...common, minify: false, entryPoints: tests, outdir: out, outExtension: { ".js": ".mjs" }, platform: "node", format: "esm" });
} else {
  const k = args.indexOf("--outdir");
  const out = k >= 0 ? args[k + 1] : join(here, "dist");
  if (!out) throw new Error("--outdir needs a directory");
  await mkdir(out, { recursive: true });
  await build({ ...common, entryPoints: ["src/main.ts"], outfile: join(out, "client.js"), format: "iife", platform: "browser" });
  await build({ ...common, entryPoints: ["src/webxr.ts"], outfile: join(out, "webxr.js"), format: "esm", platform: "browser" });
  await build({ ...common, entryPoints: ["src/probelightLighting.ts"], outfile: join(out, "lighting.js"), format: "esm", platform: "browser", external: ["three"] });
  for (const f of ["index.html", "client.css"]) await copyFile(join(here, "src", f), join(out, f));
}
