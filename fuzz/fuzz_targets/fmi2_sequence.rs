//! Arbitrary sequences of fmi2 calls on up to two instances: instantiate (right or wrong
//! GUID/type), setup, enter/exit initialization, set/get Real/Integer/Boolean with random
//! value references and values (NaN, inf included), input derivatives, doStep with random
//! communication points and step sizes (0, negative, huge), get/set/free/serialize/
//! deserialize state, reset, terminate, free. Every status must be a valid fmi2Status and
//! nothing may crash, hang or leak. Of the model the crate root names `model` (models.rs):
//! call_sequence (FlexPlate), spacecraft_call_sequence (FlexSpacecraft).

use super::{harness, model};
use arbitrary::Arbitrary;
use flexplate::fmi2::ffi::*;
use flexplate::variables::Variable;
use std::ffi::c_int;
use std::ptr::{null, null_mut};

#[derive(Arbitrary, Debug)]
pub enum Op {
    Instantiate {
        slot: bool,
        good_guid: bool,
        fmu_type: i8,
        logging: bool,
    },
    Free {
        slot: bool,
    },
    Setup {
        slot: bool,
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    Enter {
        slot: bool,
    },
    Exit {
        slot: bool,
    },
    Terminate {
        slot: bool,
    },
    Reset {
        slot: bool,
    },
    DebugLogging {
        slot: bool,
        on: bool,
        which: u8,
    },
    SetReal {
        slot: bool,
        vrs: Vec<u8>,
        values: Vec<f64>,
    },
    SetInteger {
        slot: bool,
        vrs: Vec<u8>,
        values: Vec<i32>,
    },
    SetBoolean {
        slot: bool,
        vrs: Vec<u8>,
        values: Vec<i8>,
    },
    GetReal {
        slot: bool,
        vrs: Vec<u8>,
    },
    GetInteger {
        slot: bool,
        vrs: Vec<u8>,
    },
    GetBoolean {
        slot: bool,
        vrs: Vec<u8>,
    },
    InputDerivatives {
        slot: bool,
        vr: u8,
        order: i8,
        value: f64,
    },
    DoStep {
        slot: bool,
        at_time: bool,
        t: f64,
        h: f64,
    },
    GetState {
        slot: bool,
        reuse: Option<u8>,
    },
    SetState {
        slot: bool,
        state: u8,
    },
    FreeState {
        slot: bool,
        state: u8,
    },
    Serialize {
        slot: bool,
        state: u8,
        flip: Option<(u16, u8)>,
        to_other: bool,
    },
    Status {
        slot: bool,
        kind: i8,
    },
    NullArgs {
        slot: bool,
    },
}

struct World {
    c: [fmi2Component; 2],
    /// FMU state handles handed out, per instance (some freed: stale on purpose).
    states: [Vec<fmi2FMUstate>; 2],
}

const VARIABLES: &[Variable] = model::TABLE.variables;

fn vrs_of(raw: &[u8]) -> Vec<u32> {
    let n = VARIABLES.len() as u32;
    // Mostly valid references, some just past the end, some far out.
    raw.iter()
        .take(8)
        .map(|&b| {
            if b == 255 {
                u32::MAX
            } else {
                b as u32 % (n + 3)
            }
        })
        .collect()
}

/// Keeps a fuzz input fast: no mesh finer than 6 elements, internal step not below 1 ms,
/// finite step sizes of at most 0.5 s (non-positive, NaN, inf and "huge" — past 1e9 internal
/// steps, refused — are passed unchanged).
fn tame_integer(vr: u32, v: i32) -> i32 {
    let name = VARIABLES.get(vr as usize).map(|v| v.name);
    match name {
        Some("n_elements_length" | "n_elements_width" | "n_modes_length" | "n_modes_width") => {
            v % 7
        }
        _ => v,
    }
}

fn tame_real(vr: u32, v: f64) -> f64 {
    let name = VARIABLES.get(vr as usize).map(|v| v.name);
    match name {
        Some("max_internal_step") if v.is_finite() && v > 0.0 => v.max(1e-3),
        Some("n_elements_length" | "n_elements_width" | "n_modes_length" | "n_modes_width") => {
            v % 7.0
        }
        _ => v,
    }
}

fn tame_h(h: f64) -> f64 {
    if h.is_finite() && h > 0.5 && h < 1e12 {
        0.5 * h / (1.0 + h)
    } else {
        h
    }
}

fn valid(status: c_int) {
    assert!((0..=4).contains(&status), "status {status}");
}

impl World {
    fn comp(&self, slot: bool) -> fmi2Component {
        self.c[slot as usize]
    }

