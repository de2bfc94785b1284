/** Registers the project's tolerance matchers for every test file. */
import { expect } from 'vitest';
import { quaternionMatchers } from './matchers';

expect.extend(quaternionMatchers);
