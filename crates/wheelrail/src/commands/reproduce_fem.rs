//! The report's finite-element section: the thesis' Examples #1 and #2
//! (§4.4, §4.5; Figures 19 and 21) by the finite-element wheel and rail,
//! beside exact Hertz and the half-space exact solution of the same gap on
//! the same grid (`wheelrail fem`, examples/thesis_ex1_fem.toml and
//! thesis_ex2_fem.toml).

use crate::case::CaseFile;
use crate::commands::fem::{self, FemCase, FemOut, FemRun};
use crate::output::Outputs;
use crate::report::{self, Comparison, Report, Unit};
use crate::thesis;
use anyhow::{Context, Result};
use std::path::Path;

const EX1_FEM_CASE: &str = include_str!("../../../../examples/thesis_ex1_fem.toml");
const EX2_FEM_CASE: &str = include_str!("../../../../examples/thesis_ex2_fem.toml");

/// The two solved FE examples.
pub struct FemResults {
    pub ex1: (FemCase, FemRun),
    pub ex2: (FemCase, FemRun),
}

fn one(text: &str, name: &str) -> Result<(FemCase, FemRun)> {
    let file = CaseFile::from_text(text, Path::new(name))?;
    let case = fem::load_case(&file)?;
    let run = fem::solve(&file, &case, &mut |_, _, _| {}).with_context(|| name.to_string())?;
    Ok((case, run))
}

/// Solves both examples.
pub fn compute() -> Result<FemResults> {
    Ok(FemResults {
        ex1: one(EX1_FEM_CASE, "examples/thesis_ex1_fem.toml")?,
        ex2: one(EX2_FEM_CASE, "examples/thesis_ex2_fem.toml")?,
    })
}

/// The numbers of both, for `reproduce --json`.
pub fn summaries(r: &FemResults) -> [FemOut; 2] {
    [fem::summary(&r.ex1.0, &r.ex1.1), fem::summary(&r.ex2.0, &r.ex2.1)]
}

