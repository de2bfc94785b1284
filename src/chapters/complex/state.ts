/**
 * The complex-numbers chapter's own choices: the two factors, the zoom and the helpers drawn.
 * They live in the store's slice of this chapter, so a link, a reset and a lecture step carry them.
 */
import { absComplex, argComplex, type Complex, fromPolarComplex } from '../../quaternion';
import { DEFAULT_Z1, DEFAULT_Z2 } from '../../state/defaults';
import { parseDegrees, parseNumber } from '../../state/inputs';
import {
  bad,
  formatAngle,
  formatNumber,
  mapReading,
  ok,
  type Reading,
  readDigit,
  readFlag,
} from '../../state/params';
import { defineSlice } from '../../state/slices';

/** Half-widths of the view, in units of the plane; 3 × 3 = 9 must fit. */
export const COMPLEX_EXTENTS = [1.5, 2.5, 4, 6, 10] as const;
/** Largest modulus of a factor. */
export const MAX_MODULUS = 3;

export interface ComplexChoices {
  readonly z1: Complex;
  readonly z2: Complex;
  /**
   * The angle of each factor in radians, in (−π, π]: arg z while |z| > 0, and the angle last
   * chosen while |z| = 0 (zero has no angle of its own, but its slider and its link keep one).
   */
  readonly z1Angle: number;
  readonly z2Angle: number;
  /** Index into COMPLEX_EXTENTS. */
  readonly zoom: number;
  readonly conjugates: boolean;
  readonly euler: boolean;
}

/** "r,degrees" with 0 ≤ r ≤ MAX_MODULUS; the angle of any size, reduced exactly. */
function readPolar(raw: string): Reading<{ z: Complex; angle: number }> {
  const parts = raw.split(',');
  if (parts.length !== 2) return bad('url.notComplex');
  const r = parseNumber(parts[0] ?? '');
  const a = parseDegrees(parts[1] ?? '');
  if (!r.ok || !a.ok) return bad('url.notComplex');
  if (r.value < 0 || r.value > MAX_MODULUS)
    return bad('url.outOfRange', { min: '0', max: String(MAX_MODULUS) });
  return ok({ z: fromPolarComplex(r.value, a.value), angle: a.value });
}

function writePolar(z: Complex, angle: number): string {
  const r = absComplex(z);
  return `${formatNumber(r, 6)},${formatAngle(r > 0 ? argComplex(z) : angle, 4)}`;
}

const DEFAULTS: ComplexChoices = {
  z1: DEFAULT_Z1,
  z2: DEFAULT_Z2,
  z1Angle: argComplex(DEFAULT_Z1),
  z2Angle: argComplex(DEFAULT_Z2),
  zoom: 1,
  conjugates: true,
  euler: false,
};

const finite = (z: Complex) => Number.isFinite(z.re) && Number.isFinite(z.im);

export const complexState = defineSlice('complex', {
  defaults: DEFAULTS,
  clamp: (s) => ({
    ...s,
    z1: finite(s.z1) ? s.z1 : DEFAULTS.z1,
    z2: finite(s.z2) ? s.z2 : DEFAULTS.z2,
    z1Angle: Number.isFinite(s.z1Angle) ? s.z1Angle : DEFAULTS.z1Angle,
    z2Angle: Number.isFinite(s.z2Angle) ? s.z2Angle : DEFAULTS.z2Angle,
    zoom: Number.isInteger(s.zoom)
      ? Math.min(COMPLEX_EXTENTS.length - 1, Math.max(0, s.zoom))
      : DEFAULTS.zoom,
  }),
  params: [
    {
      name: 'z1',
      read: (raw) => mapReading(readPolar(raw), ({ z, angle }) => ({ z1: z, z1Angle: angle })),
      write: (s) => writePolar(s.z1, s.z1Angle),
    },
    {
      name: 'z2',
      read: (raw) => mapReading(readPolar(raw), ({ z, angle }) => ({ z2: z, z2Angle: angle })),
      write: (s) => writePolar(s.z2, s.z2Angle),
    },
    {
      name: 'zoom',
      read: (raw) => mapReading(readDigit(raw, COMPLEX_EXTENTS.length - 1), (zoom) => ({ zoom })),
      write: (s) => (s.zoom === DEFAULTS.zoom ? undefined : String(s.zoom)),
    },
    {
      name: 'conj',
      read: (raw) => mapReading(readFlag(raw), (conjugates) => ({ conjugates })),
      write: (s) => (s.conjugates === DEFAULTS.conjugates ? undefined : s.conjugates ? '1' : '0'),
    },
    {
      name: 'euler',
      read: (raw) => mapReading(readFlag(raw), (euler) => ({ euler })),
      write: (s) => (s.euler === DEFAULTS.euler ? undefined : s.euler ? '1' : '0'),
    },
  ],
});

/** Sets a factor, and its kept angle unless it is 0; non-finite parts are refused. */
export function setComplex(which: 'z1' | 'z2', z: Complex): void {
  if (!finite(z)) return;
  const angle = absComplex(z) > 0 ? { [`${which}Angle`]: argComplex(z) } : {};
  complexState.patch({ [which]: z, ...angle });
}

/** Sets the angle of a factor (radians), keeping its modulus; at modulus 0 only the angle. */
export function setComplexAngle(which: 'z1' | 'z2', angle: number): void {
  if (!Number.isFinite(angle)) return;
  const r = absComplex(complexState.get()[which]);
  complexState.patch({ [which]: fromPolarComplex(r, angle), [`${which}Angle`]: angle });
}

/** The zoom (an index into COMPLEX_EXTENTS, clamped) and the helpers drawn. */
export function setComplexView(
  patch: Partial<Pick<ComplexChoices, 'zoom' | 'conjugates' | 'euler'>>,
): void {
  complexState.patch(patch);
}
