import { describe, expect, it } from 'vitest';
import {
  isTermOpen,
  TERM_CLOSED,
  type TermEvent,
  termReducer,
} from '../../src/components/glossaryState';

const through = (...events: TermEvent[]) => events.reduce(termReducer, TERM_CLOSED);

describe('a glossary term', () => {
  it('opens while hovered and closes when the mouse leaves', () => {
    expect(isTermOpen(through('hoverIn'))).toBe(true);
    expect(isTermOpen(through('hoverIn', 'hoverOut'))).toBe(false);
  });

  it('opens while it has keyboard focus, and Escape closes it until focus comes back', () => {
    expect(isTermOpen(through('focusIn'))).toBe(true);
    expect(isTermOpen(through('focusIn', 'escape'))).toBe(false);
    expect(isTermOpen(through('focusIn', 'escape', 'focusOut', 'focusIn'))).toBe(true);
  });

  it('stays open after a tap, and a second tap closes it although the term keeps focus', () => {
    expect(isTermOpen(through('focusIn', 'tap'))).toBe(true);
    expect(isTermOpen(through('focusIn', 'tap', 'tap'))).toBe(false);
    expect(isTermOpen(through('focusIn', 'tap', 'tap', 'tap'))).toBe(true);
  });

  it('stays open after a click when the mouse then leaves, until a press elsewhere', () => {
    const pinned = through('hoverIn', 'focusIn', 'tap', 'hoverOut');
    expect(isTermOpen(pinned)).toBe(true);
    expect(isTermOpen(termReducer(termReducer(pinned, 'outside'), 'focusOut'))).toBe(false);
  });

  it('closes when a tap pinned it and focus moves on', () => {
    expect(isTermOpen(through('tap', 'focusOut'))).toBe(false);
  });
});
