//! Writes the thesis' Example #1 wheel and rail meshes (Moas 1987, §4.4) on a
//! 16 × 16 grid as `wheel.vtu` and `rail.vtu` into the directory given as the
//! first argument (default: the current one), for a look in ParaView.
//! Point data: the depth parameter and a CONTACT-node flag; cell data: the
//! element index.
//!
//! `cargo run -p wheelrail-fem --example moas_example1_vtu -- /tmp`

use std::fs::File;
use std::path::PathBuf;
use wheelrail_contact::exact::Grid;
use wheelrail_fem::mesh::{BodyMesh, CrossedBodies, MeshOptions, SemiAxes};
use wheelrail_fem::vtk::{write_vtu, Field};

fn write(body: &BodyMesh, path: PathBuf) -> Result<(), Box<dyn std::error::Error>> {
    let depth: Vec<f64> = body.parameters.iter().map(|p| p[2]).collect();
    let mut contact = vec![0.0; body.mesh.nodes.len()];
    for &n in &body.surface.nodes {
        contact[n] = 1.0;
    }
    let element: Vec<f64> = (0..body.mesh.n_elements()).map(|e| e as f64).collect();
    write_vtu(
        File::create(&path)?,
        &body.mesh,
        &[Field::scalar("depth", &depth), Field::scalar("contact", &contact)],
        &[Field::scalar("element", &element)],
    )?;
    println!(
        "{}: {} nodes, {} elements",
        path.display(),
        body.mesh.nodes.len(),
        body.mesh.n_elements()
    );
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| ".".into()));
    // Example #1's Hertz semi-axes (mpmath, data/reference/hertz_mpmath.out, rounded)
    let semi = SemiAxes {
        a: 3.796e-3,
        b: 2.720e-3,
    };
    let grid = Grid::new(16, 16, -1.15 * semi.a, 1.15 * semi.a, -1.15 * semi.b, 1.15 * semi.b)?;
    let pair = CrossedBodies::moas_example1().mesh(&grid, semi, &MeshOptions::default())?;
    assert_eq!(pair.wheel.surface.faces.len(), grid.len());
    write(&pair.wheel, dir.join("wheel.vtu"))?;
    write(&pair.rail, dir.join("rail.vtu"))?;
    Ok(())
}
