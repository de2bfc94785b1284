import { useEffect, useRef, useState } from 'react';
import {
  basisQuat,
  type ComponentOrder,
  fromVector,
  type ProductConvention,
  product,
  quat,
  type RotationSense,
  sandwich,
  toComponents,
  vectorPart,
} from '../quaternion';
import {
  COMPONENT_ORDERS,
  PRODUCT_CONVENTIONS,
  ROTATION_SENSES,
  setConventions,
  useStore,
} from '../state/store';
import { ChoiceButtons } from './ChoiceButtons';
import { formatTuple } from './format';
import { Prose } from './Prose';
import { useT } from './useT';
import './ConventionsMenu.css';

/** 90° about z: the quaternion of the panel's rotation check. */
const QUARTER_TURN_Z = quat(Math.SQRT1_2, 0, 0, Math.SQRT1_2);
const X_AXIS = { x: 1, y: 0, z: 0 };

/** A unit's or product's name with its sign: "k", "−k". */
function signedName(q: { w: number; x: number; y: number; z: number }): string {
  const [name, value] =
    q.x !== 0 ? ['i', q.x] : q.y !== 0 ? ['j', q.y] : q.z !== 0 ? ['k', q.z] : ['1', q.w];
  return value < 0 ? `−${name}` : name;
}

/** What the panel's checks give in the conventions chosen, from the core. */
export function conventionChecks(
  order: ComponentOrder,
  convention: ProductConvention,
  sense: RotationSense,
) {
  const i = basisQuat('i');
  const j = basisQuat('j');
  const ij = product(i, j, convention);
  const turned = vectorPart(sandwich(QUARTER_TURN_Z, fromVector(X_AXIS), sense, convention));
  return {
    i: toComponents(i, order),
    j: toComponents(j, order),
    ij: toComponents(ij, order),
    ijName: signedName(ij),
    q: toComponents(QUARTER_TURN_Z, order),
    turned: [turned.x, turned.y, turned.z],
  };
}

/**
 * The reader's conventions (DESIGN.md, item 14): the order of the four numbers, Hamilton's
 * product or JPL's, active or passive, with two checks a reader can run in their own library:
 * i times j, and x turned 90° about z. A disclosure in the header, or on a phone, whose header
 * is full, above the chapter's readouts (`inPanel`), where its summary is in words. Escape
 * or a click outside closes it.
 */
export function ConventionsMenu({ inPanel = false }: { readonly inPanel?: boolean }) {
  const t = useT();
  const order = useStore((s) => s.order);
  const convention = useStore((s) => s.product);
  const sense = useStore((s) => s.sense);
  const menu = useRef<HTMLDetailsElement>(null);
  // Closed, the panel is not built: nothing of it costs the first frame.
  const [open, setOpen] = useState(false);
  useEffect(() => {
    const onPointer = (event: PointerEvent) => {
      const details = menu.current;
      if (details?.open && !details.contains(event.target as Node)) details.open = false;
    };
    document.addEventListener('pointerdown', onPointer);
    return () => document.removeEventListener('pointerdown', onPointer);
  }, []);
  const check = conventionChecks(order, convention, sense);
  const tuple = (values: readonly number[]) => formatTuple(values, 0);
  const names = order === 'wxyz' ? '(w, x, y, z)' : '(x, y, z, w)';
  const dot = convention === 'jpl' ? ' ⊗ ' : '·';
  const summary = t('conv.summary', {
    order: t(`conv.order.short.${order}`),
    product: t(`conv.product.short.${convention}`),
    sense: t(`conv.sense.short.${sense}`),
  });
  return (
    <details
      ref={menu}
      className={inPanel ? 'conventions-menu in-panel' : 'conventions-menu'}
      onToggle={(event) => setOpen((event.currentTarget as HTMLDetailsElement).open)}
      onKeyDown={(event) => {
        if (event.key !== 'Escape' || !menu.current?.open) return;
        event.stopPropagation();
        menu.current.open = false;
        menu.current.querySelector('summary')?.focus();
      }}
    >
      <summary className="menu-summary" title={summary}>
        {inPanel && <span aria-hidden="true">{summary}</span>}
        <span aria-hidden="true" className="mono conventions-glyph" hidden={inPanel}>
          {`${order} · ${convention === 'jpl' ? 'ij=−k' : 'ij=k'}`}
        </span>
        <span className="visually-hidden">{summary}</span>
      </summary>
      {open && (
        <div className="conventions-panel" data-testid="conventions-panel">
          <h2>{t('conv.title')}</h2>
          <ChoiceButtons
            legend={t('conv.order.legend')}
            choices={COMPONENT_ORDERS}
            chosen={order}
            onChoose={(o) => setConventions({ order: o })}
            label={(o) => t(`conv.order.${o}`)}
          >
            <p className="hint">{t('conv.order.hint')}</p>
          </ChoiceButtons>
          <ChoiceButtons
            legend={t('conv.product.legend')}
            choices={PRODUCT_CONVENTIONS}
            chosen={convention}
            onChoose={(c) => setConventions({ product: c })}
            label={(c) => t(`conv.product.${c}`)}
          >
            <p className="hint">{t('conv.product.hint')}</p>
          </ChoiceButtons>
          <ChoiceButtons
            legend={t('conv.sense.legend')}
            choices={ROTATION_SENSES}
            chosen={sense}
            onChoose={(s) => setConventions({ sense: s })}
            label={(s) => t(`conv.sense.${s}`)}
          >
            <p className="hint">{t('conv.sense.hint')}</p>
          </ChoiceButtons>
          <section className="conventions-check" aria-labelledby="conventions-check-title">
            <h3 id="conventions-check-title">{t('conv.check.title')}</h3>
            <dl className="mono" data-testid="conventions-check">
              <div>
                <dt>i</dt>
                <dd>{`${names} = ${tuple(check.i)}`}</dd>
              </div>
              <div>
                <dt>j</dt>
                <dd>{`${names} = ${tuple(check.j)}`}</dd>
              </div>
              <div data-testid="conventions-ij">
                <dt>{`i${dot}j = ${check.ijName}`}</dt>
                <dd>{`${names} = ${tuple(check.ij)}`}</dd>
              </div>
            </dl>
            <p className="hint">
              <Prose text={t('conv.check.product')} />
            </p>
            <p className="hint" data-testid="conventions-turn">
              {t('conv.check.turn', {
                q: `${names} = ${formatTuple(check.q, 4)}`,
                result: formatTuple(check.turned, 0),
              })}
            </p>
          </section>
        </div>
      )}
    </details>
  );
}
