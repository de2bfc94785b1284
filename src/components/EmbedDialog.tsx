import { useEffect, useId, useRef, useState } from 'react';
import { LANGS, type Lang } from '../i18n';
import { useLiveState } from '../state/live';
import { stateLink } from '../state/presenter';
import { choicesOf, THEME_IDS, type ThemeId } from '../state/store';
import { copyText } from './clipboard';
import {
  EMBED_SCALES,
  EMBED_SIZES,
  type EmbedSize,
  embedParams,
  iframeSnippet,
  sizeAspect,
  sizeFromKey,
  sizeKey,
} from './embedSnippet';
import { useT } from './useT';
import './EmbedDialog.css';

/** The page's address without its query: where an embedded copy is loaded from. */
function pageAddress(): string {
  return `${window.location.origin}${window.location.pathname}`;
}

interface EmbedDialogProps {
  readonly dialog: React.RefObject<HTMLDialogElement | null>;
  /** True from showModal() until the dialog's close event. */
  readonly open: boolean;
  readonly onClose: () => void;
}

/** How long the options must rest before the preview reloads: each load starts a whole copy. */
const PREVIEW_DELAY_MS = 600;

/** `value`, once it has not changed for `delay` ms. */
function useSettled<T>(value: T, delay: number): T {
  const [settled, setSettled] = useState(value);
  useEffect(() => {
    const timer = window.setTimeout(() => setSettled(value), delay);
    return () => window.clearTimeout(timer);
  }, [value, delay]);
  return settled;
}

/**
 * The embed as it will look: the iframe at its real size (a fixed size, or 960 px wide for a
 * responsive one), scaled down to the dialog's width, so that what fits there fits in the slide.
 */
function EmbedPreview({ src, size, title }: { src: string; size: EmbedSize; title: string }) {
  const box = useRef<HTMLDivElement>(null);
  const [scale, setScale] = useState(0.5);
  const width = size.kind === 'fixed' ? size.width : 960;
  const height = Math.round(width / sizeAspect(size));
  useEffect(() => {
    const el = box.current;
    if (!el) return;
    const fitToBox = () => setScale(el.clientWidth / width);
    fitToBox();
    const observer = new ResizeObserver(fitToBox);
    observer.observe(el);
    return () => observer.disconnect();
  }, [width]);
  return (
    <div ref={box} className="embed-preview" style={{ aspectRatio: `${width} / ${height}` }}>
      <iframe
        src={src}
        title={title}
        width={width}
        height={height}
        tabIndex={-1}
        style={{ transform: `scale(${scale})` }}
      />
    </div>
  );
}

/**
 * Builds an <iframe> snippet for the current chapter and state, with options: controls shown or
 * hidden, parameters locked, language, autoplay, the theme, a transparent background, the
 * projection scale, and the size (responsive or fixed), with a live
 * preview of the embed. A native <dialog>: focus is trapped and
 * Escape closes it. Its content follows the whole state, so it is rendered only while the
 * dialog is open: closed, it must not re-render with every change of the state.
 */
export function EmbedDialog({ dialog, open, onClose }: EmbedDialogProps) {
  const t = useT();
  const id = useId();
  return (
    <dialog ref={dialog} className="embed-dialog" aria-labelledby={`${id}-title`} onClose={onClose}>
      <h2 id={`${id}-title`}>{t('share.embedTitle')}</h2>
      {open && <EmbedOptions id={id} close={() => dialog.current?.close()} />}
    </dialog>
  );
}

