// Numbers as engineers type them, with the unit of the field they go in.
//
// Accepted: `3.5e10`, `1/6`, `-0.2`, a decimal comma (`2,5`: a field holds one number, so the comma
// cannot separate a list; `1,500` is refused as ambiguous, naming 1500 and 1.5; `0,278` is a decimal comma), a unit after the number when it
// measures the field's quantity (`300 m`, `35 GPa`, `2.5 t/m3`, `0.5 %` for a damping ratio) and
// the prefix shorthand G, T, k, u, µ, n touching the number (`35G`, `2.5k`). `m` and `M` are
// never prefixes: `300 m` is 300 metres, not 0.3.

/** Prefix shorthand written against the number (`35G`); not m or M, which collide with metres. */
const PREFIX = { T: 1e12, G: 1e9, k: 1e3, u: 1e-6, 'µ': 1e-6, 'μ': 1e-6, n: 1e-9 };

/**
 * Units each quantity accepts, as written after a number (normalised by `unitKey`), with the
 * factor to the field's SI unit. The quantity names are those of the wasm `fields()` table
 * (src/fields.rs `Quantity`).
 */
const UNITS_SHOWN = {
  length: { m: 1, mm: 1e-3, cm: 1e-2, km: 1e3 },
  stress: { Pa: 1, kPa: 1e3, MPa: 1e6, GPa: 1e9, 'N/m2': 1, 'kN/m2': 1e3, 'N/mm2': 1e6 },
  density: { 'kg/m3': 1, 't/m3': 1e3, 'g/cm3': 1e3 },
  mass_per_length: { 'kg/m': 1, 't/m': 1e3 },
  mass_moment_per_length: { 'kg m2/m': 1, 't m2/m': 1e3 },
  frequency: { Hz: 1 },
  speed: { 'm/s': 1, 'km/h': 1 / 3.6 },
  damping_ratio: { '%': 1e-2 },
  ratio: {},
  half_widths: {},
  count: {},
  coefficient: {},
  mass: { kg: 1, t: 1e3 },
};
/** UNITS_SHOWN by `unitKey` spelling. */
const UNITS = Object.fromEntries(
  Object.entries(UNITS_SHOWN).map(([q, t]) => [q, Object.fromEntries(Object.entries(t).map(([u, f]) => [unitKey(u), f]))]),
);
/** Words for a quantity in a message. */
const QUANTITY_WORDS = {
  length: 'a length',
  stress: 'a modulus (stress)',
  density: 'a density',
  mass_per_length: 'a mass per unit length',
  mass_moment_per_length: 'a mass moment of inertia per unit length',
  frequency: 'a frequency',
  speed: 'a speed',
  damping_ratio: 'a damping ratio',
  ratio: 'a pure number',
  half_widths: 'a position in half-widths',
  count: 'a whole number',
  coefficient: 'an aerodynamic coefficient (per radian for a slope)',
  mass: 'a mass',
};

/** A unit as typed, in one spelling: `kg·m²/m`, `kg m^2/m` -> `kg m2/m`; `GPa` -> `gpa` (no unit here differs by case alone). */
function unitKey(u) {
  return u
    .replace(/[·*⋅]/g, ' ')
    .replace(/\^/g, '')
    .replace(/²/g, '2')
    .replace(/³/g, '3')
    .replace(/\s+/g, ' ')
    .replace(/\s*\/\s*/g, '/')
    .trim()
    .toLowerCase();
}
/** The quantity a unit measures, if any (for the wrong-unit message). */
function quantityOfUnit(key) {
  return Object.keys(UNITS).find((q) => UNITS[q][key] !== undefined) || null;
}

const NUM = String.raw`[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?`;
const WITH_UNIT = new RegExp(`^(${NUM})(?:([TGkuµμn])(?![a-zA-Z/%]))?\\s*(.*)$`);
const FRACTION = new RegExp(`^(${NUM})\\s*/\\s*(${NUM})$`);

/** The units a field of `quantity` accepts after its number, for its hint. */
export function unitHint(quantity) {
  const units = Object.keys(UNITS_SHOWN[quantity] || {});
  return units.length ? `units: ${units.join(', ')}` : '';
}

/**
 * Parse `text` for a field measuring `quantity` (a wasm `fields()` quantity; omitted: no unit is
 * accepted). Returns {value} or {error}; an empty text gives {empty: true}.
 */
