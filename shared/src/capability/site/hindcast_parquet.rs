//! Hindcasts in Parquet (as pandas, polars or metocean-api write them): the file's rows become
//! the CSV text the hindcast reader reads ([`super::hindcast::read_csv`]), so both formats are
//! checked by one reader and give the same series. Times may be strings (ISO 8601) or
//! timestamps in milli-, micro- or nanoseconds (UTC); values integers or floats, null where
//! missing. An error names the row (1 = the first row of data) and the column.

use bytes::Bytes;
use parquet::basic::{LogicalType, TimeUnit};
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::Field;

use crate::capability::site::hindcast::{HindcastError, ReadOptions, read_csv};
use crate::capability::site::operability::Series;

/// The first four bytes of every Parquet file.
const MAGIC: &[u8] = b"PAR1";

/// Whether `bytes` are a Parquet file (by its magic number).
pub fn is_parquet(bytes: &[u8]) -> bool {
    bytes.starts_with(MAGIC)
}

/// A timestamp column's unit: nanoseconds come through the record reader as plain integers.
fn nanosecond_columns(reader: &SerializedFileReader<Bytes>) -> Vec<bool> {
    let schema = reader.metadata().file_metadata().schema_descr();
    schema
        .columns()
        .iter()
        .map(|c| {
            matches!(
                c.logical_type_ref(),
                Some(LogicalType::Timestamp(t)) if matches!(t.unit, TimeUnit::NANOS)
            )
        })
        .collect()
}

fn iso(seconds: i64, nanos: i32) -> Result<String, String> {
    jiff::Timestamp::new(seconds, nanos)
        .map(|t| t.to_string())
        .map_err(|e| e.to_string())
}

/// A cell as CSV text: empty where null.
fn cell(field: &Field, nanoseconds: bool) -> Result<String, String> {
    Ok(match field {
        Field::Null => String::new(),
        Field::Str(s) => s.clone(),
        Field::Double(v) => v.to_string(),
        Field::Float(v) => v.to_string(),
        Field::Int(v) => v.to_string(),
        Field::Long(v) if nanoseconds => iso(
            v.div_euclid(1_000_000_000),
            v.rem_euclid(1_000_000_000) as i32,
        )?,
        Field::Long(v) => v.to_string(),
        Field::Short(v) => v.to_string(),
        Field::TimestampMillis(v) => {
            iso(v.div_euclid(1000), (v.rem_euclid(1000) * 1_000_000) as i32)?
        }
        Field::TimestampMicros(v) => iso(
            v.div_euclid(1_000_000),
            (v.rem_euclid(1_000_000) * 1000) as i32,
        )?,
        other => return Err(format!("a {other:?} is neither a time nor a number")),
    })
}

/// The Parquet file's rows as the CSV text of the hindcast reader: a header of the column names,
/// then a line per row.
pub fn parquet_to_csv(bytes: &[u8]) -> Result<Vec<u8>, HindcastError> {
    let reader = SerializedFileReader::new(Bytes::copy_from_slice(bytes))
        .map_err(|e| HindcastError::Format(format!("not a readable Parquet file: {e}")))?;
    let nanos = nanosecond_columns(&reader);
    let names: Vec<String> = reader
        .metadata()
        .file_metadata()
        .schema_descr()
        .columns()
        .iter()
        .map(|c| c.name().to_string())
        .collect();
    let mut out = csv::Writer::from_writer(vec![]);
    let csv_error = |e: csv::Error| HindcastError::Format(e.to_string());
    out.write_record(&names).map_err(csv_error)?;
    let rows = reader
        .get_row_iter(None)
        .map_err(|e| HindcastError::Format(e.to_string()))?;
    for (k, row) in rows.enumerate() {
        let row = row.map_err(|e| HindcastError::Format(format!("row {}: {e}", k + 1)))?;
        let cells = row
            .get_column_iter()
            .zip(&nanos)
            .map(|((name, field), &ns)| {
                cell(field, ns).map_err(|reason| HindcastError::Row {
                    row: k as u64 + 1,
                    column: name.clone(),
                    reason,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        out.write_record(&cells).map_err(csv_error)?;
    }
    out.into_inner()
        .map_err(|e| HindcastError::Format(e.to_string()))
}

/// A hindcast file as the reader takes it: its text (a Parquet file's rows as CSV, converted
/// once) and whether it came from Parquet, so that errors name a Parquet file's row.
pub struct HindcastFile<'a> {
    pub text: std::borrow::Cow<'a, [u8]>,
    pub parquet: bool,
}

impl<'a> HindcastFile<'a> {
    /// A CSV file as it is, a Parquet file converted.
    pub fn of(bytes: &'a [u8]) -> Result<HindcastFile<'a>, HindcastError> {
        let parquet = is_parquet(bytes);
        let text = if parquet {
            std::borrow::Cow::Owned(parquet_to_csv(bytes)?)
        } else {
            std::borrow::Cow::Borrowed(bytes)
        };
        Ok(HindcastFile { text, parquet })
    }

    /// The series: a Parquet file's errors name its row (line 2 of the CSV it becomes is its
    /// row 1).
    pub fn read(&self, options: &ReadOptions) -> Result<Series, HindcastError> {
        read_csv(&self.text, options).map_err(|e| match e {
            HindcastError::Value {
                line,
                column,
                reason,
            } if self.parquet => HindcastError::Row {
                row: line.saturating_sub(1),
                column,
                reason,
            },
            other => other,
        })
    }
}
