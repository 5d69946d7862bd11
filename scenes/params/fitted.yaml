# Fitted rotor, power and current curves and base-vehicle mass properties.
# Written by `rotochute calibrate` (engine/calib, docs/calibration.md); do not edit by
# hand: re-run it.  Fixed start, deterministic; fit integration step 0.002 s.
rotor:
  # Stage 1 (Nelder-Mead, 300 engine evaluations of systems 1, 2 and the 2009 hop):
  # max altitude, climb-rate plateau, peak thrust (in ground effect) and range of
  # CALIBRATION.md B1-B3, weights 1 / 1 / 0.5 / 0.3; objective 0.006577.
  thrust_coeff_N_per_rpm2: 1.41923e-07   # k_T, out of ground effect
  ge_gain: 0.472391                   # a in G = 1 + a exp(-h / (b R))
  ge_length: 1.80482                  # b, rotor radii
  # Stage 2: the three published power peaks (111, 39, 22.2 W; B1-B3) on the fitted
  # motion; same decay length as the thrust.  Objective 0.0004581.
  power_coeff_W: 0.798917             # k_P at 1000 r/min
  power_exp: 3.5545                   # n_P
  power_ge_gain: 0                    # a_P
  power_ge_length: 1.80482
  # Current law fitted to the hop counts (228, 33, 289 hops; B1-B3), not to the power
  # (Known tensions: the 111 W peak is not the level during the pulse).  Objective 0.000183.
  current_coeff_A: 0.184991           # k_I at 1000 r/min
  current_exp: 2.97314                # n_I
  pulse_definition: profile           # docs/calibration.md: the published numbers favour it
# Base vehicle (no IM, no battery) and battery, in closed form from the two composite
# configurations of the performance paper's Table 2 (CALIBRATION.md A3/A4; A2 is
# inconsistent with them and not used).  Battery masses from A5 (13.7 / 19.8 / 24.6 g).
base:
  mass_g: 64.6                        # 90.4 - 19.8 - 6 = 88.3 - 13.7 - 10
  cg_sl_cm: -0.0252978                # least squares with battery SL and Ixz (2 SL, 2 Ixz equations)
  cg_wl_cm: 19.3012                   # the two WL moment balances, solved with the battery WL
  ixx_gcm2: 3041.08         # about the base CG
  iyy_gcm2: 3219.51
  izz_gcm2: 736.657
  ixz_gcm2: 10.125         # tensor element; same least squares
battery:
  sl_cm: 0.0843114                    # same least squares
  wl_cm: 24.4131                      # solved with the base WL
  kxx_cm2: 0          # own inertia per gram (negative solutions clamped to 0)
  kyy_cm2: 0
  kzz_cm2: 1.38935
# Residuals of the fit (at the fit step; `rotochute validate` gives the full table at
# the scenes' step): case, quantity, published, fitted, error.
#   system1   max altitude m             3.2     3.277   +2.4%
#   system1   max climb rate m/s        5.35     5.456   +2.0%
#   system1   peak thrust N              2.6     2.661   +2.3%
#   system1   range m                    0.9    0.9107   +1.2%
#   system1   hops per battery           228     226.9   -0.5%
#   system1   peak power W               111     110.3   -0.6%
#   system2   max altitude m            17.4      17.3   -0.6%
#   system2   max climb rate m/s         3.6     3.553   -1.3%
#   system2   peak thrust N             1.61     1.578   -2.0%
#   system2   range m                   11.9     11.97   +0.6%
#   system2   hops per battery            33     33.36   +1.1%
#   system2   peak power W                39     39.67   +1.7%
#   jgcd2009  max altitude m            0.77    0.7815   +1.5%
#   jgcd2009  max climb rate m/s         0.9    0.8747   -2.8%
#   jgcd2009  peak thrust N             1.17     1.138   -2.8%
#   jgcd2009  distance m                1.57     1.241  -20.9%
#   jgcd2009  hops per battery           289     287.1   -0.6%
#   jgcd2009  peak power W              22.2     21.95   -1.1%
