//! Typed errors of the wheel/rail contact problem, carrying the numbers.
//! Each says which input it comes from (the potential contact area, its
//! margin, the load, the region cut) so that a caller reading a case file
//! can name the key.

use crate::error::HertzError;
use crate::exact::ExactError;
use thiserror::Error;
use wheelrail_core::fmt::Sig;

/// Why a contact problem was not solved.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ProblemError {
    /// The potential contact area is not a valid grid (from
    /// [`super::Extent`] and the element counts).
    #[error("potential contact area: {0}")]
    InvalidArea(#[source] ExactError),
    /// A given potential contact area ([`super::Extent::Given`]) lies
    /// outside the lateral range of the sampled gap surface.
    #[error("the given potential contact area y ∈ [{}, {}] m lies outside the sampled gap surface \
         y ∈ [{}, {}] m", Sig(*.y_min), Sig(*.y_max), Sig(*.surface_y_min), Sig(*.surface_y_max))]
    GivenAreaOutsideSurface {
        /// the area's y_min \[m\]
        y_min: f64,
        /// the area's y_max \[m\]
        y_max: f64,
        /// the surface's smallest patch y \[m\]
        surface_y_min: f64,
        /// the surface's largest patch y \[m\]
        surface_y_max: f64,
    },
    /// The contact touches the edge of a given potential contact area.
    #[error("the contact area touches the grid edge: the given potential contact area is too small ({n_contact} elements in contact)")]
    GivenAreaTooSmall {
        /// elements in contact
        n_contact: usize,
    },
    /// The Hertz ellipse's box enlarged by `margin` does not hold the
    /// contact ([`super::Extent::Auto`] on a Hertz gap under a load).
    #[error("{source}: the potential contact area is too small at the margin {}", Sig(*.margin))]
    MarginTooSmall {
        /// the margin (fraction of the half-size)
        margin: f64,
        /// the solver's edge-contact report
        #[source]
        source: ExactError,
    },
    /// The automatic extent's trial area, enlarged `enlargements` times,
    /// still did not hold the contact under the load.
    #[error("could not find a potential contact area that holds the contact ({enlargements} enlargements)")]
    TrialAreaNotFound {
        /// trial areas tried
        enlargements: usize,
    },
    /// The automatic extent's refitted area, enlarged `enlargements` times
    /// by 30 %, still did not hold the contact.
    #[error("the potential contact area is too small after {enlargements} enlargements")]
    AreaNotFound {
        /// refitted areas tried
        enlargements: usize,
    },
    /// Under a load, an approach was reached that closes no part of the gap
    /// (a gap that never falls below it, or no element in contact).
    #[error("no contact: the gap nowhere falls below the approach {} m", Sig(*.approach))]
    NoContact {
        /// the approach \[m\]
        approach: f64,
    },
    /// No region closes under the wheel's vertical load at any approach
    /// tried (up to `approach`).
    #[error("no contact region closes under the wheel load {} N (vertical approach up to {} m)", Sig(*.load), Sig(*.approach))]
    NoRegionCloses {
        /// the vertical wheel load \[N\]
        load: f64,
        /// the largest vertical approach tried \[m\]
        approach: f64,
    },
    /// The common vertical approach carrying the load was not found.
    #[error("the vertical approach carrying the wheel load {} N was not found in {iterations} iterations \
         (last approach {} m carries {} N)", Sig(*.load), Sig(*.approach), Sig(*.carried))]
    LoadNotFound {
        /// the vertical wheel load \[N\]
        load: f64,
        /// iterations done
        iterations: usize,
        /// the last vertical approach \[m\]
        approach: f64,
        /// Σ N_i cos(inclination_i) there \[N\]
        carried: f64,
    },
    /// The Hertz solution sizing a Hertz gap's area failed.
    #[error(transparent)]
    Hertz(#[from] HertzError),
    /// The normal problem failed.
    #[error(transparent)]
    Normal(ExactError),
    /// The tangential problem failed.
    #[error("{problem} (tangential problem): {source}")]
    Tangential {
        /// "steady rolling" or "transient shift"
        problem: &'static str,
        /// the solver's error
        #[source]
        source: ExactError,
    },
    /// A force target of the shift at or beyond full sliding.
    #[error("|F| = {} N is not below μN = {} N: the bodies would slide", Sig(*.force), Sig(*.limit))]
    Sliding {
        /// |F| \[N\]
        force: f64,
        /// μN \[N\]
        limit: f64,
    },
    /// No shift up to `shift` reaches the force target.
    #[error("no shift reaches the force {} N (tried up to {} m)", Sig(*.force), Sig(*.shift))]
    ForceNotReached {
        /// the force target \[N\]
        force: f64,
        /// the largest shift tried \[m\]
        shift: f64,
    },
    /// The shift giving the force target was not found.
    #[error("the shift giving the force {} N was not found in {iterations} iterations (last force {} N)", Sig(*.force), Sig(*.last_force))]
    ForceNotFound {
        /// the force target \[N\]
        force: f64,
        /// iterations done
        iterations: usize,
        /// the force at the last shift \[N\]
        last_force: f64,
    },
    /// The contact of region `region` reaches the cut toward another region:
    /// the two join into one contact that one planar half-space per region
    /// cannot represent ([`super::ProblemOptions::allow_joined_regions`]).
    #[error(
        "the contact of region {} reaches the cut toward the region at contact angle {:.2}° (this region {:.2}°): \
         the undeformed gap at the cut is {gap_at_cut:.4e} m against the approach {approach:.4e} m \
         ({elements_at_cut} elements in contact in the grid row at the cut), so the two regions join into one \
         contact that a planar half-space per region cannot represent (allow_joined_regions accepts it)",
        region + 1, other_angle.to_degrees(), angle.to_degrees()
    )]
    RegionsJoin {
        /// index of the region in the wheel's list
        region: usize,
        /// contact angle of this region \[rad\]
        angle: f64,
        /// contact angle of the region beyond the cut \[rad\]
        other_angle: f64,
        /// undeformed gap at the cut \[m\]
        gap_at_cut: f64,
        /// this region's normal approach \[m\]
        approach: f64,
        /// elements in contact in the grid row at the cut
        elements_at_cut: usize,
    },
}
