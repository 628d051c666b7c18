//! Ships [`SceneData`] and planner iterates to a Rerun recording. Entity paths are part of the
//! interface (tests and users' blueprints rely on them):
//!
//! | entity | when | what |
//! |---|---|---|
//! | `object/mesh` | static | the normalised object mesh |
//! | `object/samples` | static positions, colours per iteration | samples coloured by contact strength |
//! | `hand/<link>` | per iteration | the link's world pose (Transform3D) |
//! | `hand/<link>/hull`, `hand/<link>/visual` | static | the link's hull and visual meshes |
//! | `fgt/boxes` | when they change | the boxes or cells the kernel evaluator used |
//! | `planes` | per iteration | separating planes between link pairs, translucent quads |
//! | `contacts/forces` | per iteration | contact forces of the binding wrench direction |
//! | `metrics/{q_inf,merit,step,rho,barrier_object,barrier_self}` | per iteration | scalars |
//! | `log` | per iteration and event | text |
//! | `result` | at the end | the final status and figures (text document) |
//! | `evaluation/contacts` | at the end | the contact set on the exact mesh, coloured by link |
//! | `evaluation/contacts/normals` | at the end | the object's outward normals at the contacts |
//! | `evaluation/hold` | at the end | the six gravity directions from the centre of mass: green holds, red drops (the squeezed hold test, the verdict) |
//! | `stages/<k>`, `approaches/<k>`, `refinement/<k>` | at the iteration each was judged | ghost hands of the grasps judged on the way (each stage's closed grasp, each approach's, each accepted refinement state, which clears the one before): green the kept one, grey the others that hold, red those that drop; `<path>/label` says which and its verdict |

use nalgebra::{Isometry3, Point3, Vector3};

use super::colormap::viridis;
use super::ghosts::Ghost;
use super::scene_data::{plane_quad, SceneData};
use crate::judge::hold::gravity_directions;
use crate::judge::Evaluation;
use crate::model::mesh::TriMesh;
use crate::plan::iterate::Iterate;

/// The timeline of SQP iterations.
pub const TIMELINE: &str = "iteration";

/// Names of the per-iteration scalar series, logged under `metrics/`.
pub const METRICS: [&str; 6] = [
    "q_inf",
    "merit",
    "step",
    "rho",
    "barrier_object",
    "barrier_self",
];

/// Length of the arrow of a full-strength unit normal force, m.
const FORCE_ARROW_LENGTH: f64 = 0.02;

/// Length of the contact normals and of the gravity arrows of the hold verdict, m.
const NORMAL_ARROW_LENGTH: f64 = 0.01;
const GRAVITY_ARROW_LENGTH: f64 = 0.05;

/// Colours of the hold verdict.
const HOLDS_RGB: [u8; 3] = [40, 200, 80];
const DROPS_RGB: [u8; 3] = [230, 50, 40];

/// Colours of the ghost hands: translucent, so that several overlap legibly.
const GHOST_KEPT_RGBA: [u8; 4] = [40, 200, 80, 110];
const GHOST_HOLDS_RGBA: [u8; 4] = [150, 150, 165, 70];
const GHOST_DROPS_RGBA: [u8; 4] = [230, 80, 60, 70];

pub struct Logger {
    rec: rerun::RecordingStream,
    scene: SceneData,
    /// The generation of the kernel cells logged last.
    kernel_generation: Option<u64>,
}

fn f32s(p: &Point3<f64>) -> [f32; 3] {
    [p.x as f32, p.y as f32, p.z as f32]
}

fn mesh3d(mesh: &TriMesh, rgba: [u8; 4]) -> rerun::Mesh3D {
    rerun::Mesh3D::new(mesh.vertices.iter().map(f32s))
        .with_triangle_indices(
            mesh.triangles
                .iter()
                .map(|t| rerun::TriangleIndices::from(*t)),
        )
        .with_albedo_factor(rerun::Rgba32::from_unmultiplied_rgba(
            rgba[0], rgba[1], rgba[2], rgba[3],
        ))
}

/// A link's world pose as a Rerun transform.
fn transform(pose: &Isometry3<f64>) -> rerun::Transform3D {
    let t = pose.translation.vector;
    let q = pose.rotation.coords;
    rerun::Transform3D::from_translation_rotation(
        [t.x as f32, t.y as f32, t.z as f32],
        rerun::Quaternion::from_xyzw([q.x as f32, q.y as f32, q.z as f32, q.w as f32]),
    )
}

