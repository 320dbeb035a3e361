// @ts-check
// ESLint (flat config): the recommended rules, browser globals for the page, node's for the tests.
import js from '@eslint/js';
import globals from 'globals';

export default [
  { ignores: ['dist/**', 'node_modules/**', 'target/**', 'tests/output/**'] },
  js.configs.recommended,
  {
    files: ['www/**/*.js'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: { ...globals.browser } },
  },
  {
    files: ['www/sw.js'],
    languageOptions: { globals: { ...globals.serviceworker } },
  },
  {
    files: ['www/worker.js'],
    languageOptions: { globals: { ...globals.worker } },
  },
  {
    files: ['www/standalone.js'],
    languageOptions: { globals: { RAILCAR_WASM_BASE64: 'readonly', RAILCAR_EXTRA_WASM_BASE64: 'readonly', RAILCAR_WORKER_SOURCE: 'readonly' } },
  },
  {
    // The tests run in node; the callbacks they hand to page.evaluate() run in the page.
    files: ['tests/**/*.mjs', 'eslint.config.js'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: { ...globals.node, ...globals.browser } },
  },
  {
    // The build's node programs (sizes, service worker, standalone page, layering, test counts).
    files: ['tools/**/*.mjs'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: { ...globals.node } },
  },
];
