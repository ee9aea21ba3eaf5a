// Tiny DOM helpers shared by every panel: element creation and text formatting.

/** el('div.card', {onclick}, child, 'text') — tag with optional .classes, props, then children. */
export function el(spec, props = {}, ...children) {
  const [tag, ...classes] = spec.split('.');
  const node = document.createElement(tag || 'div');
  if (classes.length) node.className = classes.join(' ');
  for (const [key, value] of Object.entries(props ?? {})) {
    if (value === undefined || value === null || value === false) continue;
    if (key.startsWith('on')) node.addEventListener(key.slice(2), value);
    else if (key === 'dataset') Object.assign(node.dataset, value);
    else if (key in node && typeof value !== 'string') node[key] = value;
    else node.setAttribute(key, value === true ? '' : value);
  }
  for (const child of children.flat()) {
    if (child === null || child === undefined || child === false) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}

/** Replaces the children of `node`. */
export function fill(node, ...children) {
  node.replaceChildren();
  for (const child of children.flat()) if (child !== null && child !== undefined && child !== false) node.append(child);
  return node;
}

/**
 * Makes the elements `nodes` the children of `node` in that order, moving only what has to
 * move: a child that stays in place keeps its focus, caret and whatever a person typed into it.
 */
export function sync_children(node, nodes) {
  const wanted = new Set(nodes);
  for (const child of [...node.children]) if (!wanted.has(child)) child.remove();
  nodes.forEach((n, i) => { if (node.children[i] !== n) node.insertBefore(n, node.children[i] ?? null); });
  return node;
}

export const $ = (selector, root = document) => root.querySelector(selector);

export function fmt(value, digits = 1) {
  return typeof value === 'number' && Number.isFinite(value) ? value.toFixed(digits) : '–';
}

export function clock(seconds) {
  const d = new Date(seconds * 1000);
  return d.toLocaleTimeString([], { hour12: false });
}
