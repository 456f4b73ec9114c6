//! VTK XML unstructured-grid files (`.vtu`) of a mesh with point and cell
//! data (displacements, stresses, contact pressure …), for ParaView.
//!
//! The file is ASCII XML (VTK file format version 1.0): `Points` as
//! Float64 triples, `Cells` as Int64 `connectivity` and `offsets` and UInt8
//! `types` (`ElementKind::vtk_type`: 12 hexahedron, 25 quadratic
//! hexahedron; our node order is VTK's, see [`crate::mesh`]), then the
//! named `PointData` and `CellData` arrays. Numbers are written in Rust's
//! shortest round-trip exponent form, so a file reads back bit-exactly.
//!
//! The writer is our own (about a hundred lines) rather than `vtkio`: on
//! crates.io its newest version is a release candidate (0.7.0-rc2) and its
//! default features pull in lz4 and xz2 (C libraries) and serde/quick-xml
//! for a reader we do not need; writing an ASCII `.vtu` takes less code
//! than adapting our mesh to its data model.
//!
//! The library writes to any [`std::io::Write`]; it never opens files.
//! Every value is checked before anything is written: a NaN or infinity is
//! an error naming the array, never a file ParaView shows as garbage.

use crate::mesh::Mesh;
use std::io::{BufWriter, Write};
use thiserror::Error;

/// A named data array: `values.len()` = `components` × (number of points or
/// cells), component fastest.
#[derive(Clone, Copy, Debug)]
pub struct Field<'a> {
    /// the array's name in ParaView (no `<`, `>`, `&`, `"`)
    pub name: &'a str,
    /// components per point or cell: 1 scalar, 3 vector, 6 or 9 tensor …
    pub components: usize,
    /// the values, component fastest
    pub values: &'a [f64],
}

impl<'a> Field<'a> {
    /// A scalar per point or cell (von Mises stress, contact pressure …).
    pub fn scalar(name: &'a str, values: &'a [f64]) -> Field<'a> {
        Field {
            name,
            components: 1,
            values,
        }
    }

    /// A 3-vector per point or cell (displacement, principal stresses …).
    pub fn vector(name: &'a str, values: &'a [[f64; 3]]) -> Field<'a> {
        Field {
            name,
            components: 3,
            values: values.as_flattened(),
        }
    }
}

/// Why a `.vtu` file was not written.
#[derive(Debug, Error)]
pub enum VtkError {
    /// A value is NaN or infinite.
    #[error("VTK array `{field}`: value {value} at entry {index} is not finite")]
    NotFinite {
        /// the array (`points` for the node coordinates)
        field: String,
        /// the flat index of the value
        index: usize,
        /// the value
        value: f64,
    },
    /// An array has the wrong length for the mesh.
    #[error("VTK array `{field}`: {got} values, expected {expected} ({components} per {per})")]
    WrongLength {
        /// the array
        field: String,
        /// values given
        got: usize,
        /// values expected
        expected: usize,
        /// components per entry
        components: usize,
        /// `point` or `cell`
        per: &'static str,
    },
    /// A name that cannot stand in an XML attribute, or is empty, or a
    /// field with no components.
    #[error("VTK array `{field}`: {problem}")]
    InvalidField {
        /// the array
        field: String,
        /// what is wrong
        problem: &'static str,
    },
    /// The writer failed.
    #[error("writing the VTK file: {0}")]
    Io(#[from] std::io::Error),
}

fn check_finite(field: &str, values: &[f64]) -> Result<(), VtkError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(VtkError::NotFinite {
            field: field.to_string(),
            index,
            value: values[index],
        }),
        None => Ok(()),
    }
}

fn check_field(f: &Field, count: usize, per: &'static str) -> Result<(), VtkError> {
    let invalid = |problem| VtkError::InvalidField {
        field: f.name.to_string(),
        problem,
    };
    if f.name.is_empty() || f.name.contains(['<', '>', '&', '"']) {
        return Err(invalid("a name must be non-empty, without < > & \""));
    }
    if f.components == 0 {
        return Err(invalid("a field needs at least one component"));
    }
    if f.values.len() != f.components * count {
        return Err(VtkError::WrongLength {
            field: f.name.to_string(),
            got: f.values.len(),
            expected: f.components * count,
            components: f.components,
            per,
        });
    }
    check_finite(f.name, f.values)
}

fn write_floats(w: &mut impl Write, values: &[f64], per_line: usize) -> std::io::Result<()> {
    for chunk in values.chunks(per_line.max(1)) {
        let line: Vec<String> = chunk.iter().map(|v| format!("{v:e}")).collect();
        writeln!(w, "          {}", line.join(" "))?;
    }
    Ok(())
}

