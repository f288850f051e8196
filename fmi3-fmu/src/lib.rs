//! The FMI 3.0 binary of the ORCA rally car: the model and the generic FMI 3.0 layer of the
//! `orca-rally-car` crate, exported for this model (and nothing else: the FMI 2.0 exports are
//! a feature of that crate this library does not enable).

orca_rally_car::export_fmi3!(orca_rally_car::orca::Orca);
