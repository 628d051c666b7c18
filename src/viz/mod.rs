//! The live debugger: planner iterates, sent over a channel, logged to Rerun by a thread of
//! their own. This is the only code that knows rerun.
//!
//! The planner never waits for the viewer: it hands each iterate to an unbounded
//! `crossbeam-channel` (a send never blocks) and goes on; the viz thread owns the recording and
//! ships to its sinks at its own pace. A slow, absent or vanished viewer changes neither the
//! result nor the planner's timing beyond the cost of building the event.

mod colormap;
mod logger;
mod scene_data;

use std::path::{Path, PathBuf};
use std::thread::JoinHandle;
use std::time::Duration;

use crossbeam_channel::{unbounded, Sender};

pub use colormap::viridis;
pub use logger::{Logger, METRICS, TIMELINE};
pub use scene_data::{plane_quad, SceneData};

use crate::planner::Iterate;

/// Where the recording goes; several may be combined.
#[derive(Clone, Debug, Default)]
pub struct Sinks {
    /// Start a viewer (the `rerun` executable on PATH) and stream to it.
    pub spawn: bool,
    /// Stream to a running viewer at this URL (`rerun+http://HOST:PORT/proxy`).
    pub connect: Option<String>,
    /// Record to this `.rrd` file (written to a temporary file, renamed at the end).
    pub save: Option<PathBuf>,
}

/// How long the end of a run waits for a viewer to take the last data.
const FLUSH_TIMEOUT: Duration = Duration::from_secs(5);

impl Sinks {
    /// The default when no sink is asked for: spawn a viewer when `rerun` is on PATH and there
    /// is a display to show it on, else save the recording to `recording`.
    pub fn default_for(recording: PathBuf) -> Sinks {
        if viewer_available() {
            Sinks {
                spawn: true,
                ..Sinks::default()
            }
        } else {
            Sinks {
                save: Some(recording),
                ..Sinks::default()
            }
        }
    }

    pub fn is_empty(&self) -> bool {
        !self.spawn && self.connect.is_none() && self.save.is_none()
    }
}

/// Whether a `rerun` executable is on PATH and a display to show it on is likely present.
pub fn viewer_available() -> bool {
    let on_path = std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join("rerun").is_file()));
    let display = cfg!(any(target_os = "macos", target_os = "windows"))
        || std::env::var_os("DISPLAY").is_some()
        || std::env::var_os("WAYLAND_DISPLAY").is_some();
    on_path && display
}

/// The blueprint: the 3D scene large, the metric curves and the log beside it, the time panel
/// following the newest iteration.
pub fn blueprint() -> rerun::blueprint::Blueprint {
    use rerun::blueprint::components::{PanelState, PlayState};
    use rerun::blueprint::{
        Blueprint, BlueprintPanel, Grid, Horizontal, SelectionPanel, Spatial3DView, TextLogView,
        TimePanel, TimeSeriesView, Vertical,
    };
    // One plot per metric: their scales differ by orders of magnitude.
    let curves = Grid::new(METRICS.iter().map(|m| {
        TimeSeriesView::new(*m)
            .with_origin(format!("/metrics/{m}"))
            .into()
    }))
    .with_grid_columns(2);
    Blueprint::new(
        Horizontal::new([
            Spatial3DView::new("grasp")
                .with_origin("/")
                .with_contents([
                    "/hand/**",
                    "/object/**",
                    "/fgt/**",
                    "/planes/**",
                    "/contacts/**",
                ])
                .into(),
            Vertical::new([
                curves.into(),
                TextLogView::new("log").with_origin("/log").into(),
            ])
            .with_row_shares([3.0, 2.0])
            .into(),
        ])
        .with_column_shares([3.0, 2.0]),
    )
    .with_time_panel(
        TimePanel::new()
            .with_timeline(TIMELINE)
            .with_state(PanelState::Collapsed)
            .with_play_state(PlayState::Following),
    )
    .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Hidden))
    .with_selection_panel(SelectionPanel::new().with_state(PanelState::Hidden))
}

