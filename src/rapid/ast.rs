//! The typed RAPID syntax tree. Every node carries a [`Span`] into its source file.
//!
//! The tree keeps identifiers in their written letter case; comparisons between names are
//! case-insensitive and go through [`Ident::eq_name`] or [`Ident::key`]. Equality of whole trees
//! (used by the printer round-trip property) ignores spans: [`Span`]'s `PartialEq` is always true,
//! so `parse(print(ast)) == ast` compares structure and values only.

use std::fmt;

/// The text of a name. Names of up to 24 bytes (nearly all of them) are stored inline, so
/// building the tree allocates nothing for them.
pub type Name = compact_str::CompactString;

/// Index of a source file in the loader's source map.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FileId(pub u32);

/// A byte range `start..end` in the (decoded, UTF-8) text of one source file.
#[derive(Clone, Copy, Default)]
pub struct Span {
    pub file: FileId,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: FileId, start: usize, end: usize) -> Self {
        // Files are limited to 4 GiB by the loader, so the narrowing is lossless.
        Self {
            file,
            start: start as u32,
            end: end as u32,
        }
    }

    /// The smallest span covering both `self` and `other` (same file assumed).
    pub fn to(self, other: Span) -> Span {
        Span {
            file: self.file,
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    pub fn len(self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(self) -> bool {
        self.start == self.end
    }
}

impl fmt::Debug for Span {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}..{}", self.file.0, self.start, self.end)
    }
}

/// Spans never take part in tree equality; see the module documentation.
impl PartialEq for Span {
    fn eq(&self, _other: &Self) -> bool {
        true
    }
}
impl Eq for Span {}

/// A name as written in the source.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ident {
    pub name: Name,
    pub span: Span,
}

impl Ident {
    pub fn new(name: impl Into<Name>, span: Span) -> Self {
        Self {
            name: name.into(),
            span,
        }
    }

    /// The case-folded name used for lookups (RAPID names are ASCII-case-insensitive).
    pub fn key(&self) -> String {
        self.name.as_str().to_ascii_lowercase()
    }

    /// Case-insensitive comparison with another name.
    pub fn eq_name(&self, other: &str) -> bool {
        self.name.eq_ignore_ascii_case(other)
    }
}

