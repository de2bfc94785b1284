import { useEffect } from 'react';
import { chapterById } from './chapters/registry';
import { ChapterNav } from './components/ChapterNav';
import { ErrorBoundary } from './components/ErrorBoundary';
import { LanguageSwitch } from './components/LanguageSwitch';
import { UrlNotice } from './components/UrlNotice';
import { useT } from './components/useT';
import { SceneCanvas } from './scene/SceneCanvas';
import { useStore } from './state/store';

/**
 * The page: header with chapters and language, the figure, and the chapter's panel. The one
 * WebGL canvas stays mounted across chapters (a new context per chapter would leak); a 2D
 * chapter only hides it.
 */
export function App() {
  const t = useT();
  const chapter = chapterById(useStore((s) => s.chapter));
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

  return (
    <div className="app">
      <header className="app-header">
        <div className="brand">
          <h1>{t('app.title')}</h1>
          <p className="tagline">{t('app.tagline')}</p>
        </div>
        <LanguageSwitch />
        <ChapterNav />
      </header>
      <UrlNotice />
      <main className="chapter" data-chapter={chapter.id}>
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
        <aside className="panel">
          <ErrorBoundary key={chapter.id} fallback={chapterFailed}>
            <h2 id="chapter-title">
              {t(chapter.title)} <span className="cite">{t(chapter.cite)}</span>
            </h2>
            <section aria-label={t('app.controls')} className="controls">
              <Controls />
            </section>
            <section aria-label={t('app.readouts')} className="readout-section">
              <Readouts />
            </section>
            <section aria-label={t('app.explanation')}>
              <Text />
            </section>
          </ErrorBoundary>
        </aside>
      </main>
    </div>
  );
}
