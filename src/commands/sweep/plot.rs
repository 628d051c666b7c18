//! The sweep's figures: each metric against alpha (a line per radius) and against the relative
//! density (a line per alpha), drawn the same into an SVG and a PNG. Made to be shown as they are: a light grid at the labelled ticks only, decade ticks on
//! the log axes, label areas sized from the text they hold (so no title is clipped or drawn
//! over the tick labels), and the legend in a strip of its own beside each plot.

use std::ops::Range;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{Grid, UNIT_DENSITY_RADIUS};
use crate::commands::summary::{Figures, SummaryRow};

/// The figure's size in pixels, the SVG's and the PNG's alike.
pub const PLOT_SIZE: (u32, u32) = (1200, 460);

/// A figure of a run, for plotting.
pub(super) struct Metric {
    /// The file name part.
    pub(super) key: &'static str,
    /// The figure's title and the y axis title.
    label: &'static str,
    value: fn(&Figures) -> Option<f64>,
    log_scale: bool,
}

pub(super) const METRICS: [Metric; 4] = [
    Metric {
        key: "q_inf",
        label: "Q_inf (scene alpha)",
        value: |f| Some(f.q_inf),
        log_scale: true,
    },
    Metric {
        key: "q1",
        label: "Q1 (Ferrari-Canny)",
        value: |f| f.q1,
        log_scale: false,
    },
    Metric {
        key: "iterations",
        label: "SQP iterations",
        value: |f| Some(f.iterations as f64),
        log_scale: false,
    },
    Metric {
        key: "time",
        label: "time (s)",
        value: |f| Some(f.time_s),
        log_scale: false,
    },
];

pub(super) type DrawResult<T = ()> = Result<T, Box<dyn std::error::Error>>;

pub(super) fn render_svg(figure: &Figure) -> DrawResult<String> {
    let mut svg = String::new();
    draw(
        &SVGBackend::with_string(&mut svg, PLOT_SIZE).into_drawing_area(),
        figure,
    )?;
    Ok(svg)
}

