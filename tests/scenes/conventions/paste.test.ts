// The paste parser: every fixture recognised as its tool's syntax and read to its rotation, the bare
// forms read both ways, and every bad paste told what was expected and where reading stopped.
import { describe, expect, it } from 'vitest';
import * as Q from '../../../src/math/quaternion';
import { parsePaste, type Ambiguous, type Recognised } from '../../../src/scenes/conventions/paste';
import { SAME_BOTH_WAYS } from '../../../src/scenes/conventions/paste-bare';
import { formatMagnitude } from '../../../src/scenes/conventions/paste-result';
import { expectCloseUpToSign } from '../../support/close';
import { BAD_PASTES, BARE_FIXTURES, FIXTURES, turn } from './fixtures';

/** The paste, recognised (else the test fails with what it was). */
function recognised(text: string): Recognised {
  const r = parsePaste(text);
  if (!r.ok || r.kind !== 'recognised') throw new Error(`not recognised: ${JSON.stringify(r)}`);
  return r;
}

/** The paste, read both ways (else the test fails with what it was). */
function ambiguous(text: string): Ambiguous {
  const r = parsePaste(text);
  if (!r.ok || r.kind !== 'ambiguous') throw new Error(`not ambiguous: ${JSON.stringify(r)}`);
  return r;
}

