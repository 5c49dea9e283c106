//! Response amplitude operators of the ship at its motion reference point (§2, §3).
