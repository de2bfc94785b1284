import fc from 'fast-check';
import { createElement } from 'react';
import { renderToStaticMarkup } from 'react-dom/server';
import { beforeEach, describe, expect, it } from 'vitest';
import { ComponentTableView } from '../../src/chapters/frames/ComponentTable';
import { texProductForm, texTurnsSoFar } from '../../src/chapters/frames/formulas';
import {
  componentRows,
  framesNotes,
  framesRotation,
  goToFrame,
  goToStep,
  isZero,
  normaliseFrameState,
  qFrameForms,
  targetOf,
  turnsOf,
  ZERO_TOLERANCE,
} from '../../src/chapters/frames/model';
import { setFrameStep } from '../../src/chapters/frames/state';
import { TurnListView } from '../../src/chapters/frames/TurnList';
import { texts as framesEn } from '../../src/chapters/frames/texts.en';
import { texts as framesRu } from '../../src/chapters/frames/texts.ru';
import { texQuat } from '../../src/components/tex';
import {
  degToRad,
  derive,
  fromPolar,
  partialFrameRotation,
  specialFormOfProduct,
  turnQuat,
  vec3,
  Z_AXIS,
} from '../../src/quaternion';
import { applyChoices, defaultChoices, setFrame, useStore } from '../../src/state/store';
import { angle, PROPERTY_RUNS, unitVec3 } from '../arbitraries';

const framesTexts = { en: framesEn, ru: framesRu };

beforeEach(() => {
  applyChoices({ ...defaultChoices('en'), chapter: 'frames' });
});

const GENERIC = { n: vec3(-1, 1, 1), phi: degToRad(40), m: vec3(1, 2, 3), theta: degToRad(60) };

describe('the component table, turn by turn', () => {
  it('shows q’s x as zero after one turn, q’s y after two and p’s x after three', () => {
    // Angles whose sines are clear of zero, so that no other component is zero by accident.
    const generic = fc.double({ noNaN: true, min: 0.2, max: 1.4 });
    fc.assert(
      fc.property(unitVec3, unitVec3, generic, generic, (n, m, phi, theta) => {
        const d = derive({ n, phi, m, theta });
        const zeros = (step: number) =>
          componentRows(d, { frame: step === 0 ? 'world' : 'q', frameStep: step }).map((row) => ({
            id: row.id,
            zero: (['x', 'y'] as const).filter((k) => isZero(row.value[k])),
          }));
        expect(zeros(1)[0]?.zero).toContain('x');
        expect(zeros(2)[0]?.zero).toEqual(['x', 'y']);
        expect(zeros(3)[0]?.zero).toEqual(['x', 'y']);
        expect(zeros(3)[1]?.zero).toContain('x');
      }),
      PROPERTY_RUNS,
    );
  });

  it('keeps every scalar part and the product in every partial frame', () => {
    fc.assert(
      fc.property(
        unitVec3,
        unitVec3,
        angle,
        angle,
        fc.integer({ min: 0, max: 3 }),
        (n, m, phi, theta, step) => {
          const d = derive({ n, phi, m, theta });
          const rows = componentRows(d, { frame: 'p', frameStep: step });
          const r = framesRotation(d, { frame: 'p', frameStep: step });
          expect(rows[0]?.value.w).toBe(d.q.w);
          expect(rows[1]?.value.w).toBe(d.p.w);
          expect(rows[2]?.value).toEqualQuat(turnQuat(r, d.qp), 1e-15);
        },
      ),
      PROPERTY_RUNS,
    );
  });

  it('walks towards the p-frame when it is chosen, and towards the q-frame otherwise', () => {
    const d = derive(GENERIC);
    expect(targetOf('world')).toBe('q');
    expect(framesRotation(d, { frame: 'p', frameStep: 2 })).toEqualQuat(
      partialFrameRotation(d.pFrame, 2),
    );
    expect(framesRotation(d, { frame: 'q', frameStep: 3 })).toEqualQuat(d.qFrame.rotation);
  });

  it('boxes, ticks and names the zeros in the rendered table', () => {
    const rows = componentRows(derive(GENERIC), { frame: 'q', frameStep: 3 });
    const html = renderToStaticMarkup(createElement(ComponentTableView, { rows, made: 3 }));
    for (const cell of ['q-x', 'q-y', 'p-x']) {
      expect(html).toMatch(new RegExp(`data-testid="cell-${cell}"[^>]*data-zero="true"`));
    }
    expect(html).toMatch(/data-testid="cell-p-y"[^>]*data-zero="false"/);
    expect(html).toContain('(zero)');
    expect(html).toContain('frames-zero');
  });

  it('counts a component as zero below 5e−5 only', () => {
    expect(isZero(ZERO_TOLERANCE * 0.99)).toBe(true);
    expect(isZero(-ZERO_TOLERANCE * 0.99)).toBe(true);
    expect(isZero(ZERO_TOLERANCE)).toBe(false);
  });
});

