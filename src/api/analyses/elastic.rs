//! The elastic blocks of the answer (`docs/elastic-securing.md` §7), built from the engine's
//! solutions: `results[].elastic` by [`result_block`], `summary[].elastic` by
//! [`summary_block`]. Both are pure: the same solutions give the same blocks, in the
//! arrangement's orders.
//!
//! The engine works in m and kN/m, the wire in mm and kN/mm (§1.3); forces (kN), moments
//! (kN·m), rotations (rad), lengths of devices (m) and pressures (kN/m² = kPa) pass unchanged.
//! Nothing is rounded.

use std::cmp::Reverse;

use seafast_engine::ShipVector;
use seafast_engine::securing::elastic::{
    DeviceState, Diagnostics, Displacement, DisplacementSummary, ElasticArrangement, ElasticDevice,
    ElementKind, ElementRef, Escape, Iterations, RestOutcome, Settled, Solution, SolutionName,
    Status, Stopper, StopperState, Support, SupportState, Warning, WarningCode,
};

use crate::api::wire::convert::MM_PER_M;
use crate::api::wire::{
    CheckComparisonOutput, Coordinates, ElasticArrangementDeviceOutput, ElasticArrangementOutput,
    ElasticArrangementStopperOutput, ElasticArrangementSupportOutput, ElasticComparisonsOutput,
    ElasticDeviceEnvelopeOutput, ElasticDeviceOutput, ElasticDiagnosticsOutput,
    ElasticDisplacementOutput, ElasticEscapeOutput, ElasticGoverningElementOutput,
    ElasticGoverningOutput, ElasticGoverningSolutionOutput, ElasticIterationsOutput,
    ElasticMotionOutput, ElasticNotHeldOutput, ElasticRestDeviceOutput, ElasticRestOutput,
    ElasticRestStopperOutput, ElasticRestSupportOutput, ElasticResultOutput,
    ElasticSlipOffsetOutput, ElasticSolutionNameOutput, ElasticSolutionOutput,
    ElasticStopperEnvelopeOutput, ElasticStopperOutput, ElasticSummaryOutput,
    ElasticSupportEnvelopeOutput, ElasticSupportOutput, ElasticWarningOutput,
    ElasticWayComparisonOutput, SecuringCheckComparisonsOutput,
};

/// A length in m, in the wire's mm.
fn mm(metres: f64) -> f64 {
    metres * MM_PER_M
}

/// A displacement vector in m, in the wire's mm.
fn mm_vector(metres: ShipVector) -> Coordinates {
    (metres * MM_PER_M).into()
}

/// A stiffness in kN/m, in the wire's kN/mm.
fn kn_per_mm(kn_per_m: f64) -> f64 {
    kn_per_m / MM_PER_M
}

/// `results[].elastic` of one result (§7.1–§7.3): `solutions` are its solutions in order (one
/// `direct`, or the four of `css_loads`), solved by `settled`, whose rest stage every result
/// of the item repeats.
pub(super) fn result_block(
    settled: &Settled<'_>,
    solutions: &[(SolutionName, Solution)],
) -> ElasticResultOutput {
    let arrangement = settled.arrangement();
    let options = arrangement.options();
    let solved = || solutions.iter().map(|(_, solution)| solution);
    ElasticResultOutput {
        status: worst(solved()).into(),
        passes: solved().all(|solution| solution.passes),
        allowable: options.allowable.into(),
        safety_factor: options.safety_factor.get(),
        friction: options.friction.into(),
        pretension_reference: options.pretension_reference.into(),
        governing: result_governing(arrangement, solutions),
        rest: settled.rest().map(|rest| rest_output(arrangement, rest)),
        solutions: solutions
            .iter()
            .map(|(name, solution)| solution_output(arrangement, *name, solution))
            .collect(),
    }
}

/// `summary[].elastic` of one cargo item (§7.4): `per_result` gives each of its results'
/// label and solutions, in result order; `rigid` is the item's `summary[].securing`, whose
/// slide and tip checks the comparison copies (`None` where the item has none).
pub(super) fn summary_block(
    arrangement: &ElasticArrangement,
    per_result: &[(&str, &[(SolutionName, Solution)])],
    rigid: Option<&SecuringCheckComparisonsOutput>,
) -> ElasticSummaryOutput {
    let solutions: Vec<Located<'_>> = per_result
        .iter()
        .flat_map(|&(label, solutions)| {
            solutions.iter().map(move |(name, solution)| Located {
                label,
                name: *name,
                solution,
            })
        })
        .collect();
    let (held, not_held): (Vec<Located<'_>>, Vec<Located<'_>>) = solutions
        .iter()
        .partition(|located| located.solution.status == Status::Held);
    ElasticSummaryOutput {
        status: worst(solutions.iter().map(|located| located.solution)).into(),
        passes: solutions.iter().all(|located| located.solution.passes),
        not_held: not_held
            .iter()
            .map(|located| ElasticNotHeldOutput {
                label: located.label.to_owned(),
                solution: located.name.into(),
                status: located.solution.status.into(),
                reason: located.solution.reason.map(Into::into),
            })
            .collect(),
        devices: enumerated(arrangement.devices(), |index, device| {
            device_envelope(arrangement, device, index, &held)
        }),
        supports: enumerated(arrangement.supports(), |index, support| {
            support_envelope(support, index, &held)
        }),
        stoppers: enumerated(arrangement.stoppers(), |index, stopper| {
            stopper_envelope(stopper, index, &held)
        }),
        comparison: comparison(arrangement, &solutions, rigid),
        arrangement: arrangement_output(arrangement),
    }
}

/// A solution with what refers to it in the summary: its result's label and its name.
#[derive(Debug, Clone, Copy)]
struct Located<'a> {
    label: &'a str,
    name: SolutionName,
    solution: &'a Solution,
}

/// The worst status (§7.1: the engine's order runs from best to worst); `Held` for none,
/// since nothing then fails to hold.
fn worst<'a>(solutions: impl Iterator<Item = &'a Solution>) -> Status {
    solutions
        .map(|solution| solution.status)
        .max()
        .unwrap_or(Status::Held)
}

/// The first item with the greatest key: a later one replaces it only when its key is
/// strictly greater, so ties go to the first (§7.1, §7.4).
fn first_greatest<T, K: PartialOrd>(
    items: impl IntoIterator<Item = T>,
    key: impl Fn(&T) -> K,
) -> Option<T> {
    items.into_iter().fold(None, |best, item| match best {
        Some(best) if key(&item) <= key(&best) => Some(best),
        _ => Some(item),
    })
}

/// One row per element, each from the element and its state: the engine lists both in the
/// arrangement's order.
fn rows<E, S, R>(elements: &[E], states: &[S], row: impl Fn(&E, &S) -> R) -> Vec<R> {
    elements
        .iter()
        .zip(states)
        .map(|(element, state)| row(element, state))
        .collect()
}

