//! Getting and setting values by value reference: a row of the model's table, its slot
//! ([`super::values`]) saying which input, parameter or output it is. The whole of a call is
//! checked before anything changes; outputs are computed when read, by group, and cached until
//! the model changes.

use super::fault::{CallResult, Fault, Outcome, fail};
use super::lifecycle::Slave;
use super::models::Model;
use super::values::Slot;
use crate::error::Error;
use crate::groups::Groups;
use crate::variables::{ArrayVariable, Dimension, Variable};

/// A slot of the model `M`.
pub type SlotOf<M> = Slot<<M as Model>::Param, <M as Model>::Output>;

/// The variable and slot of a value reference of the model `M`.
#[inline]
pub fn lookup_in<M: Model>(vr: u32) -> Result<(&'static Variable, SlotOf<M>), Fault> {
    let variables = M::TABLE.variables;
    match (variables.get(vr as usize), M::SLOTS.get(vr as usize)) {
        (Some(v), Some(&slot)) => Ok((v, slot)),
        _ => Err(Fault::error(format!(
            "unknown value reference {vr} (this FMU has 0..{})",
            variables.len() - 1
        ))),
    }
}

/// The array output of a value reference of `M` (FMI 3.0 only: the value references after
/// the table's rows), with its index in the table's arrays.
pub fn array_of_in<M: Model>(vr: u32) -> Option<(usize, &'static ArrayVariable)> {
    let index = vr.checked_sub(M::TABLE.array_value_reference(0))? as usize;
    M::TABLE.arrays.get(index).map(|a| (index, a))
}

/// The dimensions of `array` with the parameters `p` (its structural parameters' values).
pub fn array_dimensions<M: Model>(p: &M::Params, array: &ArrayVariable) -> Vec<usize> {
    array
        .dimensions
        .iter()
        .map(|d| match *d {
            Dimension::Fixed(n) => n as usize,
            Dimension::Parameter(name) => {
                let Some(Slot::Parameter(which)) = M::TABLE.index_of(name).map(|r| M::SLOTS[r])
                else {
                    unreachable!("a Dimension names a parameter of the table (tested)")
                };
                M::parameter(p, which) as usize
            }
        })
        .collect()
}

/// `value`, the output `vr` of `M`, unless it is not finite: finite inputs and parameters can
/// still overflow (ω = 1e190 squares to inf), and a silent NaN or inf is never handed out.
fn finite_output<M: Model>(vr: u32, value: f64) -> CallResult<f64> {
    if value.is_finite() {
        return Ok(value);
    }
    fail(format!(
        "output {} = {value} is not finite: the inputs or parameters are too large for the \
         model (they overflow double precision)",
        M::TABLE.variables[vr as usize].name
    ))
}

impl<M: Model> Slave<M> {
    /// Values of `vrs` as f64 (Boolean 0/1, Enumeration 1-based), each variable first passed
    /// to `check` (the ABI layer's type rule); a refused call reads nothing. `put(k, value)`
    /// receives the k-th value. The outputs' groups not cached are computed once for the call.
    pub fn get_values(
        &mut self,
        vrs: &[u32],
        check: impl Fn(&Variable) -> CallResult<()>,
        mut put: impl FnMut(usize, f64),
    ) -> CallResult {
        let wanted = Self::groups_to_read(vrs, check)?;
        if !wanted.is_empty() {
            self.compute_outputs(wanted)?;
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let value = match M::SLOTS[vr as usize] {
                Slot::Input(i) => self.inputs.as_ref()[i],
                Slot::Parameter(which) => M::parameter(&self.params, which),
                Slot::Output(which) => finite_output::<M>(vr, M::output(&self.cached, which))?,
            };
            put(k, value);
        }
        Ok(Outcome::Ok)
    }

    /// Checks the value references of a get (known, and of a type `check` accepts); the groups
    /// of the outputs among them.
    fn groups_to_read(
        vrs: &[u32],
        check: impl Fn(&Variable) -> CallResult<()>,
    ) -> CallResult<Groups> {
        let mut wanted = Groups::NONE;
        for &vr in vrs {
            let (v, slot) = lookup_in::<M>(vr)?;
            check(v)?;
            if let Slot::Output(which) = slot {
                wanted = wanted | M::group(which);
            }
        }
        Ok(wanted)
    }

