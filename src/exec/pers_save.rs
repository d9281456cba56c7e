//! PERS write-back: the text of a module file with the initial values of its PERS declarations
//! replaced by the values the data has when the run ends, as a controller keeps them in its
//! modules (`rapidvc run --save-pers DIR`; the CLI writes the files).
//!
//! Values are written as the controller writes stored PERS values: numbers with at most six
//! significant digits, `E+09` exponents below 1E-4 and from 1E+7 on (`9E+09`, `8.60248E-05`, the
//! forms found in real backups), `dnum` with 15 digits, `TRUE`/`FALSE`, strings with `""` and `\\`
//! and `\hh` for control characters, records and arrays as `[...]` without spaces, an array of two
//! or three dimensions as nested brackets. Everything else in the file stays byte for byte as it
//! was: comments, line ends, the `%%%` header, the letter case and the spacing around `:=`.
//!
//! A declaration without an initial value names an object initialised elsewhere and stays as it
//! is, unless no declaration of the object has one: then the first declaration gets `:=value`, so
//! the state is not lost. Data that has no literal form (never the case for the PERS types the
//! checker accepts) is left as declared.

use super::ir::Program;
use super::value::{self, Value};
use crate::rapid::ast::{self, Span};
use crate::rapid::source::Encoding;

/// One change to a file's text: the byte range `start..end` becomes `text`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PersEdit {
    pub file: ast::FileId,
    pub start: u32,
    pub end: u32,
    pub text: String,
}

/// Why a file's new text cannot be written.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PersSaveError {
    #[error(
        "the new value holds the character U+{code:04X} at byte {offset}, which the file's encoding (Latin-1) cannot hold"
    )]
    NotLatin1 { code: u32, offset: usize },
    #[error(
        "the file is UTF-16; rapidvc writes PERS values back into UTF-8 and Latin-1 files only"
    )]
    Utf16,
    #[error("edit {start}..{end} lies outside the text or splits a character")]
    BadEdit { start: u32, end: u32 },
}

/// The literal of a value as the controller writes it into a PERS declaration, or `None` for
/// values that have no literal (signals, clocks).
pub fn literal(v: &Value) -> Option<String> {
    let mut out = String::new();
    write_literal(v, &mut out).then_some(out)
}

fn write_literal(v: &Value, out: &mut String) -> bool {
    match v {
        Value::Num(x) => out.push_str(&value::format_num(*x)),
        Value::Dnum(x) => out.push_str(&value::format_dnum(*x)),
        Value::Bool(b) => out.push_str(if *b { "TRUE" } else { "FALSE" }),
        Value::Str(s) => write_string(s, out),
        Value::Record(fields) => return write_list(fields, out),
        Value::Array(a) => {
            let dims = &a.dims[..(a.ndims as usize).clamp(1, 3)];
            return write_array(&a.elems, dims, out);
        }
        Value::Signal(_)
        | Value::Clock(_)
        | Value::RawBytes(_)
        | Value::Handle(_)
        | Value::Unit => {
            return false;
        }
    }
    true
}

fn write_list(items: &[Value], out: &mut String) -> bool {
    out.push('[');
    for (i, item) in items.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        if !write_literal(item, out) {
            return false;
        }
    }
    out.push(']');
    true
}

/// Row-major elements as nested brackets, the outermost dimension first.
fn write_array(elems: &[Value], dims: &[u32], out: &mut String) -> bool {
    let [first, inner @ ..] = dims else {
        return false;
    };
    if inner.is_empty() {
        return write_list(elems, out);
    }
    let stride: usize = inner.iter().map(|&d| d as usize).product();
    if stride == 0 || elems.len() != stride * *first as usize {
        return false;
    }
    out.push('[');
    for (i, chunk) in elems.chunks(stride).enumerate() {
        if i > 0 {
            out.push(',');
        }
        if !write_array(chunk, inner, out) {
            return false;
        }
    }
    out.push(']');
    true
}

