import { type FormEvent, useEffect, useRef, useState } from 'react';
import type { MessageKey } from '../i18n';
import type { Parsed } from '../state/inputs';

/** Why typed text was refused: a message key and its values, translated when it is shown. */
export interface DraftError {
  readonly key: MessageKey;
  readonly vars?: Readonly<Record<string, string>>;
}

export interface Draft {
  /** The text typed and not yet applied, or null: the box shows the value. */
  readonly text: string | null;
  readonly error: DraftError | null;
  readonly inputRef: React.RefObject<HTMLInputElement | null>;
  readonly edit: (text: string) => void;
  /** Applies the typed text (on Enter, a button or leaving the box); refused text stays, with why. */
  readonly submit: (event?: FormEvent) => void;
}

/**
 * The text of a typed box beside a slider. It is applied on Enter and when the box loses focus.
 * When the value changes from elsewhere (a slider, playback, a reset) while the box is not
 * focused, the draft and its error are dropped, so the box shows the value it stands for.
 * The error is kept as a key, so it is shown in the page's language even after a switch.
 */
export function useDraft<V, U>(
  value: V,
  parse: (text: string) => Parsed<U>,
  apply: (parsed: U) => void,
): Draft {
  const [text, setText] = useState<string | null>(null);
  const [error, setError] = useState<DraftError | null>(null);
  const inputRef = useRef<HTMLInputElement | null>(null);
  const shown = useRef(value);

  useEffect(() => {
    if (Object.is(shown.current, value)) return;
    shown.current = value;
    if (document.activeElement === inputRef.current) return;
    // Only a draft that exists is dropped: a slider's every input is committed at once, and an
    // update answered to each commit would count as nested, which React stops after 50.
    if (text !== null) setText(null);
    if (error !== null) setError(null);
  }, [value, text, error]);

  const submit = (event?: FormEvent) => {
    event?.preventDefault();
    if (text === null) return;
    const parsed = parse(text);
    if (parsed.ok) {
      setError(null);
      setText(null);
      apply(parsed.value);
    } else {
      setError(parsed.vars ? { key: parsed.error, vars: parsed.vars } : { key: parsed.error });
    }
  };

  return { text, error, inputRef, edit: setText, submit };
}