/// A recording stream to the requested sinks. Sinks that cannot be set up are left out with a
/// warning; `None` when none is left. A file sink writes to `<file>.partial`, see
/// [`Viewer::finish`].
pub fn recording(scene_name: &str, sinks: &Sinks) -> (Option<rerun::RecordingStream>, Vec<String>) {
    use rerun::sink::LogSink;
    let mut warnings = Vec::new();
    let mut list: Vec<Box<dyn LogSink>> = Vec::new();
    if let Some(path) = &sinks.save {
        match rerun::sink::FileSink::new(partial_path(path)) {
            Ok(sink) => list.push(Box::new(sink)),
            Err(e) => warnings.push(format!("cannot record to {}: {e}", path.display())),
        }
    }
    let mut grpc_urls = Vec::new();
    if sinks.spawn {
        match rerun::spawn(&rerun::SpawnOptions::default()) {
            Ok(_) => grpc_urls.push(rerun::DEFAULT_CONNECT_URL.to_string()),
            Err(e) => warnings.push(format!("cannot start the viewer: {e}")),
        }
    }
    if let Some(url) = &sinks.connect {
        grpc_urls.push(url.clone());
    }
    for url in grpc_urls {
        match url.parse() {
            Ok(uri) => list.push(Box::new(rerun::sink::GrpcSink::new(uri))),
            Err(e) => warnings.push(format!(
                "--connect {url}: not a viewer address ({e}); use e.g. {}",
                rerun::DEFAULT_CONNECT_URL
            )),
        }
    }
    if list.is_empty() {
        return (None, warnings);
    }
    let rec = rerun::RecordingStreamBuilder::new("grasp_viz")
        .recording_name(scene_name)
        .with_blueprint(blueprint())
        .set_sinks(list);
    match rec {
        Ok(rec) => (Some(rec), warnings),
        Err(e) => {
            warnings.push(format!("cannot start the recording: {e}"));
            (None, warnings)
        }
    }
}

fn partial_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".partial");
    PathBuf::from(name)
}

enum Event {
    /// The static scene, sent once, first.
    Scene(Box<SceneData>),
    Iterate(Box<Iterate>),
    Finished(String),
}

/// The viz thread and the channel to it.
pub struct Viewer {
    sender: Sender<Event>,
    thread: JoinHandle<Vec<String>>,
}

impl Viewer {
    /// Starts the viz thread and sends it the static scene; it then logs every event it
    /// receives.
    pub fn start(rec: rerun::RecordingStream, scene: SceneData) -> Viewer {
        let (sender, receiver) = unbounded::<Event>();
        let thread = std::thread::spawn(move || {
            let mut warnings = Vec::new();
            let mut logger: Option<Logger> = None;
            for event in receiver {
                let result = match (event, logger.as_mut()) {
                    (Event::Scene(scene), None) => {
                        Logger::new(rec.clone(), *scene).map(|l| logger = Some(l))
                    }
                    (Event::Iterate(it), Some(l)) => l.iterate(&it),
                    (Event::Finished(summary), Some(l)) => l.finish(&summary),
                    _ => Ok(()),
                };
                if let Err(e) = result {
                    warnings.push(format!("viewer: {e}; logging stopped"));
                    break;
                }
            }
            if let Err(e) = rec.flush_with_timeout(FLUSH_TIMEOUT) {
                warnings.push(format!("the viewer did not take all data: {e}"));
            }
            warnings
        });
        let _ = sender.send(Event::Scene(Box::new(scene)));
        Viewer { sender, thread }
    }

    /// The planner's observer: a copy of each iterate into the channel; never blocks.
    pub fn observer(&self) -> impl FnMut(&Iterate) + '_ {
        move |it: &Iterate| {
            let _ = self.sender.send(Event::Iterate(Box::new(it.clone())));
        }
    }

    /// Logs the final summary, waits for the viz thread to drain (and the sinks to flush, at
    /// most a few seconds), and moves a recorded file into place. Returns the warnings.
    pub fn finish(self, summary: String, saved: Option<&Path>) -> Vec<String> {
        let _ = self.sender.send(Event::Finished(summary));
        drop(self.sender);
        let mut warnings = self
            .thread
            .join()
            .unwrap_or_else(|_| vec!["the viz thread stopped unexpectedly".into()]);
        if let Some(path) = saved {
            let partial = partial_path(path);
            if partial.exists() {
                if let Err(e) = std::fs::rename(&partial, path) {
                    warnings.push(format!(
                        "cannot move the recording to {}: {e}",
                        path.display()
                    ));
                }
            }
        }
        warnings
    }
}
