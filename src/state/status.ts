/**
 * Facts about the page itself (not choices, not in the link): a new version, the WebGL context,
 * parts of the page that could not be loaded.
 */
import { create } from 'zustand';

interface PageStatus {
  /** A new version of the site has taken over; a reload shows it. */
  readonly updateReady: boolean;
  /** The WebGL context was lost and has not come back yet. */
  readonly contextLost: boolean;
  /** How many lazily loaded parts failed to load and are being tried again (retry.ts). */
  readonly retrying: number;
}

export const usePageStatus = create<PageStatus>()(() => ({
  updateReady: false,
  contextLost: false,
  retrying: 0,
}));
