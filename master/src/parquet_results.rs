//! `results.parquet`: the recorded signals as Parquet, one required float64
//! column per signal (`time` first, then `component.variable`), in row groups
//! of [`row_group`] rows written as they fill; the footer, which makes the
//! file readable, is written when the recording ends (a failed run's too).
//!
//! Only `time` carries statistics (min and max per page and per row group),
//! which is what a reader needs to skip to a time range. Every
//! other column has none: computing them cost two thirds of the writer's
//! work, and each signal's RMS and largest magnitude are in summary.json.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;
use std::sync::Arc;

use parquet::basic::{Repetition, Type as PhysicalType};
use parquet::column::reader::ColumnReader;
use parquet::column::writer::ColumnWriter;
use parquet::file::properties::{EnabledStatistics, WriterProperties};
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::{ColumnPath, Type};

/// Values buffered per row group (8 MiB).
const ROW_GROUP_VALUES: usize = 1 << 20;

/// Rows per row group for `width` columns: 4,096 at most, so that the last
/// group, encoded after the last step, keeps the run's tail short; fewer for
/// wide files, so that a group holds at most `ROW_GROUP_VALUES` values
/// (but never under 1,024 rows).
pub fn row_group(width: usize) -> usize {
    (ROW_GROUP_VALUES / width.max(1)).clamp(1024, 4096)
}

