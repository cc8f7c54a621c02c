//! Data lines at sub-pixel precision. plotters' SVG backend writes every coordinate as a
//! whole pixel, so a line drawn through it climbs in steps when the figure is zoomed. A line
//! is therefore drawn as a placeholder text holding its coordinates in pixels, to two
//! decimals, at the place (and so the depth) where plotters would have drawn it, and
//! [`expand`] turns each placeholder into an SVG polyline once the figure is complete.
//!
//! The pixel of a value is plotters' own mapping without its rounding: across the plotting
//! area from its first to its last pixel (its bottom to its top for y), so lines sit on the
//! axes and grid lines plotters draws.

use std::fmt::Write as _;

use plotters::prelude::*;

use super::style::{Chart, PlotError};

/// What starts a placeholder's text.
const MARK: &str = "fine-line:";

/// The map of a chart's values to pixels, as f64: `(x0, sx, y0, sy)` with pixel
/// `(x0 + sx·(x − x_start), y0 + sy·(y − y_start))`.
fn mapping(chart: &Chart) -> (f64, f64, f64, f64) {
    let (px, py) = chart.plotting_area().get_pixel_range();
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let (left, right) = (f64::from(px.start), f64::from(px.end - 1));
    let (bottom, top) = (f64::from(py.end - 1), f64::from(py.start));
    let sx = (right - left) / (xr.end - xr.start);
    let sy = (top - bottom) / (yr.end - yr.start);
    (left - sx * xr.start, sx, bottom - sy * yr.start, sy)
}

/// The points of `points` in pixels, `x,y x,y ...` with two decimals.
fn pixels(chart: &Chart, points: &[(f64, f64)]) -> String {
    let (x0, sx, y0, sy) = mapping(chart);
    let mut s = String::with_capacity(14 * points.len());
    for (x, y) in points {
        if !s.is_empty() {
            s.push(' ');
        }
        let _ = write!(s, "{:.2},{:.2}", x0 + sx * x, y0 + sy * y);
    }
    s
}

/// Draws the polyline through `points` (finite, in the chart's values) in `color`, `width`
/// pixels wide, dashed or not.
pub fn draw(
    chart: &mut Chart,
    points: &[(f64, f64)],
    color: RGBColor,
    width: u32,
    dashed: bool,
) -> Result<(), PlotError> {
    if points.is_empty() {
        return Ok(());
    }
    let RGBColor(r, g, b) = color;
    let text = format!(
        "{MARK}#{r:02X}{g:02X}{b:02X}|{width}|{}|{}",
        u8::from(dashed),
        pixels(chart, points)
    );
    let at = (chart.x_range().start, chart.y_range().start);
    chart
        .plotting_area()
        .draw(&Text::new(text, at, ("sans-serif", 10).into_font()))?;
    Ok(())
}

/// The polyline of a placeholder's text (after [`MARK`]); `None` if it is not one.
fn polyline(text: &str) -> Option<String> {
    let mut parts = text.splitn(4, '|');
    let (color, width, dashed, points) = (parts.next()?, parts.next()?, parts.next()?, parts.next()?);
    let dash = if dashed == "1" { " stroke-dasharray=\"7 4\"" } else { "" };
    Some(format!(
        "<polyline fill=\"none\" stroke=\"{color}\" stroke-width=\"{width}\"{dash} stroke-linejoin=\"round\" points=\"{points}\"/>"
    ))
}

/// `svg` with every placeholder `<text ...>fine-line:...</text>` replaced by its polyline
/// (plotters writes the text on a line of its own, between the tags).
pub fn expand(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len());
    let mut rest = svg;
    while let Some(i) = rest.find(MARK) {
        let open = rest[..i].rfind("<text");
        let close = rest[i..].find("</text>").map(|c| i + c);
        let (Some(open), Some(close)) = (open, close) else {
            break;
        };
        let end = close + "</text>".len();
        match polyline(rest[i + MARK.len()..close].trim_end()) {
            Some(p) => {
                out.push_str(&rest[..open]);
                out.push_str(&p);
            }
            None => out.push_str(&rest[..end]),
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_placeholder_becomes_a_polyline_and_the_rest_is_kept() {
        let svg = "<svg><line x1=\"0\"/>\n<text x=\"3\" y=\"4\">\nfine-line:#1F77B4|2|1|1.25,2.50 3.00,4.75\n</text>\n<text>t [s]</text></svg>";
        let out = expand(svg);
        assert_eq!(
            out,
            "<svg><line x1=\"0\"/>\n<polyline fill=\"none\" stroke=\"#1F77B4\" stroke-width=\"2\" stroke-dasharray=\"7 4\" stroke-linejoin=\"round\" points=\"1.25,2.50 3.00,4.75\"/>\n<text>t [s]</text></svg>"
        );
    }
}
