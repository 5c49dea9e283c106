//! The 22 DNV dynamic load cases (Sec.2) and their load combination factors.

/// Largest L₁ of the load combination factors, in m (`L₁ = min(L, 250)`).
pub const MAX_FACTOR_LENGTH_M: f64 = 250.0;

/// The nine load combination factors of one load case, dimensionless.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LoadCombinationFactors {
    /// C_XS, on the surge acceleration.
    pub c_xs: f64,
    /// C_XP, on the pitch acceleration in a_X.
    pub c_xp: f64,
    /// C_XG, on the gravity component of pitch.
    pub c_xg: f64,
    /// C_YS, on the sway acceleration.
    pub c_ys: f64,
    /// C_YR, on the roll acceleration in a_Y.
    pub c_yr: f64,
    /// C_YG, on the gravity component of roll.
    pub c_yg: f64,
    /// C_ZH, on the heave acceleration.
    pub c_zh: f64,
    /// C_ZR, on the roll acceleration in a_Z.
    pub c_zr: f64,
    /// C_ZP, on the pitch acceleration in a_Z.
    pub c_zp: f64,
}

impl LoadCombinationFactors {
    /// Every factor reversed (a "-2" case from its "-1" case).
    fn reversed(self) -> Self {
        Self {
            c_xs: -self.c_xs,
            c_xp: -self.c_xp,
            c_xg: -self.c_xg,
            c_ys: -self.c_ys,
            c_yr: -self.c_yr,
            c_yg: -self.c_yg,
            c_zh: -self.c_zh,
            c_zr: -self.c_zr,
            c_zp: -self.c_zp,
        }
    }

    /// C_YS, C_YR, C_YG and C_ZR reversed (an "S" case from its "P" case).
    fn mirrored(self) -> Self {
        Self {
            c_ys: -self.c_ys,
            c_yr: -self.c_yr,
            c_yg: -self.c_yg,
            c_zr: -self.c_zr,
            ..self
        }
    }

    /// The factors with their names, in the order C_XS, C_XP, C_XG, C_YS, C_YR, C_YG, C_ZH,
    /// C_ZR, C_ZP.
    pub fn named(&self) -> [(&'static str, f64); 9] {
        [
            ("C_XS", self.c_xs),
            ("C_XP", self.c_xp),
            ("C_XG", self.c_xg),
            ("C_YS", self.c_ys),
            ("C_YR", self.c_yr),
            ("C_YG", self.c_yg),
            ("C_ZH", self.c_zh),
            ("C_ZR", self.c_zr),
            ("C_ZP", self.c_zp),
        ]
    }
}

/// The seven kinds of dynamic load case (the columns of the factor table): head sea (HSM,
/// HSA), following sea (FSM), beam sea (BSR, BSP) and oblique sea (OST, OSA).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DnvFamily {
    /// HSM, head sea, maximum vertical bending moment.
    Hsm,
    /// HSA, head sea, maximum vertical acceleration.
    Hsa,
    /// FSM, following sea, maximum bending moment.
    Fsm,
    /// BSR, beam sea, maximum roll.
    Bsr,
    /// BSP, beam sea, maximum pressure at the waterline.
    Bsp,
    /// OST, oblique sea, maximum torsion.
    Ost,
    /// OSA, oblique sea, maximum pitch acceleration.
    Osa,
}

impl DnvFamily {
    /// Every family, in the order of the rules' table.
    pub const ALL: [DnvFamily; 7] = [
        DnvFamily::Hsm,
        DnvFamily::Hsa,
        DnvFamily::Fsm,
        DnvFamily::Bsr,
        DnvFamily::Bsp,
        DnvFamily::Ost,
        DnvFamily::Osa,
    ];

