//! The wasm32 bindings: the page's (railcar.wasm) and what it loads on demand (railcar_extra.wasm:
//! profile analysis, design searches and SVG export). Thin: parse, call the core, serialise.

#[cfg(feature = "page")]
pub mod bindings;
#[cfg(feature = "extra")]
pub mod extra;
mod js;
#[cfg(feature = "page")]
pub mod state;
