import { describe, expect, it } from 'vitest';
import { formatFull, formatPure, texPure } from '../../src/chapters/example/formulas';
import { exampleState, setExampleAngle } from '../../src/chapters/example/state';
import { texts as exampleEn } from '../../src/chapters/example/texts.en';
import { texts as exampleRu } from '../../src/chapters/example/texts.ru';
import { quat, WORKED_EXAMPLE, workedExample } from '../../src/quaternion';

const exampleTexts = { en: exampleEn, ru: exampleRu };

const MINUS = '\u2212';

describe('the worked example as the chapter shows it (DESIGN.md geometry 8)', () => {
  const article = workedExample(WORKED_EXAMPLE.phi);

  it('shows pq as −0.579991 − 0.053589i − 0.397173j + 0.709219k', () => {
    expect(formatFull(article.pq)).toBe(
      `${MINUS}0.579991 ${MINUS} 0.053589i ${MINUS} 0.397173j + 0.709219k`,
    );
  });

  it('shows q⁻¹(pq) as the pure quaternion −0.933245i − 0.176878j + 0.312678k', () => {
    expect(formatPure(article.result)).toBe(`${MINUS}0.933245i ${MINUS} 0.176878j + 0.312678k`);
  });

  it('shows q p q⁻¹ as −0.734877i + 0.616596j − 0.282428k, the other way round', () => {
    expect(formatPure(article.conjugated)).toBe(`${MINUS}0.734877i + 0.616596j ${MINUS} 0.282428k`);
  });

  it('shows q as 0.342020 − 0.542532i + 0.542532j + 0.542532k and p without its zero scalar', () => {
    expect(formatFull(article.q)).toBe(`0.342020 ${MINUS} 0.542532i + 0.542532j + 0.542532k`);
    expect(formatPure(article.p)).toBe('0.267261i + 0.534522j + 0.801784k');
  });

  it('writes pure quaternions as coloured TeX', () => {
    expect(texPure(quat(0, -1, 0.5, 0), '#f00')).toBe(
      '\\textcolor{#f00}{-1.000000\\,i + 0.500000\\,j + 0.000000\\,k}',
    );
  });
});

describe('the 35° switch', () => {
  it('starts at the article’s angle and can be switched to the meant one', () => {
    expect(exampleState.get().angle).toBe('article');
    setExampleAngle('meant');
    expect(exampleState.get().angle).toBe('meant');
    setExampleAngle('article');
  });

  it('changes every product: the meant example is a different rotation', () => {
    const meant = workedExample(WORKED_EXAMPLE.meantPhi);
    expect(formatPure(meant.result)).not.toBe(formatPure(workedExample(WORKED_EXAMPLE.phi).result));
    // cos 35° = 0.819152 and sin 35°/√3 = 0.331155, computed by hand.
    expect(formatFull(meant.q)).toBe(`0.819152 ${MINUS} 0.331155i + 0.331155j + 0.331155k`);
  });
});

describe('the example’s texts', () => {
  it('have the same placeholders in English and Russian', () => {
    const holes = (s: string) => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
    for (const key of Object.keys(exampleTexts.en) as (keyof typeof exampleTexts.en)[]) {
      expect(holes(exampleTexts.ru[key]), key).toEqual(holes(exampleTexts.en[key]));
      expect(exampleTexts.ru[key], key).not.toBe('');
    }
  });
});
