// The edge-case buttons of every derivation panel say what they set ("θ = 0", "a₁a₂ = 0"), and
// their accessible names start with that text and list every value (src/lecture/render-derivation.ts).
import { describe, expect, it } from 'vitest';
import { derivations } from '../../src/derivations';
import { edgeLabel, edgeName, renderDerivation } from '../../src/lecture/render-derivation';
import { fixtureDerivation } from './fixtures';

const plainTex = (tex: string): string => `<i>${tex}</i>`;

describe('edge-case buttons', () => {
  it('every derivation names each of its edges, shortly and once', () => {
    for (const d of derivations) {
      expect(d.edgeNames, d.id).toHaveLength(d.edges.length);
      const names = d.edges.map((_e, i) => edgeName(d, i));
      expect(new Set(names).size, `${d.id}: ${names.join(' | ')}`).toBe(names.length);
      for (const n of names) {
        expect(n.length, `${d.id}: ${n}`).toBeLessThanOrEqual(20);
        expect(n, d.id).not.toMatch(/^\d+$|[\\$]/);
      }
    }
  });

  it('a label starts with the name the button shows, then lists the values it sets', () => {
    expect(edgeLabel(fixtureDerivation, 0)).toBe('a₁ = 0 (edge case 1: a1 = 0, b1 = 1)');
    const theta = derivations.find((d) => d.id === 'action-on-v')!;
    expect(edgeLabel(theta, 2)).toBe('θ = π (edge case 3: theta = π, vx = 0, vy = 1, vz = 0)');
    // Without names of its own, a derivation's button says which case it is.
    const unnamed = { ...fixtureDerivation, edgeNames: undefined };
    expect(edgeName(unnamed, 0)).toBe('case 1');
  });

  it('renders each button with its name as text and its label as accessible name and title', () => {
    const html = renderDerivation(fixtureDerivation, plainTex);
    expect(html).toContain(
      'aria-label="a₁ = 0 (edge case 1: a1 = 0, b1 = 1)" title="a₁ = 0 (edge case 1: a1 = 0, b1 = 1)">a₁ = 0</button>',
    );
  });
});