    fn state(&self, slot: bool, i: u8) -> fmi2FMUstate {
        let s = &self.states[slot as usize];
        if s.is_empty() {
            null_mut()
        } else {
            s[i as usize % s.len()]
        }
    }

    unsafe fn run(&mut self, op: Op) {
        unsafe {
            match op {
                Op::Instantiate {
                    slot,
                    good_guid,
                    fmu_type,
                    logging,
                } => {
                    self.free(slot);
                    let guid = if good_guid {
                        model::GUID.to_string()
                    } else {
                        "{bad}".into()
                    };
                    let c = harness::instantiate(&guid, fmu_type as c_int, logging);
                    if !c.is_null() {
                        harness::small_mesh(c);
                    }
                    self.c[slot as usize] = c;
                }
                Op::Free { slot } => self.free(slot),
                Op::Setup {
                    slot,
                    tol,
                    start,
                    stop,
                } => valid(fmi2SetupExperiment(
                    self.comp(slot),
                    tol.is_some() as c_int,
                    tol.unwrap_or(0.0),
                    start,
                    stop.is_some() as c_int,
                    stop.unwrap_or(0.0),
                )),
                Op::Enter { slot } => valid(fmi2EnterInitializationMode(self.comp(slot))),
                Op::Exit { slot } => valid(fmi2ExitInitializationMode(self.comp(slot))),
                Op::Terminate { slot } => valid(fmi2Terminate(self.comp(slot))),
                Op::Reset { slot } => {
                    let c = self.comp(slot);
                    valid(fmi2Reset(c));
                    if !c.is_null() {
                        harness::small_mesh(c);
                    }
                }
                Op::DebugLogging { slot, on, which } => {
                    let names = [c"logAll", c"logEvents", c"logStatusWarning", c"nonsense"];
                    let cat = names[which as usize % names.len()].as_ptr();
                    let n = (which / 4) as usize % 2;
                    valid(fmi2SetDebugLogging(self.comp(slot), on as c_int, n, &cat));
                }
                Op::SetReal { slot, vrs, values } => {
                    let vrs = vrs_of(&vrs);
                    let n = vrs.len().min(values.len());
                    let values: Vec<f64> = vrs
                        .iter()
                        .zip(&values)
                        .map(|(&r, &v)| tame_real(r, v))
                        .collect();
                    valid(fmi2SetReal(
                        self.comp(slot),
                        vrs.as_ptr(),
                        n,
                        values.as_ptr(),
                    ));
                }
                Op::SetInteger { slot, vrs, values } => {
                    let vrs = vrs_of(&vrs);
                    let n = vrs.len().min(values.len());
                    let values: Vec<i32> = vrs
                        .iter()
                        .zip(&values)
                        .map(|(&r, &v)| tame_integer(r, v))
                        .collect();
                    valid(fmi2SetInteger(
                        self.comp(slot),
                        vrs.as_ptr(),
                        n,
                        values.as_ptr(),
                    ));
                }
                Op::SetBoolean { slot, vrs, values } => {
                    let vrs = vrs_of(&vrs);
                    let n = vrs.len().min(values.len());
                    let values: Vec<c_int> = values.iter().map(|&v| v as c_int).collect();
                    valid(fmi2SetBoolean(
                        self.comp(slot),
                        vrs.as_ptr(),
                        n,
                        values.as_ptr(),
                    ));
                }
                Op::GetReal { slot, vrs } => {
                    let vrs = vrs_of(&vrs);
                    let mut out = vec![0.0; vrs.len()];
                    let s = fmi2GetReal(self.comp(slot), vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    valid(s);
                    if s == 0 {
                        assert!(
                            out.iter().all(|v| v.is_finite()),
                            "non-finite output {out:?}"
                        );
                    }
                }
                Op::GetInteger { slot, vrs } => {
                    let vrs = vrs_of(&vrs);
                    let mut out = vec![0; vrs.len()];
                    valid(fmi2GetInteger(
                        self.comp(slot),
                        vrs.as_ptr(),
                        vrs.len(),
                        out.as_mut_ptr(),
                    ));
                }
                Op::GetBoolean { slot, vrs } => {
                    let vrs = vrs_of(&vrs);
                    let mut out = vec![0; vrs.len()];
                    valid(fmi2GetBoolean(
                        self.comp(slot),
                        vrs.as_ptr(),
                        vrs.len(),
                        out.as_mut_ptr(),
                    ));
                }
                Op::InputDerivatives {
                    slot,
                    vr,
                    order,
                    value,
                } => {
                    let vrs = vrs_of(&[vr]);
                    let order = order as c_int;
                    // Keep ramps moderate so that a long run of steps stays fast and finite.
                    let value = if value.is_finite() {
                        value % 100.0
                    } else {
                        value
                    };
                    valid(fmi2SetRealInputDerivatives(
                        self.comp(slot),
                        vrs.as_ptr(),
                        1,
                        &order,
                        &value,
                    ));
                }
                Op::DoStep {
                    slot,
                    at_time,
                    t,
                    h,
                } => {
                    let c = self.comp(slot);
                    let mut now = t;
                    if at_time && !c.is_null() {
                        let k = flexplate::fmi2::FMI2_LAST_SUCCESSFUL_TIME;
                        let _ = fmi2GetRealStatus(c, k, &mut now);
                    }
                    valid(fmi2DoStep(c, now, tame_h(h), 1));
                }
                Op::GetState { slot, reuse } => {
                    let mut s = match reuse {
                        Some(i) => self.state(slot, i),
                        None => null_mut(),
                    };
                    let status = fmi2GetFMUstate(self.comp(slot), &mut s);
                    valid(status);
                    if status == 0 && reuse.is_none() {
                        self.states[slot as usize].push(s);
                    }
                }
                Op::SetState { slot, state } => {
                    valid(fmi2SetFMUstate(self.comp(slot), self.state(slot, state)));
                }
                Op::FreeState { slot, state } => {
                    let mut s = self.state(slot, state);
                    valid(fmi2FreeFMUstate(self.comp(slot), &mut s));
                }
                Op::Serialize {
                    slot,
                    state,
                    flip,
                    to_other,
                } => {
                    let c = self.comp(slot);
                    let s = self.state(slot, state);
                    let mut size = 0usize;
                    let status = fmi2SerializedFMUstateSize(c, s, &mut size);
                    valid(status);
                    if status != 0 {
                        return;
                    }
                    assert!(size < 1 << 24, "size {size}");
                    let mut buf = vec![0u8; size];
                    let st = fmi2SerializeFMUstate(c, s, buf.as_mut_ptr().cast(), size);
                    assert_eq!(st, 0);
                    if let Some((at, x)) = flip
                        && !buf.is_empty()
                    {
                        let i = at as usize % buf.len();
                        buf[i] ^= x;
                    }
                    let target = if to_other { !slot } else { slot };
                    let mut out: fmi2FMUstate = null_mut();
                    let st = fmi2DeSerializeFMUstate(
                        self.comp(target),
                        buf.as_ptr().cast(),
                        buf.len(),
                        &mut out,
                    );
                    valid(st);
                    if st == 0 {
                        self.states[target as usize].push(out);
                    }
                }
                Op::Status { slot, kind } => {
                    let c = self.comp(slot);
                    let (mut r, mut b, mut s) = (0.0, 0, 0);
                    valid(fmi2GetRealStatus(c, kind as c_int, &mut r));
                    valid(fmi2GetBooleanStatus(c, kind as c_int, &mut b));
                    valid(fmi2GetStatus(c, kind as c_int, &mut s));
                }
                Op::NullArgs { slot } => {
                    let c = self.comp(slot);
                    valid(fmi2GetReal(c, null(), 3, null_mut()));
                    valid(fmi2SetReal(c, null(), 0, null()));
                    valid(fmi2GetFMUstate(c, null_mut()));
                    valid(fmi2SerializedFMUstateSize(c, null_mut(), null_mut()));
                    valid(fmi2DeSerializeFMUstate(c, null(), 5, null_mut()));
                }
            }
        }
    }

    fn free(&mut self, slot: bool) {
        let c = std::mem::replace(&mut self.c[slot as usize], null_mut());
        // fmi2FreeInstance releases the states too.
        self.states[slot as usize].clear();
        unsafe { fmi2FreeInstance(c) };
    }
}

/// The target: the first 64 operations of `ops`, then both instances freed.
pub fn run(ops: Vec<Op>) {
    let mut w = World {
        c: [null_mut(); 2],
        states: [Vec::new(), Vec::new()],
    };
    for op in ops.into_iter().take(64) {
        unsafe { w.run(op) };
    }
    w.free(false);
    w.free(true);
}
