import { renderToStaticMarkup } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { CopyAsCode, CopyAsCodePanel } from '../../src/components/CopyAsCode';
import {
  codeSnippet,
  quat,
  type SnippetLibrary,
  type SnippetOperation,
  vec3,
} from '../../src/quaternion';

const op: SnippetOperation = {
  kind: 'product',
  q: quat(0.5, 0.5, 0.5, 0.5),
  p: quat(0.8, 0, 0.6, 0),
};

/** The text of the markup, with React's escapes undone, as a reader sees it. */
const text = (html: string) =>
  html
    .replace(/<[^>]*>/g, '')
    .replace(/&#x27;/g, "'")
    .replace(/&quot;/g, '"')
    .replace(/&amp;/g, '&');

const panel = (
  operation: SnippetOperation,
  library: SnippetLibrary,
  playing = false,
  jpl = false,
) =>
  renderToStaticMarkup(
    <CopyAsCodePanel
      op={operation}
      what={operation.kind === 'rotate' ? 'code.what.rotate' : 'code.what.qp'}
      library={library}
      onChoose={() => {}}
      playing={playing}
      jpl={jpl}
    />,
  );

describe('Copy as code', () => {
  it('is a closed disclosure that builds no code until it is opened', () => {
    const html = renderToStaticMarkup(<CopyAsCode op={op} what="code.what.qp" />);
    expect(html).toMatch(/^<details[^>]*><summary>Copy as code<\/summary><\/details>$/);
  });

  it('shows the chosen library pressed and its code with the current numbers', () => {
    const html = panel(op, 'gl-matrix');
    expect(html).toMatch(/<button type="button" aria-pressed="true">gl-matrix<\/button>/);
    expect(html).toMatch(/<button type="button" aria-pressed="false">three.js<\/button>/);
    expect(text(html)).toContain(codeSnippet('gl-matrix', op).code);
    expect(text(html)).toContain('quat.fromValues(0.5, 0.5, 0.5, 0.5)');
    expect(text(html)).toContain('The code computes the product q p');
    expect(text(html)).not.toContain('While the angle plays');
  });

  it('says under JPL how the Hamilton code’s product and turn are written there', () => {
    expect(text(panel(op, 'three'))).not.toContain('JPL');
    expect(text(panel(op, 'three', false, true))).toContain('JPL writes this product p ⊗ q');
    const turn: SnippetOperation = { kind: 'rotate', q: op.q, v: vec3(1, 0, 0) };
    expect(text(panel(turn, 'three', false, true))).toContain('JPL writes this turn q⁻¹ ⊗ p ⊗ q');
    expect(text(panel({ ...turn, sense: 'passive' }, 'three', false, true))).toContain(
      'JPL writes this turn q ⊗ p ⊗ q⁻¹',
    );
  });

  it('says which numbers Copy takes while an angle plays', () => {
    expect(text(panel(op, 'three', true))).toContain(
      'While the angle plays, the numbers follow it; Copy takes the ones shown.',
    );
  });

  it('says so, and shows no code, for numbers no source can spell', () => {
    const bad: SnippetOperation = { kind: 'rotate', q: op.q, v: vec3(Number.NaN, 0, 0) };
    const html = panel(bad, 'unity');
    expect(text(html)).toContain('These numbers cannot be written as code.');
    expect(html).not.toContain('<pre>');
    expect(html).not.toContain('NaN');
  });
});
