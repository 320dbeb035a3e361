// dist/railcar.js as the tests and benchmarks import it: the declarations in ../railcar.d.ts.
export * from '../railcar.js';
export { default } from '../railcar.js';
