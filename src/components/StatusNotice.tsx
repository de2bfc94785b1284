import { usePageStatus } from '../state/status';
import { useT } from './useT';

/**
 * Says when a new version is ready, when the 3D picture is being restored, when a part of the
 * page failed to load and is being tried again, and (once) when a choice cannot be remembered
 * here.
 */
export function StatusNotice() {
  const t = useT();
  const { updateReady, contextLost, retrying, storageBlocked } = usePageStatus();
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
      {storageBlocked === 'say' && (
        <div className="notice" role="status">
          <span>{t('app.storageBlocked')}</span>
          <button type="button" onClick={() => usePageStatus.setState({ storageBlocked: 'said' })}>
            {t('app.dismiss')}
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
