import { describe, expect, it } from 'vitest';
import {
  EXPORT_SIZES,
  exportFileName,
  exportPixels,
  fitInside,
  isExportSizeKey,
  MAX_EXPORT_SIDE,
} from '../../src/components/exportSizes';

const shown = { width: 903.4, height: 611.6 };

describe('exportPixels', () => {
  it('gives the slide sizes whatever the figure’s size', () => {
    expect(exportPixels('1920x1080', shown)).toEqual({ width: 1920, height: 1080 });
    expect(exportPixels('1280x720', { width: 10, height: 400 })).toEqual({
      width: 1280,
      height: 720,
    });
  });

  it('rounds the size shown to whole pixels, and doubles it for "double"', () => {
    expect(exportPixels('current', shown)).toEqual({ width: 903, height: 612 });
    expect(exportPixels('double', shown)).toEqual({ width: 1807, height: 1223 });
  });

  it('never gives a side of zero pixels', () => {
    expect(exportPixels('current', { width: 0, height: 0.2 })).toEqual({ width: 1, height: 1 });
  });

  it('scales a size longer than the limit down to it, keeping its aspect', () => {
    const big = exportPixels('double', { width: 3000, height: 1500 });
    expect(big).toEqual({ width: MAX_EXPORT_SIDE, height: MAX_EXPORT_SIDE / 2 });
  });

  it('knows its own keys and no other value', () => {
    for (const key of EXPORT_SIZES) expect(isExportSizeKey(key)).toBe(true);
    expect(isExportSizeKey('800x600')).toBe(false);
  });
});

describe('exportFileName', () => {
  it('names the chapter and the size', () => {
    expect(exportFileName('left', 'png', { width: 1920, height: 1080 })).toBe(
      'quaternion-left-1920x1080.png',
    );
  });

  it('says when the picture is transparent', () => {
    expect(exportFileName('planes', 'png', { width: 800, height: 450 }, true)).toBe(
      'quaternion-planes-transparent-800x450.png',
    );
  });

  it('names an SVG by its chapter alone', () => {
    expect(exportFileName('complex', 'svg')).toBe('quaternion-complex.svg');
  });
});

describe('fitInside', () => {
  it('centres a square drawing in a wide picture at the picture’s height', () => {
    expect(fitInside({ width: 400, height: 400 }, { width: 1920, height: 1080 })).toEqual({
      x: 420,
      y: 0,
      scale: 2.7,
    });
  });

  it('centres a wide drawing in a tall picture at the picture’s width', () => {
    expect(fitInside({ width: 200, height: 100 }, { width: 100, height: 100 })).toEqual({
      x: 0,
      y: 25,
      scale: 0.5,
    });
  });
});
