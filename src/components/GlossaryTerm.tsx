import { type ReactNode, useEffect, useId, useLayoutEffect, useReducer, useRef } from 'react';
import { isTermOpen, TERM_CLOSED, termReducer } from './glossaryState';
import { InlineProse } from './InlineProse';
import { type GlossaryId, parseInline } from './prose';
import { useT } from './useT';
import './GlossaryTerm.css';

/** Room kept between a definition and the edge of the window, in pixels. */
const EDGE = 8;

/** The band of the window in which `el` can be seen: the window, cut by any scrolling parent. */
function visibleBand(el: HTMLElement): { top: number; bottom: number } {
  let top = 0;
  let bottom = window.innerHeight;
  for (let parent = el.parentElement; parent; parent = parent.parentElement) {
    if (!/auto|scroll|hidden/.test(getComputedStyle(parent).overflowY)) continue;
    const rect = parent.getBoundingClientRect();
    top = Math.max(top, rect.top);
    bottom = Math.min(bottom, rect.bottom);
  }
  return { top, bottom };
}

/**
 * A term of a chapter's text with its definition (`glossary.<id>`) in a small popover: shown
 * while the mouse is over the term or the definition, while the term has keyboard focus, and
 * after a tap until a second tap, a press elsewhere or Escape. The term is a button described
 * by the definition, so a screen reader reads the definition with it.
 */
export function GlossaryTerm({
  id,
  name,
  children,
}: {
  readonly id: GlossaryId;
  /** The term's accessible name, when its label is math (which gives a button no name). */
  readonly name?: string;
  readonly children: ReactNode;
}) {
  const t = useT();
  const tipId = useId();
  const [state, send] = useReducer(termReducer, TERM_CLOSED);
  const open = isTermOpen(state);
  const box = useRef<HTMLSpanElement>(null);
  const tip = useRef<HTMLSpanElement>(null);

  // A pinned definition closes on a press anywhere else (a touch screen may not move focus).
  useEffect(() => {
    if (!state.pinned) return;
    const onDown = (event: PointerEvent) => {
      if (!box.current?.contains(event.target as Node)) send('outside');
    };
    document.addEventListener('pointerdown', onDown);
    return () => document.removeEventListener('pointerdown', onDown);
  }, [state.pinned]);

  // Kept inside the window: shifted left when it would stick out on the right, and put above
  // the term when there is no room below it.
  useLayoutEffect(() => {
    const el = tip.current;
    if (!open || !el) return;
    el.style.transform = '';
    el.style.maxHeight = '';
    delete el.dataset.above;
    const rect = el.getBoundingClientRect();
    const overflow = rect.right - (window.innerWidth - EDGE);
    if (overflow > 0) el.style.transform = `translateX(${-Math.min(overflow, rect.left - EDGE)}px)`;
    const term = box.current?.getBoundingClientRect();
    if (!term) return;
    const { top, bottom } = visibleBand(el);
    const roomBelow = bottom - term.bottom;
    const roomAbove = term.top - top;
    const above = rect.height + EDGE > roomBelow && roomAbove > roomBelow;
    if (above) el.dataset.above = 'true';
    // Where neither side has room (a short panel on a phone), the definition scrolls.
    const room = (above ? roomAbove : roomBelow) - 2 * EDGE;
    if (rect.height > room) el.style.maxHeight = `${Math.max(room, 64)}px`;
  }, [open]);

  return (
    <span
      ref={box}
      className="term"
      onPointerEnter={(e) => e.pointerType === 'mouse' && send('hoverIn')}
      onPointerLeave={(e) => e.pointerType === 'mouse' && send('hoverOut')}
    >
      <button
        type="button"
        className="term-trigger"
        aria-label={name}
        aria-describedby={tipId}
        aria-expanded={open}
        onClick={() => send('tap')}
        onFocus={() => send('focusIn')}
        onBlur={() => send('focusOut')}
        onKeyDown={(e) => {
          if (e.key === 'Escape' && open) {
            e.stopPropagation();
            send('escape');
          }
        }}
      >
        {children}
      </button>
      <span ref={tip} id={tipId} role="tooltip" className="term-popover" hidden={!open}>
        <InlineProse pieces={parseInline(t(`glossary.${id}`))} />
      </span>
    </span>
  );
}
