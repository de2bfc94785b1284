/**
 * "Download as one file": the build's one-file copy of the site (build/singleFile.ts), with the
 * current state written into it, saved as a file that works opened from disk with no network.
 */
import { WRITTEN_LINK_META } from '../state/sync';

/** Where the one-file copy lies, relative to the app's own base (it works from any sub-path). */
export const SINGLE_FILE_PATH = 'quaternion-geometry.html';

/** `text` safe inside a double-quoted HTML attribute. */
function attribute(text: string): string {
  return text
    .replaceAll('&', '&amp;')
    .replaceAll('"', '&quot;')
    .replaceAll('<', '&lt;')
    .replaceAll('>', '&gt;');
}

/**
 * The one-file copy `html` set to open on the link `query` (without "?"): a meta tag the app
 * reads when its address has no query, written first in <head>, in place of one written before.
 */
export function withWrittenLink(html: string, query: string): string {
  const meta = `<meta name="${WRITTEN_LINK_META}" content="${attribute(query)}" />`;
  const old = new RegExp(`<meta name="${WRITTEN_LINK_META}" content="[^"]*" />`);
  if (old.test(html)) return html.replace(old, meta);
  return html.replace(/<head>/i, (head) => `${head}\n    ${meta}`);
}

/** The saved file's name: the chapter's, or the lecture's when the state holds one. */
export function singleFileName(chapter: string, lecture: boolean): string {
  return lecture ? `quaternion-${chapter}-lecture.html` : `quaternion-${chapter}.html`;
}

/**
 * Fetches the one-file copy from the app's base, writes `query` into it and saves it as `name`.
 * False when the copy cannot be fetched (a build without it, or this page is itself the copy).
 */
export async function downloadSingleFile(query: string, name: string): Promise<boolean> {
  let html: string;
  try {
    const response = await fetch(`${import.meta.env.BASE_URL}${SINGLE_FILE_PATH}`);
    if (!response.ok) return false;
    html = await response.text();
  } catch {
    return false;
  }
  if (!html.includes('<head>')) return false;
  const blob = new Blob([withWrittenLink(html, query)], { type: 'text/html' });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  // Not at once: the download reads the blob after the click returns.
  window.setTimeout(() => URL.revokeObjectURL(url), 60_000);
  return true;
}
