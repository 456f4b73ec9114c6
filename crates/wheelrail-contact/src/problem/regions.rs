//! The contact regions of one wheel: their planes, the cuts between them,
//! the shared load, and contact that reaches a cut.
//!
//! Each region's gap surface (`wheelrail_geometry::gap_surfaces_for_row`)
//! gets its own planar half-space; the planes of two neighbouring regions
//! meet at the cut (the wheel arc-length midpoint between their contact
//! points), which each surface reports as its end
//! ([`wheelrail_geometry::SurfaceEnd::Cut`]). Contact reaching a cut — an
//! element in contact in the grid row at the cut, or an undeformed gap at
//! the cut below the approach (the bodies interpenetrate there before
//! deformation, so the contact continues beyond it) — means the two
//! regions join into one contact that one plane per region cannot
//! represent: [`ProblemError::RegionsJoin`] unless
//! [`ProblemOptions::allow_joined_regions`].

use super::error::ProblemError;
use super::extent::NormalPatch;
use super::shape::GapShape;
use super::sharing::{share_load, Region, VerticalLoad};
use super::ProblemOptions;
use wheelrail_core::MaterialPair;
use wheelrail_geometry::GapSurface;

/// For each surface, `[first end, last end]`: the index of the surface
/// beyond that end where the end is the inter-region cut, `None` where it
/// ends for another reason (read from [`GapSurface::ends`]).
pub fn region_cuts(surfaces: &[GapSurface]) -> Vec<[Option<usize>; 2]> {
    surfaces
        .iter()
        .map(|s| [s.ends[0].cut_region(), s.ends[1].cut_region()])
        .collect()
}

/// Contact that reaches the cut between two contact regions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CutContact {
    /// contact angle of this patch's region \[rad\]
    pub angle: f64,
    /// contact angle of the region beyond the cut \[rad\]
    pub other_angle: f64,
    /// undeformed gap h0 at the cut (x = 0, normal to this patch's plane) \[m\]
    pub gap_at_cut: f64,
    /// this patch's normal approach \[m\]
    pub approach: f64,
    /// elements in contact in the grid row at the cut
    pub elements_at_cut: usize,
}

/// The first cut end of surface `k` that its patch's contact reaches
/// (module docs), `None` if it reaches none.
pub fn cut_contact(surfaces: &[GapSurface], k: usize, p: &NormalPatch) -> Option<CutContact> {
    let s = surfaces.get(k)?;
    let g = &p.grid;
    let tol = 1e-9 * (g.dy * g.ny as f64);
    let (y_lo, y_hi) = (g.y_min, g.y_min + g.ny as f64 * g.dy);
    let n = s.s.len();
    for (end, why) in s.ends.iter().enumerate() {
        let Some(other) = why.cut_region() else { continue };
        let idx = if end == 0 { 0 } else { n - 1 };
        let y_cut = s.patch_y(s.s[idx]);
        let row = if (y_cut - y_lo).abs() <= tol {
            Some(0)
        } else if (y_cut - y_hi).abs() <= tol {
            Some(g.ny - 1)
        } else {
            None
        };
        let elements_at_cut = row.map_or(0, |j| {
            (0..g.nx).filter(|&i| p.normal.pressure[g.index(i, j)] > 0.0).count()
        });
        let gap_at_cut = s.h0[idx];
        if elements_at_cut > 0 || (p.normal.n_contact > 0 && gap_at_cut < p.normal.approach) {
            return Some(CutContact {
                angle: s.angle,
                other_angle: surfaces.get(other).map_or(f64::NAN, |o| o.angle),
                gap_at_cut,
                approach: p.normal.approach,
                elements_at_cut,
            });
        }
    }
    None
}

/// The region of a gap surface: its gap and the vertical part of its
/// plane's normal, `cos(angle + σ roll)`.
pub fn surface_region(s: &GapSurface) -> Region {
    Region {
        shape: GapShape::Surface(Box::new(s.clone())),
        vertical: plane_inclination(s).cos(),
    }
}

/// The inclination of a gap surface's plane in the track's cross-section,
/// `angle + σ roll` \[rad\].
pub fn plane_inclination(s: &GapSurface) -> f64 {
    s.angle + s.side.sign() * s.roll
}

/// One patch of a wheel solved.
#[derive(Clone)]
pub struct WheelPatch {
    /// the inclination of the region's plane in the track's cross-section \[rad\]
    pub inclination: f64,
    /// `None` where the approach does not close this region
    pub normal: Option<NormalPatch>,
    /// contact reaching a cut (only with `allow_joined_regions`)
    pub cut: Option<CutContact>,
}

/// All patches of one wheel: the regions of `surfaces` (one wheel, one
/// shift, as `gap_surfaces_for_row` gives them) under the wheel's vertical
/// load or approach, the load shared by a common vertical approach
/// ([`share_load`]), each checked for contact reaching a cut.
pub fn solve_wheel(
    surfaces: &[GapSurface],
    load: VerticalLoad,
    materials: &MaterialPair,
    options: &ProblemOptions,
) -> Result<Vec<WheelPatch>, ProblemError> {
    let regions: Vec<Region> = surfaces.iter().map(surface_region).collect();
    let normals = share_load(&regions, load, materials, options)?;
    let mut out = Vec::with_capacity(normals.len());
    for (k, normal) in normals.into_iter().enumerate() {
        let cut = normal.as_ref().and_then(|p| cut_contact(surfaces, k, p));
        if let (Some(c), false) = (cut, options.allow_joined_regions) {
            return Err(ProblemError::RegionsJoin {
                region: k,
                angle: c.angle,
                other_angle: c.other_angle,
                gap_at_cut: c.gap_at_cut,
                approach: c.approach,
                elements_at_cut: c.elements_at_cut,
            });
        }
        out.push(WheelPatch {
            inclination: plane_inclination(&surfaces[k]),
            normal,
            cut,
        });
    }
    Ok(out)
}