export function parseNumber(text, quantity = null) {
  let t = String(text ?? '').trim().replace(/\u2212/g, '-');
  if (t === '') return { empty: true };
  // A decimal comma: one comma between digits, no point, not three digits after it (1,500).
  const comma = t.match(/^([+-]?\d+),(\d+)(.*)$/);
  if (comma && !t.includes('.')) {
    // Ambiguous only where the comma could group thousands: 1 to 3 digits before it, not led
    // by a zero (`0,278` is a decimal comma), and three after. The message gives both readings.
    if (comma[2].length === 3 && /^[+-]?[1-9]\d{0,2}$/.test(comma[1]) && !/[eE]/.test(comma[3])) {
      const rest = comma[3];
      return { error: `is ambiguous: write ${comma[1]}${comma[2]}${rest} or ${comma[1]}.${comma[2]}${rest} (a comma may be a decimal comma or a thousands separator)` };
    }
    t = `${comma[1]}.${comma[2]}${comma[3]}`;
  }
  let m = t.match(FRACTION);
  if (m) {
    const d = Number(m[2]);
    if (d === 0) return { error: 'divides by zero' };
    return { value: Number(m[1]) / d };
  }
  m = t.match(WITH_UNIT);
  if (!m) return { error: 'is not a number (examples: 3.5e10, 35 GPa, 35G, 2.5k, 1/6)' };
  let v = Number(m[1]) * (m[2] ? PREFIX[m[2]] : 1);
  const unit = m[3].trim();
  if (unit) {
    const key = unitKey(unit);
    const f = quantity ? UNITS[quantity]?.[key] : undefined;
    if (f === undefined) {
      if (unit === 'M' && quantity !== 'length') return { error: `uses M, which is not a prefix here (m is metres): write ${m[1]}e6, or the unit (${m[1]} M${Object.keys(UNITS_SHOWN[quantity] || {})[0] || ''})` };
      if (PREFIX[unit] !== undefined) return { error: `has the prefix ${unit} apart from its number: write ${m[1]}${unit}, or the unit (${m[1]} ${unit}${Object.keys(UNITS_SHOWN[quantity] || {})[0] || ''})` };
      const other = quantityOfUnit(key);
      const want = quantity ? QUANTITY_WORDS[quantity] || quantity : 'a number';
      const accepted = quantity ? unitHint(quantity) : '';
      if (other) return { error: `is ${QUANTITY_WORDS[other]} (${unit}), but this field is ${want}${accepted ? ` (${accepted})` : ''}` };
      if (/^[a-zA-Zµμ%]/.test(unit)) return { error: `has the unknown unit “${unit}”${accepted ? ` (${accepted})` : ''}` };
      return { error: 'is not a number (examples: 3.5e10, 35 GPa, 35G, 2.5k, 1/6)' };
    }
    v *= f;
  }
  return Number.isFinite(v) ? { value: v } : { error: 'is too large' };
}

/**
 * Parse a list of plain numbers (`0, 406, 812`: separated by commas, semicolons or spaces; no
 * units, no decimal comma): {values} with `undefined` where an item is bad, and `bad`
 * [{index, text, error}]; an empty text gives no values.
 */
export function parseList(text) {
  const items = String(text ?? '').split(/[\s,;]+/).filter(Boolean);
  const bad = [];
  const values = items.map((s, index) => {
    const r = parseNumber(s);
    if (r.value === undefined) bad.push({ index, text: s, error: r.error || 'is not a number' });
    return r.value;
  });
  return { values, bad };
}

/** Parse an integer (units and the prefix shorthand allowed, e.g. 1k). */
export function parseInteger(text, quantity = 'count') {
  const r = parseNumber(text, quantity);
  if (r.value !== undefined && !Number.isInteger(r.value)) return { error: 'must be a whole number' };
  return r;
}

/**
 * A number as a field shows it: readable (`3.5e10`, not `35000000000`; 6 significant digits,
 * so `1/6` shows as `0.166667`). The exact value is kept by the form while the text is unedited.
 */
export function formatInput(v, digits = 6) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return '';
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e6 || a < 1e-4) return Number(v.toPrecision(digits)).toExponential().replace('e+', 'e');
  return String(Number(v.toPrecision(digits)));
}

/** A result value with `digits` significant digits, as a plain number text (no grouping). */
export function formatValue(v, digits = 5) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return '';
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e6 || a < 1e-4) return v.toExponential(digits - 1);
  return String(Number(v.toPrecision(digits)));
}
