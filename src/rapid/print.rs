//! The AST printer: turns a [`SourceUnit`] back into RAPID text that parses to the same tree.
//!
//! Comments and the original layout are not in the tree, so the output is normalised: keywords in
//! upper case, two-space indentation, parentheses only where operator priorities need them.

use std::fmt::Write as _;

use super::ast::*;

/// Prints a whole file.
pub fn print(unit: &SourceUnit) -> String {
    let mut p = Printer::default();
    for (i, m) in unit.modules.iter().enumerate() {
        if i > 0 {
            p.out.push('\n');
        }
        p.module(m);
    }
    p.out
}

/// Prints one expression (used in messages and by the interpreter's error texts).
pub fn print_expr(e: &Expr) -> String {
    let mut p = Printer::default();
    p.expr(e);
    p.out
}

#[derive(Default)]
struct Printer {
    out: String,
    indent: usize,
}

/// Binding strength of binary operators, as in the parser's Pratt table (higher binds tighter).
fn prec(op: BinaryOp) -> u8 {
    use BinaryOp::*;
    match op {
        Or | Xor => 1,
        And => 2,
        Lt | Le | Eq | Ne | Ge | Gt => 3,
        Add | Sub => 4,
        Mul | Div | IntDiv | Mod => 5,
    }
}

impl Printer {
    fn line(&mut self, text: &str) {
        for _ in 0..self.indent {
            self.out.push_str("  ");
        }
        self.out.push_str(text);
        self.out.push('\n');
    }

    fn module(&mut self, m: &Module) {
        let mut head = format!("MODULE {}", m.name.name);
        if !m.attributes.is_empty() {
            let attrs: Vec<&str> = m
                .attributes
                .iter()
                .map(|a| match a.kind {
                    ModuleAttrKind::SysModule => "SYSMODULE",
                    ModuleAttrKind::NoView => "NOVIEW",
                    ModuleAttrKind::NoStepIn => "NOSTEPIN",
                    ModuleAttrKind::ViewOnly => "VIEWONLY",
                    ModuleAttrKind::ReadOnly => "READONLY",
                })
                .collect();
            let _ = write!(head, "({})", attrs.join(", "));
        }
        self.line(&head);
        self.indent += 1;
        for item in &m.items {
            match item {
                Item::Data(d) => {
                    let s = self.data(d);
                    self.line(&s);
                }
                Item::Record(r) => {
                    let local = if r.local { "LOCAL " } else { "" };
                    self.line(&format!("{local}RECORD {}", r.name.name));
                    self.indent += 1;
                    for f in &r.fields {
                        self.line(&format!("{} {};", f.type_name.name, f.name.name));
                    }
                    self.indent -= 1;
                    self.line("ENDRECORD");
                }
                Item::Alias(a) => {
                    let local = if a.local { "LOCAL " } else { "" };
                    self.line(&format!("{local}ALIAS {} {};", a.target.name, a.name.name));
                }
                Item::Routine(r) => self.routine(r),
            }
        }
        self.indent -= 1;
        self.line("ENDMODULE");
    }

    fn data(&mut self, d: &DataDecl) -> String {
        let mut s = String::new();
        s.push_str(match d.scope {
            Scope::Global => "",
            Scope::Local => "LOCAL ",
            Scope::Task => "TASK ",
        });
        s.push_str(match d.storage {
            Storage::Var => "VAR ",
            Storage::Pers => "PERS ",
            Storage::Const => "CONST ",
        });
        let _ = write!(s, "{} {}", d.type_name.name, d.name.name);
        if !d.dims.is_empty() {
            s.push('{');
            s.push_str(&self.expr_list(&d.dims));
            s.push('}');
        }
        if let Some(init) = &d.init {
            s.push_str(" := ");
            s.push_str(&print_expr(init));
        }
        s.push(';');
        s
    }

    fn expr_list(&mut self, es: &[Expr]) -> String {
        es.iter().map(print_expr).collect::<Vec<_>>().join(", ")
    }

    fn routine(&mut self, r: &Routine) {
        let mut head = String::new();
        if r.local {
            head.push_str("LOCAL ");
        }
        match &r.kind {
            RoutineKind::Proc => {
                let _ = write!(head, "PROC {}({})", r.name.name, params(&r.params));
            }
            RoutineKind::Func { return_type } => {
                let _ = write!(
                    head,
                    "FUNC {} {}({})",
                    return_type.name,
                    r.name.name,
                    params(&r.params)
                );
            }
            RoutineKind::Trap => {
                let _ = write!(head, "TRAP {}", r.name.name);
            }
        }
        self.line(&head);
        self.indent += 1;
        for d in &r.data {
            let s = self.data(d);
            self.line(&s);
        }
        self.block(&r.body);
        self.indent -= 1;
        if let Some(b) = &r.backward {
            self.line("BACKWARD");
            self.indented(b);
        }
        if let Some(e) = &r.error {
            match &e.errnos {
                Some(list) => {
                    let l = self.expr_list(list);
                    self.line(&format!("ERROR ({l})"));
                }
                None => self.line("ERROR"),
            }
            self.indented(&e.body);
        }
        if let Some(u) = &r.undo {
            self.line("UNDO");
            self.indented(u);
        }
        self.line(match r.kind {
            RoutineKind::Proc => "ENDPROC",
            RoutineKind::Func { .. } => "ENDFUNC",
            RoutineKind::Trap => "ENDTRAP",
        });
    }

