//! The spectral answer parts shared by `POST /v1/accelerations` and `POST /v1/motion-statistics`
//! (`docs/spectral-method.md` §7, §8, §11, §12.3): the engine's statistics in wire units, the
//! resolved cases, the table's coverage and its warning.

use seafast_engine::spectral::case_grid::{CaseError, CaseGrid, MAX_ENERGY_OUTSIDE_TABLE};
use seafast_engine::spectral::climate_case::ClimateCase;
use seafast_engine::spectral::raos::rao::ShipRaos;
use seafast_engine::spectral::response::motions::MotionQuantity;
use seafast_engine::spectral::sea::climate::{PeriodParameter, WaveClimate};
use seafast_engine::spectral::sea_state_case::SeaStateCase;
use seafast_engine::spectral::statistics::long_term::{Contribution, LongTermError};
use seafast_engine::spectral::statistics::long_term_response::{Exceedance, LongTermResponse};
use seafast_engine::spectral::statistics::short_term::ShortTermStatistics;

use super::error::{ApiError, FieldError};
use super::validate::spectral::{ValidClimate, ValidExceedance};
use super::wire::{
    ContributionOutput, FrequencyGridOutput, LongTermStatisticsOutput, MotionAccelerationsOutput,
    MotionAmplitudesOutput, MotionQuantityUnitOutput, MotionStatisticsDetail,
    MotionStatisticsDetailsOutput, MotionStatisticsOutput, PeriodParameterInput, RaoCoverageOutput,
    SeaStateOutput, ShipRaosOutput, ShortTermStatisticsOutput, SpectralCaseOutput,
    SpectralKindOutput, SpectralWarningCodeOutput, SpectralWarningOutput,
};

/// How Q is defined, written beside every long-term value.
const CYCLES_DEFINITION: &str = "Q(x) = Σ p_c ν_c exp(−x²/(2 m0_c)) / Σ p_c ν_c over the climate's \
                                 cells (cycle-weighted Rayleigh mixture, docs/spectral-method.md (S22))";
const TIME_DEFINITION: &str = "Q(x) = Σ p_c exp(−x²/(2 m0_c)) / Σ p_c over the climate's cells \
                               (time-weighted Rayleigh mixture, docs/spectral-method.md (S22))";

/// The five cells contributing most, in wire units.
pub fn contributions(climate: &WaveClimate, top: &[Contribution]) -> Vec<ContributionOutput> {
    let period_parameter = match climate.period_parameter() {
        PeriodParameter::ZeroUpcrossing => PeriodParameterInput::Tz,
        PeriodParameter::Peak => PeriodParameterInput::Tp,
    };
    top.iter()
        .map(|contribution| {
            let cell = &climate.cells()[contribution.cell];
            let sea_state = &climate.sea_states()[cell.sea_state];
            ContributionOutput {
                hs_m: sea_state.significant_wave_height_m,
                period_s: sea_state.period_s,
                period_parameter,
                main_heading_deg: climate.main_headings()[cell.main_heading].heading_deg,
                share: contribution.share,
            }
        })
        .collect()
}

/// A long-term value of a specific-force component, in m/s².
pub fn long_term(
    response: &LongTermResponse,
    climate: &WaveClimate,
    exceedance: &ValidExceedance,
) -> LongTermStatisticsOutput {
    let echo = &exceedance.echo;
    let equivalent = matches!(exceedance.exceedance, Exceedance::ReturnPeriodYears(_))
        .then_some(response.exceedance_probability_per_cycle);
    LongTermStatisticsOutput {
        design_value_m_s2: response.design_value,
        exceedance_probability_per_cycle: echo.exceedance_probability_per_cycle,
        return_period_years: echo.return_period_years,
        equivalent_exceedance_probability_per_cycle: equivalent,
        weighting: echo.weighting,
        cycles_per_year: response.cycles_per_year,
        mean_zero_upcrossing_period_s: response.mean_zero_upcrossing_period_s,
        contributions: contributions(climate, &response.contributions),
        definition: match echo.weighting {
            super::wire::WeightingInput::Cycles => CYCLES_DEFINITION,
            super::wire::WeightingInput::Time => TIME_DEFINITION,
        }
        .to_owned(),
    }
}

