// dist/railcar_extra.js as the tests and benchmarks import it: the declarations in ../railcar_extra.d.ts.
export * from '../railcar_extra.js';
export { default } from '../railcar_extra.js';
