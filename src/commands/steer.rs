//! Steering the default command's plan from standard input, one command per line (a terminal
//! or a pipe): pause, step, continue, end the stage, the next stage's alpha, restart, stop.
//!
//! The planner's requests ([`Control`]) are read by the planner at the end of an iterate;
//! pausing is done here, in the observer the planner calls after every iterate: a paused
//! observer does not return until it is told to. The viewer is fed before the observer waits,
//! so a paused plan shows its last iterate, and a pause changes nothing in the result.

use std::io::BufRead;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex, MutexGuard};
use std::time::Duration;

use crate::plan::control::Control;
/// The one-line help printed at the start of a steered run.
pub const HELP: &str = "commands (type one and Enter): p pause, s one more iterate, c continue, \
                        n end the alpha stage, a VALUE next stage's alpha, r restart, q stop";

/// How often a paused planner looks at a stop request that came by a signal (Ctrl-C), which
/// does not wake it.
const PAUSE_POLL: Duration = Duration::from_millis(100);

/// The commands' state, shared by the reader of standard input and the planner's observer.
pub struct Steering {
    control: &'static Control,
    pause: Mutex<Pause>,
    changed: Condvar,
    restart: AtomicBool,
    quit: AtomicBool,
}

/// Whether the plan is to pause, and the iterates it may still run while paused.
struct Pause {
    paused: bool,
    steps: usize,
}

/// One line of standard input, understood.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    Pause,
    Step,
    Continue,
    EndStage,
    Alpha(f64),
    Restart,
    Quit,
    Help,
}

/// A line of standard input that is not a command; the message says what is wrong.
#[derive(Debug, PartialEq, thiserror::Error)]
pub enum CommandError {
    #[error("`a` needs the alpha, m^2: `a 5e-4`")]
    NoAlpha,
    #[error("`a {0}`: {0} is not a number; e.g. `a 5e-4`")]
    NotANumber(String),
    #[error("unknown command `{0}`; {HELP}")]
    Unknown(String),
    #[error("`{command}` takes no value (got `{extra}`); {HELP}")]
    NoValue { command: String, extra: String },
}

impl Command {
    /// The command a line names (`None` for a blank line).
    pub fn parse(line: &str) -> Result<Option<Command>, CommandError> {
        let mut words = line.split_whitespace();
        let Some(word) = words.next() else {
            return Ok(None);
        };
        let command = match word {
            "p" => Command::Pause,
            "s" => Command::Step,
            "c" => Command::Continue,
            "n" => Command::EndStage,
            "r" => Command::Restart,
            "q" => Command::Quit,
            "h" | "?" | "help" => Command::Help,
            "a" => {
                let value = words.next().ok_or(CommandError::NoAlpha)?;
                let alpha: f64 = value
                    .parse()
                    .map_err(|_| CommandError::NotANumber(value.to_string()))?;
                Command::Alpha(alpha)
            }
            other => return Err(CommandError::Unknown(other.to_string())),
        };
        if let Some(extra) = words
            .next()
            .filter(|_| !matches!(command, Command::Alpha(_)))
        {
            return Err(CommandError::NoValue {
                command: word.to_string(),
                extra: extra.to_string(),
            });
        }
        Ok(Some(command))
    }
}

impl Steering {
    /// Steering over the program's `control`, with nothing asked yet; `const` for a `static`.
    pub const fn new(control: &'static Control) -> Steering {
        Steering {
            control,
            pause: Mutex::new(Pause {
                paused: false,
                steps: 0,
            }),
            changed: Condvar::new(),
            restart: AtomicBool::new(false),
            quit: AtomicBool::new(false),
        }
    }

    /// Reads commands from standard input on a thread of its own until it closes (a pipe's
    /// end changes nothing: the plan goes on). The thread is left blocked on its read when
    /// the program ends.
    pub fn listen(&'static self) {
        std::thread::spawn(move || {
            for line in std::io::stdin().lock().lines() {
                let Ok(line) = line else { break };
                match Command::parse(&line) {
                    Ok(Some(command)) => self.apply(command),
                    Ok(None) => {}
                    Err(why) => eprintln!("{why}"),
                }
            }
        });
    }

