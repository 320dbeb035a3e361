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
    svg_with_notes(svg, &notes)
}

/// `svg` (a document plotters wrote) carrying `notes` for programs: in its `<desc>` (one line
/// each) and its `<metadata>`, right after the root element's start tag, every note cleaned
/// (as [`plot_svg_in`]'s) and escaped with [`xml_escape`]. No notes: `svg` unchanged. The model's
/// diagram is exported this way (its picture has no room for a footer).
pub fn svg_with_notes(mut svg: String, notes: &[String]) -> Result<String, FigureError> {
    let notes = clean_notes(notes);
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

/// The CRC-32 of a PNG chunk's type and data (the PNG specification's §5.5 and Annex D: ISO
/// 3309, the reflected polynomial 0xEDB88320, start and final XOR 0xFFFFFFFF), bit by bit: a
/// chunk of notes is a few hundred bytes.
pub fn png_crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// The PNG file signature (the specification's §5.2).
pub const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', b'\r', b'\n', 0x1A, b'\n'];

/// The keyword of the chunk of notes a PNG export carries (one of the specification's
/// predefined keywords, §11.3.4.2: "Description", a description of the image).
pub const PNG_NOTES_KEYWORD: &str = "Description";

/// `png` with `notes` (the parameters it was computed with) as an iTXt chunk (§11.3.4.4: the
/// keyword [`PNG_NOTES_KEYWORD`], uncompressed UTF-8 text, no language tag) inserted before its
/// IEND chunk, its CRC computed by [`png_crc32`]: one line per note, cleaned as the SVG's
/// `<desc>` (control characters made spaces). The text is only ever text: an image viewer
/// shows it, nothing interprets it. Refuses a file without the PNG signature or an IEND chunk.
pub fn png_with_notes(png: &[u8], notes: &[String]) -> Result<Vec<u8>, String> {
    if !png.starts_with(&PNG_SIGNATURE) {
        return Err("png: not a PNG file (no PNG signature)".into());
    }
    // Walk the chunks (length, type, data, CRC) to the IEND chunk.
    let mut at = PNG_SIGNATURE.len();
    let iend = loop {
        let Some(head) = at.checked_add(8).and_then(|end| png.get(at..end)) else {
            return Err("png: no IEND chunk".into());
        };
        let length = u32::from_be_bytes([head[0], head[1], head[2], head[3]]) as usize;
        if &head[4..8] == b"IEND" {
            break at;
        }
        at = at.saturating_add(12).saturating_add(length);
    };
    let mut data = PNG_NOTES_KEYWORD.as_bytes().to_vec();
    // Null separator, compression flag and method 0, empty language tag and translated keyword.
    data.extend_from_slice(&[0, 0, 0, 0, 0]);
    data.extend_from_slice(clean_notes(notes).join("\n").as_bytes());
    let mut chunk = Vec::with_capacity(data.len() + 12);
    chunk.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let typed = [b"iTXt".as_slice(), &data].concat();
    chunk.extend_from_slice(&typed);
    chunk.extend_from_slice(&png_crc32(&typed).to_be_bytes());
    Ok([&png[..iend], &chunk, &png[iend..]].concat())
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

    /// A 1 × 1 grey-and-alpha PNG (68 bytes: signature, IHDR, IDAT, IEND), as an encoder wrote
    /// it, its CRCs its own.
    const ONE_PIXEL_PNG: [u8; 68] = [
        0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
        0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x04, 0x00, 0x00, 0x00, 0xb5,
        0x1c, 0x0c, 0x02, 0x00, 0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78, 0xda, 0x63, 0x64,
        0x60, 0x00, 0x00, 0x00, 0x06, 0x00, 0x02, 0x30, 0x81, 0xd0, 0x2f, 0x00, 0x00, 0x00, 0x00,
        0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
    ];

    /// The chunks of a PNG: (type, data), each CRC checked.
    fn chunks(png: &[u8]) -> Vec<([u8; 4], Vec<u8>)> {
        assert_eq!(png[..8], PNG_SIGNATURE);
        let mut out = Vec::new();
        let mut at = 8;
        while at < png.len() {
            let n = u32::from_be_bytes(png[at..at + 4].try_into().unwrap()) as usize;
            let typed = &png[at + 4..at + 8 + n];
            let crc = u32::from_be_bytes(png[at + 8 + n..at + 12 + n].try_into().unwrap());
            assert_eq!(png_crc32(typed), crc, "CRC of {:?}", &typed[..4]);
            out.push((typed[..4].try_into().unwrap(), typed[4..].to_vec()));
            at += 12 + n;
        }
        out
    }

    #[test]
    fn the_png_crc_is_the_specifications() {
        // The IEND chunk's CRC, the same in every PNG (§5.5), and CRC-32's check value of the
        // pangram (zlib.crc32 gives 0x414FA339).
        assert_eq!(png_crc32(b"IEND"), 0xAE42_6082);
        assert_eq!(
            png_crc32(b"The quick brown fox jumps over the lazy dog"),
            0x414F_A339
        );
        // The encoder's own CRCs of its IHDR and IDAT chunks (checked by `chunks`).
        assert_eq!(chunks(&ONE_PIXEL_PNG).len(), 3);
    }

    #[test]
    fn a_png_carries_the_notes_in_an_itxt_chunk_before_iend() {
        let notes = vec![
            "Car: W = 153600 lb, f_g = 4.65 Hz".to_string(),
            "Pinned designs: <img src=x onerror=alert(1)> – ν\u{7}".to_string(),
        ];
        let out = png_with_notes(&ONE_PIXEL_PNG, &notes).unwrap();
        let c = chunks(&out);
        let types: Vec<&[u8]> = c.iter().map(|(t, _)| t.as_slice()).collect();
        assert_eq!(
            types,
            [b"IHDR", b"IDAT", b"iTXt", b"IEND"].map(|t| t.as_slice())
        );
        // The image's own chunks unchanged, byte for byte.
        assert_eq!(out[..ONE_PIXEL_PNG.len() - 12], ONE_PIXEL_PNG[..56]);
        assert_eq!(out[out.len() - 12..], ONE_PIXEL_PNG[56..]);
        let data = &c[2].1;
        let text = b"Description\0\0\0\0\0";
        assert_eq!(&data[..text.len()], text);
        // UTF-8, a line per note, the control character a space, the markup as it was.
        assert_eq!(
            std::str::from_utf8(&data[text.len()..]).unwrap(),
            "Car: W = 153600 lb, f_g = 4.65 Hz\nPinned designs: <img src=x onerror=alert(1)> – ν "
        );
        assert_eq!(
            png_with_notes(b"GIF89a", &notes).unwrap_err(),
            "png: not a PNG file (no PNG signature)"
        );
        assert_eq!(
            png_with_notes(&ONE_PIXEL_PNG[..56], &notes).unwrap_err(),
            "png: no IEND chunk"
        );
    }

    #[test]
    fn an_svg_carries_the_notes_escaped_after_its_root_tag() {
        let svg = "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<rect/>\n</svg>\n".to_string();
        let notes = vec![
            "Car: f_g = 4.65 Hz".to_string(),
            "Pin: <img src=x onerror=alert(1)> & \"q\"\u{7}".to_string(),
        ];
        let out = svg_with_notes(svg.clone(), &notes).unwrap();
        let desc =
            "Car: f_g = 4.65 Hz\nPin: &lt;img src=x onerror=alert(1)&gt; &amp; &quot;q&quot; ";
        assert_eq!(
            out,
            format!(
                "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<desc>{desc}</desc>\n<metadata>\
                 <railcar xmlns=\"urn:x-railcar:parameters\">{desc}</railcar></metadata>\n\n\
                 <rect/>\n</svg>\n"
            )
        );
        // No notes: the document as it was; no root element: refused.
        assert_eq!(svg_with_notes(svg.clone(), &[]).unwrap(), svg);
        assert_eq!(
            svg_with_notes("no markup".into(), &notes).unwrap_err(),
            "SVG without a root element"
        );
    }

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