/// The report section.
pub fn section(r: &FemResults, report: &mut Report, files: &mut Outputs) -> Result<()> {
    let [o1, o2] = summaries(r);
    report.heading("Examples #1 and #2 by finite elements (thesis §4.4–4.5, Figures 19 and 21)");
    report.para(&format!(
        "The thesis' finite-element model (§4.1–4.5): the wheel a body of revolution and the rail an extrusion, meshed around the contact with 20-node hexahedra (full 27-point Gauss integration), steel E = 206.84 GPa (30e6 psi), ν = 0.3, supported as in the thesis (rollers on the wheel's top WTOP and edges EDGE2, EDGE3; the rail's edges RAIL2, RAIL3 and base RBOT). Unlike the thesis, no interface elements and no penalty: each body's stiffness is condensed onto the contact grid (a flexibility matrix, by 3 ny solves per body thanks to the bodies' uniformity along the rolling direction) and the same exact contact solver as the half-space's solves the normal problem with it (docs/fem.md). Example #1: {} DOF, {}×{} grid; Example #2: {} DOF, {}×{} grid. The reference columns are exact Hertz (mpmath quadrature, Example #1) and Kalker's exact half-space theory on the same grid and gap (both). The reactions at the wheel's supports sum to −P (thesis eq. 4.1): {:.6e} N against P = {:.6e} N.",
        o1.n_dof, o1.grid[0], o1.grid[1], o2.n_dof, o2.grid[0], o2.grid[1], o1.reaction_sum, o1.fn_
    ));
    let hertz_src = "exact Hertz: mpmath quadrature of the Hertz integrals (data/reference/hertz_mpmath.out)";
    let hs = |g: [usize; 2]| format!("Kalker's exact half-space theory, same gap, {}×{} grid", g[0], g[1]);
    let rows1 = vec![
        Comparison::new("Example #1: p_max, finite elements", Unit::MPA_KSI, o1.p_max)
            .thesis(thesis::EX1_SIGMA_MAX_KSI * 1e3 * wheelrail_core::units::PSI)
            .reference(wheelrail_contact::literature::MOAS_EX1_MPMATH_P0, hertz_src),
        Comparison::new("Example #1: a = √(5⟨x²⟩), finite elements", Unit::MM_IN, o1.a)
            .thesis(thesis::EX1_A_IN * wheelrail_core::units::INCH)
            .reference(wheelrail_contact::literature::MOAS_EX1_MPMATH_A, hertz_src),
        Comparison::new("Example #1: b = √(5⟨y²⟩), finite elements", Unit::MM_IN, o1.b)
            .thesis(thesis::EX1_B_IN * wheelrail_core::units::INCH)
            .reference(wheelrail_contact::literature::MOAS_EX1_MPMATH_B, hertz_src),
    ];
    report.comparisons(&rows1);
    let rows2 = vec![
        Comparison::new("Example #1: p_max, finite elements", Unit::MPA_KSI, o1.p_max)
            .reference(o1.halfspace.p_max, hs(o1.grid)),
        Comparison::new(
            "Example #1: contact area, finite elements",
            Unit::MM2_IN2,
            o1.contact_area,
        )
        .reference(o1.halfspace.contact_area, hs(o1.grid)),
        Comparison::new("Example #2: p_max, finite elements", Unit::MPA_KSI, o2.p_max)
            .reference(o2.halfspace.p_max, hs(o2.grid)),
        Comparison::new(
            "Example #2: contact area, finite elements",
            Unit::MM2_IN2,
            o2.contact_area,
        )
        .reference(o2.halfspace.contact_area, hs(o2.grid)),
        Comparison::new("Example #2: a = √(5⟨x²⟩), finite elements", Unit::MM_IN, o2.a)
            .reference(o2.halfspace.a, hs(o2.grid)),
        Comparison::new("Example #2: b = √(5⟨y²⟩), finite elements", Unit::MM_IN, o2.b)
            .reference(o2.halfspace.b, hs(o2.grid)),
    ];
    report.comparisons(&rows2);
    let worst_hertz = report::worst(&rows1, Comparison::vs_reference);
    let worst_hs = report::worst(&rows2, Comparison::vs_reference);
    if let (Some((q1, d1)), Some((q2, d2))) = (worst_hertz, worst_hs) {
        report.shows(&format!(
            "with the contact constraints exact (no penalty, no interface elements), finite elements give the Hertz contact of Example #1 to {} at worst ({q1}) and agree with the half-space solution of the same gap to {} ({q2}), in the non-Hertzian Example #2 too: the finite-element bodies and the half-space are interchangeable compliances of one contact solver, and the difference left is the finite block's.",
            report::percent(d1),
            report::percent(d2),
        ));
    }
    files.add(
        "fem_figure19.svg",
        fem::axes_svg(
            &r.ex1.0,
            &r.ex1.1,
            "Example #1, finite elements: pressure along both axes against exact Hertz and the half-space (thesis Figure 19)",
        )?,
    );
    report.figure("fem_figure19.svg", &format!("Analogue of the thesis' Figure 19: the contact pressure of Example #1 along the rolling direction x (top) and laterally along y (bottom), through the cells nearest the axes; finite elements ({} DOF, dots), the half-space on the same grid (line) and exact Hertz (line). The finite-element approach is {:.2} µm against the half-space's {:.2} µm: the finite block, supported on its far faces, is stiffer as a whole, which the approach absorbs; the pressure is the same.", o1.n_dof, o1.approach * 1e6, o1.halfspace.approach * 1e6));
    files.add(
        "fem_figure21.svg",
        fem::axes_svg(
            &r.ex2.0,
            &r.ex2.1,
            "Example #2, finite elements: pressure along both axes against the half-space (thesis Figure 21)",
        )?,
    );
    report.figure("fem_figure21.svg", &format!("Analogue of the thesis' Figure 21: the non-Hertzian contact of Example #2 (lateral curvature jumping at y = 0), pressure along x and along y; finite elements ({} DOF, dots) and the half-space exact solution of the same gap on the same grid (line; the thesis compared with CONWHEEL). The patch is shorter on the curved side (y > 0). `wheelrail fem examples/thesis_ex2_fem.toml` writes the bodies' VTK files (displacement, stresses, von Mises) for ParaView.", o2.n_dof));
    Ok(())
}
