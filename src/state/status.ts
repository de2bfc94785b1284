/** Facts about the page itself (not choices, not in the link): a new version, the WebGL context. */
import { create } from 'zustand';

interface PageStatus {
  /** A new version of the site has taken over; a reload shows it. */
  readonly updateReady: boolean;
  /** The WebGL context was lost and has not come back yet. */
  readonly contextLost: boolean;
}

export const usePageStatus = create<PageStatus>()(() => ({
  updateReady: false,
  contextLost: false,
}));
