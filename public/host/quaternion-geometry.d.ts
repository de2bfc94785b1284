// Types for ./quaternion-geometry.js, the host side of the figure's postMessage API.

export type Angle = 'phi' | 'theta';

export interface ReadyEvent { source: 'quaternion-geometry'; type: 'event'; event: 'ready'; query: string }
export interface StateChangeEvent { source: 'quaternion-geometry'; type: 'event'; event: 'statechange'; query: string }
export interface StepEvent { source: 'quaternion-geometry'; type: 'event'; event: 'step'; step: number; count: number }
export interface ResizeEvent { source: 'quaternion-geometry'; type: 'event'; event: 'resize'; height: number }
/** A clicker key the figure did not need, handed to the host. */
export interface KeyEvent {
  source: 'quaternion-geometry';
  type: 'key';
  key: string;
  method: 'next' | 'prev' | 'left' | 'right' | 'up' | 'down' | 'togglePause';
}

export interface FigureEvents {
  ready: ReadyEvent;
  statechange: StateChangeEvent;
  step: StepEvent;
  resize: ResizeEvent;
  key: KeyEvent;
}

export interface Figure {
  /** Any link state, such as "ch=left&phi=30"; rejects with the reason when it is refused. */
  setState(query: string): Promise<void>;
  play(angle?: Angle): Promise<void>;
  /** Pauses one angle, or every playing angle. */
  pause(angle?: Angle): Promise<void>;
  next(): Promise<void>;
  prev(): Promise<void>;
  /** A lecture step, counted from 1. */
  goto(step: number): Promise<void>;
  /** Listens to an event; returns a function that stops listening. */
  on<E extends keyof FigureEvents>(event: E, listener: (data: FigureEvents[E]) => void): () => void;
  close(): void;
}

export function connect(iframe: HTMLIFrameElement, options?: { timeoutMs?: number }): Figure;
