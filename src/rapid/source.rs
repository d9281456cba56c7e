//! Source loading: files and folders (controller backups included), decoding, and the [`SourceMap`]
//! that turns byte spans into `line:col` positions.
//!
//! Decoding is pure ([`decode`]); only [`load_paths`] touches the file system. Text is stored as
//! UTF-8 with the byte-order mark removed; line endings are kept as written (CRLF or LF), so spans
//! point into the text exactly as the user sees it. RAPID controllers store text as ISO-8859-1, so
//! bytes that are not valid UTF-8 are decoded as Latin-1 rather than rejected.

use std::path::{Path, PathBuf};

use super::ast::{FileId, Span};
use super::diag::Diagnostic;

/// Extensions of RAPID source files, compared case-insensitively.
pub const RAPID_EXTENSIONS: [&str; 5] = ["mod", "sys", "modx", "sysx", "prg"];

/// Loading and encoding diagnostics (`E00xx`/`W00xx`): code and one-line description.
pub const LOAD_CODES: &[(&str, &str)] = &[
    ("E0001", "the file or folder cannot be read"),
    ("E0002", "the file is binary or encrypted, not RAPID text"),
    ("E0003", "the file is larger than 4 GiB"),
    (
        "E0004",
        "a folder given on the command line holds no RAPID files",
    ),
    (
        "W0001",
        "a file given by name has an extension that is not a RAPID one; it is read anyway",
    ),
];

/// How the bytes of a file were turned into text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Encoding {
    Utf8,
    /// UTF-8 with a byte-order mark (removed from the text).
    Utf8Bom,
    /// UTF-16 little or big endian with a byte-order mark.
    Utf16,
    /// ISO-8859-1, the controller's own encoding, used when the bytes are not valid UTF-8.
    Latin1,
}

/// Why bytes could not be decoded as text.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum DecodeError {
    #[error(
        "the file holds binary data (byte 0x{byte:02X} at offset {offset}); it is probably an encrypted module"
    )]
    Binary { offset: usize, byte: u8 },
    #[error("the file is {len} bytes; at most 4 GiB are supported")]
    TooLarge { len: usize },
}

/// Decodes file content: strips a BOM, accepts UTF-8 and UTF-16 (with BOM), falls back to
/// Latin-1, and rejects binary data (NUL or other control bytes that never occur in RAPID text).
pub fn decode(bytes: &[u8]) -> Result<(String, Encoding), DecodeError> {
    if bytes.len() >= u32::MAX as usize {
        return Err(DecodeError::TooLarge { len: bytes.len() });
    }
    if let Some(rest) = bytes.strip_prefix(&[0xFF, 0xFE]) {
        return decode_utf16(rest, u16::from_le_bytes);
    }
    if let Some(rest) = bytes.strip_prefix(&[0xFE, 0xFF]) {
        return decode_utf16(rest, u16::from_be_bytes);
    }
    let (body, bom) = match bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]) {
        Some(rest) => (rest, true),
        None => (bytes, false),
    };
    if let Some(offset) = body.iter().position(|&b| is_binary_byte(b)) {
        return Err(DecodeError::Binary {
            offset: offset + if bom { 3 } else { 0 },
            byte: body[offset],
        });
    }
    match std::str::from_utf8(body) {
        Ok(text) => Ok((
            text.to_owned(),
            if bom {
                Encoding::Utf8Bom
            } else {
                Encoding::Utf8
            },
        )),
        Err(_) => Ok((
            body.iter().map(|&b| char::from(b)).collect(),
            Encoding::Latin1,
        )),
    }
}

/// Control bytes other than tab, line feed, form feed, carriage return and SUB (end-of-file marker
/// written by old DOS editors) do not occur in RAPID text.
fn is_binary_byte(b: u8) -> bool {
    matches!(b, 0x00..=0x08 | 0x0B | 0x0E..=0x19 | 0x1B..=0x1F)
}

