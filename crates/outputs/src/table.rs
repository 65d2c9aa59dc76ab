//! The one CSV writer of every table the commands write: a header of unique
//! column names, then rows written as they are computed (nothing held but
//! the line being written), each cell a number, a count, a text or empty.
//!
//! Numbers are written in their shortest form that reads back to the same
//! `f64` ([`crate::number::num`]: `0.1`, `-3.0000000000000004`, `1e-300`),
//! so that a table holds exactly the values computed, and no more digits.
//!
//! Tables of a run are files of its `OutputSet` (`OutputSet::table`, in
//! the `files` module above this one), so they appear
//! whole at the commit or not at all. The column names follow one
//! convention, written in `docs/columns.md`.

use crate::OutputError;
use std::fmt::Write as _;
use std::io::Write;
use std::path::PathBuf;

/// One cell of a row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cell<'a> {
    /// A number, in its shortest exact form ([`crate::number::num`]).
    Number(f64),
    /// A count or an index, in decimal digits.
    Count(u64),
    /// A text, always in double quotes (inner quotes doubled, line breaks
    /// as spaces), so that a reader never takes it for a number.
    Text(&'a str),
    /// No value: an empty cell.
    Empty,
}

/// Characters that make a column name need quotes.
const QUOTED: [char; 4] = [',', '"', '\n', '\r'];

/// The header line (with its line break) of columns `names`; refuses an
/// empty or a repeated name (the message names it). A name holding a
/// comma, a quote or a line break is quoted.
pub fn header_line(names: &[String]) -> Result<String, String> {
    let mut seen = std::collections::HashSet::new();
    let mut line = String::new();
    for (k, name) in names.iter().enumerate() {
        if name.is_empty() {
            return Err(format!("column {} has an empty name", k + 1));
        }
        if !seen.insert(name.as_str()) {
            return Err(format!("the column `{name}` appears twice"));
        }
        if k > 0 {
            line.push(',');
        }
        if name.contains(QUOTED) {
            let _ = write!(line, "\"{}\"", name.replace('"', "\"\""));
        } else {
            line.push_str(name);
        }
    }
    line.push('\n');
    Ok(line)
}

/// Appends the line of `cells` (with its line break) to `line`.
pub fn push_line<'a>(line: &mut String, cells: impl IntoIterator<Item = Cell<'a>>) {
    for (k, c) in cells.into_iter().enumerate() {
        if k > 0 {
            line.push(',');
        }
        match c {
            Cell::Number(v) => crate::number::push_num(line, v),
            Cell::Count(n) => {
                let _ = write!(line, "{n}");
            }
            Cell::Text(t) => {
                line.push('"');
                for ch in t.chars() {
                    match ch {
                        '"' => line.push_str("\"\""),
                        '\n' | '\r' => line.push(' '),
                        c => line.push(c),
                    }
                }
                line.push('"');
            }
            Cell::Empty => {}
        }
    }
    line.push('\n');
}

/// A CSV table written row by row into `W` (a file of an output set, or a
/// buffer): the header once, then one line per row.
#[derive(Debug)]
pub struct CsvWriter<W: Write> {
    out: W,
    path: PathBuf,
    names: Vec<String>,
    line: String,
    finite_only: bool,
    rows: usize,
}

impl<W: Write> CsvWriter<W> {
    /// Writes the header of columns `names` (unique, non-empty); `path`
    /// names the file in errors.
    pub fn new(
        mut out: W,
        path: impl Into<PathBuf>,
        names: Vec<String>,
    ) -> Result<Self, OutputError> {
        let path = path.into();
        let header = header_line(&names).map_err(|m| OutputError::table(&path, m))?;
        out.write_all(header.as_bytes())
            .map_err(|e| OutputError::io(&path, e))?;
        Ok(CsvWriter {
            out,
            path,
            names,
            line: String::new(),
            finite_only: false,
            rows: 0,
        })
    }

    /// The same writer refusing non-finite numbers (naming the column and
    /// the row), for tables whose every value must be a result.
    pub fn finite_only(mut self) -> Self {
        self.finite_only = true;
        self
    }

    /// The column names.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The number of rows written.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Writes one row of numbers, one per column; `at` names the row in
    /// errors (`phi = 90 deg`).
    pub fn row(
        &mut self,
        values: impl IntoIterator<Item = f64>,
        at: impl Fn() -> String,
    ) -> Result<(), OutputError> {
        self.cells(values.into_iter().map(Cell::Number), at)
    }

