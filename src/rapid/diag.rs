//! Diagnostics of the RAPID front end: a stable code, a severity, a span, a message and an optional help line.
//!
//! Code ranges are reserved per stage so that codes stay stable as stages grow:
//! `E00xx`/`W00xx` loading and encoding, `E01xx`/`W01xx` syntax, `E02xx`… `E09xx`/`W02xx`… checker
//! (names, types, signatures). Every code is listed once in its stage's table with a one-line description.

use super::ast::Span;
use super::source::SourceMap;

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    Warning,
    Error,
}

impl Severity {
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Warning => "warning",
            Severity::Error => "error",
        }
    }
}

/// A secondary location that helps explain a diagnostic (for example the first declaration of a duplicate).
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    pub span: Span,
    pub message: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// A stable code such as `E0101`.
    pub code: &'static str,
    pub severity: Severity,
    pub span: Span,
    pub message: String,
    pub help: Option<String>,
    pub labels: Vec<Label>,
}

impl Diagnostic {
    pub fn error(code: &'static str, span: Span, message: impl Into<String>) -> Self {
        Self {
            code,
            severity: Severity::Error,
            span,
            message: message.into(),
            help: None,
            labels: Vec::new(),
        }
    }

    pub fn warning(code: &'static str, span: Span, message: impl Into<String>) -> Self {
        Self {
            code,
            severity: Severity::Warning,
            span,
            message: message.into(),
            help: None,
            labels: Vec::new(),
        }
    }

    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    pub fn with_label(mut self, span: Span, message: impl Into<String>) -> Self {
        self.labels.push(Label {
            span,
            message: message.into(),
        });
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// The file, start and end position of a diagnostic as shown to users (1-based lines and columns).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Located<'a> {
    pub file: String,
    pub line: u32,
    pub col: u32,
    pub end_line: u32,
    pub end_col: u32,
    pub code: &'a str,
    pub severity: &'a str,
    pub message: &'a str,
    pub help: Option<&'a str>,
}

impl Diagnostic {
    /// Resolves the span against the source map.
    pub fn locate<'a>(&'a self, map: &SourceMap) -> Located<'a> {
        let (start, end) = map.line_col(self.span);
        Located {
            file: file_name(map, self.span),
            line: start.line,
            col: start.col,
            end_line: end.line,
            end_col: end.col,
            code: self.code,
            severity: self.severity.as_str(),
            message: &self.message,
            help: self.help.as_deref(),
        }
    }
}

fn file_name(map: &SourceMap, span: Span) -> String {
    map.get(span.file)
        .map_or_else(|| "<unknown>".to_owned(), |f| f.path.display().to_string())
}

/// Renders one diagnostic as text, in the style of a compiler: header, location, the source line
/// with the span underlined, labels and help. No colour and no dependence on the terminal, so the
/// output is the same everywhere and snapshots well.
pub fn render_text(d: &Diagnostic, map: &SourceMap) -> String {
    use std::fmt::Write as _;
    let loc = d.locate(map);
    let mut out = String::new();
    let _ = writeln!(out, "{}[{}]: {}", loc.severity, d.code, d.message);
    let _ = writeln!(out, "  --> {}:{}:{}", loc.file, loc.line, loc.col);
    if let Some(file) = map.get(d.span.file).filter(|f| !f.text.is_empty()) {
        let line_text: String = file
            .line_text(loc.line)
            .chars()
            .map(|c| if c == '\t' { ' ' } else { c })
            .collect();
        let width = loc.line.to_string().len();
        let pad = " ".repeat(width);
        let line_len = line_text.chars().count() as u32;
        // A span that continues on later lines is underlined to the end of its first line.
        let end_col = if loc.end_line > loc.line {
            line_len + 1
        } else {
            loc.end_col
        };
        let carets = end_col.saturating_sub(loc.col).max(1) as usize;
        let _ = writeln!(out, "{pad} |");
        let _ = writeln!(out, "{} | {}", loc.line, line_text.trim_end());
        let _ = writeln!(
            out,
            "{pad} | {}{}",
            " ".repeat(loc.col.saturating_sub(1) as usize),
            "^".repeat(carets)
        );
    }
    for label in &d.labels {
        let (s, _) = map.line_col(label.span);
        let _ = writeln!(
            out,
            "  = note: {} ({}:{}:{})",
            label.message,
            file_name(map, label.span),
            s.line,
            s.col
        );
    }
    if let Some(help) = &d.help {
        let _ = writeln!(out, "  = help: {help}");
    }
    out
}

/// Renders diagnostics as one JSON array (pretty-printed, one object per diagnostic) with the
/// fields file, line, col, end_line, end_col, code, severity, message, help.
pub fn render_json(diags: &[Diagnostic], map: &SourceMap) -> String {
    let located: Vec<Located<'_>> = diags.iter().map(|d| d.locate(map)).collect();
    serde_json::to_string_pretty(&located).unwrap_or_else(|_| "[]".to_owned())
}

/// Sorts diagnostics by file, position and code so that output order is stable.
pub fn sort(diags: &mut [Diagnostic]) {
    diags.sort_by(|a, b| {
        (a.span.file, a.span.start, a.code).cmp(&(b.span.file, b.span.start, b.code))
    });
}
