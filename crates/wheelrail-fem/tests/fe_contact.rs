//! The FE contact model (issue #11) against independent references: the
//! half-space influence coefficients on the same grid, the exact Hertz
//! solution (mpmath, `wheelrail_contact::literature`), the half-space exact
//! solution of the same gap, the thesis' equilibrium check (eq. 4.1) and
//! mirror symmetry. Every expected value is a closed form, a published or
//! mpmath reference, the other solver on the same grid, or a symmetry.
//!
//! Sizes: the grids are small (4 × 4 to 10 × 10 cells) to keep the file
//! within CI time in a debug build; each test says why its size suffices.
//! `--nocapture` shows the measured numbers.

// index loops over the 3 × 3 blocks and the grid read like the formulas
#![allow(clippy::needless_range_loop)]

use std::sync::OnceLock;
use wheelrail_contact::exact::gap;
use wheelrail_contact::exact::{
    solve_normal, Compliance, Grid, HalfSpace, Influence, NormalOptions, NormalSolution, NormalTarget,
};
use wheelrail_contact::literature::{
    MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B, MOAS_EX1_MPMATH_P0, MOAS_EX2_LOAD, MOAS_EX2_R1, MOAS_EX2_R1P_NEGATIVE_Y,
    MOAS_EX2_R1P_POSITIVE_Y, MOAS_EX2_R2P,
};
use wheelrail_fem::condense::{centre_weights, flexibility, pair_compliance};
use wheelrail_fem::mesh::{CrossedBodies, MeshOptions, SemiAxes, Size};
use wheelrail_fem::model::{Condensation, FeContact};
use wheelrail_fem::{Isotropic, SolverOptions};

/// Example #1's (and #2's) load, 3500 lbf (Moas 1987, §4.4 and §4.5).
const LOAD: f64 = MOAS_EX2_LOAD;

fn semi() -> SemiAxes {
    SemiAxes {
        a: MOAS_EX1_MPMATH_A,
        b: MOAS_EX1_MPMATH_B,
    }
}

/// The grid of the probe: n × n cells over ±1.15 a × ±1.15 b.
fn grid(n: usize) -> Grid {
    let (a, b) = (MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B);
    Grid::new(n, n, -1.15 * a, 1.15 * a, -1.15 * b, 1.15 * b).unwrap()
}

fn build(grid: &Grid, bodies: CrossedBodies, options: MeshOptions, condensation: Condensation) -> FeContact {
    let mesher = |g: &Grid| bodies.mesh(g, semi(), &options);
    let mat = Isotropic::default();
    FeContact::build(
        grid,
        &mesher,
        (mat, mat),
        SolverOptions::default(),
        condensation,
        &mut |_, _, _| {},
    )
    .unwrap()
}

/// The half-space of two steel bodies (the thesis' E, ν, both bodies).
fn half_space(grid: &Grid) -> Influence {
    let mat = Isotropic::default();
    let g = mat.youngs_modulus / (2.0 * (1.0 + mat.poisson_ratio));
    Influence::new(grid, &HalfSpace::new(g, mat.poisson_ratio).unwrap())
}

fn normal_options() -> NormalOptions {
    NormalOptions {
        allow_edge_contact: true,
        ..NormalOptions::default()
    }
}

/// Example #1's gap, Hertz's quadratic x²/(2 R1) + y²/(2 R'2).
fn ex1_gap(grid: &Grid) -> Vec<f64> {
    gap::hertz(grid, 0.5 / MOAS_EX2_R1, 0.5 / MOAS_EX2_R2P)
}

