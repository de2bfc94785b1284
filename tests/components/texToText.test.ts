import { describe, expect, it } from 'vitest';
import { texToText } from '../../src/components/texToText';

describe('texToText', () => {
  it('writes functions and Greek letters as words and letters', () => {
    expect(texToText(String.raw`\cos\varphi + \mathbf{n}\sin\varphi`)).toBe('cos φ + n sin φ');
  });

  it('writes a fraction with a slash, bracketing a part that is not one symbol', () => {
    expect(texToText(String.raw`\frac{1}{2}`)).toBe('1/2');
    expect(texToText(String.raw`\frac{a + b}{\sqrt{14}}`)).toBe('(a + b)/√14');
  });

  it('writes super- and subscripts with Unicode where it has them, and ^(…) where not', () => {
    expect(texToText('q^{-1}')).toBe('q⁻¹');
    expect(texToText('|a|^2')).toBe('|a|²');
    expect(texToText(String.raw`p_{03} + p_0`)).toBe('p₀₃ + p₀');
    expect(texToText(String.raw`40.0^\circ`)).toBe('40.0°');
    expect(texToText(String.raw`e^{k\,\varphi}`)).toBe('e^(k φ)');
  });

  it('drops colours, keeping what they colour', () => {
    expect(texToText(String.raw`\textcolor{#3fcf6a}{0.766}\,\textcolor{#4f9dff}{\vec p}`)).toBe(
      '0.766 p\u20d7',
    );
  });

  it('writes an aligned block one row a line, without its alignment marks', () => {
    const tex = String.raw`\begin{aligned} a\,a^{-1} &= 1 \\ &= 1.0000 - 0.5\,i \end{aligned}`;
    expect(texToText(tex)).toBe('a a⁻¹ = 1\n= 1.0000 − 0.5 i');
  });

  it('writes a matrix by rows, its cells separated by commas', () => {
    expect(texToText(String.raw`M = \begin{pmatrix} 1 & 0 \\ 0 & -1 \end{pmatrix}`)).toBe(
      'M = (1, 0; 0, −1)',
    );
  });

  it('never shows a backslash or a brace, even for a command it does not know', () => {
    const text = texToText(
      String.raw`\angle\bigl(\vec q_{\perp m} \to \overrightarrow{qp}_{\perp m}\bigr) \unknown{x}`,
    );
    expect(text).not.toMatch(/[\\{}]/);
    expect(text).toBe('∠(q\u20d7_(⊥ m) → vec(qp)_(⊥ m)) unknownx');
  });
});

describe('texToText, brackets', () => {
  it('brackets a script of more than one symbol, so that what follows is not read into it', () => {
    expect(texToText(String.raw`e^{k\varphi}p_{03}`)).toBe('e^(kφ)p₀₃');
    expect(texToText(String.raw`R_{\vec n}`)).toBe('R_n\u20d7');
  });

  it('takes an accented letter and a modulus as one part of a fraction', () => {
    expect(texToText(String.raw`\frac{\vec q}{|\vec q|}`)).toBe('q\u20d7/|q\u20d7|');
  });
});
