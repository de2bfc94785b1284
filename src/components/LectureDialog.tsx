import { useId, useRef, useState } from 'react';
import type { MessageKey } from '../i18n';
import { type ChapterId, isChapterId } from '../state/chapters';
import {
  type LectureStep,
  MAX_STEP_NOTE,
  MAX_STEP_TITLE,
  moveItem,
  readStep,
  writeStep,
} from '../state/lectureSteps';
import {
  addCurrentToSequence,
  clearSequence,
  goToStep,
  setPresenting,
  usePresenter,
} from '../state/presenter';
import { setSequence, useStore } from '../state/store';
import { currentLink, flushLink } from '../state/sync';
import { MAX_LECTURE_STATES, MAX_SEQUENCE_LENGTH } from '../state/url';
import { copyText } from './clipboard';
import { useT } from './useT';
import './LectureDialog.css';

interface LectureDialogProps {
  readonly dialog: React.RefObject<HTMLDialogElement | null>;
  /** True from showModal() until the dialog's close event. */
  readonly open: boolean;
  readonly onClose: () => void;
  /** Opens the Embed dialog (for the lecture: the embed carries the sequence). */
  readonly onEmbed: () => void;
  readonly titleOf: (id: ChapterId) => MessageKey;
}

/** The characters the sequence takes in the link, as the link's reader counts them. */
const sequenceLength = (links: readonly string[]) => links.join('|').length;

/**
 * The lecture builder: the states collected for a lecture, each with a title and a note, which
 * can be reordered, shown and removed; and the lecture's link, embed and presenter mode, so that
 * a lecturer never writes `seq=` by hand. A native <dialog>, like the Embed dialog.
 */
export function LectureDialog({ dialog, open, onClose, onEmbed, titleOf }: LectureDialogProps) {
  const t = useT();
  const id = useId();
  return (
    <dialog
      ref={dialog}
      className="lecture-dialog"
      aria-labelledby={`${id}-title`}
      onClose={onClose}
    >
      <h2 id={`${id}-title`}>{t('lecture.title')}</h2>
      {open && (
        <LectureEditor close={() => dialog.current?.close()} onEmbed={onEmbed} titleOf={titleOf} />
      )}
    </dialog>
  );
}

function LectureEditor({
  close,
  onEmbed,
  titleOf,
}: {
  readonly close: () => void;
  readonly onEmbed: () => void;
  readonly titleOf: (id: ChapterId) => MessageKey;
}) {
  const t = useT();
  const sequence = useStore((s) => s.sequence);
  const shown = usePresenter((s) => s.index);
  const [problem, setProblem] = useState<MessageKey | null>(null);
  const [copied, setCopied] = useState<MessageKey | null>(null);
  const [confirmClear, setConfirmClear] = useState(false);
  const list = useRef<HTMLOListElement>(null);
  const used = sequenceLength(sequence);
  const full = sequence.length >= MAX_LECTURE_STATES;

  /** Writes the new sequence, unless the link could not carry it. */
  const write = (next: readonly string[]): boolean => {
    if (sequenceLength(next) > MAX_SEQUENCE_LENGTH) {
      setProblem('lecture.tooLong');
      return false;
    }
    setProblem(null);
    setSequence(next);
    return true;
  };

  const edit = (index: number, step: LectureStep): boolean =>
    write(sequence.map((link, i) => (i === index ? writeStep(step, false) : link)));

  // The row moves with its step, so the button pressed keeps the focus, and a step can be moved
  // several places in a row. At the top or bottom that button is disabled: the focus goes to
  // the row's other move button.
  const move = (from: number, to: number) => {
    if (!write(moveItem(sequence, from, to))) return;
    if (to === 0 || to === sequence.length - 1) {
      const other = to === 0 ? 'down' : 'up';
      requestAnimationFrame(() =>
        list.current
          ?.querySelector<HTMLButtonElement>(`li:nth-child(${to + 1}) [data-move="${other}"]`)
          ?.focus(),
      );
    }
  };

  return (
    <>
      <p className="hint">{t('lecture.intro')}</p>
      {sequence.length === 0 ? (
        <p>{t('lecture.empty')}</p>
      ) : (
        <ol ref={list} className="lecture-steps">
          {sequence.map((link, index) => {
            const step = readStep(link);
            // A row is known by its state (and which of equal states it is), not by its place
            // or its title: it stays the same row while it is moved and while its words are typed.
            const nth = sequence
              .slice(0, index)
              .filter((l) => readStep(l).state === step.state).length;
            const chapter = new URLSearchParams(step.state).get('ch') ?? '';
            return (
              <StepEditor
                key={`${step.state}#${nth}`}
                index={index}
                count={sequence.length}
                step={step}
                current={index === shown}
                chapterTitle={isChapterId(chapter) ? t(titleOf(chapter)) : chapter}
                onEdit={(next) => edit(index, next)}
                onMove={(to) => move(index, to)}
                onShow={() => goToStep(index)}
                onRemove={() => write(sequence.filter((_, i) => i !== index))}
              />
            );
          })}
        </ol>
      )}
      <p className="hint" aria-live="polite">
        {t('lecture.budget', {
          steps: sequence.length,
          maxSteps: MAX_LECTURE_STATES,
          used,
          max: MAX_SEQUENCE_LENGTH,
        })}
      </p>
      {problem && (
        <p role="alert" className="input-error">
          {t(problem, { max: MAX_SEQUENCE_LENGTH })}
        </p>
      )}
      <div className="button-row wrap">
        <button
          type="button"
          disabled={full}
          onClick={() => setProblem(addCurrentToSequence() ? null : 'lecture.tooLong')}
        >
          {full ? t('share.lectureFull', { max: MAX_LECTURE_STATES }) : t('lecture.add')}
        </button>
        <button
          type="button"
          disabled={sequence.length === 0}
          onClick={async () => {
            flushLink();
            setCopied((await copyText(currentLink())) ? 'share.linkCopied' : 'share.copyFailed');
          }}
        >
          {t('lecture.copyLink')}
        </button>
        <button type="button" disabled={sequence.length === 0} onClick={onEmbed}>
          {t('lecture.embed')}
        </button>
        <button
          type="button"
          disabled={sequence.length === 0}
          onClick={() => {
            close();
            setPresenting(true);
          }}
        >
          {t('lecture.present')}
        </button>
        <button
          type="button"
          disabled={sequence.length === 0}
          onClick={() => {
            if (!confirmClear) {
              setConfirmClear(true);
              return;
            }
            setConfirmClear(false);
            clearSequence();
          }}
          onBlur={() => setConfirmClear(false)}
        >
          {confirmClear ? t('lecture.clearConfirm') : t('share.clearSteps')}
        </button>
        <button type="button" onClick={close}>
          {t('share.close')}
        </button>
      </div>
      <span className="share-status" role="status">
        {copied && t(copied)}
      </span>
    </>
  );
}

