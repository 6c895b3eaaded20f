#!/usr/bin/env node
// Build the wasm package for the page: www/pkg/stripflutter.js + stripflutter_bg.wasm.
//
// Installs only what is missing, each step skipped when already satisfied:
//   1. the Rust target wasm32-unknown-unknown (rustup), falling back to Debian's rustc-web with
//      -Zbuild-std when rustup cannot provide it;
//   2. wasm-bindgen-cli at exactly the wasm-bindgen version locked in Cargo.lock;
//   3. wasm-opt from the npm package `binaryen` (a devDependency; `npm ci` when it is missing);
// then `cargo build --release --target wasm32-unknown-unknown --lib --no-default-features` (no
// command-line parser) with the wasm target's RUSTFLAGS `-C target-feature=+simd128` (128-bit
// SIMD, run by Chromium, Firefox and Safari: the band LU and solves vectorise as natively; ~10%
// faster in Chromium, results unchanged) and `-C llvm-args=-inline-threshold=75` (module size),
// `wasm-bindgen --target web --out-dir www/pkg`, and `wasm-opt -Oz` on the module (10 KB under
// -O3, the same speed in Chromium; docs/performance.md). Debian's
// binaryen (wasm-opt 108) breaks the module in Chromium, so only npm's is used.
// Then, for offline use: www/pkg/files.json (every file of the page, precached by www/sw.js) and
// www/pkg/stripflutter-calculator.html, the calculator in one file (modules, worker, style and
// the wasm inlined) that works opened from disk (file://).

import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, mkdirSync, writeFileSync, readdirSync, statSync } from 'node:fs';
import { homedir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const TARGET = 'wasm32-unknown-unknown';
const cargoBin = path.join(process.env.CARGO_HOME || path.join(homedir(), '.cargo'), 'bin');
if (!(process.env.PATH || '').split(path.delimiter).includes(cargoBin)) {
  process.env.PATH = `${cargoBin}${path.delimiter}${process.env.PATH || ''}`;
}

function log(msg) {
  console.log(`[build] ${msg}`);
}

/** Run a command, inheriting stdio; returns the exit status (null when it could not start). */
function run(cmd, args, opts = {}) {
  log(`$ ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { stdio: 'inherit', cwd: root, ...opts });
  if (r.error) log(`${cmd}: ${r.error.message}`);
  return r.status;
}

/** Run a command quietly and return its stdout, or null when it fails or is absent. */
function capture(cmd, args, opts = {}) {
  const r = spawnSync(cmd, args, { cwd: root, encoding: 'utf8', ...opts });
  return r.status === 0 ? r.stdout.trim() : null;
}

function fail(msg) {
  console.error(`[build] FAILED: ${msg}`);
  process.exit(1);
}

function has(cmd) {
  return capture(cmd, ['--version']) !== null;
}

/** The version of `name` locked in Cargo.lock. */
function lockedVersion(name) {
  const lock = readFileSync(path.join(root, 'Cargo.lock'), 'utf8');
  const m = lock.match(new RegExp(`\\[\\[package\\]\\]\\s*name = "${name}"\\s*version = "([^"]+)"`));
  if (!m) fail(`${name} not found in Cargo.lock`);
  return m[1];
}

function aptInstall(packages) {
  const missing = packages.filter((p) => capture('dpkg-query', ['-W', '-f=${Status}', p]) !== 'install ok installed');
  if (missing.length === 0) return;
  const sudo = process.getuid && process.getuid() === 0 ? [] : ['sudo'];
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  const apt = (args) => (sudo.length ? run('sudo', ['apt-get', ...args], { env }) : run('apt-get', args, { env }));
  if (apt(['update']) !== 0 || apt(['install', '-y', ...missing]) !== 0) fail(`apt-get install ${missing.join(' ')}`);
}

// --- 1. the wasm target, then the build ---------------------------------------------------------

function targetInstalled() {
  const sysroot = capture('rustc', ['--print', 'sysroot']);
  return sysroot !== null && existsSync(path.join(sysroot, 'lib', 'rustlib', TARGET, 'lib'));
}