/// One parsed source file; a `.prg` may hold several modules.
#[derive(Debug, Clone, PartialEq)]
pub struct SourceUnit {
    pub file: FileId,
    pub modules: Vec<Module>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Module {
    pub name: Ident,
    pub attributes: Vec<ModuleAttr>,
    pub items: Vec<Item>,
    pub span: Span,
}

impl Module {
    pub fn is_system(&self) -> bool {
        self.attributes
            .iter()
            .any(|a| a.kind == ModuleAttrKind::SysModule)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ModuleAttr {
    pub kind: ModuleAttrKind,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModuleAttrKind {
    SysModule,
    NoView,
    NoStepIn,
    ViewOnly,
    ReadOnly,
}

/// A module-level declaration.
#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    Data(DataDecl),
    Record(RecordDecl),
    Alias(AliasDecl),
    Routine(Routine),
}

impl Item {
    pub fn span(&self) -> Span {
        match self {
            Item::Data(d) => d.span,
            Item::Record(r) => r.span,
            Item::Alias(a) => a.span,
            Item::Routine(r) => r.span,
        }
    }
}

/// Visibility of a module-level declaration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scope {
    /// Visible in every module of the task (no keyword).
    #[default]
    Global,
    /// `LOCAL`: visible in its own module only.
    Local,
    /// `TASK`: task-global, for PERS data that must not be shared between tasks.
    Task,
}

/// Storage class of a data declaration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Storage {
    Var,
    Pers,
    Const,
}

/// `[LOCAL|TASK] VAR|PERS|CONST type name [{d1[,d2[,d3]]}] [:= init];`
#[derive(Debug, Clone, PartialEq)]
pub struct DataDecl {
    pub scope: Scope,
    pub storage: Storage,
    pub type_name: Ident,
    pub name: Ident,
    /// Array dimensions, 0 to 3 expressions.
    pub dims: Vec<Expr>,
    pub init: Option<Expr>,
    pub span: Span,
}

/// `RECORD name  type field; ...  ENDRECORD`
#[derive(Debug, Clone, PartialEq)]
pub struct RecordDecl {
    pub local: bool,
    pub name: Ident,
    pub fields: Vec<RecordField>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct RecordField {
    pub type_name: Ident,
    pub name: Ident,
    pub span: Span,
}

/// `[LOCAL] ALIAS existing_type new_name;`
#[derive(Debug, Clone, PartialEq)]
pub struct AliasDecl {
    pub local: bool,
    pub target: Ident,
    pub name: Ident,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum RoutineKind {
    Proc,
    /// A function with its return type (RAPID functions return a single value, never an array).
    Func {
        return_type: Ident,
    },
    Trap,
}

/// A PROC, FUNC or TRAP with its local data and handlers.
#[derive(Debug, Clone, PartialEq)]
pub struct Routine {
    pub local: bool,
    pub kind: RoutineKind,
    pub name: Ident,
    /// Parameter groups in order; a group holds several parameters when they are alternatives (`\a | \b`).
    pub params: Vec<ParamGroup>,
    /// Routine data declarations (VAR, PERS or CONST written before the first statement).
    pub data: Vec<DataDecl>,
    pub body: Vec<Stmt>,
    pub backward: Option<Vec<Stmt>>,
    pub error: Option<ErrorHandler>,
    pub undo: Option<Vec<Stmt>>,
    /// The routine has a syntax error: `data` and `body` hold what parsed before it, and the rest
    /// (including the handlers) is left out. Kept so that its name and parameters still resolve.
    pub partial: bool,
    pub span: Span,
}

/// One parameter, or several mutually exclusive optional parameters separated by `|`.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamGroup {
    pub alternatives: Vec<Param>,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ParamMode {
    #[default]
    In,
    InOut,
    Var,
    Pers,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Param {
    /// Written with a leading `\`.
    pub optional: bool,
    pub mode: ParamMode,
    /// The type name; `switch` for switch parameters.
    pub type_name: Ident,
    pub name: Ident,
    /// Number of open-array dimensions (`{*}` = 1, `{*,*}` = 2, `{*,*,*}` = 3), 0 for scalars.
    pub open_dims: u8,
    pub span: Span,
}

/// `ERROR [(errno, ...)]` followed by statements.
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorHandler {
    /// The optional list of error numbers the handler is restricted to.
    pub errnos: Option<Vec<Expr>>,
    pub body: Vec<Stmt>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Stmt {
    pub kind: StmtKind,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum StmtKind {
    /// `target := value;` where the target is a name, a component or an element.
    Assign {
        target: Expr,
        value: Expr,
    },
    /// A procedure call, `Name args;` or late bound `%expr% args;`.
    Call {
        callee: Callee,
        args: Vec<Arg>,
    },
    If {
        branches: Vec<CondBranch>,
        otherwise: Option<Vec<Stmt>>,
    },
    /// `IF cond stmt` on one line without THEN.
    CompactIf {
        cond: Expr,
        stmt: Box<Stmt>,
    },
    For {
        var: Ident,
        from: Expr,
        to: Expr,
        step: Option<Expr>,
        body: Vec<Stmt>,
    },
    While {
        cond: Expr,
        body: Vec<Stmt>,
    },
    Test {
        subject: Expr,
        cases: Vec<TestCase>,
        default: Option<Vec<Stmt>>,
    },
    Label(Ident),
    Goto(Ident),
    Return(Option<Expr>),
    Exit,
    Raise(Option<Expr>),
    Retry,
    TryNext,
    /// `CONNECT intno WITH trap;`
    Connect {
        interrupt: Expr,
        trap: Ident,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct CondBranch {
    pub cond: Expr,
    pub body: Vec<Stmt>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct TestCase {
    pub values: Vec<Expr>,
    pub body: Vec<Stmt>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Callee {
    Name(Ident),
    /// `%expr%`: the procedure name is a string computed at run time.
    Late(Expr),
}

/// One argument of a procedure or function call.
#[derive(Debug, Clone, PartialEq)]
pub struct Arg {
    pub kind: ArgKind,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ArgKind {
    /// A required argument, optionally written with its parameter name (`Name:=expr`).
    Required { name: Option<Ident>, value: Expr },
    /// An optional argument `\Name:=expr`, or a switch `\Name` (value `None`).
    Optional { name: Ident, value: Option<Expr> },
    /// A conditional argument `\Name?param`: passed only if `param` is present in the caller.
    Conditional { name: Ident, param: Ident },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    Num(f64),
    Str(String),
    Bool(bool),
    /// A reference to data (variable, persistent, constant or parameter).
    Name(Ident),
    /// `base.component`
    Field {
        base: Box<Expr>,
        field: Ident,
    },
    /// `base{i[,j[,k]]}`
    Index {
        base: Box<Expr>,
        indices: Vec<Expr>,
    },
    /// A function call `Name(args)`.
    Call {
        name: Ident,
        args: Vec<Arg>,
    },
    /// `[e1, e2, ...]`, typed from context by the checker.
    Aggregate(Vec<Expr>),
    Unary {
        op: UnaryOp,
        operand: Box<Expr>,
    },
    Binary {
        op: BinaryOp,
        lhs: Box<Expr>,
        rhs: Box<Expr>,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnaryOp {
    Neg,
    Plus,
    Not,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinaryOp {
    Mul,
    Div,
    IntDiv,
    Mod,
    Add,
    Sub,
    Lt,
    Le,
    Eq,
    Ne,
    Ge,
    Gt,
    And,
    Or,
    Xor,
}

impl BinaryOp {
    /// The operator as written in RAPID.
    pub fn symbol(self) -> &'static str {
        match self {
            BinaryOp::Mul => "*",
            BinaryOp::Div => "/",
            BinaryOp::IntDiv => "DIV",
            BinaryOp::Mod => "MOD",
            BinaryOp::Add => "+",
            BinaryOp::Sub => "-",
            BinaryOp::Lt => "<",
            BinaryOp::Le => "<=",
            BinaryOp::Eq => "=",
            BinaryOp::Ne => "<>",
            BinaryOp::Ge => ">=",
            BinaryOp::Gt => ">",
            BinaryOp::And => "AND",
            BinaryOp::Or => "OR",
            BinaryOp::Xor => "XOR",
        }
    }
}