    /// The rules' three letters.
    pub fn code(self) -> &'static str {
        match self {
            DnvFamily::Hsm => "HSM",
            DnvFamily::Hsa => "HSA",
            DnvFamily::Fsm => "FSM",
            DnvFamily::Bsr => "BSR",
            DnvFamily::Bsp => "BSP",
            DnvFamily::Ost => "OST",
            DnvFamily::Osa => "OSA",
        }
    }

    /// Whether its cases come as a port ("P") and a starboard ("S") pair: the beam and
    /// oblique seas.
    pub const fn has_sides(self) -> bool {
        matches!(
            self,
            DnvFamily::Bsr | DnvFamily::Bsp | DnvFamily::Ost | DnvFamily::Osa
        )
    }

    /// The factors of the "-1" (and, for the beam and oblique seas, "P") case, for `f = f_T`
    /// and `L₁ = min(L, 250)` in m.
    fn first_factors(self, f: f64, l1: f64) -> LoadCombinationFactors {
        let factors = |c: [f64; 9]| LoadCombinationFactors {
            c_xs: c[0],
            c_xp: c[1],
            c_xg: c[2],
            c_ys: c[3],
            c_yr: c[4],
            c_yg: c[5],
            c_zh: c[6],
            c_zr: c[7],
            c_zp: c[8],
        };
        #[rustfmt::skip]
        let table = match self {
            //                   C_XS             C_XP              C_XG            C_YS             C_YR             C_YG             C_ZH             C_ZR             C_ZP
            DnvFamily::Hsm => [0.6 - 0.2 * f,   -0.15 - l1 / 300.0, 0.6,          0.0,             0.0,             0.0,             0.5 * f - 0.15,  0.0,             -0.7],
            DnvFamily::Hsa => [0.2,             -1.0,             0.4 * f + 0.1,  0.0,             0.0,             0.0,             0.4,             0.0,             -1.0],
            DnvFamily::Fsm => [0.2 - 0.4 * f,   0.15,             -0.2,           0.0,             0.0,             0.0,             0.0,             0.0,             0.15],
            DnvFamily::Bsr => [0.0,             0.0,              0.0,            0.2 - 0.2 * f,   1.0,             -1.0,            0.7 - 0.4 * f,   1.0,             0.0],
            DnvFamily::Bsp => [0.0,             0.1 - 0.3 * f,    0.3 * f - 0.1,  -0.9,            0.3,             -0.2,            1.0,             0.3,             0.1 - 0.3 * f],
            DnvFamily::Ost => [0.1 * f - 0.15,  0.7 - 0.3 * f,    0.2 * f - 0.45, 0.0,             0.4 * f - 0.25,  0.1 - 0.2 * f,   0.2 * f - 0.05,  0.4 * f - 0.25,  0.7 - 0.3 * f],
            DnvFamily::Osa => [-0.45,           0.5,              -0.8,           -0.2 - 0.1 * f,  0.3 - 0.2 * f,   0.1 * f - 0.2,   -0.2 * f,        0.3 - 0.2 * f,   1.0],
        };
        factors(table)
    }
}

/// Which side a beam or oblique sea case has down: "P" or "S".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DnvSide {
    /// "P".
    Port,
    /// "S".
    Starboard,
}

/// One of the 22 dynamic load cases: a family, its "-1" or "-2" extreme, and for the beam and
/// oblique seas its side. Its name is formatted from these (`HSM-1`, `BSR-2S`), so the list of
/// cases, their names and their table columns cannot drift apart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct DnvCase {
    /// Its column of the factor table.
    pub family: DnvFamily,
    /// Whether it is the "-2" case: every factor of the "-1" case reversed.
    pub second: bool,
    /// Its side, for the beam and oblique seas; `None` for head and following seas.
    pub side: Option<DnvSide>,
}

impl DnvCase {
    /// Every load case, in the order of the rules' table: by family, then side, then extreme.
    pub const ALL: [DnvCase; 22] = {
        let mut all = [DnvCase {
            family: DnvFamily::Hsm,
            second: false,
            side: None,
        }; 22];
        let (mut index, mut family) = (0, 0);
        while family < DnvFamily::ALL.len() {
            let kind = DnvFamily::ALL[family];
            let sides: &[Option<DnvSide>] = if kind.has_sides() {
                &[Some(DnvSide::Port), Some(DnvSide::Starboard)]
            } else {
                &[None]
            };
            let mut side = 0;
            while side < sides.len() {
                let mut extreme = 0;
                while extreme < 2 {
                    all[index] = DnvCase {
                        family: kind,
                        second: extreme == 1,
                        side: sides[side],
                    };
                    index += 1;
                    extreme += 1;
                }
                side += 1;
            }
            family += 1;
        }
        all
    };

    /// The rules' name of the case, e.g. `HSM-1`, `BSR-2S`.
    pub fn name(self) -> String {
        let side = match self.side {
            None => "",
            Some(DnvSide::Port) => "P",
            Some(DnvSide::Starboard) => "S",
        };
        format!(
            "{}-{}{side}",
            self.family.code(),
            if self.second { 2 } else { 1 }
        )
    }

    /// The case of a name exactly as [`DnvCase::name`] spells it (upper case), if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|case| case.name() == name)
    }

    /// The case's load combination factors for the draught factor `f = f_T` and the rule
    /// length L in m (`L₁ = min(L, 250)`): the table's "-1"/"P" column, every factor reversed
    /// for "-2", and C_YS, C_YR, C_YG, C_ZR reversed for "S".
    pub fn factors(self, draught_factor: f64, rule_length_m: f64) -> LoadCombinationFactors {
        let l1 = rule_length_m.min(MAX_FACTOR_LENGTH_M);
        let mut factors = self.family.first_factors(draught_factor, l1);
        if self.second {
            factors = factors.reversed();
        }
        if self.side == Some(DnvSide::Starboard) {
            factors = factors.mirrored();
        }
        factors
    }

    /// The factor f_β on all of the case's accelerations, dimensionless: 0.8 for BSR and BSP,
    /// 1.0 otherwise.
    pub fn f_beta(self) -> f64 {
        match self.family {
            DnvFamily::Bsr | DnvFamily::Bsp => 0.8,
            _ => 1.0,
        }
    }
}