/// The same drawing into an RGB buffer, encoded as PNG.
pub(super) fn render_png(figure: &Figure) -> DrawResult<Vec<u8>> {
    let (width, height) = PLOT_SIZE;
    let mut rgb = vec![0; width as usize * height as usize * 3];
    draw(
        &BitMapBackend::with_buffer(&mut rgb, PLOT_SIZE).into_drawing_area(),
        figure,
    )?;
    let mut png = Vec::new();
    let mut encoder = png::Encoder::new(&mut png, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(&rgb)?;
    writer.finish()?;
    Ok(png)
}

/// One metric's figure: its title and its two panels.
pub(super) struct Figure {
    title: &'static str,
    panels: [Panel; 2],
}

/// A plot: its axes and its lines, in plot space (log10 of the value on a log axis).
struct Panel {
    x: Axis,
    y: Axis,
    series: Vec<Series>,
}

/// A line of a plot and its legend entry.
struct Series {
    name: String,
    points: Vec<(f64, f64)>,
}

impl Figure {
    pub(super) fn new(rows: &[SummaryRow], grid: &Grid, metric: &Metric) -> Figure {
        let by_alpha: Vec<Series> = grid
            .radii
            .iter()
            .map(|&r| Series {
                // Millimetres to the micrometre, so 0.007 m reads `7 mm`, not `7.000000000000001`.
                name: format!("r = {} mm", (r * 1e6).round() / 1e3),
                points: grid
                    .alphas
                    .iter()
                    .filter_map(|&a| Some((a, value_at(rows, metric, a, r)?)))
                    .collect(),
            })
            .collect();
        let by_density: Vec<Series> = grid
            .alphas
            .iter()
            .map(|&a| Series {
                name: format!("alpha = {a:e} m^2"),
                points: grid
                    .radii
                    .iter()
                    .filter_map(|&r| Some((UNIT_DENSITY_RADIUS / r, value_at(rows, metric, a, r)?)))
                    .collect(),
            })
            .collect();
        let values = by_alpha.iter().flat_map(|s| s.points.iter().map(|p| p.1));
        let y = Axis::new(metric.label, metric.log_scale, values);
        let alpha = Axis::new("initial alpha (m^2)", true, grid.alphas.iter().copied());
        let density = Axis::new(
            "relative density k = 0.01 m / r",
            false,
            grid.radii.iter().map(|&r| UNIT_DENSITY_RADIUS / r),
        );
        Figure {
            title: metric.label,
            panels: [
                Panel::new(alpha, y.clone(), by_alpha),
                Panel::new(density, y, by_density),
            ],
        }
    }
}

impl Panel {
    /// The panel of `series` (value space), placed on the axes; a line with no point (all its
    /// runs failed) is left out, legend entry and all.
    fn new(x: Axis, y: Axis, series: Vec<Series>) -> Panel {
        let series = series
            .into_iter()
            .filter(|s| !s.points.is_empty())
            .map(|s| Series {
                points: s
                    .points
                    .iter()
                    .map(|&(a, b)| (x.place(a), y.place(b)))
                    .collect(),
                name: s.name,
            })
            .collect();
        Panel { x, y, series }
    }
}

/// The figure of the run at (alpha, radius), if it ran (and is positive, on a log axis).
fn value_at(rows: &[SummaryRow], metric: &Metric, alpha: f64, radius: f64) -> Option<f64> {
    rows.iter()
        .filter_map(|r| r.figures.as_ref())
        .find(|f| f.alpha_m2 == alpha && f.radius_m == radius)
        .and_then(metric.value)
        .filter(|v| v.is_finite() && (!metric.log_scale || *v > 0.0))
}

/// An axis in plot space: a log axis is drawn as a linear one over log10 of the values, so
/// every panel has the same chart type and the ticks are exactly the ones chosen here.
#[derive(Clone)]
struct Axis {
    title: String,
    log: bool,
    /// The plot-space range.
    span: Range<f64>,
    /// Each tick's place and label.
    ticks: Vec<(f64, String)>,
}

impl Axis {
    fn new(title: &str, log: bool, values: impl Iterator<Item = f64>) -> Axis {
        let place = |v: f64| if log { v.log10() } else { v };
        let (lo, hi) = padded(values.map(place), log);
        let ticks = if log {
            log_ticks(10f64.powf(lo), 10f64.powf(hi))
        } else {
            linear_ticks(lo, hi)
        };
        let labels = tick_labels(&ticks);
        Axis {
            title: title.to_string(),
            log,
            span: lo..hi,
            ticks: ticks.into_iter().map(place).zip(labels).collect(),
        }
    }

    fn place(&self, value: f64) -> f64 {
        if self.log {
            value.log10()
        } else {
            value
        }
    }

    /// The label of the tick at `place` (plotters hands back the key points given).
    fn label(&self, place: f64) -> String {
        let tick = self.ticks.iter().find(|t| t.0 == place);
        tick.map(|t| t.1.clone()).unwrap_or_default()
    }
}

/// The axis as plotters' coordinate: linear over the plot-space range, with the ticks as its
/// only key points, so the grid has a line at each labelled tick and none in between.
impl Ranged for Axis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        RangedCoordf64::from(self.span.clone()).map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.iter().map(|t| t.0).collect()
        }
    }

    fn range(&self) -> Range<f64> {
        self.span.clone()
    }
}

/// The range of `values` (plot space) with 5% more each side, so no marker sits on the frame;
/// a single value gets a range around it, and no value at all 0..1.
fn padded(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else if log {
        0.1
    } else if lo == 0.0 {
        1.0
    } else {
        0.1 * lo.abs()
    };
    (lo - pad, hi + pad)
}

/// The fewest labelled ticks on an axis.
const MIN_TICKS: usize = 3;

/// The fewest ticks on a linear axis: one more than on a log one, whose ticks are further apart.
const MIN_LINEAR_TICKS: usize = 4;

/// The most decades labelled on a log axis: a wider range labels every second (third...) one.
const MAX_DECADES: usize = 8;

/// The mantissas of log-axis ticks, coarsest first: decades, then 1-2-5, 1-2-3-5 and every
/// digit, the first that puts [`MIN_TICKS`] ticks inside the range.
const LOG_MANTISSAS: [&[i64]; 4] = [
    &[1],
    &[1, 2, 5],
    &[1, 2, 3, 5],
    &[1, 2, 3, 4, 5, 6, 7, 8, 9],
];

/// The f64 written `<m>e<k>`: so a tick is `3e-4` itself, not `3 * 10^-4` with its rounding,
/// and its label prints clean.
fn decimal(m: i64, k: i32) -> f64 {
    format!("{m}e{k}")
        .parse()
        .expect("an integer and an exponent make a decimal")
}

