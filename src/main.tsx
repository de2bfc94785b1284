// The page's own styles first, in cascade order; each component's file comes after them.
import './styles/base.css';
import './styles/controls.css';
import './styles/panel.css';
import './styles/layout.css';
import './styles/presenter.css';
import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './App';
import { registry } from './chapters/registry';
import { loadLanguage } from './i18n';
import { registerOffline } from './offline';
import { installDebugHook } from './scene/debugHook';
import { webglAvailable } from './scene/webglSupport';
import { startHostApi } from './state/hostApi';
import { openLecture } from './state/presenter';
import { usePageStatus } from './state/status';
import { useStore } from './state/store';
import { startUrlSync } from './state/sync';

// Test and bench builds only (VITE_QG_DEBUG=1): a production build drops this and the module.
if (import.meta.env.VITE_QG_DEBUG === '1') installDebugHook();
startUrlSync();
openLecture();
startHostApi();
// The page's own texts in its language, asked before the chapter's: the page is drawn once they
// have come, and the chapter's panel when its own have (useChapter).
const language = loadLanguage(useStore.getState().lang);
// The linked chapter's code starts loading now, while React sets the page up, rather than
// after its first render. A failure is said by the chapter's own slot (useChapter).
const { chapter, welcome, embed } = useStore.getState();
registry.load(chapter).catch(() => {});
// So do its 3D scene and the canvas's (three.js and react-three-fiber), which every chapter's
// page mounts; the welcome page has none. App.tsx loads them again, and reports a failure, when
// it renders.
if (!(welcome && !embed) && webglAvailable()) {
  registry.loadScene(chapter).catch(() => {});
  import('./scene/SceneCanvas').catch(() => {});
}
registerOffline(() => usePageStatus.setState({ updateReady: true }));

const root = document.getElementById('root');
if (!root) throw new Error('index.html has no #root element');
const render = () =>
  createRoot(root).render(
    <StrictMode>
      <App />
    </StrictMode>,
  );
// The page's first language is drawn with its own texts, not English first. If they cannot be
// loaded, the page still starts: every text falls back to English.
language.then(render, render);
