//! The verdict on one cargo item: pass or fail, and the row that governs it
//! (`docs/model.md` §7.7).
//!
//! Two verdicts stand side by side. *Friction only* asks whether friction and weight alone hold
//! the item: it fails when any motion trend occurs in any direct load case. *Secured* asks whether
//! the securing arrangement holds: it fails when any securing check (CSS Annex 13 or the direct
//! balance with devices) fails in any load case. The verdict that counts is the secured one, with
//! one safeguard: a friction-only trend that no securing check covers (lift, twist, and tipping
//! about an edge that no check balances) still fails the item when it occurs, because nothing
//! says the devices hold it.
//!
//! Every ranking is by [`Trend::more_severe_than`] (utilisation, an occurrence without capacity
//! first); the first candidate in report order wins a tie.

use crate::direct::summary::{CargoSummary, CheckSummary};
use crate::direct::trends::{Trend, TrendKind};
use crate::securing::balance::Check;

/// Pass or fail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Nothing that counts occurs or fails.
    Pass,
    /// A trend occurs or a check fails.
    Fail,
}

impl Verdict {
    fn of(trend: &Trend) -> Self {
        if trend.occurs() {
            Verdict::Fail
        } else {
            Verdict::Pass
        }
    }
}

/// What a governing row is: a motion trend with friction and weight alone, or a securing check.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Governed {
    /// A motion trend of a direct load case, friction and weight alone; its index is the field's.
    FrictionOnly(TrendKind),
    /// A check by the CSS Annex 13 method; its index is the load case's.
    Css(Check),
    /// A check by the direct method with devices; its index is the field's.
    Direct(Check),
}

/// The row that governs a verdict: what, where, and its demand against capacity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoverningRow {
    /// The trend or check.
    pub governed: Governed,
    /// The field (friction only, direct) or load case (CSS) it governs in.
    pub index: usize,
    /// Its demand, capacity and direction.
    pub trend: Trend,
}

/// A verdict and the row that governs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ItemVerdict {
    /// Pass or fail.
    pub verdict: Verdict,
    /// The most severe row.
    pub governing: GoverningRow,
}

/// The verdicts on one cargo item.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CargoVerdicts {
    /// The verdict that counts: the secured one where the item has securing checks (with the
    /// uncovered friction-only trends), else the friction-only one.
    pub overall: ItemVerdict,
    /// Friction and weight alone, over the direct load cases; `None` with only CSS cases.
    pub friction_only: Option<ItemVerdict>,
    /// The securing checks by both methods; `None` without securing checks.
    pub secured: Option<ItemVerdict>,
}

/// The most severe of `rows` (the first wins a tie), as a verdict.
fn most_severe(rows: impl IntoIterator<Item = GoverningRow>) -> Option<ItemVerdict> {
    let governing = rows.into_iter().reduce(|best, row| {
        if row.trend.more_severe_than(&best.trend) {
            row
        } else {
            best
        }
    })?;
    Some(ItemVerdict {
        verdict: Verdict::of(&governing.trend),
        governing,
    })
}

/// The securing checks that hold a cargo item against a trend: none for lift and twist, which
/// no check balances.
fn covering_checks(kind: TrendKind) -> Vec<Check> {
    match kind {
        TrendKind::SlideLongitudinal => vec![Check::SlideForward, Check::SlideAft],
        TrendKind::SlideTransverse => vec![Check::SlidePort, Check::SlideStarboard],
        TrendKind::SlideHorizontal => vec![
            Check::SlidePort,
            Check::SlideStarboard,
            Check::SlideForward,
            Check::SlideAft,
        ],
        TrendKind::Tip(edge) => vec![Check::Tip(edge)],
        TrendKind::Lift | TrendKind::Twist => Vec::new(),
    }
}

