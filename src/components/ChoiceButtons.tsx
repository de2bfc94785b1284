import type { ReactNode } from 'react';

interface ChoiceButtonsProps<T extends string> {
  /** The group's name, shown as its legend. */
  readonly legend: string;
  readonly choices: readonly T[];
  /** The choice pressed now, or null when none is (a switch half-way along steps). */
  readonly chosen: T | null;
  readonly onChoose: (choice: T) => void;
  readonly label: (choice: T) => string;
  /** The fieldset's class, for its place in the panel. */
  readonly className?: string;
  /** Let the buttons wrap onto more rows where the panel is narrow. */
  readonly wrap?: boolean;
  /** A hint under the buttons. */
  readonly children?: ReactNode;
}

/**
 * One choice of a few, as a row of toggle buttons in a named group: the chosen one is pressed
 * (aria-pressed), so assistive technology reads the group, each choice and which one holds.
 */
export function ChoiceButtons<T extends string>(props: ChoiceButtonsProps<T>) {
  const { legend, choices, chosen, onChoose, label, className, wrap = true, children } = props;
  return (
    <fieldset className={className}>
      <legend className="control-label">{legend}</legend>
      <div className={wrap ? 'button-row wrap' : 'button-row'}>
        {choices.map((id) => (
          <button key={id} type="button" aria-pressed={id === chosen} onClick={() => onChoose(id)}>
            {label(id)}
          </button>
        ))}
      </div>
      {children}
    </fieldset>
  );
}
