import { describe, expect, it } from 'vitest';
import {
  EMBED_SIZES,
  embedParams,
  iframeSnippet,
  sizeAspect,
  sizeFromKey,
  sizeKey,
} from '../../src/components/embedSnippet';

/** The attributes of the snippet's one <iframe>, decoded (the e2e test parses it in a browser). */
function parse(html: string): { getAttribute(name: string): string | null } {
  const tag = /^<iframe ([^>]*)><\/iframe>$/.exec(html);
  if (!tag) throw new Error(`not one iframe: ${html}`);
  const attributes = new Map<string, string>();
  for (const [, name, value] of (tag[1] ?? '').matchAll(/([a-z-]+)="([^"]*)"/g)) {
    attributes.set(
      name ?? '',
      (value ?? '')
        .replace(/&quot;/g, '"')
        .replace(/&lt;/g, '<')
        .replace(/&gt;/g, '>')
        .replace(/&amp;/g, '&'),
    );
  }
  return { getAttribute: (name) => attributes.get(name) ?? null };
}

describe('the embed snippet', () => {
  const src = 'https://example.org/q/?v=1&ch=left&phi=40&embed=1';

  it('keeps the address whole through HTML escaping, & and quotes included', () => {
    const tricky = `${src}&seq=${encodeURIComponent('phi=1|phi=2')}&x="<b>`;
    const frame = parse(iframeSnippet(tricky, 'Quaternion "geometry"', EMBED_SIZES[0] as never));
    expect(frame.getAttribute('src')).toBe(tricky);
    expect(frame.getAttribute('title')).toBe('Quaternion "geometry"');
  });

  it('is responsive by default: the host’s width at 16:9, with no fixed size', () => {
    const frame = parse(iframeSnippet(src, 't', EMBED_SIZES[0] as never));
    expect(frame.getAttribute('width')).toBeNull();
    expect(frame.getAttribute('style')).toContain('width:100%');
    expect(frame.getAttribute('style')).toContain('aspect-ratio:16/9');
  });

  it('gives a fixed size in pixels when one is chosen', () => {
    const frame = parse(iframeSnippet(src, 't', sizeFromKey('800x450')));
    expect([frame.getAttribute('width'), frame.getAttribute('height')]).toEqual(['800', '450']);
  });

  it('reads every offered size back from its key; an unknown key is the default', () => {
    for (const size of EMBED_SIZES) expect(sizeFromKey(sizeKey(size))).toEqual(size);
    expect(sizeFromKey('nonsense')).toEqual(EMBED_SIZES[0]);
  });

  it('knows each size’s aspect ratio', () => {
    expect(sizeAspect(sizeFromKey('r16/9'))).toBeCloseTo(16 / 9, 12);
    expect(sizeAspect(sizeFromKey('r4/3'))).toBeCloseTo(4 / 3, 12);
    expect(sizeAspect(sizeFromKey('1280x720'))).toBeCloseTo(16 / 9, 12);
  });
});

describe('the embed’s own parameters', () => {
  const plain = {
    controls: true,
    lock: false,
    theme: 'auto',
    transparent: false,
    scale: 1,
    sequence: [],
  } as const;

  it('are embed=1 alone when every option has its default', () => {
    expect(embedParams(plain)).toBe('&embed=1');
  });

  it('name the theme, a transparent background and the scale when they are chosen', () => {
    const tail = embedParams({ ...plain, theme: 'light', transparent: true, scale: 1.5 });
    expect(new URLSearchParams(tail)).toEqual(
      new URLSearchParams('embed=1&theme=light&bg=transparent&scale=1.5'),
    );
  });

  it('keep the controls, the lock and the lecture as before', () => {
    const tail = embedParams({
      ...plain,
      controls: false,
      lock: true,
      sequence: ['phi=1', 'phi=2'],
    });
    const params = new URLSearchParams(tail);
    expect(params.get('controls')).toBe('0');
    expect(params.get('lock')).toBe('1');
    expect(params.get('seq')).toBe('phi=1|phi=2');
  });
});
