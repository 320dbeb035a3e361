// @ts-check
// The URL hash follows the state (replaceState, no history), and the "Copy link" button.

import { dom, el } from './dom.js';
import { getState, hashOf } from './state.js';

const HASH_MS = 300; // the hash follows the controls after this pause

/** @type {ReturnType<typeof setTimeout> | undefined} */
let hashTimer;

/** The hash of the current state (without '#'). */
export const currentHash = () => hashOf(getState());

export function scheduleHash() {
  clearTimeout(hashTimer);
  hashTimer = setTimeout(writeHash, HASH_MS);
}

export function writeHash() {
  clearTimeout(hashTimer);
  const h = currentHash();
  const url = `${location.pathname}${location.search}${h ? '#' + h : ''}`;
  if (url !== `${location.pathname}${location.search}${location.hash}`) history.replaceState(null, '', url);
}

export async function copyLink() {
  writeHash();
  const status = dom.messages;
  try {
    await navigator.clipboard.writeText(location.href);
    status.replaceChildren(el('p', {}, 'Link copied.'));
  } catch {
    status.replaceChildren(el('p', {}, 'Copy this link: '), el('input', { value: location.href, readonly: '', 'aria-label': 'share link', class: 'link-copy' }));
  }
}

/** The problems found in a link, listed as text. @param {string[]} lines */
export function showMessages(lines) {
  const box = dom.messages;
  box.replaceChildren();
  if (!lines.length) return;
  box.append(el('p', {}, 'Some values in the link were not used:'));
  const ul = el('ul');
  for (const line of lines) ul.append(el('li', {}, line));
  box.append(ul);
}