    fn indented(&mut self, stmts: &[Stmt]) {
        self.indent += 1;
        self.block(stmts);
        self.indent -= 1;
    }

    fn block(&mut self, stmts: &[Stmt]) {
        for s in stmts {
            self.stmt(s);
        }
    }

    /// A statement that fits on one line (also the statement of a compact IF).
    fn simple(&mut self, s: &Stmt) -> Option<String> {
        Some(match &s.kind {
            StmtKind::Assign { target, value } => {
                format!("{} := {};", print_expr(target), print_expr(value))
            }
            StmtKind::Call { callee, args } => {
                let mut t = match callee {
                    Callee::Name(n) => n.name.as_str().to_owned(),
                    Callee::Late(e) => format!("%{}%", print_expr(e)),
                };
                if !args.is_empty() {
                    t.push(' ');
                    t.push_str(&print_args(args));
                }
                t.push(';');
                t
            }
            StmtKind::Goto(l) => format!("GOTO {};", l.name),
            StmtKind::Return(None) => "RETURN;".to_owned(),
            StmtKind::Return(Some(e)) => format!("RETURN {};", print_expr(e)),
            StmtKind::Exit => "EXIT;".to_owned(),
            StmtKind::Raise(None) => "RAISE;".to_owned(),
            StmtKind::Raise(Some(e)) => format!("RAISE {};", print_expr(e)),
            StmtKind::Retry => "RETRY;".to_owned(),
            StmtKind::TryNext => "TRYNEXT;".to_owned(),
            StmtKind::Connect { interrupt, trap } => {
                format!("CONNECT {} WITH {};", print_expr(interrupt), trap.name)
            }
            _ => return None,
        })
    }

    fn stmt(&mut self, s: &Stmt) {
        if let Some(text) = self.simple(s) {
            self.line(&text);
            return;
        }
        match &s.kind {
            StmtKind::Label(l) => self.line(&format!("{}:", l.name)),
            StmtKind::CompactIf { cond, stmt } => {
                // Only simple statements can follow a compact IF; anything else is printed as a block.
                match self.simple(stmt) {
                    Some(text) => self.line(&format!("IF {} {text}", print_expr(cond))),
                    None => {
                        self.line(&format!("IF {} THEN", print_expr(cond)));
                        self.indented(std::slice::from_ref(stmt));
                        self.line("ENDIF");
                    }
                }
            }
            StmtKind::If {
                branches,
                otherwise,
            } => {
                for (i, b) in branches.iter().enumerate() {
                    let kw = if i == 0 { "IF" } else { "ELSEIF" };
                    self.line(&format!("{kw} {} THEN", print_expr(&b.cond)));
                    self.indented(&b.body);
                }
                if let Some(o) = otherwise {
                    self.line("ELSE");
                    self.indented(o);
                }
                self.line("ENDIF");
            }
            StmtKind::For {
                var,
                from,
                to,
                step,
                body,
            } => {
                let mut h = format!(
                    "FOR {} FROM {} TO {}",
                    var.name,
                    print_expr(from),
                    print_expr(to)
                );
                if let Some(st) = step {
                    let _ = write!(h, " STEP {}", print_expr(st));
                }
                h.push_str(" DO");
                self.line(&h);
                self.indented(body);
                self.line("ENDFOR");
            }
            StmtKind::While { cond, body } => {
                self.line(&format!("WHILE {} DO", print_expr(cond)));
                self.indented(body);
                self.line("ENDWHILE");
            }
            StmtKind::Test {
                subject,
                cases,
                default,
            } => {
                self.line(&format!("TEST {}", print_expr(subject)));
                for c in cases {
                    let v = self.expr_list(&c.values);
                    self.line(&format!("CASE {v}:"));
                    self.indented(&c.body);
                }
                if let Some(d) = default {
                    self.line("DEFAULT:");
                    self.indented(d);
                }
                self.line("ENDTEST");
            }
            _ => {}
        }
    }