/// One row per element, each from its index and the element.
fn enumerated<E, R>(elements: &[E], row: impl Fn(usize, &E) -> R) -> Vec<R> {
    elements
        .iter()
        .enumerate()
        .map(|(index, element)| row(index, element))
        .collect()
}

/// The id of an element of `arrangement`.
fn element_id(arrangement: &ElasticArrangement, element: ElementRef) -> &str {
    match element.kind {
        ElementKind::Device => arrangement.devices()[element.index].id(),
        ElementKind::Support => arrangement.supports()[element.index].id(),
        ElementKind::Stopper => arrangement.stoppers()[element.index].id(),
    }
}

/// CS = MSL / safety factor of a device, in kN.
fn calculated_strength(arrangement: &ElasticArrangement, device: &ElasticDevice) -> f64 {
    device.msl() / arrangement.options().safety_factor.get()
}

/// The most utilised device or stopper over the held solutions of a result, the first of
/// equals: each solution's own governing element already prefers the first of its equals.
fn result_governing(
    arrangement: &ElasticArrangement,
    solutions: &[(SolutionName, Solution)],
) -> Option<ElasticGoverningOutput> {
    let allowable = arrangement.options().allowable;
    let governing = solutions
        .iter()
        .filter_map(|(name, solution)| Some((*name, solution.governing(allowable)?)));
    let (name, governing) = first_greatest(governing, |(_, governing)| governing.utilization)?;
    Some(ElasticGoverningOutput {
        solution: name.into(),
        element: ElasticGoverningElementOutput::of(governing.element.kind)?,
        id: element_id(arrangement, governing.element).to_owned(),
        utilization: governing.utilization,
    })
}

/// The rest stage (§7.3).
fn rest_output(arrangement: &ElasticArrangement, rest: &RestOutcome) -> ElasticRestOutput {
    ElasticRestOutput {
        status: rest.status.into(),
        reason: rest.reason.map(Into::into),
        escape: rest.escape.as_ref().map(escape_output),
        translation_mm: mm_vector(rest.displacement.translation),
        rotation_rad: rest.displacement.rotation.into(),
        devices: rows(
            arrangement.devices(),
            &rest.device_tensions,
            |device, &tension| ElasticRestDeviceOutput {
                id: device.id().to_owned(),
                tension_kn: tension,
            },
        ),
        supports: rows(arrangement.supports(), &rest.supports, |support, state| {
            ElasticRestSupportOutput {
                id: support.id().to_owned(),
                normal_force_kn: state.normal_force,
                pressure_kpa: state.pressure,
                friction_force_kn: state.friction_force.into(),
                slipping: state.slipping,
            }
        }),
        stoppers: rows(arrangement.stoppers(), &rest.stoppers, |stopper, state| {
            ElasticRestStopperOutput {
                id: stopper.id().to_owned(),
                force_kn: state.force,
            }
        }),
        residual_force_kn: rest.residual_force.into(),
        residual_moment_knm: rest.residual_moment.into(),
        regularization_share: rest.regularization_share,
        iterations: iterations_output(rest.iterations),
    }
}

/// One solution (§7.2).
fn solution_output(
    arrangement: &ElasticArrangement,
    name: SolutionName,
    solution: &Solution,
) -> ElasticSolutionOutput {
    ElasticSolutionOutput {
        name: name.into(),
        force_kn: solution.load.force.into(),
        moment_about_cog_knm: solution.load.moment.into(),
        status: solution.status.into(),
        reason: solution.reason.map(Into::into),
        escape: solution.escape.as_ref().map(escape_output),
        passes: solution.passes,
        displacement: solution.displacement.as_ref().map(displacement_output),
        devices: rows(arrangement.devices(), &solution.devices, device_output),
        supports: rows(arrangement.supports(), &solution.supports, support_output),
        stoppers: rows(arrangement.stoppers(), &solution.stoppers, stopper_output),
        all_supports_slipping: solution.all_supports_slipping,
        lifted_supports: solution.lifted_supports,
        warnings: solution.warnings.iter().map(warning_output).collect(),
        diagnostics: diagnostics_output(arrangement, &solution.diagnostics),
    }
}

/// The escape of a mechanism: a unit vector of §6.2, so its translation stays in m.
fn escape_output(escape: &Escape) -> ElasticEscapeOutput {
    ElasticEscapeOutput {
        mode: escape.mode.into(),
        translation_m: escape.translation.into(),
        rotation_rad: escape.rotation.into(),
    }
}

/// The movement from rest.
fn displacement_output(displacement: &DisplacementSummary) -> ElasticDisplacementOutput {
    ElasticDisplacementOutput {
        translation_mm: mm_vector(displacement.from_rest.translation),
        rotation_rad: displacement.from_rest.rotation.into(),
        max_point_displacement_mm: mm(displacement.max_point_displacement),
        rotation_angle_rad: displacement.rotation_angle,
    }
}

/// A displacement q from the geometry of the request.
fn motion_output(displacement: &Displacement) -> ElasticMotionOutput {
    ElasticMotionOutput {
        translation_mm: mm_vector(displacement.translation),
        rotation_rad: displacement.rotation.into(),
    }
}

/// A device row of a solution.
fn device_output(device: &ElasticDevice, state: &DeviceState) -> ElasticDeviceOutput {
    ElasticDeviceOutput {
        id: device.id().to_owned(),
        tension_kn: state.tension,
        pretension_kn: state.pretension,
        elongation_mm: mm(state.elongation),
        strain: state.strain,
        stiffness_kn_per_mm: kn_per_mm(state.stiffness),
        msl_kn: state.msl,
        cs_kn: state.cs,
        utilization_msl: state.utilization_msl,
        utilization_cs: state.utilization_cs,
        slack: state.slack,
        holds: state.holds,
        displacement_to_msl_mm: mm(state.displacement_to_msl),
    }
}

/// A support row of a solution.
fn support_output(support: &Support, state: &SupportState) -> ElasticSupportOutput {
    ElasticSupportOutput {
        id: support.id().to_owned(),
        normal_force_kn: state.normal_force,
        pressure_kpa: state.pressure,
        lifted: state.lifted,
        gap_mm: mm(state.gap),
        friction_force_kn: state.friction_force.into(),
        friction_utilization: state.friction_utilization,
        slipping: state.slipping,
    }
}

/// A stopper row of a solution.
fn stopper_output(stopper: &Stopper, state: &StopperState) -> ElasticStopperOutput {
    ElasticStopperOutput {
        id: stopper.id().to_owned(),
        force_kn: state.force,
        capacity_kn: state.capacity,
        utilization: state.utilization,
        engaged: state.engaged,
        gap_mm: mm(state.gap),
        holds: state.holds,
    }
}

