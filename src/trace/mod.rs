//! Outputs: trace CSV, events JSONL, golden comparison and SVG plots (issue 6).
