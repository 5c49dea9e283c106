//! The ship particulars and the service restriction of the DNV rule motions.

use crate::quantities::{FieldErrors, MAX_DIMENSION_M, MIN_DIMENSION_M, positive};

/// Smallest accepted rule length, in m.
pub const MIN_RULE_LENGTH_M: f64 = 10.0;
/// Largest accepted rule length, in m.
pub const MAX_RULE_LENGTH_M: f64 = 500.0;
/// Smallest accepted block coefficient, dimensionless.
pub const MIN_BLOCK_COEFFICIENT: f64 = 0.3;
/// Largest accepted block coefficient, dimensionless.
pub const MAX_BLOCK_COEFFICIENT: f64 = 1.0;

/// Which ship particular an error is about (so the API can point at the field).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DnvShipField {
    /// The rule length L.
    RuleLength,
    /// The moulded breadth B.
    Breadth,
    /// The moulded depth D.
    Depth,
    /// The block coefficient C_B.
    BlockCoefficient,
    /// The scantling draught T_SC.
    ScantlingDraught,
    /// The draught of the loading condition T_LC.
    Draught,
    /// The roll radius of gyration k_r.
    RollRadiusOfGyration,
    /// The metacentric height GM.
    Gm,
}

/// The ship particulars the rules need, validated: 10 ≤ L ≤ 500 m, 0.3 ≤ C_B ≤ 1.0, and
/// B, D, T_SC, T_LC, k_r, GM each greater than 0 m (and within the sanity limits). Defaults
/// (k_r = 0.39·B, GM = 0.07·B but at least 0.05·B) are the caller's to apply.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DnvShip {
    pub(super) rule_length: f64,
    pub(super) breadth: f64,
    pub(super) depth: f64,
    pub(super) block_coefficient: f64,
    pub(super) scantling_draught: f64,
    pub(super) draught: f64,
    pub(super) roll_radius_of_gyration: f64,
    pub(super) gm: f64,
    pub(super) bilge_keels: bool,
}

impl DnvShip {
    /// Accepts the rule length L, breadth B, depth D (m), block coefficient C_B, scantling
    /// draught T_SC and draught of the loading condition T_LC (m), roll radius of gyration k_r
    /// and metacentric height GM (m), and whether the ship has bilge keels. Every bad
    /// particular is reported, each with its field, in the order of the fields of `DnvParticulars`.
    pub fn new(particulars: &DnvParticulars) -> Result<Self, FieldErrors<DnvShipField>> {
        let DnvParticulars {
            rule_length_m,
            breadth_m,
            depth_m,
            block_coefficient,
            scantling_draught_m,
            draught_m,
            roll_radius_of_gyration_m,
            gm_m,
            bilge_keels,
        } = *particulars;
        let mut errors = FieldErrors::default();
        let dimension = |value| positive(value, MIN_DIMENSION_M, MAX_DIMENSION_M);
        let rule_length = errors.check(
            DnvShipField::RuleLength,
            positive(rule_length_m, MIN_RULE_LENGTH_M, MAX_RULE_LENGTH_M),
        );
        let breadth = errors.check(DnvShipField::Breadth, dimension(breadth_m));
        let depth = errors.check(DnvShipField::Depth, dimension(depth_m));
        let block_coefficient = errors.check(
            DnvShipField::BlockCoefficient,
            positive(
                block_coefficient,
                MIN_BLOCK_COEFFICIENT,
                MAX_BLOCK_COEFFICIENT,
            ),
        );
        let scantling_draught = errors.check(
            DnvShipField::ScantlingDraught,
            dimension(scantling_draught_m),
        );
        let draught = errors.check(DnvShipField::Draught, dimension(draught_m));
        let roll_radius_of_gyration = errors.check(
            DnvShipField::RollRadiusOfGyration,
            dimension(roll_radius_of_gyration_m),
        );
        let gm = errors.check(DnvShipField::Gm, dimension(gm_m));
        match (
            rule_length,
            breadth,
            depth,
            block_coefficient,
            scantling_draught,
            draught,
            roll_radius_of_gyration,
            gm,
        ) {
            (
                Some(rule_length),
                Some(breadth),
                Some(depth),
                Some(block_coefficient),
                Some(scantling_draught),
                Some(draught),
                Some(roll_radius_of_gyration),
                Some(gm),
            ) => Ok(Self {
                rule_length,
                breadth,
                depth,
                block_coefficient,
                scantling_draught,
                draught,
                roll_radius_of_gyration,
                gm,
                bilge_keels,
            }),
            _ => Err(errors),
        }
    }

    /// The rule length L, in m.
    pub fn rule_length(&self) -> f64 {
        self.rule_length
    }

    /// The moulded breadth B, in m.
    pub fn breadth(&self) -> f64 {
        self.breadth
    }

    /// The moulded depth D, in m.
    pub fn depth(&self) -> f64 {
        self.depth
    }

    /// The block coefficient C_B, dimensionless.
    pub fn block_coefficient(&self) -> f64 {
        self.block_coefficient
    }