    /// Caches the outputs of `wanted` for the model brought up to date (when frozen: as it
    /// is): those groups not cached since the model last changed.
    fn compute_outputs(&mut self, wanted: Groups) -> CallResult<()> {
        self.model_to_read("outputs")?; // forgets the cached outputs if the model changes
        let missing = wanted.without(self.cached_groups);
        if let Some(model) = &self.model
            && !missing.is_empty()
        {
            model.outputs_into(missing, &mut self.cached);
            self.cached_groups = self.cached_groups | missing;
        }
        Ok(())
    }

    /// The number of values of the array output `M::TABLE.arrays[index]` with the current parameters.
    pub fn array_len(&self, index: usize) -> usize {
        array_dimensions::<M>(&self.params, &M::TABLE.arrays[index])
            .iter()
            .product()
    }

    /// The values of the array output `M::TABLE.arrays[index]` (row-major, as FMI 3.0 serializes
    /// arrays) into `out`.
    pub fn get_array(&mut self, index: usize, out: &mut Vec<f64>) -> CallResult {
        self.model_to_read("outputs")?.array_into(index, out);
        let name = M::TABLE.arrays[index].name;
        if out.len() != self.array_len(index) {
            return fail(format!(
                "{} has {} values, but its dimensions give {}",
                name,
                out.len(),
                self.array_len(index)
            ));
        }
        if let Some(bad) = out.iter().find(|v| !v.is_finite()) {
            return fail(format!(
                "output {name} has a value {bad} that is not finite"
            ));
        }
        Ok(Outcome::Ok)
    }

    /// Sets `vrs` to `values` (as f64, Boolean 0/1), each variable first passed to `check`.
    /// Checks every value before storing any, so a refused call changes nothing.
    pub fn set_values(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        check: impl Fn(&Variable) -> CallResult<()>,
    ) -> CallResult {
        let initializing = self.initializing();
        // Parameters are copied only when the call sets one: a master sets inputs every step.
        let mut params: Option<M::Params> = None;
        let mut inputs = self.inputs;
        for (&vr, &value) in vrs.iter().zip(values) {
            let (v, slot) = lookup_in::<M>(vr)?;
            check(v)?;
            match slot {
                Slot::Output(_) => {
                    return fail(format!("{} is an output and cannot be set", v.name));
                }
                Slot::Parameter(_) if !initializing => {
                    return fail(format!(
                        "parameter {} has variability \"fixed\": set it before {} (or {} first)",
                        v.name, self.names.exit_initialization_mode, self.names.reset
                    ));
                }
                Slot::Parameter(which) => {
                    if !value.is_finite() {
                        return fail(format!(
                            "invalid parameter {} = {value}: must be a finite number",
                            v.name
                        ));
                    }
                    let params = params.get_or_insert_with(|| self.params.clone());
                    M::set_parameter(params, which, value)?;
                }
                Slot::Input(i) => {
                    if !value.is_finite() {
                        return Err(Error::InvalidInput {
                            name: v.name,
                            value,
                        }
                        .into());
                    }
                    inputs.as_mut()[i] = value;
                }
            }
        }
        if let Some(params) = params
            && params != self.params
        {
            self.params = params;
            self.dirty = true;
        }
        if inputs != self.inputs {
            self.inputs = inputs;
            self.dirty = true;
        }
        Ok(Outcome::Ok)
    }

