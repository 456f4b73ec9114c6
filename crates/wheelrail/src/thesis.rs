//! Numbers printed in the thesis and in independent references, in one
//! place, each with its source. The report sets ours beside these; no test
//! takes its expected value from our own output.

/// Moas (1987), §4.4, Example #1: semi-axis `a` = 0.154 in (graph-read
/// factors k = 0.70, c_b = 0.78 from Boresi's Figure 5).
pub const EX1_A_IN: f64 = 0.154;
/// Moas (1987), §4.4, Example #1: semi-axis `b` = 0.108 in.
pub const EX1_B_IN: f64 = 0.108;
/// Moas (1987), §4.4, Example #1: σ_max = 104 ksi (c_σ = 0.73 graph-read).
pub const EX1_SIGMA_MAX_KSI: f64 = 104.0;
/// Moas (1987), §4.4, Example #1: Δ = 7.55e-7 in³/lb.
pub const EX1_DELTA_IN3_PER_LB: f64 = 7.55e-7;

// The independent mpmath evaluation of Example #1 (a, b, p0, approach) is
// `wheelrail_contact::literature::MOAS_EX1_MPMATH_*`, beside the other
// Moas constants, so that the FE tests of wheelrail-fem read the same copy.

/// Moas (1987), §5.4: lateral displacement at flanging for the CNA 33-inch
/// wheel on AREA 132-lb rail, x_f = 0.0325 ft.
pub const XF_FT: f64 = 0.0325;

/// The Manchester-benchmark S1002/UIC60 pair's rigid contact-point jumps
/// "at shifts of roughly 0.2, 4.8 and 6.25 mm; only the last is flange
/// contact" (project issue #4; an outside figure, not our output) \[m\].
pub const MBENCH_JUMPS_M: [f64; 3] = [0.2e-3, 4.8e-3, 6.25e-3];

/// Second method for the subsurface maxima of Example #1: Boussinesq's
/// point-load solution summed over the Hertz pressure by 400×400-point
/// Gauss–Legendre quadrature, maxima by golden section
/// (`data/reference/hertz_axis_boussinesq.py`, output in `.out`): τ_max \[Pa\].
pub const EX1_BOUSSINESQ_TAU_MAX_PA: f64 = 229_678_042.154_145_24;
/// Same source: depth of τ_max \[m\] (a flat maximum: ~1e-8 relative).
pub const EX1_BOUSSINESQ_Z_TAU_MAX_M: f64 = 1.520_342_859_385_939e-3;
/// Same source: maximum octahedral shear stress \[Pa\].
pub const EX1_BOUSSINESQ_TAU_OCT_PA: f64 = 209_650_420.727_715_7;

/// Moas (1987), §4.6, Table 1: normalised creep force F/(μN) of the ABAQUS
/// rolling model (Example #3, the Example #1 cylinders) at longitudinal
/// creepage 0.001, for stiffness-in-stick 1e7 and 1e8; 5e8 did not converge.
pub const TABLE1_CREEPAGE: f64 = 0.001;
/// Same source: (SIS, F/(μN)) pairs.
pub const TABLE1_FE_NORMALISED: [(f64, f64); 2] = [(1e7, 0.0371), (1e8, 0.2500)];

// ---- Moas (1987), section 5.4: the steady-curving example (Figure 26) ----

/// Moas (1987), §5.4, Figure 26: track semi-gauge a = 2.2083 ft.
pub const CURVE_SEMI_GAUGE_FT: f64 = 2.2083;
/// Moas (1987), §5.4, Figure 26: superelevation φ_SE = 0.2264 rad (as printed).
pub const CURVE_SUPERELEVATION_RAD: f64 = 0.2264;
/// Moas (1987), §5.4, first case (Figures 27–29): curve radius R = 1145 ft, speed varied.
pub const CURVE_RADIUS_FT: f64 = 1145.0;
/// Moas (1987), §5.4, second case (Figures 30–32): speed V = 75 ft/s, radius varied.
pub const CURVE_SPEED_FT_S: f64 = 75.0;
/// Moas (1987), end of §5.4: the five conclusions of the two curving cases, in its words.
pub const CURVE_CONCLUSIONS: [&str; 5] = [
    "The wheelset yaw is coupled to the wheelset lateral load. A cant deficiency results in a lateral force unbalance and wheelset yaw.",
    "The wheelset lateral displacement is coupled to the wheelset yaw moment. In curving, a yaw moment is produced from the unbalance of the longitudinal creep forces.",
    "During flanging, the longitudinal creep forces developed at the two contact points of the flanging wheel are in opposite directions. This produces a moment that balances the net yaw moment due to curving.",
    "The normal loads at the wheels are proportional to the cant deficiency for single-point contact.",
    "The change in the wheelset spin angular velocity is proportional to the cant deficiency.",
];

// ---- Moas (1987), section 4.5: Example #2, the non-Hertzian static contact ----

/// Moas (1987), §4.5, Example #2 (non-Hertzian): body 1's radius in the
/// rolling direction, R1 = 16.5 in (as Example #1).
pub const EX2_R1_IN: f64 = 16.5;
/// Same source: body 1's lateral radius R'1 = 14.0 in for z > 0 (R'1 = ∞
/// for z < 0; the thesis' z is our lateral y).
pub const EX2_R1P_POSITIVE_Z_IN: f64 = 14.0;
/// Same source: body 2, the cylinder of Example #1, R'2 = 10.0 in (R2 = ∞);
/// both bodies pressed together by P = 3500 lb.
pub const EX2_R2P_IN: f64 = 10.0;