fn decode_utf16(bytes: &[u8], unit: fn([u8; 2]) -> u16) -> Result<(String, Encoding), DecodeError> {
    let units = bytes
        .chunks(2)
        .map(|c| unit([c[0], *c.get(1).unwrap_or(&0)]));
    let mut text = String::with_capacity(bytes.len() / 2);
    for (i, ch) in char::decode_utf16(units).enumerate() {
        match ch {
            Ok(c) if !c.is_control() || matches!(c, '\t' | '\n' | '\r' | '\x0C') => text.push(c),
            Ok(c) => {
                return Err(DecodeError::Binary {
                    offset: 2 + 2 * i,
                    byte: c as u32 as u8,
                });
            }
            Err(_) => {
                return Err(DecodeError::Binary {
                    offset: 2 + 2 * i,
                    byte: 0xD8,
                });
            }
        }
    }
    Ok((text, Encoding::Utf16))
}

/// A 1-based line and column; the column counts characters, not bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct LineCol {
    pub line: u32,
    pub col: u32,
}

/// The 1-based line and column of a byte offset (clamped to the text), given the text's line
/// starts (see [`line_starts`]).
pub fn line_col_in(text: &str, line_starts: &[u32], offset: u32) -> LineCol {
    let offset = offset.min(text.len() as u32);
    let line = line_starts.partition_point(|&s| s <= offset).max(1) - 1;
    let start = line_starts.get(line).map_or(0, |&s| s as usize);
    // Offsets inside a multi-byte character count as that character.
    let mut end = offset as usize;
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    let col = text[start..end].chars().count() as u32 + 1;
    LineCol {
        line: line as u32 + 1,
        col,
    }
}

/// One source file.
#[derive(Debug, Clone)]
pub struct SourceFile {
    pub id: FileId,
    /// The path as given or found while walking a folder.
    pub path: PathBuf,
    /// The decoded text (empty when the file could not be read; see `readable`).
    pub text: String,
    /// The task the file belongs to in a controller backup (`RAPID/TASK1/PROGMOD/x.mod` → `TASK1`).
    pub task: Option<String>,
    pub encoding: Encoding,
    /// False when the file could not be read or decoded; a diagnostic says why, and it is not parsed.
    pub readable: bool,
    line_starts: Vec<u32>,
}

impl SourceFile {
    /// Byte offsets where lines start; a line ends at `\n` (a preceding `\r` belongs to the line end).
    pub fn line_starts(&self) -> &[u32] {
        &self.line_starts
    }

    /// The 1-based line and column of a byte offset (clamped to the text).
    pub fn line_col(&self, offset: u32) -> LineCol {
        line_col_in(&self.text, &self.line_starts, offset)
    }

    /// The text of a 1-based line without its line ending; empty past the end.
    pub fn line_text(&self, line: u32) -> &str {
        let Some(idx) = (line as usize).checked_sub(1) else {
            return "";
        };
        let Some(&start) = self.line_starts.get(idx) else {
            return "";
        };
        let end = self
            .line_starts
            .get(idx + 1)
            .map_or(self.text.len(), |&e| e as usize);
        self.text[start as usize..end].trim_end_matches(['\n', '\r'])
    }

    /// Number of lines (a final line without a line ending counts).
    pub fn line_count(&self) -> u32 {
        self.line_starts.len() as u32
    }
}

/// Byte offsets where the lines of `text` start (the first is 0).
pub fn line_starts(text: &str) -> Vec<u32> {
    let mut starts = vec![0];
    starts.extend(
        text.bytes()
            .enumerate()
            .filter(|&(_, b)| b == b'\n')
            .map(|(i, _)| i as u32 + 1),
    );
    starts
}

