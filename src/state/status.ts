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
  /**
   * A choice the page remembers across visits (the language) could not be stored: storage is
   * blocked (a sandboxed or third-party frame, private mode) or full. Said once, until dismissed.
   */
  readonly storageBlocked: 'no' | 'say' | 'said';
  /** How many lazily loaded parts failed to load and are being tried again (retry.ts). */
  readonly retrying: number;
  /** How many of those have failed RELOAD_OFFERED_AFTER times in a row: a reload is offered. */
  readonly stuck: number;
}

export const usePageStatus = create<PageStatus>()(() => ({
  updateReady: false,
  contextLost: false,
  storageBlocked: 'no',
  retrying: 0,
  stuck: 0,
}));

/** A remembered choice could not be stored: say so, unless it was said already. */
export function noteStorageBlocked(): void {
  if (usePageStatus.getState().storageBlocked === 'no')
    usePageStatus.setState({ storageBlocked: 'say' });
}
