//! How the process meets signals. A closed pipe on stdout (`halfcar … | head -1`) ends it
//! quietly, as `cat` or ripgrep end: SIGPIPE's default action, status 141 in a shell. SIGINT
//! and SIGTERM remove the temporary files of the outputs in progress, leave every target as
//! it was, and exit with 130 and 143 (128 + the signal's number).

/// Installs the behaviour above; call once, first.
pub fn install() {
    #[cfg(unix)]
    {
        // Rust's runtime ignores SIGPIPE, so a closed pipe turns `println!` into a panic.
        // SAFETY: setting a signal's disposition to its default touches no Rust state.
        unsafe {
            libc::signal(libc::SIGPIPE, libc::SIG_DFL);
        }
        interrupts();
    }
}

/// A thread that waits for SIGINT or SIGTERM, then cleans up and exits. The cleanup runs on
/// that thread, not in a signal handler, so it may lock, allocate and remove files.
#[cfg(unix)]
fn interrupts() {
    use signal_hook::consts::{SIGINT, SIGTERM};
    // Without the thread the signals keep their default action (exit, temporary files left).
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) else {
        return;
    };
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            halfcar::output::remove_temporary_files();
            std::process::exit(128 + signal);
        }
    });
}
