import { usePageStatus } from '../state/status';
import { useT } from './useT';

/**
 * Says when a new version is ready, when the 3D picture is being restored, when a part of the
 * page failed to load and is being tried again (offering a reload once it has failed a few
 * times), and (once) when a choice cannot be remembered here.
 */
export function StatusNotice() {
  const t = useT();
  const { updateReady, contextLost, retrying, stuck, storageBlocked } = usePageStatus();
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
          {/* Tried again and again in vain (some browsers never fetch a failed import again):
              a reload fetches it, and the link brings the view back. */}
          <span>{t(stuck > 0 ? 'app.retryingStuck' : 'app.retrying')}</span>
          {stuck > 0 && (
            <button type="button" onClick={() => window.location.reload()}>
              {t('app.reload')}
            </button>
          )}
        </div>
      )}
    </>
  );
}
