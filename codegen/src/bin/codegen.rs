//! `codegen MODEL.lag --out FILE.rs | --report`: runs the generator on one model file and writes
//! the generated Rust to a file (or, with `--report`, prints the readable list of non-zero
//! symbolic entries), then the time of each stage on standard error. The Rust goes to a file,
//! not to standard output, because Symbolica prints its licence notice there.

use std::process::ExitCode;

const USAGE: &str = "usage: codegen MODEL.lag (--out FILE.rs | --report)

Runs railride's generator on one model file.
  --out FILE.rs  write the generated Rust module to FILE.rs
  --report       print the non-zero symbolic matrix entries";

fn main() -> ExitCode {
    let mut file = None;
    let mut out = None;
    let mut show_report = false;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--report" => show_report = true,
            "--out" => match args.next() {
                Some(path) => out = Some(path),
                None => {
                    eprintln!("codegen: --out needs a file name\n\n{USAGE}");
                    return ExitCode::from(2);
                }
            },
            "-h" | "--help" => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            other if other.starts_with('-') || file.is_some() => {
                eprintln!("codegen: unexpected argument `{other}`\n\n{USAGE}");
                return ExitCode::from(2);
            }
            other => file = Some(other.to_string()),
        }
    }
    let Some(file) = file else {
        eprintln!("codegen: no model file given\n\n{USAGE}");
        return ExitCode::from(2);
    };
    if out.is_none() && !show_report {
        eprintln!("codegen: give --out FILE.rs or --report\n\n{USAGE}");
        return ExitCode::from(2);
    }
    let source = match std::fs::read_to_string(&file) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("codegen: cannot read {file}: {e}");
            return ExitCode::from(2);
        }
    };
    match codegen::generate(&file, &source) {
        Ok(g) => {
            if show_report {
                print!("{}", codegen::report(&g));
            }
            if let Some(path) = &out
                && let Err(e) = std::fs::write(path, &g.rust)
            {
                eprintln!("codegen: cannot write {path}: {e}");
                return ExitCode::FAILURE;
            }
            let t = g.timings;
            eprintln!(
                "codegen {file}: parse {:.1} ms, derive {:.1} ms, check {:.1} ms, emit {:.1} ms, total {:.1} ms",
                ms(t.parse),
                ms(t.derive),
                ms(t.check),
                ms(t.emit),
                ms(t.total())
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprint!("{e}");
            ExitCode::FAILURE
        }
    }
}

fn ms(d: std::time::Duration) -> f64 {
    d.as_secs_f64() * 1e3
}
