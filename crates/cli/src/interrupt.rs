//! Ctrl-C (SIGINT): exit 130 with no partial output, except in the optimising commands
//! (`optimize`, `study`, `moea`), which stop at the next generation boundary, write what is
//! finished marked as such (`"complete": false` and the stop reason) and then exit 130.
//!
//! The handler is installed once, at start. In its default mode it ends the process at once
//! with code 130: an output being written is then either complete or absent (see
//! [`crate::output`]), and its temporary files are removed by a later run. A command that can
//! stop cleanly calls [`stop_at_generation`]; the first Ctrl-C then only sets a flag that the
//! optimiser's progress callback reads, and a second one ends the process at once.
//!
//! Test hook: `KANDC_TEST_INTERRUPT_AT_GENERATION=<g>` makes [`interrupted_at`] answer as if
//! Ctrl-C had been pressed during generation `g` (0 = the initial population), so that the
//! test of the interrupted path does not depend on timing. Nothing else reads it.

use std::sync::atomic::{AtomicBool, Ordering};

use crate::failure::EXIT_INTERRUPTED;

/// Whether Ctrl-C stops at a generation boundary instead of exiting at once.
static GRACEFUL: AtomicBool = AtomicBool::new(false);
/// Whether Ctrl-C has been pressed (in graceful mode).
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Install the handler (once per process, at start).
pub(crate) fn install() {
    // A failure to install leaves Ctrl-C's default action (the process ends by the signal,
    // the same outcome as exit 130 without output); nothing else depends on it.
    let _ = ctrlc::set_handler(|| {
        if GRACEFUL.load(Ordering::SeqCst) && !INTERRUPTED.swap(true, Ordering::SeqCst) {
            eprintln!(
                "\ninterrupt: stopping after the current generation (Ctrl-C again to quit now)"
            );
        } else {
            std::process::exit(i32::from(EXIT_INTERRUPTED));
        }
    });
}

/// From now on, Ctrl-C stops the optimisation at the next generation boundary.
pub(crate) fn stop_at_generation() {
    GRACEFUL.store(true, Ordering::SeqCst);
}

/// Whether Ctrl-C has asked the optimisation to stop, asked at the end of `generation`
/// (0-based; see the test hook in the module doc).
pub(crate) fn interrupted_at(generation: usize) -> bool {
    static HOOK: std::sync::OnceLock<Option<usize>> = std::sync::OnceLock::new();
    let hook = HOOK.get_or_init(|| {
        std::env::var("KANDC_TEST_INTERRUPT_AT_GENERATION")
            .ok()
            .and_then(|v| v.trim().parse().ok())
    });
    if hook.is_some_and(|g| generation >= g) {
        INTERRUPTED.store(true, Ordering::SeqCst);
    }
    INTERRUPTED.load(Ordering::SeqCst)
}