/// Ticks of a log axis over `lo..hi` (values, `0 < lo < hi`): the decades, or when fewer than
/// [`MIN_TICKS`] of them fall inside, the finer [`LOG_MANTISSAS`]; a range too narrow for any
/// (less than a factor of about 1.5) gets linear ticks.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let inside = |t: &f64| lo * (1.0 - 1e-9) <= *t && *t <= hi * (1.0 + 1e-9);
    let decades = lo.log10().floor() as i32..=hi.log10().ceil() as i32;
    for mantissas in LOG_MANTISSAS {
        let ticks: Vec<f64> = decades
            .clone()
            .flat_map(|k| mantissas.iter().map(move |&m| decimal(m, k)))
            .filter(inside)
            .collect();
        if ticks.len() >= MIN_TICKS {
            let every = if mantissas.len() == 1 {
                ticks.len().div_ceil(MAX_DECADES)
            } else {
                1
            };
            return ticks.into_iter().step_by(every).collect();
        }
    }
    linear_ticks(lo, hi)
}

/// Ticks of a linear axis over `lo..hi` (`lo < hi`): the multiples of the largest 1-2-5 step
/// that puts [`MIN_LINEAR_TICKS`] of them inside.
fn linear_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let tolerance = (hi - lo) * 1e-9;
    let top = (hi - lo).log10().ceil() as i32;
    // Twenty decades below the range's own reach every range whose ends f64 tells apart.
    for k in (top - 20..=top).rev() {
        for m in [5, 2, 1] {
            let step = decimal(m, k);
            let first = ((lo - tolerance) / step).ceil() as i64;
            let last = ((hi + tolerance) / step).floor() as i64;
            if last - first + 1 >= MIN_LINEAR_TICKS as i64 {
                return (first..=last).map(|n| decimal(n * m, k)).collect();
            }
        }
    }
    vec![lo, hi]
}

/// Compact tick labels in one notation and one precision per axis, so they compare at a
/// glance: `3.5 4.0 4.5`, `20 40`, or `1e-4 1e-3` and `5.0e-4 1.0e-3 1.5e-3` on an axis with a
/// tick below 0.01 or from 10^4 up.
fn tick_labels(ticks: &[f64]) -> Vec<String> {
    let scientific = ticks
        .iter()
        .any(|t| *t != 0.0 && !(1e-2..1e4).contains(&t.abs()));
    let shortest = |t: &f64| {
        if scientific {
            format!("{t:e}")
        } else {
            format!("{t}")
        }
    };
    let decimals = ticks
        .iter()
        .map(|t| {
            let text = shortest(t);
            let mantissa = text.split('e').next().unwrap_or_default();
            mantissa
                .split_once('.')
                .map_or(0, |(_, digits)| digits.len())
        })
        .max()
        .unwrap_or(0);
    ticks
        .iter()
        .map(|&t| {
            if scientific && t == 0.0 {
                "0".to_string()
            } else if scientific {
                format!("{t:.decimals$e}")
            } else {
                format!("{t:.decimals$}")
            }
        })
        .collect()
}

/// Font sizes, px (plotters' size: the SVG's `font-size` is this / 1.24).
const TITLE_SIZE: f64 = 22.0;
const AXIS_TITLE_SIZE: f64 = 18.0;
const TICK_SIZE: f64 = 16.0;
const LEGEND_SIZE: f64 = 16.0;

/// The grid's colour: light enough to read the data through.
const GRID: RGBColor = RGBColor(224, 224, 224);

/// Space around a plot, and between a title and the labels next to it, px.
const MARGIN: u32 = 16;
const TITLE_GAP: u32 = 8;

/// Plotters puts tick labels twice the tick mark length (5 px) from the axis.
const LABEL_DISTANCE: u32 = 10;

/// The lines' colours: Tableau 10 (tells its colours apart in print and for most colour
/// blindness), then plotters' 99-colour palette beyond ten lines.
const COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

fn colour(i: usize) -> RGBAColor {
    match COLOURS.get(i) {
        Some(c) => c.to_rgba(),
        None => Palette99::pick(i).to_rgba(),
    }
}

fn font(size: f64) -> TextStyle<'static> {
    TextStyle::from(FontDesc::new(
        FontFamily::SansSerif,
        size,
        FontStyle::Normal,
    ))
    .color(&BLACK)
}

/// The size of `text` at `size`, px: measured with the registered font, or where there is
/// none estimated (an average glyph 0.65 em wide, a digit's width in DejaVu Sans), as
/// plotters' ab_glyph fonts have no estimate of their own. The drawing measures text only here
/// (no plotters caption, no right-hand labels), so the SVG is laid out on a machine with no
/// font too.
fn text_size(text: &str, size: f64) -> (u32, u32) {
    font(size).font.box_size(text).unwrap_or_else(|_| {
        let width = 0.65 * size * text.chars().count() as f64;
        (width.ceil() as u32, (size / 1.24).ceil() as u32)
    })
}