fn write_fields(w: &mut impl Write, tag: &str, fields: &[Field]) -> std::io::Result<()> {
    if fields.is_empty() {
        return Ok(());
    }
    writeln!(w, "      <{tag}>")?;
    for f in fields {
        writeln!(
            w,
            "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">",
            f.name, f.components
        )?;
        write_floats(w, f.values, f.components)?;
        writeln!(w, "        </DataArray>")?;
    }
    writeln!(w, "      </{tag}>")
}

/// Writes `mesh` with `point_data` (one entry per node) and `cell_data`
/// (one entry per element) as a `.vtu` file to `out`.
///
/// # Errors
/// [`VtkError::NotFinite`], [`VtkError::WrongLength`],
/// [`VtkError::InvalidField`] before anything is written;
/// [`VtkError::Io`] from `out`.
pub fn write_vtu<W: Write>(out: W, mesh: &Mesh, point_data: &[Field], cell_data: &[Field]) -> Result<(), VtkError> {
    let cells: Vec<&[usize]> = (0..mesh.n_elements()).map(|e| mesh.element(e)).collect();
    write_cells(out, &mesh.nodes, &cells, mesh.kind.vtk_type(), point_data, cell_data)
}

/// The VTK cell type of a 4-node quadrilateral.
const VTK_QUAD: u8 = 9;

/// Writes a surface of 4-node quadrilaterals (`quads`, nodes
/// counter-clockwise seen from the side the normal points to) over
/// `points` with `cell_data` (one entry per quadrilateral) as a `.vtu` file
/// (e.g. the contact grid with its tractions and stick/slip states).
///
/// # Errors
/// As [`write_vtu`].
pub fn write_quads_vtu<W: Write>(
    out: W,
    points: &[[f64; 3]],
    quads: &[[usize; 4]],
    cell_data: &[Field],
) -> Result<(), VtkError> {
    let cells: Vec<&[usize]> = quads.iter().map(|q| q.as_slice()).collect();
    write_cells(out, points, &cells, VTK_QUAD, &[], cell_data)
}

/// Writes a ParaView collection (`.pvd`) of a time series: one `.vtu` file
/// per step, `(time, file name relative to the .pvd)`.
///
/// # Errors
/// [`VtkError::NotFinite`] for a time, [`VtkError::InvalidField`] for a
/// file name that cannot stand in an XML attribute; [`VtkError::Io`].
pub fn write_pvd<W: Write>(out: W, steps: &[(f64, &str)]) -> Result<(), VtkError> {
    for (i, (t, name)) in steps.iter().enumerate() {
        if !t.is_finite() {
            return Err(VtkError::NotFinite {
                field: "timestep".into(),
                index: i,
                value: *t,
            });
        }
        if name.is_empty() || name.contains(['<', '>', '&', '"']) {
            return Err(VtkError::InvalidField {
                field: (*name).to_string(),
                problem: "a file name must be non-empty, without < > & \"",
            });
        }
    }
    let mut w = BufWriter::new(out);
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(
        w,
        "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">"
    )?;
    writeln!(w, "  <Collection>")?;
    for (t, name) in steps {
        writeln!(w, "    <DataSet timestep=\"{t:e}\" part=\"0\" file=\"{name}\"/>")?;
    }
    writeln!(w, "  </Collection>")?;
    writeln!(w, "</VTKFile>")?;
    w.flush()?;
    Ok(())
}

