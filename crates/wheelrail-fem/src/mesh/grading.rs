//! Element-boundary coordinate lists of a body block: uniform along x,
//! uniform then geometric along y, geometric in depth.
//!
//! ```text
//!  x:  |<- n_lo cells ->|<------ grid: nx·f cells ------>|<- n_hi cells ->|   all of size dx/f
//!  y:  coarse … ×g ×g |<------ grid: ny·f cells ------>| ×g ×g … coarse    (g = growth)
//!  depth: h0, h0·g, h0·g², … to the block depth        (h0 = min(dx, dy)/f)
//! ```

/// Uniform coordinates `origin + n·step` for `n` in `-n_lo ..= n_hi`.
pub(crate) fn uniform(origin: f64, step: f64, n_lo: usize, n_hi: usize) -> Vec<f64> {
    (-(n_lo as i64)..=n_hi as i64)
        .map(|n| origin + n as f64 * step)
        .collect()
}

/// Coordinates after `start` (exclusive) growing by `growth` from the first
/// element size `first` and ending exactly at `end` (inclusive). A last
/// remainder under half an element is merged into the element before it.
/// Empty if `end ≤ start`.
pub(crate) fn geometric_tail(start: f64, first: f64, growth: f64, end: f64) -> Vec<f64> {
    let mut v = Vec::new();
    if end <= start {
        return v;
    }
    let mut y = start;
    let mut step = first;
    while y + step < end {
        y += step;
        v.push(y);
        step *= growth;
    }
    // the remainder end − y ≤ step; merge it if small against the last element
    let last = step / growth;
    if !v.is_empty() && end - y < 0.5 * last {
        v.pop();
    }
    v.push(end);
    v
}

/// Cells of size `step` needed beyond a grid edge at distance `edge` (≥ 0 on
/// the outward side of 0, negative if the grid edge lies past 0) to reach
/// `half` from 0: `ceil((half − edge)/step)`, 0 if the edge already reaches.
pub(crate) fn cells_to_reach(edge: f64, half: f64, step: f64) -> usize {
    let n = (half - edge) / step;
    if n <= 1e-9 {
        0
    } else {
        (n - 1e-9).ceil() as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometric_tail_ends_at_the_end_and_grows() {
        let v = geometric_tail(1.0, 0.1, 1.5, 2.0);
        assert_eq!(*v.last().unwrap(), 2.0);
        // sizes 0.1, 0.15, 0.225, 0.3375 sum 0.8125; next 0.50625 would pass 2.0:
        // remainder 0.1875 ≥ half of 0.3375 is kept as a last element
        let expected = [1.1, 1.25, 1.475, 1.8125, 2.0];
        assert_eq!(v.len(), expected.len());
        for (a, b) in v.iter().zip(expected) {
            assert!((a - b).abs() < 1e-14, "{a} vs {b}");
        }
        // a small remainder merges: sizes 0.1, 0.15 reach 1.25; end 1.3 leaves 0.05 < 0.075
        let w = geometric_tail(1.0, 0.1, 1.5, 1.3);
        assert_eq!(w.len(), 2);
        assert!((w[0] - 1.1).abs() < 1e-14 && w[1] == 1.3);
        assert!(geometric_tail(1.0, 0.1, 1.5, 1.0).is_empty());
    }

    #[test]
    fn cells_to_reach_rounds_up_to_whole_cells() {
        assert_eq!(cells_to_reach(1.0, 2.0, 0.25), 4);
        assert_eq!(cells_to_reach(1.0, 2.01, 0.25), 5);
        assert_eq!(cells_to_reach(1.0, 0.5, 0.25), 0);
        assert_eq!(uniform(0.5, 0.25, 2, 1), vec![0.0, 0.25, 0.5, 0.75]);
    }
}
