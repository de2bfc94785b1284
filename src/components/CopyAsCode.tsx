import { useState } from 'react';
import type { MessageKey } from '../i18n';
import {
  type CodeSnippet,
  codeSnippet,
  SNIPPET_LIBRARIES,
  type SnippetLibrary,
  type SnippetOperation,
} from '../quaternion';
import { chooseCodeLibrary, useCodeLibrary } from '../state/codeLibrary';
import { useStore } from '../state/store';
import { ChoiceButtons } from './ChoiceButtons';
import { CodeSnippetBlock, LIBRARY_NAMES } from './CodeSnippetBlock';
import { useT } from './useT';
import './CopyAsCode.css';

interface CopyAsCodeProps {
  /** What the chapter shows now, as an operation (from the live state, as its readouts are). */
  readonly op: SnippetOperation;
  /** One sentence saying what the code computes, in the chapter's terms. */
  readonly what: MessageKey;
}

/** The snippet, or null for numbers no source can spell (never from the store's own state). */
function snippetOrNull(library: SnippetLibrary, op: SnippetOperation): CodeSnippet | null {
  try {
    return codeSnippet(library, op);
  } catch {
    return null;
  }
}

/**
 * "Copy as code": a closed disclosure under a chapter's readouts. Open, it offers a choice of
 * library (the same in every chapter, remembered) and the code that computes what the chapter
 * shows, with the current numbers and a Copy button. Closed, it builds nothing.
 */
export function CopyAsCode({ op, what }: CopyAsCodeProps) {
  const t = useT();
  const [open, setOpen] = useState(false);
  return (
    <details
      className="copy-as-code"
      onToggle={(event) => setOpen((event.currentTarget as HTMLDetailsElement).open)}
    >
      <summary>{t('code.summary')}</summary>
      {open && <OpenPanel op={op} what={what} />}
    </details>
  );
}

/** The open disclosure, with the reader's library and whether an angle plays. */
function OpenPanel(props: CopyAsCodeProps) {
  const library = useCodeLibrary((s) => s.library);
  const playing = useStore((s) => s.playing.phi || s.playing.theta);
  const jpl = useStore((s) => s.product === 'jpl');
  return (
    <CopyAsCodePanel
      {...props}
      library={library}
      onChoose={chooseCodeLibrary}
      playing={playing}
      jpl={jpl}
    />
  );
}

interface CopyAsCodePanelProps extends CopyAsCodeProps {
  readonly library: SnippetLibrary;
  readonly onChoose: (library: SnippetLibrary) => void;
  /** An angle plays: the numbers move, and the panel says which ones Copy takes. */
  readonly playing: boolean;
  /**
   * The reader reads JPL's product: every library multiplies by Hamilton's rule, so the panel
   * says how the code's product or turn is written in JPL.
   */
  readonly jpl?: boolean;
}

/** The open disclosure's content: the library, what the code computes, the code. */
export function CopyAsCodePanel(props: CopyAsCodePanelProps) {
  const { op, what, library, onChoose, playing, jpl } = props;
  const t = useT();
  const snippet = snippetOrNull(library, op);
  return (
    <div className="copy-as-code-panel">
      <ChoiceButtons
        legend={t('code.library')}
        choices={SNIPPET_LIBRARIES}
        chosen={library}
        onChoose={onChoose}
        label={(id) => LIBRARY_NAMES[id]}
        className="copy-as-code-libraries"
      />
      <p className="hint">{t(what)}</p>
      {jpl && (op.kind === 'product' || op.kind === 'rotate') && (
        <p className="hint" data-testid="code-jpl">
          {t(
            op.kind === 'product'
              ? 'code.jpl.product'
              : op.sense === 'passive'
                ? 'code.jpl.rotatePassive'
                : 'code.jpl.rotate',
          )}
        </p>
      )}
      {playing && <p className="hint">{t('code.playing')}</p>}
      {snippet ? (
        <CodeSnippetBlock snippet={snippet} />
      ) : (
        <p className="degenerate" role="note">
          {t('code.unavailable')}
        </p>
      )}
    </div>
  );
}