/// The unstructured grid of `cells` (node lists, all of VTK type `kind`).
fn write_cells<W: Write>(
    out: W,
    points: &[[f64; 3]],
    cells: &[&[usize]],
    kind: u8,
    point_data: &[Field],
    cell_data: &[Field],
) -> Result<(), VtkError> {
    let n_points = points.len();
    let n_cells = cells.len();
    check_finite("points", points.as_flattened())?;
    for f in point_data {
        check_field(f, n_points, "point")?;
    }
    for f in cell_data {
        check_field(f, n_cells, "cell")?;
    }
    if let Some(&bad) = cells.iter().flat_map(|c| c.iter()).find(|&&i| i >= n_points) {
        return Err(VtkError::InvalidField {
            field: format!("connectivity (node {bad})"),
            problem: "a node index beyond the mesh's nodes",
        });
    }
    let mut w = BufWriter::new(out);
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(
        w,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">"
    )?;
    writeln!(w, "  <UnstructuredGrid>")?;
    writeln!(
        w,
        "    <Piece NumberOfPoints=\"{n_points}\" NumberOfCells=\"{n_cells}\">"
    )?;
    write_fields(&mut w, "PointData", point_data)?;
    write_fields(&mut w, "CellData", cell_data)?;
    writeln!(w, "      <Points>")?;
    writeln!(
        w,
        "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">"
    )?;
    write_floats(&mut w, points.as_flattened(), 3)?;
    writeln!(w, "        </DataArray>")?;
    writeln!(w, "      </Points>")?;
    writeln!(w, "      <Cells>")?;
    writeln!(
        w,
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">"
    )?;
    for c in cells {
        let line: Vec<String> = c.iter().map(usize::to_string).collect();
        writeln!(w, "          {}", line.join(" "))?;
    }
    writeln!(w, "        </DataArray>")?;
    writeln!(
        w,
        "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">"
    )?;
    let mut offset = 0;
    for c in cells {
        offset += c.len();
        writeln!(w, "          {offset}")?;
    }
    writeln!(w, "        </DataArray>")?;
    writeln!(w, "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">")?;
    for _ in 0..n_cells {
        writeln!(w, "          {kind}")?;
    }
    writeln!(w, "        </DataArray>")?;
    writeln!(w, "      </Cells>")?;
    writeln!(w, "    </Piece>")?;
    writeln!(w, "  </UnstructuredGrid>")?;
    writeln!(w, "</VTKFile>")?;
    w.flush()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::structured::Block;
    use crate::mesh::ElementKind;

    /// The whitespace-separated text of the DataArray named `name`.
    fn array<'a>(text: &'a str, name: &str) -> Vec<&'a str> {
        let key = format!("Name=\"{name}\"");
        let start = text.find(&key).expect("array present");
        let open = start + text[start..].find('>').unwrap() + 1;
        let close = open + text[open..].find("</DataArray>").unwrap();
        text[open..close].split_whitespace().collect()
    }

    fn attribute(text: &str, name: &str) -> usize {
        let key = format!("{name}=\"");
        let start = text.find(&key).unwrap() + key.len();
        let end = start + text[start..].find('"').unwrap();
        text[start..end].parse().unwrap()
    }

    #[test]
    fn a_20_node_block_reads_back() {
        let b = Block::new(ElementKind::Hex20, &[0.0, 1.0, 2.0], &[0.0, 0.5], &[-1.0, 0.0]);
        let mesh = &b.mesh;
        // a displacement that is a function of position, to check the order
        let u: Vec<[f64; 3]> = mesh.nodes.iter().map(|p| [p[0], -p[1], 1e-7 * p[2]]).collect();
        let pressure = vec![1.5e9, 0.0];
        let mut buf = Vec::new();
        write_vtu(
            &mut buf,
            mesh,
            &[Field::vector("displacement", &u)],
            &[Field::scalar("pressure", &pressure)],
        )
        .unwrap();
        let text = String::from_utf8(buf).unwrap();
        assert_eq!(attribute(&text, "NumberOfPoints"), mesh.nodes.len());
        assert_eq!(attribute(&text, "NumberOfCells"), 2);
        let conn: Vec<usize> = array(&text, "connectivity")
            .iter()
            .map(|s| s.parse().unwrap())
            .collect();
        assert_eq!(conn, mesh.connectivity);
        let offsets: Vec<usize> = array(&text, "offsets").iter().map(|s| s.parse().unwrap()).collect();
        assert_eq!(offsets, vec![20, 40]);
        assert_eq!(array(&text, "types"), vec!["25", "25"]);
        let points: Vec<f64> = array(&text, "Points").iter().map(|s| s.parse().unwrap()).collect();
        assert_eq!(points, mesh.nodes.as_flattened());
        let disp: Vec<f64> = array(&text, "displacement")
            .iter()
            .map(|s| s.parse().unwrap())
            .collect();
        assert_eq!(disp, u.as_flattened());
        let p: Vec<f64> = array(&text, "pressure").iter().map(|s| s.parse().unwrap()).collect();
        assert_eq!(p, pressure);
    }

    #[test]
    fn refuses_nan_and_wrong_lengths_naming_the_field() {
        let b = Block::new(ElementKind::Hex8, &[0.0, 1.0], &[0.0, 1.0], &[0.0, 1.0]);
        let mut vm = vec![1.0; 8];
        vm[3] = f64::NAN;
        let mut buf = Vec::new();
        let e = write_vtu(&mut buf, &b.mesh, &[Field::scalar("von_mises", &vm)], &[]).unwrap_err();
        assert!(matches!(&e, VtkError::NotFinite { field, index: 3, .. } if field == "von_mises"));
        assert!(e.to_string().contains("von_mises"));
        assert!(buf.is_empty(), "nothing written before the check");
        let short = [1.0; 7];
        let e = write_vtu(&mut buf, &b.mesh, &[Field::scalar("p", &short)], &[]).unwrap_err();
        assert!(matches!(
            e,
            VtkError::WrongLength {
                got: 7,
                expected: 8,
                ..
            }
        ));
        let e = write_vtu(&mut buf, &b.mesh, &[], &[Field::scalar("a<b", &[0.0])]).unwrap_err();
        assert!(matches!(e, VtkError::InvalidField { .. }));
    }
}
