//! How a judge ranks grasps: the [`Judgement`] of an [`Evaluation`](super::Evaluation), the
//! order the planner's stage selection, multi-start search and refinement keep grasps by.

/// How well a closed grasp holds the object, as a judge ranks it: first whether it
/// [holds](Judgement::holds) (the verdict), then the number of gravity directions it holds
/// against, then whether it is in form closure, then whether it
/// [envelops](Judgement::envelops) the object, then the weight multiple it carries in its
/// weakest direction (up to [`AMPLE_MULTIPLE`]), then the Ferrari-Canny Q1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Judgement {
    pub directions_held: usize,
    /// The contacts hold the object without friction
    /// ([`super::Evaluation::form_closure`]).
    pub form_closure: bool,
    /// Fingers with a link in contact, and the hand's fingers ([`crate::model::robot::Fingers`]).
    pub fingers_touching: usize,
    pub fingers: usize,
    /// The smallest weight multiple over the gravity directions (0: drops the object).
    pub weakest_multiple: f64,
    pub q1: f64,
}

impl Judgement {
    /// The judgement of a grasp that holds against `directions_held` gravity directions, whose
    /// verdict's margins are `hold`, in form closure or not, with `fingers_touching` of its
    /// `fingers` touching, weight multiples capped at `cap` and Q1 `q1`.
    pub fn of(
        directions_held: usize,
        hold: &[super::HoldMargin],
        form_closure: bool,
        fingers_touching: usize,
        fingers: usize,
        cap: f64,
        q1: f64,
    ) -> Judgement {
        Judgement {
            directions_held,
            form_closure,
            fingers_touching,
            fingers,
            weakest_multiple: hold
                .iter()
                .map(|h| h.weight_multiple)
                .fold(f64::INFINITY, f64::min)
                .min(cap),
            q1,
        }
    }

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

    /// The verdict: the grasp holds in all six directions, and it is in form closure or resists
    /// disturbing wrenches with Q1 of at least [`FIRM_Q1`]. Six axis directions are a sample
    /// of "its weight from any direction"; a grasp held by friction with almost no Q1 carries
    /// them and little else (see [`FIRM_Q1`]).
    pub fn holds(&self) -> bool {
        firm(self.directions_held, self.form_closure, self.q1)
    }

    /// Whether the search for a grasp can stop here: it holds in all six directions, envelops
    /// the object, and is in form closure or resists disturbing wrenches with Q1 of at least
    /// [`ENOUGH_Q1`]. A surface of revolution (a bottle, a can, a glass) is never in form
    /// closure: without the Q1 clause the search plans every approach for it.
    pub fn is_enough(&self) -> bool {
        self.directions_held == 6 && self.envelops() && (self.form_closure || self.q1 >= ENOUGH_Q1)
    }

    /// Whether `self` ranks strictly above `other`. Weight multiples count up to
    /// [`AMPLE_MULTIPLE`]; multiples within [`MULTIPLE_TIE`] of each other are a tie, which Q1
    /// decides.
    pub fn better_than(&self, other: &Judgement) -> bool {
        let key = |j: &Judgement| (j.holds(), j.directions_held, j.form_closure, j.envelops());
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

/// Whether a grasp that holds in `directions_held` of the six gravity directions, in form
/// closure or not, with Q1 `q1`, holds: all six, and form closure or Q1 of at least
/// [`FIRM_Q1`] (the verdict of [`Judgement::holds`] and of the result file's
/// `evaluation.holds`).
pub fn firm(directions_held: usize, form_closure: bool, q1: f64) -> bool {
    directions_held == 6 && (form_closure || q1 >= FIRM_Q1)
}

/// The Q1 below which a grasp held by friction alone (no form closure) does not hold, though
/// the simulated squeeze and loads say it does in all six directions: such a grasp nearly
/// fails to resist some wrench, and in MuJoCo the squeeze's uneven forces find it (the
/// object creeps out through its soft friction, or the pinch spits it out). Chosen on the
/// tuning subsets of the generated families (variants 0 and 3 of each family: the bundled
/// Barrett and coupled Shadow, 60 grasps; the dex-urdf Allegro and Inspire, 30 each;
/// `tools/hold_in_mujoco.py`): the verdict agreed with MuJoCo on 108 of the 120 grasps without
/// the floor, 109 at 1e-4 (force closure), 111 at 0.03, 112 at 0.05 and 0.07, 107 at 0.1.
pub const FIRM_Q1: f64 = 0.05;

/// Why a grasp that holds in all six simulated directions does not hold, for the reports.
pub const BELOW_THE_FLOOR: &str = "held by friction alone, Q1 below the floor";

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

/// The Q1 at which a grasp that holds by friction, not form closure, ends the search
/// ([`Judgement::is_enough`]). Chosen on the tuning subset of the generated families (66 plans,
/// MuJoCo): with no Q1 clause (any grasp that holds and envelops is enough) the search stopped
/// at friction-only grasps of Q1 0.05 and 0.09 that MuJoCo dropped, where the full search had
/// gone on to ones of Q1 0.13 and 0.21 that held (57 of 66 held became 55); at 0.15 and at 0.2
/// none was lost (57), with 290 and 322 approaches planned instead of 464.
pub const ENOUGH_Q1: f64 = 0.15;