fn write_string(s: &str, out: &mut String) {
    out.push_str(&crate::rapid::print::string(s));
}

/// The names of the shared PERS objects (neither `TASK` nor `LOCAL`) that some declaration in
/// `modules` initialises; a declaration without a value in another task refers to them.
pub fn initialised_shared<'m>(modules: impl IntoIterator<Item = &'m ast::Module>) -> Vec<String> {
    modules
        .into_iter()
        .flat_map(|m| &m.items)
        .filter_map(|item| match item {
            ast::Item::Data(d)
                if d.storage == ast::Storage::Pers
                    && d.scope == ast::Scope::Global
                    && d.init.is_some() =>
            {
                Some(d.name.name.as_str().to_ascii_lowercase())
            }
            _ => None,
        })
        .collect()
}

/// The edits that write the final PERS values of one task into its modules. `globals` is the
/// task's module data at the end of the run, by slot ([`super::RunReport::globals`]);
/// `shared_initialised` is [`initialised_shared`] over the modules of every task.
pub fn pers_edits(
    modules: &[&ast::Module],
    program: &Program,
    globals: &[Value],
    shared_initialised: &[String],
) -> Vec<PersEdit> {
    let slot_of = |span: Span| {
        program
            .pers_decls
            .iter()
            // Spans compare equal in tree equality; the declaration is found by its bytes.
            .find(|(s, _)| (s.file, s.start, s.end) == (span.file, span.start, span.end))
            .map(|&(_, slot)| slot)
    };
    let decls: Vec<(&ast::DataDecl, u32)> = modules
        .iter()
        .flat_map(|m| &m.items)
        .filter_map(|item| match item {
            ast::Item::Data(d) if d.storage == ast::Storage::Pers => {
                slot_of(d.span).map(|slot| (d, slot))
            }
            _ => None,
        })
        .collect();
    let mut edits = Vec::new();
    let mut given: Vec<u32> = Vec::new();
    for (i, &(d, slot)) in decls.iter().enumerate() {
        let Some(text) = globals.get(slot as usize).and_then(literal) else {
            continue;
        };
        match &d.init {
            Some(init) => edits.push(PersEdit {
                file: init.span.file,
                start: init.span.start,
                end: init.span.end,
                text,
            }),
            None => {
                let initialised = decls.iter().any(|(o, s)| *s == slot && o.init.is_some())
                    || (d.scope == ast::Scope::Global
                        && shared_initialised.contains(&d.name.name.as_str().to_ascii_lowercase()));
                let first = !decls[..i].iter().any(|(_, s)| *s == slot);
                if !initialised && first && !given.contains(&slot) {
                    given.push(slot);
                    // Before the `;` that ends the declaration (the span ends after it).
                    let at = d.span.end.saturating_sub(1);
                    edits.push(PersEdit {
                        file: d.span.file,
                        start: at,
                        end: at,
                        text: format!(":={text}"),
                    });
                }
            }
        }
    }
    edits
}

