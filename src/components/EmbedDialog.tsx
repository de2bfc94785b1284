import { useId, useRef, useState } from 'react';
import { LANGS, type Lang } from '../i18n';
import { useLiveState } from '../state/live';
import { stateLink } from '../state/presenter';
import { choicesOf } from '../state/store';
import { copyText } from './clipboard';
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

/**
 * Builds an <iframe> snippet for the current chapter and state, with options: controls shown or
 * hidden, parameters locked, language, autoplay. A native <dialog>: focus is trapped and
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
  const [copied, setCopied] = useState(false);
  const area = useRef<HTMLTextAreaElement>(null);

  const c = choicesOf(state);
  const query = stateLink({
    ...c,
    lang,
    playing: { phi: autoplay || c.playing.phi, theta: c.playing.theta },
  });
  const extra = `&embed=1${controls ? '' : '&controls=0'}${lock ? '&lock=1' : ''}${c.sequence.length ? `&seq=${encodeURIComponent(c.sequence.join('|'))}` : ''}`;
  const src = `${pageAddress()}?${query}${extra}`;
  const snippet = `<iframe src="${src.replace(/&/g, '&amp;')}" width="800" height="500" style="border:0" title="${t('app.title')}" loading="lazy" allow="fullscreen"></iframe>`;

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
