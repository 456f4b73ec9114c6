//! Case files: raw TOML → validated SI inputs.
//!
//! The raw structs mirror the TOML one to one (serde, unknown keys rejected so
//! a typo is an error, not a silently ignored setting). Validation converts
//! every quantity to SI with [`wheelrail_core::units`], checks ranges, and
//! names the `[section] key` in every message. Every key, its unit and its
//! default is documented in `docs/case-files.md`.

use anyhow::{bail, Context, Result};
use serde::Deserialize;
use std::path::{Path, PathBuf};
use wheelrail_core::fmt::Sig;
use wheelrail_core::{Dimension, Material, MaterialPair, RawQuantity};

/// A whole case file as written.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCase {
    /// free text shown in outputs
    pub title: Option<String>,
    /// free text for the reader of the case file; accepted and not used
    #[allow(dead_code)]
    pub description: Option<String>,
    /// `[materials]`
    pub materials: Option<RawMaterials>,
    /// `[hertz]`
    pub hertz: Option<RawHertz>,
    /// `[wheelset]`
    pub wheelset: Option<RawWheelset>,
    /// `[track]`
    pub track: Option<RawTrack>,
    /// `[geometry]`
    pub geometry: Option<RawGeometry>,
    /// `[patch]`: an elliptic contact patch given directly
    pub patch: Option<RawPatch>,
    /// `[creep]`
    pub creep: Option<RawCreep>,
    /// `[contact]`: one problem of Kalker's exact theory (`wheelrail contact`)
    pub contact: Option<crate::contact::RawContact>,
    /// `[curving]`: steady curving (`wheelrail curve`)
    pub curving: Option<crate::curve::RawCurving>,
    /// `[table]`: a creep-force table to build (`wheelrail table build`)
    pub table: Option<crate::table::RawTable>,
    /// `[fem]`: the finite-element meshes of `wheelrail fem`
    pub fem: Option<crate::fem::RawFem>,
}

/// `[patch]`: an elliptic contact patch by its semi-axes and load (instead of `[hertz]`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPatch {
    pub a: RawQuantity,
    pub b: RawQuantity,
    pub normal_load: RawQuantity,
}

/// `[creep]`: creep-force models, friction and creepages.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCreep {
    pub models: Option<Vec<String>>,
    pub friction: RawQuantity,
    pub xi: Option<RawQuantity>,
    pub eta: Option<RawQuantity>,
    pub phi: Option<RawQuantity>,
    pub sweep: Option<RawSweep>,
    /// `[creep.fastsim]`
    pub fastsim: Option<crate::models::RawFastsim>,
    /// `[creep.polach]`
    pub polach: Option<crate::models::RawPolach>,
    pub traction_map: Option<RawTractionMap>,
    /// `[creep.exact]`
    pub exact: Option<crate::models::RawExact>,
    /// `[creep.table]`
    pub table: Option<crate::models::RawTableModel>,
}

/// `[creep.sweep]`: one creepage swept over a range.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSweep {
    pub creepage: String,
    pub from: RawQuantity,
    pub to: RawQuantity,
    pub points: Option<usize>,
}

/// `[creep.traction_map]`: the creepage of the FASTSIM traction map.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTractionMap {
    pub xi: Option<RawQuantity>,
    pub eta: Option<RawQuantity>,
    pub phi: Option<RawQuantity>,
}

/// `[materials]`: the wheel (body 1) and rail (body 2).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMaterials {
    pub wheel: Option<RawMaterial>,
    pub rail: Option<RawMaterial>,
}

/// One elastic material.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMaterial {
    pub youngs_modulus: Option<RawQuantity>,
    pub poisson_ratio: Option<RawQuantity>,
}

/// `[hertz]`: a Hertzian contact given by its load and either radii or curvatures.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHertz {
    pub normal_load: RawQuantity,
    pub body1: Option<RawBody>,
    pub body2: Option<RawBody>,
    pub curvature_a: Option<RawQuantity>,
    pub curvature_b: Option<RawQuantity>,
}

