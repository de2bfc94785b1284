import { useRef, useState } from 'react';
import type { MessageKey } from '../i18n';
import type { ChapterId } from '../state/chapters';
import { addCurrentToSequence, clearSequence, setPresenting } from '../state/presenter';
import { useStore } from '../state/store';
import { currentLink, flushLink } from '../state/sync';
import { MAX_LECTURE_STATES, MAX_SEQUENCE_LENGTH } from '../state/url';
import { copyText } from './clipboard';
import { EmbedDialog } from './EmbedDialog';
import { ExportDialog } from './ExportDialog';
import { LectureDialog } from './LectureDialog';
import { latexExport } from './latexExport';
import { currentLatexPage } from './latexPage';
import { downloadSingleFile, singleFileName } from './singleFile';
import { useT } from './useT';
import './ShareMenu.css';

function download(url: string, name: string): void {
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
}

/**
 * Copy link, embed, export (a picture, one self-contained file, LaTeX to copy or as an article or
 * beamer .tex), and the lecture: add a state, edit the
 * lecture in its builder, presenter mode. `titleOf` names a chapter (for the lecture's steps).
 */
export function ShareMenu({ titleOf }: { readonly titleOf: (id: ChapterId) => MessageKey }) {
  const t = useT();
  const dialog = useRef<HTMLDialogElement>(null);
  const lectureDialog = useRef<HTMLDialogElement>(null);
  const menu = useRef<HTMLDetailsElement>(null);
  const chapter = useStore((s) => s.chapter);
  const steps = useStore((s) => s.sequence.length);
  // A key, not a text: the message follows a switch of language while it is shown.
  const [status, setStatus] = useState<MessageKey | null>(null);
  const [embedOpen, setEmbedOpen] = useState(false);
  const [lectureOpen, setLectureOpen] = useState(false);
  const exportDialog = useRef<HTMLDialogElement>(null);
  const [exportOpen, setExportOpen] = useState(false);

  const openEmbed = () => {
    // The snippet and the address bar then start from the same state.
    flushLink();
    // The menu would stay open behind the dialog, and over the page after it.
    if (menu.current) menu.current.open = false;
    lectureDialog.current?.close();
    setEmbedOpen(true);
    dialog.current?.showModal();
  };

  const openExport = () => {
    if (menu.current) menu.current.open = false;
    setExportOpen(true);
    exportDialog.current?.showModal();
  };

  const say = (key: MessageKey) => {
    setStatus(key);
    window.setTimeout(() => setStatus(null), 2500);
  };

  return (
    <div className="share-menu">
      <details ref={menu}>
        <summary className="menu-summary">{t('share.menu')}</summary>
        <div className="share-items">
          <button
            type="button"
            onClick={async () =>
              say((await copyText(currentLink())) ? 'share.linkCopied' : 'share.copyFailed')
            }
          >
            {t('share.copyLink')}
          </button>
          <button type="button" onClick={openEmbed}>
            {t('share.embed')}
          </button>
          <button type="button" onClick={openExport}>
            {t('export.open')}
          </button>
          <button
            type="button"
            onClick={async () => {
              flushLink();
              const query = window.location.search.replace(/^\?/, '');
              const name = singleFileName(chapter, steps > 0);
              if (!(await downloadSingleFile(query, name))) say('export.singleFileFailed');
            }}
          >
            {t('export.singleFile')}
          </button>
          <button
            type="button"
            onClick={async () => {
              const page = currentLatexPage();
              if (!page) say('share.latexNone');
              else
                say(
                  (await copyText(latexExport(page, 'body')))
                    ? 'share.latexCopied'
                    : 'share.copyFailed',
                );
            }}
          >
            {t('share.latex')}
          </button>
          {(['article', 'beamer'] as const).map((shape) => (
            <button
              key={shape}
              type="button"
              onClick={() => {
                const page = currentLatexPage();
                if (!page) return say('share.latexNone');
                const file = new Blob([latexExport(page, shape)], { type: 'application/x-tex' });
                const url = URL.createObjectURL(file);
                download(url, `quaternion-${chapter}-${shape}.tex`);
                window.setTimeout(() => URL.revokeObjectURL(url), 0);
              }}
            >
              {t(shape === 'article' ? 'share.latexArticle' : 'share.latexBeamer')}
            </button>
          ))}
          <button
            type="button"
            onClick={() => {
              if (!addCurrentToSequence()) say('lecture.tooLong');
            }}
            disabled={steps >= MAX_LECTURE_STATES}
          >
            {steps >= MAX_LECTURE_STATES
              ? t('share.lectureFull', { max: MAX_LECTURE_STATES })
              : t('share.addStep', { count: steps })}
          </button>
          <button
            type="button"
            onClick={() => {
              if (menu.current) menu.current.open = false;
              setLectureOpen(true);
              lectureDialog.current?.showModal();
            }}
          >
            {t('share.editLecture')}
          </button>
          {steps > 0 && (
            <button type="button" onClick={clearSequence}>
              {t('share.clearSteps')}
            </button>
          )}
          <button type="button" onClick={() => setPresenting(true)}>
            {t('share.present')}
          </button>
        </div>
      </details>
      <span className="share-status" role="status">
        {status && t(status, { max: MAX_SEQUENCE_LENGTH })}
      </span>
      <EmbedDialog dialog={dialog} open={embedOpen} onClose={() => setEmbedOpen(false)} />
      <ExportDialog dialog={exportDialog} open={exportOpen} onClose={() => setExportOpen(false)} />
      <LectureDialog
        dialog={lectureDialog}
        open={lectureOpen}
        onClose={() => setLectureOpen(false)}
        onEmbed={openEmbed}
        titleOf={titleOf}
      />
    </div>
  );
}
