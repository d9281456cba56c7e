//! Reading traces back and comparing them with per-column tolerances.

use std::fmt;

/// A trace read from CSV: the header and the rows of numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

/// Why a trace could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TraceError {
    #[error("the trace is empty (no header)")]
    Empty,
    #[error("line {line}: {message}")]
    Row { line: usize, message: String },
}

/// Parses trace CSV text.
pub fn parse_trace(text: &str) -> Result<Trace, TraceError> {
    let mut lines = text.lines();
    let header = lines.next().ok_or(TraceError::Empty)?;
    let columns: Vec<String> = header.split(',').map(|c| c.trim().to_string()).collect();
    let mut rows = Vec::new();
    for (i, line) in lines.enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let row: Result<Vec<f64>, _> = line.split(',').map(|v| v.trim().parse::<f64>()).collect();
        let row = row.map_err(|e| TraceError::Row {
            line: i + 2,
            message: e.to_string(),
        })?;
        if row.len() != columns.len() {
            return Err(TraceError::Row {
                line: i + 2,
                message: format!(
                    "{} values, the header has {} columns",
                    row.len(),
                    columns.len()
                ),
            });
        }
        rows.push(row);
    }
    Ok(Trace { columns, rows })
}

/// The tolerance of a column by its name: time exact to the printed µs, joints 1e-4°, positions
/// 1e-3 mm, quaternions 1e-6 (sign-insensitive), speed 0.05 mm/s.
pub fn tolerance(column: &str) -> f64 {
    match column {
        "t_s" => 1e-6,
        "x_mm" | "y_mm" | "z_mm" => 1e-3,
        "q1" | "q2" | "q3" | "q4" => 1e-6,
        "tcp_speed_mm_s" => 0.05,
        _ => 1e-4,
    }
}

/// One difference between two traces.
#[derive(Debug, Clone, PartialEq)]
pub enum Mismatch {
    Columns {
        expected: Vec<String>,
        actual: Vec<String>,
    },
    RowCount {
        expected: usize,
        actual: usize,
    },
    Value {
        row: usize,
        column: String,
        expected: f64,
        actual: f64,
        tolerance: f64,
    },
}

impl fmt::Display for Mismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Mismatch::Columns { expected, actual } => {
                write!(f, "columns differ: expected {expected:?}, got {actual:?}")
            }
            Mismatch::RowCount { expected, actual } => write!(
                f,
                "{actual} rows, expected {expected} (the cycle time changed)"
            ),
            Mismatch::Value {
                row,
                column,
                expected,
                actual,
                tolerance,
            } => write!(
                f,
                "row {row} column {column}: {actual} differs from {expected} by {:.3e} (tolerance {tolerance:.1e})",
                (actual - expected).abs()
            ),
        }
    }
}

/// Compares `actual` with `expected`; returns at most `limit` mismatches (the first ones).
pub fn compare(expected: &Trace, actual: &Trace, limit: usize) -> Vec<Mismatch> {
    let mut out = Vec::new();
    if expected.columns != actual.columns {
        out.push(Mismatch::Columns {
            expected: expected.columns.clone(),
            actual: actual.columns.clone(),
        });
        return out;
    }
    if expected.rows.len() != actual.rows.len() {
        out.push(Mismatch::RowCount {
            expected: expected.rows.len(),
            actual: actual.rows.len(),
        });
    }
    let q_cols: Vec<usize> = ["q1", "q2", "q3", "q4"]
        .iter()
        .filter_map(|n| expected.columns.iter().position(|c| c == n))
        .collect();
    for (r, (e, a)) in expected.rows.iter().zip(&actual.rows).enumerate() {
        // Quaternions q and −q are the same rotation: compare with the sign that matches best.
        let dot: f64 = q_cols.iter().map(|&c| e[c] * a[c]).sum();
        let sign = if dot < 0.0 { -1.0 } else { 1.0 };
        for (c, name) in expected.columns.iter().enumerate() {
            let actual_v = if q_cols.contains(&c) {
                sign * a[c]
            } else {
                a[c]
            };
            let tol = tolerance(name);
            if (actual_v - e[c]).abs() > tol || actual_v.is_nan() != e[c].is_nan() {
                out.push(Mismatch::Value {
                    row: r + 2,
                    column: name.clone(),
                    expected: e[c],
                    actual: actual_v,
                    tolerance: tol,
                });
                if out.len() >= limit {
                    return out;
                }
            }
        }
    }
    out
}
