//! The values behind the FMU's variables (time, parameters, inputs, outputs) and the code
//! build.rs generates from `modelDescription/variables.toml`: the variable table, value
//! reference dispatch, start values and GUID.

use crate::fmi::vars::{BaseType, Causality, Initial, VarInfo, Variability};
use crate::model::params::Params;
use crate::model::simulation::Outputs;

/// The FMU's inputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Extra wheel torques [N m], front and rear.
    pub torque: [f64; 2],
}

/// Every value an FMI variable refers to.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Variables {
    pub time: f64,
    pub params: Params,
    pub inputs: Inputs,
    pub outputs: Outputs,
}

include!(concat!(env!("OUT_DIR"), "/variables.rs"));

impl Variables {
    /// Start values: set0 and the hopa scenario.
    pub fn start_values() -> Variables {
        let mut v = Variables::default();
        apply_start_values(&mut v);
        v
    }
}

impl Params {
    /// The calibrated initial setup "set0" with the hopa scenario (the FMU's start values).
    pub fn set0() -> Params {
        Variables::start_values().params
    }
}

/// `modelDescription/first-calibration.csv` (name, value, source): the first calibration's
/// values (docs/MODEL.md §14, the prototype's set0) of the parameters that `orca-opt study
/// calibrate` moves. Tests of the prototype's figures set them explicitly, so they hold
/// whatever the start values are.
pub const FIRST_CALIBRATION: &str = include_str!("../modelDescription/first-calibration.csv");

/// The (name, value) pairs of [`FIRST_CALIBRATION`].
///
/// ```
/// let v = orca_rally_car::variables::first_calibration();
/// assert!(v.contains(&("damper.k_h", 2.0e6)));
/// ```
pub fn first_calibration() -> Vec<(&'static str, f64)> {
    FIRST_CALIBRATION
        .lines()
        .skip(1)
        .filter_map(|l| {
            let mut c = l.split(',');
            Some((c.next()?, c.next()?.parse().ok()?))
        })
        .collect()
}

impl Params {
    /// The first calibration: the start values with [`first_calibration`]'s values set,
    /// the setup whose hopa response is the prototype's (docs/MODEL.md §17.2).
    ///
    /// ```
    /// use orca_rally_car::model::params::Params;
    /// assert_eq!(Params::first_calibration().damper.k_h, 2.0e6);
    /// ```
    pub fn first_calibration() -> Params {
        let mut v = Variables::start_values();
        for (name, x) in first_calibration() {
            let info = by_name(name).unwrap_or_else(|| panic!("{name} is not a variable"));
            assert!(set_real(&mut v, info.vr, x), "{name} = {x} refused");
        }
        v.params
    }
}

/// Metadata by base type and value reference.
pub fn info(base: BaseType, vr: u32) -> Option<&'static VarInfo> {
    let by_vr = match base {
        BaseType::Real => REAL_BY_VR,
        BaseType::Integer => INTEGER_BY_VR,
        BaseType::Boolean => BOOLEAN_BY_VR,
        BaseType::String => {
            return vr
                .checked_sub(STRING_VR_BASE)
                .and_then(|k| STRING_BY_VR.get(k as usize))
                .map(|&k| &VARIABLES[k]);
        }
    };
    by_vr.get(vr as usize).map(|&k| &VARIABLES[k])
}