/// All source files of one check or run, indexed by [`FileId`].
#[derive(Debug, Clone, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds decoded text (for tests, the fuzzer and the bench) and returns its id.
    pub fn add(&mut self, path: impl Into<PathBuf>, text: impl Into<String>) -> FileId {
        self.push(path.into(), text.into(), None, Encoding::Utf8, true)
    }

    /// Adds raw file content: decodes it and reports binary data as `E0002`.
    pub fn add_bytes(
        &mut self,
        path: impl Into<PathBuf>,
        bytes: &[u8],
        task: Option<String>,
    ) -> (FileId, Option<Diagnostic>) {
        let path = path.into();
        match decode(bytes) {
            Ok((text, encoding)) => (self.push(path, text, task, encoding, true), None),
            Err(err) => {
                let id = self.push(path, String::new(), task, Encoding::Utf8, false);
                let code = match err {
                    DecodeError::TooLarge { .. } => "E0003",
                    _ => "E0002",
                };
                let diag = Diagnostic::error(code, Span::new(id, 0, 0), err.to_string()).with_help(
                    "encrypted modules cannot be checked or run; use the unencrypted source",
                );
                (id, Some(diag))
            }
        }
    }

    fn push(
        &mut self,
        path: PathBuf,
        text: String,
        task: Option<String>,
        encoding: Encoding,
        readable: bool,
    ) -> FileId {
        let id = FileId(self.files.len() as u32);
        let line_starts = line_starts(&text);
        self.files.push(SourceFile {
            id,
            path,
            text,
            task,
            encoding,
            readable,
            line_starts,
        });
        id
    }

    /// The file with this id. Ids come from this map, so an unknown id is a programming error.
    pub fn file(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }

    pub fn get(&self, id: FileId) -> Option<&SourceFile> {
        self.files.get(id.0 as usize)
    }

    pub fn files(&self) -> &[SourceFile] {
        &self.files
    }

    pub fn len(&self) -> usize {
        self.files.len()
    }

    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
    }

    /// Start and end position of a span; positions in unknown files are 1:1.
    pub fn line_col(&self, span: Span) -> (LineCol, LineCol) {
        match self.get(span.file) {
            Some(f) => (f.line_col(span.start), f.line_col(span.end)),
            None => (LineCol { line: 1, col: 1 }, LineCol { line: 1, col: 1 }),
        }
    }

    /// The text a span covers (empty if the span is out of range).
    pub fn span_text(&self, span: Span) -> &str {
        self.get(span.file)
            .and_then(|f| f.text.get(span.start as usize..span.end as usize))
            .unwrap_or("")
    }
}

fn has_rapid_extension(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| RAPID_EXTENSIONS.iter().any(|r| e.eq_ignore_ascii_case(r)))
}

/// The task of a file inside a controller backup: the folder above `PROGMOD` or `SYSMOD`.
pub fn task_of(path: &Path) -> Option<String> {
    let parent = path.parent()?;
    let kind = parent.file_name()?.to_str()?;
    if kind.eq_ignore_ascii_case("PROGMOD") || kind.eq_ignore_ascii_case("SYSMOD") {
        parent
            .parent()?
            .file_name()?
            .to_str()
            .map(ToOwned::to_owned)
    } else {
        None
    }
}

/// The folder that holds the program a file belongs to: the `RAPID` folder of a controller backup
/// (all its tasks form one program), otherwise the file's own folder.
pub fn program_root(path: &Path) -> PathBuf {
    let parent = path.parent().unwrap_or(Path::new(""));
    if task_of(path).is_some()
        && let Some(rapid) = parent.parent().and_then(Path::parent)
    {
        return rapid.to_owned();
    }
    parent.to_owned()
}

