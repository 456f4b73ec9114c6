//! The rectangular grid of equal elements over the potential contact area
//! (Kalker 1990, §5.2: piecewise-constant tractions on rectangles).
//!
//! ```text
//!   y ↑   j = ny−1  ┌───┬───┬───┐
//!     │             │   │   │   │     element (i, j): centre
//!     │   j = 0     ├───┼───┼───┤       x = x_min + (i + ½) dx,
//!     │             │ k │   │   │       y = y_min + (j + ½) dy,
//!     │             └───┴───┴───┘     flat index k = i + nx j
//!     └──────────→ x (rolling)          (i fastest)
//! ```

use super::error::ExactError;

/// Rectangular grid of nx × ny equal elements over the potential contact area.
/// Element (i, j) has centre x = x_min + (i + 0.5) dx, y = y_min + (j + 0.5) dy; flat index k = i + nx * j
/// (i runs along the rolling direction x, fastest).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// number of elements along x (the rolling direction)
    pub nx: usize,
    /// number of elements along y (lateral)
    pub ny: usize,
    /// element length along x \[m\]
    pub dx: f64,
    /// element width along y \[m\]
    pub dy: f64,
    /// lower x edge of the grid \[m\]
    pub x_min: f64,
    /// lower y edge of the grid \[m\]
    pub y_min: f64,
}

impl Grid {
    /// A grid of nx × ny elements covering [x_min, x_max] × [y_min, y_max] \[m\].
    ///
    /// # Errors
    /// [`ExactError::InvalidGrid`] if nx or ny is 0 or an interval is not
    /// finite with positive length.
    pub fn new(nx: usize, ny: usize, x_min: f64, x_max: f64, y_min: f64, y_max: f64) -> Result<Grid, ExactError> {
        let bad = |lo: f64, hi: f64| !(lo.is_finite() && hi.is_finite() && hi > lo);
        let err = ExactError::InvalidGrid {
            nx,
            ny,
            x_min,
            x_max,
            y_min,
            y_max,
        };
        if nx == 0 || ny == 0 || bad(x_min, x_max) || bad(y_min, y_max) {
            return Err(err);
        }
        let dx = (x_max - x_min) / nx as f64;
        let dy = (y_max - y_min) / ny as f64;
        if !(dx > 0.0 && dy > 0.0 && dx.is_finite() && dy.is_finite()) {
            return Err(err);
        }
        Ok(Grid {
            nx,
            ny,
            dx,
            dy,
            x_min,
            y_min,
        })
    }

    /// Number of elements nx · ny.
    pub fn len(&self) -> usize {
        self.nx * self.ny
    }

    /// True if the grid has no elements (never for a grid from [`Grid::new`]).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// x of the centre of column i \[m\].
    pub fn x(&self, i: usize) -> f64 {
        self.x_min + (i as f64 + 0.5) * self.dx
    }

    /// y of the centre of row j \[m\].
    pub fn y(&self, j: usize) -> f64 {
        self.y_min + (j as f64 + 0.5) * self.dy
    }

    /// Flat index k = i + nx j of element (i, j).
    pub fn index(&self, i: usize, j: usize) -> usize {
        i + self.nx * j
    }

    /// Area of one element dx · dy \[m²\].
    pub fn element_area(&self) -> f64 {
        self.dx * self.dy
    }

    /// True if element (i, j) lies on the edge of the grid.
    pub fn is_edge(&self, i: usize, j: usize) -> bool {
        i == 0 || j == 0 || i + 1 == self.nx || j + 1 == self.ny
    }
}
