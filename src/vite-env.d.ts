/// <reference types="vite/client" />

interface ImportMetaEnv {
  /** '1' in the e2e and bench builds: the page then offers window.__qgDebug (scene/DebugHook). */
  readonly VITE_QG_DEBUG?: string;
}
