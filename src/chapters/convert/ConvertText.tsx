import { useState } from 'react';
import { copyText } from '../../components/clipboard';
import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';
import type { SnippetLibrary } from '../../quaternion';
import { convertModel } from './model';
import { useConvert } from './state';

const LIBRARY_NAMES: Readonly<Record<SnippetLibrary, string>> = {
  three: 'three.js',
  'gl-matrix': 'gl-matrix',
  unity: 'Unity (C#)',
  eigen: 'Eigen (C++)',
  scipy: 'SciPy',
  glsl: 'GLSL',
};

/** What the converter does and what to watch for; the rotation as code in six libraries. */
export function ConvertText() {
  const t = useT();
  const slice = useConvert((s) => s);
  const model = convertModel(slice);
  const [copied, setCopied] = useState<SnippetLibrary | null>(null);
  return (
    <div className="explanation">
      <p>
        <Prose text={t('convert.try')} />
      </p>
      <p>
        <Prose text={t('convert.order')} />
      </p>
      <p>
        <Prose text={t('convert.sign')} />
      </p>
      <h3>{t('convert.code.title')}</h3>
      <p className="hint">{t('convert.code.hint')}</p>
      {model?.snippets.map((snippet) => (
        <figure
          key={snippet.library}
          className="convert-snippet"
          data-testid={`snippet-${snippet.library}`}
        >
          <figcaption>
            {LIBRARY_NAMES[snippet.library]}
            <button
              type="button"
              onClick={async () => {
                setCopied((await copyText(snippet.code)) ? snippet.library : null);
              }}
            >
              {t(copied === snippet.library ? 'convert.code.copied' : 'convert.code.copy')}
            </button>
          </figcaption>
          <pre
            // biome-ignore lint/a11y/noNoninteractiveTabindex: a long line scrolls, by keyboard too
            tabIndex={0}
          >
            <code>{snippet.code}</code>
          </pre>
        </figure>
      ))}
    </div>
  );
}
