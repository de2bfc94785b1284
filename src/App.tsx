import { chapterById } from './chapters/registry';
import { ChapterNav } from './components/ChapterNav';
import { ErrorBoundary } from './components/ErrorBoundary';
import { LanguageSwitch } from './components/LanguageSwitch';
import { UrlNotice } from './components/UrlNotice';
import { useT } from './components/useT';
import { SceneCanvas } from './scene/SceneCanvas';
import { resetChoices, useStore } from './state/store';

/** The page: header with chapters and language, the figure, and the chapter's panel. */
export function App() {
  const t = useT();
  const chapter = chapterById(useStore((s) => s.chapter));
  const { Scene, Controls, Readouts, Text } = chapter;
  const chapterFailed = (error: Error, retry: () => void) => (
    <div className="chapter-error" role="alert">
      <p>{t('app.chapterError', { message: error.message })}</p>
      <button type="button" onClick={retry}>
        {t('app.retry')}
      </button>
    </div>
  );
  return (
    <div className="app">
      <header className="app-header">
        <div className="brand">
          <h1>{t('app.title')}</h1>
          <p className="tagline">{t('app.tagline')}</p>
        </div>
        <ChapterNav />
        <LanguageSwitch />
      </header>
      <UrlNotice />
      <main className="chapter" key={chapter.id}>
        <ErrorBoundary fallback={chapterFailed}>
          <section className="figure" aria-labelledby="chapter-title">
            <SceneCanvas
              label={t(chapter.sceneAlt)}
              fallback={<p className="no-webgl">{t('app.noWebgl')}</p>}
            >
              <Scene />
            </SceneCanvas>
          </section>
          <aside className="panel">
            <h2 id="chapter-title">
              {t(chapter.title)} <span className="cite">{t(chapter.cite)}</span>
            </h2>
            <section aria-label={t('app.controls')} className="controls">
              <Controls />
              <button type="button" onClick={resetChoices}>
                {t('control.reset')}
              </button>
            </section>
            <section aria-label={t('app.readouts')}>
              <Readouts />
            </section>
            <section aria-label={t('app.explanation')}>
              <Text />
            </section>
          </aside>
        </ErrorBoundary>
      </main>
    </div>
  );
}
