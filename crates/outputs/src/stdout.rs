//! Standard output of the commands. A closed pipe (`cmd | head -1`) ends a
//! command quietly with exit code 0, as `head` expects; any other failure
//! to write (a full disk) is a one-line error on standard error and exit
//! code 1, never a panic or a silent success.

use std::io::{IsTerminal, Write};

/// Writes `text` to standard output and flushes it.
pub fn write(text: &str) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes()).and_then(|()| out.flush())
}

/// Ends the command after a failed write to standard output: quietly on a
/// closed pipe, else with the one-line error.
pub fn exit_after(e: &std::io::Error) -> ! {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        crate::interrupt::exit(0);
    }
    crate::interrupt::fail(&format!("error: cannot write to standard output: {e}\n"))
}

/// The command line parsed into `C`, or the end of the command: help and
/// version written to standard output (checked like any output), a usage
/// error to standard error with clap's exit code. The command's handling
/// of SIGINT and SIGTERM starts here ([`crate::interrupt`]).
pub fn parse_args<C: clap::Parser>() -> C {
    crate::interrupt::install();
    match C::try_parse() {
        Ok(c) => c,
        Err(e) if e.use_stderr() => {
            let _ = e.print();
            std::process::exit(e.exit_code());
        }
        Err(e) => {
            let styled = e.render();
            let text = if std::io::stdout().is_terminal() {
                styled.ansi().to_string()
            } else {
                styled.to_string()
            };
            if let Err(w) = write(&text) {
                exit_after(&w);
            }
            std::process::exit(e.exit_code());
        }
    }
}
