//! `--format table`: the answers as a person reads them, one row per cargo item (or point),
//! columns padded to their widest cell.

use crate::api::wire::{
    AccelerationResponse, AnalysisResponse, LimitsResponse, MotionStatisticsResponse,
};

use super::json_name;

/// `rows` under `headers`, each column as wide as its widest cell, two spaces apart.
fn render(headers: &[&str], rows: &[Vec<String>]) -> String {
    let mut widths: Vec<usize> = headers
        .iter()
        .map(|header| header.chars().count())
        .collect();
    for row in rows {
        for (width, cell) in widths.iter_mut().zip(row) {
            *width = (*width).max(cell.chars().count());
        }
    }
    let line = |cells: &mut dyn Iterator<Item = &str>| {
        let padded: Vec<String> = cells
            .zip(&widths)
            .map(|(cell, width)| format!("{cell:<width$}"))
            .collect();
        let mut text = padded.join("  ").trim_end().to_owned();
        text.push('\n');
        text
    };
    let mut text = line(&mut headers.iter().copied());
    for row in rows {
        text.push_str(&line(&mut row.iter().map(String::as_str)));
    }
    text
}

/// A utilisation to three decimals, or `-` without one.
fn utilization(value: Option<f64>) -> String {
    value.map_or_else(|| "-".to_owned(), |value| format!("{value:.3}"))
}

/// Per cargo item: its verdict and what governs it.
pub fn analyses(response: &AnalysisResponse) -> String {
    let rows: Vec<Vec<String>> = response
        .summary
        .iter()
        .map(|summary| {
            let mut row = vec![summary.cargo_id.clone(), json_name(&summary.verdict)];
            match &summary.governing {
                Some(governing) => row.extend([
                    json_name(&governing.trend),
                    json_name(&governing.method),
                    governing.label.clone(),
                    utilization(governing.utilization),
                ]),
                None => row.extend([
                    "-".to_owned(),
                    "-".to_owned(),
                    "-".to_owned(),
                    "-".to_owned(),
                ]),
            }
            row
        })
        .collect();
    render(
        &[
            "cargo",
            "verdict",
            "governing",
            "method",
            "label",
            "utilisation",
        ],
        &rows,
    )
}

/// Per cargo item: the wave-height limit, what fails first, and the devices per side needed.
pub fn limits(response: &LimitsResponse) -> String {
    let rows: Vec<Vec<String>> = response
        .results
        .iter()
        .map(|result| {
            let limit = if result.passes_in_any_sea {
                "any sea".to_owned()
            } else if result.fails_in_calm_water {
                "fails in calm water".to_owned()
            } else {
                result
                    .max_significant_wave_height_m
                    .map_or_else(|| "-".to_owned(), |height| format!("{height:.2}"))
            };
            vec![
                result.cargo_id.clone(),
                limit,
                result
                    .governing_check
                    .as_ref()
                    .map_or_else(|| "-".to_owned(), json_name),
                result
                    .devices_per_side
                    .map_or_else(|| "-".to_owned(), |count| count.to_string()),
            ]
        })
        .collect();
    render(
        &["cargo", "max Hs (m)", "governing check", "devices per side"],
        &rows,
    )
}

/// Per point and load case: the specific force.
pub fn accelerations(response: &AccelerationResponse) -> String {
    let rows: Vec<Vec<String>> = response
        .results
        .iter()
        .map(|result| {
            let force = &result.specific_force_m_s2;
            vec![
                result.point_id.clone(),
                result.label.clone(),
                format!("{:.3}", force.x),
                format!("{:.3}", force.y),
                format!("{:.3}", force.z),
            ]
        })
        .collect();
    render(
        &["point", "label", "f_x (m/s²)", "f_y (m/s²)", "f_z (m/s²)"],
        &rows,
    )
}

/// The twelve motion statistics with their units and mean periods.
pub fn motion_statistics(response: &MotionStatisticsResponse) -> String {
    let details = &response.details;
    let rows: Vec<Vec<String>> = [
        ("surge", &details.surge_m),
        ("sway", &details.sway_m),
        ("heave", &details.heave_m),
        ("roll", &details.roll_deg),
        ("pitch", &details.pitch_deg),
        ("yaw", &details.yaw_deg),
        ("surge acceleration", &details.surge_m_s2),
        ("sway acceleration", &details.sway_m_s2),
        ("heave acceleration", &details.heave_m_s2),
        ("roll acceleration", &details.roll_rad_s2),
        ("pitch acceleration", &details.pitch_rad_s2),
        ("yaw acceleration", &details.yaw_rad_s2),
    ]
    .into_iter()
    .map(|(name, detail)| {
        vec![
            name.to_owned(),
            format!("{:.4}", detail.value),
            json_name(&detail.unit),
            detail
                .mean_zero_upcrossing_period_s
                .map_or_else(|| "-".to_owned(), |period| format!("{period:.2}")),
        ]
    })
    .collect();
    render(&["quantity", "value", "unit", "mean period (s)"], &rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_as_wide_as_their_widest_cell() {
        // "verdict" (7) is wider than "pass"; "position-10" (11) than "cargo".
        let text = render(
            &["cargo", "verdict"],
            &[
                vec!["position-10".to_owned(), "pass".to_owned()],
                vec!["a".to_owned(), "fail".to_owned()],
            ],
        );
        assert_eq!(
            text,
            "cargo        verdict\nposition-10  pass\na            fail\n"
        );
    }

    #[test]
    fn a_missing_utilisation_is_a_dash() {
        assert_eq!(utilization(None), "-");
        assert_eq!(utilization(Some(1.10760)), "1.108");
    }
}
