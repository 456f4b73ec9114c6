//! # wheelrail-geometry
//!
//! Contact geometry of a rigid wheelset on rigid rails in the vertical plane:
//! the thesis' WHRAIL (Moas 1987, §2.1, after Cooperrider et al. 1975). For
//! each lateral shift `y` of the wheelset it finds the roll angle and the
//! vertical position at which both wheels touch their rails without
//! penetration, and reports every contact point with its contact angle,
//! rolling radius and curvatures; over a range of shifts it finds the
//! flange-contact shifts `x_f`, the jumps of the contact points and the
//! equivalent conicity.
//!
//! | module | holds |
//! |---|---|
//! | [`wheelset`] | [`Wheelset`] (inputs) and the placement of the wheels in the wheelset frame |
//! | [`track`] | [`Track`] (inputs): rail cant, top, gauge point, placement in the track frame |
//! | `envelope` | the rail's upper envelope on a uniform grid (private) |
//! | `curve` | profiles sampled once and evaluated by Hermite interpolation (private) |
//! | [`fit`] | [`Fit`]: flangeway clearance; the check that the wheelset fits the track |
//! | [`gap`] | [`GapSurface`]: the undeformed wheel/rail gap on a planar contact reference, for the exact solver |
//! | [`search`] | [`ContactSolver`]: the contact search at one shift, [`ContactRow`], [`ContactPoint`] |
//! | [`table`] | [`contact_table`]: rows over shifts, `x_f`, [`Jump`]s |
//! | [`conicity`] | equivalent conicity by harmonic linearisation |
//! | [`side`] | [`Side`] |
//! | [`error`] | [`GeometryError`] |
//!
//! Frames and signs are those of `docs/conventions.md`; the definitions
//! (`dz`, `y_wheel`, `y_rail`, tolerance, flange contact, `x_f`, jumps) and
//! the algorithm are in `docs/geometry.md` and in the module docs.
//!
//! ```no_run
//! use wheelrail_geometry::{contact_table, ContactSolver, SearchOptions, TableOptions, Track, Wheelset};
//! use wheelrail_profile::{builtin, Profile};
//! let wheel = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
//! let rail = Profile::from_points(builtin("UIC60").unwrap(), 0.0).unwrap();
//! // The benchmark UIC60 file is already canted 1:40: rail_inclination = 0.
//! let solver = ContactSolver::new(&Wheelset::symmetric(wheel), &Track::symmetric(rail, 0.0),
//!                                 SearchOptions::default()).unwrap();
//! let table = contact_table(&solver, &TableOptions::default()).unwrap();
//! println!("x_f left = {:?} m, γe(3 mm) = {}", table.x_f_left, table.equivalent_conicity);
//! ```
//!
//! # References
//! * E. Moas, *Investigation of the finite element method for computing
//!   wheel/rail contact forces in steady curving*, M.S. thesis, Virginia
//!   Tech, 1987, §2.1 (WHRAIL) and §5.4 (`x_f`).
//! * J.P. Shackleton, S.D. Iwnicki, Comparison of wheel–rail contact codes
//!   for railway vehicle simulation: an introduction to the Manchester
//!   Contact Benchmark and initial results, *Vehicle System Dynamics* 46
//!   (2008) 91–104 (the S1002/UIC60 wheelset used in the tests).
#![warn(missing_docs)]

pub mod conicity;
mod curve;
mod envelope;
pub mod error;
pub mod fit;
pub mod gap;
mod numeric;
pub mod search;
pub mod side;
pub mod table;
pub mod track;
pub mod wheelset;

pub use conicity::equivalent_conicity;
pub use error::{GeometryError, Misfit};
pub use fit::Fit;
pub use gap::{gap_surfaces, gap_surfaces_for_row, GapOptions, GapSurface, SurfaceEnd};
pub use search::{ContactPoint, ContactRow, ContactSolver, Placement, RollSource, RootRule, SearchOptions};
pub use side::Side;
pub use table::{conicity_with_jumps, contact_table, table_shifts, ContactTable, Jump, TableOptions};
pub use track::Track;
pub use wheelset::Wheelset;
