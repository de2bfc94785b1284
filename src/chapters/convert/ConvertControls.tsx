import { useId, useRef, useState } from 'react';
import { ChoiceButtons } from '../../components/ChoiceButtons';
import { formatNumber, withDecimalSeparator } from '../../components/format';
import { useT } from '../../components/useT';
import type { Lang } from '../../i18n';
import { parseRotation, type RefusalReason } from '../../quaternion';
import { resetView } from '../../scene/view';
import { useStore } from '../../state/store';
import { convertModel } from './model';
import {
  MAX_TEXT,
  ORDER_CHOICES,
  type OrderChoice,
  setOrder,
  setPastedText,
  useConvert,
} from './state';
import type { ConvertMessageKey } from './texts.en';

const ORDER_LABELS = {
  auto: 'convert.order.auto',
  wxyz: 'convert.order.wxyz',
  xyzw: 'convert.order.xyzw',
} as const;

/** Texts to try, each a form the converter reads. */
const EXAMPLES: readonly { readonly id: string; readonly text: string }[] = [
  { id: 'three', text: 'new THREE.Quaternion(0.1, 0.2, 0.3, 0.927)' },
  { id: 'eigen', text: 'Eigen::Quaterniond q(0.927, 0.1, 0.2, 0.3);' },
  { id: 'bare', text: '0.5 0.5 0.5 0.5' },
  { id: 'axisAngle', text: 'axis 0 0 1 angle 90' },
  { id: 'matrix', text: '[[0, -1, 0], [1, 0, 0], [0, 0, 1]]' },
  { id: 'euler', text: 'euler ZYX intrinsic 30 20 10' },
];

/** The message of a refusal, in the page's language. */
export function refusalText(
  t: (key: ConvertMessageKey, vars?: Record<string, string>) => string,
  reason: RefusalReason,
  lang: Lang,
): string {
  switch (reason.code) {
    case 'notNumbers':
    case 'nonFinite':
      return t(`convert.refuse.${reason.code}`, { fragment: reason.fragment });
    case 'wrongCount':
      // Each form says how many numbers it takes; `expected` is what the parser counted on.
      return t(`convert.refuse.wrongCount.${reason.kind ?? 'any'}`, {
        count: String(reason.count),
      });
    case 'unknownOrder':
      return t(reason.given === null ? 'convert.refuse.noOrder' : 'convert.refuse.unknownOrder', {
        given: reason.given ?? '',
        known: reason.known.join(', '),
      });
    case 'notOrthonormal':
      return t('convert.refuse.notOrthonormal', {
        error: withDecimalSeparator(reason.error.toPrecision(2), lang),
        tolerance: withDecimalSeparator(String(reason.tolerance), lang),
      });
    case 'reflection':
      return t('convert.refuse.reflection', {
        determinant: formatNumber(reason.determinant, 3, lang),
      });
    default:
      return t(`convert.refuse.${reason.code}`);
  }
}

/**
 * The paste box (read when the reader presses Enter, Read or leaves it; a text that is not a
 * rotation is refused with the reason and changes nothing), the order of four bare numbers,
 * texts to try, and the view's reset.
 */
export function ConvertControls() {
  const t = useT();
  const lang = useStore((s) => s.lang);
  // Four bare numbers "as read" follow the order chosen under Conventions.
  const readerOrder = useStore((s) => s.order);
  const id = useId();
  const text = useConvert((s) => s.text);
  const order = useConvert((s) => s.order);
  const orderOpen = useConvert((s) => convertModel(s)?.orderOpen ?? false);
  const [draft, setDraft] = useState<string | null>(null);
  const [error, setError] = useState<string | null>(null);
  const box = useRef<HTMLTextAreaElement>(null);

  const read = (value: string) => {
    if (value.length > MAX_TEXT) {
      setError(t('convert.refuse.tooLong', { max: String(MAX_TEXT) }));
      return;
    }
    const result = parseRotation(value);
    if (!result.ok) {
      setError(refusalText(t, result.reason, lang));
      return;
    }
    setError(null);
    setDraft(null);
    setPastedText(value);
  };

  return (
    <>
      <form
        className="convert-form"
        onSubmit={(e) => {
          e.preventDefault();
          read(draft ?? text);
        }}
      >
        <label className="control-label" htmlFor={`${id}-text`}>
          {t('convert.box.label')}
        </label>
        <textarea
          ref={box}
          id={`${id}-text`}
          className="convert-text"
          // What is pasted is code: not to be translated, its decimal point kept.
          translate="no"
          rows={3}
          spellCheck={false}
          value={draft ?? text}
          aria-invalid={error !== null}
          aria-describedby={error ? `${id}-error` : `${id}-hint`}
          onChange={(e) => setDraft(e.currentTarget.value)}
          onKeyDown={(e) => {
            // Enter reads; Shift+Enter breaks the line (a matrix can be pasted row by row).
            if (e.key === 'Enter' && !e.shiftKey) {
              e.preventDefault();
              read(e.currentTarget.value);
            }
          }}
        />
        <div className="button-row wrap">
          <button type="submit">{t('convert.box.read')}</button>
        </div>
        {error ? (
          <div id={`${id}-error`} role="alert" className="input-error">
            {error}
          </div>
        ) : (
          <p id={`${id}-hint`} className="hint">
            {t('convert.box.hint')}
          </p>
        )}
      </form>
      {orderOpen && (
        <ChoiceButtons<OrderChoice>
          className="convert-order"
          legend={t('convert.order.legend')}
          choices={ORDER_CHOICES}
          chosen={order}
          onChoose={setOrder}
          label={(choice) => t(ORDER_LABELS[choice])}
        >
          <p className="hint">
            {t('convert.order.hint', { order: t(`conv.order.short.${readerOrder}`) })}
          </p>
        </ChoiceButtons>
      )}
      <fieldset className="convert-examples">
        <legend className="control-label">{t('convert.examples')}</legend>
        <div className="button-row wrap">
          {EXAMPLES.map((example) => (
            <button
              key={example.id}
              type="button"
              className="mono"
              onClick={() => {
                setError(null);
                setDraft(null);
                setPastedText(example.text);
              }}
            >
              <code>{example.text}</code>
            </button>
          ))}
        </div>
      </fieldset>
      <div className="button-row wrap">
        <button type="button" onClick={resetView}>
          {t('control.resetView')}
        </button>
      </div>
    </>
  );
}
