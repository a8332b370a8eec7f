//! A CSV table: a header and rows of cells, numbers written so that they read back exactly.

/// One table.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CsvTable {
    header: Vec<&'static str>,
    rows: Vec<Vec<String>>,
}

/// A number's cell: the shortest text that reads back as the same f64 (exponent form for the very
/// small and large: `1e-300`); empty if not finite.
pub fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        String::new()
    }
}

/// An optional number's cell (empty where there is none).
pub fn opt(x: Option<f64>) -> String {
    x.map_or_else(String::new, num)
}

impl CsvTable {
    /// An empty table with these columns.
    pub fn new(header: &[&'static str]) -> Self {
        CsvTable {
            header: header.to_vec(),
            rows: Vec::new(),
        }
    }

    /// Adds a row (cells beyond the header are dropped, missing ones left empty).
    pub fn push(&mut self, mut cells: Vec<String>) {
        cells.resize(self.header.len(), String::new());
        self.rows.push(cells);
    }

    /// Rows below the header.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// True without rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The text: the header line, then one line per row (cells hold no commas: names and numbers).
    pub fn to_csv(&self) -> String {
        let mut out = self.header.join(",");
        out.push('\n');
        for r in &self.rows {
            out.push_str(&r.join(","));
            out.push('\n');
        }
        out
    }
}
