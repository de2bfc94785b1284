import { type KeyboardEvent, type PointerEvent, useRef } from 'react';
import type { Complex } from '../../quaternion';

/** Arrow keys move by this much; with Shift by a tenth of it. */
const KEY_STEP = 0.1;

interface MovablePointProps {
  readonly value: Complex;
  /** Pixel position of the point. */
  readonly x: number;
  readonly y: number;
  readonly color: string;
  /** Accessible name, value text and the id of the help text. */
  readonly label: string;
  readonly roleDescription: string;
  readonly valueText: string;
  readonly modulus: number;
  readonly maxModulus: number;
  readonly describedBy: string;
  /** Where the pointer is on the plane, for dragging. */
  readonly fromClient: (clientX: number, clientY: number) => Complex | null;
  readonly onMove: (z: Complex) => void;
  /** The figure's parameters are locked (an embedded slide): the point stays put. */
  readonly disabled?: boolean;
}

/**
 * A point of the plane that can be dragged, or focused and moved with the arrow keys (as in
 * Mafs). It is a slider to assistive technology: its value is its modulus and its value text
 * says where it is.
 */
export function MovablePoint(props: MovablePointProps) {
  const { value, x, y, color, label, roleDescription, valueText, modulus, maxModulus } = props;
  const { describedBy, fromClient, onMove, disabled = false } = props;
  const dragging = useRef(false);

  const onKeyDown = (e: KeyboardEvent<SVGGElement>) => {
    const step = e.shiftKey ? KEY_STEP / 10 : KEY_STEP;
    const delta: Record<string, readonly [number, number]> = {
      ArrowLeft: [-step, 0],
      ArrowRight: [step, 0],
      ArrowUp: [0, step],
      ArrowDown: [0, -step],
    };
    const d = delta[e.key];
    if (!d || disabled) return;
    e.preventDefault();
    onMove({ re: value.re + d[0], im: value.im + d[1] });
  };

  const move = (e: PointerEvent<SVGGElement>) => {
    if (!dragging.current) return;
    const z = fromClient(e.clientX, e.clientY);
    if (z) onMove(z);
  };

  const stop = (e: PointerEvent<SVGGElement>) => {
    dragging.current = false;
    if (e.currentTarget.hasPointerCapture(e.pointerId))
      e.currentTarget.releasePointerCapture(e.pointerId);
  };

  return (
    <g
      className="complex-point"
      role="slider"
      tabIndex={0}
      aria-label={label}
      aria-roledescription={roleDescription}
      aria-valuemin={0}
      aria-valuemax={maxModulus}
      aria-valuenow={Math.round(modulus * 100) / 100}
      aria-valuetext={valueText}
      aria-describedby={describedBy}
      transform={`translate(${x.toFixed(2)} ${y.toFixed(2)})`}
      onKeyDown={onKeyDown}
      aria-disabled={disabled || undefined}
      onPointerDown={(e) => {
        if (disabled) return;
        e.preventDefault();
        dragging.current = true;
        e.currentTarget.setPointerCapture(e.pointerId);
        e.currentTarget.focus();
      }}
      onPointerMove={move}
      onPointerUp={stop}
      onPointerCancel={stop}
    >
      <circle className="complex-point-hit" r={18} />
      <circle className="complex-point-focus" r={11} />
      <circle className="complex-point-halo" r={9} fill={color} />
      <circle r={5.5} fill={color} />
    </g>
  );
}
