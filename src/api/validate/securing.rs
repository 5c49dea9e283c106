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

#[cfg(test)]
mod tests {
    use serde_json::{Value, json};

    use seafast_engine::ShipPoint;
    use seafast_engine::quantities::Dimension;

    use super::super::testing::{error, run, wire};
    use super::*;

    /// The 2 m × 2 m footprint of a cargo item centred on the origin, on the deck at z = 0.
    fn footprint() -> Footprint {
        let side = Dimension::new(2.0).unwrap();
        Footprint::new(ShipPoint::origin(), side, side)
    }

    /// A device given by angles, pulling toward port, with `strength` merged in.
    fn by_angles(strength: Value) -> Value {
        let mut device = json!({"id": "l1", "angles": {"vertical_deg": 30.0, "horizontal_deg": 0.0,
            "pulls_toward": {"transverse": "port"}}});
        device
            .as_object_mut()
            .unwrap()
            .extend(strength.as_object().unwrap().clone());
        device
    }

    /// The device validated as `/devices/0`.
    fn validate(device: Value) -> (Option<Device>, Vec<(String, String)>) {
        let device: DeviceInput = wire(device);
        run(|errors| {
            let root = Pointer::root();
            let devices = root.key("devices");
            securing_device(errors, &devices.index(0), &device, &footprint())
        })
    }

    #[test]
    fn the_safety_factor_is_between_1_and_10() {
        let root = Pointer::root();
        let pointer = root.key("safety_factor");
        let (factor, errors) = run(|errors| safety_factor(errors, &pointer, 1.5));
        assert_eq!((factor, errors), (Some(1.5), vec![]));
        let (factor, errors) = run(|errors| safety_factor(errors, &pointer, 0.5));
        assert_eq!(factor, None);
        assert_eq!(errors, [error("/safety_factor", "must be at least 1")]);
        let (_, errors) = run(|errors| safety_factor(errors, &pointer, 11.0));
        assert_eq!(
            errors,
            [error("/safety_factor", "must be between -10 and 10")]
        );
    }

    #[test]
    fn a_cargo_item_holds_at_most_200_devices() {
        let devices = |count: usize| -> SecuringInput {
            wire(json!({"devices": vec![json!({"id": "d"}); count]}))
        };
        let root = Pointer::root();
        let pointer = root.key("securing");
        let (within, errors) =
            run(|errors| within_device_cap(errors, &pointer, &devices(MAX_DEVICES_PER_CARGO)));
        assert!(within);
        assert_eq!(errors, []);
        let (within, errors) =
            run(|errors| within_device_cap(errors, &pointer, &devices(MAX_DEVICES_PER_CARGO + 1)));
        assert!(!within);
        assert_eq!(
            errors,
            [error("/securing/devices", "must hold at most 200 devices")]
        );
    }

    #[test]
    fn a_device_needs_a_strength_and_a_geometry() {
        let (device, errors) = validate(json!({"id": "l1"}));
        assert!(device.is_none());
        assert_eq!(
            errors,
            [
                error(
                    "/devices/0",
                    "needs its geometry: cargo_point_m with deck_point_m, or angles"
                ),
                error(
                    "/devices/0",
                    "needs its strength: msl_kn, or breaking_strength_kn with kind"
                ),
            ]
        );
    }

    #[test]
    fn half_a_pair_points_at_the_missing_half() {
        let point = json!({"x": 0.0, "y": 1.0, "z": 1.0});
        let (_, errors) =
            validate(json!({"id": "l1", "cargo_point_m": point, "breaking_strength_kn": 100.0}));
        assert_eq!(
            errors,
            [
                error("/devices/0/deck_point_m", "is required with cargo_point_m"),
                error("/devices/0/kind", "is required with breaking_strength_kn"),
            ]
        );
        let (_, errors) = validate(json!({"id": "l1", "deck_point_m": point, "kind": "chains"}));
        assert_eq!(
            errors,
            [
                error("/devices/0/cargo_point_m", "is required with deck_point_m"),
                error("/devices/0/breaking_strength_kn", "is required with kind"),
            ]
        );
    }

