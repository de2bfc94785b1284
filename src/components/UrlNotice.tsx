import { dismissUrlIssues, useStore } from '../state/store';
import { useT } from './useT';

/** Names the parameters of the link that were ignored, and why. */
export function UrlNotice() {
  const t = useT();
  const issues = useStore((s) => s.urlIssues);
  if (issues.length === 0) return null;
  const list = issues.map((i) => `${i.param} (${t(i.reason, i.vars)})`).join('; ');
  return (
    <div className="notice" role="status">
      <span>{t('app.urlNotice', { list })}</span>
      <button type="button" onClick={dismissUrlIssues}>
        {t('app.dismiss')}
      </button>
    </div>
  );
}
