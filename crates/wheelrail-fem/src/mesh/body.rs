//! The wheel and rail block meshes around one contact (the thesis' FEMG,
//! Moas 1987, §4.1 and §4.3): the wheel a surface of revolution of its
//! lateral profile, the rail an extrusion of its head profile, each a
//! structured [`Block`] mapped onto the body.
//!
//! # Frame
//!
//! Both bodies are meshed in the contact frame of the exact solver:
//! x the rolling direction, y lateral, z the contact normal pointing from
//! the rail into the wheel, origin at the initial contact point (seen along
//! −y, the axle pointing at the reader):
//!
//! ```text
//!                     z ↑        axle (parallel to y) at (0, ·, r0)
//!                       │            ·
//!            WTOP  ─ ─ ─│─ ─ ─   ρ = r0 − D (top face)
//!      EDGE2 ╲          │          ╱ EDGE2   (radial planes θ = ±θ_max)
//!             ╲  wheel  │         ╱
//!              ╲________│________╱     wheel surface z = f_w(x, y) ≥ 0
//!   ────────────────────o─────────────────→ x (rolling)
//!     RAIL2 │‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾‾│ RAIL2    rail surface z = −f_r(x, y) ≤ 0
//!           │          rail            │          (planes x = ±L)
//!           └──────────────────────────┘ RBOT     (plane z = −D)
//!
//!   undeformed gap of the contact solver:  h(x, y) = f_w(x, y) + f_r(x, y)
//! ```
//!
//! EDGE3 and RAIL3 are the faces y = ±W of each block (normal to the
//! lateral direction); CONTACT the nodes of the potential-contact faces.
//! The thesis' 1-direction (vertical) is our z, its 2-direction (rolling)
//! our x, its 3-direction (lateral) our y.
//!
//! # Parameters
//!
//! Each body is a block over parameters (s, y, d): s along x, y lateral,
//! d ≥ 0 the depth below the surface, from 0 on the contact surface to the
//! block depth D on the far face (WTOP, RBOT), kept per node in
//! [`BodyMesh::parameters`].
//!
//! * **Wheel** of rolling radius r0 and lateral profile rise g_w(y) (the
//!   height of its surface above the contact plane at x = 0, g_w(0) = 0):
//!   `θ = s/r0`, `ρ = r0 − g_w(y)(1 − d/D) − d`, node at
//!   `(ρ sin θ, y, r0 − ρ cos θ)`. **The cell x of the wheel is arc length
//!   on the rolling circle** (s = r0 θ): nodes are uniform in angle, so the
//!   mesh is invariant under rotation by one cell, which is what steady
//!   rolling needs. Its top face is the cylinder ρ = r0 − D. Its surface
//!   `f_w = r0 − (r0 − g_w(y)) cos θ` is an exact surface of revolution.
//! * **Rail** with head profile drop g_r(y) (the depth of its surface below
//!   the contact plane, g_r(0) = 0), straight along x: node at
//!   `(s, y, −g_r(y)(1 − d/D) − d)`, bottom face the plane z = −D, surface
//!   `f_r = g_r(y)`.
//!
//! The profile's offset fades linearly with depth so that the far faces are
//! a cylinder and a plane (rigid-body boundary conditions act on simple
//! surfaces). A wheel surface node and the rail surface node of the same
//! cell corner share y and the cell's x as arc length on the wheel and as
//! x on the rail; their Cartesian x differ by s − r0 sin(s/r0) ≈ s³/(6 r0²)
//! (4 µm at s = 16 mm, r0 = 0.42 m: second order in the gap, which is
//! evaluated, like the half-space's, at the cell's (x, y)).
//!
//! # Grading
//!
//! Along x: uniform with the grid's dx/f over the whole block (f = faces
//! per cell), to at least the half-length L. Along y: uniform dy/f over the
//! grid, then geometric (ratio `growth`) out to the half-width W. In depth:
//! geometric from min(dx, dy)/f to D.