    #[test]
    fn two_ways_of_giving_one_thing_are_refused() {
        let mut device = by_angles(json!({"msl_kn": 50.0, "breaking_strength_kn": 100.0}));
        device["cargo_point_m"] = json!({"x": 0.0, "y": 1.0, "z": 1.0});
        device["deck_point_m"] = json!({"x": 0.0, "y": 3.0, "z": 0.0});
        let (_, errors) = validate(device);
        assert_eq!(
            errors,
            [
                error(
                    "/devices/0/angles",
                    "give either angles or cargo_point_m with deck_point_m, not both"
                ),
                error(
                    "/devices/0/msl_kn",
                    "give either msl_kn or breaking_strength_kn with kind, not both"
                ),
            ]
        );
    }

    #[test]
    fn a_device_by_msl_or_by_breaking_strength_passes() {
        let (device, errors) = validate(by_angles(json!({"msl_kn": 50.0})));
        assert_eq!(errors, []);
        assert_eq!(device.expect("a valid device").msl(), 50.0);
        // Table 1: chains are rated at 50 % of their breaking strength.
        let (device, errors) = validate(by_angles(
            json!({"breaking_strength_kn": 200.0, "kind": "chains"}),
        ));
        assert_eq!(errors, []);
        assert_eq!(device.expect("a valid device").msl(), 100.0);
    }

    #[test]
    fn a_device_by_points_passes() {
        // From the port edge of the footprint's top down to the deck 2 m further to port.
        let (device, errors) = validate(json!({"id": "l1", "msl_kn": 50.0,
            "cargo_point_m": {"x": 0.0, "y": 1.0, "z": 2.0},
            "deck_point_m": {"x": 0.0, "y": 3.0, "z": 0.0}}));
        assert_eq!(errors, []);
        let device = device.expect("a valid device");
        // 2 m down over 2 m across: 45° to the deck, in a transverse plane.
        assert!((device.vertical_angle() - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
        assert!(device.horizontal_angle().abs() < 1e-12);
        assert_eq!(device.pulls_transverse(), Some(Transverse::Port));
    }

    #[test]
    fn the_engine_angles_follow_the_wire_angles() {
        let angles: DeviceAnglesInput = wire(json!({"vertical_deg": 30.0, "horizontal_deg": 20.0,
            "pulls_toward": {"transverse": "starboard", "longitudinal": "aft"},
            "tipping_lever_m": 1.5}));
        assert_eq!(
            device_angles(&angles),
            DeviceAngles {
                vertical_deg: 30.0,
                horizontal_deg: 20.0,
                pulls_transverse: Some(Transverse::Starboard),
                pulls_longitudinal: Some(Longitudinal::Aft),
                tipping_lever_m: Some(1.5),
            }
        );
    }

    #[test]
    fn device_ids_are_unique_within_a_cargo_item() {
        let device = by_angles(json!({"msl_kn": 50.0}));
        let given: SecuringInput = wire(json!({"devices": [device, device]}));
        let root = Pointer::root();
        let pointer = root.key("securing");
        let (built, errors) =
            run(|errors| securing(errors, &pointer, &given, &footprint(), Some(1.5)));
        assert!(built.is_some());
        assert_eq!(
            errors,
            [error(
                "/securing/devices/1/id",
                "duplicates the id of /securing/devices/0/id"
            )]
        );
        // A rejected safety factor (already reported) leaves no securing to build.
        let given: SecuringInput = wire(json!({"devices": [by_angles(json!({"msl_kn": 50.0}))]}));
        let (built, errors) = run(|errors| securing(errors, &pointer, &given, &footprint(), None));
        assert!(built.is_none());
        assert_eq!(errors, []);
    }
}
