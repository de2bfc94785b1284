import { useThree } from '@react-three/fiber';
import { type RefObject, useLayoutEffect, useRef, useState } from 'react';
import type { Object3D } from 'three';
import { axisFromSpherical, type Derived, sphericalFromAxis, type Vec3 } from '../quaternion';
import { selectDerived } from '../state/derived';
import { setAxis, useStore } from '../state/store';
import { addScenePin } from './labelManager';
import './SceneLabel.css';

/** One arrow-key press turns the axis by this much, in radians (5°). */
const STEP = Math.PI / 36;
/** Elevation stays just short of the poles, where the azimuth would be lost. */
const MAX_ELEVATION = Math.PI / 2 - STEP / 2;

interface AxisKeysProps {
  readonly knob: RefObject<Object3D | null>;
  readonly which: 'n' | 'm';
  readonly pick: (derived: Derived) => Vec3;
  readonly name: string;
  readonly onFocusChange: (focused: boolean) => void;
}

/**
 * The keyboard's way to a knob: a focusable ring over it (Tab), whose arrow keys turn the axis,
 * ← → in azimuth and ↑ ↓ in elevation. It lets the pointer through to the canvas.
 */
export function AxisKeys({ knob, which, pick, name, onFocusChange }: AxisKeysProps) {
  const gl = useThree((s) => s.gl);
  const invalidate = useThree((s) => s.invalidate);
  const [el] = useState(() => document.createElement('span'));
  const latest = useRef({ pick, onFocusChange });
  latest.current = { pick, onFocusChange };

  useLayoutEffect(() => {
    const object = knob.current;
    if (!object) return;
    el.className = 'scene-knob-focus';
    el.tabIndex = 0;
    el.setAttribute('role', 'button');
    el.setAttribute('aria-keyshortcuts', 'ArrowLeft ArrowRight ArrowUp ArrowDown');
    // Beside the canvas's role="img" box, not inside it (an image holds no controls), in the
    // positioned slot that the box fills, so the view's pixels are the slot's.
    const canvasBox = gl.domElement.closest('[role="img"]') ?? gl.domElement;
    (canvasBox.parentElement ?? gl.domElement.parentElement)?.append(el);
    const onKey = (event: KeyboardEvent) => {
      const turn = {
        ArrowLeft: [-1, 0],
        ArrowRight: [1, 0],
        ArrowDown: [0, -1],
        ArrowUp: [0, 1],
      }[event.key];
      if (!turn) return;
      event.preventDefault();
      event.stopPropagation();
      const now = sphericalFromAxis(latest.current.pick(selectDerived(useStore.getState())));
      const elevation = Math.max(
        -MAX_ELEVATION,
        Math.min(MAX_ELEVATION, now.elevation + (turn[1] ?? 0) * STEP),
      );
      setAxis(which, axisFromSpherical(now.azimuth + (turn[0] ?? 0) * STEP, elevation));
    };
    const onFocus = () => latest.current.onFocusChange(true);
    const onBlur = () => latest.current.onFocusChange(false);
    el.addEventListener('keydown', onKey);
    el.addEventListener('focus', onFocus);
    el.addEventListener('blur', onBlur);
    const remove = addScenePin(el, object);
    invalidate();
    return () => {
      remove();
      el.removeEventListener('keydown', onKey);
      el.removeEventListener('focus', onFocus);
      el.removeEventListener('blur', onBlur);
      el.remove();
    };
  }, [gl, el, knob, which, invalidate]);

  useLayoutEffect(() => {
    el.setAttribute('aria-label', name);
  }, [el, name]);

  return null;
}