/// Applies the edits of one file (any order; they must not overlap) to its decoded text and
/// encodes the result as the file was encoded, so every byte outside the edits is unchanged.
pub fn apply(
    text: &str,
    encoding: Encoding,
    edits: &[&PersEdit],
) -> Result<Vec<u8>, PersSaveError> {
    let mut sorted: Vec<&PersEdit> = edits.to_vec();
    sorted.sort_by_key(|e| (e.start, e.end));
    let mut out = String::with_capacity(text.len() + 64);
    let mut at = 0usize;
    for e in sorted {
        let (start, end) = (e.start as usize, e.end as usize);
        if start < at
            || end < start
            || end > text.len()
            || !text.is_char_boundary(start)
            || !text.is_char_boundary(end)
        {
            return Err(PersSaveError::BadEdit {
                start: e.start,
                end: e.end,
            });
        }
        out.push_str(&text[at..start]);
        out.push_str(&e.text);
        at = end;
    }
    out.push_str(&text[at..]);
    match encoding {
        Encoding::Utf8 => Ok(out.into_bytes()),
        Encoding::Utf8Bom => {
            let mut bytes = vec![0xEF, 0xBB, 0xBF];
            bytes.extend_from_slice(out.as_bytes());
            Ok(bytes)
        }
        Encoding::Latin1 => out
            .char_indices()
            .map(|(offset, c)| {
                u8::try_from(c as u32).map_err(|_| PersSaveError::NotLatin1 {
                    code: c as u32,
                    offset,
                })
            })
            .collect(),
        Encoding::Utf16 => Err(PersSaveError::Utf16),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exec::value::Array;

    #[test]
    fn literals_as_the_controller_writes_them() {
        let robtarget = Value::Record(Box::new([
            Value::num_record(&[500.0, -0.0, 600.25]),
            Value::num_record(&[
                std::f64::consts::FRAC_1_SQRT_2,
                0.0,
                8.60248e-5,
                -std::f64::consts::FRAC_1_SQRT_2,
            ]),
            Value::num_record(&[0.0, -1.0, 0.0, 0.0]),
            Value::num_record(&[9e9; 6]),
        ]));
        let cases = [
            (Value::Num(3.0), "3"),
            (Value::Num(1.0 / 3.0), "0.333333"),
            (Value::Dnum(1.0 / 3.0), "0.333333333333333"),
            (Value::Bool(false), "FALSE"),
            (
                Value::str("say \"hi\" \\ \u{7}"),
                "\"say \"\"hi\"\" \\\\ \\07\"",
            ),
            (
                robtarget,
                "[[500,0,600.25],[0.707107,0,8.60248E-05,-0.707107],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]]",
            ),
            (
                Value::Array(Box::new(Array {
                    dims: [2, 3, 1],
                    ndims: 2,
                    elems: (1..=6).map(|k| Value::Num(k as f32)).collect(),
                })),
                "[[1,2,3],[4,5,6]]",
            ),
        ];
        for (v, want) in cases {
            assert_eq!(literal(&v).as_deref(), Some(want), "{v:?}");
        }
        assert_eq!(literal(&Value::Signal(0)), None);
    }

    #[test]
    fn apply_keeps_every_other_byte_and_the_encoding() {
        let text =
            "%%%\r\n  VERSION:1\r\n%%%\r\nMODULE M\r\n  PERS num n:=1; ! Grüße\r\nENDMODULE\r\n";
        let start = text.find(":=1").map(|i| i as u32 + 2).unwrap_or(0);
        let edit = PersEdit {
            file: ast::FileId(0),
            start,
            end: start + 1,
            text: "42".into(),
        };
        let want = text.replace(":=1", ":=42");
        assert_eq!(
            apply(text, Encoding::Utf8, &[&edit]).as_deref(),
            Ok(want.as_bytes())
        );
        let latin1: Vec<u8> = want.chars().map(|c| c as u32 as u8).collect();
        assert_eq!(apply(text, Encoding::Latin1, &[&edit]), Ok(latin1));
        let mut bom = vec![0xEF, 0xBB, 0xBF];
        bom.extend_from_slice(want.as_bytes());
        assert_eq!(apply(text, Encoding::Utf8Bom, &[&edit]), Ok(bom));
        let wide = PersEdit {
            text: "\"\u{20AC}\"".into(),
            ..edit.clone()
        };
        assert!(matches!(
            apply(text, Encoding::Latin1, &[&wide]),
            Err(PersSaveError::NotLatin1 { code: 0x20AC, .. })
        ));
        assert_eq!(
            apply(text, Encoding::Utf16, &[&edit]),
            Err(PersSaveError::Utf16)
        );
        let outside = PersEdit {
            start: 1000,
            end: 1001,
            ..edit
        };
        assert!(matches!(
            apply(text, Encoding::Utf8, &[&outside]),
            Err(PersSaveError::BadEdit { .. })
        ));
    }
}