/// The title across the top, the panels side by side below it.
fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, figure: &Figure) -> DrawResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (width, _) = root.dim_in_pixel();
    let title = font(TITLE_SIZE).pos(Pos::new(HPos::Center, VPos::Top));
    root.draw(&Text::new(
        figure.title,
        ((width / 2) as i32, MARGIN as i32),
        title,
    ))?;
    let (_, body) = root.split_vertically(MARGIN + text_size(figure.title, TITLE_SIZE).1);
    let (left, right) = body.split_horizontally(width / 2);
    panel(&left, &figure.panels[0])?;
    panel(&right, &figure.panels[1])?;
    root.present()?;
    Ok(())
}

/// One plot, framed, its grid at the ticks, its legend in a strip to its right.
fn panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &Panel) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let (width, _) = area.dim_in_pixel();
    let (plot_area, strip) = area.split_horizontally(width.saturating_sub(legend_width(panel)));
    let tick_height = text_size("0", TICK_SIZE).1;
    let widest_y_label = panel.y.ticks.iter().map(|t| text_size(&t.1, TICK_SIZE).0);
    let title_height = text_size(&panel.x.title, AXIS_TITLE_SIZE).1;
    let mut chart = ChartBuilder::on(&plot_area)
        .margin(MARGIN)
        .margin_right(0)
        .x_label_area_size(LABEL_DISTANCE + tick_height + TITLE_GAP + title_height)
        .y_label_area_size(
            LABEL_DISTANCE + widest_y_label.max().unwrap_or(0) + TITLE_GAP + title_height,
        )
        .build_cartesian_2d(panel.x.clone(), panel.y.clone())?;
    let (x_label, y_label) = (|v: &f64| panel.x.label(*v), |v: &f64| panel.y.label(*v));
    chart
        .configure_mesh()
        .bold_line_style(GRID)
        .light_line_style(TRANSPARENT)
        .axis_style(BLACK)
        .label_style(font(TICK_SIZE))
        .axis_desc_style(font(AXIS_TITLE_SIZE))
        .x_label_formatter(&x_label)
        .y_label_formatter(&y_label)
        .x_desc(&panel.x.title)
        .y_desc(&panel.y.title)
        .draw()?;
    let (x, y) = (&panel.x.span, &panel.y.span);
    chart.plotting_area().draw(&Rectangle::new(
        [(x.start, y.start), (x.end, y.end)],
        BLACK.stroke_width(1),
    ))?;
    for (i, series) in panel.series.iter().enumerate() {
        let points = series.points.iter().copied();
        chart.draw_series(LineSeries::new(points, colour(i).stroke_width(2)))?;
        let markers = series
            .points
            .iter()
            .map(|&p| Circle::new(p, 4, colour(i).filled()));
        chart.draw_series(markers)?;
    }
    legend(&strip, panel)
}

/// The legend's line sample, and the space between it and the entry's text, px.
const SAMPLE_WIDTH: i32 = 24;
const SAMPLE_GAP: i32 = 8;

fn legend_width(panel: &Panel) -> u32 {
    let widest = panel
        .series
        .iter()
        .map(|s| text_size(&s.name, LEGEND_SIZE).0);
    MARGIN + (SAMPLE_WIDTH + SAMPLE_GAP) as u32 + widest.max().unwrap_or(0) + MARGIN
}

