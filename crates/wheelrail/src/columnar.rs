//! Tables of text cells with typed columns, written as CSV and as Parquet
//! (`wheelrail batch`).
//!
//! The cells are the text CSV writes (numbers in their shortest round-trip
//! form, so reading one back gives the same `f64`); the column kinds say
//! what Parquet stores: `DOUBLE`, `INT64`, `BOOLEAN` or UTF-8 `BYTE_ARRAY`,
//! each optional, an empty cell being null. One row group, Snappy
//! compression, `created_by = "wheelrail"`: the same table gives the same
//! bytes, so merged shards equal an unsharded run file for file.

use anyhow::{anyhow, bail, Result};
use parquet::basic::{Compression, LogicalType, Repetition, Type as Physical};
use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;
use std::sync::Arc;
use wheelrail_case::curve::output::ColumnKind;

/// A table: named, typed columns and rows of text cells.
pub struct Table<'a> {
    pub columns: &'a [(String, ColumnKind)],
    pub rows: &'a [Vec<String>],
}

impl Table<'_> {
    /// The table as CSV with a header line.
    pub fn csv(&self) -> Result<String> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(self.columns.iter().map(|c| c.0.as_str()))?;
        for row in self.rows {
            w.write_record(row)?;
        }
        Ok(String::from_utf8(w.into_inner().map_err(|e| anyhow!("{e}"))?)?)
    }

    /// The table as a Parquet file.
    pub fn parquet(&self) -> Result<Vec<u8>> {
        for (i, row) in self.rows.iter().enumerate() {
            if row.len() != self.columns.len() {
                bail!("row {i} has {} cells for {} columns", row.len(), self.columns.len());
            }
        }
        let fields = self
            .columns
            .iter()
            .map(|(name, kind)| {
                let (physical, logical) = match kind {
                    ColumnKind::Float => (Physical::DOUBLE, None),
                    ColumnKind::Int => (Physical::INT64, None),
                    ColumnKind::Bool => (Physical::BOOLEAN, None),
                    ColumnKind::Text => (Physical::BYTE_ARRAY, Some(LogicalType::String)),
                };
                Ok(Arc::new(
                    Type::primitive_type_builder(name, physical)
                        .with_repetition(Repetition::OPTIONAL)
                        .with_logical_type(logical)
                        .build()?,
                ))
            })
            .collect::<Result<Vec<_>>>()?;
        let schema = Arc::new(
            Type::group_type_builder("wheelrail_batch")
                .with_fields(fields)
                .build()?,
        );
        let props = Arc::new(
            WriterProperties::builder()
                .set_compression(Compression::SNAPPY)
                .set_created_by("wheelrail".into())
                .build(),
        );
        let mut writer = SerializedFileWriter::new(Vec::new(), schema, props)?;
        let mut group = writer.next_row_group()?;
        let mut c = 0;
        while let Some(mut column) = group.next_column()? {
            let (name, kind) = &self.columns[c];
            let cells = self.rows.iter().map(|r| r[c].as_str());
            let defined: Vec<i16> = cells.clone().map(|s| i16::from(!s.is_empty())).collect();
            let present = cells.filter(|s| !s.is_empty());
            let bad = |s: &str| anyhow!("column {name}: \"{s}\" is not a {kind:?} cell");
            match kind {
                ColumnKind::Float => {
                    let v = present
                        .map(|s| s.parse::<f64>().map_err(|_| bad(s)))
                        .collect::<Result<Vec<_>>>()?;
                    column.typed::<DoubleType>().write_batch(&v, Some(&defined), None)?;
                }
                ColumnKind::Int => {
                    let v = present
                        .map(|s| s.parse::<i64>().map_err(|_| bad(s)))
                        .collect::<Result<Vec<_>>>()?;
                    column.typed::<Int64Type>().write_batch(&v, Some(&defined), None)?;
                }
                ColumnKind::Bool => {
                    let v = present
                        .map(|s| s.parse::<bool>().map_err(|_| bad(s)))
                        .collect::<Result<Vec<_>>>()?;
                    column.typed::<BoolType>().write_batch(&v, Some(&defined), None)?;
                }
                ColumnKind::Text => {
                    let v: Vec<ByteArray> = present.map(|s| ByteArray::from(s.as_bytes().to_vec())).collect();
                    column.typed::<ByteArrayType>().write_batch(&v, Some(&defined), None)?;
                }
            }
            column.close()?;
            c += 1;
        }
        group.close()?;
        Ok(writer.into_inner()?)
    }
}

