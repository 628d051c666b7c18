//! Which grasp of a plan to keep: the end of every alpha stage, closed and judged.
//!
//! Each stage of the continuation ends where the SQP cannot improve `Q_inf` at that kernel
//! width. A wide kernel rewards reaching round the object, a narrow one the contacts
//! themselves; which stage's grasp, once the fingers close onto the object
//! ([`crate::closing`]), holds the object best differs from object to object (on the bundled
//! scenes the last stage is not always the best). So the planner closes the fingers at the end
//! of every stage and keeps the grasp its [`Judge`] ranks highest, the last stage on a tie. The
//! judge is the project's evaluation of a grasp ([`crate::metrics::evaluate_grasp`]: the static
//! hold test, then Q1); the planner core only sees its ranking.

use crate::closing::DofClosing;
use crate::kinematics::Configuration;

/// How well a closed grasp holds the object, as a judge ranks it: first the number of gravity
/// directions it holds against, then the weight multiple it carries in its weakest direction,
/// then the Ferrari-Canny Q1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Judgement {
    pub directions_held: usize,
    /// The smallest weight multiple over the gravity directions (0: drops the object).
    pub weakest_multiple: f64,
    pub q1: f64,
}

impl Judgement {
    /// The judgement of a grasp that cannot be evaluated: it holds nothing.
    pub const NOTHING: Judgement = Judgement {
        directions_held: 0,
        weakest_multiple: 0.0,
        q1: 0.0,
    };

    /// Whether `self` ranks strictly above `other`.
    pub fn better_than(&self, other: &Judgement) -> bool {
        let key = |j: &Judgement| (j.directions_held, j.weakest_multiple, j.q1);
        let (a, b) = (key(self), key(other));
        match a.0.cmp(&b.0) {
            std::cmp::Ordering::Equal => (a.1, a.2)
                .partial_cmp(&(b.1, b.2))
                .is_some_and(|o| o.is_gt()),
            order => order.is_gt(),
        }
    }
}

/// Judges the grasp at a closed configuration.
pub type Judge<'a> = &'a dyn Fn(&Configuration) -> Judgement;

/// A stage end after closing, with its judgement.
#[derive(Clone, Debug)]
pub struct Candidate {
    /// The kernel width of the stage, m^2.
    pub alpha: f64,
    /// Accepted SQP iterations when the stage ended.
    pub iteration: usize,
    pub judgement: Judgement,
    /// The closed grasp and what the closing did per joint variable.
    pub configuration: Configuration,
    pub closing: Vec<DofClosing>,
}

/// The index of the candidate to keep: the best judged, the later one on a tie; `None` for no
/// candidates.
pub fn best(candidates: &[Candidate]) -> Option<usize> {
    (0..candidates.len()).reduce(|kept, i| {
        if candidates[kept]
            .judgement
            .better_than(&candidates[i].judgement)
        {
            kept
        } else {
            i
        }
    })
}
