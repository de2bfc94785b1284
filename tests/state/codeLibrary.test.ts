import { afterEach, describe, expect, it, vi } from 'vitest';
import {
  chooseCodeLibrary,
  DEFAULT_CODE_LIBRARY,
  rememberedCodeLibrary,
  useCodeLibrary,
} from '../../src/state/codeLibrary';
import { usePageStatus } from '../../src/state/status';

const KEY = 'quaternion-geometry.codeLibrary';

/** A window whose localStorage holds `stored`, or throws as a sandboxed frame's does. */
function stubStorage(stored: Map<string, string> | 'blocked') {
  const blocked = () => {
    throw new DOMException('The operation is insecure.', 'SecurityError');
  };
  const localStorage =
    stored === 'blocked'
      ? { getItem: blocked, setItem: blocked }
      : {
          getItem: (key: string) => stored.get(key) ?? null,
          setItem: (key: string, value: string) => void stored.set(key, value),
        };
  vi.stubGlobal('window', { localStorage });
}

afterEach(() => {
  vi.unstubAllGlobals();
  useCodeLibrary.setState({ library: DEFAULT_CODE_LIBRARY });
  usePageStatus.setState({ storageBlocked: 'no' });
});

describe('the library that Copy as code writes for', () => {
  it('is remembered for the next visit', () => {
    const stored = new Map<string, string>();
    stubStorage(stored);
    chooseCodeLibrary('scipy');
    expect(useCodeLibrary.getState().library).toBe('scipy');
    expect(stored.get(KEY)).toBe('scipy');
    expect(rememberedCodeLibrary()).toBe('scipy');
  });

  it('ignores a remembered value that names no library', () => {
    stubStorage(new Map([[KEY, 'fortran']]));
    expect(rememberedCodeLibrary()).toBeUndefined();
  });

  it('is used, only not remembered, where storage is blocked, and the page says so once', () => {
    stubStorage('blocked');
    expect(rememberedCodeLibrary()).toBeUndefined();
    chooseCodeLibrary('glsl');
    expect(useCodeLibrary.getState().library).toBe('glsl');
    expect(usePageStatus.getState().storageBlocked).toBe('say');
  });
});
