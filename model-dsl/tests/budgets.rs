//! Small files that once exhausted memory or hung the front end end in a located error, within
//! a fixed memory budget: literals with huge exponents, `let`s that double at every step,
//! helpers nested deep, and loops nested past what a model needs. A counting allocator
//! measures the peak memory of each case.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The system allocator, counting the bytes in use and their peak.
struct Counting;

static IN_USE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: forwarded unchanged to the system allocator.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = IN_USE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        // SAFETY: `p` was allocated by `alloc` above with this layout.
        unsafe { System.dealloc(p, layout) };
        IN_USE.fetch_sub(layout.size(), Ordering::Relaxed);
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Each case may use at most this much memory above what was in use when it started.
const BUDGET: usize = 128 << 20;

const HEAD: &str = "model t \"t\"
param k = 3 \"k\"
body b \"b\"
coord z vertical of b \"z\"
kinetic 1/2*der(z)^2
";

/// The diagnostics of `source` (after HEAD), checked to stay within the memory budget.
fn messages(source: &str) -> Vec<String> {
    let source = format!("{HEAD}{source}\n");
    let before = IN_USE.load(Ordering::Relaxed);
    PEAK.store(before, Ordering::Relaxed);
    let result = model_dsl::parse_model("t.lag", &source);
    let used = PEAK.load(Ordering::Relaxed) - before;
    assert!(used <= BUDGET, "{} MB used by\n{source}", used >> 20);
    match result {
        Ok(_) => Vec::new(),
        Err(d) => {
            // The rendering, with file:line:col, must come out too.
            assert!(d.render().contains("t.lag:"));
            d.items.iter().map(|d| d.message.clone()).collect()
        }
    }
}

fn assert_refused(source: &str, message: &str) {
    let found = messages(source);
    assert!(
        !found.is_empty() && found.iter().all(|m| m.contains(message)),
        "expected `{message}` for\n{source}\nfound {found:?}"
    );
}

#[test]
fn exhaustion_cases_end_in_a_located_error_within_the_budget() {
    // Literals: an exact zero with a huge exponent is zero; others are too long.
    assert_eq!(messages("spring 0e999999999*z^2"), Vec::<String>::new());
    assert_refused("spring 1e-999999999*z^2", "is too long");
    assert_refused("spring 1e999999999*z^2", "is too long");

    // Twenty-four `let`s, each twice the one before: 2^24 terms written out.
    let mut lets = String::from("let a0 = k*z\n");
    for n in 1..=24 {
        lets.push_str(&format!("let a{n} = a{} + a{}\n", n - 1, n - 1));
    }
    lets.push_str("spring a24*z");
    assert_refused(&lets, "expression too large");

    // A helper that doubles its argument, nested 40 deep.
    let nested = format!(
        "def f(x) = x + x\nspring {}z{}",
        "f(".repeat(40),
        ")".repeat(40)
    );
    assert_refused(&nested, "expression too large");

    // Sums and loops nested 10 000 × 10 000: each loop is short enough, all together not.
    assert_refused(
        "spring sum(i in 1..=10000, sum(j in 1..=10000, k*z^2))",
        "too many loop iterations",
    );
    assert_refused(
        "for i in 1..=10000 {\nfor j in 1..=10000 {\nspring k*z^2\n}\n}",
        "too many loop iterations",
    );
}

#[test]
fn a_model_as_large_as_the_budgets_allow_still_resolves() {
    // 10 000 coordinates, each on its own spring, in one loop and two sums.
    let source = "body c \"c\"
for i in 1..=10000 {
  coord q{i} vertical of c \"q\"
  spring 1/2*k*q{i}^2
}
kinetic sum(i in 1..=10000, 1/2*der(q{i})^2)";
    assert_eq!(messages(source), Vec::<String>::new());
}