function EmbedOptions({ id, close }: { readonly id: string; readonly close: () => void }) {
  const t = useT();
  const state = useLiveState();
  const [controls, setControls] = useState(true);
  const [lock, setLock] = useState(false);
  const [autoplay, setAutoplay] = useState(false);
  const [lang, setLang] = useState<Lang>(state.lang);
  const [theme, setTheme] = useState<ThemeId>(state.theme);
  const [transparent, setTransparent] = useState(false);
  const [scale, setScale] = useState(1);
  const [size, setSize] = useState<EmbedSize>(EMBED_SIZES[0] as EmbedSize);
  const [copied, setCopied] = useState(false);
  const area = useRef<HTMLTextAreaElement>(null);

  const c = choicesOf(state);
  const query = stateLink({
    ...c,
    lang,
    playing: { phi: autoplay || c.playing.phi, theta: c.playing.theta },
  });
  const extra = embedParams({
    controls,
    lock,
    theme,
    transparent,
    scale,
    sequence: c.sequence,
  });
  const src = `${pageAddress()}?${query}${extra}`;
  const snippet = iframeSnippet(src, t('app.title'), size);
  const previewSrc = useSettled(src, PREVIEW_DELAY_MS);

  return (
    <>
      <label className="toggle">
        <input
          type="checkbox"
          checked={controls}
          onChange={(e) => setControls(e.currentTarget.checked)}
        />
        {t('share.embedControls')}
      </label>
      <label className="toggle">
        <input type="checkbox" checked={lock} onChange={(e) => setLock(e.currentTarget.checked)} />
        {t('share.embedLock')}
      </label>
      <label className="toggle">
        <input
          type="checkbox"
          checked={autoplay}
          onChange={(e) => setAutoplay(e.currentTarget.checked)}
        />
        {t('share.embedAutoplay')}
      </label>
      <label className="toggle">
        {t('app.language')}
        <select value={lang} onChange={(e) => setLang(e.currentTarget.value as Lang)}>
          {LANGS.map((code) => (
            <option key={code} value={code}>
              {code === 'en' ? 'English' : 'Русский'}
            </option>
          ))}
        </select>
      </label>
      <label className="toggle">
        {t('share.embedTheme')}
        <select value={theme} onChange={(e) => setTheme(e.currentTarget.value as ThemeId)}>
          {THEME_IDS.map((id) => (
            <option key={id} value={id}>
              {t(`theme.${id}`)}
            </option>
          ))}
        </select>
      </label>
      <label className="toggle">
        <input
          type="checkbox"
          checked={transparent}
          onChange={(e) => setTransparent(e.currentTarget.checked)}
        />
        {t('share.embedTransparent')}
      </label>
      <label className="toggle">
        {t('share.embedScale')}
        <select value={scale} onChange={(e) => setScale(Number(e.currentTarget.value))}>
          {EMBED_SCALES.map((option) => (
            <option key={option} value={option}>
              {`${String(option).replace('.', state.lang === 'ru' ? ',' : '.')}×`}
            </option>
          ))}
        </select>
      </label>
      <label className="toggle">
        {t('share.embedSize')}
        <select value={sizeKey(size)} onChange={(e) => setSize(sizeFromKey(e.currentTarget.value))}>
          {EMBED_SIZES.map((option) => (
            <option key={sizeKey(option)} value={sizeKey(option)}>
              {option.kind === 'responsive'
                ? t('share.embedResponsive', { ratio: option.ratio.replace('/', ':') })
                : `${option.width} × ${option.height}`}
            </option>
          ))}
        </select>
      </label>
      <p className="control-label">{t('share.embedPreview')}</p>
      <EmbedPreview src={previewSrc} size={size} title={t('share.embedPreview')} />
      <label htmlFor={`${id}-snippet`} className="control-label">
        {t('share.embedSnippet')}
      </label>
      <textarea
        id={`${id}-snippet`}
        ref={area}
        readOnly
        rows={5}
        value={snippet}
        className="snippet"
      />
      <div className="button-row">
        <button
          type="button"
          onClick={async () => {
            setCopied(await copyText(snippet, area.current));
          }}
        >
          {copied ? t('share.copied') : t('share.copySnippet')}
        </button>
        <button type="button" onClick={close}>
          {t('share.close')}
        </button>
      </div>
    </>
  );
}
