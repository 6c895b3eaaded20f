#!/usr/bin/env node
// The dependency graph between the top-level groups of `src/` (the folders and single files
// directly under it), read from the `crate::GROUP` paths in the code (comments and doc
// comments left out). Fails when the graph has a cycle, or when a group depends on one that the
// layer order below puts above it, or when src/lib.rs's table or README's code map is out of
// step with the tree (see the end). `node scripts/module-graph.mjs --dot` prints the graph.
//
// Layers, top first: a group may depend only on groups in lower layers.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const LAYERS = [
  ['wasm'],
  ['output', 'analysis'],
  ['model'],
  ['buffeting'],
  ['flutter', 'aero', 'structure'],
  ['linalg'],
  ['fields'], // its checks give error values (FieldError)
  ['error'],
];
const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', 'src');
const layer = new Map(LAYERS.flatMap((names, i) => names.map((n) => [n, i])));

function files(dir) {
  return readdirSync(dir).flatMap((name) => {
    const p = path.join(dir, name);
    return statSync(p).isDirectory() ? files(p) : p.endsWith('.rs') ? [p] : [];
  });
}

const edges = new Map();
const problems = [];
for (const file of files(root)) {
  const rel = path.relative(root, file).split(path.sep);
  if (rel[0] === 'bin' || rel[0] === 'lib.rs') continue; // front end and crate root: above everything
  const group = rel[0].replace(/\.rs$/, '');
  if (!layer.has(group)) problems.push(`${rel.join('/')}: group ${group} has no layer in scripts/module-graph.mjs`);
  const code = readFileSync(file, 'utf8')
    .split('\n')
    .map((line) => line.replace(/\/\/.*$/, ''))
    .join('\n');
  for (const m of code.matchAll(/\bcrate::([a-z_]+)/g)) {
    const to = m[1];
    if (to === group || to === 'Error' || to === 'Result' || to === 'VERSION' || to === 'FieldError') continue;
    if (!edges.has(group)) edges.set(group, new Map());
    const seen = edges.get(group);
    if (!seen.has(to)) seen.set(to, rel.join('/'));
  }
}
for (const [from, tos] of edges) {
  for (const [to, where] of tos) {
    if (!layer.has(to)) problems.push(`${where}: crate::${to} is not a group`);
    else if (layer.get(to) <= layer.get(from)) problems.push(`${where}: ${from} depends on ${to}, which is not below it`);
  }
}
// A cycle needs an edge that is not downwards, so the layer check above already excludes them;
// search for one anyway, so that the report names it.
const state = new Map();
function visit(n, trail) {
  if (state.get(n) === 'done') return;
  if (state.get(n) === 'open') {
    problems.push(`cycle: ${[...trail.slice(trail.indexOf(n)), n].join(' -> ')}`);
    return;
  }
  state.set(n, 'open');
  for (const to of edges.get(n)?.keys() ?? []) visit(to, [...trail, n]);
  state.set(n, 'done');
}
for (const n of edges.keys()) visit(n, []);

if (process.argv.includes('--dot')) {
  console.log('digraph groups {');
  for (const [from, tos] of edges) for (const to of tos.keys()) console.log(`  ${from} -> ${to};`);
  console.log('}');
}
for (const [from, tos] of [...edges].sort()) console.log(`${from} -> ${[...tos.keys()].sort().join(', ')}`);

// The two maps of the tree must stay in step with it: the crate doc's table in src/lib.rs names
// each group's dependencies (as found above, `error` aside), and README's code map ("Where the
// code lives") names every source file (a folder's row names its files; mod.rs goes with it).
const libDoc = readFileSync(path.join(root, 'lib.rs'), 'utf8').split('\n').filter((l) => l.startsWith('//! | [`'));
const tabled = new Set();
for (const row of libDoc) {
  const cells = row.replace(/^\/\/! \|/, '').replace(/\|\s*$/, '').split('|').map((c) => c.trim());
  const listed = cells[cells.length - 1] === '-' ? [] : cells[cells.length - 1].split(/,\s*/);
  for (const m of cells[0].matchAll(/\[`([a-z_]+)`\]/g)) {
    const g = m[1];
    tabled.add(g);
    const actual = [...(edges.get(g)?.keys() ?? [])].filter((to) => to !== 'error').sort();
    if (listed.slice().sort().join(', ') !== actual.join(', ')) {
      problems.push(`src/lib.rs: the table says ${g} depends on ${listed.join(', ') || '-'}; the code: ${actual.join(', ') || '-'}`);
    }
  }
}
for (const g of layer.keys()) if (g !== 'wasm' && !tabled.has(g)) problems.push(`src/lib.rs: the table has no row for ${g}`);
const readme = readFileSync(path.join(root, '..', 'README.md'), 'utf8');
const map = readme.split(/^## /m).find((s) => s.startsWith('Where the code lives')) ?? '';
if (!map) problems.push('README.md: no section "Where the code lives"');
for (const file of files(root)) {
  const rel = path.relative(root, file).split(path.sep);
  const full = `src/${rel.join('/')}`;
  if (map.includes(`\`${full}\``)) continue;
  const folder = `src/${rel[0]}/`;
  const row = map.split('\n').find((l) => l.includes(`\`${folder}`));
  const name = rel[rel.length - 1];
  if (rel.length > 1 && row && (name === 'mod.rs' || row.includes(name))) continue;
  problems.push(`README.md: the code map does not name ${full}`);
}

if (problems.length) {
  console.error(problems.join('\n'));
  process.exit(1);
}
console.log('module graph: no cycle, every dependency points to a lower layer; src/lib.rs and README.md map the tree');
