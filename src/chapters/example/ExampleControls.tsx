import { useId } from 'react';
import { useT } from '../../components/useT';
import { patchChoices, setChapter } from '../../state/store';
import { type ExampleAngle, setExampleAngle, useExampleAngle, useWorkedExample } from './state';

const CHOICES: readonly {
  readonly id: ExampleAngle;
  readonly label: 'example.angle.article' | 'example.angle.meant';
}[] = [
  { id: 'article', label: 'example.angle.article' },
  { id: 'meant', label: 'example.angle.meant' },
];

/** The angle switch (70° as written, or the 35° that makes the meant 70° turn) and the 3D link. */
export function ExampleControls() {
  const t = useT();
  const name = useId();
  const angle = useExampleAngle();
  const e = useWorkedExample();
  const hintId = useId();
  return (
    <>
      <fieldset className="example-angle">
        <legend className="control-label">{t('example.angle.legend')}</legend>
        {CHOICES.map((c) => (
          <label key={c.id} className="toggle">
            <input
              type="radio"
              name={name}
              value={c.id}
              checked={angle === c.id}
              onChange={() => setExampleAngle(c.id)}
            />
            {t(c.label)}
          </label>
        ))}
      </fieldset>
      <div>
        <button
          type="button"
          aria-describedby={hintId}
          onClick={() => {
            patchChoices({ n: e.n, phi: e.phi, m: e.pointUnit, theta: Math.PI / 2 });
            setChapter('rotation');
          }}
        >
          {t('example.send')}
        </button>
        <p id={hintId} className="hint">
          {t('example.sendHint')}
        </p>
      </div>
    </>
  );
}
