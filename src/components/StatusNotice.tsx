import { usePageStatus } from '../state/status';
import { useT } from './useT';

/**
 * Says when a new version is ready, when the 3D picture is being restored, and when a part of
 * the page failed to load and is being tried again.
 */
export function StatusNotice() {
  const t = useT();
  const { updateReady, contextLost, retrying } = usePageStatus();
  return (
    <>
      {updateReady && (
        <div className="notice" role="status">
          <span>{t('app.updateReady')}</span>
          <button type="button" onClick={() => window.location.reload()}>
            {t('app.reload')}
          </button>
        </div>
      )}
      {contextLost && (
        <div className="notice" role="status">
          <span>{t('app.contextLost')}</span>
        </div>
      )}
      {retrying > 0 && (
        <div className="notice" role="status">
          <span>{t('app.retrying')}</span>
        </div>
      )}
    </>
  );
}