/// The short-term statistics of a specific-force component over `duration_h`, in m/s².
pub fn short_term(statistics: &ShortTermStatistics, duration_h: f64) -> ShortTermStatisticsOutput {
    let period = statistics.zero_upcrossing_period_s();
    ShortTermStatisticsOutput {
        standard_deviation_m_s2: statistics.standard_deviation(),
        significant_amplitude_m_s2: statistics.significant_amplitude(),
        zero_upcrossing_period_s: period,
        duration_h,
        cycles_in_duration: statistics.cycles_in_duration(),
        most_probable_maximum_m_s2: statistics.most_probable_maximum(),
        expected_maximum_m_s2: statistics.expected_maximum(),
        m0_m2_s4: statistics.zero_order_moment(),
        m2_m2_s6: statistics.second_order_moment(),
    }
}

/// The grid of a case, as reported.
pub fn frequency_grid(grid: &CaseGrid) -> FrequencyGridOutput {
    let report = grid.grid.report();
    FrequencyGridOutput {
        min_rad_s: report.min_rad_s,
        max_rad_s: report.max_rad_s,
        count: report.count,
        max_energy_outside_fraction: report.max_energy_outside_fraction,
    }
}

/// Fills the table's coverage for one more case's grid into `echo` (the largest over the
/// request's cases so far), and warns `energy_outside_table` above 0.1 % (§2.3 step 7).
pub fn cover(
    echo: &mut ShipRaosOutput,
    raos: &ShipRaos,
    grid: &CaseGrid,
    warnings: &mut Vec<SpectralWarningOutput>,
) {
    let (ShipRaos::Table(table), Some(fraction), Some(conventions)) =
        (raos, grid.energy_outside_table, &echo.conventions)
    else {
        return;
    };
    let band = table.band();
    if fraction > MAX_ENERGY_OUTSIDE_TABLE {
        warnings.push(SpectralWarningOutput {
            code: SpectralWarningCodeOutput::EnergyOutsideTable,
            message: format!(
                "{:.3} % of a sea state's energy lies outside the table's frequencies \
                 {:.3}–{:.3} rad/s, where the RAOs are taken as declared by outside_range",
                fraction * 100.0,
                band.lowest_rad_s,
                band.highest_rad_s
            ),
            pointer: "/ship/raos/frequencies".to_owned(),
        });
    }
    let previous = echo
        .coverage
        .as_ref()
        .map_or(0.0, |coverage| coverage.max_energy_outside_fraction);
    echo.coverage = Some(RaoCoverageOutput {
        min_frequency_rad_s: band.lowest_rad_s,
        max_frequency_rad_s: band.highest_rad_s,
        max_energy_outside_fraction: fraction.max(previous),
        outside_range: conventions.outside_range,
    });
}

/// A sea state's echo with m0, Tz and Tp of the spectrum as discretised on the case's grid
/// (what the statistics are computed from, §4.4).
pub fn discretised(echo: &SeaStateOutput, case: &SeaStateCase) -> SeaStateOutput {
    let grid = &case.grid().grid;
    let sea_state = &case.exposure().sea_state;
    let (mut m0, mut m2, mut peak) = (0.0, 0.0, (0.0, 0.0));
    for (&omega, &weight) in grid.frequencies_rad_s().iter().zip(grid.weights_rad_s()) {
        let density = sea_state.density(omega);
        m0 += weight * density;
        m2 += weight * density * omega * omega;
        if density > peak.1 {
            peak = (omega, density);
        }
    }
    SeaStateOutput {
        m0_m2: m0,
        zero_upcrossing_period_s: 2.0 * std::f64::consts::PI * (m0 / m2).sqrt(),
        peak_period_s: 2.0 * std::f64::consts::PI / peak.0,
        ..echo.clone()
    }
}

/// The resolved long-term case for `spectral_cases` (or `spectral_case`).
pub fn long_term_case(
    load_case_id: Option<String>,
    climate: &ValidClimate,
    exceedance: &ValidExceedance,
    grid: &CaseGrid,
) -> SpectralCaseOutput {
    SpectralCaseOutput {
        load_case_id,
        kind: SpectralKindOutput::Spectral,
        speed_knots: climate.speed_knots,
        speed_origin: climate.speed_origin,
        climate: Some(climate.echo.clone()),
        frequency_grid: Some(frequency_grid(grid)),
        exceedance: Some(exceedance.echo.clone()),
        sea_state: None,
        regular_wave: None,
        motion_statistics: None,
        motion_statistics_details: None,
    }
}

