import {
  type ComponentType,
  lazy,
  Suspense,
  useCallback,
  useEffect,
  useLayoutEffect,
  useRef,
  useState,
} from 'react';
import { registry } from './chapters/registry';
import { useChapter } from './chapters/useChapter';
import { ChapterNav } from './components/ChapterNav';
import { ChapterPager } from './components/ChapterPager';
import { ConventionNote } from './components/ConventionNote';
import { ConventionsMenu } from './components/ConventionsMenu';
import { EmbedOverlay } from './components/EmbedOverlay';
import { ErrorBoundary } from './components/ErrorBoundary';
import { FlatPlayer } from './components/FlatPlayer';
import type { FlatSceneSpec } from './components/flatPicture';
import { LanguageSwitch } from './components/LanguageSwitch';
import { PaletteSwitch } from './components/PaletteSwitch';
import { PresenterBar } from './components/PresenterBar';
import { ShareMenu } from './components/ShareMenu';
import { MainAngleBar, SheetBar } from './components/SheetBar';
import { ShortcutOverlay } from './components/ShortcutOverlay';
import { StaticFigure } from './components/StaticFigure';
import { StatusNotice } from './components/StatusNotice';
import { ThemeSwitch } from './components/ThemeSwitch';
import { UrlNotice } from './components/UrlNotice';
import { useHoldOffscreen } from './components/useHoldOffscreen';
import { usePhoneLayout } from './components/usePhoneLayout';
import { useShortcuts } from './components/useShortcuts';
import { useT } from './components/useT';
import { Welcome } from './components/Welcome';
import { paletteProperties } from './scene/palette';
import { webglAvailable } from './scene/webglSupport';
import type { ChapterId } from './state/chapters';
import { usePresenter } from './state/presenter';
import { loadRetrying } from './state/retry';
import { useStore } from './state/store';
import { useShownTheme } from './state/theme';

/**
 * Said in place of the 3D picture when WebGL cannot start; the panel still teaches. Shown by the
 * error boundary, the page is then ready. The same words are also the canvas element's content
 * (for a browser without canvas at all); React mounts that on every load, so there it must not
 * mark the page ready before the first frame is drawn.
 */
/** The 2+2 planes, for a browser without WebGL: loaded only when it is needed (and retried). */
const PlanesFigure = lazy(() =>
  loadRetrying(() => registry.loadPlanesFigure()).loaded.then((Figure) => ({
    default: Figure ?? (() => null),
  })),
);

/**
 * Starts loading a chapter's code (its scene too, where WebGL can start) before it is chosen; a
 * failure is said when it is shown.
 */
const preload = (id: ChapterId) => {
  registry.load(id).catch(() => {});
  if (webglAvailable()) registry.loadScene(id).catch(() => {});
};

/**
 * What the figure shows when WebGL cannot start: a message, the same picture drawn flat in
 * SVG, and the (w, z) and (x, y) planes (where the chapter has no 2D figure of its own). All of
 * it follows the controls. Inside <canvas> (its fallback content) it is only the message.
 */
function NoWebGL({
  markReady = true,
  chapter,
}: {
  readonly markReady?: boolean;
  readonly chapter?: {
    readonly flat: FlatSceneSpec | undefined;
    /** The chapter's own flat picture, which takes the place of `flat`'s arrows. */
    readonly FlatScene: ComponentType | undefined;
    readonly alt: string;
    readonly planes: boolean;
  };
}) {
  const t = useT();
  useEffect(() => {
    if (markReady) document.documentElement.dataset.ready = 'true';
  }, [markReady]);
  // An alert only where it applies: inside a working canvas (markReady false) the same words
  // are mere fallback content for a browser without canvas, and must not be announced.
  const message = (
    <p className="no-webgl" role={markReady ? 'alert' : undefined}>
      {t('app.noWebgl')}
    </p>
  );
  if (!chapter) return message;
  return (
    <div className="no-webgl-figure">
      {message}
      <FlatPlayer />
      {chapter.FlatScene ? (
        <chapter.FlatScene />
      ) : (
        chapter.flat && <StaticFigure spec={chapter.flat} alt={chapter.alt} />
      )}
      {chapter.planes && (
        <Suspense fallback={null}>
          <PlanesFigure />
        </Suspense>
      )}
    </div>
  );
}

/**
 * three.js and react-three-fiber are most of the code: they load beside the page, not before it.
 * A failed load is tried again until it comes (the page says so meanwhile, state/retry.ts).
 */
const SceneCanvas = lazy(() =>
  loadRetrying(() => import('./scene/SceneCanvas')).loaded.then((m) => ({
    default: m.SceneCanvas,
  })),
);

