import type { MessageKey } from '../i18n';
import { SHORTCUTS } from './shortcuts';
import { useT } from './useT';
import './ShortcutOverlay.css';

/** How the page is used with a pointer or a finger, in the order a newcomer meets it. */
const HOW_TO: readonly MessageKey[] = [
  'help.orbit',
  'help.handle',
  'help.controls',
  'help.play',
  'help.share',
  'help.language',
];

/**
 * The `?` overlay, in a native <dialog> (Escape closes it): how to use the page, and the list
 * of keyboard shortcuts beside it.
 */
export function ShortcutOverlay({
  dialog,
}: {
  readonly dialog: React.RefObject<HTMLDialogElement | null>;
}) {
  const t = useT();
  return (
    <dialog ref={dialog} className="shortcut-dialog" aria-labelledby="help-title">
      <h2 id="help-title">{t('help.title')}</h2>
      <div className="help-columns">
        <ul className="help-list">
          {HOW_TO.map((key) => (
            <li key={key}>{t(key)}</li>
          ))}
        </ul>
        <section aria-labelledby="shortcuts-title">
          <h3 id="shortcuts-title">{t('keys.title')}</h3>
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
        </section>
      </div>
      <button type="button" onClick={() => dialog.current?.close()}>
        {t('share.close')}
      </button>
    </dialog>
  );
}
