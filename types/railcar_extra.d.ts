// The wasm-bindgen glue of the on-demand module (dist/railcar_extra.js, made by ./build.sh build).
export default function init(options?: { module_or_path: URL | string | BufferSource }): Promise<unknown>;
export function validate_design(car: object, objective: object, free: string[], bounds: object): void;
export function initSync(options: { module: BufferSource }): unknown;
export function analyse_profile_csv(bytes: Uint8Array, options?: any): any;
export function design_optimise(car: object, objective: object, free: string[], bounds: any, bands: any, progress: (p: number) => void): any;
export function design_front(car: object, objective: object, free: string[], bounds: any, points: number, progress: (p: number) => void): any;
export function optimise(car: object, objective: object, free: string[], bounds: object): any;
export function reproduce_paper(): any;
export function figure_csv(id: string, car: object, settings: object): string;
export function figure_svg(id: string, car: object, settings: object, width: number, height: number): string;
export function plot_svg(plot: object, width: number, height: number): string;
export function draw_plot(canvas: HTMLCanvasElement, plot: object): any;
export function extended_draw_figure(canvas: HTMLCanvasElement, id: string, state: object, settings: object): { plot: any, frame: any };
export function extended_figure_svg(id: string, state: object, settings: object, width: number, height: number): string;
export function extended_figure_csv(id: string, state: object, settings: object): string;
export function extended_preset(name: string, state: object): Record<string, any>;
export function vehicle_export(state: object, units: string, name: string): string;
export function vehicle_import(file: unknown, state: object): { state: Record<string, any>, name: string | null, units: string };
