/**
 * A formula's TeX as plain text a person can read, for the moments KaTeX is not there (its
 * chunk failed to load and is being tried again): `\cos\varphi` → `cos φ`, `\mathbf{n}` → `n`,
 * `\frac{a}{b}` → `a/b`, `q^{-1}` → `q⁻¹`, `p_{03}` → `p₀₃`, colours dropped, an aligned block
 * one line per row, a matrix as `(a, b; c, d)`. It covers the TeX this app writes; any other
 * command is shown as its name, never with a backslash.
 */

/** A table written as "name value name value …". */
const table = (pairs: string): Readonly<Record<string, string>> => {
  const words = pairs.trim().split(/\s+/);
  return Object.fromEntries(words.flatMap((w, k) => (k % 2 ? [] : [[w, words[k + 1] ?? '']])));
};

/** Letters and signs by their command's name. */
const SYMBOLS = table(`
  alpha α beta β gamma γ delta δ epsilon ε varepsilon ε zeta ζ eta η theta θ vartheta θ
  iota ι kappa κ lambda λ mu μ nu ν xi ξ pi π rho ρ sigma σ tau τ upsilon υ phi ϕ varphi φ
  chi χ psi ψ omega ω Gamma Γ Delta Δ Theta Θ Lambda Λ Pi Π Sigma Σ Phi Φ Psi Ψ Omega Ω
  times × cdot · perp ⊥ circ ∘ to → rightarrow → mapsto ↦ pm ± mp ∓ equiv ≡ approx ≈ neq ≠
  ne ≠ le ≤ leq ≤ ge ≥ geq ≥ infty ∞ in ∈ angle ∠ cdots ⋯ ldots … dots … langle ⟨ rangle ⟩
  lVert ‖ rVert ‖ Vert ‖ | ‖ lvert | rvert | partial ∂ nabla ∇ sum Σ prod Π
  { { } } % % & & # # _ _
`);
/** Function names, written upright with a space after. */
const FUNCTIONS = new Set(['cos', 'sin', 'tan', 'arg', 'max', 'min', 'det', 'exp', 'log', 'ln']);
/** Spaces: one space, or none. */
const SPACES: Readonly<Record<string, string>> = {
  ',': ' ',
  ' ': ' ',
  ';': ' ',
  ':': ' ',
  quad: '  ',
  qquad: '  ',
  '!': '',
};
/** Commands that only size or style what follows them. */
const DROPPED = new Set(
  'left right big Big bigl bigr Bigl Bigr middle displaystyle textstyle limits'.split(' '),
);
/** Commands whose one argument is shown as it is. */
const PLAIN = new Set('mathbf mathrm mathit boldsymbol bm text operatorname'.split(' '));

const SUPERSCRIPT: Readonly<Record<string, string>> = Object.fromEntries(
  [...'0123456789+−=()ni'].map((c, i) => [c, '⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿⁱ'[i] ?? c]),
);
const SUBSCRIPT: Readonly<Record<string, string>> = Object.fromEntries(
  [...'0123456789+−=()aehijklmnoprstuvx'].map((c, i) => [
    c,
    '₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ'[i] ?? c,
  ]),
);

const MATRICES = new Set(['pmatrix', 'bmatrix', 'vmatrix', 'matrix', 'smallmatrix']);

/** Where a line break (\\) and a column (&) go: a block's rows, or a matrix's cells. */
interface Layout {
  readonly row: string;
  readonly cell: string;
}
const BLOCK: Layout = { row: '\n', cell: '' };
const MATRIX: Layout = { row: '; ', cell: ', ' };

/** `tex` as plain text (see the module's comment). */
export function texToText(tex: string): string {
  return tidy(convert(tex, BLOCK));
}

function tidy(text: string): string {
  return text
    .split('\n')
    .map((line) =>
      line
        .replace(/\s+/g, ' ')
        .replace(/\( /g, '(')
        .replace(/ ([),;])/g, '$1')
        .trim(),
    )
    .filter((line) => line.length > 0)
    .join('\n');
}

/** Is this text one symbol or one number, that needs no brackets as a fraction's part? */
const isAtom = (text: string) =>
  /^(?:√?[\p{L}\p{M}\p{N}.]+|√?\(.*\)|\|[^|]*\|)$/u.test(text.trim());
const bracket = (text: string) => (isAtom(text) ? text.trim() : `(${text.trim()})`);

function script(text: string, map: Readonly<Record<string, string>>, mark: string): string {
  const t = text.trim();
  if (mark === '^' && (t === '∘' || t === '°')) return '°';
  if (t === "'" || t === '′') return '′';
  const chars = [...t];
  if (chars.length > 0 && chars.every((c) => map[c] !== undefined))
    return chars.map((c) => map[c]).join('');
  // One symbol (a letter with its accent) needs no brackets; anything longer does.
  return /^\p{L}\p{M}*$/u.test(t) ? `${mark}${t}` : `${mark}(${t})`;
}

