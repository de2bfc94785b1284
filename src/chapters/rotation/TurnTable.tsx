import { formatDegrees, formatNumber } from '../../components/format';
import { useT } from '../../components/useT';
import { useStore } from '../../state/store';
import { ROTATION_COLORS } from './colors';
import { type RotationRow, type RotationView, type RowId, TURN_IN_PHI } from './model';
import { productName } from './names';

function expected(id: RowId): string {
  const k = TURN_IN_PHI[id];
  if (k === 0) return '0';
  const sign = k > 0 ? '+' : '\u2212';
  return `${sign}${Math.abs(k) === 1 ? '' : Math.abs(k)}φ`;
}

interface TurnTableProps {
  readonly view: RotationView;
  /** The rows to list after p, in order. */
  readonly rows: readonly Exclude<RowId, 'p'>[];
}

/**
 * A measured proof of the chapter's claims: how far each product has turned the part of p
 * perpendicular to n, and where its height along n and its scalar part went. Each product is
 * named in the reader's product convention.
 */
export function TurnTable({ view, rows }: TurnTableProps) {
  const t = useT();
  const jpl = useStore((s) => s.product === 'jpl');
  const line = (row: RotationRow, name: string, color: string | undefined) => (
    <tr key={row.id} data-testid={`turn-${row.id}`} data-turn={row.turn ?? ''}>
      <th scope="row" style={color ? { color } : undefined}>
        {name} <span className="rotation-expected">{expected(row.id)}</span>
      </th>
      <td className="mono">{row.turn === undefined ? '—' : formatDegrees(row.turn)}</td>
      <td className="mono">{formatNumber(row.along, 3)}</td>
      <td className="mono">{formatNumber(row.value.w, 3)}</td>
    </tr>
  );
  return (
    <table className="rotation-turns">
      <caption>{t('rotation.table.caption')}</caption>
      <thead>
        <tr>
          <th scope="col">{t('rotation.table.product')}</th>
          <th scope="col">{t('rotation.table.turn')}</th>
          <th scope="col">{t('rotation.table.along')}</th>
          <th scope="col">{t('rotation.table.scalar')}</th>
        </tr>
      </thead>
      <tbody>
        {line(view.rows.p, t('rotation.table.start'), undefined)}
        {rows.map((id) => line(view.rows[id], productName(id, jpl), ROTATION_COLORS[id]))}
      </tbody>
    </table>
  );
}