/// Writes rows of `1 + names` values into a Parquet file. Rows are turned
/// into the row group's columns as they come, a tile of rows at a time (one
/// copy of each value): pushing each value onto its own column's vector
/// touched a cache line per value, which bounded runs recording ~1,500
/// signals, and copying the rows first cost a second pass.
pub struct ParquetSink {
    writer: Option<SerializedFileWriter<BufWriter<File>>>,
    /// Values per row.
    width: usize,
    /// Rows per row group.
    group_rows: usize,
    /// The group's columns, `group_rows` values each, one after the other.
    columns: Vec<f64>,
    /// Rows of the group filled so far.
    filled: usize,
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

impl ParquetSink {
    /// Starts the file with the schema `time, names…`.
    pub fn create(file: File, names: &[String]) -> Result<ParquetSink, String> {
        let fields = std::iter::once("time")
            .chain(names.iter().map(String::as_str))
            .map(|n| {
                Type::primitive_type_builder(n, PhysicalType::DOUBLE)
                    .with_repetition(Repetition::REQUIRED)
                    .build()
                    .map(Arc::new)
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(err)?;
        let schema = Type::group_type_builder("results")
            .with_fields(fields)
            .build()
            .map_err(err)?;
        let props = WriterProperties::builder()
            .set_dictionary_enabled(false)
            .set_statistics_enabled(EnabledStatistics::None)
            .set_column_statistics_enabled(ColumnPath::from("time"), EnabledStatistics::Page)
            .set_created_by("armc (armc-fmi)".into())
            .build();
        let writer =
            SerializedFileWriter::new(BufWriter::new(file), Arc::new(schema), Arc::new(props))
                .map_err(err)?;
        let width = names.len() + 1;
        Ok(ParquetSink {
            writer: Some(writer),
            width,
            group_rows: row_group(width),
            columns: vec![0.0; row_group(width) * width],
            filled: 0,
        })
    }

    /// Appends one row (time first); writes a row group when one is full.
    pub fn push_row(&mut self, row: &[f64]) -> Result<(), String> {
        if row.len() != self.width {
            return Err(format!(
                "a row of {} values for {} Parquet columns",
                row.len(),
                self.width
            ));
        }
        self.push_rows(row)
    }

    /// Appends whole rows (time first in each) to the group's columns;
    /// writes each row group as it fills.
    pub fn push_rows(&mut self, rows: &[f64]) -> Result<(), String> {
        if self.writer.is_none() {
            return Err("the Parquet file is already finished".into());
        }
        if !rows.len().is_multiple_of(self.width) {
            return Err(format!(
                "{} values are not whole rows of {} Parquet columns",
                rows.len(),
                self.width
            ));
        }
        let mut rest = rows;
        while !rest.is_empty() {
            let take = (self.group_rows - self.filled).min(rest.len() / self.width);
            let (now, later) = rest.split_at(take * self.width);
            transpose_into(
                now,
                self.width,
                &mut self.columns,
                self.group_rows,
                self.filled,
            );
            self.filled += take;
            rest = later;
            if self.filled == self.group_rows {
                self.write_group()?;
            }
        }
        Ok(())
    }

    fn write_group(&mut self) -> Result<(), String> {
        let Some(w) = self.writer.as_mut() else {
            return Ok(());
        };
        if self.filled == 0 {
            return Ok(());
        }
        let (rows, stride) = (self.filled, self.group_rows);
        let mut group = w.next_row_group().map_err(err)?;
        let mut c = 0;
        while let Some(mut col) = group.next_column().map_err(err)? {
            let Some(values) = self.columns.get(c * stride..c * stride + rows) else {
                return Err("more Parquet columns than signals".into());
            };
            match col.untyped() {
                ColumnWriter::DoubleColumnWriter(cw) => {
                    cw.write_batch(values, None, None).map_err(err)?;
                }
                _ => return Err("a Parquet column that is not float64".into()),
            }
            col.close().map_err(err)?;
            c += 1;
        }
        group.close().map_err(err)?;
        self.filled = 0;
        Ok(())
    }

    /// Writes the rows left and the footer; no row may follow.
    pub fn finish(&mut self) -> Result<(), String> {
        self.write_group()?;
        match self.writer.take() {
            // Writes the footer and flushes the file.
            Some(w) => w.close().map(drop).map_err(err),
            None => Ok(()),
        }
    }
}

/// Rows transposed per tile: a tile of a narrow file stays in the first-level
/// cache while its columns are written out.
const TILE_ROWS: usize = 64;

/// `rows` (row-major, `width` values each) into `columns` (column-major,
/// column c from `c * stride`), as rows `at..` of each column; a tile of rows
/// at a time, so that each value is read and written once.
fn transpose_into(rows: &[f64], width: usize, columns: &mut [f64], stride: usize, at: usize) {
    let n = rows.len() / width.max(1);
    for r0 in (0..n).step_by(TILE_ROWS) {
        let r1 = (r0 + TILE_ROWS).min(n);
        for (c, column) in columns.chunks_exact_mut(stride).take(width).enumerate() {
            for (r, out) in (r0..r1).zip(&mut column[at + r0..at + r1]) {
                *out = rows[r * width + c];
            }
        }
    }
}

/// The column names and every column of a results Parquet file.
pub fn read_all(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>), String> {
    let file = File::open(path).map_err(err)?;
    let reader = SerializedFileReader::new(file).map_err(err)?;
    let schema = reader.metadata().file_metadata().schema_descr_ptr();
    let names: Vec<String> = schema
        .columns()
        .iter()
        .map(|c| c.name().to_owned())
        .collect();
    let mut columns = vec![Vec::new(); names.len()];
    for g in 0..reader.num_row_groups() {
        let group = reader.get_row_group(g).map_err(err)?;
        let rows = group.metadata().num_rows() as usize;
        for (i, column) in columns.iter_mut().enumerate() {
            match group.get_column_reader(i).map_err(err)? {
                ColumnReader::DoubleColumnReader(mut c) => {
                    let mut values = Vec::with_capacity(rows);
                    while values.len() < rows {
                        let (records, _, _) = c
                            .read_records(rows - values.len(), None, None, &mut values)
                            .map_err(err)?;
                        if records == 0 {
                            return Err(format!(
                                "row group {g}, column {}: {} of {rows} rows",
                                names[i],
                                values.len()
                            ));
                        }
                    }
                    column.extend(values);
                }
                _ => return Err(format!("column {} is not float64", names[i])),
            }
        }
    }
    Ok((names, columns))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transposing_puts_value_r_c_at_c_r() {
        // Into columns of `stride` rows, from row `at`; the rest untouched.
        for (n, width, stride, at) in [
            (0, 3, 4, 1),
            (1, 1, 1, 0),
            (63, 2, 70, 7),
            (64, 5, 64, 0),
            (65, 5, 100, 35),
            (200, 17, 300, 99),
        ] {
            let rows: Vec<f64> = (0..n * width).map(|i| i as f64).collect();
            let mut cols = vec![-1.0; stride * width];
            transpose_into(&rows, width, &mut cols, stride, at);
            for c in 0..width {
                for k in 0..stride {
                    let want = if (at..at + n).contains(&k) {
                        rows[(k - at) * width + c]
                    } else {
                        -1.0
                    };
                    assert_eq!(
                        cols[c * stride + k],
                        want,
                        "{n} x {width}: row {k}, column {c}"
                    );
                }
            }
        }
    }

    #[test]
    fn rows_read_back_bit_for_bit_across_row_groups() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.parquet");
        let names = vec!["a.y".to_string(), "b.x".to_string()];
        let mut s = ParquetSink::create(File::create(&p).unwrap(), &names).unwrap();
        let group = row_group(3);
        let n = group * 2 + 17;
        let row = |k: usize| {
            let t = k as f64 * 0.5e-3;
            [t, (t * 7.0).sin(), -1.0 / (k as f64 + 1.0)]
        };
        for k in 0..n {
            s.push_row(&row(k)).unwrap();
        }
        s.finish().unwrap();
        assert!(s.push_row(&row(0)).is_err());
        let (h, cols) = read_all(&p).unwrap();
        assert_eq!(h, ["time", "a.y", "b.x"]);
        for k in [0, 1, group - 1, group, n - 1] {
            for (c, v) in cols.iter().zip(row(k)) {
                assert_eq!(c[k].to_bits(), v.to_bits(), "row {k}");
            }
        }
        assert!(cols.iter().all(|c| c.len() == n));
    }

    #[test]
    fn wide_rows_become_their_columns() {
        // 300 signals: row groups of 2^20 / 301 = 3,483 rows; two and a bit.
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("w.parquet");
        let names: Vec<String> = (0..300).map(|i| format!("c.x{i}")).collect();
        let mut s = ParquetSink::create(File::create(&p).unwrap(), &names).unwrap();
        let group = row_group(301);
        assert_eq!(group, (1 << 20) / 301);
        let n = 2 * group + 5;
        let value = |k: usize, c: usize| (k * 1000 + c) as f64 + 0.25;
        for k in 0..n {
            let row: Vec<f64> = (0..301).map(|c| value(k, c)).collect();
            s.push_row(&row).unwrap();
        }
        assert!(
            s.push_row(&[0.0; 3])
                .unwrap_err()
                .contains("3 values for 301")
        );
        s.finish().unwrap();
        let (h, cols) = read_all(&p).unwrap();
        assert_eq!(h.len(), 301);
        assert_eq!(h[300], "c.x299");
        for (c, col) in cols.iter().enumerate() {
            assert_eq!(col.len(), n);
            for k in [0, group - 1, group, n - 1] {
                assert_eq!(
                    col[k].to_bits(),
                    value(k, c).to_bits(),
                    "row {k} column {c}"
                );
            }
        }
    }

    #[test]
    fn bulk_rows_split_at_row_groups_and_only_time_has_statistics() {
        use parquet::file::statistics::Statistics;
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("b.parquet");
        let names = vec!["a.y".to_string()];
        let mut s = ParquetSink::create(File::create(&p).unwrap(), &names).unwrap();
        let group = row_group(2);
        // 2.5 row groups in three batches that straddle the group boundaries.
        let n = group * 5 / 2;
        let rows: Vec<f64> = (0..n)
            .flat_map(|k| [k as f64 * 0.5e-3, -(k as f64)])
            .collect();
        let cut = [0, 2 * (group - 7), 2 * (2 * group + 3), 2 * n];
        for w in cut.windows(2) {
            s.push_rows(&rows[w[0]..w[1]]).unwrap();
        }
        assert!(
            s.push_rows(&rows[..3])
                .unwrap_err()
                .contains("not whole rows")
        );
        s.finish().unwrap();
        let (_, cols) = read_all(&p).unwrap();
        for (k, (t, y)) in cols[0].iter().zip(&cols[1]).enumerate() {
            assert_eq!(
                (t.to_bits(), y.to_bits()),
                (rows[2 * k].to_bits(), rows[2 * k + 1].to_bits())
            );
        }
        assert_eq!(cols[0].len(), n);
        // Row groups of `group` rows; time's min and max are its first and
        // last time in each; the signal column has no statistics.
        let reader = SerializedFileReader::new(File::open(&p).unwrap()).unwrap();
        let meta = reader.metadata();
        assert_eq!(meta.num_row_groups(), 3);
        for g in 0..3 {
            let rg = meta.row_group(g);
            let first = g * group;
            let last = (first + group).min(n) - 1;
            match rg.column(0).statistics() {
                Some(Statistics::Double(st)) => assert_eq!(
                    (st.min_opt().copied(), st.max_opt().copied()),
                    (Some(rows[2 * first]), Some(rows[2 * last])),
                    "row group {g}"
                ),
                other => panic!("time's statistics in row group {g}: {other:?}"),
            }
            assert!(rg.column(1).statistics().is_none(), "row group {g}");
        }
    }
}
