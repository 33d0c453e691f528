//! Dataframes out of the API and the command line (feature `parquet`): Parquet files of a time
//! series (one DOUBLE column per channel), of an operability question's steps, and of flat JSON
//! records (the `/cases` documents, a study's variants: one column per key, its type inferred
//! over all rows), for polars, pandas and the like. Pure functions: bytes in memory, no I/O.
//!
//! Written with the `parquet` crate's low-level column writers rather than its Arrow layer, whose
//! crates would add much to a cold build for two flat tables.

use std::sync::Arc;

use crate::simulation::runner::TimeSeries;
use ::parquet::basic::{Compression, LogicalType, Repetition, Type as PhysicalType};
use ::parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
use ::parquet::errors::ParquetError;
use ::parquet::file::properties::WriterProperties;
use ::parquet::file::writer::SerializedFileWriter;
use ::parquet::schema::types::Type;
use serde_json::Value;

/// The media type of a Parquet file (registered with IANA in 2024).
pub const PARQUET: &str = "application/vnd.apache.parquet";

/// A time series as Parquet: one REQUIRED DOUBLE column per channel, named as the channel, in the
/// series' order (`t_s` first), one row per sample.
pub fn series_parquet(series: &TimeSeries) -> Result<Vec<u8>, ParquetError> {
    let fields = series
        .channels
        .iter()
        .map(|name| field(name, PhysicalType::DOUBLE, None, Repetition::REQUIRED))
        .collect::<Result<Vec<_>, _>>()?;
    let columns: Vec<Column> = series
        .columns
        .iter()
        .map(|c| Column::Double(c.clone(), None))
        .collect();
    write_file(fields, &columns)
}

/// An operability job's per-step results as Parquet, one row per step, condition and heading:
/// `time` (ISO 8601 UTC), `month`, `condition` ("intact" or the group lost), `heading_deg`,
/// `utilisation` (null where the step was skipped or no scale of the load is balanced),
/// `workable` (null where skipped).
pub fn utilisation_parquet(
    series: &crate::capability::site::operability::Series,
    table: &crate::capability::site::operability::UtilisationTable,
    limit: f64,
) -> Result<Vec<u8>, ParquetError> {
    let times = series.times().map_err(ParquetError::General)?;
    let n = table.headings_deg.len();
    let rows = series.weather.len() * n * table.cases.len();
    let (mut time, mut month, mut condition, mut heading) = (
        Vec::with_capacity(rows),
        Vec::with_capacity(rows),
        Vec::with_capacity(rows),
        Vec::with_capacity(rows),
    );
    let (mut utilisation, mut u_levels) = (Vec::with_capacity(rows), Vec::with_capacity(rows));
    let (mut workable, mut w_levels) = (Vec::with_capacity(rows), Vec::with_capacity(rows));
    for (group, values) in &table.cases {
        let name = ByteArray::from(group.as_deref().unwrap_or("intact"));
        for (k, step) in values.chunks(n).enumerate() {
            for (j, &u) in step.iter().enumerate() {
                time.push(ByteArray::from(times[k].as_str()));
                month.push(i64::from(series.months[k]));
                condition.push(name.clone());
                heading.push(table.headings_deg[j]);
                u_levels.push(i16::from(u.is_finite()));
                if u.is_finite() {
                    utilisation.push(u);
                }
                w_levels.push(i16::from(!u.is_nan()));
                if !u.is_nan() {
                    workable.push(u <= limit);
                }
            }
        }
    }
    let text = |name: &str| {
        field(
            name,
            PhysicalType::BYTE_ARRAY,
            Some(LogicalType::String),
            Repetition::REQUIRED,
        )
    };
    let fields = vec![
        text("time")?,
        field("month", PhysicalType::INT64, None, Repetition::REQUIRED)?,
        text("condition")?,
        field(
            "heading_deg",
            PhysicalType::DOUBLE,
            None,
            Repetition::REQUIRED,
        )?,
        field(
            "utilisation",
            PhysicalType::DOUBLE,
            None,
            Repetition::OPTIONAL,
        )?,
        field(
            "workable",
            PhysicalType::BOOLEAN,
            None,
            Repetition::OPTIONAL,
        )?,
    ];
    let columns = [
        Column::Text(time, None),
        Column::Int(month, None),
        Column::Text(condition, None),
        Column::Double(heading, None),
        Column::Double(utilisation, Some(u_levels)),
        Column::Bool(workable, Some(w_levels)),
    ];
    write_file(fields, &columns)
}