/// Principal radii of one body at the contact point.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawBody {
    /// radius in the rolling direction x (R1 or R2 in the thesis)
    pub radius_rolling: RawQuantity,
    /// radius in the lateral direction y (R1' or R2')
    pub radius_lateral: RawQuantity,
}

/// `[wheelset]`
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawWheelset {
    pub profile: Option<String>,
    pub left_profile: Option<String>,
    pub right_profile: Option<String>,
    pub smoothing: Option<RawQuantity>,
    pub flange_back_distance: RawQuantity,
    pub nominal_radius: RawQuantity,
    pub flange_back_position: Option<RawQuantity>,
}

/// `[track]`
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTrack {
    pub profile: Option<String>,
    pub left_profile: Option<String>,
    pub right_profile: Option<String>,
    pub smoothing: Option<RawQuantity>,
    pub gauge: RawQuantity,
    pub rail_inclination: Option<RawQuantity>,
    pub profile_is_canted: Option<bool>,
    pub gauge_height: Option<RawQuantity>,
}

/// `[geometry]`
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawGeometry {
    pub shift_min: Option<RawQuantity>,
    pub shift_max: Option<RawQuantity>,
    pub shift_step: Option<RawQuantity>,
    pub two_point_tolerance: Option<RawQuantity>,
    pub conicity_amplitude: Option<RawQuantity>,
}

/// A case file read from disk, with the folder relative paths start from.
#[derive(Debug)]
pub struct CaseFile {
    /// the path as given
    pub path: PathBuf,
    /// the parsed TOML
    pub raw: RawCase,
}

impl CaseFile {
    /// Reads and parses a case file; TOML syntax errors carry line and column.
    pub fn load(path: &Path) -> Result<CaseFile> {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("cannot read case file {}", path.display()))?;
        Self::from_text(&text, path)
    }

    /// Parses case-file text; `path` names it in messages and anchors relative paths.
    pub fn from_text(text: &str, path: &Path) -> Result<CaseFile> {
        let raw: RawCase = toml::from_str(text)
            .map_err(|e| anyhow::anyhow!("{}: {}", path.display(), plain_words(e.to_string().trim_end())))?;
        Ok(CaseFile {
            path: path.to_path_buf(),
            raw,
        })
    }

    /// The folder against which relative profile paths are resolved.
    pub fn dir(&self) -> PathBuf {
        self.path.parent().map(Path::to_path_buf).unwrap_or_default()
    }

    /// `file: [section] key` for messages.
    pub fn at(&self, section: &str, key: &str) -> String {
        format!("{}: [{}] {}", self.path.display(), section, key)
    }

    /// Converts one quantity, naming the key on error.
    pub fn quantity(&self, section: &str, key: &str, raw: &RawQuantity, dim: Dimension) -> Result<f64> {
        raw.to_si(dim)
            .map_err(|e| anyhow::anyhow!("{}: {}", self.at(section, key), e))
    }

    /// Like [`quantity`](Self::quantity), and requires a value > 0.
    pub fn positive(&self, section: &str, key: &str, raw: &RawQuantity, dim: Dimension) -> Result<f64> {
        let v = self.quantity(section, key, raw, dim)?;
        if v <= 0.0 || v.is_infinite() {
            bail!(
                "{}: must be a positive finite {}, got {}",
                self.at(section, key),
                dim,
                Sig(v)
            );
        }
        Ok(v)
    }

    /// An optional quantity with its default (SI).
    pub fn optional(
        &self,
        section: &str,
        key: &str,
        raw: &Option<RawQuantity>,
        dim: Dimension,
        default: f64,
    ) -> Result<f64> {
        match raw {
            Some(r) => self.quantity(section, key, r, dim),
            None => Ok(default),
        }
    }

    /// The wheel and rail materials; default steel E = 210 GPa, ν = 0.28.
    pub fn materials(&self) -> Result<MaterialPair> {
        let m = self.raw.materials.as_ref();
        let one = |name: &str, raw: Option<&RawMaterial>| -> Result<Material> {
            let steel = Material::steel();
            let Some(raw) = raw else { return Ok(steel) };
            let e = match &raw.youngs_modulus {
                Some(q) => self.positive("materials", &format!("{name}.youngs_modulus"), q, Dimension::Pressure)?,
                None => steel.youngs_modulus,
            };
            let nu = match &raw.poisson_ratio {
                Some(q) => self.quantity(
                    "materials",
                    &format!("{name}.poisson_ratio"),
                    q,
                    Dimension::Dimensionless,
                )?,
                None => steel.poisson_ratio,
            };
            // Any engineering solid lies between soft rubber-like 1 MPa and diamond's 1.2 TPa.
            if !(1e6..=1.5e12).contains(&e) {
                bail!(
                    "{}: {} Pa is not the Young's modulus of a solid (expected 1 MPa … 1.5 TPa; steel 210 GPa); check the unit",
                    self.at("materials", &format!("{name}.youngs_modulus")),
                    Sig(e)
                );
            }
            if !(0.0..=0.5).contains(&nu) {
                bail!(
                    "{}: Poisson's ratio must lie in [0, 0.5], got {}",
                    self.at("materials", &format!("{name}.poisson_ratio")),
                    Sig(nu)
                );
            }
            Ok(Material {
                youngs_modulus: e,
                poisson_ratio: nu,
            })
        };
        let pair = MaterialPair {
            body1: one("wheel", m.and_then(|m| m.wheel.as_ref()))?,
            body2: one("rail", m.and_then(|m| m.rail.as_ref()))?,
        };
        let (e1, e2) = (pair.body1.youngs_modulus, pair.body2.youngs_modulus);
        if e1.min(e2) < 10e9 || e1.max(e2) > 10.0 * e1.min(e2) {
            crate::warn::emit(format!(
                "{}: Young's moduli {:.4e} Pa (wheel) and {:.4e} Pa (rail): unusual for a wheel and a rail (steel is 210 GPa); check the units",
                self.at("materials", "youngs_modulus"),
                e1,
                e2
            ));
        }
        Ok(pair)
    }
}

