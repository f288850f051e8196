//! An FMU state as the importer holds it (`fmi2GetFMUstate`, `fmi3GetFMUState`): the
//! layer's part (state machine, experiment, times) and the model's, and its byte form with
//! a header and a CRC-32, so a corrupted or foreign state is refused by name.

use super::model::FmuModel;
use super::snapshot::{read_header, write_header, Reader, SnapshotError, Writer};
use super::state::State;

/// Experiment settings from fmi2SetupExperiment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub done: bool,
}

/// What an FMU-state snapshot holds: the layer's part and the model's.
#[derive(Clone, Debug)]
pub struct Snapshot<S: FmuModel> {
    pub state: State,
    pub experiment: Experiment,
    pub last_successful_time: f64,
    pub terminated: bool,
    /// The interface of the instance that took it (a snapshot restores only into the same).
    pub model_exchange: bool,
    pub model: S,
}

/// Serialises a snapshot: header, the layer's fields, the model's encoding.
pub fn serialize<S: FmuModel>(s: &Snapshot<S>) -> Vec<u8> {
    let mut w = Writer::default();
    write_header(&mut w, S::GUID);
    w.u8(s.state as u8);
    w.bool(s.experiment.done);
    w.f64(s.experiment.start_time);
    w.bool(s.experiment.stop_time.is_some());
    w.f64(s.experiment.stop_time.unwrap_or(0.0));
    w.f64(s.last_successful_time);
    w.bool(s.terminated);
    w.bool(s.model_exchange);
    s.model.encode(&mut w);
    // A CRC-32 of everything before it: any corruption of a stored state is detected.
    let crc = crc32fast::hash(&w.buf);
    w.u32(crc);
    w.buf
}

pub fn deserialize<S: FmuModel>(bytes: &[u8]) -> Result<Snapshot<S>, SnapshotError> {
    read_header(&mut Reader::new(bytes), S::GUID)?;
    if bytes.len() < 4 {
        return Err(SnapshotError::Truncated);
    }
    let (body, trailer) = bytes.split_at(bytes.len() - 4);
    let stored = u32::from_le_bytes(trailer.try_into().expect("4 bytes"));
    if crc32fast::hash(body) != stored {
        return Err(SnapshotError::Checksum);
    }
    let mut r = Reader::new(body);
    read_header(&mut r, S::GUID)?;
    let state = State::from_u8(r.u8()?)
        .ok_or_else(|| SnapshotError::Invalid("unknown instance state".into()))?;
    let done = r.bool()?;
    let start_time = r.f64()?;
    let has_stop = r.bool()?;
    let stop = r.f64()?;
    let last_successful_time = r.f64()?;
    let terminated = r.bool()?;
    let model_exchange = r.bool()?;
    let me_state = matches!(state, State::EventMode | State::ContinuousTimeMode);
    let cs_state = matches!(
        state,
        State::StepComplete | State::StepInProgress | State::StepFailed | State::StepCanceled
    );
    if (model_exchange && cs_state) || (!model_exchange && me_state) {
        return Err(SnapshotError::Invalid(format!(
            "the state {state:?} does not belong to the stored interface"
        )));
    }
    if matches!(
        state,
        State::StepInProgress | State::StepCanceled | State::Fatal
    ) {
        return Err(SnapshotError::Invalid(format!(
            "a snapshot cannot hold the state {state:?}"
        )));
    }
    if ![start_time, stop, last_successful_time]
        .iter()
        .all(|t| t.is_finite())
        || (has_stop && stop < start_time)
    {
        return Err(SnapshotError::Invalid(
            "the stored experiment times are invalid".into(),
        ));
    }
    let model = S::decode(&mut r)?;
    if r.remaining() != 0 {
        return Err(SnapshotError::TrailingBytes(r.remaining()));
    }
    Ok(Snapshot {
        state,
        experiment: Experiment {
            start_time,
            stop_time: has_stop.then_some(stop),
            done,
        },
        last_successful_time,
        terminated,
        model_exchange,
        model,
    })
}
