// embed.js, the course page's one-line embed: its address rules, and the message it listens for.
import { describe, expect, it } from 'vitest';
import { ELEMENT_NAMES, embedUrl, HEIGHT_MESSAGE } from '../../src/course/embed';
import { elementSnippet, renderEmbed } from '../../src/lecture/render-embed';
import { HEIGHT_MESSAGE_TYPE } from '../../src/ui/embed';

const app = new URL('https://example.org/quaternions/index.html');

describe('embed.js', () => {
  it('listens for the message the embedded page posts', () => {
    expect(HEIGHT_MESSAGE).toBe(HEIGHT_MESSAGE_TYPE);
  });

  it('points the iframe at index.html?embed=<id> beside the script, with the state attribute’s query', () => {
    expect(embedUrl(app, 'arcball', null).href).toBe(
      'https://example.org/quaternions/index.html?embed=arcball',
    );
    expect(
      embedUrl(app, 'quaternion-calculator', 'calc-q1=0,1,0,0&calc-q2=axis:0,0,1,90').href,
    ).toBe(
      'https://example.org/quaternions/index.html?calc-q1=0%2C1%2C0%2C0&calc-q2=axis%3A0%2C0%2C1%2C90&embed=quaternion-calculator',
    );
    // The state cannot change what is embedded.
    expect(embedUrl(app, 'arcball', 'embed=errata').searchParams.getAll('embed')).toEqual([
      'arcball',
    ]);
  });

  it('is offered in every section’s Embed button, beside the iframe', () => {
    const html = renderEmbed('uniqueness', 'Uniqueness', ['scene <code>q-and-minus-q</code>']);
    expect(html).toContain(
      elementSnippet('embed.js', 'quaternion-section', 'uniqueness')
        .replace(/</g, '&lt;')
        .replace(/>/g, '&gt;')
        .replace(/"/g, '&quot;'),
    );
    expect(html).toContain('&lt;iframe src=&quot;index.html?embed=uniqueness&quot;');
    expect(html.match(/data-action="copy-embed"/g)).toHaveLength(2);
    expect(ELEMENT_NAMES).toEqual([
      'quaternion-scene',
      'quaternion-derivation',
      'quaternion-section',
    ]);
  });
});
