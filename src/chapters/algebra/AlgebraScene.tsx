import { jplProduct } from '../../components/QuatReadout';
import { useT } from '../../components/useT';
import { add, vectorPart, ZERO3 } from '../../quaternion';
import { AxisLine } from '../../scene/AxisLine';
import { CoordinateAxes } from '../../scene/CoordinateAxes';
import { PALETTE } from '../../scene/palette';
import { useStore } from '../../state/store';
import { ArrowFrom } from './ArrowFrom';
import { ALGEBRA_COLORS as C } from './colors';
import { BASIS_ROTATION, termsOf, turnedBasis } from './model';
import { useAlgebra } from './state';
import { TipMarker } from './TipMarker';

/**
 * (5.2): the three vector terms of uv laid head to tail, and their sum vec(uv) from the origin
 * (named vec(v ⊗ u) under JPL's product).
 */
function ProductArrows() {
  const t = useT();
  const jpl = useStore((st) => st.product === 'jpl');
  return (
    <>
      <ArrowFrom
        thin
        color={PALETTE.q}
        label={t('algebra.scene.u')}
        pick={(d) => ({ from: ZERO3, vector: vectorPart(d.q) })}
      />
      <ArrowFrom
        thin
        color={PALETTE.p}
        label={t('algebra.scene.v')}
        pick={(d) => ({ from: ZERO3, vector: vectorPart(d.p) })}
      />
      <ArrowFrom
        color={C.u0v}
        label="u₀v"
        pick={(d) => ({ from: ZERO3, vector: termsOf(d).u0v })}
      />
      <ArrowFrom
        color={C.v0u}
        label="v₀u"
        pick={(d) => ({ from: termsOf(d).u0v, vector: termsOf(d).v0u })}
      />
      <ArrowFrom
        labelAt="middle"
        color={C.cross}
        label="[u, v]"
        pick={(d) => {
          const terms = termsOf(d);
          return { from: add(terms.u0v, terms.v0u), vector: terms.cross };
        }}
      />
      <ArrowFrom
        color={PALETTE.product}
        label={jpl ? `vec(${jplProduct('u', 'v')})` : t('algebra.scene.uv')}
        pick={(d) => ({ from: ZERO3, vector: vectorPart(termsOf(d).sum) })}
      />
    </>
  );
}

/**
 * (4.1.7–4.1.10): i, j, k turned towards i′, j′, k′, with the computed product i′j′ on k′
 * (named j′ ⊗ i′ under JPL's product).
 */
function BasisArrows() {
  const t = useT();
  const jpl = useStore((st) => st.product === 'jpl');
  return (
    <>
      <AxisLine
        color={PALETTE.axis}
        label={t('algebra.scene.axis')}
        pick={() => ({ axis: BASIS_ROTATION.axis, halfLength: 1.25, emphasis: false })}
      />
      <ArrowFrom
        color={C.iPrime}
        label="i′"
        pick={(_d, _s, a) => ({ from: ZERO3, vector: turnedBasis(a.turn).i })}
      />
      <ArrowFrom
        color={C.jPrime}
        label="j′"
        pick={(_d, _s, a) => ({ from: ZERO3, vector: turnedBasis(a.turn).j })}
      />
      <ArrowFrom
        color={C.kPrime}
        label="k′"
        pick={(_d, _s, a) => ({ from: ZERO3, vector: turnedBasis(a.turn).k })}
      />
      <TipMarker
        color={PALETTE.product}
        label={jpl ? 'j′ ⊗ i′' : 'i′j′'}
        pick={(a) => vectorPart(turnedBasis(a.turn).product)}
      />
    </>
  );
}

/** The 3D picture of the algebra chapter: the product formula, or the rotated basis. */
export function AlgebraScene() {
  const view = useAlgebra((s) => s.view);
  const axes = useStore((s) => s.show.axes);
  return (
    <>
      <CoordinateAxes visible={axes} />
      {view === 'product' ? <ProductArrows /> : <BasisArrows />}
    </>
  );
}
