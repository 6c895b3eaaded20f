// The model editor as a workspace (issue 24): one tab per part of the model (deck and its
// cross-section, spans and supports, towers and stays, modal model, wind and buffeting,
// analysis), or "All" for the whole model on one page. Elements name their part(s) in
// `data-part` (space-separated); those of the other parts get the class `part-off`. The kind of
// model (deck, section model, modal model) is chosen by the form's own tabs above the parts and
// hides what its kind does not use (`hidden`), independently of the part shown.

/** Parts in the order of their tabs. */
export const PARTS = ['deck', 'spans', 'towers', 'modal', 'wind', 'analysis'];

/** `root`: the workspace element (its `[data-part-tab]` buttons and `[data-part]` elements). */
export function setupWorkspace(root) {
  const tabs = [...root.querySelectorAll('[data-part-tab]')];
  let current = 'deck';

  function show(part) {
    current = part;
    for (const t of tabs) t.setAttribute('aria-pressed', String(t.dataset.partTab === part));
    for (const el of root.querySelectorAll('[data-part]')) {
      const on = part === 'all' || el.dataset.part.split(/\s+/).includes(part);
      el.classList.toggle('part-off', !on);
    }
    root.dataset.part = part;
  }

  /** The part an element lies in (its nearest `data-part` ancestor's first part), or null. */
  function partOf(el) {
    return el?.closest?.('[data-part]')?.dataset.part.split(/\s+/)[0] ?? null;
  }

  /** Show the part holding `el` when it is not shown (an error there, a link to it). */
  function reveal(el) {
    if (!el || current === 'all') return;
    const host = el.closest?.('[data-part]');
    if (host && host.classList.contains('part-off')) show(partOf(el));
  }

  for (const t of tabs) t.addEventListener('click', () => show(t.dataset.partTab));
  // A link into a part (`#modal-panel`) shows it.
  root.addEventListener('click', (ev) => {
    const a = ev.target.closest?.('a[href^="#"]');
    const target = a && document.getElementById(a.getAttribute('href').slice(1));
    if (target && root.contains(target)) reveal(target);
  });
  show(current);
  return {
    show,
    reveal,
    partOf,
    get current() {
      return current;
    },
  };
}
