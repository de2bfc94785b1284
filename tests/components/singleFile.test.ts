import { describe, expect, it } from 'vitest';
import { singleFileName, withWrittenLink } from '../../src/components/singleFile';

const PAGE = '<!doctype html>\n<html lang="en">\n  <head>\n    <title>Q</title>\n  </head></html>';

describe('withWrittenLink', () => {
  it('writes the link as the first tag of <head>', () => {
    const html = withWrittenLink(PAGE, 'v=1&ch=left&phi=40');
    expect(html).toContain(
      '<head>\n    <meta name="qg-link" content="v=1&amp;ch=left&amp;phi=40" />\n    <title>',
    );
  });

  it('escapes what would end the attribute', () => {
    const html = withWrittenLink(PAGE, 'note="<b>"');
    expect(html).toContain('content="note=&quot;&lt;b&gt;&quot;"');
  });

  it('replaces a link written before instead of adding a second', () => {
    const twice = withWrittenLink(withWrittenLink(PAGE, 'ch=left'), 'ch=right');
    expect(twice.match(/name="qg-link"/g)).toHaveLength(1);
    expect(twice).toContain('content="ch=right"');
  });
});

describe('singleFileName', () => {
  it('names the chapter, or the lecture when there is one', () => {
    expect(singleFileName('left', false)).toBe('quaternion-left.html');
    expect(singleFileName('left', true)).toBe('quaternion-left-lecture.html');
  });
});
