//! The live debugger: planner iterates, sent over a channel, logged to Rerun by a thread of
//! their own. This is the only code that knows rerun.
//!
//! The planner never waits for the viewer: it hands each iterate to an unbounded
//! `crossbeam-channel` (a send never blocks) and goes on; the viz thread owns the recording and
//! ships to its sinks at its own pace. A slow, absent or vanished viewer changes neither the
//! result nor the planner's timing beyond the cost of building the event.

mod colormap;
mod figures;
mod ghosts;
mod logger;
mod scene_data;

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use crossbeam_channel::{bounded, unbounded, Receiver, Sender};

pub use colormap::viridis;
pub use figures::{save_figures, Figure, FiguresError};
pub use ghosts::{ghosts, Ghost};
pub use logger::{Logger, METRICS, TIMELINE};
/// The address `--connect` streams to when none is given.
pub use rerun::DEFAULT_CONNECT_URL;
pub use scene_data::{plane_quad, SceneData};

use crate::baselines;
use crate::judge::Evaluation;
use crate::plan::control::Control;
use crate::plan::iterate::Iterate;
use crate::plan::observer::{Observer, Sink};
use crate::plan::pipeline::PlanError;
use crate::plan::report::PlanReport;
use crate::plan::setup::Setup;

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
        Blueprint, BlueprintPanel, Grid, Horizontal, SelectionPanel, Spatial3DView, Tabs,
        TextLogView, TimePanel, TimeSeriesView, Vertical,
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
            // The run as it goes, and beside it (a tab) the grasps it judged on the way.
            Tabs::new([
                Spatial3DView::new("grasp")
                    .with_origin("/")
                    .with_contents([
                        "/hand/**",
                        "/object/**",
                        "/fgt/**",
                        "/planes/**",
                        "/contacts/**",
                        "/evaluation/**",
                    ])
                    .into(),
                Spatial3DView::new("judged grasps")
                    .with_origin("/")
                    .with_contents([
                        "/object/mesh",
                        "/stages/**",
                        "/approaches/**",
                        "/refinement/**",
                    ])
                    .into(),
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

/// One recording stream and what it ships to (for messages).
pub struct Stream {
    /// `the recording FILE`, `the viewer at URL`, ...
    pub label: String,
    pub rec: rerun::RecordingStream,
}

/// One recording stream per requested sink, all of one recording (the same recording id), so
/// that a viewer that cannot keep up (or has vanished) never holds back the file. Sinks that
/// cannot be set up are left out with a warning. A file sink writes to `<file>.partial`, see
/// [`Viewer::finish`].
pub fn recording(scene_name: &str, sinks: &Sinks) -> (Vec<Stream>, Vec<String>) {
    let mut warnings = Vec::new();
    let mut targets: Vec<(String, Box<dyn rerun::sink::LogSink>)> = Vec::new();
    if let Some(path) = &sinks.save {
        match rerun::sink::FileSink::new(partial_path(path)) {
            Ok(sink) => targets.push((format!("the recording {}", path.display()), Box::new(sink))),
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
            Ok(uri) => targets.push((
                format!("the viewer at {url}"),
                Box::new(rerun::sink::GrpcSink::new(uri)),
            )),
            Err(e) => warnings.push(format!(
                "--connect {url}: not a viewer address ({e}); use e.g. {}",
                rerun::DEFAULT_CONNECT_URL
            )),
        }
    }
    // Unique per run, shared by the run's streams.
    let started = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let id = format!("{scene_name}-{started}-{}", std::process::id());
    let mut streams = Vec::new();
    for (label, sink) in targets {
        let rec = rerun::RecordingStreamBuilder::new("grasp_viz")
            .recording_id(id.clone())
            .recording_name(scene_name)
            .with_blueprint(blueprint())
            .set_sinks(vec![sink]);
        match rec {
            Ok(rec) => streams.push(Stream { label, rec }),
            Err(e) => warnings.push(format!("cannot start {label}: {e}")),
        }
    }
    (streams, warnings)
}

fn partial_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".partial");
    PathBuf::from(name)
}

#[derive(Clone)]
enum Event {
    Iterate(Arc<Iterate>),
    /// The summary (markdown), the grasp's evaluation and the ghosts of the grasps judged on
    /// the way, sent last.
    Finished(Arc<String>, Option<Arc<Evaluation>>, Arc<Vec<Ghost>>),
}

/// One viz thread: the channel to it, and where it hands back its warnings when it has
/// shipped everything.
struct Worker {
    label: String,
    sender: Sender<Event>,
    done: Receiver<Vec<String>>,
}

/// The viz threads (one per stream) and the channels to them.
pub struct Viewer {
    workers: Vec<Worker>,
}

