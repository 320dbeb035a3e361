//! A plot as a file: an SVG document (drawn by [`draw_plot`]) or its series as CSV; and both
//! carrying the parameters they were computed with ([`plot_svg_in`], [`csv_with_notes`]).

use crate::figures::draw::{draw_plot, draw_plot_in};
use crate::figures::plot::{FigureError, Plot, Series};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A plot as an SVG document of the given size in pixels.
pub fn plot_svg(plot: &Plot, size: (u32, u32)) -> Result<String, FigureError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw_plot(&root, plot)?;
    }
    Ok(svg)
}

/// At most this many note lines under an exported figure, each at most [`MAX_NOTE_CHARS`].
pub const MAX_NOTES: usize = 8;
/// The longest note line an export carries (longer ones are cut).
pub const MAX_NOTE_CHARS: usize = 400;

/// The note lines an export carries: at most [`MAX_NOTES`], each on one line (control
/// characters, line breaks among them, become spaces) of at most [`MAX_NOTE_CHARS`].
fn clean_notes(notes: &[String]) -> Vec<String> {
    notes
        .iter()
        .take(MAX_NOTES)
        .map(|n| {
            n.chars()
                .map(|c| if c.is_control() { ' ' } else { c })
                .take(MAX_NOTE_CHARS)
                .collect()
        })
        .collect()
}

/// `text` escaped for XML character data and attribute values (`&`, `<`, `>`, `"`, `'`).
pub fn xml_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// A plot as an SVG document of `size` pixels that carries `notes` (the parameters it was
/// computed with, one line each): drawn against the vertical range `fixed` when given (the
/// page's fixed axes), the notes as a small footer under the plot (visible and printed) and,
/// for programs, in the document's `<desc>` (one line each) and its `<metadata>`; every note
/// escaped (plotters escapes the footer's text, [`xml_escape`] the rest).
pub fn plot_svg_in(
    plot: &Plot,
    size: (u32, u32),
    fixed: Option<[f64; 2]>,
    notes: &[String],
) -> Result<String, FigureError> {
    let notes = clean_notes(notes);
    let scale = (f64::from(size.0) / 640.0).clamp(0.5, 4.0);
    let line_px = (11.0 * scale).round().max(1.0) as u32;
    let footer_px = if notes.is_empty() {
        0
    } else {
        (line_px as f64 * (1.3 * notes.len() as f64 + 0.6)).round() as u32
    };
    if footer_px + 100 > size.1 {
        return Err(format!(
            "size: {} pixels high leave no room for the plot and {} note lines",
            size.1,
            notes.len()
        ));
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        let (top, bottom) = root.split_vertically(size.1 - footer_px);
        // The footer first: drawing the plot ends the document (its `present`).
        if !notes.is_empty() {
            bottom.fill(&WHITE).map_err(|e| e.to_string())?;
            let font = TextStyle::from((FontFamily::SansSerif, line_px).into_font())
                .color(&RGBColor(60, 60, 60))
                .pos(Pos::new(HPos::Left, VPos::Top));
            for (i, n) in notes.iter().enumerate() {
                let y = (line_px as f64 * (0.3 + 1.3 * i as f64)).round() as i32;
                bottom
                    .draw(&Text::new(
                        n.as_str(),
                        ((8.0 * scale) as i32, y),
                        font.clone(),
                    ))
                    .map_err(|e| e.to_string())?;
            }
        }
        draw_plot_in(&top, plot, 1.0, fixed)?;
    }
    if notes.is_empty() {
        return Ok(svg);
    }
    let desc = notes
        .iter()
        .map(|n| xml_escape(n))
        .collect::<Vec<_>>()
        .join("\n");
    let meta = format!(
        "<desc>{desc}</desc>\n<metadata><railcar xmlns=\"urn:x-railcar:parameters\">{desc}</railcar></metadata>\n"
    );
    // After the root element's start tag (plotters writes it first, on its own line).
    match svg.find('>') {
        Some(at) => svg.insert_str(at + 1, &format!("\n{meta}")),
        None => return Err("SVG without a root element".into()),
    }
    Ok(svg)
}

/// `csv` with `notes` (the parameters it was computed with) above it, each line begun with
/// `# ` (control characters made spaces): the form the project's own CSV reader skips (a
/// profile's `#` comments, `crate::profile::csv`), and most CSV readers can be told to
/// (`comment='#'`). The header is then the first line not begun with `#`.
pub fn csv_with_notes(csv: &str, notes: &[String]) -> String {
    let mut out = String::new();
    for n in clean_notes(notes) {
        out.push_str("# ");
        out.push_str(&n);
        out.push('\n');
    }
    out.push_str(csv);
    out
}

/// A plot's series as CSV: the x column, then one column per series (empty where undefined).
/// Every series of a plot shares its x values.
pub fn plot_csv(plot: &Plot) -> String {
    let quote = |s: &str| format!("\"{}\"", s.replace('"', "\"\""));
    let mut out = String::new();
    // One table per run of series sharing their x values (a measured spectrum on Fig. 7 has
    // its own), separated by an empty line.
    let mut rest: &[Series] = &plot.series;
    while let Some(first) = rest.first() {
        let count = rest.iter().take_while(|s| s.x == first.x).count();
        let (block, tail) = rest.split_at(count);
        if !out.is_empty() {
            out.push('\n');
        }
        out += &quote(&plot.x_label);
        for s in block {
            out.push(',');
            out += &quote(&format!("{} [{}]", s.name, plot.y_label));
        }
        out.push('\n');
        for (i, x) in first.x.iter().enumerate() {
            out += &format!("{x}");
            for s in block {
                out.push(',');
                if let Some(v) = s.y.get(i).copied().flatten() {
                    out += &format!("{v}");
                }
            }
            out.push('\n');
        }
        rest = tail;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::car::CarParameters;
    use crate::figures::all_plots;
    use crate::study::FigureSettings;
    use crate::units::Units;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn csv_has_a_row_per_x_value_for_every_figure() {
        let s = FigureSettings {
            points: 21,
            ..FigureSettings::default()
        };
        for plot in all_plots(&CarParameters::PAPER, &s, Units::Si).unwrap() {
            let csv = plot_csv(&plot);
            let first = &plot.series[0];
            let shared = plot.series.iter().take_while(|s| s.x == first.x).count();
            let table = csv.split("\n\n").next().unwrap();
            assert_eq!(table.lines().count(), 1 + first.x.len(), "{}", plot.id);
            let header = table.lines().next().unwrap();
            assert_eq!(
                header.matches("\",\"").count(),
                shared,
                "{}: {header}",
                plot.id
            );
        }
    }

    // Under wasm, plotters measures text with the page's canvas (extra.rs refuses an SVG
    // without a document): the browser test of the SVG export covers it there.
    #[test]
    #[cfg_attr(
        target_arch = "wasm32",
        ignore = "plotters measures text with a canvas: no document under node"
    )]
    fn svg_draws_every_figure() {
        let s = FigureSettings {
            points: 21,
            ..FigureSettings::default()
        };
        for plot in all_plots(&CarParameters::PAPER, &s, Units::Us).unwrap() {
            let svg = plot_svg(&plot, (640, 400)).unwrap();
            assert!(
                svg.contains(&plot.title.replace('&', "&amp;")[..8]) && svg.contains("<polyline"),
                "{}",
                plot.id
            );
        }
    }
}
