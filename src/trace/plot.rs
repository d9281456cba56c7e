//! SVG plots: joint curves over time and the TCP path in the XY and XZ planes.

use plotters::prelude::*;

use crate::motion::MotionSample;

/// At most this many points per curve are kept; longer runs are thinned evenly.
const MAX_POINTS: usize = 4000;

/// Thinned samples for plotting: time, joints (degrees or mm) and TCP position (mm).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlotData {
    pub t_s: Vec<f64>,
    pub joints: Vec<Vec<f64>>,
    pub tcp_mm: Vec<[f64; 3]>,
    stride: usize,
    seen: usize,
}

impl PlotData {
    /// Adds a sample (kept if it falls on the current stride).
    pub fn push(&mut self, s: &MotionSample) {
        if self.stride == 0 {
            self.stride = 1;
        }
        self.seen += 1;
        if !(self.seen - 1).is_multiple_of(self.stride) {
            return;
        }
        if self.joints.len() < s.q.len() {
            self.joints.resize(s.q.len(), Vec::new());
        }
        self.t_s.push(s.t_s);
        for (c, v) in self.joints.iter_mut().zip(s.q.iter()) {
            c.push(v.to_degrees());
        }
        self.tcp_mm.push(s.tcp.position_mm());
        if self.t_s.len() >= MAX_POINTS {
            self.thin();
        }
    }

    fn thin(&mut self) {
        let keep = |v: &mut Vec<f64>| {
            let mut i = 0;
            v.retain(|_| {
                i += 1;
                (i - 1usize).is_multiple_of(2)
            });
        };
        keep(&mut self.t_s);
        for c in &mut self.joints {
            keep(c);
        }
        let mut i = 0;
        self.tcp_mm.retain(|_| {
            i += 1;
            (i - 1usize).is_multiple_of(2)
        });
        self.stride *= 2;
    }
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1.0);
    (lo - pad, hi + pad)
}

/// Renders the plot as SVG text.
pub fn render_svg(data: &PlotData, title: &str) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1200, 900)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let root = root
            .titled(title, ("sans-serif", 22))
            .map_err(|e| e.to_string())?;
        let (top, bottom) = root.split_vertically(460);
        let (t_lo, t_hi) = (0.0, data.t_s.last().copied().unwrap_or(1.0).max(1e-3));
        let (j_lo, j_hi) = range(data.joints.iter().flatten().copied());
        let mut chart = ChartBuilder::on(&top)
            .caption("Joint positions", ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(t_lo..t_hi, j_lo..j_hi)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc("joint [deg]")
            .draw()
            .map_err(|e| e.to_string())?;
        for (j, curve) in data.joints.iter().enumerate() {
            let color = Palette99::pick(j).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    data.t_s.iter().copied().zip(curve.iter().copied()),
                    color.stroke_width(2),
                ))
                .map_err(|e| e.to_string())?
                .label(format!("j{}", j + 1))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| e.to_string())?;
        let (left, right) = bottom.split_horizontally(600);
        for (area, (a, b), name) in [
            (left, (0usize, 1usize), ("XY", "y [mm]")),
            (right, (0, 2), ("XZ", "z [mm]")),
        ] {
            let (x_lo, x_hi) = range(data.tcp_mm.iter().map(|p| p[a]));
            let (y_lo, y_hi) = range(data.tcp_mm.iter().map(|p| p[b]));
            let mut c = ChartBuilder::on(&area)
                .caption(format!("TCP path, {} plane", name.0), ("sans-serif", 18))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(x_lo..x_hi, y_lo..y_hi)
                .map_err(|e| e.to_string())?;
            c.configure_mesh()
                .x_desc("x [mm]")
                .y_desc(name.1)
                .draw()
                .map_err(|e| e.to_string())?;
            c.draw_series(LineSeries::new(
                data.tcp_mm.iter().map(|p| (p[a], p[b])),
                BLUE.stroke_width(2),
            ))
            .map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}
