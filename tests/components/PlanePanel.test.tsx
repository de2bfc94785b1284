import { createElement } from 'react';
import { renderToStaticMarkup } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { PlanePanel } from '../../src/components/PlanePanel';
import { complex, degToRad, derive, leftActionPlaneTraceInto, vec3 } from '../../src/quaternion';

describe('the panel', () => {
  const trace = new Float64Array(4 * 9);
  leftActionPlaneTraceInto(
    trace,
    vec3(0, 0, 1),
    derive({ n: vec3(-1, 1, 1), phi: degToRad(40), m: vec3(1, 2, 3), theta: degToRad(60) }).p,
    { w: 1, x: 0, y: 0, z: 0 },
    0,
    1,
    9,
  );
  const props = {
    title: '(w, z) plane',
    axes: ['w', 'z'] as const,
    points: [{ id: 'p', label: 'p', color: '#4f9dff', value: complex(0.6, 0.2) }],
    trace: { buffer: trace, offset: 0 as const, count: 9 },
    path: null,
    turns: [{ id: 'qp', from: 0.3, by: 0.7, label: 'Δ 40.1°' }],
    label: 'The (w, z) plane',
    description: 'p at angle 18.4°',
    caption: 'qp is p turned by 40.1°',
    testId: 'plane-wz',
  };

  it('is an image named and described for assistive technology', () => {
    const html = renderToStaticMarkup(createElement(PlanePanel, props));
    expect(html).toMatch(/<svg[^>]*role="img"/);
    expect(html).toContain('<title');
    expect(html).toContain('The (w, z) plane</title>');
    expect(html).toContain('p at angle 18.4°</desc>');
  });

  it('draws the trace from the core’s samples, with the plane’s imaginary axis up', () => {
    const html = renderToStaticMarkup(createElement(PlanePanel, props));
    const points = html.match(/class="planes-trace" points="([^"]+)"/)?.[1]?.split(' ') ?? [];
    expect(points).toHaveLength(9);
    expect(points[0]).toBe(`${(trace[0] ?? 0).toFixed(4)},${(-(trace[1] ?? 0)).toFixed(4)}`);
  });

  it('sweeps the turn arc counter-clockwise on screen for a positive turn', () => {
    const ccw = renderToStaticMarkup(createElement(PlanePanel, props));
    expect(ccw).toMatch(/A 0\.32 0\.32 0 0 0 /);
    const cw = renderToStaticMarkup(
      createElement(PlanePanel, {
        ...props,
        turns: [{ id: 'qp', from: 0.3, by: -0.7, label: '' }],
      }),
    );
    expect(cw).toMatch(/A 0\.32 0\.32 0 0 1 /);
  });
});

describe('the panel’s turns', () => {
  const props = {
    title: '(x, y) plane',
    axes: ['x', 'y'] as const,
    points: [],
    turns: [
      { id: '1', from: 0.2, by: 0.7, label: '+φ', color: '#4f9dff', radius: 0.3 },
      { id: '2', from: 0.9, by: 0.7, label: '+φ', radius: 0.5 },
    ],
    label: 'The (x, y) plane',
    description: '',
    caption: '',
    testId: 'steps-xy',
  };
  const html = renderToStaticMarkup(createElement(PlanePanel, props));

  it('draws every turn as its own arc, with its label and its turn in radians', () => {
    expect(html.match(/class="planes-turn"/g)).toHaveLength(2);
    expect(html).toContain('data-testid="arc-1" data-turn="0.7"');
    expect(html).toContain('data-testid="arc-2" data-turn="0.7"');
    expect(html).toMatch(/A 0\.3 0\.3 0 0 0 /);
    expect(html).toMatch(/A 0\.5 0\.5 0 0 0 /);
  });

  it('colours an arc as it is told, and leaves the other to the panel’s style', () => {
    expect(html).toContain('stroke:#4f9dff');
    expect(html.match(/stroke:/g)).toHaveLength(1);
  });

  it('draws no trace or path when none is given', () => {
    expect(html).not.toContain('planes-trace');
    expect(html).not.toContain('planes-path');
  });
});