    fn expr(&mut self, e: &Expr) {
        match &e.kind {
            ExprKind::Num(v) => self.out.push_str(&number(*v)),
            ExprKind::Str(s) => self.out.push_str(&string(s)),
            ExprKind::Bool(true) => self.out.push_str("TRUE"),
            ExprKind::Bool(false) => self.out.push_str("FALSE"),
            ExprKind::Name(n) => self.out.push_str(&n.name),
            ExprKind::Field { base, field } => {
                self.postfix_base(base);
                self.out.push('.');
                self.out.push_str(&field.name);
            }
            ExprKind::Index { base, indices } => {
                self.postfix_base(base);
                self.out.push('{');
                let l = self.expr_list(indices);
                self.out.push_str(&l);
                self.out.push('}');
            }
            ExprKind::Call { name, args } => {
                self.out.push_str(&name.name);
                self.out.push('(');
                self.out.push_str(&print_args(args));
                self.out.push(')');
            }
            ExprKind::Aggregate(items) => {
                self.out.push('[');
                let l = self.expr_list(items);
                self.out.push_str(&l);
                self.out.push(']');
            }
            ExprKind::Unary { op, operand } => {
                self.out.push_str(match op {
                    UnaryOp::Neg => "-",
                    UnaryOp::Plus => "+",
                    UnaryOp::Not => "NOT ",
                });
                let paren = match op {
                    // NOT has the priority of OR and XOR; only those need parentheses under it.
                    UnaryOp::Not => {
                        matches!(&operand.kind, ExprKind::Binary { op, .. } if prec(*op) <= 1)
                    }
                    _ => matches!(
                        &operand.kind,
                        ExprKind::Binary { .. }
                            | ExprKind::Unary {
                                op: UnaryOp::Not,
                                ..
                            }
                    ),
                };
                self.wrapped(operand, paren);
            }
            ExprKind::Binary { op, lhs, rhs } => {
                let p = prec(*op);
                self.operand(lhs, |q| q < p);
                self.out.push(' ');
                self.out.push_str(op.symbol());
                self.out.push(' ');
                self.operand(rhs, |q| q <= p);
            }
        }
    }

    /// An operand of a binary operator: parenthesised when its own operator binds less tightly
    /// (as `needs` decides), and always when it is a NOT, whose low priority would capture the rest.
    fn operand(&mut self, e: &Expr, needs: impl Fn(u8) -> bool) {
        let paren = match &e.kind {
            ExprKind::Binary { op, .. } => needs(prec(*op)),
            ExprKind::Unary {
                op: UnaryOp::Not, ..
            } => true,
            _ => false,
        };
        self.wrapped(e, paren);
    }

    fn postfix_base(&mut self, base: &Expr) {
        // `3.x` would read as the number `3.` followed by `x`, so numbers are wrapped too.
        let paren = matches!(
            base.kind,
            ExprKind::Binary { .. } | ExprKind::Unary { .. } | ExprKind::Num(_)
        );
        self.wrapped(base, paren);
    }

    fn wrapped(&mut self, e: &Expr, paren: bool) {
        if paren {
            self.out.push('(');
        }
        self.expr(e);
        if paren {
            self.out.push(')');
        }
    }
}

fn params(groups: &[ParamGroup]) -> String {
    groups
        .iter()
        .map(|g| {
            g.alternatives
                .iter()
                .map(|p| {
                    let mut s = String::new();
                    if p.optional {
                        s.push('\\');
                    }
                    s.push_str(match p.mode {
                        ParamMode::In => "",
                        ParamMode::InOut => "INOUT ",
                        ParamMode::Var => "VAR ",
                        ParamMode::Pers => "PERS ",
                    });
                    let _ = write!(s, "{} {}", p.type_name.name, p.name.name);
                    if p.open_dims > 0 {
                        let stars = vec!["*"; p.open_dims as usize].join(",");
                        let _ = write!(s, "{{{stars}}}");
                    }
                    s
                })
                .collect::<Vec<_>>()
                .join(" | ")
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Arguments: required ones after a comma, optional ones attached with a space (`p \ID:=1, v`).
fn print_args(args: &[Arg]) -> String {
    let mut s = String::new();
    for (i, a) in args.iter().enumerate() {
        let text = match &a.kind {
            ArgKind::Required { name, value } => match name {
                Some(n) => format!("{}:={}", n.name, print_expr(value)),
                None => print_expr(value),
            },
            ArgKind::Optional { name, value } => match value {
                Some(v) => format!("\\{}:={}", name.name, print_expr(v)),
                None => format!("\\{}", name.name),
            },
            ArgKind::Conditional { name, param } => format!("\\{}?{}", name.name, param.name),
        };
        if i > 0 {
            s.push_str(match a.kind {
                ArgKind::Required { .. } => ", ",
                _ => " ",
            });
        }
        s.push_str(&text);
    }
    s
}

/// A number that parses back to the same value: integers plainly, others in Rust's shortest
/// round-trip form (which RAPID reads, `1e-7` included).
fn number(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{v}")
    } else {
        format!("{v:?}")
    }
}

/// A string literal: `"` doubled, `\` doubled, control characters as `\hh` (also the PERS
/// write-back's string form).
pub(crate) fn string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\"\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 || c as u32 == 0x7F => {
                let _ = write!(out, "\\{:02X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_and_strings_are_written_as_rapid() {
        assert_eq!(number(3.0), "3");
        assert_eq!(number(0.5), "0.5");
        assert_eq!(number(9e9), "9000000000");
        assert_eq!(number(1e-7), "1e-7");
        assert_eq!(string("a\"b\\c\u{7}"), "\"a\"\"b\\\\c\\07\"");
    }
}
