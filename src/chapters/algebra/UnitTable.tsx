import { useId } from 'react';
import { useT } from '../../components/useT';
import { BASIS_UNITS, type BasisUnit, unitProductIn } from '../../quaternion';
import { useStore } from '../../state/store';
import { setAlgebra, useAlgebra } from './state';
import { formatSignedUnit, formatUnitProduct, signRule } from './unitText';

function UnitPicker({ which, legend }: { which: 'row' | 'column'; legend: string }) {
  const name = useId();
  const value = useAlgebra((s) => s[which]);
  const locked = useStore((s) => s.locked);
  return (
    <fieldset className="algebra-picker" disabled={locked}>
      <legend className="control-label">{legend}</legend>
      {BASIS_UNITS.map((u) => (
        <label key={u} className="algebra-unit-choice">
          <input
            type="radio"
            name={name}
            value={u}
            checked={value === u}
            onChange={() => setAlgebra({ [which]: u })}
          />
          <span>{u}</span>
        </label>
      ))}
    </fieldset>
  );
}

/**
 * The multiplication table (4.1): pick the left factor (row) and the right factor (column)
 * with the two radio groups, or click a cell. Every entry is read from the core's product, in
 * the reader's convention: Hamilton's row · column, or JPL's row ⊗ column (Hamilton's
 * column · row), whose caption then says so on screen.
 */
export function UnitTable() {
  const t = useT();
  const row = useAlgebra((s) => s.row);
  const column = useAlgebra((s) => s.column);
  const convention = useStore((s) => s.product);
  const jpl = convention === 'jpl';
  const product = unitProductIn(row, column, convention);
  const pick = (r: BasisUnit, c: BasisUnit) => setAlgebra({ row: r, column: c });
  const locked = useStore((s) => s.locked);
  return (
    <div className="algebra-table-figure">
      <div className="algebra-pickers">
        <UnitPicker which="row" legend={t('algebra.table.row')} />
        <UnitPicker which="column" legend={t('algebra.table.column')} />
      </div>
      <table className="algebra-table">
        {jpl ? (
          <caption className="algebra-table-caption">
            {t('algebra.table.captionJpl')}
            {/* Heard, not shown: the table is narrow, and its corner already shows ⊗. */}
            <span className="visually-hidden">{` ${t('algebra.table.captionJplHow')}`}</span>
          </caption>
        ) : (
          <caption className="visually-hidden">{t('algebra.table.caption')}</caption>
        )}
        <thead>
          <tr>
            <th scope="col" aria-label={t('algebra.table.corner')}>
              {jpl ? '⊗' : '×'}
            </th>
            {BASIS_UNITS.map((c) => (
              <th key={c} scope="col" className={c === column ? 'algebra-picked' : undefined}>
                {c}
              </th>
            ))}
          </tr>
        </thead>
        <tbody>
          {BASIS_UNITS.map((r) => (
            <tr key={r}>
              <th scope="row" className={r === row ? 'algebra-picked' : undefined}>
                {r}
              </th>
              {BASIS_UNITS.map((c) => {
                const cell = unitProductIn(r, c, convention);
                const picked = r === row && c === column;
                return (
                  <td key={c} className={cell.sign < 0 ? 'algebra-negative' : undefined}>
                    <button
                      type="button"
                      tabIndex={-1}
                      aria-pressed={picked}
                      disabled={locked}
                      aria-label={formatUnitProduct(r, c, convention)}
                      onClick={() => pick(r, c)}
                    >
                      {formatSignedUnit(cell)}
                    </button>
                  </td>
                );
              })}
            </tr>
          ))}
        </tbody>
      </table>
      <div className="algebra-pick" aria-live="polite">
        <p
          className="algebra-pick-product"
          data-testid="algebra-pick"
          data-sign={product.sign}
          data-unit={product.unit}
        >
          {formatUnitProduct(row, column, convention)}
        </p>
        <p className="hint">
          {t(signRule(row, column, convention))}{' '}
          {row !== column &&
            row !== '1' &&
            column !== '1' &&
            t('algebra.rule.swapped', { swapped: formatUnitProduct(column, row, convention) })}
        </p>
      </div>
    </div>
  );
}
