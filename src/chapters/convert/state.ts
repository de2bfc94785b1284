/**
 * The converter's own choices: the text pasted last that was read as a rotation, and, for four
 * bare numbers whose order cannot be told, which order to read them in. Both go in the link.
 */
import { type ComponentOrder, parseRotation } from '../../quaternion';
import { bad, mapReading, ok, readChoice } from '../../state/params';
import { defineSlice } from '../../state/slices';

export const ORDER_CHOICES = ['auto', 'wxyz', 'xyzw'] as const;
export type OrderChoice = (typeof ORDER_CHOICES)[number];

export interface ConvertSlice {
  /** The text as pasted; always one that parseRotation reads (a refused one is never kept). */
  readonly text: string;
  /** For a quaternion: the parser's reading ('auto') or the order the reader chose. */
  readonly order: OrderChoice;
}

/** The issue's own example: three.js's constructor, x, y, z first and w last. */
export const DEFAULT_TEXT = 'new THREE.Quaternion(0.1, 0.2, 0.3, 0.927)';
/** The longest text kept (and written to the link): a 3×3 matrix with 17 digits fits. */
export const MAX_TEXT = 400;

export const convertState = defineSlice<ConvertSlice>('convert', {
  defaults: { text: DEFAULT_TEXT, order: 'auto' },
  clamp: (s) => ({
    text:
      typeof s.text === 'string' && s.text.length <= MAX_TEXT && parseRotation(s.text).ok
        ? s.text
        : DEFAULT_TEXT,
    order: (ORDER_CHOICES as readonly string[]).includes(s.order) ? s.order : 'auto',
  }),
  params: [
    {
      name: 'paste',
      read: (raw) => {
        if (raw.length > MAX_TEXT) return bad('url.tooLong');
        return parseRotation(raw).ok ? ok({ text: raw }) : bad('url.notRotation');
      },
      write: (s) => (s.text === DEFAULT_TEXT ? undefined : s.text),
    },
    {
      name: 'porder',
      read: (raw) => mapReading(readChoice(ORDER_CHOICES, raw), (order) => ({ order })),
      write: (s) => (s.order === 'auto' ? undefined : s.order),
    },
  ],
});

export function useConvert<T>(select: (s: ConvertSlice) => T): T {
  return convertState.use(select);
}

/** Keeps a text that has been read as a rotation; a new text reads in its own order again. */
export function setPastedText(text: string): void {
  convertState.patch({ text, order: 'auto' });
}

export function setOrder(order: OrderChoice): void {
  convertState.patch({ order });
}

/** The order a quaternion's four numbers are read in, given the choice. */
export function readingOrder(choice: OrderChoice, parsed: ComponentOrder): ComponentOrder {
  return choice === 'auto' ? parsed : choice;
}