/// Loads files and folders. Folders are walked recursively in sorted order (deterministic file
/// ids); inside folders only RAPID extensions are read and other files (configuration, `.pgf`
/// program files, images) are skipped. A file named explicitly is read whatever its extension.
pub fn load_paths(paths: &[PathBuf]) -> (SourceMap, Vec<Diagnostic>) {
    let mut map = SourceMap::new();
    let mut diags = Vec::new();
    for path in paths {
        if path.is_dir() {
            let mut found = Vec::new();
            if let Err(err) = walk(path, &mut found) {
                diags.push(io_diag(&mut map, path, &err));
                continue;
            }
            if found.is_empty() {
                let id = map.push(path.clone(), String::new(), None, Encoding::Utf8, false);
                diags.push(
                    Diagnostic::error(
                        "E0004",
                        Span::new(id, 0, 0),
                        format!(
                            "no RAPID files (.mod .sys .modx .sysx .prg) in `{}`",
                            path.display()
                        ),
                    )
                    .with_help(
                        "pass a folder that contains RAPID modules, or the files themselves",
                    ),
                );
            }
            for file in found {
                load_file(&mut map, &mut diags, &file);
            }
        } else {
            let before = map.len();
            load_file(&mut map, &mut diags, path);
            if map.len() > before && !has_rapid_extension(path) {
                let id = FileId(before as u32);
                if map.file(id).readable {
                    diags.push(
                        Diagnostic::warning(
                            "W0001",
                            Span::new(id, 0, 0),
                            format!(
                                "`{}` does not have a RAPID extension; reading it as RAPID",
                                path.display()
                            ),
                        )
                        .with_help("RAPID files end in .mod, .sys, .modx, .sysx or .prg"),
                    );
                }
            }
        }
    }
    (map, diags)
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    let mut entries = std::fs::read_dir(dir)?
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<Vec<_>, _>>()?;
    entries.sort();
    for path in entries {
        if path.is_dir() {
            walk(&path, out)?;
        } else if has_rapid_extension(&path) {
            out.push(path);
        }
    }
    Ok(())
}

fn load_file(map: &mut SourceMap, diags: &mut Vec<Diagnostic>, path: &Path) {
    match std::fs::read(path) {
        Ok(bytes) => {
            let (_, diag) = map.add_bytes(path, &bytes, task_of(path));
            diags.extend(diag);
        }
        Err(err) => diags.push(io_diag(map, path, &err)),
    }
}

fn io_diag(map: &mut SourceMap, path: &Path, err: &std::io::Error) -> Diagnostic {
    let id = map.push(
        path.to_owned(),
        String::new(),
        task_of(path),
        Encoding::Utf8,
        false,
    );
    Diagnostic::error(
        "E0001",
        Span::new(id, 0, 0),
        format!("cannot read `{}`: {err}", path.display()),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_bom_latin1_and_rejects_binary() {
        let (t, e) = decode(b"\xEF\xBB\xBFMODULE a").unwrap();
        assert_eq!((t.as_str(), e), ("MODULE a", Encoding::Utf8Bom));
        let (t, e) = decode(b"! Gr\xFC\xDFe").unwrap();
        assert_eq!((t.as_str(), e), ("! Grüße", Encoding::Latin1));
        assert_eq!(
            decode(b"MOD\x00\x01"),
            Err(DecodeError::Binary { offset: 3, byte: 0 })
        );
        let (t, e) = decode(b"\xFF\xFEM\x00O\x00").unwrap();
        assert_eq!((t.as_str(), e), ("MO", Encoding::Utf16));
    }

    #[test]
    fn line_col_counts_characters_and_handles_crlf() {
        let mut map = SourceMap::new();
        let id = map.add("a.mod", "ab\r\nüx\ny");
        let f = map.file(id);
        assert_eq!(f.line_col(0), LineCol { line: 1, col: 1 });
        assert_eq!(f.line_col(4), LineCol { line: 2, col: 1 });
        assert_eq!(f.line_col(6), LineCol { line: 2, col: 2 });
        assert_eq!(f.line_col(8), LineCol { line: 3, col: 1 });
        assert_eq!(f.line_col(99), LineCol { line: 3, col: 2 });
        assert_eq!(f.line_text(1), "ab");
        assert_eq!(f.line_text(2), "üx");
        assert_eq!(f.line_text(4), "");
    }

    #[test]
    fn task_comes_from_backup_layout() {
        let p = Path::new("backup/RAPID/TASK2/PROGMOD/Main.mod");
        assert_eq!(task_of(p).as_deref(), Some("TASK2"));
        assert_eq!(task_of(Path::new("programs/a.mod")), None);
    }
}