    /// The scantling draught T_SC, in m.
    pub fn scantling_draught(&self) -> f64 {
        self.scantling_draught
    }

    /// The draught of the loading condition T_LC, in m.
    pub fn draught(&self) -> f64 {
        self.draught
    }

    /// The roll radius of gyration k_r, in m.
    pub fn roll_radius_of_gyration(&self) -> f64 {
        self.roll_radius_of_gyration
    }

    /// The metacentric height GM, in m.
    pub fn gm(&self) -> f64 {
        self.gm
    }

    /// Whether the ship has bilge keels.
    pub fn bilge_keels(&self) -> bool {
        self.bilge_keels
    }

    /// The bilge keel factor f_BK, dimensionless: 1.0 with bilge keels, 1.2 without.
    pub fn bilge_keel_factor(&self) -> f64 {
        if self.bilge_keels { 1.0 } else { 1.2 }
    }

    /// The draught factor f_T = T_LC/T_SC limited to 0.5 … 1.0, dimensionless.
    pub fn draught_factor(&self) -> f64 {
        (self.draught / self.scantling_draught).clamp(0.5, 1.0)
    }
}

/// The particulars a DNV ship is built from, by name (m unless stated).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DnvParticulars {
    /// The rule length L, in m.
    pub rule_length_m: f64,
    /// The moulded breadth B, in m.
    pub breadth_m: f64,
    /// The moulded depth D, in m.
    pub depth_m: f64,
    /// The block coefficient C_B, dimensionless.
    pub block_coefficient: f64,
    /// The scantling draught T_SC, in m.
    pub scantling_draught_m: f64,
    /// The draught of the loading condition T_LC, in m.
    pub draught_m: f64,
    /// The roll radius of gyration k_r, in m ([`rule_roll_radius_of_gyration`] gives the
    /// rules' default).
    pub roll_radius_of_gyration_m: f64,
    /// The metacentric height GM, in m ([`rule_gm`] gives the rules' default and floor).
    pub gm_m: f64,
    /// Whether the ship has bilge keels.
    pub bilge_keels: bool,
}

/// The rules' default roll radius of gyration, as a fraction of the breadth: k_r = 0.39·B.
pub const ROLL_RADIUS_PER_BREADTH: f64 = 0.39;
/// The rules' default metacentric height, as a fraction of the breadth: GM = 0.07·B.
pub const GM_PER_BREADTH: f64 = 0.07;
/// The rules' floor on the metacentric height, as a fraction of the breadth: GM ≥ 0.05·B.
pub const MIN_GM_PER_BREADTH: f64 = 0.05;

/// The roll radius of gyration the rules use, in m: the given one, else 0.39·B.
pub fn rule_roll_radius_of_gyration(breadth_m: f64, given_m: Option<f64>) -> f64 {
    given_m.unwrap_or(ROLL_RADIUS_PER_BREADTH * breadth_m)
}

/// The metacentric height the rules use, in m: the given one, else 0.07·B, and never below
/// 0.05·B.
pub fn rule_gm(breadth_m: f64, given_m: Option<f64>) -> f64 {
    given_m
        .unwrap_or(GM_PER_BREADTH * breadth_m)
        .max(MIN_GM_PER_BREADTH * breadth_m)
}

/// The service restriction notation, with its factor f_r.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ServiceRestriction {
    /// Unrestricted service, f_r = 1.0.
    R0,
    /// f_r = 0.9.
    R1,
    /// f_r = 0.8.
    R2,
    /// f_r = 0.7.
    R3,
    /// f_r = 0.6.
    R4,
    /// Enclosed waters, f_r = 0.5.
    Re,
}

impl ServiceRestriction {
    /// Every restriction, from the least restricted.
    pub const ALL: [ServiceRestriction; 6] = [
        ServiceRestriction::R0,
        ServiceRestriction::R1,
        ServiceRestriction::R2,
        ServiceRestriction::R3,
        ServiceRestriction::R4,
        ServiceRestriction::Re,
    ];

    /// The service restriction factor f_r, dimensionless.
    pub fn factor(self) -> f64 {
        match self {
            ServiceRestriction::R0 => 1.0,
            ServiceRestriction::R1 => 0.9,
            ServiceRestriction::R2 => 0.8,
            ServiceRestriction::R3 => 0.7,
            ServiceRestriction::R4 => 0.6,
            ServiceRestriction::Re => 0.5,
        }
    }

    /// The notation, `R0` … `R4` or `RE`.
    pub fn name(self) -> &'static str {
        match self {
            ServiceRestriction::R0 => "R0",
            ServiceRestriction::R1 => "R1",
            ServiceRestriction::R2 => "R2",
            ServiceRestriction::R3 => "R3",
            ServiceRestriction::R4 => "R4",
            ServiceRestriction::Re => "RE",
        }
    }

    /// The restriction of a notation as [`ServiceRestriction::name`] spells it.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|r| r.name() == name)
    }
}