    /// Rates of the inputs (order 1): they are ramped over the next steps. Higher
    /// orders are accepted and ignored (inputs inside a step are linear in time); they
    /// are returned, "name (order n)", for the ABI layer's warning. The whole call is checked
    /// before anything changes.
    pub fn set_input_rates(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult<Vec<String>> {
        let mut rates = self.rates;
        let mut ignored = Vec::new();
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let (v, slot) = lookup_in::<M>(vr)?;
            let Slot::Input(i) = slot else {
                return fail(format!("{} is not an input", v.name));
            };
            if order < 1 {
                return fail(format!(
                    "derivative order {order} of {}: the order must be at least 1",
                    v.name
                ));
            }
            if !value.is_finite() {
                return fail(format!(
                    "derivative of order {order} of input {} = {value}: must be a finite number",
                    v.name
                ));
            }
            if order == 1 {
                rates.as_mut()[i] = value;
            } else {
                ignored.push(format!("{} (order {order})", v.name));
            }
        }
        if rates != self.rates {
            self.rates = rates;
            self.dirty = true;
        }
        Ok(ignored)
    }

    /// dvUnknown = ∂(unknowns)/∂(knowns) · dvKnown at the current state and inputs (the
    /// outputs with respect to the inputs), exact ([`Model::output_derivative`]). Knowns must be
    /// inputs and unknowns outputs, in any number and order; a known listed twice adds its
    /// seeds. The whole call is checked before anything is written.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        derivative: &mut [f64],
    ) -> CallResult {
        let name = M::TABLE.model_identifier;
        let mut direction = M::Inputs::default();
        for (&vr, &dv) in knowns.iter().zip(seed) {
            let (v, slot) = lookup_in::<M>(vr)?;
            let Slot::Input(i) = slot else {
                return fail(format!(
                    "known {} is not an input: {name} provides the derivatives of its \
                     outputs with respect to its inputs",
                    v.name
                ));
            };
            if !dv.is_finite() {
                return fail(format!("dvKnown of {} = {dv}: must be finite", v.name));
            }
            direction.as_mut()[i] += dv;
        }
        for &vr in unknowns {
            let (v, slot) = lookup_in::<M>(vr)?;
            if !matches!(slot, Slot::Output(_)) {
                return fail(format!(
                    "unknown {} is not an output: {name} provides the derivatives of its \
                     outputs with respect to its inputs",
                    v.name
                ));
            }
        }
        // As for the getters: when frozen, the model as it is, nothing recomputed.
        let d = self
            .model_to_read("derivatives")?
            .output_derivative(&direction)?;
        for (out, &vr) in derivative.iter_mut().zip(unknowns) {
            if let Ok((_, Slot::Output(which))) = lookup_in::<M>(vr) {
                *out = M::output(&d, which);
            }
        }
        Ok(Outcome::Ok)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::slave::Phase;
    use crate::slave::fault::FaultKind;
    use crate::slave::tests::slave;

    fn any(_: &Variable) -> CallResult<()> {
        Ok(())
    }

    #[test]
    fn refused_multi_set_changes_nothing() {
        let (mut s, _) = slave();
        let before = s.inputs;
        let err = s.set_values(&[1, 2], &[3.0, f64::NAN], any).unwrap_err();
        assert_eq!(err.kind, FaultKind::Error);
        assert!(err.message.contains("omega_3"), "{err:?}");
        assert_eq!(s.inputs, before);
    }

    #[test]
    fn a_frozen_slave_reads_its_plate_as_it_is_until_a_state_or_reset() {
        let (mut s, _) = slave();
        let tip = [crate::variables::flexplate::index_of("tip_u3").unwrap() as u32];
        s.freeze();
        let err = s.get_values(&tip, any, |_, _| {}).unwrap_err();
        assert!(
            err.message
                .contains("no outputs: the error happened before the plate")
        );
        s.reset().unwrap();
        assert!(!s.frozen());
        s.enter_initialization_mode().unwrap();
        s.exit_initialization_mode().unwrap();
        let saved = s.get_state(0).unwrap();
        s.set_values(&[1], &[5.0], any).unwrap();
        s.freeze();
        // The input set before the freeze is not applied: the plate is as it was.
        let mut d = [f64::NAN];
        s.directional_derivative(&tip, &[1], &[1.0], &mut d)
            .unwrap();
        assert_eq!(d, [0.0]);
        s.set_state(saved).unwrap();
        assert!(!s.frozen());
        assert_eq!(s.phase(), Phase::Stepping);
    }
}
