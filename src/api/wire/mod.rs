//! Wire types: the JSON contract of the API, with a unit in every field name.
//!
//! Request types reject unknown fields, so a typo such as `mass_kg` is an error rather than a
//! silently ignored field; they are turned into engine types only by [`super::validate`].
//!
//! One file per feature: the request parts ([`ship`], [`cargo`], [`securing`], [`load_case`]),
//! one per endpoint ([`analyses`], [`accelerations`], [`limits`], [`rule_sets`], [`meta`]), and
//! [`convert`] for the conversions to and from engine values. Every type is re-exported here,
//! so `wire::X` names a type wherever it lives; the OpenAPI schema names are the type names and
//! do not depend on the file.

use std::fmt;
use std::marker::PhantomData;

use serde::de::value::MapAccessDeserializer;
use serde::de::{MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use utoipa::ToSchema;

/// A request type (struct or tagged union) read from a JSON object only.
///
/// serde's derive also reads a struct from an array of its field values in order
/// (`"center_m": [0, 0, 1]`), which the contract does not admit and the OpenAPI document does
/// not describe. Each request struct therefore derives its field reading with
/// `#[serde(remote = "Self")]` (an inherent `deserialize`), and [`from_objects_only!`] gives it
/// a `Deserialize` that asks for a map and hands that map to the derived reader.
trait FromFields<'de>: Sized {
    /// Reads the struct's fields from `fields`, a deserializer over one JSON object.
    fn from_fields<D: Deserializer<'de>>(fields: D) -> Result<Self, D::Error>;
}

/// Accepts a JSON object, and nothing else, for `T`.
struct ObjectVisitor<T>(PhantomData<T>);

impl<'de, T: FromFields<'de>> Visitor<'de> for ObjectVisitor<T> {
    type Value = T;

    fn expecting(&self, formatter: &mut fmt::Formatter) -> fmt::Result {
        formatter.write_str("an object")
    }

    fn visit_map<A: MapAccess<'de>>(self, fields: A) -> Result<T, A::Error> {
        T::from_fields(MapAccessDeserializer::new(fields))
    }
}

/// `impl From<from> for to`, variant by variant. The match is on the source, so a variant
/// added there without its counterpart is a compile error here, not a silent default.
macro_rules! enum_conversion {
    ($from:ty => $to:ty { $($a:ident => $b:ident),+ $(,)? }) => {
        impl From<$from> for $to {
            fn from(value: $from) -> Self {
                // An alias, because a `ty` fragment cannot be followed by `::Variant`.
                type Source = $from;
                match value {
                    $(Source::$a => Self::$b,)+
                }
            }
        }
    };
}

// Expanded in the feature files, hence the absolute paths.
macro_rules! from_objects_only {
    ($($wire:ident),+ $(,)?) => {$(
        impl<'de> $crate::api::wire::FromFields<'de> for $wire {
            fn from_fields<D: ::serde::Deserializer<'de>>(fields: D) -> Result<Self, D::Error> {
                $wire::deserialize(fields)
            }
        }

        impl<'de> ::serde::Deserialize<'de> for $wire {
            fn deserialize<D: ::serde::Deserializer<'de>>(
                deserializer: D,
            ) -> Result<Self, D::Error> {
                deserializer.deserialize_map($crate::api::wire::ObjectVisitor::<$wire>(
                    ::std::marker::PhantomData,
                ))
            }
        }
    )+};
}

// Declared after the macro, which they use.
pub mod accelerations;
pub mod analyses;
pub mod cargo;
pub mod convert;
pub mod elastic;
pub mod elastic_results;
pub mod limits;
pub mod load_case;
pub mod meta;
pub mod rule_sets;
pub mod securing;
pub mod ship;
pub mod spectral;
pub mod spectral_results;

pub use accelerations::*;
pub use analyses::*;
pub use cargo::*;
pub use elastic::*;
pub use elastic_results::*;
pub use limits::*;
pub use load_case::*;
pub use meta::*;
pub use rule_sets::*;
pub use securing::*;
pub use ship::*;
pub use spectral::*;
pub use spectral_results::*;

from_objects_only!(Coordinates);

/// A point or vector in ship axes: x forward, y to port, z up. The unit is in the name of
/// the field that holds it (`center_m`, `force_kn`, …).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(remote = "Self")]
#[serde(deny_unknown_fields)]
pub struct Coordinates {
    /// Forward component.
    pub x: f64,
    /// Port component.
    pub y: f64,
    /// Upward component.
    pub z: f64,
}

// `remote = "Self"` makes the derived writer inherent too; this is the trait's face of it.
impl Serialize for Coordinates {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        Coordinates::serialize(self, serializer)
    }
}
