//! The teach pendant interface and its implementations: stdout, scripted answers and the terminal UI.
