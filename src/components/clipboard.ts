/**
 * Copies text: the async Clipboard API where it is allowed, else selecting the given field and
 * the old execCommand (iframes and plain http often refuse the first). Resolves to success.
 */
export async function copyText(
  text: string,
  fallbackField?: HTMLTextAreaElement | HTMLInputElement | null,
): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    if (!fallbackField) return false;
    fallbackField.select();
    return document.execCommand?.('copy') ?? false;
  }
}