/// The verdicts on one cargo item from its direct summary (`None` with only CSS cases) and its
/// securing checks; `None` when it has neither.
pub fn verdicts(direct: Option<&CargoSummary>, checks: &[CheckSummary]) -> Option<CargoVerdicts> {
    let friction_rows: Vec<GoverningRow> = direct
        .map(|summary| {
            TrendKind::ALL.map(|kind| {
                let governing = summary.governing(kind);
                GoverningRow {
                    governed: Governed::FrictionOnly(kind),
                    index: governing.field,
                    trend: governing.trend,
                }
            })
        })
        .into_iter()
        .flatten()
        .collect();
    let check_rows: Vec<GoverningRow> = checks
        .iter()
        .flat_map(|summary| {
            let css = summary.css.map(|(index, trend)| GoverningRow {
                governed: Governed::Css(summary.check),
                index,
                trend,
            });
            let direct = summary.direct.map(|(index, trend)| GoverningRow {
                governed: Governed::Direct(summary.check),
                index,
                trend,
            });
            css.into_iter().chain(direct)
        })
        .collect();
    let friction_only = most_severe(friction_rows.iter().copied());
    let secured = most_severe(check_rows.iter().copied());
    let covered = |row: &GoverningRow| match row.governed {
        Governed::FrictionOnly(kind) => {
            let covering = covering_checks(kind);
            !covering.is_empty()
                && covering
                    .iter()
                    .all(|check| checks.iter().any(|summary| summary.check == *check))
        }
        Governed::Css(_) | Governed::Direct(_) => false,
    };
    let overall = match secured {
        Some(_) => most_severe(
            check_rows
                .iter()
                .copied()
                .chain(friction_rows.iter().copied().filter(|row| !covered(row))),
        ),
        None => friction_only,
    }?;
    Some(CargoVerdicts {
        overall,
        friction_only,
        secured,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cargo::footprint::TippingEdge;
    use crate::direct::summary::Governing;

    /// A direct summary in which every trend governs in field 0 at 10/100 (utilisation 0.1),
    /// but `kind`, which governs in field 3 with `trend`.
    fn direct_with(kind: TrendKind, trend: Trend) -> CargoSummary {
        CargoSummary {
            cargo: 0,
            governing: TrendKind::ALL.map(|each| {
                if each == kind {
                    Governing { field: 3, trend }
                } else {
                    Governing {
                        field: 0,
                        trend: Trend::new(10.0, 100.0),
                    }
                }
            }),
        }
    }

    /// The four slides and the two transverse tips by the CSS method (load case 1), each at
    /// 50/100 but the transverse slides at 80/100 (utilisation 0.8): the CSS example's checks.
    fn css_checks() -> Vec<CheckSummary> {
        let slides = [
            Check::SlidePort,
            Check::SlideStarboard,
            Check::SlideForward,
            Check::SlideAft,
        ];
        let tips = [
            Check::Tip(TippingEdge::Port),
            Check::Tip(TippingEdge::Starboard),
        ];
        slides
            .into_iter()
            .chain(tips)
            .map(|check| {
                let demand = match check {
                    Check::SlidePort | Check::SlideStarboard => 80.0,
                    _ => 50.0,
                };
                CheckSummary {
                    check,
                    css: Some((1, Trend::new(demand, 100.0))),
                    direct: None,
                }
            })
            .collect()
    }

    #[test]
    fn an_unsecured_item_fails_on_its_most_severe_trend() {
        // Transverse slide 150 kN against 100 kN of friction: utilisation 1.5 > 1, fails.
        let direct = direct_with(TrendKind::SlideTransverse, Trend::new(150.0, 100.0));
        let verdicts = verdicts(Some(&direct), &[]).unwrap();
        assert_eq!(verdicts.secured, None);
        assert_eq!(verdicts.friction_only, Some(verdicts.overall));
        assert_eq!(verdicts.overall.verdict, Verdict::Fail);
        let governing = verdicts.overall.governing;
        assert_eq!(
            governing.governed,
            Governed::FrictionOnly(TrendKind::SlideTransverse)
        );
        assert_eq!(governing.index, 3);
        assert_eq!(governing.trend.utilization(), Some(1.5));
    }

    #[test]
    fn a_slide_the_lashings_hold_does_not_fail_a_secured_item() {
        // Friction alone: slide 1.5 (fails). The CSS slide checks cover it and pass; the most
        // severe check is a transverse slide at 80/100 = 0.8.
        let direct = direct_with(TrendKind::SlideTransverse, Trend::new(150.0, 100.0));
        let verdicts = verdicts(Some(&direct), &css_checks()).unwrap();
        assert_eq!(verdicts.friction_only.unwrap().verdict, Verdict::Fail);
        assert_eq!(verdicts.secured.unwrap().verdict, Verdict::Pass);
        assert_eq!(verdicts.overall, verdicts.secured.unwrap());
        let governing = verdicts.overall.governing;
        assert_eq!(governing.governed, Governed::Css(Check::SlidePort));
        assert_eq!(governing.index, 1);
        assert_eq!(governing.trend.utilization(), Some(0.8));
    }

    #[test]
    fn a_trend_no_check_covers_still_fails_a_secured_item() {
        // Lift: vertical demand 120 kN against a weight of 100 kN (1.2), no securing check for
        // it. Tipping forward at 1.1: the CSS method checks only the transverse tips.
        for (kind, trend) in [
            (TrendKind::Lift, Trend::new(120.0, 100.0)),
            (
                TrendKind::Tip(TippingEdge::Forward),
                Trend::new(110.0, 100.0),
            ),
        ] {
            let direct = direct_with(kind, trend);
            let verdicts = verdicts(Some(&direct), &css_checks()).unwrap();
            assert_eq!(verdicts.secured.unwrap().verdict, Verdict::Pass);
            assert_eq!(verdicts.overall.verdict, Verdict::Fail, "{kind:?}");
            assert_eq!(
                verdicts.overall.governing.governed,
                Governed::FrictionOnly(kind)
            );
        }
    }

    #[test]
    fn a_failing_check_fails_the_item_and_governs_it() {
        // One CSS check at 120/100 = 1.2 against friction-only trends at 0.1.
        let direct = direct_with(TrendKind::Lift, Trend::new(10.0, 100.0));
        let mut checks = css_checks();
        checks[5].css = Some((2, Trend::new(120.0, 100.0)));
        let verdicts = verdicts(Some(&direct), &checks).unwrap();
        assert_eq!(verdicts.friction_only.unwrap().verdict, Verdict::Pass);
        assert_eq!(verdicts.overall.verdict, Verdict::Fail);
        assert_eq!(
            verdicts.overall.governing.governed,
            Governed::Css(Check::Tip(TippingEdge::Starboard))
        );
        assert_eq!(verdicts.overall.governing.index, 2);
    }

    #[test]
    fn with_only_css_cases_the_checks_decide_and_nothing_is_friction_only() {
        let verdicts = verdicts(None, &css_checks()).unwrap();
        assert_eq!(verdicts.friction_only, None);
        assert_eq!(verdicts.overall, verdicts.secured.unwrap());
        assert!(super::verdicts(None, &[]).is_none());
    }
}