/// The diagnostics of a solution; slip offsets are named by their support's id.
fn diagnostics_output(
    arrangement: &ElasticArrangement,
    diagnostics: &Diagnostics,
) -> ElasticDiagnosticsOutput {
    let supports = arrangement.supports();
    ElasticDiagnosticsOutput {
        q: motion_output(&diagnostics.q),
        q_rest: motion_output(&diagnostics.q_rest),
        slip_offsets: diagnostics
            .slip_offsets
            .iter()
            .map(|offset| ElasticSlipOffsetOutput {
                id: supports[offset.support].id().to_owned(),
                offset_mm: mm_vector(offset.offset),
            })
            .collect(),
        residual_force_kn: diagnostics.residual_force.into(),
        residual_moment_knm: diagnostics.residual_moment.into(),
        regularization_share: diagnostics.regularization_share,
        regularization_stiffness_kn_per_mm: kn_per_mm(diagnostics.regularization_stiffness),
        load_scale_kn: diagnostics.load_scale,
        length_scale_m: diagnostics.length_scale,
        iterations: iterations_output(diagnostics.iterations),
        unrestrained: diagnostics
            .unrestrained
            .iter()
            .map(|&axis| axis.into())
            .collect(),
    }
}

/// The iterations of a solve.
fn iterations_output(iterations: Iterations) -> ElasticIterationsOutput {
    ElasticIterationsOutput {
        outer: iterations.outer,
        inner: iterations.inner,
        polish: iterations.polish,
    }
}

/// A warning, in words and wire units.
fn warning_output(warning: &Warning) -> ElasticWarningOutput {
    let code = warning.code;
    ElasticWarningOutput {
        code: code.into(),
        message: warning_message(code).to_owned(),
        ids: warning.ids.clone(),
        direction: warning.direction.map(Into::into),
        value: warning.value.map(|value| match code {
            // The one value that is a displacement: m in the engine, mm on the wire.
            WarningCode::TolerableDisplacementExceeded => mm(value),
            WarningCode::MixedStiffness
            | WarningCode::HighPretension
            | WarningCode::TypicalStiffness
            | WarningCode::UnrestrainedDirection
            | WarningCode::LargeRotation
            | WarningCode::DeviceLineRotation => value,
        }),
    }
}

/// What a warning means and what to do about it (§6.3, §6.5, §10): the engine leaves the
/// words to the service. Fixed per code, since `ids`, `direction` and `value` carry the
/// particulars.
fn warning_message(code: WarningCode) -> &'static str {
    match code {
        WarningCode::MixedStiffness => {
            "the devices resisting a movement in this direction differ in stiffness by more \
             than 3 times (value: the stiffest over the softest, ids: those two); the stiffer \
             ones take most of the load: avoid combining stiff and flexible devices"
        }
        WarningCode::HighPretension => {
            "the pretension exceeds half the device's MSL (value: T0/MSL); EN 12195-1 and \
             TIS-GDV practice keeps it at most 0.5"
        }
        WarningCode::TypicalStiffness => {
            "a typical stiffness is used (a preset for the devices in ids, the default bed \
             modulus when ids is empty): replace it by the manufacturer's or measured data"
        }
        WarningCode::UnrestrainedDirection => {
            "held, but nothing restrains the directions in diagnostics.unrestrained: the load \
             has no component along them, and any that it had would move the cargo freely"
        }
        WarningCode::LargeRotation => {
            "the rotation from rest exceeds 0.02 rad (value, in rad): the small-rotation \
             kinematics err by about half its square times the distance from G"
        }
        WarningCode::DeviceLineRotation => {
            "the cargo points of the devices in ids move across their lines by more than 2 % \
             of their lengths (value: the largest such movement over the length); the frozen \
             lines shift force between components by about that fraction"
        }
        WarningCode::TolerableDisplacementExceeded => {
            "a point of the cargo moves from rest by more than tolerable_displacement_mm \
             (value: the largest point displacement, in mm)"
        }
    }
}

/// The label and name of a solution as the envelopes refer to it; nulls without one.
fn reference(located: Option<&Located<'_>>) -> (Option<String>, Option<ElasticSolutionNameOutput>) {
    (
        located.map(|located| located.label.to_owned()),
        located.map(|located| located.name.into()),
    )
}