/// A TOML/serde message in the words of the case file rather than of the
/// Rust types behind it: `expected usize` (a count), `expected f64`,
/// `expected struct RawBody` (an inline table), `a sequence` (an array).
pub fn plain_words(message: &str) -> String {
    let mut out = message.to_string();
    for (rust, plain) in [
        ("expected usize", "expected a whole number ≥ 0"),
        ("expected u64", "expected a whole number ≥ 0"),
        ("expected u32", "expected a whole number ≥ 0"),
        ("expected i64", "expected a whole number"),
        ("expected f64", "expected a number"),
        ("expected a sequence", "expected an array"),
        ("expected a map", "expected a table"),
        ("invalid type: sequence", "invalid type: an array"),
        ("invalid type: map", "invalid type: a table"),
        ("untagged enum RawQuantity", wheelrail_core::units::QUANTITY_EXPECTED),
    ] {
        out = out.replace(rust, plain);
    }
    // `expected struct RawX` (a section or an inline table such as body1 = { … })
    while let Some(at) = out.find("expected struct ") {
        let name_start = at + "expected struct ".len();
        let name_len = out[name_start..]
            .find(|c: char| !c.is_ascii_alphanumeric() && c != '_')
            .unwrap_or(out.len() - name_start);
        out.replace_range(at..name_start + name_len, "expected a table");
    }
    out
}

/// One of a few named options of a case-file key (ignoring case), or an
/// error naming the key and listing the options with their meaning.
pub fn choice<T: Copy>(
    case: &CaseFile,
    (section, key): (&str, &str),
    value: &str,
    what: &str,
    options: &[(&str, T, &str)],
) -> Result<T> {
    let value = value.trim().to_ascii_lowercase();
    match options.iter().find(|o| o.0 == value) {
        Some(o) => Ok(o.1),
        None => {
            let listed: Vec<String> = options.iter().map(|(n, _, d)| format!("\"{n}\" ({d})")).collect();
            bail!(
                "{}: \"{value}\" is not {what}; expected {}",
                case.at(section, key),
                listed.join(" or ")
            )
        }
    }
}

