//! The FMU-state calls of the fuzzer, alike in both versions: get a new state or overwrite one
//! in place, set a live, NULL or foreign one, free one, serialize one into a buffer of the right
//! or half the size, and deserialize random bytes or a saved state mutated, truncated or
//! extended.

use super::{Rng, Target};
use flexible_joint_fmu::Status;
use std::ffi::c_void;

/// One random FMU-state call on the instance `c` of `T`; `states` are its live states, `saved`
/// the bytes of states serialized earlier.
///
/// # Safety
/// `c` is a live instance of `T`; `states` are live FMU states of it.
pub unsafe fn random_state_call<T: Target>(
    rng: &mut Rng,
    c: *mut c_void,
    states: &mut Vec<*mut c_void>,
    saved: &mut Vec<Vec<u8>>,
) -> (&'static str, Status) {
    let [get, set, free, size, serialize, deserialize] = T::STATE_FUNCTIONS;
    match rng.below(5) {
        0 => {
            // A new state, or one overwritten in place.
            let reuse = !states.is_empty() && rng.chance(30);
            let index = if reuse {
                rng.below(states.len() as u64) as usize
            } else {
                0
            };
            let mut handle = if reuse {
                states[index]
            } else {
                std::ptr::null_mut()
            };
            let p = if rng.chance(5) {
                std::ptr::null_mut()
            } else {
                &mut handle as *mut _
            };
            let s = T::get_state(c, p);
            if s == Status::Ok && !reuse {
                states.push(handle);
            }
            (get, s)
        }
        1 => {
            // A live state, NULL, or a buffer that only looks like a handle.
            let mut foreign = [rng.next(), rng.next(), rng.next(), rng.next()];
            let handle = match rng.below(10) {
                0 => std::ptr::null_mut(),
                1 => foreign.as_mut_ptr() as *mut c_void,
                _ if states.is_empty() => std::ptr::null_mut(),
                _ => rng.pick(states),
            };
            (set, T::set_state(c, handle))
        }
        2 => {
            if states.is_empty() {
                return (free, T::free_state(c, std::ptr::null_mut()));
            }
            let i = rng.below(states.len() as u64) as usize;
            let mut handle = states[i];
            let s = T::free_state(c, &mut handle);
            if s == Status::Ok {
                assert!(handle.is_null());
                states.swap_remove(i);
            }
            (free, s)
        }
        3 => {
            let handle = if states.is_empty() {
                std::ptr::null_mut()
            } else {
                rng.pick(states)
            };
            let mut n = 0;
            let s = T::serialized_size(c, handle, &mut n);
            if s != Status::Ok {
                return (size, s);
            }
            let len = if rng.chance(10) { n / 2 } else { n };
            let mut bytes = vec![0u8; len];
            let s = T::serialize(c, handle, bytes.as_mut_ptr(), len);
            if s == Status::Ok {
                saved.push(bytes);
                if saved.len() > 16 {
                    saved.remove(0);
                }
            }
            (serialize, s)
        }
        _ => {
            // Random bytes, or a saved state mutated, truncated or extended.
            let mut bytes: Vec<u8> = if saved.is_empty() || rng.chance(20) {
                (0..rng.below(300)).map(|_| rng.next() as u8).collect()
            } else {
                saved[rng.below(saved.len() as u64) as usize].clone()
            };
            match rng.below(4) {
                0 if !bytes.is_empty() => {
                    let i = rng.below(bytes.len() as u64) as usize;
                    bytes[i] ^= 1 << rng.below(8);
                }
                1 => bytes.truncate(rng.below(bytes.len() as u64 + 1) as usize),
                2 => bytes.push(rng.next() as u8),
                _ => {}
            }
            let mut handle = std::ptr::null_mut();
            let s = T::deserialize(c, bytes.as_ptr(), bytes.len(), &mut handle);
            if s == Status::Ok {
                states.push(handle);
            } else {
                assert!(
                    handle.is_null(),
                    "a refused deserialization hands out no state"
                );
            }
            (deserialize, s)
        }
    }
}