/**
 * Flags of the wasm target only (build scripts and proc macros of the host are untouched):
 * 128-bit SIMD, and LLVM's inlining threshold at 75 (the `-Os` level) instead of opt-level 3's
 * 250 while keeping opt-level 3's loop optimisations: 1.29 MB -> 1.18 MB after wasm-opt (the
 * issue's budget is 1.2 MB), full-mode speed in Chromium unchanged within the noise, results
 * unchanged (docs/performance.md, "Module size"). `opt-level = "s"` would give 1.16 MB but runs
 * the full-mode sweep ~15% slower.
 */
const WASM_RUSTFLAGS = '-C target-feature=+simd128 -C llvm-args=-inline-threshold=75';
const WASM_ENV = { ...process.env, CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS: WASM_RUSTFLAGS };

function buildWasm() {
  if (!targetInstalled() && has('rustup')) {
    run('rustup', ['target', 'add', TARGET]);
  }
  if (targetInstalled()) {
    if (run('cargo', ['build', '--release', '--target', TARGET, '--lib', '--no-default-features'], { env: WASM_ENV }) !== 0) fail('cargo build (wasm)');
    return;
  }
  // Fallback: Debian's rustc-web ships the wasm target's sources; build std from them.
  log(`rustup cannot provide ${TARGET}: falling back to Debian's rustc-web with -Zbuild-std`);
  aptInstall(['rustc-web', 'cargo-web', 'rust-web-src', 'lld-22']);
  const env = { ...WASM_ENV, RUSTC_BOOTSTRAP: '1', RUSTC: '/usr/bin/rustc' };
  const status = run(
    '/usr/bin/cargo',
    ['build', '--release', '--target', TARGET, '--lib', '--no-default-features', '-Zbuild-std=std,panic_abort'],
    { env },
  );
  if (status !== 0) fail('cargo build (wasm, build-std fallback)');
}

// --- 2. wasm-bindgen-cli at the locked version --------------------------------------------------

function ensureWasmBindgen() {
  const want = lockedVersion('wasm-bindgen');
  const have = capture('wasm-bindgen', ['--version']);
  if (have && have.split(/\s+/)[1] === want) {
    log(`wasm-bindgen ${want} present`);
    return;
  }
  log(`installing wasm-bindgen-cli ${want} (found: ${have || 'none'}); this takes about 10 minutes on 2 cores`);
  const cargo = has('cargo') ? 'cargo' : '/usr/bin/cargo';
  if (run(cargo, ['install', 'wasm-bindgen-cli', '--version', want]) !== 0) fail('cargo install wasm-bindgen-cli');
  const now = capture('wasm-bindgen', ['--version']);
  if (!now || now.split(/\s+/)[1] !== want) fail(`wasm-bindgen --version reports ${now}, wanted ${want}`);
}

// --- 3. wasm-opt from npm's binaryen ------------------------------------------------------------

const wasmOpt = path.join(root, 'node_modules', '.bin', 'wasm-opt');

function ensureWasmOpt() {
  if (existsSync(wasmOpt)) return;
  log('wasm-opt (npm binaryen) missing: npm ci');
  if (run('npm', ['ci', '--no-audit', '--no-fund']) !== 0 || !existsSync(wasmOpt)) fail('npm ci (binaryen)');
}

/** The features the Rust target emits (wasm-opt must keep them, and emits no others). */
const WASM_FEATURES = ['simd', 'bulk-memory', 'nontrapping-float-to-int', 'sign-ext', 'mutable-globals', 'reference-types', 'multivalue'];

ensureWasmBindgen();
ensureWasmOpt();
buildWasm();
// (CARGO_TARGET_DIR moves cargo's outputs: each git worktree builds into its own.)
const wasm = path.join(path.resolve(root, process.env.CARGO_TARGET_DIR || 'target'), TARGET, 'release', 'stripflutter.wasm');
if (!existsSync(wasm)) fail(`${wasm} missing after the build`);
mkdirSync(path.join(root, 'www', 'pkg'), { recursive: true });
if (run('wasm-bindgen', ['--target', 'web', '--no-typescript', '--out-dir', path.join(root, 'www', 'pkg'), wasm]) !== 0) {
  fail('wasm-bindgen');
}
const module = path.join(root, 'www', 'pkg', 'stripflutter_bg.wasm');
if (run(wasmOpt, ['-Oz', ...WASM_FEATURES.map((f) => `--enable-${f}`), module, '-o', module]) !== 0) fail('wasm-opt');
writeOfflineFiles();
log('www/pkg ready');

