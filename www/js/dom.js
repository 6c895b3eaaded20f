// Small DOM helpers every page module uses: look-up by id, element construction, result numbers.
import { formatValue } from './numbers.js';

export const $ = (id) => document.getElementById(id);

/** The text shown for a missing value. */
export const NONE = '—';

/** `v` formatted, or "—" for a missing / non-finite value. */
export const fmt = (v, digits = 6) => (typeof v === 'number' && Number.isFinite(v) ? formatValue(v, digits) : NONE);

/** An element with attributes (`text` sets its text; `data-*`, aria and role as attributes) and children. */
/**
 * A run's result in one line, for the phone's result line and the pinned baseline's status:
 * `U_F = X m/s` ("(at most)" for an upper bound) or "no flutter up to" the last wind speed the
 * sweep reached (not the range asked for), and `U_d = X m/s` when the deck diverges in range.
 */
export function flutterHeadline(f) {
  const to = f.branches?.map((b) => b.wind_speed?.at(-1)).filter((u) => typeof u === 'number').reduce((a, u) => Math.max(a, u), -Infinity);
  const swept = Number.isFinite(to) ? ` up to ${fmt(to, 5)} m/s` : ' in range';
  const speed = f.critical_wind_speed != null ? `U_F = ${fmt(f.critical_wind_speed, 5)} m/s${f.critical_source === 'upper_bound' ? ' (at most)' : ''}` : `no flutter${swept}`;
  return f.divergence_wind_speed != null ? `${speed} · U_d = ${fmt(f.divergence_wind_speed, 5)} m/s` : speed;
}

export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'text') e.textContent = v;
    else if (k.startsWith('data-') || k === 'aria-label' || k === 'role' || k === 'scope') e.setAttribute(k, v);
    else e[k] = v;
  }
  e.append(...children);
  return e;
}

/** Every numeric leaf of a JSON object, as [path, value] (arrays by index). */
export function numericPaths(obj, prefix = '') {
  const out = [];
  if (Array.isArray(obj)) {
    obj.forEach((v, i) => out.push(...numericPaths(v, `${prefix}[${i}]`)));
  } else if (obj && typeof obj === 'object') {
    for (const [k, v] of Object.entries(obj)) out.push(...numericPaths(v, prefix ? `${prefix}.${k}` : k));
  } else if (typeof obj === 'number' && prefix) out.push([prefix, obj]);
  return out;
}
