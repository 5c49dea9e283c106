//! Securing: the devices of a cargo item, the added device of a limits request, and the
//! safety factor of the direct checks.

use seafast_engine::cargo::Securing;
use seafast_engine::cargo::footprint::Footprint;
use seafast_engine::css::limits::DeviceTemplate;
use seafast_engine::quantities::{self, InvalidQuantity};
use seafast_engine::securing::device::{
    Device, DeviceAngles, DeviceField, DeviceGeometry, DeviceKind, Longitudinal, Transverse,
};

use crate::api::error::{Errors, Pointer};
use crate::api::wire::{DeviceAnglesInput, DeviceInput, SecuringInput, TransverseSideInput};

use super::{ValidAnalysis, coordinates, unique_ids};

/// Most securing devices of one cargo item.
const MAX_DEVICES_PER_CARGO: usize = 200;

/// The safety factor of the securing checks on direct loads: 1 to 10.
pub(super) fn safety_factor(errors: &mut Errors, pointer: &Pointer, value: f64) -> Option<f64> {
    errors.check(
        pointer,
        quantities::bounded(value, 10.0).and_then(|factor| {
            if factor < 1.0 {
                Err(InvalidQuantity::new("must be at least 1"))
            } else {
                Ok(factor)
            }
        }),
    )
}

/// Whether a cargo item has at most [`MAX_DEVICES_PER_CARGO`] devices; records an error at
/// `pointer/devices` if not.
pub(super) fn within_device_cap(
    errors: &mut Errors,
    pointer: &Pointer,
    securing: &SecuringInput,
) -> bool {
    let within = securing.devices.len() <= MAX_DEVICES_PER_CARGO;
    if !within {
        errors.push(
            &pointer.key("devices"),
            format!("must hold at most {MAX_DEVICES_PER_CARGO} devices"),
        );
    }
    within
}

/// A cargo item's devices on its `footprint`, with the safety factor of the direct checks
/// (None if that was rejected: its error is already recorded).
pub(super) fn securing(
    errors: &mut Errors,
    pointer: &Pointer,
    securing: &SecuringInput,
    footprint: &Footprint,
    safety_factor: Option<f64>,
) -> Option<Securing> {
    let devices_pointer = pointer.key("devices");
    unique_ids(
        errors,
        &devices_pointer,
        securing.devices.iter().map(|device| device.id.as_str()),
    );
    let devices: Vec<Option<Device>> = securing
        .devices
        .iter()
        .enumerate()
        .map(|(index, device)| {
            securing_device(errors, &devices_pointer.index(index), device, footprint)
        })
        .collect();
    let devices = devices.into_iter().collect::<Option<Vec<_>>>()?;
    Some(Securing {
        devices,
        safety_factor: safety_factor?,
    })
}

fn securing_device(
    errors: &mut Errors,
    pointer: &Pointer,
    device: &DeviceInput,
    footprint: &Footprint,
) -> Option<Device> {
    let geometry = match (&device.cargo_point_m, &device.deck_point_m, &device.angles) {
        (Some(cargo_point), Some(deck_point), None) => {
            let cargo_point = coordinates(errors, &pointer.key("cargo_point_m"), cargo_point);
            let deck_point = coordinates(errors, &pointer.key("deck_point_m"), deck_point);
            Some(DeviceGeometry::Points {
                cargo_point: cargo_point?,
                deck_point: deck_point?,
            })
        }
        (None, None, Some(angles)) => Some(DeviceGeometry::Angles(device_angles(angles))),
        (None, None, None) => errors.reject(
            pointer,
            "needs its geometry: cargo_point_m with deck_point_m, or angles",
        ),
        (Some(_), None, None) => errors.reject(
            &pointer.key("deck_point_m"),
            "is required with cargo_point_m",
        ),
        (None, Some(_), None) => errors.reject(
            &pointer.key("cargo_point_m"),
            "is required with deck_point_m",
        ),
        (_, _, Some(_)) => errors.reject(
            &pointer.key("angles"),
            "give either angles or cargo_point_m with deck_point_m, not both",
        ),
    };
    let strength = match (device.msl_kn, device.breaking_strength_kn, device.kind) {
        (Some(msl), None, None) => Some(Strength::Msl(msl)),
        (None, Some(breaking), Some(kind)) => Some(Strength::Breaking(breaking, kind.into())),
        (None, Some(_), None) => errors.reject(
            &pointer.key("kind"),
            "is required with breaking_strength_kn",
        ),
        (None, None, Some(_)) => errors.reject(
            &pointer.key("breaking_strength_kn"),
            "is required with kind",
        ),
        (None, None, None) => errors.reject(
            pointer,
            "needs its strength: msl_kn, or breaking_strength_kn with kind",
        ),
        (Some(_), _, _) => errors.reject(
            &pointer.key("msl_kn"),
            "give either msl_kn or breaking_strength_kn with kind, not both",
        ),
    };
    let built = match (strength?, geometry?) {
        (Strength::Msl(msl), geometry) => Device::new(msl, geometry, footprint),
        (Strength::Breaking(breaking, kind), geometry) => {
            Device::from_breaking_strength(breaking, kind, geometry, footprint)
        }
    };
    built
        .map_err(|error| {
            let angles = pointer.key("angles");
            let field = match error.field {
                DeviceField::Msl => pointer.key("msl_kn"),
                DeviceField::BreakingStrength => pointer.key("breaking_strength_kn"),
                DeviceField::CargoPoint => pointer.key("cargo_point_m"),
                DeviceField::DeckPoint => pointer.key("deck_point_m"),
                DeviceField::VerticalAngle => angles.key("vertical_deg"),
                DeviceField::HorizontalAngle => angles.key("horizontal_deg"),
                DeviceField::TippingLever => angles.key("tipping_lever_m"),
            };
            errors.push(&field, error.problem.message());
        })
        .ok()
}

/// How a device's strength is given.
enum Strength {
    Msl(f64),
    Breaking(f64, DeviceKind),
}

/// A device's angles as the engine takes them.
fn device_angles(angles: &DeviceAnglesInput) -> DeviceAngles {
    DeviceAngles {
        vertical_deg: angles.vertical_deg,
        horizontal_deg: angles.horizontal_deg,
        pulls_transverse: angles.pulls_toward.transverse.map(Transverse::from),
        pulls_longitudinal: angles.pulls_toward.longitudinal.map(Longitudinal::from),
        tipping_lever_m: angles.tipping_lever_m,
    }
}

pub(super) fn device_template(
    errors: &mut Errors,
    pointer: &Pointer,
    device: &DeviceInput,
    valid: &ValidAnalysis,
) -> Option<DeviceTemplate> {
    // Without angles the error is already recorded.
    let angles = device.angles.as_ref()?;
    let footprint = valid.cargo.first()?.footprint();
    // The template is mirrored to both sides, so its own side does not matter: it is checked
    // as pulling to one of them (its lever is about the edge opposite each copy's side).
    let mut sided = device.clone();
    if let Some(angles) = &mut sided.angles {
        angles.pulls_toward.transverse = Some(TransverseSideInput::Port);
    }
    let checked = securing_device(errors, pointer, &sided, footprint)?;
    Some(DeviceTemplate {
        msl: checked.msl(),
        angles: DeviceAngles {
            pulls_transverse: None,
            ..device_angles(angles)
        },
    })
}