// --- 4. offline: the service worker's file list and the single-file calculator -------------------

/** Every file under www/ (paths relative to it, `/`-separated), except the ones listed. */
function pageFiles(dir = path.join(root, 'www'), prefix = '') {
  const out = [];
  for (const name of readdirSync(dir).sort()) {
    const rel = prefix + name;
    const full = path.join(dir, name);
    if (statSync(full).isDirectory()) out.push(...pageFiles(full, rel + '/'));
    else out.push(rel);
  }
  return out;
}

function writeOfflineFiles() {
  const www = path.join(root, 'www');
  const skip = new Set(['sw.js', 'pkg/files.json', 'pkg/stripflutter-calculator.html']);
  const files = pageFiles().filter((f) => !skip.has(f));
  writeFileSync(path.join(www, 'pkg', 'files.json'), JSON.stringify(files, null, 1) + '\n');
  writeFileSync(path.join(www, 'pkg', 'stripflutter-calculator.html'), singleFile(files));
  log(`offline: pkg/files.json (${files.length} files), pkg/stripflutter-calculator.html`);
}

/**
 * One HTML file holding the calculator. The page's ES modules are data: URLs named in an import
 * map (their relative imports rewritten to the bare names `stripflutter/<path>`), the worker's
 * source is inlined (the page starts it as a classic worker from a blob: URL: Chromium refuses
 * module workers there) with its wasm-bindgen glue as a data: URL it imports dynamically, and
 * the wasm is base64 text that the page compiles once (js/assets.js).
 */
function singleFile(files) {
  const www = path.join(root, 'www');
  const read = (f) => readFileSync(path.join(www, f), 'utf8');
  const dataUrl = (text) => `data:text/javascript;base64,${Buffer.from(text).toString('base64')}`;
  const bare = (from, spec) => `stripflutter/${path.posix.normalize(path.posix.join(path.posix.dirname(from), spec))}`;
  const rewrite = (from, text) =>
    text.replace(/(\bfrom\s*|\bimport\s*\(\s*|\bimport\s+)(['"])(\.{1,2}\/[^'"]+)\2/g, (_, pre, q, spec) => `${pre}${q}${bare(from, spec)}${q}`);
  const modules = files.filter((f) => f.endsWith('.js') && f !== 'worker.js' && f !== 'sw.js');
  const imports = Object.fromEntries(modules.map((f) => [`stripflutter/${f}`, dataUrl(rewrite(f, read(f)))]));
  const worker = read('worker.js').replace(/(['"])\.\/pkg\/stripflutter\.js\1/, JSON.stringify(dataUrl(read('pkg/stripflutter.js'))));
  const inline = { wasm: readFileSync(path.join(www, 'pkg', 'stripflutter_bg.wasm')).toString('base64'), workerSource: worker };
  const safe = (text) => text.replace(/<\/(script)/gi, '<\\/$1');
  let html = read('index.html');
  html = html.replace(/\s*<link rel="manifest"[^>]*>/, '');
  html = html.replace(/<link rel="icon"[^>]*>/, `<link rel="icon" href="data:image/svg+xml;base64,${Buffer.from(read('icon.svg')).toString('base64')}">`);
  html = html.replace(/<link rel="stylesheet" href="style.css">/, () => `<style>\n${read('style.css')}\n</style>`);
  html = html.replace(
    /<script type="module" src="js\/main.js"><\/script>/,
    () =>
      `<script>globalThis.STRIPFLUTTER_INLINE = ${safe(JSON.stringify(inline))};</script>\n` +
      `  <script type="importmap">${safe(JSON.stringify({ imports }))}</script>\n` +
      `  <script type="module">import 'stripflutter/js/main.js';</script>`,
  );
  html = html.replace(/<p><a id="single-file"[\s\S]*?<\/p>\n/, '<p>This is the single-file calculator: it runs from disk, with no network.</p>\n');
  return html;
}
