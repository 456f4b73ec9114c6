//! Piecewise-cubic interpolation on the table's non-uniform axes.
//!
//! Along each axis the value at q between the nodes x_i ≤ q ≤ x_{i+1} is
//! the cubic through the four nodes x_{i−1} … x_{i+2} (Lagrange form; the
//! stencil shifted inwards at the ends of the axis), so a cubic is
//! reproduced exactly and the error is O(h⁴ f⁗) where f is smooth. The
//! interpolant is continuous, not C¹: the builder's refinement measures
//! its error between the nodes ([`super::build`]). Tensor products of these
//! weights interpolate over several axes.

/// One axis of the table: strictly increasing nodes, at least 4.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// node coordinates, strictly increasing
    pub nodes: Vec<f64>,
    /// per stencil start k: 1 / Π_{m≠j} (x_j − x_m) over the four nodes
    /// k … k + 3 (the Lagrange denominators, computed once)
    inv_den: Vec<[f64; 4]>,
}

/// The four node indices and Lagrange weights of one coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stencil {
    /// first of the four nodes
    pub first: usize,
    /// weights of nodes first … first + 3
    pub weights: [f64; 4],
}

impl Axis {
    /// An axis of `nodes`; `None` unless there are at least 4, finite and
    /// strictly increasing.
    pub fn new(nodes: Vec<f64>) -> Option<Axis> {
        let ok = nodes.len() >= 4 && nodes.iter().all(|x| x.is_finite()) && nodes.windows(2).all(|w| w[0] < w[1]);
        if !ok {
            return None;
        }
        let inv_den = (0..=nodes.len() - 4)
            .map(|k| {
                let x = &nodes[k..k + 4];
                std::array::from_fn(|j| {
                    let den: f64 = (0..4).filter(|&m| m != j).map(|m| x[j] - x[m]).product();
                    1.0 / den
                })
            })
            .collect();
        Some(Axis { nodes, inv_den })
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Always false: an axis has at least 4 nodes.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// First node.
    pub fn min(&self) -> f64 {
        self.nodes[0]
    }

    /// Last node.
    pub fn max(&self) -> f64 {
        self.nodes[self.nodes.len() - 1]
    }

    /// The interval i with x_i ≤ q < x_{i+1} (the last interval for q at
    /// or beyond the last node, the first below the first).
    pub fn interval(&self, q: f64) -> usize {
        let n = self.nodes.len();
        // partition_point: the number of nodes ≤ q
        let k = self.nodes.partition_point(|&x| x <= q);
        k.clamp(1, n - 1) - 1
    }

    /// The cubic stencil at q (q is clamped to the axis; callers check the
    /// range first).
    pub fn stencil(&self, q: f64) -> Stencil {
        let n = self.nodes.len();
        let q = q.clamp(self.min(), self.max());
        let i = self.interval(q);
        let first = i.saturating_sub(1).min(n - 4);
        let x = &self.nodes[first..first + 4];
        let d = [q - x[0], q - x[1], q - x[2], q - x[3]];
        let inv = &self.inv_den[first];
        let weights = [
            d[1] * d[2] * d[3] * inv[0],
            d[0] * d[2] * d[3] * inv[1],
            d[0] * d[1] * d[3] * inv[2],
            d[0] * d[1] * d[2] * inv[3],
        ];
        Stencil { first, weights }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cubic is reproduced exactly on a non-uniform axis, inside and in
    /// the end intervals; the weights sum to one.
    #[test]
    fn cubics_are_exact() {
        let axis = Axis::new(vec![0.0, 0.1, 0.35, 0.5, 0.8, 0.85, 1.0]).unwrap();
        let f = |x: f64| 2.0 - x + 3.0 * x * x - 4.0 * x * x * x;
        for k in 0..=100 {
            let q = k as f64 / 100.0;
            let st = axis.stencil(q);
            let v: f64 = (0..4).map(|j| st.weights[j] * f(axis.nodes[st.first + j])).sum();
            assert!((v - f(q)).abs() < 1e-13, "q = {q}: {v} vs {}", f(q));
            assert!((st.weights.iter().sum::<f64>() - 1.0).abs() < 1e-13);
        }
    }

    #[test]
    fn bad_axes_are_refused() {
        assert!(Axis::new(vec![0.0, 1.0, 2.0]).is_none());
        assert!(Axis::new(vec![0.0, 1.0, 1.0, 2.0]).is_none());
        assert!(Axis::new(vec![0.0, 1.0, f64::NAN, 2.0]).is_none());
    }
}