/// Flat JSON records as Parquet, one column per key: the first record's keys in its order, then
/// each new key as met. A column's type is inferred over every row: all booleans BOOLEAN, all
/// integers INT64, any other numbers DOUBLE, strings UTF-8 BYTE_ARRAY; arrays, objects and mixed
/// kinds are the JSON text as a string. A key missing or null in some row makes the column
/// OPTIONAL, with nulls there. Records that are not objects are rows without any key.
pub fn records_parquet(records: &[Value]) -> Result<Vec<u8>, ParquetError> {
    let keys = column_keys(records);
    let mut fields = Vec::with_capacity(keys.len());
    let mut columns = Vec::with_capacity(keys.len());
    for key in &keys {
        let cells: Vec<Option<&Value>> = records
            .iter()
            .map(|r| r.get(key.as_str()).filter(|v| !v.is_null()))
            .collect();
        let kind = infer(&cells);
        let repetition = if cells.iter().all(Option::is_some) {
            Repetition::REQUIRED
        } else {
            Repetition::OPTIONAL
        };
        let (physical, logical) = kind.physical();
        fields.push(field(key, physical, logical, repetition)?);
        columns.push(kind.column(&cells, repetition == Repetition::OPTIONAL));
    }
    write_file(fields, &columns)
}

/// Every key of the records: the first record's in its order, then new ones as met.
fn column_keys(records: &[Value]) -> Vec<String> {
    let mut keys: Vec<String> = vec![];
    for record in records {
        if let Value::Object(map) = record {
            for k in map.keys() {
                if !keys.iter().any(|have| have == k) {
                    keys.push(k.clone());
                }
            }
        }
    }
    keys
}

/// A column's type, inferred from its non-null cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Bool,
    Int,
    Double,
    Text,
    /// Arrays, objects, mixed kinds, or no value at all: the JSON text (or the string itself).
    Json,
}

fn kind_of(v: &Value) -> Kind {
    match v {
        Value::Bool(_) => Kind::Bool,
        Value::Number(n) if n.is_i64() => Kind::Int,
        Value::Number(_) => Kind::Double,
        Value::String(_) => Kind::Text,
        _ => Kind::Json,
    }
}

fn infer(cells: &[Option<&Value>]) -> Kind {
    let mut kinds = cells.iter().flatten().map(|v| kind_of(v));
    let Some(first) = kinds.next() else {
        return Kind::Json;
    };
    kinds.fold(first, |acc, k| match (acc, k) {
        (a, b) if a == b => a,
        // integers beside fractions (or above i64) are all doubles
        (Kind::Int | Kind::Double, Kind::Int | Kind::Double) => Kind::Double,
        _ => Kind::Json,
    })
}

impl Kind {
    fn physical(self) -> (PhysicalType, Option<LogicalType>) {
        match self {
            Kind::Bool => (PhysicalType::BOOLEAN, None),
            Kind::Int => (PhysicalType::INT64, None),
            Kind::Double => (PhysicalType::DOUBLE, None),
            Kind::Text | Kind::Json => (PhysicalType::BYTE_ARRAY, Some(LogicalType::String)),
        }
    }

    /// The cells as a column; `optional` adds definition levels (1 present, 0 null).
    fn column(self, cells: &[Option<&Value>], optional: bool) -> Column {
        let levels = optional.then(|| cells.iter().map(|c| i16::from(c.is_some())).collect());
        let present = cells.iter().flatten();
        match self {
            Kind::Bool => Column::Bool(present.filter_map(|v| v.as_bool()).collect(), levels),
            Kind::Int => Column::Int(present.filter_map(|v| v.as_i64()).collect(), levels),
            Kind::Double => Column::Double(present.filter_map(|v| v.as_f64()).collect(), levels),
            Kind::Text | Kind::Json => Column::Text(
                present
                    .map(|v| match v {
                        Value::String(s) => ByteArray::from(s.as_str()),
                        other => ByteArray::from(other.to_string().into_bytes()),
                    })
                    .collect(),
                levels,
            ),
        }
    }
}

/// A column's values (nulls left out) and, for an OPTIONAL column, its definition levels.
enum Column {
    Bool(Vec<bool>, Option<Vec<i16>>),
    Int(Vec<i64>, Option<Vec<i16>>),
    Double(Vec<f64>, Option<Vec<i16>>),
    Text(Vec<ByteArray>, Option<Vec<i16>>),
}

fn field(
    name: &str,
    physical: PhysicalType,
    logical: Option<LogicalType>,
    repetition: Repetition,
) -> Result<Arc<Type>, ParquetError> {
    Ok(Arc::new(
        Type::primitive_type_builder(name, physical)
            .with_repetition(repetition)
            .with_logical_type(logical)
            .build()?,
    ))
}