/// The load-weighted semi-axes √(5⟨x²⟩), √(5⟨y²⟩) (a and b for a Hertz
/// ellipsoidal pressure).
fn moment_axes(grid: &Grid, p: &[f64]) -> (f64, f64) {
    let (mut s, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for k in 0..grid.len() {
        let (x, y) = (grid.x(k % grid.nx), grid.y(k / grid.nx));
        s += p[k];
        sx += p[k] * x * x;
        sy += p[k] * y * y;
    }
    ((5.0 * sx / s).sqrt(), (5.0 * sy / s).sqrt())
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Item 1: the FE compliance of a growing block against the half-space
/// coefficients, element by element through `Compliance::block`.
///
/// 4 × 4 cells with 2 × 2 faces per cell (each cell centre a mesh node,
/// the half-space's collocation point) and direct condensation (no
/// translation error): the claim is about the block size, not the grid, so
/// the coarsest grid with a cell between the edge cells suffices; the
/// blocks are the default proportions (2 a, 4 b, 5 max(a, b)) times 1, 1.5
/// and 2 (DOF per body 15 k, 23 k, 39 k).
///
/// Measured (signed, largest over the cells; negative = the finite block
/// stiffer): diagonal nn −5.6 %, −5.0 %, −4.4 %; xx −4.7 %, −1.3 %, −0.2 %;
/// yy −2.2 %, −0.8 %, +0.2 %. A 4× block (98 s, left out) gave nn −3.6 %,
/// xx +1.5 %, yy +1.2 %: the tangential diagonals' rigid offset is gone
/// by 2× and they settle on the FE discretisation's floor. The quantity
/// insensitive to the offset, diagonal minus x-neighbour, does *not*
/// converge better: nn −5.0 … −5.2 %, xx +4.4 … +4.7 %, yy +3.8 … +3.0 %
/// for every block, the discretisation floor of this coarse grid (cell
/// 0.575 a, faces 0.29 a), independent of the block. So the asserted trend
/// is that of the diagonals (the offset), over the three blocks.
#[test]
fn compliance_converges_to_half_space_as_block_grows() {
    let g = grid(4);
    let hs = half_space(&g);
    let n = g.len();
    let mut diag_err = Vec::new();
    let mut diff_err = Vec::new();
    eprintln!("scale | DOF/body | max rel diff of diag (nn, xx, yy) | of diag − x-neighbour (nn, xx, yy)");
    for scale in [1.0, 1.5, 2.0] {
        let options = MeshOptions {
            half_length: Size::TimesSemiAxis(2.0 * scale),
            half_width: Size::TimesSemiAxis(4.0 * scale),
            depth: Size::TimesSemiAxis(5.0 * scale),
            faces_per_cell: 2,
            ..MeshOptions::default()
        };
        let fe = build(&g, CrossedBodies::moas_example1(), options, Condensation::Direct);
        let mut d = [0.0f64; 3];
        let mut e = [0.0f64; 3];
        for k in 0..n {
            let (i, j) = (k % g.nx, k / g.nx);
            let (f, h) = (fe.compliance.block(k, k), hs.block(k, k));
            // the x-neighbour toward the grid's middle
            let l = g.index(if i < g.nx / 2 { i + 1 } else { i - 1 }, j);
            let (fl, hl) = (fe.compliance.block(l, k), hs.block(l, k));
            for (c, a) in [0usize, 1, 2].into_iter().enumerate() {
                // signed: negative where the finite block is stiffer
                let dd = f[a][a] / h[a][a] - 1.0;
                if dd.abs() > d[c].abs() {
                    d[c] = dd;
                }
                let de = (f[a][a] - fl[a][a]) / (h[a][a] - hl[a][a]) - 1.0;
                if de.abs() > e[c].abs() {
                    e[c] = de;
                }
            }
        }
        eprintln!(
            "{scale:<5} | {:8} | {:+.4} {:+.4} {:+.4} | {:+.4} {:+.4} {:+.4}",
            fe.wheel.body.mesh.n_dof(),
            d[0],
            d[1],
            d[2],
            e[0],
            e[1],
            e[2]
        );
        diag_err.push(d);
        diff_err.push(e);
    }
    for w in diag_err.windows(2) {
        for c in 0..3 {
            assert!(
                w[1][c].abs() < w[0][c].abs(),
                "diagonal error does not shrink: {diag_err:?}; diag − neighbour {diff_err:?}"
            );
        }
    }
}

/// Item 2: Example #1 against exact Hertz (mpmath) and the thesis'
/// equilibrium check (eq. 4.1).
///
/// 10 × 10 cells over ±1.15 a × ±1.15 b (dx = 0.23 a): the half-space
/// solution on this grid is within about 1 % of Hertz in p_max and the
/// moment semi-axes (cell-centre collocation), so the 3 % and 5 % bounds
/// test the FE bodies, not the grid.
#[test]
fn example1_hertz_and_reactions() {
    let g = grid(10);
    let fe = build(
        &g,
        CrossedBodies::moas_example1(),
        MeshOptions {
            half_length: Size::TimesSemiAxis(3.5),
            ..MeshOptions::default()
        },
        Condensation::Translated,
    );
    let h = ex1_gap(&g);
    let s = solve_normal(&fe.compliance, &h, NormalTarget::Load(LOAD), &normal_options()).unwrap();
    let hs = solve_normal(&half_space(&g), &h, NormalTarget::Load(LOAD), &normal_options()).unwrap();
    let (a, b) = moment_axes(&g, &s.pressure);
    let (ha, hb) = moment_axes(&g, &hs.pressure);
    eprintln!(
        "Ex1 FE: p_max {:.4e} a {:.4e} b {:.4e} | HS same grid: p_max {:.4e} a {:.4e} b {:.4e} | Hertz p0 {:.4e} a {:.4e} b {:.4e}",
        s.p_max, a, b, hs.p_max, ha, hb, MOAS_EX1_MPMATH_P0, MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B
    );
    eprintln!(
        "Ex1 FE vs Hertz: p_max {:+.4} a {:+.4} b {:+.4}; asymmetry {:.2e} coupling {:.2e}",
        s.p_max / MOAS_EX1_MPMATH_P0 - 1.0,
        a / MOAS_EX1_MPMATH_A - 1.0,
        b / MOAS_EX1_MPMATH_B - 1.0,
        fe.asymmetry,
        fe.coupling_ratio
    );
    assert!(rel(s.p_max, MOAS_EX1_MPMATH_P0) < 0.03);
    assert!(rel(a, MOAS_EX1_MPMATH_A) < 0.05);
    assert!(rel(b, MOAS_EX1_MPMATH_B) < 0.05);

    let t: Vec<[f64; 3]> = s.pressure.iter().map(|&p| [p, 0.0, 0.0]).collect();
    let (w, r) = fe.recover(&t).unwrap();
    eprintln!(
        "Ex1 reactions: WTOP z {:.10e} RBOT z {:.10e} (P = {:.10e}); rel. errors {:.1e} {:.1e}",
        w.reaction_load_set[2],
        r.reaction_load_set[2],
        LOAD,
        rel(-w.reaction_load_set[2], LOAD),
        rel(r.reaction_load_set[2], LOAD)
    );
    assert!(rel(-w.reaction_load_set[2], LOAD) < 1e-8);
    assert!(rel(r.reaction_load_set[2], LOAD) < 1e-8);
}

/// Item 3: Example #2 (non-Hertzian) against the half-space exact solution
/// of the same gap on the same grid.
///
/// 10 × 10 cells over ±1.3 a × (−1.8 b … +1.1 b) of Example #1's a, b:
/// the extra lateral curvature on y > 0 narrows the patch there and pushes
/// it toward y < 0, beyond Example #1's −1.15 b (the test checks that the
/// half-space patch stays off the grid's edge); both solvers see the same
/// grid and gap, so the grid's own error cancels from the comparison.
#[test]
fn example2_against_half_space() {
    let (a, b) = (MOAS_EX1_MPMATH_A, MOAS_EX1_MPMATH_B);
    let g = Grid::new(10, 10, -1.3 * a, 1.3 * a, -1.8 * b, 1.1 * b).unwrap();
    let fe = build(
        &g,
        CrossedBodies::moas_example2(),
        MeshOptions {
            half_length: Size::TimesSemiAxis(3.5),
            ..MeshOptions::default()
        },
        Condensation::Translated,
    );
    let h = gap::moas_example2(
        &g,
        MOAS_EX2_R1,
        MOAS_EX2_R1P_NEGATIVE_Y,
        MOAS_EX2_R1P_POSITIVE_Y,
        MOAS_EX2_R2P,
    );
    let s = solve_normal(&fe.compliance, &h, NormalTarget::Load(LOAD), &normal_options()).unwrap();
    let hs = solve_normal(&half_space(&g), &h, NormalTarget::Load(LOAD), &normal_options()).unwrap();
    eprintln!(
        "Ex2 FE: p_max {:.4e} area {:.4e} ({} cells) | HS: p_max {:.4e} area {:.4e} ({} cells) | rel {:+.4} {:+.4}",
        s.p_max,
        s.area,
        s.n_contact,
        hs.p_max,
        hs.area,
        hs.n_contact,
        s.p_max / hs.p_max - 1.0,
        s.area / hs.area - 1.0
    );
    let cells = |s: &NormalSolution| -> Vec<(usize, usize)> {
        (0..g.len())
            .filter(|&k| s.pressure[k] > 0.0)
            .map(|k| (k % g.nx, k / g.nx))
            .collect()
    };
    assert!(
        edge_free(&g, &hs),
        "the half-space patch reaches the grid edge: {:?}",
        cells(&hs)
    );
    assert!(edge_free(&g, &s), "the FE patch reaches the grid edge: {:?}", cells(&s));
    assert!(rel(s.p_max, hs.p_max) < 0.05);
    assert!(rel(s.area, hs.area) < 0.05);
}

fn edge_free(g: &Grid, s: &NormalSolution) -> bool {
    (0..g.len()).all(|k| s.pressure[k] == 0.0 || !g.is_edge(k % g.nx, k / g.nx))
}

/// Item 4: condensation by translation against direct condensation.
///
/// 8 × 8 cells, Example #1, the probe's block (half-length 3.5 a): the
/// translation error comes from the ends of the block, which are as far
/// (in cells) from the grid as on the probe's 16 × 16 grid's block in
/// units of a, so the measured error is that of the model's use.
#[test]
fn translated_against_direct_condensation() {
    let g = grid(8);
    let options = MeshOptions {
        half_length: Size::TimesSemiAxis(3.5),
        ..MeshOptions::default()
    };
    let tr = build(&g, CrossedBodies::moas_example1(), options, Condensation::Translated);
    let di = build(&g, CrossedBodies::moas_example1(), options, Condensation::Direct);
    let n = g.len();
    let (mut worst, mut diag) = (0.0f64, 0.0f64);
    for k in 0..n {
        for l in 0..n {
            let (a, b) = (tr.compliance.block(k, l), di.compliance.block(k, l));
            for r in 0..3 {
                for c in 0..3 {
                    worst = worst.max((a[r][c] - b[r][c]).abs());
                }
            }
            if k == l {
                for r in 0..3 {
                    diag = diag.max(b[r][r].abs());
                }
            }
        }
    }
    let h = ex1_gap(&g);
    let st = solve_normal(&tr.compliance, &h, NormalTarget::Load(LOAD), &normal_options()).unwrap();
    let sd = solve_normal(&di.compliance, &h, NormalTarget::Load(LOAD), &normal_options()).unwrap();
    eprintln!(
        "translated vs direct: max |ΔA| / max diag {:.3e}; p_max {:.6e} vs {:.6e} (rel {:.2e}); asymmetry {:.2e} vs {:.2e}",
        worst / diag,
        st.p_max,
        sd.p_max,
        rel(st.p_max, sd.p_max),
        tr.asymmetry,
        di.asymmetry
    );
    // measured 2.0e-3 and 9.4e-6: the entry bound is below the 1.5-5 %
    // discretisation floor of the coefficients (item 1), the p_max bound
    // far below the 3 % the model claims against Hertz (item 2)
    assert!(worst / diag < 5e-3);
    assert!(rel(st.p_max, sd.p_max) < 1e-4);
}

/// Example #1 on 6 × 6 cells, condensed directly (the grid symmetric about
/// the origin, so the mesh is too), built once for items 5 and 6.
fn small_direct_ex1() -> &'static FeContact {
    static MODEL: OnceLock<FeContact> = OnceLock::new();
    MODEL.get_or_init(|| {
        build(
            &grid(6),
            CrossedBodies::moas_example1(),
            MeshOptions::default(),
            Condensation::Direct,
        )
    })
}

/// Item 5: mirror symmetry of Example #1's compliance. Both bodies are
/// symmetric in x (the cylinder about its axle's vertical plane, the rail
/// straight) and in y (flat wheel, circular rail crown), and so is the
/// mesh on a grid symmetric about the origin with direct condensation.
/// Mirroring x → −x: A_nn, A_xx, A_yy, A_ny even, A_nx, A_xy odd; y → −y:
/// A_nn, A_xx, A_yy, A_nx even, A_ny, A_xy odd (the sign of each component
/// that flips with the mirrored axis).
///
/// 6 × 6 cells: every symmetry pairs distinct cells, and the test is exact
/// (round-off), so size does not matter.
#[test]
fn example1_compliance_mirror_symmetry() {
    let fe = small_direct_ex1();
    let g = fe.grid;
    let n = g.len();
    let mx = |k: usize| g.index(g.nx - 1 - k % g.nx, k / g.nx);
    let my = |k: usize| g.index(k % g.nx, g.ny - 1 - k / g.nx);
    // component order (n, x, y): the sign of component c under each mirror
    let sx = [1.0, -1.0, 1.0];
    let sy = [1.0, 1.0, -1.0];
    let scale = (0..n).map(|k| fe.compliance.block(k, k)[0][0]).fold(0.0, f64::max);
    let (mut ex, mut ey) = (0.0f64, 0.0f64);
    for k in 0..n {
        for l in 0..n {
            let a = fe.compliance.block(k, l);
            let bx = fe.compliance.block(mx(k), mx(l));
            let by = fe.compliance.block(my(k), my(l));
            for r in 0..3 {
                for c in 0..3 {
                    ex = ex.max((a[r][c] - sx[r] * sx[c] * bx[r][c]).abs());
                    ey = ey.max((a[r][c] - sy[r] * sy[c] * by[r][c]).abs());
                }
            }
        }
    }
    // the antisymmetric entries are not all zero: the test has teeth
    let k0 = g.index(1, 2);
    let nx_entry = fe.compliance.block(k0, g.index(4, 2))[0][1];
    eprintln!(
        "mirror: max error x {:.2e}, y {:.2e} of max A_nn {:.3e}; A_nx sample {:.3e}",
        ex / scale,
        ey / scale,
        scale,
        nx_entry
    );
    assert!(nx_entry.abs() > 1e-6 * scale, "A_nx vanishes: no coupling to test");
    assert!(ex < 1e-9 * scale);
    assert!(ey < 1e-9 * scale);
}

/// Item 6: the recovered fields are finite, and the displacement
/// difference wheel − rail at the cell centres from the recovery (one more
/// FE solve per body under the solved pressure) equals the condensed
/// flexibility times the pressure: to round-off for the flexibility before
/// symmetrisation, to the measured asymmetry for the compliance.
///
/// 6 × 6 cells, direct condensation: the identity is exact whatever the size.
#[test]
fn recovery_matches_compliance_product() {
    let fe = small_direct_ex1();
    let g = fe.grid;
    let n = g.len();
    let h = ex1_gap(&g);
    let s = solve_normal(&fe.compliance, &h, NormalTarget::Load(LOAD), &normal_options()).unwrap();
    let t: Vec<[f64; 3]> = s.pressure.iter().map(|&p| [p, 0.0, 0.0]).collect();
    let (w, r) = fe.recover(&t).unwrap();
    for res in [&w, &r] {
        assert!(res.displacement.iter().all(|v| v.is_finite()));
        assert!(res.stress.iter().all(|st| st.iter().all(|v| v.is_finite())));
    }
    // the pair's flexibility before symmetrisation, from the same factorisations
    let gw = flexibility(&fe.wheel.body, &fe.wheel.solver, |_, _| {}).unwrap();
    let gr = flexibility(&fe.rail.body, &fe.rail.solver, |_, _| {}).unwrap();
    let sum: Vec<f64> = gw.matrix.iter().zip(&gr.matrix).map(|(a, b)| a + b).collect();
    let (_, asymmetry) = pair_compliance(&gw, &gr);
    let mut un = vec![0.0; n];
    fe.compliance.normal(&s.pressure, &mut un);
    let u_max = un.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let centre =
        |res: &wheelrail_fem::statics::BodyResult, body: &wheelrail_fem::mesh::BodyMesh, k: usize, d: usize| {
            centre_weights(&body.surface, body.mesh.kind, k)
                .iter()
                .map(|&(node, wt)| wt * res.displacement[3 * node + d])
                .sum::<f64>()
        };
    let (mut e_flex, mut e_comp) = (0.0f64, 0.0f64);
    for k in 0..n {
        // contact-frame components (z, x, y) = mesh directions (2, 0, 1)
        for (a, d) in [(0usize, 2usize), (1, 0), (2, 1)] {
            let du = centre(&w, &fe.wheel.body, k, d) - centre(&r, &fe.rail.body, k, d);
            let gp: f64 = (0..n).map(|l| sum[(3 * k + a) * 3 * n + 3 * l] * s.pressure[l]).sum();
            e_flex = e_flex.max((du - gp).abs());
            if a == 0 {
                e_comp = e_comp.max((du - un[k]).abs());
            }
        }
    }
    eprintln!(
        "recovery: max|Δu − G p| {:.2e}, max|Δu_z − A_nn p| {:.2e} of max u_n {:.3e}; asymmetry {:.2e}",
        e_flex / u_max,
        e_comp / u_max,
        u_max,
        asymmetry
    );
    assert!(e_flex < 1e-9 * u_max);
    // the symmetrised compliance differs by at most the asymmetry per entry,
    // summed over the loaded cells: bound it by asymmetry × max diag × Σp
    let diag = (0..n).map(|k| fe.compliance.block(k, k)[0][0]).fold(0.0, f64::max);
    let p_sum: f64 = s.pressure.iter().sum();
    assert!(e_comp <= asymmetry * diag * p_sum);
}
