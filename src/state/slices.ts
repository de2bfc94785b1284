/**
 * A chapter's own choices (its "slice" of the state): their defaults, how they are kept in range,
 * and how each is read from and written to the link. A chapter defines its slice in its folder;
 * the store keeps every slice under `slices[chapter id]` (absent: the defaults), and the link
 * codec reads and writes the parameters of every installed slice.
 */
import { useLiveState } from './live';
import type { Reading } from './params';
import { setSlice, useStore } from './store';

/** One parameter of the link that carries part of a slice. */
export interface SliceParam<S> {
  readonly name: string;
  /** The part of the slice the raw value sets, or why it cannot be used. */
  read(raw: string): Reading<Partial<S>>;
  /** The value to write, or undefined to leave the parameter out (it has its default). */
  write(slice: S): string | undefined;
}

export interface SliceSpec<S> {
  readonly defaults: S;
  /** Brings any patched slice back into range (clamping, unknown values back to the default). */
  clamp?(slice: S): S;
  /** In the order they are written to the link. */
  readonly params: readonly SliceParam<S>[];
}

export interface Slice<S> extends SliceSpec<S> {
  /** The chapter the slice belongs to. */
  readonly id: string;
  /** The slice in `state` (the store's, or a link's). */
  of(state: { readonly slices: Readonly<Record<string, unknown>> }): S;
  /** The slice now. */
  get(): S;
  /** A React selector on the slice. */
  use<T>(select: (slice: S) => T): T;
  /** The same on the slice as the DOM shows it while time runs (live.ts): for a swept value. */
  useLive<T>(select: (slice: S) => T): T;
  /** Changes some of the slice's choices; the result is clamped. Refused while locked. */
  patch(patch: Partial<S>): void;
}

/** Defines chapter `id`'s slice of the state. */
export function defineSlice<S extends object>(id: string, spec: SliceSpec<S>): Slice<S> {
  const clamp = (slice: S) => (spec.clamp ? spec.clamp(slice) : slice);
  const of = (state: { readonly slices: Readonly<Record<string, unknown>> }): S =>
    (state.slices[id] as S | undefined) ?? spec.defaults;
  return {
    ...spec,
    id,
    of,
    get: () => of(useStore.getState()),
    use: (select) => useStore((s) => select(of(s))),
    useLive: (select) => useLiveState((s) => select(of(s))),
    patch(patch) {
      setSlice(id, clamp({ ...of(useStore.getState()), ...patch }));
    },
  };
}

/** A slice as the registry and the link codec see it, whatever its type. */
export type AnySlice = SliceSpec<object> & { readonly id: string };