/// How long the end of a run waits for a stream beyond its flush timeout before leaving it
/// behind (a gRPC sink whose viewer is gone can block its stream's shutdown for good).
const SHUTDOWN_GRACE: Duration = Duration::from_secs(2);

impl Viewer {
    /// Starts a viz thread per stream; each logs the static scene, then every event it
    /// receives.
    pub fn start(streams: Vec<Stream>, scene: SceneData) -> Viewer {
        let workers = streams
            .into_iter()
            .map(|Stream { label, rec }| {
                let (sender, receiver) = unbounded::<Event>();
                let (done_sender, done) = bounded(1);
                let scene = scene.clone();
                std::thread::spawn(move || {
                    let warnings = log_events(rec, scene, receiver);
                    let _ = done_sender.send(warnings);
                });
                Worker {
                    label,
                    sender,
                    done,
                }
            })
            .collect();
        Viewer { workers }
    }

    /// The planner's observer: the iterate into every stream's channel; never blocks.
    /// It is shown every iterate, the closing's rounds too: the viewer draws the fingers
    /// closing.
    pub fn observer(&self) -> impl Observer + '_ {
        Sink::every(move |it: &Iterate| {
            let it = Arc::new(it.clone());
            for w in &self.workers {
                let _ = w.sender.send(Event::Iterate(it.clone()));
            }
        })
    }

    /// Logs the final summary and the grasp's evaluation (contacts and hold verdict), waits
    /// for the viz threads to drain and their sinks to flush (a few seconds at most; a stream
    /// that takes longer is left behind with a warning), and moves a recorded file into place.
    /// Returns the warnings.
    pub fn finish(
        self,
        summary: String,
        evaluation: Option<&Evaluation>,
        ghosts: Vec<Ghost>,
        saved: Option<&Path>,
    ) -> Vec<String> {
        let finished = Event::Finished(
            Arc::new(summary),
            evaluation.cloned().map(Arc::new),
            Arc::new(ghosts),
        );
        let deadline = Instant::now() + FLUSH_TIMEOUT + SHUTDOWN_GRACE;
        let mut warnings = Vec::new();
        for w in self.workers {
            let _ = w.sender.send(finished.clone());
            drop(w.sender);
            match w.done.recv_deadline(deadline) {
                Ok(more) => warnings.extend(more),
                Err(_) => warnings.push(format!(
                    "{} did not take all data in time; left behind",
                    w.label
                )),
            }
        }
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

/// The body of a viz thread: the static scene, then every event until the channel closes;
/// then a flush. Returns the warnings.
fn log_events(
    rec: rerun::RecordingStream,
    scene: SceneData,
    events: Receiver<Event>,
) -> Vec<String> {
    let mut warnings = Vec::new();
    match Logger::new(rec.clone(), scene) {
        Ok(mut logger) => {
            for event in events {
                let result = match event {
                    Event::Iterate(it) => logger.iterate(&it),
                    Event::Finished(summary, evaluation, ghosts) => {
                        logger.finish(&summary, evaluation.as_deref(), &ghosts)
                    }
                };
                if let Err(e) = result {
                    warnings.push(format!("viewer: {e}; logging stopped"));
                    break;
                }
            }
        }
        Err(e) => warnings.push(format!("viewer: {e}; nothing logged")),
    }
    if let Err(e) = rec.flush_with_timeout(FLUSH_TIMEOUT) {
        warnings.push(format!("the viewer did not take all data: {e}"));
    }
    // Dropping the last handle closes the sink (a file is finished here).
    drop(rec);
    warnings
}

/// Plans `setup` on a thread of rayon's pool ([`baselines::plan_on_the_pool`]) while the viz
/// threads log every iterate to the streams (the planner never waits for them); `observer` sees
/// the iterates too. At the end the summary and the evaluation are logged and a recording saved
/// at `saved` is moved into place. Returns the plan's report and the viewer's warnings.
pub fn plan_with_recording(
    setup: &Setup,
    streams: Vec<Stream>,
    control: &Control,
    observer: &mut (dyn Observer + Send),
    saved: Option<&Path>,
) -> (Result<PlanReport, PlanError>, Vec<String>) {
    let viewer = Viewer::start(streams, SceneData::new(setup));
    let report = {
        let mut to_viewer = viewer.observer();
        baselines::plan_on_the_pool(
            setup,
            control,
            &mut Sink::every(|it: &Iterate| {
                to_viewer.observe(it);
                observer.observe(it);
            }),
        )
    };
    let (summary, evaluation, ghosts) = match &report {
        Ok(r) => (
            r.summary_markdown(&setup.scene.name),
            r.evaluation.as_ref(),
            ghosts(&setup.robot, &r.judged),
        ),
        Err(e) => (format!("{}: {e}", setup.scene.name), None, Vec::new()),
    };
    let warnings = viewer.finish(summary, evaluation, ghosts, saved);
    (report, warnings)
}
