//! Numerical integration of the model's ODE.

pub mod dopri5;
