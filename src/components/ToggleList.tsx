import type { MessageKey } from '../i18n';
import { setToggle, type ToggleId, useStore } from '../state/store';
import { useT } from './useT';

interface ToggleListProps {
  readonly items: readonly { readonly id: ToggleId; readonly label: MessageKey }[];
}

/** Show/hide checkboxes for the objects of a scene. */
export function ToggleList({ items }: ToggleListProps) {
  const t = useT();
  const show = useStore((s) => s.show);
  return (
    <fieldset className="toggles">
      <legend className="control-label">{t('control.show')}</legend>
      {items.map(({ id, label }) => (
        <label key={id} className="toggle">
          <input
            type="checkbox"
            checked={show[id]}
            onChange={(e) => setToggle(id, e.currentTarget.checked)}
          />
          {t(label)}
        </label>
      ))}
    </fieldset>
  );
}
