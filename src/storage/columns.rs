//! Column types the `Any` driver does not decode itself: JSON kept as TEXT, and flags kept as
//! the integers 0 and 1 (both backends store them so).

use profeasm_core::domain::{Keyframe, Name};
use serde::Serialize;
use sqlx::any::AnyTypeInfo;
use sqlx::error::BoxDynError;
use sqlx::{Any, Decode, Type, ValueRef};
use std::collections::BTreeMap;

/// A JSON TEXT column as read, NULL included; a row field decodes from it with
/// `#[sqlx(try_from = "JsonText")]` (the types that may are listed below).
pub struct JsonText(Option<String>);

impl Type<Any> for JsonText {
    fn type_info() -> AnyTypeInfo {
        <String as Type<Any>>::type_info()
    }

    fn compatible(ty: &AnyTypeInfo) -> bool {
        <String as Type<Any>>::compatible(ty)
    }
}

impl<'r> Decode<'r, Any> for JsonText {
    fn decode(value: <Any as sqlx::Database>::ValueRef<'r>) -> Result<Self, BoxDynError> {
        if value.is_null() {
            return Ok(JsonText(None));
        }
        Ok(JsonText(Some(<String as Decode<'r, Any>>::decode(value)?)))
    }
}

/// The JSON text a [`JsonText`] column stores for a value.
pub fn json_text(value: &impl Serialize) -> String {
    serde_json::to_string(value).expect("the stored types serialize to JSON")
}

/// `TryFrom<JsonText>` for each type a JSON column holds: a NULL is an error unless the type
/// is an `Option`.
macro_rules! from_json_text {
    ($($required:ty),* ; $($nullable:ty),*) => {
        $(impl TryFrom<JsonText> for $required {
            type Error = String;
            fn try_from(column: JsonText) -> Result<Self, String> {
                let text = column.0.ok_or("NULL in a JSON column that must hold a value")?;
                serde_json::from_str(&text).map_err(|e| format!("invalid stored JSON: {e}"))
            }
        })*
        $(impl TryFrom<JsonText> for Option<$nullable> {
            type Error = String;
            fn try_from(column: JsonText) -> Result<Self, String> {
                column
                    .0
                    .map(|text| serde_json::from_str(&text))
                    .transpose()
                    .map_err(|e| format!("invalid stored JSON: {e}"))
            }
        })*
    };
}

from_json_text!(Vec<Name>, Vec<String>, Vec<i64>, serde_json::Value; Vec<Keyframe>, BTreeMap<String, f64>, serde_json::Value, super::jobs::StorageWait);

/// A flag column (0 or 1); a row field decodes from it with `#[sqlx(try_from = "Flag")]`.
#[derive(sqlx::Type)]
#[sqlx(transparent)]
pub struct Flag(i64);

impl TryFrom<Flag> for bool {
    type Error = String;

    fn try_from(Flag(value): Flag) -> Result<Self, String> {
        match value {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(format!("{other} in a flag column (0 or 1)")),
        }
    }
}