impl Logger {
    /// Logs the static scene: coordinates, object, samples (positions), link meshes, series styles.
    pub fn new(
        rec: rerun::RecordingStream,
        scene: SceneData,
    ) -> rerun::RecordingStreamResult<Logger> {
        rec.log_static("/", &rerun::ViewCoordinates::RIGHT_HAND_Z_UP())?;
        rec.log_static(
            "object/mesh",
            &mesh3d(&scene.object_mesh, [200, 200, 210, 255]),
        )?;
        rec.log_static(
            "object/samples",
            &rerun::Points3D::new(scene.object_points.iter().map(f32s))
                .with_radii([rerun::Radius::new_ui_points(2.0)])
                .with_colors([viridis(0.0)]),
        )?;
        for link in &scene.links {
            if let Some(hull) = &link.hull {
                rec.log_static(
                    format!("hand/{}/hull", link.name),
                    &mesh3d(hull, [90, 140, 220, 160]),
                )?;
            }
            for (i, visual) in link.visual.iter().enumerate() {
                rec.log_static(
                    format!("hand/{}/visual/{i}", link.name),
                    &mesh3d(visual, [230, 230, 235, 255]),
                )?;
            }
        }
        for name in METRICS {
            rec.log_static(
                format!("metrics/{name}"),
                &rerun::SeriesLines::new().with_names([name]),
            )?;
        }
        for w in &scene.warnings {
            rec.log_static(
                "log",
                &rerun::TextLog::new(w.clone()).with_level(rerun::TextLogLevel::WARN),
            )?;
        }
        Ok(Logger {
            rec,
            scene,
            kernel_generation: None,
        })
    }

    /// Logs one accepted iterate on the `iteration` timeline.
    pub fn iterate(&mut self, it: &Iterate) -> rerun::RecordingStreamResult<()> {
        let rec = &self.rec;
        rec.set_time_sequence(TIMELINE, it.iteration as i64);
        for (link, pose) in self.scene.links.iter().zip(&it.link_poses) {
            rec.log(format!("hand/{}", link.name), &transform(pose))?;
        }
        // Contact strength on one fixed scale [0, 1] for the whole run, whatever alpha the
        // continuation is at (the iterate carries it normalised).
        rec.log(
            "object/samples",
            &rerun::Points3D::update_fields()
                .with_colors(it.contact_strength.iter().map(|&s| viridis(s))),
        )?;
        if self.kernel_generation != Some(it.kernel_generation) {
            let cells = &it.kernel_cells;
            rec.log(
                "fgt/boxes",
                &rerun::Boxes3D::from_centers_and_half_sizes(
                    cells.iter().map(|c| f32s(&c.centre)),
                    cells.iter().map(|c| {
                        let h = c.half_extent;
                        [h.x as f32, h.y as f32, h.z as f32]
                    }),
                )
                .with_colors([rerun::Color::from_unmultiplied_rgba(150, 150, 150, 40)]),
            )?;
            self.kernel_generation = Some(it.kernel_generation);
        }
        self.planes(it)?;
        let forces = &it.contact_forces;
        rec.log(
            "contacts/forces",
            &rerun::Arrows3D::from_vectors(forces.iter().map(|c| {
                let v = c.force * FORCE_ARROW_LENGTH;
                [v.x as f32, v.y as f32, v.z as f32]
            }))
            .with_origins(forces.iter().map(|c| f32s(&c.point)))
            .with_colors([rerun::Color::from_rgb(255, 200, 0)]),
        )?;
        let values = [
            it.q_inf,
            it.merit,
            it.step,
            it.rho,
            it.barrier_object,
            it.barrier_self,
        ];
        for (name, v) in METRICS.iter().zip(values) {
            rec.log(format!("metrics/{name}"), &rerun::Scalars::single(v))?;
        }
        // Iterations at DEBUG, so that the viewer's level filter can leave only the events
        // (alpha stages, closing, the grasp kept) at INFO.
        rec.log(
            "log",
            &rerun::TextLog::new(it.summary()).with_level(rerun::TextLogLevel::DEBUG),
        )?;
        for note in &it.notes {
            rec.log(
                "log",
                &rerun::TextLog::new(note.clone()).with_level(rerun::TextLogLevel::INFO),
            )?;
        }
        Ok(())
    }

    fn planes(&self, it: &Iterate) -> rerun::RecordingStreamResult<()> {
        let mut vertices = Vec::with_capacity(4 * it.planes.len());
        let mut triangles = Vec::with_capacity(2 * it.planes.len());
        for pair in &it.planes {
            let p = Point3::from(it.link_poses[pair.p].translation.vector);
            let q = Point3::from(it.link_poses[pair.q].translation.vector);
            let base = vertices.len() as u32;
            vertices.extend(plane_quad(pair, &p, &q, 0.01).iter().map(f32s));
            triangles.push([base, base + 1, base + 2]);
            triangles.push([base, base + 2, base + 3]);
        }
        self.rec.log(
            "planes",
            &rerun::Mesh3D::new(vertices)
                .with_triangle_indices(triangles.into_iter().map(rerun::TriangleIndices::from))
                .with_albedo_factor(rerun::Rgba32::from_unmultiplied_rgba(0, 160, 255, 70)),
        )
    }

