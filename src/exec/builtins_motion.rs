//! Motion built-ins of the checker's table that the motion system does not model, with the
//! reason the load-time diagnostic (E1006) gives, so a program using them is refused with words a
//! robot programmer can act on instead of a generic "not supported".

/// Instruction names and why they are not supported.
const UNSUPPORTED: &[(&str, &str)] = &[
    (
        "MoveExtJ",
        "external axes are not modelled: the robot models have none to move",
    ),
    (
        "EOffsOn",
        "external axes are not modelled, so there is no external axis offset",
    ),
    (
        "EOffsOff",
        "external axes are not modelled, so there is no external axis offset",
    ),
    (
        "EOffsSet",
        "external axes are not modelled, so there is no external axis offset",
    ),
];

/// Why the motion built-in (or file built-in, `builtins_files.rs`) `name` is not supported, if
/// it is one of those.
pub(crate) fn unsupported_reason(name: &str) -> Option<&'static str> {
    UNSUPPORTED
        .iter()
        .chain(super::builtins_files::UNSUPPORTED)
        .chain(super::builtins_system::UNSUPPORTED)
        .find(|(n, _)| n.eq_ignore_ascii_case(name))
        .map(|(_, why)| *why)
}
