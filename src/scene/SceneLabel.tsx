import { useFrame, useThree } from '@react-three/fiber';
import { useLayoutEffect, useRef, useState } from 'react';
import { type Group, Vector3 } from 'three';
import { useStore } from '../state/store';
import './SceneLabel.css';

const projected = new Vector3();

interface SceneLabelProps {
  readonly text: string;
  readonly color: string;
  /** Offset from the parent's origin, in scene units. */
  readonly offset?: readonly [number, number, number];
}

/**
 * A text label pinned to a point of the scene: one absolutely positioned span over the canvas,
 * moved each drawn frame by projecting the point (no React render per frame). It is hidden from
 * assistive technology; the canvas has a text alternative that names every object.
 * (drei's Html was tried first: its first instance can lose its content when the event
 * target connects after mounting.)
 */
export function SceneLabel({ text, color, offset = [0, 0, 0.07] }: SceneLabelProps) {
  const anchor = useRef<Group>(null);
  const gl = useThree((s) => s.gl);
  const camera = useThree((s) => s.camera);
  const size = useThree((s) => s.size);
  const shown = useStore((s) => s.show.labels);
  const [el] = useState(() => document.createElement('span'));
  const lastTransform = useRef('');

  useLayoutEffect(() => {
    el.className = 'scene-label';
    el.setAttribute('aria-hidden', 'true');
    gl.domElement.parentElement?.appendChild(el);
    return () => el.remove();
  }, [gl, el]);

  useLayoutEffect(() => {
    el.textContent = text;
    el.style.color = color;
  }, [el, text, color]);

  useFrame(() => {
    const a = anchor.current;
    if (!a) return;
    a.updateWorldMatrix(true, false);
    projected.setFromMatrixPosition(a.matrixWorld).project(camera);
    const visible = shown && a.parent !== null && isShown(a) && projected.z < 1;
    el.style.display = visible ? '' : 'none';
    if (!visible) return;
    const x = ((projected.x + 1) / 2) * size.width;
    const y = ((1 - projected.y) / 2) * size.height;
    const transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px) translate(-50%, -50%)`;
    if (transform !== lastTransform.current) {
      el.style.transform = transform;
      lastTransform.current = transform;
    }
  });

  return <group ref={anchor} position={offset as [number, number, number]} />;
}

/** True when the object and all its ancestors are visible. */
function isShown(object: Group): boolean {
  for (let o: Group['parent'] | Group = object; o; o = o.parent) if (!o.visible) return false;
  return true;
}
