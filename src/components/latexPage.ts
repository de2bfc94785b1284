/** The page as the LaTeX export takes it: the current chapter, language, frame and formulas. */
import { type MessageKey, translate } from '../i18n';
import { offeredFrames } from '../state/chapters';
import { useStore } from '../state/store';
import { currentLink } from '../state/sync';
import { collectLatexBlocks } from './latexCollect';
import type { LatexPage } from './latexExport';

const FRAME_NAMES = {
  world: 'latex.frame.world',
  q: 'latex.frame.q',
  p: 'latex.frame.p',
} as const satisfies Record<string, MessageKey>;

/** The current page for latexExport; null when it shows no display formula. */
export function currentLatexPage(): LatexPage | null {
  const main = document.querySelector('main');
  const blocks = main ? collectLatexBlocks(main) : [];
  if (!blocks.some((b) => b.kind === 'formula')) return null;
  const { lang, chapter, frame, order, product, sense } = useStore.getState();
  const hasFrames = offeredFrames(chapter).length > 0;
  const frameNote = hasFrames
    ? translate(lang, 'latex.frameNote', { frame: translate(lang, FRAME_NAMES[frame]) })
    : translate(lang, 'latex.noFrameNote');
  // Conventions other than the default are said, as the page's header says them.
  const conventions =
    order !== 'wxyz' || product !== 'hamilton' || sense !== 'active'
      ? ` ${translate(lang, 'conv.summary', {
          order: translate(lang, `conv.order.short.${order}`),
          product: translate(lang, `conv.product.short.${product}`),
          sense: translate(lang, `conv.sense.short.${sense}`),
        })}.`
      : '';
  return {
    lang,
    title: translate(lang, `chapter.${chapter}.title` as MessageKey),
    frameNote: `${frameNote}${conventions}`,
    link: currentLink(),
    blocks,
  };
}
