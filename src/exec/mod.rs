//! The RAPID interpreter: values, routines, errors and built-ins, driven through the controller interface (issue 5).
