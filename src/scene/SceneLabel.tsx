import { Html } from '@react-three/drei';
import { useStore } from '../state/store';

interface SceneLabelProps {
  readonly text: string;
  readonly color: string;
  readonly offset?: readonly [number, number, number];
}

/**
 * A text label attached to a point of the scene, drawn as crisp DOM text. It is hidden from
 * assistive technology: the canvas has its own text alternative that names every object.
 */
export function SceneLabel({ text, color, offset = [0, 0, 0.07] }: SceneLabelProps) {
  const shown = useStore((s) => s.show.labels);
  if (!shown) return null;
  return (
    <Html
      position={offset as [number, number, number]}
      center
      zIndexRange={[20, 0]}
      pointerEvents="none"
    >
      <span className="scene-label" aria-hidden="true" style={{ color }}>
        {text}
      </span>
    </Html>
  );
}
