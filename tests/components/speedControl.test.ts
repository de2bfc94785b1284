import { createElement } from 'react';
import { renderToStaticMarkup } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { SpeedControl } from '../../src/components/SpeedControl';
import { degToRad } from '../../src/quaternion';
import { DEFAULT_TOGGLES } from '../../src/state/store';
import { parseUrl } from '../../src/state/url';

/** The slider's range: its min, max and step attributes (the value is checked in e2e). */
function slider(): Record<string, number> {
  const html = renderToStaticMarkup(createElement(SpeedControl));
  const attr = (name: string) => Number(new RegExp(` ${name}="([^"]*)"`).exec(html)?.[1]);
  return { min: attr('min'), max: attr('max'), step: attr('step') };
}

describe('the speed slider and the link have one range, 1–360°/s', () => {
  it('spans what speed= accepts', () => {
    const { values } = parseUrl('speed=360', DEFAULT_TOGGLES);
    expect(values.speed).toBe(degToRad(360));
    expect(slider()).toEqual({ min: 1, max: 360, step: 1 });
    expect(parseUrl('speed=1', DEFAULT_TOGGLES).issues).toEqual([]);
    expect(parseUrl('speed=361', DEFAULT_TOGGLES).issues[0]?.vars).toEqual({
      min: '1',
      max: '360',
    });
  });
});