describe('parsePaste: recognised syntax', () => {
  for (const f of FIXTURES) {
    it(`${f.name}: ${f.text.replace(/\n/g, '⏎')}`, () => {
      const r = parsePaste(f.text);
      if (!r.ok || r.kind !== 'recognised') throw new Error(`not recognised: ${JSON.stringify(r)}`);
      expect(r.format.toolId).toBe(f.toolId);
      expectCloseUpToSign(r.q, f.q, f.eps);
      expect(Q.isUnit(r.q)).toBe(true);
    });
  }

  it("says when a tool's axes are not the lecture's, and which hand they are", () => {
    const unity = parsePaste('new Quaternion(0f, 0.7071f, 0f, 0.7071f)');
    const ros = parsePaste('x: 0\ny: 0\nz: 0\nw: 1');
    if (!unity.ok || unity.kind !== 'recognised' || !ros.ok || ros.kind !== 'recognised')
      throw new Error('not read');
    expect(unity.notes.join(' ')).toMatch(
      /Unity's axes are left-handed.*lecture's right-handed frame/,
    );
    expect(ros.notes.join(' ')).toMatch(/ROS's axes are right-handed \(x forward, y left, z up/);
    // asWritten keeps the tool's own axes: Unity's (0, 0.7071, 0, 0.7071) is 90° about its y.
    expectCloseUpToSign(unity.asWritten, turn('y', 90), 1e-4);
  });

  it('names both tools for new Quaternion(…) without f, and Unity alone with f', () => {
    const both = parsePaste('new Quaternion(0, 0, 0, 1)');
    const unity = parsePaste('new Quaternion(0f, 0f, 0f, 1f)');
    if (!both.ok || both.kind !== 'recognised' || !unity.ok || unity.kind !== 'recognised')
      throw new Error('not read');
    expect(both.format.label).toMatch(/three\.js or Unity/);
    expect(both.alsoFrom).toEqual(['unity']);
    expect(unity.format.toolId).toBe('unity');
  });

  it('reports the sequence, frame and unit of Euler angles as read', () => {
    const r = parsePaste('Quaternion.Euler(30, 45, 0)');
    if (!r.ok || r.kind !== 'recognised') throw new Error('not read');
    expect(r.format.form).toBe('euler');
    expect(r.euler).toEqual({
      sequence: 'ZXY',
      frame: 'extrinsic',
      unit: 'degrees',
      angles: [0, 30, 45],
    });
    const s = parsePaste("R.from_euler('ZYZ', [10, 20, 30], degrees=True)");
    if (!s.ok || s.kind !== 'recognised') throw new Error('not read');
    expect(s.euler).toMatchObject({ sequence: 'ZYZ', frame: 'intrinsic', unit: 'degrees' });
  });

  it('flags a quaternion far from unit with its length, and does not flag one near unit', () => {
    const far = parsePaste('new THREE.Quaternion(0, 0, 0, 2)');
    const near = parsePaste('new THREE.Quaternion(0, 0.7071, 0, 0.7071)');
    if (!far.ok || far.kind !== 'recognised' || !near.ok || near.kind !== 'recognised')
      throw new Error('not read');
    expect(far.notUnit).toBe(true);
    expect(far.length).toBe(2);
    expect(far.q).toEqual(Q.IDENTITY);
    expect(near.notUnit).toBe(false);
    expect(Math.abs(near.length - 1)).toBeLessThan(1e-3);
  });

  it('notes a 4×4 translation, text it ignored, and the row-major reading', () => {
    const r = parsePaste('0 0 1 5\n0 1 0 6\n-1 0 0 7\n0 0 0 1');
    const t = parsePaste('new THREE.Quaternion(0, 0, 0, 1).multiply(other)');
    if (!r.ok || r.kind !== 'recognised' || !t.ok || t.kind !== 'recognised')
      throw new Error('not read');
    expect(r.notes.join(' ')).toMatch(/translation \(5, 6, 7\) is ignored/);
    expect(r.notes.join(' ')).toMatch(/row-major/);
    expect(t.notes.join(' ')).toMatch(/Ignored “\.multiply\(other\)”/);
  });
});

describe('parsePaste: printed matrices and sizes', () => {
  it('reads a matrix printed to 4 decimals as the nearest rotation, and says so', () => {
    const r = recognised('0.7071 0 0.7071\n0 1 0\n-0.7071 0 0.7071');
    expect(r.description).toBe('45° about y');
    expect(Q.isUnit(r.q)).toBe(true);
    expect(r.notes).toContain(
      'Printed to 4 decimals: |MᵀM − I| = 1.92e−5, read as the nearest rotation.',
    );
    // An exact matrix carries no such note.
    expect(recognised('0 -1 0\n1 0 0\n0 0 1').notes.join(' ')).not.toMatch(/Printed/);
  });

  it('writes tiny and huge lengths in e-notation, never as 0', () => {
    const tiny = recognised('new THREE.Quaternion(1e-200, 0, 0, 1e-200)');
    expect(tiny.notUnit).toBe(true);
    expect(tiny.lengthText).toBe('1.41e−200');
    expect(tiny.notes.join(' ')).toMatch(/\|q\| = 1\.41e−200, not 1/);
    expect(tiny.notes.join(' ')).not.toMatch(/\|q\| = 0\b/);
    expect(recognised('new THREE.Quaternion(0, 0, 0, 3e200)').lengthText).toBe('3.00e200');
    expect(ambiguous('1e-200, 0, 0, 1e-200').readings[0].lengthText).toBe('1.41e−200');
    expect(recognised('new THREE.Quaternion(0, 0, 0, 2)').lengthText).toBe('2');
  });

  it('formatMagnitude: formatShort from 1e-4 to 1e6, else 3 significant digits and a true minus', () => {
    const cases: [number, string][] = [
      [0, '0'],
      [1.5, '1.5'],
      [0.999990409954, '0.99999'],
      [1e-4, '0.0001'],
      [9.99e-5, '9.99e−5'],
      [-2.5e-7, '−2.50e−7'],
      [999999, '999999'],
      [1e6, '1.00e6'],
      [5e-324, '4.94e−324'],
    ];
    for (const [x, text] of cases) expect(formatMagnitude(x)).toBe(text);
  });
});

describe('parsePaste: four bare numbers', () => {
  for (const f of BARE_FIXTURES) {
    it(`${f.name}: ${f.text.replace(/\n/g, '⏎')}`, () => {
      const r = parsePaste(f.text);
      if (!r.ok || r.kind !== 'ambiguous') throw new Error(`not ambiguous: ${JSON.stringify(r)}`);
      expectCloseUpToSign(r.readings[0].q, f.wFirst, 1e-4);
      expectCloseUpToSign(r.readings[1].q, f.wLast, 1e-4);
      expect(r.readings.map((x) => x.order)).toEqual(['wxyz', 'xyzw']);
      expect(r.likely).toBe(f.likely);
      expect(r.sources[0] ?? null).toBe(f.source);
      expect(r.fingerprint.identity).toMatch(
        /\(1, 0, 0, 0\) means w first, \(0, 0, 0, 1\) means w last/,
      );
    });
  }

  it('names Unity with 5 decimals, and says which reading is the simpler', () => {
    const r = parsePaste('(0.00000, 0.70711, 0.00000, 0.70711)');
    if (!r.ok || r.kind !== 'ambiguous') throw new Error('not ambiguous');
    expect(r.hint).toMatch(/Unity's Debug\.Log prints \(x, y, z, w\) with 5 decimals/);
    expect(r.fingerprint.verdict).toMatch(
      /^Read w last it is 90° about y; read w first it is 180°/,
    );
    expect(r.fingerprint.cosine).toMatch(
      /the last number \(0\.7071\) is cos\(θ\/2\) of 90° about y/,
    );
    expect(r.readings[1].shape).toBe('single-axis');
  });

  it('calls [0, 0, 0, 1] the identity read w last', () => {
    const r = parsePaste('[0, 0, 0, 1]');
    if (!r.ok || r.kind !== 'ambiguous') throw new Error('not ambiguous');
    expect(r.readings[1].shape).toBe('identity');
    expect(r.fingerprint.verdict).toMatch(/w last it is the identity/);
  });

  it('gives no verdict when both readings are single-axis turns', () => {
    const r = parsePaste('0.7071, 0, 0, 0.7071');
    if (!r.ok || r.kind !== 'ambiguous') throw new Error('not ambiguous');
    expect(r.fingerprint.verdict).toBeNull();
    expect(r.fingerprint.cosine).toMatch(
      /first number .* 90° about z; read w last, the last number .* 90° about x/,
    );
  });
});

describe('parsePaste: bare numbers, likely, verdict and frames', () => {
  const NAMES = ['w first', 'w last'] as const;

  it('never has likely and the verdict disagree; the cosine line leads with the likely reading', () => {
    const texts = [
      ...BARE_FIXTURES.map((f) => f.text),
      '(1, 0, 0, 0)',
      '[1, 0, 0, 0]',
      '1 0 0 0',
      '0 0 0 1',
      '(0.7071, 0.7071, 0, 0)',
      '0.1, 0.2, 0.3, 0.9',
    ];
    for (const text of texts) {
      const r = ambiguous(text);
      const { verdict, cosine } = r.fingerprint;
      if (r.likely !== null) {
        expect(cosine.startsWith(`Read ${NAMES[r.likely]}`), text).toBe(true);
        if (verdict !== null)
          expect(verdict.startsWith(`Read ${NAMES[r.likely]}`), text).toBe(true);
      }
      if (verdict?.includes('likelier')) expect(r.likely, text).not.toBeNull();
      // Both readings are explained, neither alone.
      expect(cosine, text).toMatch(/Read w (first|last), .*; read w (first|last), /);
    }
  });

  it('says both when the source and the simpler reading point apart, and leaves likely unknown', () => {
    const r = ambiguous('(1, 0, 0, 0)');
    expect(r.likely).toBeNull();
    expect(r.fingerprint.verdict).toMatch(
      /^Unity's Debug\.Log prints \(x, y, z, w\), but read that way this is 180° about x; read w first it is the identity/,
    );
    expect(r.fingerprint.verdict).not.toMatch(/likelier/);
    expect(r.fingerprint.cosine).toMatch(/the first number \(1\) is cos\(θ\/2\) of the identity/);
  });

  it('reads numbers that are the same rotation both ways as recognised, with nothing to pick', () => {
    for (const text of [
      '(0.5, 0.5, 0.5, 0.5)',
      '0.5 0.5 0.5 0.5',
      '[-0.5, 0.5, -0.5, 0.5]',
      '1, 1, 1, 1',
    ]) {
      const r = recognised(text);
      expect(r.format).toEqual({ toolId: null, label: SAME_BOTH_WAYS, form: 'quaternion' });
      expect(r.notes.join(' ')).toMatch(/the same rotation: there is nothing to decide/);
      expectCloseUpToSign(
        r.q,
        Q.normalize(
          Q.quat(...(text.match(/-?[\d.]+/g)!.map(Number) as [number, number, number, number])),
        ),
        1e-12,
      );
    }
    expect(recognised('1, 1, 1, 1')).toMatchObject({ notUnit: true, length: 2 });
  });

  it("gives Unity's own reading of Debug.Log's numbers, as its code would paste", () => {
    const log = ambiguous('(0.00000, 0.70711, 0.00000, 0.70711)');
    const code = recognised('new Quaternion(0f, 0.7071f, 0f, 0.7071f)');
    if (log.toolReading === undefined) throw new Error('no toolReading');
    expect(log.toolReading.toolId).toBe('unity');
    expectCloseUpToSign(log.toolReading.reading.q, code.q, 1e-4);
    expectCloseUpToSign(log.toolReading.asWritten, code.asWritten, 1e-4);
    expect(log.toolReading.reading.description).toBe('90° about −y');
    expect(log.readings[1].description).toBe('90° about y');
    expect(log.hint).toMatch(
      /The first two readings are in the lecture's axes .*are 90° about y; carried into the lecture's axes that is 90° about −y/,
    );
    // A source in the lecture's axes has none.
    expect(ambiguous('[0, 0, 0, 1]').toolReading).toBeUndefined();
    expect(ambiguous('0.7071, 0, 0, 0.7071').toolReading).toBeUndefined();
  });

  it('claims no tool for the w-last labelled tuple, and the lecture for w first', () => {
    const last = recognised('(x, y, z, w) = (0, 0.7071, 0, 0.7071)');
    expect(last.format.toolId).toBeNull();
    expect(last.format.label).not.toMatch(/lecture/);
    expect(recognised('(w, x, y, z) = (0.7071, 0, 0.7071, 0)').format.toolId).toBe('lecture');
  });
});

describe('parsePaste: what was expected, and where', () => {
  for (const b of BAD_PASTES) {
    it(JSON.stringify(b.text), () => {
      const r = parsePaste(b.text);
      if (r.ok) throw new Error(`accepted: ${JSON.stringify(r)}`);
      expect(r.message).toMatch(b.message);
      expect(r.at).toBe(b.at);
      expect(r.expected).not.toBe('');
      if (b.text !== '') expect(r.message).toMatch(/at character \d+; found /);
    });
  }
});