/// The legend, top-aligned with the plot: a line sample and a name per line; lines past the
/// strip's height are counted in a last `+ N more`.
fn legend<DB: DrawingBackend>(strip: &DrawingArea<DB, Shift>, panel: &Panel) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let (_, height) = strip.dim_in_pixel();
    let row = (text_size("0", LEGEND_SIZE).1 + 10) as i32;
    let style = font(LEGEND_SIZE).pos(Pos::new(HPos::Left, VPos::Center));
    let fits = (height.saturating_sub(2 * MARGIN) as i32 / row).max(1) as usize;
    let shown = if panel.series.len() > fits {
        fits - 1
    } else {
        panel.series.len()
    };
    let x = MARGIN as i32;
    let mut y = MARGIN as i32 + row / 2;
    for (i, series) in panel.series.iter().take(shown).enumerate() {
        let sample = vec![(x, y), (x + SAMPLE_WIDTH, y)];
        strip.draw(&PathElement::new(sample, colour(i).stroke_width(2)))?;
        strip.draw(&Circle::new(
            (x + SAMPLE_WIDTH / 2, y),
            4,
            colour(i).filled(),
        ))?;
        let text = (x + SAMPLE_WIDTH + SAMPLE_GAP, y);
        strip.draw(&Text::new(series.name.as_str(), text, style.clone()))?;
        y += row;
    }
    if shown < panel.series.len() {
        let more = format!("+ {} more", panel.series.len() - shown);
        strip.draw(&Text::new(more, (x, y), style))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_axes_tick_their_decades_or_finer_steps_inside_the_range() {
        assert_eq!(log_ticks(1.5e-5, 2e-2), [1e-4, 1e-3, 1e-2]);
        // Thirteen decades: every second one.
        assert_eq!(
            log_ticks(1e-12, 1.0),
            [1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 1.0]
        );
        // Less than two decades inside: 1-2-5, then 1-2-3-5, then every digit.
        assert_eq!(log_ticks(2.6e-3, 0.12), [5e-3, 1e-2, 2e-2, 5e-2, 1e-1]);
        assert_eq!(log_ticks(2.3e-4, 1.07e-3), [3e-4, 5e-4, 1e-3]);
        assert_eq!(log_ticks(1.1, 4.9), [2.0, 3.0, 4.0]);
        // Narrower than any: linear steps.
        assert_eq!(log_ticks(2.1e-4, 2.9e-4), [2.2e-4, 2.4e-4, 2.6e-4, 2.8e-4]);
        for (lo, hi) in [
            (1e-9, 1e9),
            (0.9, 1.1),
            (7.7e-4, 9.9e-4),
            (0.011, 0.999),
            (3.0, 3.01),
        ] {
            let ticks = log_ticks(lo, hi);
            assert!(ticks.len() >= MIN_TICKS, "{lo}..{hi}: {ticks:?}");
            assert!(
                ticks.iter().all(|t| (lo..=hi).contains(t)),
                "{lo}..{hi}: {ticks:?}"
            );
        }
    }

    #[test]
    fn linear_axes_tick_a_1_2_5_step() {
        assert_eq!(linear_ticks(0.95, 2.05), [1.0, 1.2, 1.4, 1.6, 1.8, 2.0]);
        assert_eq!(linear_ticks(-3.0, 48.0), [0.0, 10.0, 20.0, 30.0, 40.0]);
        assert_eq!(linear_ticks(0.1125, 0.15), [0.12, 0.13, 0.14, 0.15]);
    }

    #[test]
    fn tick_labels_are_compact_in_one_notation_per_axis() {
        assert_eq!(tick_labels(&[3e-4, 5e-4, 1e-3]), ["3e-4", "5e-4", "1e-3"]);
        assert_eq!(tick_labels(&[0.0, 5e-4, 1e-3]), ["0", "5e-4", "1e-3"]);
        assert_eq!(tick_labels(&[5e-3, 1e-2, 1e-1]), ["5e-3", "1e-2", "1e-1"]);
        assert_eq!(tick_labels(&[0.1, 1.0, 10.0]), ["0.1", "1.0", "10.0"]);
        assert_eq!(tick_labels(&[20.0, 40.0, 60.0]), ["20", "40", "60"]);
        assert_eq!(tick_labels(&[-0.5, 0.0, 1.5]), ["-0.5", "0.0", "1.5"]);
        assert_eq!(tick_labels(&[3.5, 4.0, 4.5]), ["3.5", "4.0", "4.5"]);
        assert_eq!(
            tick_labels(&[0.0, 5e-4, 1e-3, 1.5e-3]),
            ["0", "5.0e-4", "1.0e-3", "1.5e-3"]
        );
    }

    /// Nothing in the library's unit tests registers a font (only `plot` does), so this draws
    /// as on a machine with none of FONT_PATHS.
    #[test]
    fn an_svg_is_drawn_without_any_font() {
        let grid = Grid::new(&[1e-3, 5e-4], &[0.01]).unwrap();
        let svg = render_svg(&Figure::new(&[], &grid, &METRICS[1])).unwrap();
        // plotters writes a text's content on a line of its own.
        assert!(svg.contains("\nQ1 (Ferrari-Canny)\n"), "{svg}");
        assert!(svg.contains("\nrelative density k = 0.01 m / r\n"), "{svg}");
    }
}