/// Metadata by name.
pub fn by_name(name: &str) -> Option<&'static VarInfo> {
    VARIABLES.iter().find(|v| v.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variable_round_trips_through_its_value_reference() {
        let mut v = Variables::start_values();
        for info in VARIABLES {
            let settable = matches!(info.causality, Causality::Parameter | Causality::Input);
            match info.base {
                BaseType::Real => {
                    let x = get_real(&v, info.vr).expect(info.name);
                    if settable {
                        assert_eq!(x, info.start, "{}", info.name);
                        assert!(set_real(&mut v, info.vr, x + 0.25));
                        assert_eq!(get_real(&v, info.vr), Some(x + 0.25), "{}", info.name);
                    } else {
                        assert!(
                            !set_real(&mut v, info.vr, 1.0),
                            "{} must not be settable",
                            info.name
                        );
                    }
                }
                BaseType::Integer => {
                    let x = get_integer(&v, info.vr).expect(info.name);
                    if settable {
                        assert_eq!(f64::from(x), info.start);
                        assert!(set_integer(&mut v, info.vr, x + 1));
                        assert_eq!(get_integer(&v, info.vr), Some(x + 1));
                    }
                }
                BaseType::Boolean => {
                    let x = get_boolean(&v, info.vr).expect(info.name);
                    if settable {
                        assert_eq!(f64::from(u8::from(x)), info.start);
                        assert!(set_boolean(&mut v, info.vr, !x));
                        assert_eq!(get_boolean(&v, info.vr), Some(!x));
                    }
                }
                BaseType::String => {
                    let x = get_string(&v, info.vr).expect(info.name).to_string();
                    assert!(settable && x.is_empty(), "{}", info.name);
                    assert!(set_string(&mut v, info.vr, "a.csv"));
                    assert_eq!(get_string(&v, info.vr), Some("a.csv"));
                }
            }
        }
        assert_eq!(get_real(&v, REAL_BY_VR.len() as u32), None);
    }

    #[test]
    fn value_references_are_dense_and_unique_per_type() {
        for (base, table) in [
            (BaseType::Real, REAL_BY_VR),
            (BaseType::Integer, INTEGER_BY_VR),
            (BaseType::Boolean, BOOLEAN_BY_VR),
        ] {
            for (vr, &k) in table.iter().enumerate() {
                assert_eq!(VARIABLES[k].vr as usize, vr);
                assert_eq!(VARIABLES[k].base, base);
                assert_eq!(VARIABLES[k].index, k + 1);
            }
        }
        let az = by_name("seat.az").expect("seat.az");
        assert_eq!(
            (az.base, az.causality, az.variability),
            (BaseType::Real, Causality::Output, Variability::Continuous)
        );
        assert_eq!(by_name("seat.ax"), None);
    }

    /// FMI 2.0 section 2.2.7: the combinations of causality, variability and initial that
    /// the standard allows (table of combinations, and the table of initial per case).
    #[test]
    fn causality_variability_and_initial_are_legal_combinations() {
        use Causality as C;
        use Initial as I;
        use Variability as V;
        for v in VARIABLES {
            let legal_variability = match v.causality {
                C::Parameter | C::CalculatedParameter => {
                    matches!(v.variability, V::Fixed | V::Tunable)
                }
                C::Input => matches!(v.variability, V::Discrete | V::Continuous),
                C::Output => matches!(v.variability, V::Constant | V::Discrete | V::Continuous),
                C::Local => true,
                C::Independent => v.variability == V::Continuous,
            };
            assert!(
                legal_variability,
                "{}: {:?} {:?}",
                v.name, v.causality, v.variability
            );
            let legal_initial = match v.causality {
                C::Parameter => v.initial == I::Exact,
                C::CalculatedParameter => matches!(v.initial, I::Approx | I::Calculated),
                C::Input | C::Independent => v.initial == I::None,
                C::Output if v.variability == V::Constant => v.initial == I::Exact,
                C::Output => matches!(v.initial, I::Exact | I::Approx | I::Calculated),
                C::Local => v.initial != I::None || v.variability == V::Constant,
            };
            assert!(
                legal_initial,
                "{}: {:?} with initial {:?}",
                v.name, v.causality, v.initial
            );
            if v.base != BaseType::Real {
                assert_ne!(v.variability, V::Continuous, "{}", v.name);
            }
        }
        assert_eq!(
            VARIABLES
                .iter()
                .filter(|v| v.causality == C::Independent)
                .map(|v| v.name)
                .collect::<Vec<_>>(),
            ["time"]
        );
    }
}
