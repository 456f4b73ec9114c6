//! Time per point of work that runs on one thread, measured so that other
//! work on the machine does not count: the CPU time of the calling thread
//! (POSIX `CLOCK_THREAD_CPUTIME_ID`). `reproduce` computes its parts side
//! by side, so a wall clock would charge a curving sweep with the time its
//! thread waited for a core. Where the platform has no thread clock (not
//! unix) the wall clock is used and [`ThreadClock::KIND`] says so.
//!
//! The curving sweeps timed with it run on one thread (the solver and the
//! exact theory on a Hertz ellipse have no parallel loop); work that does
//! run in parallel (the fleet study, the finite-element models) keeps its
//! wall-clock time.

/// A started clock of the calling thread.
pub struct ThreadClock {
    start: f64,
}

impl ThreadClock {
    /// What the clock measures, for the report's text.
    #[cfg(unix)]
    pub const KIND: &'static str = "CPU time of its thread";
    #[cfg(not(unix))]
    pub const KIND: &'static str = "wall-clock time";

    pub fn start() -> Self {
        ThreadClock { start: now() }
    }

    /// Seconds since [`ThreadClock::start`], on the thread that started it.
    pub fn seconds(&self) -> f64 {
        (now() - self.start).max(0.0)
    }
}

#[cfg(unix)]
fn now() -> f64 {
    let mut t = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `t` is a valid, writable timespec; clock_gettime only writes it.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    if rc == 0 {
        t.tv_sec as f64 + 1e-9 * t.tv_nsec as f64
    } else {
        f64::NAN
    }
}

#[cfg(not(unix))]
fn now() -> f64 {
    use std::sync::OnceLock;
    use std::time::Instant;
    static ORIGIN: OnceLock<Instant> = OnceLock::new();
    ORIGIN.get_or_init(Instant::now).elapsed().as_secs_f64()
}

/// A duration for a reader: seconds, milliseconds or microseconds with
/// three significant digits (`1.86 s`, `12.4 ms`, `307 µs`).
pub fn duration(seconds: f64) -> String {
    if seconds == 0.0 {
        return "0 s".into();
    }
    let (v, unit) = if seconds >= 1.0 {
        (seconds, "s")
    } else if seconds >= 1e-3 {
        (1e3 * seconds, "ms")
    } else {
        (1e6 * seconds, "µs")
    };
    let decimals = if v >= 100.0 {
        0
    } else if v >= 10.0 {
        1
    } else {
        2
    };
    format!("{v:.decimals$} {unit}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_read_in_their_unit() {
        assert_eq!(duration(1.8619), "1.86 s");
        assert_eq!(duration(0.0124), "12.4 ms");
        assert_eq!(duration(0.00030691), "307 µs");
        assert_eq!(duration(2.2717e-4), "227 µs");
        assert_eq!(duration(0.0), "0 s");
        assert_eq!(duration(150.0), "150 s");
    }

    /// Waiting (a sleep) costs no CPU time; spinning does.
    #[cfg(unix)]
    #[test]
    fn a_sleep_is_not_counted_work_is() {
        let c = ThreadClock::start();
        std::thread::sleep(std::time::Duration::from_millis(200));
        let slept = c.seconds();
        assert!(slept.is_finite() && slept < 0.1, "{slept}");
        let c = ThreadClock::start();
        let wall = std::time::Instant::now();
        let mut x = 0u64;
        while wall.elapsed().as_secs_f64() < 0.1 {
            x = std::hint::black_box(x.wrapping_add(1));
        }
        // at least a fifth of the spin, however busy the 2 cores are
        assert!(c.seconds() > 0.02, "{} s for {x} turns", c.seconds());
    }
}
