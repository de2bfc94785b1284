import { CommonControls } from '../../components/CommonControls';
import { QuatControls } from '../../components/QuatControls';
import { ToggleList } from '../../components/ToggleList';
import { FieldControls } from './FieldControls';
import { SpherePresets } from './SpherePresets';

/** q (with play), p, the field of fibres, the chapter's examples, and what to show. */
export function SphereControls() {
  return (
    <>
      <QuatControls which="q" />
      <QuatControls which="p" />
      <FieldControls />
      <SpherePresets />
      <CommonControls traces={false} />
      <ToggleList
        items={[
          { id: 'sphere', label: 'sphere.toggle.sphere' },
          { id: 'path', label: 'sphere.toggle.qLine' },
          { id: 'axes', label: 'object.axes' },
          { id: 'labels', label: 'object.labels' },
        ]}
      />
    </>
  );
}