use super::grading::{cells_to_reach, geometric_tail, uniform};
use super::options::{MeshError, MeshOptions, SemiAxes};
use super::structured::Block;
use super::surface::{ContactSurface, HexFace, SurfaceFace};
use super::Mesh;
use wheelrail_contact::exact::Grid;

/// Which body a mesh is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyKind {
    /// body 1, above the contact plane (z ≥ 0)
    Wheel,
    /// body 2, below the contact plane (z ≤ 0)
    Rail,
}

/// A body mesh with its potential-contact surface.
#[derive(Clone, Debug)]
pub struct BodyMesh {
    /// wheel or rail
    pub body: BodyKind,
    /// the mesh in the contact frame \[m\], with node sets (module doc):
    /// wheel `WTOP`, `EDGE2`, `EDGE3`; rail `RBOT`, `RAIL2`, `RAIL3`; both
    /// `CONTACT` and the block-parameter faces `XMIN` … `ZMAX` (Z = depth
    /// parameter: the wheel's ZMIN is its surface, the rail's ZMAX)
    pub mesh: Mesh,
    /// the faces on the contact solver's grid
    pub surface: ContactSurface,
    /// per node (s, y, d) \[m\]: s arc length on the rolling circle (wheel)
    /// or x (rail), y lateral, d ≥ 0 depth below the surface (module doc)
    pub parameters: Vec<[f64; 3]>,
    /// the wheel's rolling radius r0 \[m\]; `None` for the rail
    pub rolling_radius: Option<f64>,
    /// the block depth D \[m\]
    pub depth: f64,
}

/// The block's coordinate lists and where the grid sits in them.
struct Ladders {
    xs: Vec<f64>,
    ys: Vec<f64>,
    /// depth from 0 to D
    ds: Vec<f64>,
    /// elements along x before the grid
    x_before: usize,
    /// elements along y before the grid
    y_before: usize,
}

fn check_grid(grid: &Grid) -> Result<(), MeshError> {
    let bad = |field: &'static str, value: f64| MeshError::InvalidOption {
        field,
        value,
        expected: "a grid of nx, ny ≥ 1 cells of finite positive size",
    };
    if grid.nx == 0 {
        return Err(bad("grid.nx", 0.0));
    }
    if grid.ny == 0 {
        return Err(bad("grid.ny", 0.0));
    }
    for (field, v) in [("grid.dx", grid.dx), ("grid.dy", grid.dy)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(bad(field, v));
        }
    }
    for (field, v) in [("grid.x_min", grid.x_min), ("grid.y_min", grid.y_min)] {
        if !v.is_finite() {
            return Err(bad(field, v));
        }
    }
    Ok(())
}

fn ladders(grid: &Grid, semi: SemiAxes, options: &MeshOptions) -> Result<Ladders, MeshError> {
    options.validate()?;
    semi.validate()?;
    check_grid(grid)?;
    let f = options.faces_per_cell;
    let g = options.growth;
    // x: uniform over the whole block
    let hx = grid.dx / f as f64;
    let half_length = options.half_length.resolve(semi.a);
    let x_max = grid.x_min + grid.nx as f64 * grid.dx;
    let x_before = cells_to_reach(-grid.x_min, half_length, hx);
    let x_after = cells_to_reach(x_max, half_length, hx);
    if x_before == 0 || x_after == 0 {
        return Err(MeshError::BlockWithinGrid {
            field: "half_length",
            value: half_length,
            grid_edge: grid.x_min.abs().max(x_max.abs()),
        });
    }
    let xs = uniform(grid.x_min, hx, x_before, f * grid.nx + x_after);
    // y: uniform over the grid, geometric outside
    let hy = grid.dy / f as f64;
    let half_width = options.half_width.resolve(semi.b);
    let y_grid = uniform(grid.y_min, hy, 0, f * grid.ny);
    let y_lo = y_grid[0];
    let y_hi = *y_grid.last().expect("a grid has nodes");
    let above = geometric_tail(y_hi, hy * g, g, half_width);
    let below = geometric_tail(-y_lo, hy * g, g, half_width);
    if above.is_empty() || below.is_empty() {
        return Err(MeshError::BlockWithinGrid {
            field: "half_width",
            value: half_width,
            grid_edge: y_lo.abs().max(y_hi.abs()),
        });
    }
    let y_before = below.len();
    let ys: Vec<f64> = below.iter().rev().map(|v| -v).chain(y_grid).chain(above).collect();
    // depth: geometric from the first layer
    let depth = options.depth.resolve(semi.a.max(semi.b));
    let first = grid.dx.min(grid.dy) / f as f64;
    let ds: Vec<f64> = std::iter::once(0.0)
        .chain(geometric_tail(0.0, first, g, depth))
        .collect();
    Ok(Ladders {
        xs,
        ys,
        ds,
        x_before,
        y_before,
    })
}

