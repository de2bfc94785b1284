import { Prose } from '../../components/Prose';
import { useT } from '../../components/useT';

/** What to try, what the rings show, why the lock happens, and why quaternions avoid it. */
export function EulerText() {
  const t = useT();
  return (
    <div className="explanation">
      <p>
        <Prose text={t('euler.try')} />
      </p>
      <p>
        <Prose text={t('euler.rings')} />
      </p>
      <p>
        <Prose text={t('euler.why')} />
      </p>
      <p>
        <Prose text={t('euler.orders')} />
      </p>
      <p>
        <Prose text={t('euler.quaternion')} />
      </p>
    </div>
  );
}
