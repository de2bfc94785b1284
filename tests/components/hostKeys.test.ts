import { describe, expect, it } from 'vitest';
import { clickerMethod, type KeyContext, routeKey } from '../../src/components/hostKeys';

const EMBED: KeyContext = {
  embed: true,
  hostKeys: false,
  locked: false,
  figureOnly: false,
  lecture: null,
  targetUses: false,
};
const CLICKER_KEYS = [
  'PageDown',
  'PageUp',
  ' ',
  'ArrowRight',
  'ArrowLeft',
  'ArrowUp',
  'ArrowDown',
  '.',
  'b',
];

describe('clickerMethod', () => {
  it('names reveal.js methods for the keys a clicker sends, and nothing for others', () => {
    expect(clickerMethod('PageDown', false)).toBe('next');
    expect(clickerMethod('PageUp', false)).toBe('prev');
    expect(clickerMethod(' ', false)).toBe('next');
    expect(clickerMethod(' ', true)).toBe('prev');
    expect(clickerMethod('ArrowRight', false)).toBe('right');
    expect(clickerMethod('ArrowLeft', false)).toBe('left');
    expect(clickerMethod('ArrowUp', false)).toBe('up');
    expect(clickerMethod('ArrowDown', false)).toBe('down');
    expect(clickerMethod('.', false)).toBe('togglePause');
    expect(clickerMethod('B', false)).toBe('togglePause');
    for (const key of ['r', 'v', '?', 'Escape', 'Enter', ']'])
      expect(clickerMethod(key, false)).toBeNull();
  });
});

describe('routeKey', () => {
  it('leaves every key to the page outside an embed', () => {
    for (const key of CLICKER_KEYS)
      expect(routeKey(key, false, { ...EMBED, embed: false })).toEqual({ to: 'page' });
  });

  it('gives PageUp, PageDown, "." and "b" to the host even from a focused control', () => {
    for (const key of ['PageDown', 'PageUp', '.', 'b'])
      expect(routeKey(key, false, { ...EMBED, targetUses: true }).to).toBe('host');
  });

  it('keeps arrows and Space for a focused control that uses them, in an interactive embed', () => {
    for (const key of ['ArrowRight', 'ArrowLeft', ' '])
      expect(routeKey(key, false, { ...EMBED, targetUses: true })).toEqual({ to: 'page' });
    // With nothing focused that uses them, the page's own arrow and Space shortcuts are off.
    expect(routeKey('ArrowRight', false, EMBED)).toEqual({ to: 'host', method: 'right' });
    expect(routeKey(' ', false, EMBED)).toEqual({ to: 'host', method: 'next' });
  });

  it('gives every clicker key to the host in a locked or figure-only embed', () => {
    for (const context of [{ locked: true }, { figureOnly: true }])
      for (const key of CLICKER_KEYS)
        expect(routeKey(key, false, { ...EMBED, ...context, targetUses: true }).to).toBe('host');
  });

  it('gives every clicker key to the host with keys=host, even a lecture step', () => {
    const context = {
      ...EMBED,
      hostKeys: true,
      targetUses: true,
      lecture: { length: 3, index: 1 },
    };
    for (const key of CLICKER_KEYS) expect(routeKey(key, false, context).to).toBe('host');
  });

  it('steps a lecture until its last step, then hands forward keys on; likewise back', () => {
    const at = (index: number) => ({ ...EMBED, figureOnly: true, lecture: { length: 3, index } });
    expect(routeKey('PageDown', false, at(0))).toEqual({ to: 'lecture', step: 1 });
    expect(routeKey('ArrowRight', false, at(1))).toEqual({ to: 'lecture', step: 1 });
    expect(routeKey('PageDown', false, at(2))).toEqual({ to: 'host', method: 'next' });
    expect(routeKey('PageUp', false, at(2))).toEqual({ to: 'lecture', step: -1 });
    expect(routeKey(' ', true, at(1))).toEqual({ to: 'lecture', step: -1 });
    expect(routeKey('PageUp', false, at(0))).toEqual({ to: 'host', method: 'prev' });
    // "b" blanks the deck's screen at any step.
    expect(routeKey('b', false, at(1))).toEqual({ to: 'host', method: 'togglePause' });
  });

  it('leaves keys that are not a clicker’s to the page', () => {
    for (const key of ['r', 'v', '?', 'Escape'])
      expect(routeKey(key, false, { ...EMBED, hostKeys: true, locked: true })).toEqual({
        to: 'page',
      });
  });
});
