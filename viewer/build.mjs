// Bundles the viewer (src/main.js with three.js) into one file, and keeps three's license.
// Usage: node build.mjs [OUT_DIR]  (default: ../sensorsim/viewer/static)
import { copyFileSync, mkdirSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { build } from "esbuild";

const here = dirname(fileURLToPath(import.meta.url));
const out = resolve(process.argv[2] ?? join(here, "..", "sensorsim", "viewer", "static"));
mkdirSync(out, { recursive: true });
await build({
  entryPoints: [join(here, "src", "main.js")],
  bundle: true,
  format: "esm",
  target: "es2020",
  minify: true,
  legalComments: "eof",
  charset: "utf8",
  outfile: join(out, "viewer.js"),
  logLevel: "warning",
});
copyFileSync(join(here, "node_modules", "three", "LICENSE"), join(out, "three-LICENSE.txt"));
