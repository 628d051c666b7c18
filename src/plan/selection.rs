//! Which grasp of a plan to keep: the end of every alpha stage, closed and judged.
//!
//! Each stage of the continuation ends where the SQP cannot improve `Q_inf` at that kernel
//! width. A wide kernel rewards reaching round the object, a narrow one the contacts
//! themselves; which stage's grasp, once the fingers close onto the object
//! ([`crate::plan::closing`]), holds the object best differs from object to object (on the bundled
//! scenes the last stage is not always the best). So the planner closes the fingers at the end
//! of every stage and keeps the grasp its [`Judge`] ranks highest, the last stage on a tie. The
//! judge is the project's evaluation of a grasp ([`crate::judge::evaluate_grasp`]: the static
//! hold test, whether the hand envelops the object, then the weight margin and Q1); the planner
//! core only sees its ranking. The multi-start search ([`crate::plan::approach`]) ranks its
//! approaches' grasps the same way.

use crate::judge::Judgement;
use crate::model::kinematics::Configuration;
use crate::plan::closing::DofClosing;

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
    /// The viewer's timeline (`Iterate::iteration`) when the stage ended.
    pub reported: usize,
    pub judgement: Judgement,
    /// The closed grasp and what the closing did per joint variable.
    pub configuration: Configuration,
    pub closing: Vec<DofClosing>,
}

/// Whether the judged stage ends say the rest of the continuation would not change the
/// outcome, so the SQP can end before the last alpha (`closing.stop_early`):
/// - the best stage end so far ([`best`]) is enough ([`Judgement::is_enough`], the
///   multi-start search's stop rule) and a later stage end ranked no higher: the stages that
///   follow narrow the kernel toward the surface, and once a grasp that holds has stopped
///   improving they rarely change which one is kept (on the 60 validation objects and the 20
///   bundled scenes, the kept stage end of the chosen approach stayed the same on 76 of 80
///   plans, the other 4 alike in directions held, form closure and envelopment);
/// - or `bar`, the best grasp of the search's earlier approaches, ranks above the best stage
///   end so far, and the [`ABANDON_AFTER`] stage ends after it ranked no higher: an approach
///   that has stopped improving below the bar is most likely one the search will not keep.
pub fn continuation_done(candidates: &[Candidate], bar: Option<&Judgement>) -> bool {
    let Some(b) = best(candidates) else {
        return false;
    };
    let (kept, since) = (&candidates[b].judgement, candidates.len() - 1 - b);
    (kept.is_enough() && since >= 1)
        || bar.is_some_and(|bar| bar.better_than(kept) && since >= ABANDON_AFTER)
}

/// Stage ends without improvement after which an approach below the search's best so far is
/// given up ([`continuation_done`]).
pub const ABANDON_AFTER: usize = 2;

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
