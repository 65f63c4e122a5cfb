//! A progress bar on standard error for the commands whose run can take long: hidden at first,
//! shown only once the run has lasted a second (a default `simulate` is over before that), and
//! never when standard error is not a terminal, so that logs and pipes stay clean. A run that
//! promises to last more than a minute says so once, with how to shorten it, terminal or not.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// How long a run goes before its bar appears.
const SHOW_AFTER: Duration = Duration::from_secs(1);

/// Steps of the bar: a fraction of the work is shown to 0.1 %.
const STEPS: u64 = 1000;

/// A run whose work promises to take longer than this says so, with its advice.
const LONG: Duration = Duration::from_secs(60);

/// How long a run goes before its pace is trusted to foretell its length.
const PACE_AFTER: Duration = Duration::from_secs(5);

/// A progress bar for one run; cleared from the terminal when dropped.
pub struct Progress {
    bar: ProgressBar,
    /// Set when the run is over, under the lock the showing thread takes too, so that a bar is
    /// never drawn after it was cleared.
    finished: Arc<Mutex<bool>>,
    started: Instant,
    /// What a long run is told (given how long the whole may take), and whether it was.
    advice: Option<Box<dyn Fn(Duration) -> String + Send + Sync>>,
    advised: AtomicBool,
}

impl Progress {
    /// A bar labelled `message`, shown after [`SHOW_AFTER`] if standard error is a terminal.
    pub fn new(message: &'static str) -> Progress {
        let bar = ProgressBar::with_draw_target(Some(STEPS), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(
            "{msg} [{bar:40}] {percent:>3}% {elapsed} (up to {eta} more)",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(message);
        let finished = Arc::new(Mutex::new(false));
        if std::io::stderr().is_terminal() {
            let (bar, finished) = (bar.clone(), finished.clone());
            std::thread::spawn(move || {
                std::thread::sleep(SHOW_AFTER);
                if let Ok(finished) = finished.lock()
                    && !*finished
                {
                    bar.set_draw_target(ProgressDrawTarget::stderr());
                    // Ticks redraw the elapsed time while a long stage gives no news.
                    bar.enable_steady_tick(Duration::from_millis(200));
                }
            });
        }
        Progress {
            bar,
            finished,
            started: Instant::now(),
            advice: None,
            advised: AtomicBool::new(false),
        }
    }

    /// The bar, and for a run whose pace promises more than a minute a note on standard error,
    /// once: `advice(total)` says how long the whole may take and how to shorten it.
    pub fn advising(mut self, advice: impl Fn(Duration) -> String + Send + Sync + 'static) -> Self {
        self.advice = Some(Box::new(advice));
        self
    }

    /// Tells the bar that `fraction` (0 to 1) of the work is done.
    pub fn update(&self, fraction: f64) {
        self.bar
            .set_position((fraction.clamp(0.0, 1.0) * STEPS as f64).round() as u64);
        let elapsed = self.started.elapsed();
        if let Some(advice) = &self.advice
            && fraction > 0.0
            && elapsed >= PACE_AFTER
            && !self.advised.load(Ordering::Relaxed)
        {
            let total = elapsed.div_f64(fraction.min(1.0));
            if total > LONG && !self.advised.swap(true, Ordering::Relaxed) {
                self.bar.suspend(|| eprintln!("note: {}", advice(total)));
            }
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        // A poisoned lock only means the showing thread panicked: the bar is cleared anyway.
        let mut finished = self
            .finished
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        *finished = true;
        self.bar.finish_and_clear();
    }
}

/// A duration as a note gives it: `45 s`, `12 min`, `2.5 h`.
pub fn duration_words(d: Duration) -> String {
    let s = d.as_secs_f64();
    if s < 120.0 {
        format!("{s:.0} s")
    } else if s < 7200.0 {
        format!("{:.0} min", s / 60.0)
    } else {
        format!("{:.1} h", s / 3600.0)
    }
}
