//! The table file: versioned, self-describing, little-endian.
//!
//! ```text
//! bytes 0..8     magic "WRCTABLE"
//! bytes 8..12    format version (u32) = 1
//! bytes 12..16   header length H (u32)
//! next H bytes   header, UTF-8 JSON: a description of the layout, the
//!                provenance (model, options, program, build report), ν,
//!                and the nodes of ln(a/b), s, θ, ψ as f64
//! then, per slice (ν outer, ln(a/b) inner):
//!                M (9 × f64, row-major), L (3 × f64),
//!                h (n_s · n_θ · n_ψ · 3 × f32; s outer, ψ inner; fx, fy, mz)
//! ```
//!
//! The values are stored as f32 (7 significant digits, far below the
//! table's interpolation error); M, L and the nodes as f64. Reading checks
//! the magic, the version, the lengths and that every number is finite.

use super::interp::Axis;
use super::{CreepTable, Provenance, Slice};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The first 8 bytes of a table file.
pub const MAGIC: &[u8; 8] = b"WRCTABLE";
/// The format version this program writes and reads.
pub const VERSION: u32 = 1;

const LAYOUT: &str = "after the header, per slice (nu outer, ln(a/b) inner): M 9 x f64 row-major (rows fx, fy, mz; \
columns ux, uy, uphi), L 3 x f64, h n_s*n_theta*n_psi*3 x f32 (s outer, psi inner; fx, fy, mz), all little-endian. \
f = s*h; fx = Fx/(mu N), fy = Fy/(mu N), mz = Mz/(mu N c), c = sqrt(ab); u = G c^2 (xi, eta)/(mu N), G c^3 phi/(mu N); \
v = (L0 ux, L1 uy, L2 uphi), s = |v|/(|v| + 3), theta = acos(v_x/|v|), psi = atan2(v_y, v_phi) with (uy, uphi) mirrored \
so that v_y >= 0 (fy, mz change sign). See wheelrail_contact::creep::table.";

#[derive(Serialize, Deserialize)]
struct Header {
    description: String,
    layout: String,
    provenance: Provenance,
    poisson: Vec<f64>,
    ln_ratio: Vec<f64>,
    s: Vec<f64>,
    theta: Vec<f64>,
    psi: Vec<f64>,
}

/// Why bytes are not a table file.
#[derive(Debug, Error)]
pub enum FormatError {
    /// The file does not start with [`MAGIC`].
    #[error("not a wheelrail creep table (the file does not begin with \"WRCTABLE\")")]
    BadMagic,
    /// A version this program cannot read.
    #[error("creep table format version {found}; this program reads version {VERSION}")]
    UnsupportedVersion {
        /// the file's version
        found: u32,
    },
    /// The file ends early or runs on.
    #[error("creep table is {found} bytes, its header describes {expected}")]
    Length {
        /// bytes the header implies
        expected: usize,
        /// bytes present
        found: usize,
    },
    /// The header is not the JSON expected.
    #[error("creep table header: {0}")]
    Header(String),
    /// A value is not finite or an axis is not increasing.
    #[error("creep table: {0}")]
    Invalid(String),
}

fn per_slice(t: &CreepTable) -> usize {
    t.s.len() * t.theta.len() * t.psi.len()
}

/// The file's bytes.
pub fn to_bytes(table: &CreepTable) -> Vec<u8> {
    let header = Header {
        description: "wheelrail creep-force table: normalised creep forces of a creep model on Hertz ellipses \
                      over a/b, nu and the creepage magnitude and direction"
            .into(),
        layout: LAYOUT.into(),
        provenance: table.provenance.clone(),
        poisson: table.poisson.clone(),
        ln_ratio: table.ratio.nodes.clone(),
        s: table.s.nodes.clone(),
        theta: table.theta.nodes.clone(),
        psi: table.psi.nodes.clone(),
    };
    let json = serde_json::to_vec_pretty(&header).expect("the header serialises");
    let mut out = Vec::with_capacity(16 + json.len() + table.slices.len() * (96 + per_slice(table) * 12));
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(&json);
    for sl in &table.slices {
        for v in sl.linear.iter().flatten().chain(sl.scale.iter()) {
            out.extend_from_slice(&v.to_le_bytes());
        }
        for v in sl.h.iter().flatten() {
            out.extend_from_slice(&(*v as f32).to_le_bytes());
        }
    }
    out
}

/// The table in `bytes` (the whole file).
pub fn from_bytes(bytes: &[u8]) -> Result<CreepTable, FormatError> {
    if bytes.len() < 16 || &bytes[..8] != MAGIC {
        return Err(FormatError::BadMagic);
    }
    let u32_at = |k: usize| u32::from_le_bytes(bytes[k..k + 4].try_into().expect("4 bytes"));
    let version = u32_at(8);
    if version != VERSION {
        return Err(FormatError::UnsupportedVersion { found: version });
    }
    let hlen = u32_at(12) as usize;
    let body = 16usize.saturating_add(hlen);
    if bytes.len() < body {
        return Err(FormatError::Length {
            expected: body,
            found: bytes.len(),
        });
    }
    let header: Header = serde_json::from_slice(&bytes[16..body]).map_err(|e| FormatError::Header(e.to_string()))?;
    let axis = |name: &str, v: Vec<f64>| {
        Axis::new(v)
            .ok_or_else(|| FormatError::Invalid(format!("axis {name} needs 4 or more finite, increasing nodes")))
    };
    let poisson = header.poisson;
    if poisson.is_empty() || !poisson.iter().all(|p| (0.0..=0.5).contains(p)) {
        return Err(FormatError::Invalid(
            "Poisson's ratios must be 1 or more values in [0, 0.5]".into(),
        ));
    }
    let mut table = CreepTable {
        provenance: header.provenance,
        poisson,
        ratio: axis("ln_ratio", header.ln_ratio)?,
        s: axis("s", header.s)?,
        theta: axis("theta", header.theta)?,
        psi: axis("psi", header.psi)?,
        slices: Vec::new(),
    };
    let n = per_slice(&table);
    let count = table.poisson.len() * table.ratio.len();
    let slice_bytes = 96 + n * 12;
    let expected = count.checked_mul(slice_bytes).and_then(|x| x.checked_add(body));
    if expected != Some(bytes.len()) {
        return Err(FormatError::Length {
            expected: expected.unwrap_or(usize::MAX),
            found: bytes.len(),
        });
    }
    let mut k = body;
    let mut take = |len: usize| {
        let part = &bytes[k..k + len];
        k += len;
        part
    };
    for index in 0..count {
        let mut linear = [[0.0; 3]; 3];
        for v in linear.iter_mut().flatten() {
            *v = f64::from_le_bytes(take(8).try_into().expect("8 bytes"));
        }
        let mut scale = [0.0; 3];
        for v in scale.iter_mut() {
            *v = f64::from_le_bytes(take(8).try_into().expect("8 bytes"));
        }
        let h: Vec<[f64; 3]> = (0..n)
            .map(|_| [0; 3].map(|_| f32::from_le_bytes(take(4).try_into().expect("4 bytes")) as f64))
            .collect();
        let finite = linear.iter().flatten().chain(scale.iter()).all(|v| v.is_finite())
            && h.iter().flatten().all(|v| v.is_finite());
        if !finite || !scale.iter().all(|&l| l > 0.0) {
            return Err(FormatError::Invalid(format!(
                "slice {index} has a non-finite value or a non-positive scale"
            )));
        }
        table.slices.push(Slice { linear, scale, h });
    }
    Ok(table)
}
