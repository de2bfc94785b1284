import { renderToStaticMarkup } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { Prose } from '../../src/components/Prose';
import { translate } from '../../src/i18n';

describe('Prose', () => {
  const html = renderToStaticMarkup(<Prose text="the [[vec|$\vec p$]] and $\vec q$ here" />);

  it('makes a glossary term a button described by its definition, hidden until asked for', () => {
    const described = html.match(/<button[^>]*aria-describedby="([^"]+)"/)?.[1];
    expect(described).toBeTruthy();
    expect(html).toContain(`id="${described}" role="tooltip"`);
    expect(html).toMatch(/role="tooltip"[^>]*hidden=""/);
    expect(html).toContain('aria-expanded="false"');
    expect(html).toContain(translate('en', 'glossary.vec').slice(0, 24));
  });

  it('names a term whose label is math, since typeset math gives a button no name', () => {
    expect(html).toMatch(/<button[^>]*aria-label="p\u20d7"/);
    const words = renderToStaticMarkup(<Prose text="in the [[qframe|q-frame]]" />);
    expect(words).not.toContain('aria-label');
  });

  it('shows math as readable text before KaTeX has loaded, never as TeX source', () => {
    expect(html).toContain('q\u20d7');
    expect(html).not.toContain('\\vec');
  });
});