/// Checks a profile offset (rise or drop) at every lateral node position.
fn check_profile(body: &'static str, ys: &[f64], depth: f64, offset: &impl Fn(f64) -> f64) -> Result<(), MeshError> {
    // the node y values include the mid-edge ones of 20-node elements
    let mids = ys.windows(2).map(|w| 0.5 * (w[0] + w[1]));
    for y in ys.iter().copied().chain(mids) {
        let g = offset(y);
        if !(g.is_finite() && g.abs() < 0.5 * depth) {
            return Err(MeshError::Surface {
                body,
                y,
                value: g,
                problem: "the profile's offset from the contact plane must be finite and below half the block depth (a flange, a profile that ends, or a block too wide for it)",
            });
        }
    }
    Ok(())
}

fn contact_surface(grid: &Grid, options: &MeshOptions, block: &Block, l: &Ladders, face: HexFace) -> ContactSurface {
    let f = options.faces_per_cell;
    let [nx, ny, nz] = block.n;
    let ez = match face {
        HexFace::TMinus => 0,
        _ => nz - 1,
    };
    let local = face.local_nodes(options.kind).expect("the contact face is a t-face");
    let mut faces = Vec::with_capacity(grid.len() * f * f);
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            for q in 0..f {
                for p in 0..f {
                    let ex = l.x_before + f * i + p;
                    let ey = l.y_before + f * j + q;
                    let element = ex + nx * (ey + ny * ez);
                    let el = block.mesh.element(element);
                    faces.push(SurfaceFace {
                        element,
                        face,
                        nodes: local.iter().map(|&a| el[a]).collect(),
                    });
                }
            }
        }
    }
    let mut nodes: Vec<usize> = faces.iter().flat_map(|fc| fc.nodes.iter().copied()).collect();
    nodes.sort_unstable();
    nodes.dedup();
    ContactSurface {
        grid: *grid,
        faces_per_cell: f,
        faces,
        nodes,
    }
}

fn union(mesh: &Mesh, a: &str, b: &str) -> Vec<usize> {
    let mut v: Vec<usize> = mesh.node_sets[a].iter().chain(&mesh.node_sets[b]).copied().collect();
    v.sort_unstable();
    v.dedup();
    v
}

/// The wheel block: a surface of revolution about an axle parallel to y at
/// height `rolling_radius` r0 \[m\], of lateral profile `rise` g_w(y) \[m\]
/// (the height of the surface above the contact plane at x = 0; g_w(0) = 0),
/// meshed on `grid` (module doc: x is arc length on the rolling circle).
/// The analytic bodies' case of [`wheel_of_inclined_revolution`] with
/// axle angle 0.
///
/// # Errors
/// [`MeshError::InvalidOption`] for options, semi-axes, grid or a rolling
/// radius out of range (the block depth must be under r0/2 and the block's
/// angle under 45°), [`MeshError::BlockWithinGrid`] when the block would
/// end inside the grid, [`MeshError::Surface`] when the profile cannot be
/// meshed.
pub fn wheel_of_revolution(
    grid: &Grid,
    semi: SemiAxes,
    options: &MeshOptions,
    rolling_radius: f64,
    rise: impl Fn(f64) -> f64,
) -> Result<BodyMesh, MeshError> {
    wheel_of_inclined_revolution(grid, semi, options, rolling_radius, 0.0, rise)
}

