import { formatNumber } from '../../components/format';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { selectDerived } from '../../state/derived';
import { useLiveState } from '../../state/live';
import { useStore } from '../../state/store';
import { type ComponentRow, componentRows, isZero } from './model';
import { useFrameStep } from './state';

/** The columns in the reader's order of the four numbers. */
const KEYS = { wxyz: ['w', 'x', 'y', 'z'], xyzw: ['x', 'y', 'z', 'w'] } as const;
const COLORS = { q: PALETTE.q, p: PALETTE.p, qp: PALETTE.product } as const;
const NAMES = { q: 'object.q', p: 'object.p', qp: 'object.qp' } as const;

/** The component table of the current state. */
export function ComponentTable() {
  const d = useLiveState(selectDerived);
  const frame = useLiveState((s) => s.frame);
  const frameStep = useFrameStep();
  return <ComponentTableView rows={componentRows(d, { frame, frameStep })} made={frameStep} />;
}

/**
 * w, x, y and z of q, p and qp in a partial frame, in the reader's order. A zero is boxed, ticked and named for
 * screen readers, so it is never told by colour alone; `data-value` keeps the exact number.
 */
export function ComponentTableView({
  rows,
  made,
}: {
  readonly rows: readonly ComponentRow[];
  readonly made: number;
}) {
  const t = useT();
  const keys = KEYS[useStore((s) => s.order)];
  return (
    <div className="frames-table-wrap">
      <table className="frames-table">
        <caption>{t('frames.tableCaption', { made })}</caption>
        <thead>
          <tr>
            <th scope="col">{t('frames.tableName')}</th>
            {keys.map((k) => (
              <th key={k} scope="col" className="mono">
                {k}
              </th>
            ))}
          </tr>
        </thead>
        <tbody>
          {rows.map(({ id, value }) => (
            <tr key={id}>
              <th scope="row" style={{ color: COLORS[id] }}>
                <span className="swatch" style={{ background: COLORS[id] }} aria-hidden="true" />{' '}
                {t(NAMES[id])}
              </th>
              {keys.map((k) => {
                const zero = isZero(value[k]);
                return (
                  <td
                    key={k}
                    className={zero ? 'mono frames-zero' : 'mono'}
                    data-testid={`cell-${id}-${k}`}
                    data-value={value[k]}
                    data-zero={zero}
                  >
                    {formatNumber(value[k])}
                    {zero && (
                      <>
                        <span aria-hidden="true"> ✓</span>
                        <span className="visually-hidden"> ({t('frames.zero')})</span>
                      </>
                    )}
                  </td>
                );
              })}
            </tr>
          ))}
        </tbody>
      </table>
      <p className="hint">{t('frames.tableLegend')}</p>
    </div>
  );
}
