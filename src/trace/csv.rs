//! The trace CSV: one row per interpolation cycle.
//!
//! Columns: `t_s`, the joints in degrees (mm for prismatic axes), the TCP position in mm and
//! orientation quaternion `[q1, q2, q3, q4]` (q1 scalar, q1 ≥ 0) in the world frame, and the TCP
//! speed in mm/s. Numbers are printed with fixed decimals (1 µs, 1e-6°, 1e-6 mm, 1e-9, 1e-6 mm/s),
//! well below every golden tolerance.

use std::fmt::Write as _;
use std::io::{self, Write};

use crate::kinematics::JointKind;
use crate::motion::MotionSample;

/// The header line (without the newline) for `dof` axes.
pub fn trace_header(dof: usize) -> String {
    let mut h = String::from("t_s");
    for j in 1..=dof {
        let _ = write!(h, ",j{j}_deg");
    }
    h.push_str(",x_mm,y_mm,z_mm,q1,q2,q3,q4,tcp_speed_mm_s");
    h
}

/// Streams samples as CSV rows to `W`.
#[derive(Debug)]
pub struct CsvTrace<W: Write> {
    out: W,
    kinds: Vec<JointKind>,
    line: String,
}

impl<W: Write> CsvTrace<W> {
    /// Writes the header; `kinds` gives the unit of each joint column.
    pub fn new(mut out: W, kinds: Vec<JointKind>) -> io::Result<CsvTrace<W>> {
        writeln!(out, "{}", trace_header(kinds.len()))?;
        Ok(CsvTrace {
            out,
            kinds,
            line: String::with_capacity(256),
        })
    }

    /// Appends one row.
    pub fn write(&mut self, s: &MotionSample) -> io::Result<()> {
        let l = &mut self.line;
        l.clear();
        let _ = write!(l, "{:.6}", s.t_s);
        for (v, kind) in s.q.iter().zip(&self.kinds) {
            let shown = match kind {
                JointKind::Revolute => v.to_degrees(),
                JointKind::Prismatic => v * 1e3,
            };
            let _ = write!(l, ",{:.6}", clean(shown));
        }
        let p = s.tcp.position_mm();
        let q = s.tcp.quat_wxyz();
        let _ = writeln!(
            l,
            ",{:.6},{:.6},{:.6},{:.9},{:.9},{:.9},{:.9},{:.6}",
            clean(p[0]),
            clean(p[1]),
            clean(p[2]),
            clean(q[0]),
            clean(q[1]),
            clean(q[2]),
            clean(q[3]),
            clean(s.tcp_speed_m_s * 1e3)
        );
        self.out.write_all(l.as_bytes())
    }

    /// The writer back.
    pub fn into_inner(self) -> W {
        self.out
    }
}

/// Prints `-0` as `0` so equal traces are equal text.
fn clean(v: f64) -> f64 {
    if v == 0.0 { 0.0 } else { v }
}