describe('the steps and the frame switch', () => {
  it('leaves the world for the q-frame on the first step and comes back on the last', () => {
    goToStep(1);
    expect(turnsOf(useStore.getState())).toEqual({ frame: 'q', frameStep: 1 });
    goToStep(3);
    goToStep(4);
    expect(turnsOf(useStore.getState())).toEqual({ frame: 'q', frameStep: 3 });
    goToStep(2);
    goToStep(1);
    goToStep(0);
    expect(turnsOf(useStore.getState())).toEqual({ frame: 'world', frameStep: 0 });
    goToStep(-1);
    expect(turnsOf(useStore.getState()).frameStep).toBe(0);
  });

  it('keeps the p-frame as the target while stepping back along its way', () => {
    goToFrame('p');
    expect(turnsOf(useStore.getState())).toEqual({ frame: 'p', frameStep: 3 });
    goToStep(1);
    expect(turnsOf(useStore.getState())).toEqual({ frame: 'p', frameStep: 1 });
    goToFrame('world');
    expect(turnsOf(useStore.getState())).toEqual({ frame: 'world', frameStep: 0 });
  });

  it('brings a link’s frame and step under the rule', () => {
    setFrameStep(2);
    normaliseFrameState();
    expect(turnsOf(useStore.getState())).toEqual({ frame: 'q', frameStep: 2 });
    setFrameStep(0);
    setFrame('p');
    normaliseFrameState();
    expect(turnsOf(useStore.getState())).toEqual({ frame: 'p', frameStep: 3 });
  });

  it('marks the turns made and the next one', () => {
    const turns = derive(GENERIC).qFrame.steps;
    const html = renderToStaticMarkup(createElement(TurnListView, { turns, made: 2, target: 'q' }));
    expect(html.match(/data-state="made"/g)).toHaveLength(2);
    expect(html).toContain('data-state="made" aria-current="step" data-testid="frames-turn-2"');
    expect(html).toContain('data-state="next"');
    expect(html).toContain('Turn 3: about z');
  });
});

describe('the degenerate cases', () => {
  it('says when q = ±1 and the turns use the axis n', () => {
    const notes = framesNotes(derive({ ...GENERIC, phi: 0 }), 'q');
    expect(notes).toMatchObject({ first: 'q', firstIsOne: true, secondIsOne: false });
    expect(framesNotes(derive({ ...GENERIC, phi: Math.PI }), 'q').firstIsOne).toBe(true);
  });

  it('says when the third turn is free, for parallel axes', () => {
    const notes = framesNotes(derive({ ...GENERIC, m: vec3(-2, 2, 2) }), 'q');
    expect(notes.thirdFree).toBe(true);
    expect(framesNotes(derive(GENERIC), 'q').thirdFree).toBe(false);
  });

  it('names p first in the p-frame', () => {
    const notes = framesNotes(derive({ ...GENERIC, theta: 0 }), 'p');
    expect(notes).toMatchObject({ first: 'p', second: 'q', firstIsOne: true });
  });

  it('keeps the frames finite at q = 1, so the table never shows NaN', () => {
    const d = derive({ ...GENERIC, phi: 0 });
    for (const row of componentRows(d, { frame: 'q', frameStep: 3 })) {
      expect(Object.values(row.value).every(Number.isFinite)).toBe(true);
    }
  });
});

describe('the formulas', () => {
  it('write R = 1 before any turn, and the latest turn on the left', () => {
    const d = derive(GENERIC);
    expect(texTurnsSoFar(d.qFrame, 0)).toBe('R = 1');
    const tex = texTurnsSoFar(d.qFrame, 2);
    expect(tex.indexOf('R_x')).toBeLessThan(tex.indexOf('R_y'));
    expect(tex).not.toContain('R_z');
  });

  it('end (6.18) with the product the table shows in the q-frame', () => {
    const d = derive(GENERIC);
    const { q, form } = qFrameForms(d, GENERIC.phi);
    const qp = turnQuat(d.qFrame.rotation, d.qp);
    expect(form.product).toEqualQuat(qp, 1e-12);
    expect(texProductForm(GENERIC.phi, form)).toContain(texQuat(qp));
    // (6.16): q in its own frame is e^{kφ}, and p there gives (6.17)'s pieces.
    expect(q).toEqualQuat(fromPolar(Z_AXIS, GENERIC.phi), 1e-12);
    expect(form).toEqual(specialFormOfProduct(GENERIC.phi, turnQuat(d.qFrame.rotation, d.p)));
  });
});

describe('the texts', () => {
  it('are written in both languages, with the Russian side in Russian', () => {
    for (const key of Object.keys(framesTexts.en) as (keyof typeof framesTexts.en)[]) {
      expect(framesTexts.ru[key].trim()).not.toBe('');
    }
    expect(framesTexts.ru['frames.why']).toMatch(/[а-яё]/i);
    expect(framesTexts.ru['frames.why']).not.toBe(framesTexts.en['frames.why']);
  });
});
