// A 3×3 matrix as text for a readout: three bracketed rows, aligned.
import type { Mat3 } from '../../math/mat3';
import { formatNumber } from '../../widgets/numbers';

/** A 3×3 row-major matrix as three bracketed rows, aligned (for a white-space: pre readout). */
export function formatMatrix(name: string, m: Mat3, digits = 3): string {
  const cell = (x: number) => formatNumber(x, digits).padStart(digits + 3);
  const rows = [0, 1, 2].map(
    (r) => `[${cell(m[3 * r]!)} ${cell(m[3 * r + 1]!)} ${cell(m[3 * r + 2]!)} ]`,
  );
  const pad = ' '.repeat(name.length + 3);
  return `${name} = ${rows[0]}\n${pad}${rows[1]}\n${pad}${rows[2]}`;
}
