//! The paper's Figures 3–11 and the added 12–14: each figure's data turned into a [`Plot`]
//! (named series, markers, axes with units), and one drawing routine for every plot, generic
//! over plotters' backends, so that the same code draws on a canvas in the page and to SVG
//! natively or in wasm. The plot's series are also what the page reads out on hover and
//! exports as CSV.
//!
//! - `catalogue`: the [`FigureId`]s and the one table ([`FIGURES`]) of what each figure shows;
//! - `plot`: the laid-out [`Plot`] and its parts;
//! - `layout`: each figure's series, markers, axes and description, from data computed by
//!   `crate::study` (no physics here: only display units, names and words);
//! - `diagram`: the model drawn ([`model_diagram`], [`draw_diagram`]): the car of the paper's
//!   Fig. 2 (or the extended car) to scale along x, each symbol labelled with its control;
//! - `animation`: the car animated ([`AnimatedCar::frame`]): one frame's geometry from a ride's
//!   recorded coordinates ([`RideAnimation`]) or a mode ([`ModeAnimation`]);
//! - `draw`: [`draw_plot`] on any plotters backend; `export`: [`plot_svg`] and [`plot_csv`].

mod animation;
mod catalogue;
mod diagram;
mod draw;
mod export;
mod layout;
mod plot;

pub use animation::{
    animation_modes, reference_line, AnimatedCar, CarFrame, CarLayout, CarPose, ModeAnimation,
    ModeEntry, RideAnimation, BODY_HEIGHT_FT, BODY_POINTS, BOGIE_HALF_HEIGHT_FT, BOGIE_Y_FT,
    FLOOR_Y_FT, MAX_SCALE, MODE_AMPLITUDE_FT, OVERDAMPED_LOOP_TIME_CONSTANTS,
    SUGGESTED_DISPLACEMENT_FT, TRANSFORMER_DROP_FT, TRANSFORMER_HALF_HEIGHT_FT, WHEEL_RADIUS_FT,
};
pub use catalogue::{
    extended_figure_ids, figure_ids, figure_sweep, figure_title, on_demand_figure_ids, FigureId,
    FigureInput, FigureSpec, Layout, SweptRange, XAxis, YAxis, FIGURES, FIGURE_COUNT,
};
pub use diagram::{
    diagram_frame, diagram_svg, draw_diagram, model_diagram, Align, Diagram, DiagramFrame, Label,
    LabelBox, Marks, Shape,
};
pub use draw::{draw_plot, draw_plot_in, draw_plot_scaled};
pub use export::{
    csv_with_notes, plot_csv, plot_svg, plot_svg_in, png_crc32, png_with_notes, svg_with_notes,
    xml_escape, MAX_NOTES, MAX_NOTE_CHARS, PNG_NOTES_KEYWORD, PNG_SIGNATURE,
};
pub use layout::{
    all_plots, criterion_axis, extended_all_plots, extended_figure_plot, extended_front_plot,
    extended_plot, figure_plot, front_plot, ghost_plot, match_mode_signs, mode_label, mode_rows,
    model_plot, plot_figure, with_ghost_designs, CarModel, GhostLayout, MODES_GHOSTS, MODE_SPACING,
    NO_DELAY_FILTERS,
};
/// The ride's figures: every build but the page's module ([`FIGURE_COUNT`]).
#[cfg(any(not(target_arch = "wasm32"), feature = "extra"))]
pub use layout::{ride_history_plot, ride_psd_plot, ride_rms_plot, RIDE_FIGURES};
pub use plot::{
    off_scale, off_scale_in, with_ghosts, with_y_range, y_view, y_view_in, Dash, FigureError,
    Frame, Mark, Marker, OffScale, Plot, Series, Style,
};
