//! Warnings: a result that is computed but may be wrong without failing
//! (too coarse a grid, a truncated profile, an implausible load) is told
//! with the key to change.
//!
//! [`emit`] prints `warning: …` on stderr, unless the calling thread is
//! inside [`collect`], which keeps them instead (the Python package hands
//! them to Python's `warnings`, `wheelrail batch` writes them into the
//! row of their point). A warning emitted on another thread (a rayon
//! worker inside a solve) is printed, not collected.

use std::cell::RefCell;

thread_local! {
    static KEPT: RefCell<Option<Vec<String>>> = const { RefCell::new(None) };
}

/// Tells one warning: kept by an enclosing [`collect`] on this thread, or
/// printed on stderr as `warning: <message>`.
pub fn emit(message: impl Into<String>) {
    let message = message.into();
    let unkept = KEPT.with(|k| match k.borrow_mut().as_mut() {
        Some(kept) => {
            kept.push(message);
            None
        }
        None => Some(message),
    });
    if let Some(message) = unkept {
        eprintln!("warning: {message}");
    }
}

/// Runs `f`, keeping the warnings it emits on this thread instead of
/// printing them; returns its value and the warnings in order. Nested
/// calls keep their own warnings; the outer collection resumes after.
pub fn collect<T>(f: impl FnOnce() -> T) -> (T, Vec<String>) {
    /// puts the outer collection back, also when `f` panics
    struct Restore(Option<Vec<String>>);
    impl Drop for Restore {
        fn drop(&mut self) {
            let outer = self.0.take();
            KEPT.with(|k| *k.borrow_mut() = outer);
        }
    }
    let outer = KEPT.with(|k| k.borrow_mut().replace(Vec::new()));
    let restore = Restore(outer);
    let value = f();
    let kept = KEPT.with(|k| k.borrow_mut().take()).unwrap_or_default();
    drop(restore);
    (value, kept)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collected_in_order_and_nested_apart() {
        let ((n, inner), outer) = collect(|| {
            emit("first");
            let r = collect(|| {
                emit("inner");
                1
            });
            emit("second");
            r
        });
        assert_eq!(n, 1);
        assert_eq!(inner, vec!["inner".to_string()]);
        assert_eq!(outer, vec!["first".to_string(), "second".to_string()]);
        // outside any collection nothing is kept
        KEPT.with(|k| assert!(k.borrow().is_none()));
    }

    #[test]
    fn a_panic_inside_restores_the_outer_collection() {
        let (_, outer) = collect(|| {
            emit("before");
            let r = std::panic::catch_unwind(|| collect(|| panic!("inside")));
            assert!(r.is_err());
            emit("after");
        });
        assert_eq!(outer, vec!["before".to_string(), "after".to_string()]);
    }
}
