import { useCallback, useEffect, useRef, useState } from 'react';
import { chapterById } from './chapters/registry';
import { ChapterNav } from './components/ChapterNav';
import { ErrorBoundary } from './components/ErrorBoundary';
import { LanguageSwitch } from './components/LanguageSwitch';
import { PresenterBar } from './components/PresenterBar';
import { ShareMenu } from './components/ShareMenu';
import { ShortcutOverlay } from './components/ShortcutOverlay';
import { UrlNotice } from './components/UrlNotice';
import { useShortcuts } from './components/useShortcuts';
import { useT } from './components/useT';
import { SceneCanvas } from './scene/SceneCanvas';
import { usePresenter } from './state/presenter';
import { useStore } from './state/store';

/**
 * The page: header with chapters and language, the figure, and the chapter's panel. The one
 * WebGL canvas stays mounted across chapters (a new context per chapter would leak); a 2D
 * chapter only hides it. Embedded, only the figure and (optionally) its controls are shown.
 */
export function App() {
  const t = useT();
  const chapter = chapterById(useStore((s) => s.chapter));
  const embed = useStore((s) => s.embed);
  const embedControls = useStore((s) => s.embedControls);
  const locked = useStore((s) => s.locked);
  const presenting = usePresenter((s) => s.active);
  const [sheetOpen, setSheetOpen] = useState(false);
  const help = useRef<HTMLDialogElement>(null);
  const openHelp = useCallback(() => help.current?.showModal(), []);
  useShortcuts(openHelp, chapter.mainAngle ?? 'phi');
  const { Scene, Figure, Controls, Readouts, Text } = chapter;

  const chapterFailed = (error: Error, retry: () => void) => (
    <div className="chapter-error" role="alert">
      <p>{t('app.chapterError', { message: error.message })}</p>
      <button type="button" onClick={retry}>
        {t('app.retry')}
      </button>
    </div>
  );

  // A chapter without a 3D scene is ready as soon as it has painted.
  useEffect(() => {
    if (Scene) return;
    const id = requestAnimationFrame(() => {
      document.documentElement.dataset.ready = 'true';
    });
    return () => cancelAnimationFrame(id);
  }, [Scene]);

  const showPanel = !embed || embedControls;
  const classes = ['app', embed && 'embed', presenting && 'presenter', sheetOpen && 'sheet-open'];

  return (
    <div className={classes.filter(Boolean).join(' ')}>
      {!embed && (
        <header className="app-header">
          <div className="brand">
            <h1>{t('app.title')}</h1>
            <p className="tagline">{t('app.tagline')}</p>
          </div>
          <div className="header-tools">
            <ShareMenu />
            <button type="button" className="help-button" onClick={openHelp} aria-keyshortcuts="?">
              <span aria-hidden="true">?</span>
              <span className="visually-hidden">{t('keys.title')}</span>
            </button>
            <LanguageSwitch />
          </div>
          <ChapterNav />
        </header>
      )}
      {embed && <h1 className="visually-hidden">{t(chapter.title)}</h1>}
      <UrlNotice />
      <PresenterBar />
      <main className={showPanel ? 'chapter' : 'chapter figure-only'} data-chapter={chapter.id}>
        <section
          className={Figure && Scene ? 'figure split' : 'figure'}
          aria-labelledby="chapter-title"
        >
          <div className="scene-slot" hidden={!Scene}>
            <SceneCanvas
              label={t(chapter.sceneAlt)}
              fallback={<p className="no-webgl">{t('app.noWebgl')}</p>}
            >
              <ErrorBoundary key={chapter.id} fallback={() => null}>
                {Scene && <Scene />}
              </ErrorBoundary>
            </SceneCanvas>
          </div>
          {Figure && (
            <div className="figure-slot">
              <ErrorBoundary key={chapter.id} fallback={chapterFailed}>
                <Figure />
              </ErrorBoundary>
            </div>
          )}
        </section>
        {showPanel && (
          <aside className="panel" aria-label={t('app.panel')}>
            <button
              type="button"
              className="sheet-handle"
              aria-expanded={sheetOpen}
              onClick={() => setSheetOpen(!sheetOpen)}
            >
              {sheetOpen ? t('app.hideControls') : t('app.showControls')}
            </button>
            <ErrorBoundary key={chapter.id} fallback={chapterFailed}>
              <h2 id="chapter-title">
                {t(chapter.title)} <span className="cite">{t(chapter.cite)}</span>
              </h2>
              <fieldset className="controls" disabled={locked} aria-label={t('app.controls')}>
                {locked && <p className="hint">{t('app.locked')}</p>}
                <Controls />
              </fieldset>
              <section aria-label={t('app.readouts')} className="readout-section">
                <Readouts />
              </section>
              {!embed && (
                <section aria-label={t('app.explanation')}>
                  <Text />
                </section>
              )}
            </ErrorBoundary>
          </aside>
        )}
      </main>
      <ShortcutOverlay dialog={help} />
    </div>
  );
}