/// The rows of a CSV file written by [`Table::csv`] with the given
/// columns: the header must match them.
pub fn read_csv(text: &str, columns: &[(String, ColumnKind)], name: &str) -> Result<Vec<Vec<String>>> {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = r.headers()?.iter().map(str::to_string).collect();
    let expected: Vec<&str> = columns.iter().map(|c| c.0.as_str()).collect();
    if header != expected {
        bail!("{name}: its columns are not those of the study (another study's output, or edited)");
    }
    r.records()
        .enumerate()
        .map(|(i, rec)| {
            let rec = rec.map_err(|e| anyhow!("{name}: line {}: {e}", i + 2))?;
            Ok(rec.iter().map(str::to_string).collect())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use parquet::file::reader::{FileReader, SerializedFileReader};
    use parquet::record::Field;

    /// The Parquet file read back by the parquet crate's own reader holds
    /// every cell: numbers bit for bit (including an infinity and the
    /// shortest forms of 0.1 and 1e-300), nulls for empty cells.
    #[test]
    fn parquet_holds_every_cell_as_its_type() {
        let columns = vec![
            ("job".to_string(), ColumnKind::Int),
            ("x".to_string(), ColumnKind::Float),
            ("ok".to_string(), ColumnKind::Bool),
            ("why".to_string(), ColumnKind::Text),
        ];
        let rows: Vec<Vec<String>> = [
            ["0", "0.1", "true", ""],
            ["1", "", "false", "did not converge: résidu"],
            ["2", "inf", "true", "a"],
            ["3", "1e-300", "", ""],
        ]
        .iter()
        .map(|r| r.iter().map(|s| s.to_string()).collect())
        .collect();
        let t = Table {
            columns: &columns,
            rows: &rows,
        };
        let bytes = t.parquet().unwrap();
        assert_eq!(bytes, t.parquet().unwrap(), "the same table, the same bytes");
        let reader = SerializedFileReader::new(bytes::Bytes::from(bytes)).unwrap();
        assert_eq!(reader.metadata().file_metadata().num_rows(), 4);
        let got: Vec<Vec<Field>> = reader
            .get_row_iter(None)
            .unwrap()
            .map(|r| r.unwrap().get_column_iter().map(|(_, f)| f.clone()).collect())
            .collect();
        assert_eq!(got[0][0], Field::Long(0));
        assert_eq!(got[0][1], Field::Double(0.1));
        assert_eq!(got[0][3], Field::Null);
        assert_eq!(got[1][1], Field::Null);
        assert_eq!(got[1][2], Field::Bool(false));
        assert_eq!(got[1][3], Field::Str("did not converge: résidu".into()));
        assert_eq!(got[2][1], Field::Double(f64::INFINITY));
        assert_eq!(got[3][1], Field::Double(1e-300));
        assert_eq!(got[3][2], Field::Null);
        // and the CSV reads back to the same cells
        assert_eq!(read_csv(&t.csv().unwrap(), &columns, "t.csv").unwrap(), rows);
    }

    #[test]
    fn a_cell_that_is_not_its_type_is_refused() {
        let columns = vec![("x".to_string(), ColumnKind::Float)];
        let rows = vec![vec!["abc".to_string()]];
        let e = Table {
            columns: &columns,
            rows: &rows,
        }
        .parquet()
        .unwrap_err()
        .to_string();
        assert!(e.contains("column x") && e.contains("abc"), "{e}");
    }
}
