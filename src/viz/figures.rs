//! Finished figures (PNG images, and a markdown table) as a recording of their own: the
//! `sweep` plots shown in the viewer beside the runs they summarise (the same application as
//! the runs' recordings, so one viewer lists them all).

use std::path::{Path, PathBuf};

use rerun::blueprint::{Blueprint, Grid, Spatial2DView, TextDocumentView, Vertical};

/// A figure to show: its name (the entity `figures/<name>`) and its PNG file's bytes.
pub struct Figure {
    pub name: String,
    pub png: Vec<u8>,
}

/// Why the figures' recording could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot record the figures to {}: {message}", path.display())]
pub struct FiguresError {
    pub path: PathBuf,
    pub message: String,
}

/// Writes `figures` and the `table` (markdown) to the recording `path` (named `name` in the
/// viewer), whole: to `<path>.partial`, then renamed.
pub fn save_figures(
    path: &Path,
    name: &str,
    figures: &[Figure],
    table: &str,
) -> Result<(), FiguresError> {
    let error = |message: String| FiguresError {
        path: path.to_path_buf(),
        message,
    };
    let partial = super::partial_path(path);
    let rec = rerun::RecordingStreamBuilder::new("grasp_viz")
        .recording_name(name)
        .with_blueprint(blueprint(figures))
        .save(&partial)
        .map_err(|e| error(e.to_string()))?;
    for figure in figures {
        rec.log_static(
            format!("figures/{}", figure.name),
            &rerun::EncodedImage::from_file_contents(figure.png.clone())
                .with_media_type(rerun::MediaType::PNG),
        )
        .map_err(|e| error(e.to_string()))?;
    }
    rec.log_static("summary", &rerun::TextDocument::from_markdown(table))
        .map_err(|e| error(e.to_string()))?;
    rec.flush_with_timeout(super::FLUSH_TIMEOUT)
        .map_err(|e| error(e.to_string()))?;
    // Dropping the last handle finishes the file.
    drop(rec);
    std::fs::rename(&partial, path).map_err(|e| error(e.to_string()))
}

/// The figures in a grid of 2D views above the table.
fn blueprint(figures: &[Figure]) -> Blueprint {
    let views = figures.iter().map(|f| {
        Spatial2DView::new(f.name.clone())
            .with_origin(format!("/figures/{}", f.name))
            .into()
    });
    Blueprint::new(
        Vertical::new([
            Grid::new(views).with_grid_columns(2).into(),
            TextDocumentView::new("summary")
                .with_origin("/summary")
                .into(),
        ])
        .with_row_shares([3.0, 1.0]),
    )
}
