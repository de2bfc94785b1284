import { SHORTCUTS } from './shortcuts';
import { useT } from './useT';
import './ShortcutOverlay.css';

/** The list of keyboard shortcuts, in a native <dialog> (Escape closes it). */
export function ShortcutOverlay({
  dialog,
}: {
  readonly dialog: React.RefObject<HTMLDialogElement | null>;
}) {
  const t = useT();
  return (
    <dialog ref={dialog} className="shortcut-dialog" aria-labelledby="shortcuts-title">
      <h2 id="shortcuts-title">{t('keys.title')}</h2>
      <table>
        <tbody>
          {SHORTCUTS.map((s) => (
            <tr key={s.label}>
              <th scope="row">
                <kbd>{s.label}</kbd>
              </th>
              <td>{t(s.what)}</td>
            </tr>
          ))}
        </tbody>
      </table>
      <button type="button" onClick={() => dialog.current?.close()}>
        {t('share.close')}
      </button>
    </dialog>
  );
}
