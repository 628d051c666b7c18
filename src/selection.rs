//! Which grasp of a plan to keep: the end of every alpha stage, closed and judged.
//!
//! Each stage of the continuation ends where the SQP cannot improve `Q_inf` at that kernel
//! width. A wide kernel rewards reaching round the object, a narrow one the contacts
//! themselves; which stage's grasp, once the fingers close onto the object
//! ([`crate::closing`]), holds the object best differs from object to object (on the bundled
//! scenes the last stage is not always the best). So the planner closes the fingers at the end
//! of every stage and keeps the grasp its [`Judge`] ranks highest, the last stage on a tie. The
//! judge is the project's evaluation of a grasp ([`crate::metrics::evaluate_grasp`]: the static
//! hold test, whether the hand envelops the object, then the weight margin and Q1); the planner
//! core only sees its ranking. The multi-start search ([`crate::approach`]) ranks its
//! approaches' grasps the same way.

use crate::closing::DofClosing;
use crate::kinematics::Configuration;

/// How well a closed grasp holds the object, as a judge ranks it: first the number of gravity
/// directions it holds against, then whether it is in form closure, then whether it
/// [envelops](Judgement::envelops) the object, then the weight multiple it carries in its
/// weakest direction (up to [`AMPLE_MULTIPLE`]), then the Ferrari-Canny Q1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Judgement {
    pub directions_held: usize,
    /// The contacts hold the object without friction
    /// ([`crate::metrics::Evaluation::form_closure`]).
    pub form_closure: bool,
    /// Fingers with a link in contact, and the hand's fingers ([`crate::robot::Fingers`]).
    pub fingers_touching: usize,
    pub fingers: usize,
    /// The smallest weight multiple over the gravity directions (0: drops the object).
    pub weakest_multiple: f64,
    pub q1: f64,
}

impl Judgement {
    /// The judgement of a grasp that cannot be evaluated: it holds nothing.
    pub const NOTHING: Judgement = Judgement {
        directions_held: 0,
        form_closure: false,
        fingers_touching: 0,
        fingers: 0,
        weakest_multiple: 0.0,
        q1: 0.0,
    };

    /// A power grasp wraps the hand round the object: every finger but at most one touches it
    /// (two of the Barrett's three; four of the Shadow's five). Of two grasps that hold alike,
    /// the enveloping one is kept even when the other carries more weight in its weakest
    /// direction: a grasp on fewer fingers rests on fewer contacts and loses the object sooner
    /// when a contact slips (in a physics simulation as on a real hand).
    pub fn envelops(&self) -> bool {
        self.fingers > 0 && self.fingers_touching + 1 >= self.fingers
    }

    /// Whether the search for a grasp can stop here: it holds in all six directions, in form
    /// closure, and envelops the object.
    pub fn is_enough(&self) -> bool {
        self.directions_held == 6 && self.form_closure && self.envelops()
    }

    /// Whether `self` ranks strictly above `other`. Weight multiples count up to
    /// [`AMPLE_MULTIPLE`]; multiples within [`MULTIPLE_TIE`] of each other are a tie, which Q1
    /// decides.
    pub fn better_than(&self, other: &Judgement) -> bool {
        let key = |j: &Judgement| (j.directions_held, j.form_closure, j.envelops());
        match key(self).cmp(&key(other)) {
            std::cmp::Ordering::Equal => {
                // `clamp` keeps a NaN a NaN, which then ranks above nothing.
                let counted = |j: &Judgement| j.weakest_multiple.clamp(0.0, AMPLE_MULTIPLE);
                let (mine, theirs) = (counted(self), counted(other));
                if (mine - theirs).abs() <= MULTIPLE_TIE * mine.max(theirs) {
                    self.q1 > other.q1
                } else {
                    mine > theirs
                }
            }
            order => order.is_gt(),
        }
    }
}

/// The weight multiple (in the weakest gravity direction) beyond which more does not rank a
/// grasp higher. A grasp that carries ten times the object's weight in every direction has
/// margin for the accelerations of a moving hand many times over; between two such grasps,
/// the one that resists every disturbing wrench better (Q1) is the better grasp. Below it a
/// larger multiple is a real margin and ranks first.
pub const AMPLE_MULTIPLE: f64 = 10.0;

/// The relative difference below which two weight multiples rank alike. The hold test's conic
/// solver resolves a multiple to about 1e-8 of itself, and many grasps carry the test's cap
/// (1000 times the weight) in every direction: compared exactly, the solver's last digits
/// would choose between them rather than Q1. A thousandth of the weight is no difference a
/// hand could tell.
pub const MULTIPLE_TIE: f64 = 1e-3;

/// Judges the grasp at a closed configuration (from another thread too: the planner judges
/// its stage ends while the SQP goes on).
pub type Judge<'a> = &'a (dyn Fn(&Configuration) -> Judgement + Sync);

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
