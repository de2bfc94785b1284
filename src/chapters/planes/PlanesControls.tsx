import { CommonControls } from '../../components/CommonControls';
import { FrameSwitch } from '../../components/FrameSwitch';
import { Prose } from '../../components/Prose';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';
import { useT } from '../../components/useT';

/** The controls of the 2+2 chapter: the same q, p, frame and toggles as the 3D chapters. */
export function PlanesControls() {
  const t = useT();
  return (
    <>
      <QuatControls which="q" />
      <QuatControls which="p" />
      <FrameSwitch />
      <p className="hint">
        <Prose text={t('planes.frameNote')} />
      </p>
      <CommonControls />
      <ToggleList
        items={[
          { id: 'trace', label: 'object.trace' },
          { id: 'path', label: 'planes.path' },
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
        ]}
      />
    </>
  );
}
