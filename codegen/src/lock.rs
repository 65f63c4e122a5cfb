//! The one way into Symbolica. An unlicensed Symbolica instance allows one Symbolica thread
//! per user and aborts any other, so every use in a process runs on a single long-lived worker
//! thread, and that thread first takes an exclusive file lock that it keeps until the process
//! ends. Parallel test threads queue on the worker; parallel cargo processes (two builds, a
//! build and a test binary) wait on the file lock instead of aborting.

use std::fs::File;
use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};
use std::path::PathBuf;
use std::sync::mpsc::{Sender, channel};
use std::sync::{Mutex, OnceLock};

type Job = Box<dyn FnOnce() + Send>;

static WORKER: OnceLock<Mutex<Sender<Job>>> = OnceLock::new();

/// Where the cross-process lock lives: one file per user, since the limit is per user.
pub fn lock_path() -> PathBuf {
    let user = std::env::var("USER")
        .or_else(|_| std::env::var("USERNAME"))
        .unwrap_or_else(|_| "user".to_string());
    std::env::temp_dir().join(format!("railride-symbolica-{user}.lock"))
}

fn worker() -> &'static Mutex<Sender<Job>> {
    WORKER.get_or_init(|| {
        let (tx, rx) = channel::<Job>();
        std::thread::Builder::new()
            .name("symbolica".into())
            .spawn(move || {
                // Symbolica reports what it cannot compute (0⁻¹, 0⁰) as tracing warnings; they
                // go to standard error, so that standard output carries only what the program
                // prints. Another subscriber set before this one is kept.
                let _ = tracing_subscriber::fmt()
                    .with_writer(std::io::stderr)
                    .try_init();
                // Held, not dropped, for the life of the process: Symbolica's thread allowance
                // stays in use while this thread lives.
                let _lock = take_file_lock();
                for job in rx {
                    job();
                }
            })
            .expect("cannot spawn the Symbolica worker thread");
        Mutex::new(tx)
    })
}

/// Blocks until this process holds the per-user lock file. If the file cannot be opened the
/// process goes on without it: the in-process worker still serialises its own threads.
fn take_file_lock() -> Option<File> {
    let path = lock_path();
    let file = File::options()
        .create(true)
        .truncate(false)
        .write(true)
        .open(&path)
        .ok()?;
    file.lock().ok()?;
    Some(file)
}

/// Runs `f` on the Symbolica thread and returns its result; a panic in `f` is re-raised here.
pub fn with_symbolica<R: Send + 'static>(f: impl FnOnce() -> R + Send + 'static) -> R {
    let (tx, rx) = channel();
    let job: Job = Box::new(move || {
        let result = catch_unwind(AssertUnwindSafe(f));
        let _ = tx.send(result);
    });
    worker()
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
        .send(job)
        .expect("the Symbolica worker thread has stopped");
    match rx.recv().expect("the Symbolica worker thread has stopped") {
        Ok(r) => r,
        Err(panic) => resume_unwind(panic),
    }
}