    /// Writes one row of numbers in which a value may be absent (`None`:
    /// an empty cell).
    pub fn row_with_gaps(
        &mut self,
        values: impl IntoIterator<Item = Option<f64>>,
        at: impl Fn() -> String,
    ) -> Result<(), OutputError> {
        self.cells(
            values
                .into_iter()
                .map(|v| v.map_or(Cell::Empty, Cell::Number)),
            at,
        )
    }

    /// Writes one row of cells, one per column.
    pub fn cells<'a>(
        &mut self,
        cells: impl IntoIterator<Item = Cell<'a>>,
        at: impl Fn() -> String,
    ) -> Result<(), OutputError> {
        self.line.clear();
        let mut count = 0;
        let mut bad = None;
        let finite_only = self.finite_only;
        let checked = cells.into_iter().inspect(|c| {
            if let Cell::Number(v) = c {
                if finite_only && !v.is_finite() && bad.is_none() {
                    bad = Some((count, *v));
                }
            }
            count += 1;
        });
        push_line(&mut self.line, checked);
        if let Some((k, v)) = bad {
            let column = self.names.get(k).map_or("?", String::as_str);
            return Err(OutputError::table(
                &self.path,
                format!(
                    "non-finite value {} in column `{column}` at {}",
                    crate::number::num(v),
                    at()
                ),
            ));
        }
        if count != self.names.len() {
            return Err(OutputError::table(
                &self.path,
                format!(
                    "{count} values for {} columns at {}",
                    self.names.len(),
                    at()
                ),
            ));
        }
        self.out
            .write_all(self.line.as_bytes())
            .map_err(|e| OutputError::io(&self.path, e))?;
        self.rows += 1;
        Ok(())
    }

    /// The underlying writer, flushed.
    pub fn finish(mut self) -> Result<W, OutputError> {
        self.out
            .flush()
            .map_err(|e| OutputError::io(&self.path, e))?;
        Ok(self.out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(n: &[&str]) -> Vec<String> {
        n.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn a_table_reads_back_to_its_values() {
        let mut t =
            CsvWriter::new(Vec::new(), "t.csv", names(&["time_s", "a.force_world_x_n"])).unwrap();
        let rows = [
            [0.0, 0.1 + 0.2],
            [1e-300, -7.25e22],
            [f64::MIN_POSITIVE, -0.0],
        ];
        for r in rows {
            t.row(r, || "a row".into()).unwrap();
        }
        assert_eq!(t.rows(), 3);
        let text = String::from_utf8(t.finish().unwrap()).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("time_s,a.force_world_x_n"));
        for (r, line) in rows.iter().zip(lines) {
            let back: Vec<f64> = line.split(',').map(|f| f.parse().unwrap()).collect();
            assert_eq!(back.len(), 2);
            for (a, b) in r.iter().zip(&back) {
                assert_eq!(a.to_bits(), b.to_bits(), "{line}");
            }
        }
    }

    #[test]
    fn repeated_or_empty_names_are_refused() {
        let e = CsvWriter::new(Vec::new(), "t.csv", names(&["a_m", "b_m", "a_m"])).unwrap_err();
        assert_eq!(e.to_string(), "t.csv: the column `a_m` appears twice");
        let e = CsvWriter::new(Vec::new(), "t.csv", names(&["a_m", ""])).unwrap_err();
        assert!(e.to_string().contains("column 2 has an empty name"), "{e}");
        assert_eq!(
            header_line(&names(&["a,b", "say \"x\""])).unwrap(),
            "\"a,b\",\"say \"\"x\"\"\"\n"
        );
    }

    #[test]
    fn cells_and_their_errors() {
        let mut t = CsvWriter::new(Vec::new(), "t.csv", names(&["case", "x_m", "y_m", "error"]))
            .unwrap()
            .finite_only();
        t.cells(
            [
                Cell::Count(3),
                Cell::Number(2.5),
                Cell::Empty,
                Cell::Text("a \"b\",\nc"),
            ],
            String::new,
        )
        .unwrap();
        let e = t
            .row([1.0, f64::NAN, 2.0, 3.0], || "phi = 90 deg".into())
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "t.csv: non-finite value NaN in column `x_m` at phi = 90 deg"
        );
        let e = t.row([1.0, 2.0], || "row 3".into()).unwrap_err();
        assert_eq!(e.to_string(), "t.csv: 2 values for 4 columns at row 3");
        let text = String::from_utf8(t.finish().unwrap()).unwrap();
        assert_eq!(text, "case,x_m,y_m,error\n3,2.5,,\"a \"\"b\"\", c\"\n");
    }
}
