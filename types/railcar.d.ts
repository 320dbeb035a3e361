// The wasm-bindgen glue of the page's module (dist/railcar.js, made by ./build.sh build): the
// functions the page calls, loosely typed (their arguments are the core's serde structs).
export default function init(options?: { module_or_path: URL | string | BufferSource }): Promise<unknown>;
export function initSync(options: { module: BufferSource }): unknown;
export function paper_parameters(): Record<string, number>;
export function units_table(units: string): Record<string, { factor: number, symbol: string }>;
// The page's state (crate/src/web/state.rs): schema, defaults, check, link codec, conversions.
export function state_schema(): import('../www/state.js').Schema;
export function state_defaults(): Record<string, any>;
export function state_check(state: object, key: string, value: number | string, fit: object | null): string | null | undefined;
export function state_decode(hash: string, fit: object | null): { state: Record<string, any>, problems: string[] };
export function state_encode(state: object): string;
export function state_car(state: object): Record<string, number>;
export function state_settings(state: object, draft: boolean, profile: object | null, optimum: object | null): any;
export function state_input(state: object, profile: object | null): any;
export function draw_figure(canvas: HTMLCanvasElement, id: string, car: object, settings: object): any;
export class Car {
  constructor(car: object);
  metrics(input: object, band: object): any;
  free(): void;
}
