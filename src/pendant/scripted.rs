//! A pendant that answers reads from a script (one answer per line) and writes lines to any sink.

use std::io::Write;

use super::{Answer, Pendant, PendantError, ReadRequest, ScriptedPendantAnswers};

pub struct ScriptedPendant<W: Write + Send> {
    out: W,
    answers: ScriptedPendantAnswers,
}

impl<W: Write + Send> ScriptedPendant<W> {
    /// `script` holds one answer per line: the key number for `TPReadFK`, the number for
    /// `TPReadNum`, or `timeout` for an operator who does not answer.
    pub fn new(out: W, script: &str) -> Self {
        ScriptedPendant {
            out,
            answers: ScriptedPendantAnswers::parse(script),
        }
    }
}

impl<W: Write + Send> Pendant for ScriptedPendant<W> {
    fn write_line(&mut self, line: &str) -> Result<(), PendantError> {
        writeln!(self.out, "{line}")?;
        Ok(())
    }

    fn erase(&mut self) -> Result<(), PendantError> {
        Ok(())
    }

    fn read(&mut self, request: &ReadRequest<'_>) -> Result<Answer, PendantError> {
        self.out.flush()?;
        self.answers.next_answer(request)
    }
}