    /// Logs the final status and figures and, when the grasp was evaluated, its contact set and
    /// hold verdict (at the last iteration's time, so they appear with the final pose); then
    /// the ghosts, each at its own time.
    pub fn finish(
        &self,
        summary: &str,
        evaluation: Option<&Evaluation>,
        ghosts: &[Ghost],
    ) -> rerun::RecordingStreamResult<()> {
        self.rec.log_static(
            "result",
            &rerun::TextDocument::from_markdown(summary.to_string()),
        )?;
        if let Some(evaluation) = evaluation {
            self.evaluation(evaluation)?;
        }
        self.rec.log(
            "log",
            &rerun::TextLog::new(summary.lines().next().unwrap_or("done").to_string())
                .with_level(rerun::TextLogLevel::INFO),
        )?;
        ghosts.iter().try_for_each(|ghost| self.ghost(ghost))
    }

    /// A ghost hand at the time it was judged: every link's hull (its visual meshes when it has
    /// none) at its pose, and a label at the base.
    fn ghost(&self, ghost: &Ghost) -> rerun::RecordingStreamResult<()> {
        let rec = &self.rec;
        rec.set_time_sequence(TIMELINE, ghost.iteration as i64);
        if let Some(before) = &ghost.replaces {
            rec.log(before.as_str(), &rerun::Clear::recursive())?;
        }
        let rgba = match (ghost.kept, ghost.holds) {
            (true, _) => GHOST_KEPT_RGBA,
            (false, true) => GHOST_HOLDS_RGBA,
            (false, false) => GHOST_DROPS_RGBA,
        };
        for (link, pose) in self.scene.links.iter().zip(&ghost.link_poses) {
            let path = format!("{}/{}", ghost.path, link.name);
            rec.log(path.clone(), &transform(pose))?;
            let meshes = link.hull.iter().chain(if link.hull.is_none() {
                link.visual.as_slice()
            } else {
                &[]
            });
            for (i, mesh) in meshes.enumerate() {
                rec.log(format!("{path}/mesh/{i}"), &mesh3d(mesh, rgba))?;
            }
        }
        let base = ghost
            .link_poses
            .first()
            .map_or([0.0; 3], |p| p.translation.vector.map(|x| x as f32).into());
        rec.log(
            format!("{}/label", ghost.path),
            &rerun::Points3D::new([base])
                .with_radii([rerun::Radius::new_ui_points(4.0)])
                .with_colors([rerun::Color::from_unmultiplied_rgba(
                    rgba[0], rgba[1], rgba[2], 255,
                )])
                .with_labels([ghost.label.clone()]),
        )
    }

    fn evaluation(&self, evaluation: &Evaluation) -> rerun::RecordingStreamResult<()> {
        let links: Vec<&str> = self.scene.links.iter().map(|l| l.name.as_str()).collect();
        let link_colour = |name: &str| {
            let i = links.iter().position(|l| *l == name).unwrap_or(0);
            viridis(i as f64 / links.len().max(2).saturating_sub(1) as f64)
        };
        let contacts = &evaluation.contacts;
        let points: Vec<[f32; 3]> = contacts
            .iter()
            .map(|c| c.point_m.map(|x| x as f32))
            .collect();
        self.rec.log(
            "evaluation/contacts",
            &rerun::Points3D::new(points.clone())
                .with_radii([rerun::Radius::new_ui_points(6.0)])
                .with_colors(contacts.iter().map(|c| link_colour(&c.link)))
                .with_labels(contacts.iter().map(|c| c.link.clone())),
        )?;
        self.rec.log(
            "evaluation/contacts/normals",
            &rerun::Arrows3D::from_vectors(
                contacts
                    .iter()
                    .map(|c| c.normal.map(|x| (x * NORMAL_ARROW_LENGTH) as f32)),
            )
            .with_origins(points),
        )?;
        let centre = evaluation.centre_of_mass_m.map(|x| x as f32);
        let verdict = evaluation.verdict_margins();
        let held = evaluation.held();
        let arrows: Vec<[f32; 3]> = verdict
            .iter()
            .map(|h| {
                let d = gravity_directions()
                    .into_iter()
                    .find(|(name, _)| *name == h.gravity)
                    .map_or(Vector3::zeros(), |(_, d)| d.into_inner());
                (d * GRAVITY_ARROW_LENGTH).map(|x| x as f32).into()
            })
            .collect();
        self.rec.log(
            "evaluation/hold",
            &rerun::Arrows3D::from_vectors(arrows)
                .with_origins(std::iter::repeat_n(centre, verdict.len()))
                .with_colors(held.iter().map(|&h| if h { HOLDS_RGB } else { DROPS_RGB }))
                .with_labels(verdict.iter().zip(&held).map(|(h, &holds)| {
                    format!(
                        "g {}: {}, {:.3}x weight",
                        h.gravity,
                        if holds { "holds" } else { "drops" },
                        h.weight_multiple
                    )
                })),
        )?;
        Ok(())
    }
}
