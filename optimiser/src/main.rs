//! orca-opt command-line entry point.
fn main() {}