/// A rail inclination given as an angle (`"25 mrad"`, `0.025`) or a ratio
/// `"1:40"` / `"1/40"`, returned in radians (atan of the ratio).
pub fn inclination(case: &CaseFile, section: &str, key: &str, raw: &RawQuantity) -> Result<f64> {
    if let RawQuantity::Text(t) = raw {
        let t = t.trim();
        if let Some((num, den)) = t.split_once([':', '/']) {
            let (num, den) = (num.trim(), den.trim());
            if let (Ok(n), Ok(d)) = (num.parse::<f64>(), den.parse::<f64>()) {
                if d > 0.0 && n.is_finite() && d.is_finite() {
                    return Ok((n / d).atan());
                }
                bail!("{}: ratio '{}' needs a positive denominator", case.at(section, key), t);
            }
        }
    }
    case.quantity(section, key, raw, Dimension::Angle)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case(text: &str) -> CaseFile {
        CaseFile::from_text(text, Path::new("t.toml")).unwrap()
    }

    #[test]
    fn unknown_key_is_an_error_naming_it() {
        let e = CaseFile::from_text("[hertz]\nnormal_lod = 3\n", Path::new("t.toml"))
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("t.toml") && e.contains("normal_lod"), "{e}");
    }

    #[test]
    fn wrong_dimension_names_section_and_key() {
        let c = case("[hertz]\nnormal_load = \"3 mm\"\n");
        let h = c.raw.hertz.as_ref().unwrap();
        let e = c
            .positive("hertz", "normal_load", &h.normal_load, Dimension::Force)
            .unwrap_err()
            .to_string();
        assert!(e.contains("[hertz] normal_load") && e.contains("force"), "{e}");
    }

    /// Messages of the TOML reader name no Rust type (issue #14: "expected
    /// usize", "untagged enum RawQuantity"): a negative count, a count with
    /// a decimal point, a boolean quantity, a number where an inline table goes.
    #[test]
    fn toml_messages_name_no_rust_type() {
        for text in [
            "[creep]\nfriction = 0.3\n[creep.sweep]\ncreepage = \"xi\"\nfrom = 0\nto = 0.01\npoints = -1\n",
            "[creep]\nfriction = 0.3\n[creep.sweep]\ncreepage = \"xi\"\nfrom = 0\nto = 0.01\npoints = 2.5\n",
            "[hertz]\nnormal_load = true\n",
            "[hertz]\nnormal_load = 1\nbody1 = 5\n",
            "[hertz]\nnormal_load = [1, 2]\n",
            "[creep]\nfriction = 0.3\nmodels = \"linear\"\n",
        ] {
            let e = CaseFile::from_text(text, Path::new("t.toml"))
                .err()
                .unwrap_or_else(|| panic!("{text}"))
                .to_string();
            assert!(e.contains("t.toml") && e.contains("line"), "{e}");
            for rust in ["usize", "f64", "struct", "enum", "Raw", "sequence"] {
                assert!(!e.contains(rust), "'{rust}' in {e}");
            }
        }
    }

    #[test]
    fn inclination_ratio_is_the_arctangent() {
        let c = case("");
        // 1:40 is the standard European rail cant: atan(1/40) = 0.024995 rad.
        let v = inclination(&c, "track", "rail_inclination", &RawQuantity::Text("1:40".into())).unwrap();
        assert!((v - (1.0f64 / 40.0).atan()).abs() < 1e-15);
        let v = inclination(&c, "track", "rail_inclination", &RawQuantity::Text("1/20".into())).unwrap();
        assert!((v - (0.05f64).atan()).abs() < 1e-15);
        let v = inclination(&c, "track", "rail_inclination", &RawQuantity::Text("25 mrad".into())).unwrap();
        assert!((v - 0.025).abs() < 1e-15);
        assert!(inclination(&c, "track", "rail_inclination", &RawQuantity::Text("1:0".into())).is_err());
    }

    #[test]
    fn poisson_ratio_out_of_range_is_rejected() {
        let c = case("[materials.wheel]\nyoungs_modulus = \"210 GPa\"\npoisson_ratio = 0.7\n");
        let e = c.materials().unwrap_err().to_string();
        assert!(e.contains("wheel.poisson_ratio"), "{e}");
    }
}