/// The largest |axle angle| accepted \[rad\] (75°: flange contacts reach
/// 60–70°).
pub const MAX_AXLE_ANGLE: f64 = 75.0 * std::f64::consts::PI / 180.0;

/// The wheel block of a surface of revolution whose axle is inclined to
/// the contact plane by `axle_angle` α \[rad\] in the cross-section x = 0
/// (a real wheel at contact angle δ: α = −δ on the left wheel, +δ on the
/// right, where y = −s; 0 for the analytic bodies).
///
/// ```text
///   cross-section x = 0 (contact frame):     z ↑      e_a = (cos α, sin α)  axle direction
///                                             │  ·C   e_n = (−sin α, cos α)
///        axle ────────·──────── (angle α)     │ ╱     C = r0 e_n: the foot of the
///                                             │╱      perpendicular from O to the axle
///   ══════════════════════════════════════════O═════→ y   (contact plane z = 0)
/// ```
///
/// The cross-section of the block at θ = 0 is meshed as for the straight
/// axle: node (y, d) at `z0 = g_w(y)(1 − d/D) + d` (surface at d = 0, the
/// plane z = D on top); each node of it has axial position
/// `a = (P − C)·e_a` and radius `ρ = −(P − C)·e_n`, and is rotated about the
/// axle by `θ = s/r0`:
///
/// ```text
///   P(s, y, d) = C + a e_a − ρ cos θ e_n + ρ sin θ e_x
/// ```
///
/// The mesh is therefore exactly invariant under rotation by one cell (what
/// steady rolling needs). Its surface nodes carry the cell's x as arc
/// length and the cell's y as their y at θ = 0 (their surface coordinates,
/// [`BodyMesh::parameters`]); for α ≠ 0 rotation moves a material point
/// laterally in the contact frame by `−ρ sin α (1 − cos θ) ≈ −x² sin α/(2ρ)`,
/// the lateral drift that the planar gap of `wheelrail-geometry` neglects
/// too. For α = 0 this is the mapping of the module doc.
///
/// # Errors
/// As [`wheel_of_revolution`]; also `axle_angle` beyond
/// [`MAX_AXLE_ANGLE`], and a node closer to the axle than r0/2
/// ([`MeshError::Surface`]).
pub fn wheel_of_inclined_revolution(
    grid: &Grid,
    semi: SemiAxes,
    options: &MeshOptions,
    rolling_radius: f64,
    axle_angle: f64,
    rise: impl Fn(f64) -> f64,
) -> Result<BodyMesh, MeshError> {
    let l = ladders(grid, semi, options)?;
    let r0 = rolling_radius;
    let depth = *l.ds.last().expect("a depth ladder has nodes");
    if !(r0.is_finite() && r0 > 0.0) {
        return Err(MeshError::InvalidOption {
            field: "rolling_radius",
            value: r0,
            expected: "a finite radius > 0 [m]",
        });
    }
    if axle_angle.is_nan() || axle_angle.abs() > MAX_AXLE_ANGLE {
        return Err(MeshError::InvalidOption {
            field: "axle_angle",
            value: axle_angle,
            expected: "an axle inclination to the contact plane within ±75° [rad]",
        });
    }
    if depth >= 0.5 * r0 {
        return Err(MeshError::InvalidOption {
            field: "depth",
            value: depth,
            expected: "a block depth under half the wheel's rolling radius [m]",
        });
    }
    let s_max = l.xs[0].abs().max(l.xs[l.xs.len() - 1].abs());
    if s_max / r0 > std::f64::consts::FRAC_PI_4 {
        return Err(MeshError::InvalidOption {
            field: "half_length",
            value: s_max,
            expected: "a block spanning under 45° of the wheel on each side [m]",
        });
    }
    check_profile("wheel", &l.ys, depth, &rise)?;
    let (sa, ca) = axle_angle.sin_cos();
    let (e_a, e_n) = ([ca, sa], [-sa, ca]);
    let centre = [r0 * e_n[0], r0 * e_n[1]];
    // axial position and radius of a cross-section point (y, z)
    let axial_radial = |y: f64, z: f64| {
        let (py, pz) = (y - centre[0], z - centre[1]);
        (py * e_a[0] + pz * e_a[1], -(py * e_n[0] + pz * e_n[1]))
    };
    for &y in &l.ys {
        for &d in &[0.0, depth] {
            let (_, rho) = axial_radial(y, rise(y) * (1.0 - d / depth) + d);
            if rho.is_nan() || rho <= 0.5 * r0 {
                return Err(MeshError::Surface {
                    body: "wheel",
                    y,
                    value: rho,
                    problem: "a node of the block lies closer to the axle than half the rolling radius",
                });
            }
        }
    }
    let block = Block::new(options.kind, &l.xs, &l.ys, &l.ds);
    let parameters = block.mesh.nodes.clone();
    let block = block.map(|[s, y, d]| {
        let (a, rho) = axial_radial(y, rise(y) * (1.0 - d / depth) + d);
        let (st, ct) = (s / r0).sin_cos();
        [
            rho * st,
            centre[0] + a * e_a[0] - rho * ct * e_n[0],
            centre[1] + a * e_a[1] - rho * ct * e_n[1],
        ]
    });
    let surface = contact_surface(grid, options, &block, &l, HexFace::TMinus);
    let mut mesh = block.mesh;
    let sets = [
        ("WTOP", mesh.node_sets["ZMAX"].clone()),
        ("EDGE2", union(&mesh, "XMIN", "XMAX")),
        ("EDGE3", union(&mesh, "YMIN", "YMAX")),
        ("CONTACT", surface.nodes.clone()),
    ];
    for (name, nodes) in sets {
        mesh.node_sets.insert(name.to_string(), nodes);
    }
    Ok(BodyMesh {
        body: BodyKind::Wheel,
        mesh,
        surface,
        parameters,
        rolling_radius: Some(r0),
        depth,
    })
}

