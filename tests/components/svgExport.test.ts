import { describe, expect, it } from 'vitest';
import { genericFamily, PRESENTATION, presentationStyle } from '../../src/components/svgExport';

describe('genericFamily', () => {
  it('takes the first generic name of the list', () => {
    expect(genericFamily('Inter, "Segoe UI", system-ui, sans-serif')).toBe('sans-serif');
    expect(genericFamily('ui-monospace, Menlo, monospace')).toBe('monospace');
    expect(genericFamily('"Times New Roman", serif')).toBe('serif');
  });

  it('guesses from the named fonts when the list has no generic name', () => {
    expect(genericFamily('KaTeX_Main')).toBe('serif');
    expect(genericFamily('"Courier New"')).toBe('monospace');
    expect(genericFamily('Inter')).toBe('sans-serif');
  });
});

describe('presentationStyle', () => {
  const computed: Record<string, string> = {
    fill: 'rgb(63, 207, 106)',
    stroke: 'none',
    'font-family': 'Inter, system-ui, sans-serif',
    'font-size': '13px',
  };

  it('writes the computed colours and a generic font, and leaves out empty values', () => {
    expect(presentationStyle((name) => computed[name] ?? '')).toBe(
      'fill: rgb(63, 207, 106); stroke: none; font-family: sans-serif; font-size: 13px',
    );
  });

  it('leaves out a value that still names a custom property, which a file cannot resolve', () => {
    const style = presentationStyle((name) => (name === 'fill' ? 'var(--qg-q)' : ''));
    expect(style).toBe('');
  });

  it('covers the colours and the fonts of a drawing', () => {
    for (const name of ['fill', 'stroke', 'opacity', 'font-family', 'font-size'])
      expect(PRESENTATION).toContain(name);
  });
});
