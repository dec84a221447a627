//! How a command fails: bad input (exit 2) or a failed computation (exit 1).

use std::process::ExitCode;

/// Why a command failed, which decides its exit code.
#[derive(Debug)]
pub(crate) enum Failure {
    /// The input is bad: a vehicle file, an option value. Exit code 2.
    BadInput(anyhow::Error),
    /// The computation failed on good input (e.g. no convergence). Exit code 1.
    Computation(anyhow::Error),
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
            "{option} {value} is not allowed: expected {allowed}"
        ))
    }

    /// Print the message to standard error and return the exit code.
    pub(crate) fn report(self) -> ExitCode {
        let (code, err) = match self {
            Self::BadInput(e) => (2, e),
            Self::Computation(e) => (1, e),
        };
        eprintln!("error: {err:#}");
        ExitCode::from(code)
    }
}

/// The result of a command.
pub(crate) type CmdResult = Result<(), Failure>;
