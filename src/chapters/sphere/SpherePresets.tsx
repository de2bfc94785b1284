import { useT } from '../../components/useT';
import { degToRad, normalizeVec3, vec3 } from '../../quaternion';
import { type Choices, patchChoices } from '../../state/store';

/** The chapter's own states: the round torus, and each degenerate case it explains. */
const SPHERE_PRESETS: readonly {
  readonly id: string;
  readonly label:
    | 'sphere.preset.clifford'
    | 'sphere.preset.thin'
    | 'sphere.preset.pMinusOne'
    | 'sphere.preset.qMinusOne'
    | 'sphere.preset.parallel';
  readonly choices: Partial<Choices>;
}[] = [
  {
    id: 'clifford',
    label: 'sphere.preset.clifford',
    choices: { n: vec3(0, 0, 1), phi: degToRad(60), m: vec3(1, 0, 0), theta: degToRad(45) },
  },
  {
    id: 'thin',
    label: 'sphere.preset.thin',
    choices: {
      n: vec3(0, 0, 1),
      phi: degToRad(60),
      m: normalizeVec3(vec3(0.3, 0, 1)),
      theta: degToRad(50),
    },
  },
  { id: 'pMinusOne', label: 'sphere.preset.pMinusOne', choices: { theta: Math.PI } },
  { id: 'qMinusOne', label: 'sphere.preset.qMinusOne', choices: { phi: Math.PI } },
  {
    id: 'parallel',
    label: 'sphere.preset.parallel',
    choices: { n: vec3(0, 0, 1), m: vec3(0, 0, 1), theta: degToRad(50) },
  },
];

/** Buttons that set q and p to the chapter's own examples. */
export function SpherePresets() {
  const t = useT();
  return (
    <fieldset className="sphere-presets">
      <legend className="control-label">{t('sphere.preset.legend')}</legend>
      <div className="button-row wrap">
        {SPHERE_PRESETS.map((p) => (
          <button key={p.id} type="button" onClick={() => patchChoices(p.choices)}>
            {t(p.label)}
          </button>
        ))}
      </div>
    </fieldset>
  );
}
