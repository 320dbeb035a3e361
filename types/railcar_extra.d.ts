// The wasm-bindgen glue of the on-demand module (dist/railcar_extra.js, made by ./build.sh build).
export default function init(options?: { module_or_path: URL | string | BufferSource }): Promise<unknown>;
export function validate_design(car: object, objective: object, free: string[], bounds: object): void;
export function initSync(options: { module: BufferSource }): unknown;
export function analyse_profile_csv(bytes: Uint8Array, options?: any): any;
export function design_optimise(car: object, objective: object, free: string[], bounds: any, bands: any, progress: (p: number) => void, state?: object | null): any;
export function design_front(car: object, objective: object, free: string[], bounds: any, points: number, progress: (p: number) => void, state?: object | null): any;
export function optimise(car: object, objective: object, free: string[], bounds: object, state?: object | null): any;
export function reproduce_paper(): any;
export function figure_csv(id: string, car: object, settings: object): string;
export function figure_svg(id: string, car: object, settings: object, width: number, height: number): string;
export function plot_svg(plot: object, width: number, height: number): string;
export function draw_plot(canvas: HTMLCanvasElement, plot: object): any;
export function extended_draw_figure(canvas: HTMLCanvasElement, id: string, state: object, settings: object): { plot: any, frame: any };
export function extended_figure_svg(id: string, state: object, settings: object, width: number, height: number): string;
export function extended_figure_csv(id: string, state: object, settings: object): string;
export function extended_summary(state: object, settings: object): { location: string, peak: { f_hz: number, value: number | null, at_band_edge: boolean } | null, rms: { rms_g: number | null, rel_error: number } | null }[];
export function extended_preset(name: string, state: object): Record<string, any>;
export function vehicle_export(state: object, units: string, name: string): string;
export function vehicle_import(file: unknown, state: object): { state: Record<string, any>, name: string | null, units: string };
/** A ride's plotted history: [min, max] per bucket of bucket_s, the first from t0_s. */
export type Envelope = { t0_s: number, bucket_s: number, values: [number, number][] };
/** A ride's point: its indices, histories, 5-s rms values and (synthetic track) PSDs. */
export type RidePoint = { point: unknown, name: string, comfort: { rms_g: number, a_w_m_s2: number, mtvv_m_s2: number, vdv_m_s1_75: number, crest_factor: number, cc_z_p95_m_s2: number, n_mv_z: number }, iso2631_reaction: string, n_mv_z_rating: string, acceleration_g: Envelope, cc_z_m_s2: Envelope, block_rms_m_s2: number[], frequency_rms_g: number | null, psd: { f_hz: number[], simulated_g2_per_hz: number[], frequency_g2_per_hz: number[], lower_factor: number, upper_factor: number, dof: number, bin_correlation: number[], segment_s: number } | null };
/** A ride's three figures at one point (psd null for a defect: no spectrum to compare with). */
export type RideFigures = { history: any, rms: any, psd: any | null };
export function simulate_ride(state: object, ride: { source: string, seed?: number, duration_s?: number, dt_s?: number, defect_kind?: string, defect_length_ft?: number, defect_depth_in?: number }, buckets: number, progress?: ((fraction: number) => void) | null, profile_csv?: Uint8Array, profile_options?: any): { model: string, speed_mph: number, duration_s: number, dt_s: number, samples: number, synthetic: boolean, points: RidePoint[], figures: { us: RideFigures[], si: RideFigures[] } };
export function ride_check(state: object, key: string, value: number | string): string | null;
export function ride_link_problems(state: object): { key: string, message: string }[];
/** A ride figure's plot as CSV / SVG with the state's parameters and the ride's line as notes. */
export function export_ride_csv(plot: object, state: object, ride_line: string): string;
export function export_ride_svg(plot: object, state: object, ride_line: string, width: number, height: number): string;
// Moved here from the page's module (session 8: its first load): the design request and the run's
// start, and what
// only the tests and the benchmarks call.
export function state_request(state: object, profile: object | null): { car: Record<string, number>, objective: any, free: string[], bounds: any };
export function state_run_from(state: object): number[] | null;
export function validate_parameters(car: object): void;
export function validate_settings(settings: object): void;
export function figure_ids(): string[];
export function figure(id: string, car: object, settings: object): any;
export function all_figures(car: object, settings: object): any;
export class CarResponse {
  constructor(car: object);
  transfer_function_at(f_hz: number): Float64Array;
  transfer_functions_at(f_hz: Float64Array): Float64Array;
  transfer_functions(fmin_hz: number, fmax_hz: number, points: number): any;
  free(): void;
}
