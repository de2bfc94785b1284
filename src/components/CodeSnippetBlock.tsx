import { useEffect, useRef, useState } from 'react';
import type { CodeSnippet, SnippetLibrary } from '../quaternion';
import { copyText } from './clipboard';
import { useT } from './useT';
import './CodeSnippetBlock.css';

/** How each library is named to a reader. */
export const LIBRARY_NAMES: Readonly<Record<SnippetLibrary, string>> = {
  three: 'three.js',
  'gl-matrix': 'gl-matrix',
  unity: 'Unity (C#)',
  eigen: 'Eigen (C++)',
  scipy: 'SciPy',
  glsl: 'GLSL',
};

/** How long "Copied" stays on the button. */
const COPIED_MS = 2500;

type CopyState = 'idle' | 'copied' | 'failed';

/**
 * One snippet as a captioned block of code with a Copy button. The button says "Copied" for a
 * moment; where the browser refuses the clipboard (a sandboxed frame, plain http) the code is
 * selected instead and a note says how to copy it by hand.
 */
export function CodeSnippetBlock({ snippet }: { readonly snippet: CodeSnippet }) {
  const t = useT();
  const code = useRef<HTMLElement>(null);
  const [state, setState] = useState<CopyState>('idle');
  useEffect(() => {
    if (state !== 'copied') return;
    const timer = window.setTimeout(() => setState('idle'), COPIED_MS);
    return () => window.clearTimeout(timer);
  }, [state]);

  const copy = async () => {
    if (await copyText(snippet.code)) {
      setState('copied');
      return;
    }
    setState('failed');
    const element = code.current;
    if (element) window.getSelection()?.selectAllChildren(element);
  };

  return (
    <figure className="code-snippet" data-testid={`snippet-${snippet.library}`}>
      <figcaption>
        <span>{LIBRARY_NAMES[snippet.library]}</span>
        <button type="button" onClick={copy}>
          {t(state === 'copied' ? 'code.copied' : 'code.copy')}
        </button>
      </figcaption>
      <pre>
        <code ref={code}>{snippet.code}</code>
      </pre>
      <p className="hint" role="status">
        {state === 'failed' ? t('code.copyFailed') : ''}
      </p>
    </figure>
  );
}
