//! FMU state (fmi2GetFMUstate, fmi3GetFMUState and the others): a snapshot of everything the
//! simulation depends on, and its versioned, checksummed serialization, the same for FMI 2.0
//! and 3.0 (the bytes name the FMU's GUID or instantiation token, so that neither version's
//! bytes restore into the other).

use super::{FmuModel, Instance};
use crate::standard::Standard;
use crate::state::{Call, Interface, State};
use crate::status::Status;
use flexible_joint_common::codec::{fnv1a64, Codec, DecodeError, Reader};

/// A saved FMU state: everything of the instance that a simulation depends on (the logger,
/// which belongs to the importer, is not part of it).
#[derive(Clone)]
pub struct Snapshot<M> {
    state: State,
    interface: Interface,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    event_time: f64,
    accepted: [f64; 2],
    model: M,
}

impl<M: FmuModel> Codec for Snapshot<M> {
    fn encode(&self, out: &mut Vec<u8>) {
        (self.state as u16 as u32).encode(out);
        self.interface.code().encode(out);
        self.start_time.encode(out);
        self.stop_time.encode(out);
        self.time.encode(out);
        self.event_time.encode(out);
        self.accepted.encode(out);
        self.model.encode(out);
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        let bits = u32::decode(r)?;
        let state = State::ALL
            .into_iter()
            .find(|s| *s as u16 as u32 == bits)
            .ok_or_else(|| DecodeError(format!("bad state-machine state {bits}")))?;
        let code = u32::decode(r)?;
        let interface = Interface::from_code(code)
            .ok_or_else(|| DecodeError(format!("bad interface {code}")))?;
        let model_exchange_state = matches!(state, State::EventMode | State::ContinuousTimeMode);
        let co_simulation_state = matches!(
            state,
            State::StepComplete | State::StepInProgress | State::StepFailed | State::StepCanceled
        );
        if (interface == Interface::CoSimulation && model_exchange_state)
            || (interface == Interface::ModelExchange && co_simulation_state)
        {
            return Err(DecodeError(format!(
                "state {state:?} is not one of {}",
                interface.name()
            )));
        }
        Ok(Snapshot {
            state,
            interface,
            start_time: Codec::decode(r)?,
            stop_time: Codec::decode(r)?,
            time: Codec::decode(r)?,
            event_time: Codec::decode(r)?,
            accepted: Codec::decode(r)?,
            model: Codec::decode(r)?,
        })
    }
}

/// The first bytes of every serialized FMU state.
pub const SERIALIZED_STATE_MAGIC: &[u8; 8] = b"FJ-FMUst";
/// The version of the serialized format; bytes of another version are refused (2: with the
/// interface and the times of Model Exchange).
pub const SERIALIZED_STATE_VERSION: u32 = 2;

impl<M: FmuModel, V: Standard> Instance<M, V> {
    /// GetFMUState: a copy of everything the simulation depends on.
    pub fn get_fmu_state(&mut self) -> Result<Snapshot<M>, Status> {
        self.check(Call::GetFmuState, self.name(Call::GetFmuState))?;
        Ok(Snapshot {
            state: self.state(),
            interface: self.interface,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            event_time: self.event_time,
            accepted: self.accepted,
            model: self.model.clone(),
        })
    }

    /// SetFMUState: restores a state taken from an instance of the same model.
    pub fn set_fmu_state(&mut self, state: &Snapshot<M>) -> Status {
        if let Err(s) = self.check(Call::SetFmuState, self.name(Call::SetFmuState)) {
            return s;
        }
        if state.interface != self.interface {
            return self.refuse(
                Status::Error,
                self.name(Call::SetFmuState),
                format_args!(
                    "the FMU state was taken from a {} instance, this instance is {}; the instance was not changed",
                    state.interface.name(),
                    self.interface.name()
                ),
            );
        }
        let snapshot = state.clone();
        self.set_state(snapshot.state);
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.time = snapshot.time;
        self.event_time = snapshot.event_time;
        self.accepted = snapshot.accepted;
        self.model = snapshot.model;
        Status::Ok
    }

    /// SerializeFMUState: the versioned, checksummed bytes of `snapshot`.
    pub fn serialize_fmu_state(
        &self,
        function: &str,
        snapshot: &Snapshot<M>,
    ) -> Result<Vec<u8>, Status> {
        self.check(Call::SetFmuState, function)?;
        let mut payload = Vec::new();
        snapshot.encode(&mut payload);
        let guid = V::identity(self.description()).as_bytes();
        let mut out = Vec::with_capacity(payload.len() + 64);
        out.extend_from_slice(SERIALIZED_STATE_MAGIC);
        SERIALIZED_STATE_VERSION.encode(&mut out);
        (guid.len() as u32).encode(&mut out);
        out.extend_from_slice(guid);
        (payload.len() as u64).encode(&mut out);
        fnv1a64(&payload).encode(&mut out);
        out.extend_from_slice(&payload);
        Ok(out)
    }

    /// DeserializeFMUState: a state from bytes; the instance itself is not changed.
    pub fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<Snapshot<M>, Status> {
        let f = self.name(Call::DeserializeFmuState);
        self.check(Call::SetFmuState, f)?;
        let fail = |why: String| {
            self.refuse(
                Status::Error,
                f,
                format_args!("{why}; the instance was not changed"),
            )
        };
        let mut r = Reader::new(bytes);
        let header = (|| -> Result<(u32, Vec<u8>, u64, u64), DecodeError> {
            let magic = r.take(8)?;
            if magic != SERIALIZED_STATE_MAGIC {
                return Err(DecodeError(
                    "not a serialized state of this library (bad magic bytes)".into(),
                ));
            }
            let version = u32::decode(&mut r)?;
            let guid_len = u32::decode(&mut r)? as usize;
            let guid = r.take(guid_len.min(256))?.to_vec();
            Ok((version, guid, u64::decode(&mut r)?, u64::decode(&mut r)?))
        })();
        let (version, guid, length, checksum) = match header {
            Ok(h) => h,
            Err(e) => return Err(fail(format!("{} bytes: {}", bytes.len(), e.0))),
        };
        if version != SERIALIZED_STATE_VERSION {
            return Err(fail(format!(
                "format version {version}, this FMU reads version {SERIALIZED_STATE_VERSION}"
            )));
        }
        let ours = V::identity(self.description());
        if guid != ours.as_bytes() {
            return Err(fail(format!(
                "the state belongs to the FMU with GUID or instantiation token {}, this is {} {ours}",
                String::from_utf8_lossy(&guid),
                self.description().model_identifier
            )));
        }
        if length != r.remaining() as u64 {
            return Err(fail(format!(
                "the header announces {length} bytes of state, {} follow (truncated or padded)",
                r.remaining()
            )));
        }
        let payload = r.take(r.remaining()).expect("length checked");
        if fnv1a64(payload) != checksum {
            return Err(fail("checksum mismatch: the bytes are corrupted".into()));
        }
        let mut pr = Reader::new(payload);
        match Snapshot::<M>::decode(&mut pr) {
            Ok(s) if pr.remaining() == 0 => Ok(s),
            Ok(_) => Err(fail(format!(
                "{} unexpected bytes after the state",
                pr.remaining()
            ))),
            Err(e) => Err(fail(format!("cannot decode the state: {}", e.0))),
        }
    }
}