/// One file of one row group holding the columns, in the order of `fields`.
fn write_file(fields: Vec<Arc<Type>>, columns: &[Column]) -> Result<Vec<u8>, ParquetError> {
    let schema = Type::group_type_builder("schema")
        .with_fields(fields)
        .build()?;
    let properties = WriterProperties::builder()
        .set_compression(Compression::SNAPPY)
        .set_created_by(format!("dpcap {}", env!("CARGO_PKG_VERSION")))
        .build();
    let mut writer = SerializedFileWriter::new(vec![], Arc::new(schema), Arc::new(properties))?;
    let mut group = writer.next_row_group()?;
    let mut columns = columns.iter();
    while let Some(mut out) = group.next_column()? {
        let column = columns
            .next()
            .ok_or_else(|| ParquetError::General("fewer columns than fields".into()))?;
        match column {
            Column::Bool(v, l) => out.typed::<BoolType>().write_batch(v, l.as_deref(), None),
            Column::Int(v, l) => out.typed::<Int64Type>().write_batch(v, l.as_deref(), None),
            Column::Double(v, l) => out.typed::<DoubleType>().write_batch(v, l.as_deref(), None),
            Column::Text(v, l) => out
                .typed::<ByteArrayType>()
                .write_batch(v, l.as_deref(), None),
        }?;
        out.close()?;
    }
    group.close()?;
    writer.into_inner()
}

#[cfg(test)]
mod tests {
    use super::*;
    use ::parquet::file::reader::{FileReader, SerializedFileReader};
    use ::parquet::record::Field;
    use serde_json::json;

    /// A row as (column name, value) pairs.
    type Row = Vec<(String, Field)>;

    /// (column names, rows, the schema as text) of a file.
    fn read(bytes: Vec<u8>) -> (Vec<String>, Vec<Row>, String) {
        let mut file = tempfile::tempfile().expect("a temporary file");
        std::io::Write::write_all(&mut file, &bytes).expect("written");
        let reader = SerializedFileReader::new(file).expect("a parquet file");
        let schema = reader.metadata().file_metadata().schema_descr();
        let names = schema.columns().iter().map(|c| c.name().to_string());
        let described = format!("{:?}", schema.root_schema());
        let rows = reader
            .get_row_iter(None)
            .expect("rows")
            .map(|r| r.expect("a row").into_columns())
            .collect();
        (names.collect(), rows, described)
    }

    #[test]
    fn a_series_is_one_double_column_per_channel_in_order() {
        let series = TimeSeries {
            channels: vec!["t_s".into(), "x_m".into(), "thrusters[1].thrust_n".into()],
            columns: vec![vec![0.0, 1.0], vec![0.5, -0.25], vec![10.0, 20.0]],
        };
        let (names, rows, schema) = read(series_parquet(&series).expect("encodes"));
        assert_eq!(names, ["t_s", "x_m", "thrusters[1].thrust_n"]);
        assert!(schema.contains("REQUIRED"), "{schema}");
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[1][1], ("x_m".into(), Field::Double(-0.25)));
        assert_eq!(rows[1][2].1, Field::Double(20.0));
    }

    #[test]
    fn record_columns_take_the_type_of_all_their_rows() {
        let records = [
            json!({"case": 0, "passed": true, "speed_kn": 6.0, "worker": "w1", "n": 1, "stats": {"a": 1}}),
            json!({"case": 1, "passed": false, "speed_kn": 7.5, "worker": null, "n": 2.5, "extra": "x"}),
        ];
        let (names, rows, schema) = read(records_parquet(&records).expect("encodes"));
        // serde_json's map is ordered by key; a key first met in a later row comes last
        assert_eq!(
            names,
            [
                "case", "n", "passed", "speed_kn", "stats", "worker", "extra"
            ]
        );
        let row0: Vec<&Field> = rows[0].iter().map(|c| &c.1).collect();
        assert_eq!(row0[0], &Field::Long(0));
        assert_eq!(row0[1], &Field::Double(1.0));
        assert_eq!(row0[2], &Field::Bool(true));
        assert_eq!(row0[4], &Field::Str(r#"{"a":1}"#.into()));
        assert_eq!(row0[6], &Field::Null);
        assert_eq!(rows[1][4].1, Field::Null);
        assert_eq!(rows[1][5].1, Field::Null);
        assert_eq!(rows[1][6].1, Field::Str("x".into()));
        assert!(schema.contains(r#"name: "case""#), "{schema}");
    }

    #[test]
    fn inference_and_repetition() {
        let a = json!(1);
        let b = json!(2.5);
        let s = json!("s");
        assert_eq!(infer(&[Some(&a), None]), Kind::Int);
        assert_eq!(infer(&[Some(&a), Some(&b)]), Kind::Double);
        assert_eq!(infer(&[Some(&a), Some(&s)]), Kind::Json);
        assert_eq!(infer(&[None, None]), Kind::Json);
        let records = [json!({"k": 1}), json!({"j": 2})];
        let bytes = records_parquet(&records).expect("encodes");
        let (_, _, schema) = read(bytes);
        assert!(!schema.contains("REQUIRED"), "{schema}");
    }

    #[test]
    fn no_records_is_a_file_without_rows() {
        let (names, rows, _) = read(records_parquet(&[]).expect("encodes"));
        assert!(names.is_empty());
        assert!(rows.is_empty());
    }
}