/// Whether `check` holds in every held solution; null when none is held.
fn in_every(held: &[Located<'_>], check: impl Fn(&Solution) -> bool) -> Option<bool> {
    (!held.is_empty()).then(|| held.iter().all(|located| check(located.solution)))
}

/// A device's largest tension over the held solutions.
fn device_envelope(
    arrangement: &ElasticArrangement,
    device: &ElasticDevice,
    index: usize,
    held: &[Located<'_>],
) -> ElasticDeviceEnvelopeOutput {
    let state = |located: &Located<'_>| located.solution.devices[index];
    let cs = calculated_strength(arrangement, device);
    let max = first_greatest(held, |located| state(located).tension);
    let (label, solution) = reference(max);
    let at = max.map(state);
    ElasticDeviceEnvelopeOutput {
        id: device.id().to_owned(),
        msl_kn: device.msl(),
        cs_kn: cs,
        max_tension_kn: at.map(|at| at.tension),
        label,
        solution,
        utilization_msl: at.map(|at| at.utilization_msl),
        utilization_cs: at.map(|at| at.utilization_cs),
        holds: in_every(held, |solution| solution.devices[index].holds),
        exceeds_cs: at.map(|at| at.tension > cs),
    }
}

/// A support's smallest and largest deck load over the held solutions.
fn support_envelope(
    support: &Support,
    index: usize,
    held: &[Located<'_>],
) -> ElasticSupportEnvelopeOutput {
    let normal = |located: &&Located<'_>| located.solution.supports[index].normal_force;
    let min = first_greatest(held, |located| Reverse(normal(located)));
    let max = first_greatest(held, normal);
    let ((min_label, min_solution), (max_label, max_solution)) = (reference(min), reference(max));
    ElasticSupportEnvelopeOutput {
        id: support.id().to_owned(),
        min_normal_force_kn: min.as_ref().map(normal),
        min_label,
        min_solution,
        max_normal_force_kn: max.as_ref().map(normal),
        max_label,
        max_solution,
    }
}

/// A stopper's largest force over the held solutions.
fn stopper_envelope(
    stopper: &Stopper,
    index: usize,
    held: &[Located<'_>],
) -> ElasticStopperEnvelopeOutput {
    let state = |located: &Located<'_>| located.solution.stoppers[index];
    let max = first_greatest(held, |located| state(located).force);
    let (label, solution) = reference(max);
    let at = max.map(state);
    ElasticStopperEnvelopeOutput {
        id: stopper.id().to_owned(),
        capacity_kn: stopper.capacity(),
        max_force_kn: at.map(|at| at.force),
        label,
        solution,
        utilization: at.map(|at| at.utilization),
        holds: in_every(held, |solution| solution.stoppers[index].holds),
    }
}

/// The rigid checks of a way (slide, tip) in `summary[].securing`.
type RigidChecks<'a> = [&'a Option<CheckComparisonOutput>; 2];

/// The comparison of §7.4, way by way: the CSS solution named after the way, and the direct
/// solutions whose force pushes that way.
fn comparison(
    arrangement: &ElasticArrangement,
    solutions: &[Located<'_>],
    rigid: Option<&SecuringCheckComparisonsOutput>,
) -> ElasticComparisonsOutput {
    let way = |css: SolutionName,
               pushes: fn(&ShipVector) -> bool,
               checks: fn(&SecuringCheckComparisonsOutput) -> RigidChecks<'_>| {
        let checks = rigid.map(checks);
        let candidates = solutions.iter().filter(|located| {
            located.name == css
                || (located.name == SolutionName::Direct && pushes(&located.solution.load.force))
        });
        ElasticWayComparisonOutput {
            rigid_slide: checks.and_then(|[slide, _]| slide.clone()),
            rigid_tip: checks.and_then(|[_, tip]| tip.clone()),
            elastic: way_governing(arrangement, candidates),
        }
    };
    ElasticComparisonsOutput {
        port: way(
            SolutionName::Port,
            |force| force.y > 0.0,
            |rigid| [&rigid.slide_port, &rigid.tip_port],
        ),
        starboard: way(
            SolutionName::Starboard,
            |force| force.y < 0.0,
            |rigid| [&rigid.slide_starboard, &rigid.tip_starboard],
        ),
        forward: way(
            SolutionName::Forward,
            |force| force.x > 0.0,
            |rigid| [&rigid.slide_forward, &rigid.tip_forward],
        ),
        aft: way(
            SolutionName::Aft,
            |force| force.x < 0.0,
            |rigid| [&rigid.slide_aft, &rigid.tip_aft],
        ),
    }
}

/// The governing solution among `candidates`: not passing first, by status (worst first),
/// then by the utilisation of its governing element, the first of equals. A solution without
/// one (not held, or neither devices nor stoppers) ranks below any utilisation.
fn way_governing<'s, 'a: 's>(
    arrangement: &ElasticArrangement,
    candidates: impl Iterator<Item = &'s Located<'a>>,
) -> Option<ElasticGoverningSolutionOutput> {
    let allowable = arrangement.options().allowable;
    let ranked = candidates.map(|located| (located, located.solution.governing(allowable)));
    let (located, governing) = first_greatest(ranked, |(located, governing)| {
        let solution = located.solution;
        (
            !solution.passes,
            solution.status,
            governing.map(|governing| governing.utilization),
        )
    })?;
    Some(ElasticGoverningSolutionOutput {
        label: located.label.to_owned(),
        solution: located.name.into(),
        status: located.solution.status.into(),
        id: governing.map(|governing| element_id(arrangement, governing.element).to_owned()),
        utilization: governing.map(|governing| governing.utilization),
        passes: located.solution.passes,
    })
}

/// The resolved model, its supports with μ as used under the loads.
fn arrangement_output(arrangement: &ElasticArrangement) -> ElasticArrangementOutput {
    ElasticArrangementOutput {
        mass_t: arrangement.mass(),
        center_of_gravity_m: arrangement.center_of_gravity().into(),
        devices: arrangement
            .devices()
            .iter()
            .map(|device| ElasticArrangementDeviceOutput {
                id: device.id().to_owned(),
                cargo_point_m: device.cargo_point().into(),
                deck_point_m: device.deck_point().into(),
                length_m: device.length(),
                stiffness_kn_per_mm: kn_per_mm(device.stiffness()),
                stiffness_source: device.stiffness_source().into(),
                pretension_kn: device.pretension(),
                slack_mm: mm(device.slack()),
                msl_kn: device.msl(),
                cs_kn: calculated_strength(arrangement, device),
            })
            .collect(),
        supports: arrangement
            .supports()
            .iter()
            .map(|support| ElasticArrangementSupportOutput {
                id: support.id().to_owned(),
                point_m: support.point().into(),
                normal_stiffness_kn_per_mm: kn_per_mm(support.normal_stiffness()),
                tangential_stiffness_kn_per_mm: kn_per_mm(support.tangential_stiffness()),
                friction_coefficient: arrangement.load_friction(support),
                area_m2: support.area(),
                gap_mm: mm(support.gap()),
            })
            .collect(),
        stoppers: arrangement
            .stoppers()
            .iter()
            .map(|stopper| ElasticArrangementStopperOutput {
                id: stopper.id().to_owned(),
                point_m: stopper.point().into(),
                push_direction: stopper.push_direction().into(),
                stiffness_kn_per_mm: kn_per_mm(stopper.stiffness()),
                gap_mm: mm(stopper.gap()),
                capacity_kn: stopper.capacity(),
            })
            .collect(),
        warnings: arrangement.warnings().iter().map(warning_output).collect(),
    }
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;
    use serde_json::{Value, json};

    use seafast_engine::cargo::Cargo;
    use seafast_engine::cargo::distribution::{MassDistribution, UniformBox};
    use seafast_engine::quantities::{Dimension, FrictionCoefficient, Gravity, Mass};
    use seafast_engine::securing::elastic::{
        Allowable, DevicePreset, DeviceStiffness, ElasticDeviceInput, ElasticLoad, ElasticOptions,
        HorizontalWay, StopperCapacity, StopperDirection, StopperInput, SupportInput,
        SupportLayout, css_loads,
    };
    use seafast_engine::{ShipPoint, ShipVector};

    use super::*;
    use crate::api::wire::{
        ElasticAllowableOutput, ElasticEscapeModeOutput, ElasticReasonOutput, ElasticStatusOutput,
        GoverningCheckOutput,
    };

    /// Box B's weight W = 100 t · 9.81 m/s², in kN.
    const W: f64 = 981.0;

    /// A box of `mass` t, 4 × 3 × 4 m, centred at (0, 0, 2) on friction `mu`: its footprint is
    /// 4 × 3 m at z = 0 (Box B of §9.1 at 100 t).
    fn box_of(mass: f64, mu: f64) -> Cargo {
        let side = |metres| Dimension::new(metres).unwrap();
        let block = UniformBox::new(
            Mass::new(mass).unwrap(),
            ShipPoint::new(0.0, 0.0, 2.0),
            side(4.0),
            side(3.0),
            side(4.0),
        );
        let distribution = MassDistribution::continuum(vec![block]).unwrap();
        Cargo::new(distribution, None, FrictionCoefficient::new(mu).unwrap()).unwrap()
    }

    /// Supports C of §9.1 under the footprint's corners, k_n = 1 000 and k_t = 100 kN/mm.
    fn supports_c(mu: f64) -> Vec<Support> {
        [
            ("SFP", 2.0, 1.5),
            ("SFS", 2.0, -1.5),
            ("SAP", -2.0, 1.5),
            ("SAS", -2.0, -1.5),
        ]
        .into_iter()
        .map(|(id, x, y)| {
            Support::new(SupportInput {
                id: id.to_owned(),
                point: ShipPoint::new(x, y, 0.0),
                normal_stiffness_kn_per_m: 1.0e6,
                tangential_stiffness_kn_per_m: Some(1.0e5),
                friction: FrictionCoefficient::new(mu).unwrap(),
                area_m2: None,
                gap_m: 0.0,
            })
            .unwrap()
        })
        .collect()
    }

    /// A device of MSL `msl` kN from (0, −1.5, 2) to (0, −4.5, 2): 3 m along −y at the height
    /// of G, pulling the cargo to starboard, so it resists a movement to port.
    fn to_starboard(
        id: &str,
        msl: f64,
        stiffness: DeviceStiffness,
        pretension: f64,
    ) -> ElasticDevice {
        ElasticDevice::new(ElasticDeviceInput {
            id: id.to_owned(),
            msl_kn: msl,
            cargo_point: ShipPoint::new(0.0, -1.5, 2.0),
            deck_point: ShipPoint::new(0.0, -4.5, 2.0),
            stiffness,
            fitting_stiffness_kn_per_m: None,
            pretension_kn: pretension,
            slack_m: 0.0,
        })
        .unwrap()
    }

    /// `cargo` on supports C of friction `mu` under standard gravity.
    fn arrange(
        cargo: &Cargo,
        mu: f64,
        devices: Vec<ElasticDevice>,
        stoppers: Vec<Stopper>,
        options: ElasticOptions,
    ) -> ElasticArrangement {
        let supports = SupportLayout::Explicit(supports_c(mu));
        ElasticArrangement::new(
            cargo,
            Gravity::STANDARD,
            devices,
            supports,
            stoppers,
            options,
        )
        .unwrap()
    }

    /// TV4 of §9.2: Box B on supports C without friction, the chain and the web lashing side
    /// by side, with `allowable`.
    fn tv4(allowable: Allowable) -> ElasticArrangement {
        let chain = to_starboard(
            "chain",
            100.0,
            DeviceStiffness::Preset {
                preset: DevicePreset::Chain13mmGrade8,
                length_m: None,
            },
            0.0,
        );
        let web = to_starboard(
            "web",
            50.0,
            DeviceStiffness::ElongationAtMsl {
                strain: 0.04,
                length_m: None,
            },
            0.0,
        );
        let options = ElasticOptions {
            allowable,
            ..ElasticOptions::default()
        };
        arrange(&box_of(100.0, 0.0), 0.0, vec![chain, web], vec![], options)
    }

    /// The one solution of a direct result of force (f_x, f_y, f_z) kN and no moment.
    fn direct(settled: &Settled<'_>, fx: f64, fy: f64, fz: f64) -> Vec<(SolutionName, Solution)> {
        let load = ElasticLoad {
            force: ShipVector::new(fx, fy, fz),
            moment: ShipVector::zeros(),
        };
        vec![(SolutionName::Direct, settled.solve(&load))]
    }

    /// The wire JSON of a block.
    fn json_of(block: &impl serde::Serialize) -> Value {
        serde_json::to_value(block).unwrap()
    }

    #[test]
    fn tv4_result_in_wire_units() {
        // k_chain = EA/L = 14 468 kN / 3 000 mm = 4.822667 kN/mm; k_web = MSL/(ε·L) =
        // 50/(0.04·3 000) = 0.416667 kN/mm; Σk = 5.239333 kN/mm. Without friction, and both
        // devices level at the height of G, the 100 kN to port is theirs alone, shared by one
        // elongation u = 100/5.239333 = 19.0864 mm: T_chain = 4.822667·u = 92.0473 kN,
        // T_web = 0.416667·u = 7.9527 kN. CS = MSL/1.5 = 66.6667 and 33.3333 kN.
        let arrangement = tv4(Allowable::Msl);
        let settled = Settled::new(&arrangement);
        let solutions = direct(&settled, 0.0, 100.0, -W);
        let block = result_block(&settled, &solutions);
        let solution = &block.solutions[0];
        let (chain, web) = (&solution.devices[0], &solution.devices[1]);
        assert_eq!((chain.id.as_str(), web.id.as_str()), ("chain", "web"));
        assert_relative_eq!(chain.tension_kn, 92.0473, epsilon = 5e-5);
        assert_relative_eq!(web.tension_kn, 7.9527, epsilon = 5e-5);
        assert_relative_eq!(chain.stiffness_kn_per_mm, 4.822667, epsilon = 5e-7);
        assert_relative_eq!(web.stiffness_kn_per_mm, 0.416667, epsilon = 5e-7);
        // Each cargo point moves 19.0864 mm to port, away from its deck point: Δℓ = u, and
        // the strain Δℓ/L = 19.0864/3 000 = 0.00636213.
        for device in [chain, web] {
            assert_relative_eq!(device.elongation_mm, 19.0864, epsilon = 5e-5);
            assert_relative_eq!(device.strain, 0.00636213, epsilon = 5e-9);
            assert!(!device.slack && device.holds);
        }
        // Chain: T/MSL = 92.0473/100 = 0.920473, T/CS = 92.0473/66.6667 = 1.380710, and
        // (MSL − T0)/k = 100/4.822667 = 20.7354 mm. Web: 7.9527/50 = 0.159053,
        // 7.9527/33.3333 = 0.238580, 50/0.416667 = 120.000 mm.
        assert_relative_eq!(chain.utilization_msl, 0.920473, epsilon = 5e-7);
        assert_relative_eq!(chain.utilization_cs, 1.380710, epsilon = 5e-7);
        assert_relative_eq!(chain.displacement_to_msl_mm, 20.7354, epsilon = 5e-5);
        assert_relative_eq!(chain.cs_kn, 100.0 / 1.5, max_relative = 1e-12);
        assert_relative_eq!(web.utilization_msl, 0.159053, epsilon = 5e-7);
        assert_relative_eq!(web.utilization_cs, 0.238580, epsilon = 5e-7);
        assert_relative_eq!(web.displacement_to_msl_mm, 120.0, max_relative = 1e-12);
        // At rest each support carries W/4 = 245.25 kN and settles by 245.25/1 000 =
        // 0.24525 mm. The devices and the load act at the height of G with no moment about
        // it, so the supports keep W/4 under the load; without friction or areas their
        // friction utilisation and pressure are null.
        let rest = block.rest.as_ref().unwrap();
        assert_eq!(rest.status, ElasticStatusOutput::Held);
        assert_relative_eq!(rest.translation_mm.z, -0.24525, max_relative = 1e-6);
        assert!(rest.devices.iter().all(|device| device.tension_kn == 0.0));
        for support in &rest.supports {
            assert_relative_eq!(support.normal_force_kn, 245.25, max_relative = 1e-6);
        }
        for support in &solution.supports {
            assert_relative_eq!(support.normal_force_kn, 245.25, max_relative = 1e-6);
            assert_eq!(
                (support.pressure_kpa, support.friction_utilization),
                (None, None)
            );
            assert!(!support.lifted && support.gap_mm == 0.0);
        }
        // From rest the cargo moves u = 19.0864 mm to port without turning; q adds the
        // settling: (0, 19.0864, −0.24525) mm.
        let displacement = solution.displacement.as_ref().unwrap();
        assert_relative_eq!(displacement.translation_mm.y, 19.0864, epsilon = 5e-5);
        assert_relative_eq!(
            displacement.max_point_displacement_mm,
            19.0864,
            epsilon = 5e-5
        );
        let diagnostics = &solution.diagnostics;
        assert_relative_eq!(diagnostics.q.translation_mm.y, 19.0864, epsilon = 5e-5);
        assert_relative_eq!(
            diagnostics.q.translation_mm.z,
            -0.24525,
            max_relative = 1e-6
        );
        assert_relative_eq!(
            diagnostics.q_rest.translation_mm.z,
            -0.24525,
            max_relative = 1e-6
        );
        // F_s = |(0, 100, −981)| = 986.0837 kN; L_c = |(2, 1.5, 0) − (0, 0, 2)| = 3.201562 m
        // (the support points are the farthest); ε = 10⁻⁹ × the softest stiffness, the web's
        // 416.667 kN/m, = 4.16667·10⁻⁷ kN/m = 4.16667·10⁻¹⁰ kN/mm.
        assert_relative_eq!(diagnostics.load_scale_kn, 986.0837, epsilon = 5e-5);
        assert_relative_eq!(diagnostics.length_scale_m, 3.201562, epsilon = 5e-7);
        assert_relative_eq!(
            diagnostics.regularization_stiffness_kn_per_mm,
            4.16667e-10,
            max_relative = 1e-5
        );
        // Held and within the MSL: the chain governs at 0.920473 of it.
        assert!(block.passes && solution.passes);
        let wire = json_of(&block);
        assert_eq!(wire["status"], "held");
        assert_eq!(
            (
                &wire["allowable"],
                &wire["friction"],
                &wire["pretension_reference"]
            ),
            (&json!("msl"), &json!("coulomb"), &json!("rest"))
        );
        assert_eq!(wire["safety_factor"], 1.5);
        assert_eq!(
            wire["governing"],
            json!({"solution": "direct", "element": "device", "id": "chain",
                "utilization": chain.utilization_msl})
        );
        let solution_json = &wire["solutions"][0];
        assert_eq!(solution_json["name"], "direct");
        assert_eq!(
            solution_json["force_kn"],
            json!({"x": 0.0, "y": 100.0, "z": -W})
        );
        // Nulls are written, not left out.
        for key in ["reason", "escape"] {
            assert_eq!(solution_json.get(key), Some(&Value::Null));
        }
        // Both devices act through x = 0 along y, with no lever about z: x and the yaw are
        // restrained by nothing.
        assert_eq!(
            solution_json["diagnostics"]["unrestrained"],
            json!(["translation_x", "rotation_z"])
        );
        assert_eq!(
            solution_json["warnings"][0]["code"],
            "unrestrained_direction"
        );
        assert_eq!(solution_json["warnings"][0]["value"], Value::Null);

        // With allowable "cs" the chain, at 138 % of its CS, no longer holds.
        let strict = tv4(Allowable::Cs);
        let settled = Settled::new(&strict);
        let block = result_block(&settled, &direct(&settled, 0.0, 100.0, -W));
        assert_eq!(block.allowable, ElasticAllowableOutput::Cs);
        assert!(!block.passes && !block.solutions[0].devices[0].holds);
        assert!(block.solutions[0].devices[1].holds);
        let governing = block.governing.unwrap();
        assert_eq!(governing.id, "chain");
        assert_relative_eq!(governing.utilization, 1.380710, epsilon = 5e-7);
    }

    #[test]
    fn tv4_summary_flags_the_chain_beyond_its_cs() {
        let arrangement = tv4(Allowable::Msl);
        let settled = Settled::new(&arrangement);
        let solutions = direct(&settled, 0.0, 100.0, -W);
        // The rigid direct check slide_port credits both devices with their CS: 66.667 +
        // 33.333 = 100 kN against 100 kN, utilisation 1.000 (§9.2 TV4).
        let rigid_slide = CheckComparisonOutput {
            css: None,
            direct: Some(GoverningCheckOutput {
                label: "tv4".to_owned(),
                utilization: Some(1.0),
                fails: false,
            }),
        };
        let rigid = SecuringCheckComparisonsOutput {
            slide_port: Some(rigid_slide),
            ..SecuringCheckComparisonsOutput::default()
        };
        let summary = summary_block(&arrangement, &[("tv4", &solutions)], Some(&rigid));
        assert_eq!(summary.status, ElasticStatusOutput::Held);
        assert!(summary.passes && summary.not_held.is_empty());
        // The one held solution is each envelope: the chain's 92.0473 kN exceeds its CS of
        // 66.6667 kN, the web's 7.9527 kN stays within its 33.3333 kN.
        let (chain, web) = (&summary.devices[0], &summary.devices[1]);
        assert_relative_eq!(chain.max_tension_kn.unwrap(), 92.0473, epsilon = 5e-5);
        assert_relative_eq!(chain.utilization_cs.unwrap(), 1.380710, epsilon = 5e-7);
        assert_eq!((chain.holds, chain.exceeds_cs), (Some(true), Some(true)));
        assert_relative_eq!(web.max_tension_kn.unwrap(), 7.9527, epsilon = 5e-5);
        assert_relative_eq!(web.cs_kn, 50.0 / 1.5, max_relative = 1e-12);
        assert_eq!((web.holds, web.exceeds_cs), (Some(true), Some(false)));
        assert_eq!(chain.label.as_deref(), Some("tv4"));
        for support in &summary.supports {
            assert_relative_eq!(support.min_normal_force_kn.unwrap(), 245.25, epsilon = 1e-3);
            assert_relative_eq!(support.max_normal_force_kn.unwrap(), 245.25, epsilon = 1e-3);
        }
        let wire = json_of(&summary);
        // The direct solution pushes to port only (F_x = 0, F_y > 0); the rigid checks are
        // copied as they are, null where absent.
        let comparison = &wire["comparison"];
        assert_eq!(
            comparison["port"],
            json!({
                "rigid_slide": {"css": null, "direct": {"label": "tv4", "utilization": 1.0,
                    "fails": false}},
                "rigid_tip": null,
                "elastic": {"label": "tv4", "solution": "direct", "status": "held",
                    "id": "chain", "utilization": chain.utilization_msl, "passes": true},
            })
        );
        for way in ["starboard", "forward", "aft"] {
            assert_eq!(
                comparison[way],
                json!({"rigid_slide": null, "rigid_tip": null, "elastic": null})
            );
        }
        // The resolved model: the chain's stiffness from its preset, the web's from its
        // elongation, both 3 m long; supports as given, μ = 0.
        let resolved = &wire["arrangement"];
        assert_eq!(resolved["mass_t"], 100.0);
        assert_eq!(
            resolved["center_of_gravity_m"],
            json!({"x": 0.0, "y": 0.0, "z": 2.0})
        );
        let devices = &resolved["devices"];
        assert_eq!(devices[0]["stiffness_source"], "preset:chain_13mm_grade_8");
        assert_eq!(devices[1]["stiffness_source"], "elongation_at_msl_percent");
        assert_eq!(
            (&devices[0]["length_m"], &devices[0]["slack_mm"]),
            (&json!(3.0), &json!(0.0))
        );
        let chain_k = devices[0]["stiffness_kn_per_mm"].as_f64().unwrap();
        assert_relative_eq!(chain_k, 4.822667, epsilon = 5e-7);
        assert_eq!(
            resolved["supports"][0],
            json!({"id": "SFP", "point_m": {"x": 2.0, "y": 1.5, "z": 0.0},
                "normal_stiffness_kn_per_mm": 1000.0, "tangential_stiffness_kn_per_mm": 100.0,
                "friction_coefficient": 0.0, "area_m2": null, "gap_mm": 0.0})
        );
        // Both devices resist a movement to port: max k / min k = 4.822667/0.416667 = 11.5744;
        // the chain's stiffness is a typical one.
        let warnings = &resolved["warnings"];
        assert_eq!(warnings[0]["code"], "mixed_stiffness");
        assert_eq!(warnings[0]["direction"], "port");
        assert_eq!(warnings[0]["ids"], json!(["chain", "web"]));
        assert_relative_eq!(
            warnings[0]["value"].as_f64().unwrap(),
            11.5744,
            epsilon = 5e-5
        );
        assert_eq!(warnings[1]["code"], "typical_stiffness");
        assert_eq!(warnings[1]["ids"], json!(["chain"]));
    }

    #[test]
    fn comparison_ranks_failing_first_then_utilisation_with_ties_to_the_first() {
        // TV4's devices under 50 and 100 kN to port (twice: equal utilisations), and a load
        // that also pushes 10 kN forward, which nothing resists without friction: not held,
        // slide_forward.
        let arrangement = tv4(Allowable::Msl);
        let settled = Settled::new(&arrangement);
        let half = direct(&settled, 0.0, 50.0, -W);
        let full = direct(&settled, 0.0, 100.0, -W);
        let again = direct(&settled, 0.0, 100.0, -W);
        let drift = direct(&settled, 10.0, 50.0, -W);
        assert_eq!(drift[0].1.status, Status::NotHeld);
        let held: [(&str, &[(SolutionName, Solution)]); 3] =
            [("half", &half), ("full", &full), ("again", &again)];
        let summary = summary_block(&arrangement, &held, None);
        // 100 kN loads the chain more than 50 kN; of the two equal ones, the first governs.
        let port = summary.comparison.port.elastic.unwrap();
        assert_eq!(
            (port.label.as_str(), port.id.as_deref()),
            ("full", Some("chain"))
        );
        assert_eq!(summary.devices[0].label.as_deref(), Some("full"));
        let all = [held[0], held[1], held[2], ("drift", drift.as_slice())];
        let summary = summary_block(&arrangement, &all, None);
        // Not passing comes first, even listed last and without a utilisation; it is the only
        // one pushing forward.
        for way in [&summary.comparison.port, &summary.comparison.forward] {
            let elastic = way.elastic.as_ref().unwrap();
            assert_eq!(elastic.label, "drift");
            assert_eq!(elastic.status, ElasticStatusOutput::NotHeld);
            assert_eq!((elastic.id.as_ref(), elastic.utilization), (None, None));
            assert!(!elastic.passes);
        }
        assert!(summary.comparison.aft.elastic.is_none());
        // The envelopes keep to the held solutions.
        assert_eq!(summary.devices[0].label.as_deref(), Some("full"));
        assert_eq!(summary.status, ElasticStatusOutput::NotHeld);
        assert_eq!(summary.not_held.len(), 1);
        assert_eq!(summary.not_held[0].label, "drift");
        assert_eq!(
            summary.not_held[0].reason,
            Some(ElasticReasonOutput::Mechanism)
        );
    }

    /// TV1(f) of §9.2: the CSS loads of the example's `css` case for a 20 t item with G at
    /// (0, 0, 2): F_y = 20·4.05405 + 8 + 8 = 97.081 kN, F_x = 20·1.80873 + 4 + 4 = 44.1746 kN,
    /// F_z = 20·4.74012 = 94.8024 kN, W = 196.2 kN, f_z = 1, centroids at G (M = 0).
    fn tv1f_loads() -> [(SolutionName, ElasticLoad); 4] {
        css_loads(&seafast_engine::fixtures::tv1f_css_load_inputs(
            ShipPoint::new(0.0, 0.0, 2.0),
        ))
    }

    #[test]
    fn css_four_solutions_by_way_and_the_worst_status() {
        // A 20 t box on supports C with μ = 0.3; a level lashing at the height of G pulling to
        // starboard (5 kN/mm, MSL 100 kN) and a chock on the forward face at (2, 0, 0.5)
        // blocking forward (100 kN/mm, 1 000 kN). Friction holds at most μ·W = 58.86 kN
        // across and μ·101.3976 = 30.4193 kN along.
        let lashing = to_starboard(
            "lash",
            100.0,
            DeviceStiffness::Direct { kn_per_m: 5.0e3 },
            0.0,
        );
        let chock = Stopper::new(StopperInput {
            id: "chock".to_owned(),
            point: ShipPoint::new(2.0, 0.0, 0.5),
            direction: StopperDirection::Blocks(HorizontalWay::Forward),
            stiffness_kn_per_m: 1.0e5,
            gap_m: 0.0,
            capacity: StopperCapacity::Kilonewtons(1000.0),
        })
        .unwrap();
        let cargo = box_of(20.0, 0.3);
        let arrangement = arrange(
            &cargo,
            0.3,
            vec![lashing],
            vec![chock],
            ElasticOptions::default(),
        );
        let settled = Settled::new(&arrangement);
        let css: Vec<(SolutionName, Solution)> = tv1f_loads()
            .iter()
            .map(|(name, load)| (*name, settled.solve(load)))
            .collect();
        let block = result_block(&settled, &css);
        let wire = json_of(&block);
        let names: Vec<&Value> = (0..4)
            .map(|index| &wire["solutions"][index]["name"])
            .collect();
        assert_eq!(
            names,
            [
                &json!("port"),
                &json!("starboard"),
                &json!("forward"),
                &json!("aft")
            ]
        );
        assert_eq!(wire["solutions"][0]["force_kn"]["y"], 20.0 * 4.05405 + 16.0);
        assert_relative_eq!(block.solutions[2].force_kn.z, -101.3976, epsilon = 1e-9);
        // Port: 97.081 kN is more than friction holds, so every support slips and the lashing
        // takes the rest, 97.081 − 58.86 = 38.221 kN (it is level: ΣN stays W). Forward: the
        // chock takes 44.1746 − 30.4193 = 13.7553 kN. Starboard and aft: nothing resists
        // beyond friction, which is too little.
        let statuses: Vec<ElasticStatusOutput> = block
            .solutions
            .iter()
            .map(|solution| solution.status)
            .collect();
        use ElasticStatusOutput::{Held, NotHeld};
        assert_eq!(statuses, [Held, NotHeld, Held, NotHeld]);
        let escapes: Vec<Option<ElasticEscapeModeOutput>> = block
            .solutions
            .iter()
            .map(|solution| solution.escape.as_ref().map(|escape| escape.mode))
            .collect();
        assert_eq!(
            escapes,
            [
                None,
                Some(ElasticEscapeModeOutput::SlideStarboard),
                None,
                Some(ElasticEscapeModeOutput::SlideAft)
            ]
        );
        assert_relative_eq!(
            block.solutions[0].devices[0].tension_kn,
            38.221,
            epsilon = 1e-3
        );
        assert_relative_eq!(
            block.solutions[2].stoppers[0].force_kn,
            13.7553,
            epsilon = 1e-3
        );
        // The worst status is the result's; the mechanisms have no displacement.
        assert_eq!(block.status, NotHeld);
        assert!(!block.passes);
        assert!(block.solutions[1].displacement.is_none());
        // Over the held solutions the lashing's 38.221/100 beats the chock's 13.7553/1 000.
        let governing = block.governing.as_ref().unwrap();
        assert_eq!(wire["governing"]["solution"], "port");
        assert_eq!(wire["governing"]["element"], "device");
        assert_relative_eq!(governing.utilization, 0.38221, epsilon = 1e-5);

        // A direct result listed first, 30 kN to starboard: friction holds it (30 < 58.86),
        // the lashing goes slack and it passes; yet the CSS starboard solution governs that
        // way, since it is not held.
        let heel = direct(&settled, 0.0, -30.0, -196.2);
        let summary = summary_block(&arrangement, &[("heel", &heel), ("css", &css)], None);
        let wire = json_of(&summary);
        assert_eq!(wire["status"], "not_held");
        assert_eq!(wire["passes"], false);
        assert_eq!(
            wire["not_held"],
            json!([
                {"label": "css", "solution": "starboard", "status": "not_held",
                    "reason": "mechanism"},
                {"label": "css", "solution": "aft", "status": "not_held", "reason": "mechanism"},
            ])
        );
        let elastic = |way: &str| {
            let entry = &wire["comparison"][way]["elastic"];
            (
                entry["label"].clone(),
                entry["solution"].clone(),
                entry["id"].clone(),
            )
        };
        assert_eq!(
            elastic("port"),
            (json!("css"), json!("port"), json!("lash"))
        );
        assert_eq!(
            elastic("starboard"),
            (json!("css"), json!("starboard"), Value::Null)
        );
        assert_eq!(
            elastic("forward"),
            (json!("css"), json!("forward"), json!("chock"))
        );
        assert_eq!(elastic("aft"), (json!("css"), json!("aft"), Value::Null));
        // The envelopes: the lashing's largest tension at port, the chock's force forward.
        assert_eq!(wire["devices"][0]["solution"], "port");
        assert_eq!(wire["stoppers"][0]["solution"], "forward");
        assert_eq!(wire["stoppers"][0]["holds"], true);
    }

    #[test]
    fn a_rest_stage_not_held_makes_every_solution_not_held_at_rest() {
        // A lone pretensioned lashing (10 kN to starboard) on a frictionless deck: nothing
        // balances it at rest, so the cargo slides to starboard before any sea load.
        let lashing = to_starboard(
            "lash",
            100.0,
            DeviceStiffness::Direct { kn_per_m: 5.0e3 },
            10.0,
        );
        let arrangement = arrange(
            &box_of(100.0, 0.0),
            0.0,
            vec![lashing],
            vec![],
            ElasticOptions::default(),
        );
        let settled = Settled::new(&arrangement);
        let still = direct(&settled, 0.0, 0.0, -W);
        let block = result_block(&settled, &still);
        let wire = json_of(&block);
        assert_eq!(wire["status"], "not_held_at_rest");
        assert_eq!(wire["governing"], Value::Null);
        let rest = &wire["rest"];
        assert_eq!(
            (&rest["status"], &rest["reason"]),
            (&json!("not_held_at_rest"), &json!("mechanism"))
        );
        assert_eq!(rest["escape"]["mode"], "slide_starboard");
        assert_eq!(rest["devices"], json!([{"id": "lash", "tension_kn": 10.0}]));
        let solution = &wire["solutions"][0];
        assert_eq!(solution["status"], "not_held_at_rest");
        assert_eq!(solution["displacement"], Value::Null);
        // No solution is held: the envelopes have nothing to say.
        let summary = json_of(&summary_block(&arrangement, &[("still", &still)], None));
        assert_eq!(
            summary["devices"][0],
            json!({"id": "lash", "msl_kn": 100.0, "cs_kn": 100.0 / 1.5, "max_tension_kn": null,
                "label": null, "solution": null, "utilization_msl": null,
                "utilization_cs": null, "holds": null, "exceeds_cs": null})
        );
        assert_eq!(summary["supports"][0]["min_label"], Value::Null);
        assert_eq!(summary["not_held"][0]["status"], "not_held_at_rest");
    }
}
