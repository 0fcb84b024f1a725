// Lint rules. The one that matters most: src/math is pure (no three.js, KaTeX or DOM).
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

const domGlobals = [
  'window',
  'document',
  'navigator',
  'location',
  'HTMLElement',
  'requestAnimationFrame',
];

export default tseslint.config(
  { ignores: ['dist/**', 'node_modules/**', 'coverage/**', 'test-results/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
    },
  },
  {
    files: ['src/math/**/*.ts', 'src/derivations/**/*.ts', 'src/state/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { group: ['three', 'three/*'], message: 'src/math stays pure: three.js only draws.' },
            { group: ['katex', 'katex/*'], message: 'src/math stays pure: no KaTeX here.' },
            {
              group: ['**/ui/**', '**/host/**', '**/widgets/**', '**/scenes/**'],
              message: 'Pure modules import only pure modules.',
            },
          ],
        },
      ],
      'no-restricted-globals': [
        'error',
        ...domGlobals.map((name) => ({ name, message: 'No DOM in pure modules.' })),
      ],
    },
  },
  {
    // Lessons are data and generators, like the derivations; they may also format numbers.
    files: ['src/lessons/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { group: ['three', 'three/*', 'katex', 'katex/*'], message: 'Lessons are pure data.' },
            {
              group: [
                '**/ui/**',
                '**/host/**',
                '**/widgets/**',
                '!**/widgets/numbers',
                '**/scenes/*/**',
              ],
              message: 'Lessons import src/math, src/derivations and the number formatter only.',
            },
          ],
        },
      ],
      'no-restricted-globals': [
        'error',
        ...domGlobals.map((name) => ({ name, message: 'No DOM in lessons.' })),
      ],
    },
  },
);
