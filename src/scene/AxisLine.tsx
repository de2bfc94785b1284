import { useEffect, useMemo, useRef } from 'react';
import { type Group, Quaternion, Vector3 } from 'three';
import { Line2 } from 'three/examples/jsm/lines/Line2.js';
import { LineGeometry } from 'three/examples/jsm/lines/LineGeometry.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import type { Derived, Vec3 } from '../quaternion';
import type { AppState } from '../state/store';
import { overBackground } from './lineColor';
import { PALETTE } from './palette';
import { SceneLabel } from './SceneLabel';
import { useSceneColor } from './useSceneColor';
import { useSceneUpdate } from './useSceneUpdate';

const UP = new Vector3(0, 1, 0);
/** How much of the line's colour shows over the background (see lineColor.ts). */
const STRENGTH = 0.85;
const direction = new Vector3();
const orientation = new Quaternion();

interface AxisLineProps {
  /** The unit direction of the line, its half-length, and whether to emphasise it. */
  readonly pick: (
    derived: Derived,
    state: AppState,
  ) => { axis: Vec3; halfLength: number; emphasis: boolean };
  readonly color: string;
  readonly label: string;
  readonly visible?: boolean;
}

/** A line through the origin along an axis, labelled at its positive end (named `line <label>`). */
export function AxisLine({ pick, color, label, visible = true }: AxisLineProps) {
  const shade = useSceneColor(color);
  const background = useSceneColor(PALETTE.background);
  const frame = useRef<Group>(null);
  const end = useRef<Group>(null);
  const line = useMemo(() => {
    const geometry = new LineGeometry();
    geometry.setPositions([0, -1, 0, 0, 1, 0]);
    const material = new LineMaterial({ linewidth: 1.5 });
    return new Line2(geometry, material);
  }, []);
  useEffect(() => {
    overBackground(shade, STRENGTH, line.material.color, background);
  }, [line, shade, background]);
  useEffect(
    () => () => {
      line.geometry.dispose();
      line.material.dispose();
    },
    [line],
  );

  useSceneUpdate((derived, state) => {
    if (!frame.current || !end.current) return;
    const { axis, halfLength, emphasis } = pick(derived, state);
    direction.set(axis.x, axis.y, axis.z);
    frame.current.quaternion.copy(orientation.setFromUnitVectors(UP, direction));
    line.scale.set(1, halfLength, 1);
    line.material.linewidth = (emphasis ? 4 : 1.5) * state.scale;
    end.current.position.set(0, halfLength, 0);
  });

  return (
    <group ref={frame} visible={visible}>
      <primitive object={line} />
      <group ref={end} name={`line ${label}`}>
        <SceneLabel text={label} color={color} priority={2} />
      </group>
    </group>
  );
}
