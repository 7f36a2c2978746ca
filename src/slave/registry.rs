//! The models this library exports, listed once (the `registry!` line at the end): the
//! slave of any of them ([`AnySlave`]), and how an ABI layer finds the model an importer names
//! by its GUID (FMI 2) or instantiation token (FMI 3), or words the refusal of an unknown one.
//! The ABI layers ask only this module, so they name no model.
//!
//! A model's identity is a fact of the model, kept by its adapter ([`Model::IDENTITY`]), as
//! each of the Reference-FMUs keeps its own in its `config.h`. Adding a model takes its
//! variable table (`variables/`), its adapter (a [`Model`] impl in `slave/`) and one line in
//! the list; outside the code, build.rs's `MODELS` renders its descriptions (and passes its
//! GUID and token to the adapter) and packaging/build_fmu.sh's `models` packages it.

use super::Names;
use super::lifecycle::Slave;
use super::log::Logger;
use super::models::{Identity, Model};
use crate::variables::ModelTable;

/// A model the ABI layers can instantiate.
pub struct Entry {
    pub identity: Identity,
    pub table: &'static ModelTable,
    instantiate: fn(&'static Names, &str, Option<&str>, Logger) -> AnySlave,
}

impl Entry {
    /// A new instance of the model (see [`Slave::new`]).
    pub fn instantiate(
        &self,
        names: &'static Names,
        name: &str,
        resource_location: Option<&str>,
        logger: Logger,
    ) -> AnySlave {
        (self.instantiate)(names, name, resource_location, logger)
    }
}

fn instantiate<M: Model>(
    names: &'static Names,
    name: &str,
    resource_location: Option<&str>,
    logger: Logger,
) -> AnySlave
where
    AnySlave: From<Slave<M>>,
{
    Slave::<M>::new(names, name, resource_location, logger).into()
}

/// The model whose FMI 2 `guid` is `guid`; else the refusal, naming every model's.
pub fn by_guid(guid: &str) -> Result<&'static Entry, String> {
    find(guid, |i| i.guid).ok_or_else(|| {
        format!(
            "wrong GUID {guid}: this binary belongs to the modelDescription.xml with guid {}",
            listed(|i| i.guid)
        )
    })
}

/// The model whose FMI 3 `instantiationToken` is `token`; else the refusal, naming every
/// model's.
pub fn by_token(token: &str) -> Result<&'static Entry, String> {
    find(token, |i| i.instantiation_token).ok_or_else(|| {
        format!(
            "wrong instantiationToken {token}: this binary belongs to the FMI 3 \
             modelDescription.xml with instantiationToken {}",
            listed(|i| i.instantiation_token)
        )
    })
}

fn find(value: &str, key: fn(&Identity) -> &'static str) -> Option<&'static Entry> {
    MODELS.iter().find(|e| key(&e.identity) == value)
}

/// "a (FlexPlate) or b (FlexSpacecraft)": every model's `key`, with its identifier.
fn listed(key: fn(&Identity) -> &'static str) -> String {
    let each: Vec<String> = MODELS
        .iter()
        .map(|e| format!("{} ({})", key(&e.identity), e.identity.model_identifier))
        .collect();
    match each.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// From the list of the models (`Variant(ModelType)`, the variant named as the model's
/// `modelIdentifier`): [`AnySlave`] with a variant each, [`MODELS`], and `each!`, which runs
/// one body on the slave of whichever model an [`AnySlave`] holds (the `$d` argument is a `$`,
/// for the inner macro's own metavariables).
macro_rules! registry {
    ($d:tt $($variant:ident($model:ty)),+ $(,)?) => {
        /// A slave of any model, picked at instantiation by the GUID or instantiation token:
        /// what the ABI layers hold. Every method forwards to the [`Slave`] of its model.
        // The variants differ in size (FlexPlate's inputs, outputs and plate are inline), but
        // an instance is one heap allocation of the ABI layer (`abi::boxed`): boxing a variant
        // would only add an indirection to every call.
        #[allow(clippy::large_enum_variant)]
        pub enum AnySlave {
            $($variant(Slave<$model>),)+
        }

        $(
            impl From<Slave<$model>> for AnySlave {
                fn from(s: Slave<$model>) -> Self {
                    AnySlave::$variant(s)
                }
            }
        )+

        /// Every model the library exports.
        pub static MODELS: &[Entry] = &[$(
            Entry {
                identity: <$model as Model>::IDENTITY,
                table: <$model as Model>::TABLE,
                instantiate: instantiate::<$model>,
            },
        )+];

        /// `$body` with `$s` bound to the slave of whichever model `$any` holds.
        macro_rules! each {
            ($d any:expr, $d s:ident => $d body:expr) => {
                match $d any {
                    $(AnySlave::$variant($d s) => $d body,)+
                }
            };
        }
    };
}

registry! {$
    FlexPlate(crate::Plate),
    FlexSpacecraft(crate::spacecraft::Spacecraft),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_variant_is_named_as_its_model_and_every_key_is_unique() {
        let names = ["FlexPlate", "FlexSpacecraft"];
        for (entry, name) in MODELS.iter().zip(names) {
            assert_eq!(entry.identity.model_identifier, name);
            assert_eq!(entry.table.model_identifier, name);
            let id = &entry.identity;
            assert!(std::ptr::eq(by_guid(id.guid).unwrap(), entry));
            assert!(std::ptr::eq(
                by_token(id.instantiation_token).unwrap(),
                entry
            ));
        }
        assert_eq!(MODELS.len(), names.len());
    }

    #[test]
    fn an_unknown_key_is_refused_naming_every_model() {
        let guid = by_guid("{nope}").err().unwrap();
        let token = by_token("{nope}").err().unwrap();
        for e in MODELS {
            let id = &e.identity;
            assert!(guid.contains(&format!("{} ({})", id.guid, id.model_identifier)));
            let named = format!("{} ({})", id.instantiation_token, id.model_identifier);
            assert!(token.contains(&named), "{token}");
        }
    }
}
