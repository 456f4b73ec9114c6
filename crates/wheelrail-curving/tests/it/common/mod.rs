//! Shared set-up of the curving tests: the Manchester benchmark wheelset
//! (S1002 on UIC60, gauge 1435 mm, r0 = 460 mm; Shackleton & Iwnicki 2008)
//! and its contact table, built once per test binary.
#![allow(dead_code)]

use std::sync::OnceLock;
use wheelrail_contact::creep::CreepModel;
use wheelrail_core::{Material, MaterialPair};
use wheelrail_curving::{
    CurveDirection, CurvingGeometry, CurvingProblem, NewtonOptions, Operating, Terms, Validity, WheelsetLoad,
};
use wheelrail_geometry::{contact_table, ContactSolver, ContactTable, SearchOptions, TableOptions, Track, Wheelset};
use wheelrail_profile::{builtin, Profile};

/// Benchmark steel (E = 210 GPa, ν = 0.28).
pub fn steel() -> MaterialPair {
    MaterialPair::same(Material::steel())
}

/// The benchmark solver (the benchmark UIC60 file is already canted 1:40).
pub fn mbench_solver() -> ContactSolver {
    let wheel = Profile::from_points(builtin("S1002").unwrap(), 0.0).unwrap();
    let rail = Profile::from_points(builtin("UIC60").unwrap(), 0.0).unwrap();
    ContactSolver::new(
        &Wheelset::symmetric(wheel),
        &Track::symmetric(rail, 0.0),
        SearchOptions::default(),
    )
    .unwrap()
}

/// The benchmark solver, built once.
pub fn mbench_solver_cached() -> &'static ContactSolver {
    static CELL: OnceLock<ContactSolver> = OnceLock::new();
    CELL.get_or_init(mbench_solver)
}

/// A coarse table: ±9 mm at 0.1 mm.
pub fn table_options() -> TableOptions {
    TableOptions {
        y_min: -9e-3,
        y_max: 9e-3,
        y_step: 0.1e-3,
        ..TableOptions::default()
    }
}

/// The S1002/UIC60 table and curving geometry, built once.
pub fn mbench() -> &'static (ContactTable, CurvingGeometry) {
    static CELL: OnceLock<(ContactTable, CurvingGeometry)> = OnceLock::new();
    CELL.get_or_init(|| {
        let solver = mbench_solver();
        let table = contact_table(&solver, &table_options()).unwrap();
        let geometry = CurvingGeometry::new(&solver, &table, &steel()).unwrap();
        (table, geometry)
    })
}

pub mod check;

use wheelrail_profile::synthetic::{circular_arc, cone_wheel, ConeWheelOptions};
use wheelrail_profile::ProfileKind;

/// Conicity of the synthetic cone wheel.
pub const CONE: f64 = 0.05;

/// A cone wheel of conicity [`CONE`] (`synthetic::cone_wheel`) on circular
/// rails of 0.3 m crown radius (`synthetic::circular_arc`, ±50 mm),
/// gauge 1.465 m measured at the point 40 mm to the gauge side of the
/// crest, no rail cant: no jump of the tread contact (tested).
pub fn cone_solver() -> ContactSolver {
    let wheel = Profile::from_points(cone_wheel(CONE, &ConeWheelOptions::default()), 0.0).unwrap();
    let (rr, sg) = (0.3, 0.04);
    let rail = Profile::from_points(circular_arc(rr, 0.05, ProfileKind::Rail), 0.0).unwrap();
    let mut track = Track::symmetric(rail, 0.0);
    track.gauge_height = rr - (rr * rr - sg * sg).sqrt();
    // 30 mm wider than standard: the cone then touches 7.5 mm outward of
    // its tape circle, well clear of the flange root
    track.gauge = 1.465;
    ContactSolver::new(&Wheelset::symmetric(wheel), &track, SearchOptions::default()).unwrap()
}

/// The cone table (±4 mm at 0.1 mm) and curving geometry, built once.
pub fn cone() -> &'static (ContactTable, CurvingGeometry) {
    static CELL: OnceLock<(ContactTable, CurvingGeometry)> = OnceLock::new();
    CELL.get_or_init(|| {
        let solver = cone_solver();
        let options = TableOptions {
            y_min: -4e-3,
            y_max: 4e-3,
            ..table_options()
        };
        let table = contact_table(&solver, &options).unwrap();
        let geometry = CurvingGeometry::new(&solver, &table, &steel()).unwrap();
        (table, geometry)
    })
}

/// The tests' wheelset problem: W = 100 kN, μ = 0.3, default solver
/// options, terms and validity, with the given creep model.
pub fn problem<'a>(geometry: &'a CurvingGeometry, model: &'a dyn CreepModel) -> CurvingProblem<'a> {
    CurvingProblem {
        geometry,
        load: WheelsetLoad::new(100e3),
        friction: 0.3,
        model,
        newton: NewtonOptions::default(),
        terms: Terms::default(),
        validity: Validity::default(),
        patches: wheelrail_curving::PatchSource::Hertz,
    }
}

/// A right-hand curve of `radius` \[m\] at 20 m/s without cant.
pub fn op(radius: f64) -> Operating {
    Operating {
        speed: 20.0,
        radius,
        direction: CurveDirection::Right,
        superelevation: 0.0,
    }
}
