import { usePageStatus } from '../state/status';
import { useT } from './useT';

/** Says when a new version is ready, and when the 3D picture is being restored. */
export function StatusNotice() {
  const t = useT();
  const { updateReady, contextLost } = usePageStatus();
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
    </>
  );
}
