//! `sweep`'s figures, from a fabricated 3 x 2 grid (the drawing is tested here, not the
//! planner): an SVG and a PNG per metric, whole axis titles clear of the tick labels, decade
//! ticks on the log axes, a light grid with a line per labelled tick only.

use std::path::Path;

use grasp_viz::commands::summary::{Figures, SummaryRow};
use grasp_viz::commands::sweep::{plot, Grid, FONT_PATHS, PLOT_SIZE};

const ALPHAS: [f64; 3] = [2.5e-4, 5e-4, 1e-3];
const RADII: [f64; 2] = [0.01, 0.005];

/// plotters' SVG grid lines are `<line>`s of this colour (the mesh's bold lines).
const GRID_STROKE: &str = "stroke=\"#E0E0E0\"";

/// A run that converged, with figures made up to give known axis ranges: Q_inf
/// `1e5 alpha^2 r / 0.01` spans 3.125e-3..0.1, Q1 `0.1 + 50 alpha` spans 0.1125..0.15.
fn row(alpha: f64, radius: f64) -> SummaryRow {
    SummaryRow {
        scene: format!("torus-alpha{alpha:e}-r{radius:e}"),
        object: "torus".to_string(),
        hand: "barrett".to_string(),
        method: "ipcc".to_string(),
        status: "converged".to_string(),
        figures: Some(Figures {
            q_inf: 1e5 * alpha * alpha * radius / 0.01,
            q1: Some(0.1 + 50.0 * alpha),
            hold_directions: Some(6),
            holds: Some(true),
            form_closure: Some(true),
            iterations: 10 + (alpha * 1e4) as usize,
            time_s: 100.0 * radius + 1e3 * alpha,
            radius_m: radius,
            alpha_m2: alpha,
            min_gap_m: 1e-3,
            max_penetration_m: 0.0,
            self_collision: false,
            physics: None,
        }),
        error: None,
    }
}

/// A `<text>` of an SVG: where plotters put it, its font size, and what it says.
struct Text {
    x: f64,
    y: f64,
    size: f64,
    content: String,
}

fn attribute(tag: &str, name: &str) -> f64 {
    let start = tag.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
    let end = start + tag[start..].find('"').unwrap();
    tag[start..end].parse().unwrap()
}

fn svg_texts(svg: &str) -> Vec<Text> {
    svg.split("<text")
        .skip(1)
        .map(|element| {
            let (tag, rest) = element.split_once('>').unwrap();
            let content = rest.split("</text>").next().unwrap().trim().to_string();
            Text {
                x: attribute(tag, "x"),
                y: attribute(tag, "y"),
                size: attribute(tag, "font-size"),
                content,
            }
        })
        .collect()
}

fn find<'a>(texts: &'a [Text], content: &str) -> Vec<&'a Text> {
    texts.iter().filter(|t| t.content == content).collect()
}

fn png_size(png: &[u8]) -> (u32, u32) {
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(&png[12..16], b"IHDR");
    let number = |at: usize| u32::from_be_bytes(png[at..at + 4].try_into().unwrap());
    (number(16), number(20))
}

#[test]
fn a_sweep_plots_an_svg_and_a_png_per_metric_with_whole_titles_and_decade_ticks() {
    let dir = tempfile::tempdir().unwrap();
    let grid = Grid::new(&ALPHAS, &RADII).unwrap();
    let rows: Vec<SummaryRow> = RADII
        .iter()
        .flat_map(|&r| ALPHAS.iter().map(move |&a| row(a, r)))
        .collect();
    let plots = plot(&rows, &grid, dir.path()).unwrap();

    // The PNGs need a font; without one they are skipped, with a warning, and the SVGs written.
    let font = FONT_PATHS.iter().any(|path| Path::new(path).is_file());
    assert_eq!(plots.warning.is_none(), font, "{:?}", plots.warning);
    for metric in ["q_inf", "q1", "iterations", "time"] {
        let svg = dir.path().join(format!("sweep_{metric}.svg"));
        let png = dir.path().join(format!("sweep_{metric}.png"));
        assert!(plots.files.contains(&svg), "{:?}", plots.files);
        assert_eq!(plots.files.contains(&png), font, "{:?}", plots.files);
        assert!(std::fs::metadata(&svg).unwrap().len() > 0, "{metric}");
        if font {
            assert_eq!(
                png_size(&std::fs::read(&png).unwrap()),
                PLOT_SIZE,
                "{metric}"
            );
        } else {
            eprintln!("SKIPPED: the PNG checks (no font): {:?}", plots.warning);
            assert!(!png.exists(), "{metric}");
        }
        let svg = std::fs::read_to_string(&svg).unwrap();
        let grid_lines = svg.matches(GRID_STROKE).count();
        assert!((1..30).contains(&grid_lines), "{metric}: {grid_lines}");
    }
    assert_eq!(plots.files.len(), if font { 8 } else { 4 });

    let svg = std::fs::read_to_string(dir.path().join("sweep_q_inf.svg")).unwrap();
    let texts = svg_texts(&svg);
    // The alpha axis (2.5e-4..1e-3, less than a decade): 1-2-3-5 steps, 2e-4 left outside.
    for label in ["3e-4", "5e-4", "1e-3"] {
        assert_eq!(find(&texts, label).len(), 1, "{label}");
    }
    assert!(find(&texts, "2e-4").is_empty());
    // The Q_inf axis (3.125e-3..0.1, two decades inside it): 1-2-5 steps, on both panels.
    for label in ["5e-3", "1e-2", "2e-2", "5e-2", "1e-1"] {
        assert_eq!(find(&texts, label).len(), 2, "{label}");
    }
    // The density axis (k = 1, 2): linear, one precision.
    for label in ["1.0", "1.2", "1.4", "1.6", "1.8", "2.0"] {
        assert_eq!(find(&texts, label).len(), 1, "{label}");
    }
    for entry in [
        "r = 10 mm",
        "r = 5 mm",
        "alpha = 2.5e-4 m^2",
        "alpha = 1e-3 m^2",
    ] {
        assert_eq!(find(&texts, entry).len(), 1, "{entry}");
    }
    // The x title below the tick labels (its top under their bottom), not over them.
    let x_title = find(&texts, "initial alpha (m^2)")[0];
    let tick = find(&texts, "3e-4")[0];
    assert!(
        x_title.y - x_title.size >= tick.y + tick.size,
        "{} {}",
        x_title.y,
        tick.y
    );

    let svg = std::fs::read_to_string(dir.path().join("sweep_q1.svg")).unwrap();
    let texts = svg_texts(&svg);
    // The y title whole: in the figure, and left of the widest tick label (0.65 em a digit).
    let y_titles = find(&texts, "Q1 (Ferrari-Canny)");
    assert_eq!(
        y_titles.len(),
        3,
        "the figure's title and each panel's y title"
    );
    let y_title = y_titles[1];
    let half_length = 0.65 * y_title.size * y_title.content.len() as f64 / 2.0;
    assert!(y_title.x >= 0.0 && y_title.y - half_length >= 0.0);
    assert!(y_title.y + half_length <= f64::from(PLOT_SIZE.1));
    for label in ["0.12", "0.13", "0.14", "0.15"] {
        let tick = find(&texts, label)[0];
        let left = tick.x - 0.65 * tick.size * label.len() as f64;
        assert!(y_title.x + y_title.size <= left, "{label}: {left}");
    }
}
