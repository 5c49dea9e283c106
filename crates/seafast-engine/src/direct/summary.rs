//! The summary of an analysis: per cargo item, the governing case of each trend, and the
//! securing checks by the CSS method and by the direct method side by side.

use crate::css::assessment::CssResult;
use crate::direct::analysis::CargoResult;
use crate::direct::trends::{Trend, TrendKind};
use crate::securing::balance::{Balance, Check};

/// The most severe result of one trend for one cargo item.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Governing {
    /// Index of the field in the expanded list.
    pub field: usize,
    /// Its trend.
    pub trend: Trend,
}

/// The governing results of one cargo item.
#[derive(Debug, Clone, PartialEq)]
pub struct CargoSummary {
    /// Index of the cargo item.
    pub cargo: usize,
    /// The governing result of each trend kind, indexed in [`TrendKind::ALL`] order.
    pub governing: [Governing; TrendKind::ALL.len()],
}

impl CargoSummary {
    /// The governing result of one trend kind.
    pub fn governing(&self, kind: TrendKind) -> &Governing {
        &self.governing[kind.index()]
    }
}

/// The governing field of each trend among one cargo item's results (the first wins a tie);
/// `None` without results.
pub(crate) fn summarise(cargo: usize, results: &[CargoResult]) -> Option<CargoSummary> {
    let (first, rest) = results.split_first()?;
    let mut governing = TrendKind::ALL.map(|kind| Governing {
        field: first.field,
        trend: *first.trends.get(kind),
    });
    for result in rest {
        // Both in the order of `TrendKind::ALL`: zipped, not looked up kind by kind.
        for (best, (_, candidate)) in governing.iter_mut().zip(result.trends.iter()) {
            if candidate.more_severe_than(&best.trend) {
                *best = Governing {
                    field: result.field,
                    trend: *candidate,
                };
            }
        }
    }
    Some(CargoSummary { cargo, governing })
}

/// The governing result of one securing check by each method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckSummary {
    /// The check.
    pub check: Check,
    /// The load case of the governing CSS result and its trend, if a CSS case checks it.
    pub css: Option<(usize, Trend)>,
    /// The field of the governing direct result and its trend, if a direct result checks it.
    pub direct: Option<(usize, Trend)>,
}

/// The most severe of `(index, balance)` pairs for each check, in order of first appearance.
fn governing_balances<'a>(
    balances: impl Iterator<Item = (usize, &'a Balance)>,
) -> Vec<(Check, usize, Trend)> {
    let mut governing: Vec<(Check, usize, Trend)> = Vec::new();
    for (index, balance) in balances {
        let trend = balance.trend();
        match governing
            .iter_mut()
            .find(|(check, ..)| *check == balance.check)
        {
            Some(best) if trend.more_severe_than(&best.2) => *best = (balance.check, index, trend),
            Some(_) => {}
            None => governing.push((balance.check, index, trend)),
        }
    }
    governing
}

/// The part of a cargo-major list that belongs to one cargo item.
pub fn of_cargo<T>(items: &[T], cargo: usize, cargo_of: impl Fn(&T) -> usize) -> &[T] {
    let start = items.partition_point(|item| cargo_of(item) < cargo);
    let end = items.partition_point(|item| cargo_of(item) <= cargo);
    &items[start..end]
}

/// The securing checks of one cargo item by the CSS method and by the direct method, side by
/// side, from that item's direct and CSS results; empty when neither applies.
pub fn securing_summary(direct: &[CargoResult], css: &[CssResult]) -> Vec<CheckSummary> {
    let by_css = governing_balances(css.iter().flat_map(|result| {
        result
            .balances
            .iter()
            .map(move |balance| (result.load_case, balance))
    }));
    let by_direct = governing_balances(direct.iter().flat_map(|result| {
        result
            .securing
            .iter()
            .flatten()
            .map(move |balance| (result.field, balance))
    }));
    let mut checks: Vec<Check> = by_css
        .iter()
        .chain(&by_direct)
        .map(|(check, ..)| *check)
        .collect();
    checks.sort_by_key(|check| check.index());
    checks.dedup();
    checks
        .into_iter()
        .map(|check| {
            let find = |list: &[(Check, usize, Trend)]| {
                list.iter()
                    .find(|(candidate, ..)| *candidate == check)
                    .map(|(_, index, trend)| (*index, *trend))
            };
            CheckSummary {
                check,
                css: find(&by_css),
                direct: find(&by_direct),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ShipPoint;
    use crate::cargo::Cargo;
    use crate::cargo::distribution::MassDistribution;
    use crate::direct::analysis::analyse;
    use crate::fixtures::{block, heel};
    use crate::load_case::expand;
    use crate::quantities::FrictionCoefficient;
    use crate::quantities::Gravity;

    #[test]
    fn summary_picks_the_most_severe_case_per_trend() {
        // Heels of 5°, 25° and 10° on μ = 0.3: the transverse slide governs at 25°
        // (utilisation tan 25°/0.3 = 1.554), and occurs.
        let cargo = vec![
            Cargo::new(
                MassDistribution::continuum(vec![block(10.0, [0.0, 0.0, 1.0], [4.0, 4.0, 2.0])])
                    .unwrap(),
                None,
                FrictionCoefficient::new(0.3).unwrap(),
            )
            .unwrap(),
        ];
        let cases = vec![heel("a", 5.0), heel("b", 25.0), heel("c", 10.0)];
        let fields = expand(&cases, ShipPoint::origin(), Gravity::STANDARD);
        let analysis = analyse(&cargo, &fields, Gravity::STANDARD, false, &|| false).unwrap();
        assert_eq!(analysis.results.len(), 3);
        let summary = &analysis.summary[0];
        let governing = summary.governing(TrendKind::SlideTransverse);
        assert!(governing.trend.occurs());
        assert_eq!(governing.field, 1);
        assert!(
            (governing.trend.utilization().unwrap() - 25f64.to_radians().tan() / 0.3).abs() < 1e-12
        );
        // Nothing lifts: every lift utilisation is 1 − cos φ, largest at 25° as well.
        assert_eq!(summary.governing(TrendKind::Lift).field, 1);
    }
}
