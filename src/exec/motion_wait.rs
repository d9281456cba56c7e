//! The program waiting for the robot: a move to a stop point, a fly-by move whose start is still
//! ahead, `WaitTime \InPos`, `WaitRob`, `CRobT` and the other functions that need the robot at
//! rest.
//!
//! As on the controller, interrupts are served while the program waits for the motion and the
//! robot keeps moving while the TRAP runs (ABB, "Technical reference manual - RAPID overview",
//! section "Interrupts": a TRAP runs in the program task; the robot is not stopped unless the
//! TRAP says `StopMove`). The motion port hands the wait over as a [`MotionWait`] token instead of
//! advancing the clock itself; this loop advances virtual time towards the wait's end, stops at
//! each interrupt on the way (`Machine::wait_to`), runs its TRAP at its time, and asks the port
//! again, since a TRAP may have stopped, resumed or cleared the path. A robot held by `StopMove`
//! waits for a TRAP to say `StartMove`; when nothing could ever do so the task ends with a
//! deadlock error naming the stopped motion.

use super::interp::{Machine, R};
use crate::controller::{MotionWait, WaitStatus};

/// Waits for the motion the last motion instruction left to wait for, if any.
pub(super) fn wait_for_motion(m: &mut Machine<'_, '_>) -> R<()> {
    let Some(wait) = m.ctl.motion.take_wait() else {
        return Ok(());
    };
    wait_on(m, &wait)
}

/// `WaitTime \InPos`, `WaitRob \InPos`, `WaitSyncTask \InPos`: the robot comes to rest first.
pub(super) fn wait_in_pos(m: &mut Machine<'_, '_>) -> R<()> {
    let ctl = &mut *m.ctl;
    ctl.motion.wait_in_pos(&mut ctl.clock);
    wait_for_motion(m)
}

fn wait_on(m: &mut Machine<'_, '_>, wait: &MotionWait) -> R<()> {
    loop {
        let now = m.ctl.clock.now_ns();
        match m.ctl.motion.wait_status(wait, now) {
            WaitStatus::Done => {
                m.ctl.motion.wait_done(wait, now);
                return Ok(());
            }
            WaitStatus::Until(t) => m.wait_to(t)?,
            WaitStatus::Stopped => match m.next_interrupt_ns() {
                // A TRAP may still say StartMove.
                Some(t) => m.wait_to(t.max(now))?,
                None if m.ctl.has_tasks() => m.wait_with(|c| c.wait_for_others())?,
                None => {
                    return Err(m.deadlock(
                        "the program waits for the robot, which StopMove holds, and no interrupt can come to say StartMove",
                    ));
                }
            },
        }
    }
}