/**
 * The page: header with chapters and language, the figure, and the chapter's panel. The one
 * WebGL canvas stays mounted across chapters (a new context per chapter would leak); a 2D
 * chapter only hides it. Embedded, only the figure and (optionally) its controls are shown.
 */
export function App() {
  const t = useT();
  const chapterId = useStore((s) => s.chapter);
  // Asked before three.js is loaded: without WebGL it is never loaded, and logs nothing.
  const [webgl] = useState(webglAvailable);
  const { chapter, scene, error: loadError } = useChapter(registry, chapterId, webgl);
  const embed = useStore((s) => s.embed);
  const embedControls = useStore((s) => s.embedControls);
  const locked = useStore((s) => s.locked);
  const passive = useStore((s) => s.sense === 'passive');
  // The scene's text alternative says what it shows: a chapter that follows the passive sense
  // draws the frame turning.
  const sceneAlt = (c: NonNullable<typeof chapter>) =>
    passive && c.sceneAltPassive ? c.sceneAltPassive : c.sceneAlt;
  const presenting = usePresenter((s) => s.active);
  const palette = useStore((s) => s.palette);
  const theme = useShownTheme();
  // The chosen palette's colours in the theme shown, as the custom properties that DOM and SVG
  // read (palette.ts), and the theme itself for the page's styles (base.css); set before the
  // page is painted, so it never shows the other palette or theme first.
  useLayoutEffect(() => {
    const root = document.documentElement;
    for (const [name, value] of paletteProperties(palette, theme))
      root.style.setProperty(name, value);
    root.dataset.theme = theme;
  }, [palette, theme]);
  // An embed with bg=transparent lets its host's background through; scale= enlarges the type.
  const transparent = useStore((s) => s.embed && s.transparent);
  const scale = useStore((s) => s.scale);
  useLayoutEffect(() => {
    const root = document.documentElement;
    if (transparent) root.dataset.bg = 'transparent';
    else delete root.dataset.bg;
    root.style.setProperty('--qg-scale', String(scale));
  }, [transparent, scale]);
  // The welcome page stands in for the chapter's page, which (with the 3D canvas) is first
  // drawn when a chapter is opened, and is then kept, hidden, while the welcome is shown.
  const welcome = useStore((s) => s.welcome && !s.embed);
  const [chapterOpened, setChapterOpened] = useState(!welcome);
  if (!welcome && !chapterOpened) setChapterOpened(true);
  const [sheetOpen, setSheetOpen] = useState(false);
  const phone = usePhoneLayout();
  const help = useRef<HTMLDialogElement>(null);
  const openHelp = useCallback(() => help.current?.showModal(), []);
  useShortcuts(openHelp, chapter?.mainAngle ?? 'phi');
  useHoldOffscreen(embed);

  const chapterFailed = (error: Error, retry: () => void) => (
    <div className="chapter-error" role="alert">
      <p>{t('app.chapterError', { message: error.message })}</p>
      <button type="button" onClick={retry}>
        {t('app.retry')}
      </button>
    </div>
  );

  // The browser's tab and history say the chapter and the app, in the reader's language.
  const pageTitle = `${t(welcome ? 'welcome.name' : registry.title(chapterId))} — ${t('app.title')}`;
  useEffect(() => {
    document.title = pageTitle;
  }, [pageTitle]);

  const Scene = scene?.Scene;
  // Known from the manifest, before the scene's code has come: the page's layout waits for none.
  const hasScene = chapter?.scene !== undefined;
  const noWebgl = (
    <NoWebGL
      chapter={{
        flat: registry.flat(chapterId),
        FlatScene: chapter?.FlatScene,
        alt: chapter ? t(sceneAlt(chapter)) : t('app.loading'),
        planes: !chapter?.Figure,
      }}
    />
  );
  // A chapter without a 3D scene is ready as soon as it has painted.
  useEffect(() => {
    if (!chapter || hasScene) return;
    const id = requestAnimationFrame(() => {
      document.documentElement.dataset.ready = 'true';
    });
    return () => cancelAnimationFrame(id);
  }, [chapter, hasScene]);

  const showPanel = !embed || embedControls;
  // On a phone, beside the figure: the chapter's own compact control, or its main angle.
  const mainAngle = chapter?.mainAngle ?? 'phi';
  const playsMain = (chapter?.plays ?? ['phi', 'theta']).includes(mainAngle);
  const compact = chapter?.Compact ? (
    <chapter.Compact />
  ) : chapter && playsMain ? (
    <MainAngleBar angle={mainAngle} />
  ) : null;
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
            <ShareMenu titleOf={registry.title} />
            <button type="button" className="help-button" onClick={openHelp} aria-keyshortcuts="?">
              <span aria-hidden="true">?</span>
              <span className="visually-hidden">{t('help.title')}</span>
            </button>
            {/* A phone's header has no room left: there the panel holds the conventions. */}
            {!phone && <ConventionsMenu />}
            <PaletteSwitch />
            <ThemeSwitch />
            <LanguageSwitch />
          </div>
          <ChapterNav chapters={registry.list} preload={preload} />
        </header>
      )}
      {embed && <h1 className="visually-hidden">{t(registry.title(chapterId))}</h1>}
      <UrlNotice />
      <StatusNotice />
      <PresenterBar />
      {welcome && <Welcome chapters={registry.list} preload={preload} pathEnd={registry.pathEnd} />}
      <main
        className={showPanel ? 'chapter' : 'chapter figure-only'}
        data-chapter={chapterId}
        // The chosen chapter's code is still coming: the old one is shown until it has.
        aria-busy={chapter?.id !== chapterId || undefined}
        hidden={welcome}
      >
        <section
          className={chapter?.Figure && hasScene ? 'figure split' : 'figure'}
          aria-labelledby="chapter-title"
        >
          <div className="scene-slot" hidden={!hasScene}>
            {/* Without WebGL (asked first) the flat picture takes the canvas's place; a canvas
                that fails to start all the same throws, and this boundary keeps the page. */}
            {!webgl && noWebgl}
            <ErrorBoundary fallback={() => noWebgl}>
              {webgl && chapterOpened && (
                <Suspense fallback={<p className="hint scene-loading">{t('app.loading')}</p>}>
                  <SceneCanvas
                    label={chapter ? t(sceneAlt(chapter)) : t('app.loading')}
                    fallback={<NoWebGL markReady={false} />}
                    chapter={Scene ? chapter?.id : undefined}
                    framing={scene?.framing}
                  >
                    <ErrorBoundary key={chapter?.id} fallback={() => null}>
                      {Scene && <Scene />}
                    </ErrorBoundary>
                  </SceneCanvas>
                </Suspense>
              )}
            </ErrorBoundary>
          </div>
          {chapter?.Figure && (
            // It scrolls when its drawing is taller than its room: a keyboard must reach it too.
            // biome-ignore lint/a11y/noNoninteractiveTabindex: a scrolling region takes focus so that its arrow keys scroll it
            <section className="figure-slot" tabIndex={0} aria-label={t('app.figureSlot')}>
              <ErrorBoundary key={chapter.id} fallback={chapterFailed}>
                <chapter.Figure />
              </ErrorBoundary>
            </section>
          )}
          <EmbedOverlay mainAngle={chapter?.mainAngle ?? 'phi'} />
        </section>
        {showPanel && (
          <aside id="chapter-panel" className="panel" aria-label={t('app.panel')}>
            {phone && (
              <SheetBar
                open={sheetOpen}
                onToggle={() => setSheetOpen(!sheetOpen)}
                controls="chapter-panel"
              >
                {compact}
              </SheetBar>
            )}
            {loadError && (
              <div className="chapter-error" role="alert">
                <p>{t('app.loadError', { message: loadError.message })}</p>
              </div>
            )}
            {!chapter && !loadError && <p className="hint">{t('app.loading')}</p>}
            {chapter && (
              <ErrorBoundary key={chapter.id} fallback={chapterFailed}>
                <h2 id="chapter-title" tabIndex={-1}>
                  {t(registry.title(chapter.id))}{' '}
                  <span className="cite">{t(registry.cite(chapter.id))}</span>
                </h2>
                <fieldset className="controls" disabled={locked} aria-label={t('app.controls')}>
                  {locked && <p className="hint">{t('app.locked')}</p>}
                  <chapter.Controls />
                </fieldset>
                {phone && !embed && <ConventionsMenu inPanel />}
                <section aria-label={t('app.readouts')} className="readout-section">
                  <ConventionNote follows={chapter.follows} />
                  <chapter.Readouts />
                </section>
                {!embed && (
                  <>
                    <section aria-label={t('app.explanation')}>
                      <chapter.Text />
                    </section>
                    <ChapterPager
                      chapter={chapter.id}
                      {...registry.neighbours(chapter.id)}
                      recap={registry.pathEnd === chapter.id}
                      titleOf={registry.title}
                      preload={preload}
                    />
                  </>
                )}
              </ErrorBoundary>
            )}
          </aside>
        )}
      </main>
      <ShortcutOverlay dialog={help} />
    </div>
  );
}