interface StepEditorProps {
  readonly index: number;
  readonly count: number;
  readonly step: LectureStep;
  readonly current: boolean;
  readonly chapterTitle: string;
  readonly onEdit: (step: LectureStep) => boolean;
  readonly onMove: (to: number) => void;
  readonly onShow: () => void;
  readonly onRemove: () => void;
}

/** One step: its chapter, its title and note (kept as typed), and its buttons. */
function StepEditor({
  index,
  count,
  step,
  current,
  chapterTitle,
  onEdit,
  onMove,
  onShow,
  onRemove,
}: StepEditorProps) {
  const t = useT();
  const id = useId();
  // As typed: the link keeps them tidy, and a title being typed keeps its last blank.
  const [title, setTitle] = useState(step.title);
  const [note, setNote] = useState(step.note);
  const n = index + 1;
  return (
    <li className="lecture-step" aria-current={current ? 'step' : undefined}>
      <div className="lecture-step-head">
        <span className="lecture-step-chapter">{chapterTitle}</span>
        <div className="button-row">
          <button type="button" onClick={onShow} aria-label={t('lecture.showStep', { n })}>
            {t('lecture.show')}
          </button>
          <button
            type="button"
            data-move="up"
            disabled={index === 0}
            onClick={() => onMove(index - 1)}
            aria-label={t('lecture.moveUp', { n })}
          >
            ↑
          </button>
          <button
            type="button"
            data-move="down"
            disabled={index === count - 1}
            onClick={() => onMove(index + 1)}
            aria-label={t('lecture.moveDown', { n })}
          >
            ↓
          </button>
          <button type="button" onClick={onRemove} aria-label={t('lecture.remove', { n })}>
            ✕
          </button>
        </div>
      </div>
      <label htmlFor={`${id}-title`} className="control-label">
        {t('lecture.stepTitle', { n })}
      </label>
      <input
        id={`${id}-title`}
        className="number-input lecture-title"
        maxLength={MAX_STEP_TITLE}
        value={title}
        onChange={(e) => {
          const next = e.currentTarget.value;
          if (onEdit({ ...step, title: next, note })) setTitle(next);
        }}
      />
      <label htmlFor={`${id}-note`} className="control-label">
        {t('lecture.stepNote', { n })}
      </label>
      <textarea
        id={`${id}-note`}
        className="lecture-note"
        rows={2}
        maxLength={MAX_STEP_NOTE}
        value={note}
        onChange={(e) => {
          const next = e.currentTarget.value;
          if (onEdit({ ...step, title, note: next })) setNote(next);
        }}
      />
    </li>
  );
}