    /// Carries out a command, with a line saying what it does.
    pub fn apply(&self, command: Command) {
        let mut pause = self.lock();
        match command {
            Command::Pause => {
                pause.paused = true;
                eprintln!("pausing at the end of the current iterate");
            }
            Command::Step if pause.paused => pause.steps += 1,
            Command::Step => eprintln!("`s` steps a paused plan: `p` first"),
            Command::Continue => {
                (pause.paused, pause.steps) = (false, 0);
                eprintln!("continuing");
            }
            Command::EndStage => {
                self.control.end_stage();
                eprintln!("ending the alpha stage after this iterate");
            }
            Command::Alpha(alpha) => match self.control.set_next_alpha(alpha) {
                Ok(()) => eprintln!("the next stage's alpha: {alpha:e} m^2"),
                Err(why) => eprintln!("{why}"),
            },
            Command::Restart | Command::Quit => {
                let flag = match command {
                    Command::Restart => &self.restart,
                    _ => &self.quit,
                };
                flag.store(true, Ordering::Relaxed);
                self.control.stop();
                (pause.paused, pause.steps) = (false, 0);
            }
            Command::Help => eprintln!("{HELP}"),
        }
        self.changed.notify_all();
    }

    /// Called by the planner's observer after iterate `iteration`: while paused, waits until
    /// a step (then returns, to pause again after the next iterate), `c`, or a stop.
    pub fn at_iterate(&self, iteration: usize) {
        let mut pause = self.lock();
        if !pause.paused || self.control.stopped() {
            return;
        }
        eprintln!("paused at iteration {iteration}: `s` one more iterate, `c` continue");
        while pause.paused && !self.control.stopped() {
            if pause.steps > 0 {
                pause.steps -= 1;
                return;
            }
            pause = self
                .changed
                .wait_timeout(pause, PAUSE_POLL)
                .unwrap_or_else(|poisoned| poisoned.into_inner())
                .0;
        }
    }

    /// Takes the request to plan again (`r`).
    pub fn take_restart(&self) -> bool {
        self.restart.swap(false, Ordering::Relaxed)
    }

    /// Whether `q` was given.
    pub fn quit(&self) -> bool {
        self.quit.load(Ordering::Relaxed)
    }

    fn lock(&self) -> MutexGuard<'_, Pause> {
        // Whoever held it has left a whole state.
        self.pause
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_parse_to_commands_or_say_what_is_wrong() {
        assert_eq!(Command::parse("  p "), Ok(Some(Command::Pause)));
        assert_eq!(Command::parse(""), Ok(None));
        assert_eq!(Command::parse("a 5e-4"), Ok(Some(Command::Alpha(5e-4))));
        let why = |line: &str| Command::parse(line).unwrap_err().to_string();
        assert!(why("a").contains("needs the alpha"));
        assert!(why("a x").contains("not a number"));
        assert!(why("x").contains("unknown command `x`"));
        assert!(why("p 3").contains("takes no value"));
    }

    #[test]
    fn a_step_lets_exactly_one_iterate_through() {
        static CONTROL: Control = Control::new();
        static STEERING: Steering = Steering::new(&CONTROL);
        let steering = &STEERING;
        steering.apply(Command::Pause);
        steering.apply(Command::Step);
        // Paused with one step granted: the first pause point lets one iterate through...
        steering.at_iterate(1);
        // ...and the next one waits until told to continue.
        let waiting = std::thread::spawn(move || steering.at_iterate(2));
        std::thread::sleep(Duration::from_millis(300));
        assert!(!waiting.is_finished(), "a paused plan waits");
        steering.apply(Command::Continue);
        waiting.join().unwrap();
        steering.apply(Command::Quit);
        assert!(CONTROL.stopped() && steering.quit());
    }
}
