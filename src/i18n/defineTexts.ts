/**
 * Declares a chapter's texts: the English dictionary fixes the keys, and the Russian one must
 * have every one of them (a missing key does not compile).
 */
export function defineTexts<const E extends Readonly<Record<string, string>>>(
  en: E,
  ru: { readonly [K in keyof E]: string },
): { readonly en: E; readonly ru: { readonly [K in keyof E]: string } } {
  return { en, ru };
}