/// The rail block: an extrusion along x of the head profile `drop` g_r(y)
/// \[m\] (the depth of the surface below the contact plane; g_r(0) = 0),
/// meshed on `grid` (module doc).
///
/// # Errors
/// As [`wheel_of_revolution`], without the radius checks.
pub fn rail_extrusion(
    grid: &Grid,
    semi: SemiAxes,
    options: &MeshOptions,
    drop: impl Fn(f64) -> f64,
) -> Result<BodyMesh, MeshError> {
    let l = ladders(grid, semi, options)?;
    let depth = *l.ds.last().expect("a depth ladder has nodes");
    check_profile("rail", &l.ys, depth, &drop)?;
    // the block's third coordinate is w = −d, increasing upward to the surface
    let ws: Vec<f64> = l.ds.iter().rev().map(|d| -d).collect();
    let block = Block::new(options.kind, &l.xs, &l.ys, &ws);
    let parameters: Vec<[f64; 3]> = block.mesh.nodes.iter().map(|&[s, y, w]| [s, y, -w]).collect();
    let block = block.map(|[s, y, w]| [s, y, -drop(y) * (1.0 + w / depth) + w]);
    let surface = contact_surface(grid, options, &block, &l, HexFace::TPlus);
    let mut mesh = block.mesh;
    let sets = [
        ("RBOT", mesh.node_sets["ZMIN"].clone()),
        ("RAIL2", union(&mesh, "XMIN", "XMAX")),
        ("RAIL3", union(&mesh, "YMIN", "YMAX")),
        ("CONTACT", surface.nodes.clone()),
    ];
    for (name, nodes) in sets {
        mesh.node_sets.insert(name.to_string(), nodes);
    }
    Ok(BodyMesh {
        body: BodyKind::Rail,
        mesh,
        surface,
        parameters,
        rolling_radius: None,
        depth,
    })
}
