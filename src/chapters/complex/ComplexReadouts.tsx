import { Formula } from '../../components/Formula';
import { formatAngle, formatDegrees, formatNumber } from '../../components/format';
import { texAngle, texColor, texNumber } from '../../components/tex';
import { useT } from '../../components/useT';
import { PALETTE } from '../../scene/palette';
import { formatComplex, texComplex } from './formulas';
import { type ComplexPicture, complexPicture } from './model';
import { complexState } from './state';

const G = (s: string) => texColor(PALETTE.q, s);
const B = (s: string) => texColor(PALETTE.p, s);
const R = (s: string) => texColor(PALETTE.product, s);

function ComplexItem(props: {
  id: string;
  name: string;
  z: ComplexPicture['z1'];
  r: number;
  phi: number;
  color: string;
}) {
  const { id, name, z, r, phi, color } = props;
  return (
    <div
      className="readout"
      data-testid={`complex-${id}`}
      data-re={z.re}
      data-im={z.im}
      data-r={r}
      data-phi={phi}
    >
      <dt style={{ color }}>{name}</dt>
      <dd className="mono">
        {formatComplex(z)}{' '}
        <span className="complex-polar">
          (r = {formatNumber(r)}, φ = {formatAngle(phi)})
        </span>
      </dd>
    </div>
  );
}

/** The factors and the product in both forms, and the live formulas of §2. */
export function ComplexReadouts() {
  const t = useT();
  const z1 = complexState.use((s) => s.z1);
  const z2 = complexState.use((s) => s.z2);
  const c = complexPicture(z1, z2);
  const zero = c.r1 === 0 || c.r2 === 0;
  const wrapped = Math.abs(c.phiSum - c.phiProduct) > 1e-9 && !zero;
  const polar = (r: number, phi: number) => `${texNumber(r, 2)},\\ ${texAngle(phi)}`;
  return (
    <>
      <dl className="readouts">
        <ComplexItem id="z1" name="z₁" z={c.z1} r={c.r1} phi={c.phi1} color={PALETTE.q} />
        <ComplexItem id="z2" name="z₂" z={c.z2} r={c.r2} phi={c.phi2} color={PALETTE.p} />
        <ComplexItem
          id="product"
          name="z₁z₂"
          z={c.product}
          r={c.rProduct}
          phi={c.phiProduct}
          color={PALETTE.product}
        />
      </dl>
      <p className="hint" data-testid="complex-rule">
        {t('complex.rule', {
          r: formatNumber(c.r1r2),
          phi: formatDegrees(c.phiSum),
        })}
      </p>
      {wrapped && (
        <p className="hint">
          {t('complex.wrapped', {
            sum: formatDegrees(c.phiSum),
            wrapped: formatAngle(c.phiProduct),
          })}
        </p>
      )}
      {zero && (
        <p className="degenerate" role="note">
          {t('complex.zero')}
        </p>
      )}
      <div className="complex-formulas">
        <Formula
          display
          cite="2.7"
          tex={`\\begin{aligned}(r_1, \\varphi_1)\\cdot(r_2, \\varphi_2) &= (r_1 r_2,\\ \\varphi_1 + \\varphi_2)\\\\ (${G(polar(c.r1, c.phi1))})\\cdot(${B(polar(c.r2, c.phi2))}) &= (${R(polar(c.r1r2, c.phiSum))})\\end{aligned}`}
        />
        <Formula
          display
          cite="2.12"
          tex={`\\begin{aligned}${R('z_1 z_2')} &= x + iy = r\\cos\\varphi + i\\,r \\sin\\varphi\\\\ &= ${R(texComplex(c.product))} = ${R(texNumber(c.rProduct, 2))}\\,e^{i\\,${R(texAngle(c.phiProduct))}}\\end{aligned}`}
        />
        <Formula
          display
          cite="2.15"
          tex={`\\begin{aligned}${G('z_1')}\\,${G('\\bar z_1')} &= (${G(texComplex(c.z1, 3))})(${G(texComplex(c.conj1, 3))})\\\\ &= ${texNumber(c.norm1.re)} = |${G('z_1')}|^2\\end{aligned}`}
        />
        <Formula
          display
          cite="2.13"
          tex={`\\begin{aligned}e^{i\\varphi_1} &= \\cos\\varphi_1 + i\\sin\\varphi_1\\\\ e^{i\\,${G(texAngle(c.phi1))}} &= ${G(texComplex(c.euler1))}\\end{aligned}`}
        />
      </div>
    </>
  );
}