function convert(src: string, layout: Layout): string {
  let i = 0;
  let out = '';

  /** The raw text of a {…} group starting at `from` (which is '{'), and the index after it. */
  const group = (from: number): [string, number] => {
    let depth = 0;
    for (let k = from; k < src.length; k++) {
      const c = src[k];
      if (c === '\\') k++;
      else if (c === '{') depth++;
      else if (c === '}' && --depth === 0) return [src.slice(from + 1, k), k + 1];
    }
    return [src.slice(from + 1), src.length];
  };
  /** A command's name at `from` (just after the backslash), and the index after it. */
  const name = (from: number): [string, number] => {
    const letters = /^[A-Za-z]+/.exec(src.slice(from));
    if (letters) return [letters[0], from + letters[0].length];
    return [src[from] ?? '', from + 1];
  };
  /** The next argument, converted: a group, a command or one character. */
  const argument = (): string => {
    while (src[i] === ' ') i++;
    if (src[i] === '{') {
      const [inner, next] = group(i);
      i = next;
      return convert(inner, layout);
    }
    if (src[i] === '\\') {
      const [cmd, next] = name(i + 1);
      i = next;
      return command(cmd);
    }
    const c = src[i] ?? '';
    i++;
    return c;
  };
  /** The raw text of the environment `env` from i (after its \begin{env}) to its \end. */
  const environment = (env: string): string => {
    const open = `\\begin{${env}}`;
    const close = `\\end{${env}}`;
    let depth = 1;
    let k = i;
    while (k < src.length) {
      if (src.startsWith(open, k)) depth++;
      else if (src.startsWith(close, k) && --depth === 0) {
        const body = src.slice(i, k);
        i = k + close.length;
        return body;
      }
      k++;
    }
    const body = src.slice(i);
    i = src.length;
    return body;
  };

  const command = (cmd: string): string => {
    if (cmd in SPACES) return SPACES[cmd] ?? ' ';
    if (cmd === '\\') return layout.row;
    if (DROPPED.has(cmd)) return '';
    if (FUNCTIONS.has(cmd)) return ` ${cmd} `;
    if (PLAIN.has(cmd)) return argument();
    if (cmd === 'textcolor' || cmd === 'color') {
      argument(); // the colour
      return cmd === 'textcolor' ? argument() : '';
    }
    if (cmd === 'frac' || cmd === 'dfrac' || cmd === 'tfrac') {
      const top = argument();
      const bottom = argument();
      return `${bracket(top)}/${bracket(bottom)}`;
    }
    if (cmd === 'sqrt') return `√${bracket(argument())}`;
    if (cmd === 'vec' || cmd === 'overrightarrow') {
      const arg = argument().trim();
      return [...arg].length === 1 ? `${arg}\u20d7` : `vec(${arg})`;
    }
    if (cmd === 'bar' || cmd === 'overline') {
      const arg = argument().trim();
      return [...arg].length === 1 ? `${arg}\u0304` : `conj(${arg})`;
    }
    if (cmd === 'hat') return `${argument().trim()}\u0302`;
    if (cmd === 'begin') {
      const env = argument().trim();
      if (env === 'array') argument(); // its column spec
      const body = environment(env);
      if (MATRICES.has(env)) return `(${tidy(convert(body, MATRIX))})`;
      return `\n${convert(body, BLOCK)}\n`;
    }
    if (cmd === 'end') {
      argument();
      return '';
    }
    const symbol = SYMBOLS[cmd];
    // A letter, or a sign that stands before its operand, takes no spaces round it.
    if (symbol !== undefined) return /^[\p{L}∠]$/u.test(symbol) ? symbol : ` ${symbol} `;
    return cmd;
  };

  while (i < src.length) {
    const c = src[i] ?? '';
    if (c === '\\') {
      const [cmd, next] = name(i + 1);
      i = next;
      out += command(cmd);
    } else if (c === '{') {
      const [inner, next] = group(i);
      i = next;
      out += convert(inner, layout);
    } else if (c === '}') {
      i++;
    } else if (c === '^' || c === '_') {
      i++;
      const arg = argument();
      out = out.replace(/\s+$/, '') + script(arg, c === '^' ? SUPERSCRIPT : SUBSCRIPT, c);
    } else if (c === '&') {
      i++;
      out += layout.cell;
    } else if (c === '-') {
      i++;
      out += '−';
    } else if (c === '~') {
      i++;
      out += ' ';
    } else {
      i++;
      out += c;
    }
  }
  return out;
}
