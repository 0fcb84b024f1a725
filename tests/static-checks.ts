// `npm test`'s first stage: the type check, the linter and the format check, run side by side (each
// is single-threaded, so on two cores the three take about as long as the slowest two in a row).
// Each tool's output is printed whole, under its name, once it has finished; any failure fails.
import { spawn } from 'node:child_process';

/** The checks, as [name, binary in node_modules/.bin, arguments]. */
const CHECKS: [string, string, string[]][] = [
  ['type check', 'tsc', ['--noEmit']],
  ['lint', 'eslint', ['.']],
  ['format', 'prettier', ['--check', '.']],
];

/** Runs one check; resolves with its exit code and everything it printed. */
function run(bin: string, args: string[]): Promise<{ code: number; output: string }> {
  return new Promise((resolve) => {
    const child = spawn(`node_modules/.bin/${bin}`, args, {
      env: { ...process.env, FORCE_COLOR: '1' },
    });
    let output = '';
    child.stdout.on('data', (d: Buffer) => (output += d.toString()));
    child.stderr.on('data', (d: Buffer) => (output += d.toString()));
    child.on('error', (err) => resolve({ code: 1, output: `${output}${err.message}\n` }));
    child.on('close', (code) => resolve({ code: code ?? 1, output }));
  });
}

const results = await Promise.all(CHECKS.map(([, bin, args]) => run(bin, args)));
let failed = 0;
CHECKS.forEach(([name, bin, args], i) => {
  const { code, output } = results[i]!;
  console.log(`${code === 0 ? '✓' : '✗'} ${name}: ${bin} ${args.join(' ')}`);
  if (output.trim()) console.log(output.trimEnd());
  if (code !== 0) failed++;
});
process.exitCode = failed > 0 ? 1 : 0;
