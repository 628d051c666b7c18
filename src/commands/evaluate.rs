//! `grasp-viz evaluate RESULT.json`: the independent verdict on any grasp (the contacts on the
//! exact mesh, Q1, form closure and the hold test), printed or written as JSON.

use std::fmt::Write as _;
use std::path::PathBuf;

use super::output::write_output;
use super::{exit, Error};
use crate::judge::result_file::evaluate_result_file;
use crate::judge::{Evaluation, FIRM_Q1};

/// Judge a grasp by what keeps the object in the hand: contacts on the exact mesh, the
/// Ferrari-Canny Q1 and the static hold test under gravity along six directions, for any
/// result file (the planner's, or one written by hand with a base pose and joint values).
#[derive(clap::Args, Debug)]
pub struct EvaluateArgs {
    /// A result file (`*.result.json`).
    pub result: PathBuf,
    /// Friction coefficient of the contacts (default: the file's `evaluation.friction`, else 0.5).
    #[arg(long, allow_negative_numbers = true)]
    pub friction: Option<f64>,
    /// Object density in kg/m^3 (default: the file's `evaluation.density_kg_m3`, else 500).
    #[arg(long, allow_negative_numbers = true)]
    pub density: Option<f64>,
    /// Write the evaluation as JSON here instead of printing a summary.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Evaluates the result file's grasp and prints or writes the evaluation.
pub fn run(args: EvaluateArgs) -> Result<u8, Error> {
    let evaluation = evaluate_result_file(&args.result, args.friction, args.density)?;
    match args.out {
        Some(path) => {
            let json = serde_json::to_string_pretty(&evaluation)
                .expect("the evaluation has only serialisable fields");
            write_output(&path, &json)?;
        }
        None => print!("{}", describe_evaluation(&evaluation)),
    }
    Ok(exit::SUCCESS)
}

/// The evaluation as a few lines of text.
fn describe_evaluation(e: &Evaluation) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "links in contact: {} ({} contacts)",
        if e.links_in_contact.is_empty() {
            "none".to_string()
        } else {
            e.links_in_contact.join(", ")
        },
        e.contacts.len()
    );
    let _ = writeln!(
        out,
        "fingers touching: {} of {}{}",
        e.fingers_in_contact.len(),
        e.fingers,
        if e.fingers_in_contact.is_empty() {
            String::new()
        } else {
            format!(" ({})", e.fingers_in_contact.join(", "))
        }
    );
    let _ = writeln!(
        out,
        "Q1 {:.4e} (force closure: {}), friction {}, mass {:.3} kg",
        e.q1, e.force_closure, e.friction, e.mass_kg
    );
    let _ = writeln!(
        out,
        "Q1 without friction {:.4e} (form closure: {})",
        e.q1_frictionless, e.form_closure
    );
    if let Some(s) = &e.simulated {
        let _ = writeln!(
            out,
            "the simulated squeeze moved the object {:.2} mm",
            1e3 * s.squeeze_shift_m
        );
    }
    let _ = writeln!(
        out,
        "  gravity   static hold (weight multiple)   squeezed by the servos   simulated (moved)"
    );
    for (i, h) in e.hold.iter().enumerate() {
        let squeezed = e.squeezed.get(i).map_or("–".into(), |s| {
            format!(
                "{:.2}x{}",
                s.weight_multiple,
                if s.holds { "" } else { " (FAILS)" }
            )
        });
        let simulated =
            e.simulated
                .as_ref()
                .and_then(|s| s.loads.get(i))
                .map_or("–".into(), |l| match l.displacement_m {
                    Some(d) if l.holds => format!("holds ({:.2} mm)", 1e3 * d),
                    Some(d) => format!("DROPS ({:.2} mm)", 1e3 * d),
                    None => "DROPS (lost in the squeeze)".into(),
                });
        let _ = writeln!(
            out,
            "  {:<8}  {:>10.2}x{:<8}                  {squeezed:<22}   {simulated}",
            h.gravity,
            h.weight_multiple,
            if h.holds { "" } else { " (FAILS)" }
        );
    }
    let _ = writeln!(
        out,
        "holds (the verdict: all six directions in the simulated squeeze and load, and form \
         closure or Q1 of at least {FIRM_Q1}): {}",
        e.holds
    );
    out
}
