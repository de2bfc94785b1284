import { useThree } from '@react-three/fiber';
import { useLayoutEffect, useRef, useState } from 'react';
import type { Group } from 'three';
import { addSceneLabel, remeasure, type SceneLabelEntry } from './labelManager';
import './SceneLabel.css';

interface SceneLabelProps {
  readonly text: string;
  readonly color: string;
  /** Offset of the anchor from the parent's origin, in scene units. */
  readonly offset?: readonly [number, number, number];
  /**
   * Higher is placed first, nearest its anchor: arrows 3, axis lines 2, the coordinate axes 0;
   * a handle's hint 9. Labels of one priority are placed in the order they were mounted.
   */
  readonly priority?: number;
}

/**
 * A text label for a point of the scene: a span over the canvas, placed beside the point by the
 * canvas's one label layout (./labelManager.ts), which keeps it off every other label, arrowhead
 * and handle, with a leader line when it has to stand further off. It is hidden from assistive
 * technology; the canvas has a text alternative that names every object.
 */
export function SceneLabel({ text, color, offset = [0, 0, 0], priority = 1 }: SceneLabelProps) {
  const anchor = useRef<Group>(null);
  const gl = useThree((s) => s.gl);
  const invalidate = useThree((s) => s.invalidate);
  const [el] = useState(() => document.createElement('span'));
  const [leader] = useState(() => document.createElement('span'));
  const entry = useRef<SceneLabelEntry | null>(null);

  useLayoutEffect(() => {
    const at = anchor.current;
    if (!at) return;
    el.className = 'scene-label';
    leader.className = 'scene-label-leader';
    for (const span of [el, leader]) {
      span.setAttribute('aria-hidden', 'true');
      span.style.display = 'none';
    }
    gl.domElement.parentElement?.append(leader, el);
    const added: SceneLabelEntry = {
      el,
      leader,
      anchor: at,
      priority: 1,
      width: 0,
      height: 0,
      measured: false,
      previous: -1,
      transform: '',
      leaderTransform: '',
      shown: false,
      leaderShown: false,
      line: null,
    };
    entry.current = added;
    const remove = addSceneLabel(added);
    // A change of size (a new text, the presenter's larger type) is measured again.
    const resized = new ResizeObserver(() => {
      remeasure(added);
      invalidate();
    });
    resized.observe(el);
    return () => {
      remove();
      resized.disconnect();
      el.remove();
      leader.remove();
      entry.current = null;
      invalidate();
    };
  }, [gl, el, leader, invalidate]);

  useLayoutEffect(() => {
    el.textContent = text;
    el.style.color = color;
    leader.style.color = color;
    if (entry.current) remeasure(entry.current);
    invalidate();
  }, [el, leader, text, color, invalidate]);

  useLayoutEffect(() => {
    if (entry.current) entry.current.priority = priority;
  }, [priority]);

  return <group ref={anchor} position={offset as [number, number, number]} />;
}