/// The twelve long-term motion statistics of `case` (§11) in the shape of
/// `ship.motion_statistics`, and their details.
pub fn motion_statistics(
    case: &ClimateCase,
    exceedance: &ValidExceedance,
) -> Result<(MotionStatisticsOutput, MotionStatisticsDetailsOutput), ApiError> {
    let responses = case
        .motion_statistics(exceedance.weighting, exceedance.exceedance)
        .map_err(internal)?;
    // One detail per quantity, in the order of MotionQuantity::ALL (displacements, then
    // accelerations, each surge … yaw), which is the order of `responses`.
    let detail = |(quantity, response): (&MotionQuantity, &LongTermResponse)| {
        let (value, unit) = match quantity {
            MotionQuantity::Displacement(dof) if dof.is_rotation() => (
                response.design_value.to_degrees(),
                MotionQuantityUnitOutput::Degree,
            ),
            MotionQuantity::Displacement(_) => {
                (response.design_value, MotionQuantityUnitOutput::Metre)
            }
            MotionQuantity::Acceleration(dof) if dof.is_rotation() => (
                response.design_value,
                MotionQuantityUnitOutput::RadianPerSecondSquared,
            ),
            MotionQuantity::Acceleration(_) => (
                response.design_value,
                MotionQuantityUnitOutput::MetrePerSecondSquared,
            ),
        };
        MotionStatisticsDetail {
            value,
            unit,
            equivalent_exceedance_probability_per_cycle: matches!(
                exceedance.exceedance,
                Exceedance::ReturnPeriodYears(_)
            )
            .then_some(response.exceedance_probability_per_cycle),
            mean_zero_upcrossing_period_s: response.mean_zero_upcrossing_period_s,
            contributions: contributions(case.climate(), &response.contributions),
        }
    };
    let mut twelve = MotionQuantity::ALL.iter().zip(&responses).map(detail);
    let mut next = || twelve.next().ok_or(ApiError::Internal);
    let details = MotionStatisticsDetailsOutput {
        surge_m: next()?,
        sway_m: next()?,
        heave_m: next()?,
        roll_deg: next()?,
        pitch_deg: next()?,
        yaw_deg: next()?,
        surge_m_s2: next()?,
        sway_m_s2: next()?,
        heave_m_s2: next()?,
        roll_rad_s2: next()?,
        pitch_rad_s2: next()?,
        yaw_rad_s2: next()?,
    };
    let statistics = MotionStatisticsOutput {
        amplitudes: MotionAmplitudesOutput {
            surge_m: details.surge_m.value,
            sway_m: details.sway_m.value,
            heave_m: details.heave_m.value,
            roll_deg: details.roll_deg.value,
            pitch_deg: details.pitch_deg.value,
            yaw_deg: details.yaw_deg.value,
        },
        accelerations: MotionAccelerationsOutput {
            surge_m_s2: details.surge_m_s2.value,
            sway_m_s2: details.sway_m_s2.value,
            heave_m_s2: details.heave_m_s2.value,
            roll_rad_s2: details.roll_rad_s2.value,
            pitch_rad_s2: details.pitch_rad_s2.value,
            yaw_rad_s2: details.yaw_rad_s2.value,
        },
    };
    Ok((statistics, details))
}

/// The warning `large_roll` when the long-term roll exceeds 0.3 rad (§15): the first-order
/// gravity term then overstates g·sin φ and the deck normal force.
pub fn large_roll(roll_deg: f64, warnings: &mut Vec<SpectralWarningOutput>) {
    if roll_deg.to_radians() > 0.3 {
        warnings.push(SpectralWarningOutput {
            code: SpectralWarningCodeOutput::LargeRoll,
            message: format!(
                "the long-term roll is {roll_deg:.1}°, above 0.3 rad (17.2°): the linear model \
                 overstates g·sin φ and the deck's normal force, unconservative for sliding; \
                 re-run the governing attitude as an instant"
            ),
            pointer: "/ship/raos".to_owned(),
        });
    }
}

/// A case the grid or the table's band cannot hold (§4.4 step 2, §2.3 step 7): a 422 at
/// the case, known only once its grid is chosen.
pub fn case_refused(pointer: &str, error: &CaseError) -> ApiError {
    ApiError::InvalidRequest(vec![FieldError {
        pointer: pointer.to_owned(),
        message: error.to_string(),
    }])
}

/// A long-term solve that fails on values the validation admitted is a bug, not the client's
/// fault.
pub fn internal(error: LongTermError) -> ApiError {
    tracing::error!(%error, "a long-term solve failed on validated inputs");
    ApiError::Internal
}
