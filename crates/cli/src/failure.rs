//! How a command fails: bad input (exit 2), a failed computation (exit 1) or an interrupt
//! (exit 130, the shell's code for Ctrl-C); and how a number is shown in a message.

use std::process::ExitCode;

/// Exit code of a run stopped by Ctrl-C (128 + SIGINT, as a shell reports it).
pub(crate) const EXIT_INTERRUPTED: u8 = 130;

/// Why a command failed, which decides its exit code.
#[derive(Debug)]
pub(crate) enum Failure {
    /// The input is bad: a vehicle file, an option value. Exit code 2.
    BadInput(anyhow::Error),
    /// The computation failed on good input (e.g. no convergence). Exit code 1.
    Computation(anyhow::Error),
    /// Ctrl-C stopped the run; whatever was finished has been written, marked as such.
    /// The message says what. Exit code 130.
    Interrupted(String),
}

impl Failure {
    /// Bad input, from any error.
    pub(crate) fn input(e: impl Into<anyhow::Error>) -> Self {
        Self::BadInput(e.into())
    }

    /// A failed computation, from any error.
    pub(crate) fn compute(e: impl Into<anyhow::Error>) -> Self {
        Self::Computation(e.into())
    }

    /// A failure of the vehicle chain: a refused vehicle file (or unknown stiffness, wrong
    /// scale count) is bad input, a computation on a valid file that fails is not.
    pub(crate) fn vehicle(e: kandc_vehicle::Error) -> Self {
        if e.is_bad_input() {
            Self::input(e)
        } else {
            Self::compute(e)
        }
    }

    /// A failure of the study: bad input as [`kandc_study::StudyError::is_bad_input`] says,
    /// else a failed computation.
    pub(crate) fn study(e: kandc_study::StudyError) -> Self {
        if e.is_bad_input() {
            Self::input(e)
        } else {
            Self::compute(e)
        }
    }

    /// Bad input: `option`'s `value` is outside what the command accepts (`allowed`).
    pub(crate) fn out_of_range(option: &str, value: f64, allowed: &str) -> Self {
        Self::input(anyhow::anyhow!(
            "{option} {} is not allowed: expected {allowed}",
            show(value)
        ))
    }

    /// Print the message to standard error and return the exit code.
    pub(crate) fn report(self) -> ExitCode {
        let (code, text) = match self {
            Self::BadInput(e) => (2, format!("error: {e:#}")),
            Self::Computation(e) => (1, format!("error: {e:#}")),
            Self::Interrupted(what) => (EXIT_INTERRUPTED, format!("interrupted: {what}")),
        };
        eprintln!("{text}");
        ExitCode::from(code)
    }
}

/// The result of a command.
pub(crate) type CmdResult = Result<(), Failure>;

/// A number for a message, as [`kandc_vehicle::Num`] writes it (shortest decimal between 1e-4
/// and 1e6, `{:.6e}` beyond, words for what is not finite).
pub(crate) fn show(v: f64) -> String {
    kandc_vehicle::Num(v).to_string()
}

#[cfg(test)]
mod tests {
    use super::show;

    #[test]
    fn numbers_in_messages_are_short_and_never_nan() {
        assert_eq!(show(1.5), "1.5");
        assert_eq!(show(-0.0), "0");
        assert_eq!(show(1e300), "1.000000e300");
        assert_eq!(show(-2.5e-7), "-2.500000e-7");
        assert_eq!(show(f64::NAN), "not a number");
        assert_eq!(show(f64::NEG_INFINITY), "-infinity");
        assert_eq!(show(999_999.5), "999999.5");
        assert_eq!(show(1e6), "1.000000e6");
    }
}
