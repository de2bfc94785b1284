/** Registers the project's tolerance matchers for every test file. */
import { expect } from 'vitest';
import { quaternionMatchers } from './matchers';

expect.extend(quaternionMatchers);

// The state layer reads chapter ids from the registry, which installs them when it loads (as
// the page does), and a chapter's components read its texts, which load with it: every test
// sees the page's chapters with their texts in both languages.
import { allMessages } from './messages';

await allMessages();
