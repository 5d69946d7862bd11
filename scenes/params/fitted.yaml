# Fitted rotor, power and current curves and base-vehicle mass properties.
# Written by `rotochute calibrate` (calib/, docs/calibration.md); do not edit by
# hand: re-run it.  Fixed start, deterministic; fit integration step 0.002 s.
rotor:
  # Stage 1 (Nelder-Mead, 180 engine evaluations of systems 1, 2 and the 2009 hop):
  # max altitude, range, peak thrust (in ground effect) and the 2009 apex time (stated
  # in the text, weight 1), the climb rate while powered and the 2009 hop's body u at
  # power-off (read off plots, weight 0.5), docs/data.md B1-B3; objective 0.0336.
  thrust_coeff_N_per_rpm2: 1.49763e-07   # k_T, out of ground effect
  ge_gain: 1.7752                     # a in G = 1 + a exp(-h / (b R)) (or capped, ge_model)
  ge_length: 1.85527                  # b, rotor radii
  # Stage 2: the three published power peaks (111, 39, 22.2 W; B1-B3) on the fitted
  # motion; same decay length as the thrust.  Objective 0.0004591.
  power_coeff_W: 0.796595             # k_P at 1000 r/min
  power_exp: 3.5567                   # n_P
  power_ge_gain: 0                    # a_P
  power_ge_length: 1.85527
  # Current law fitted to the six hop counts (228, 33; B4: 289, 245, 214, 191 at the
  # fitted B4 speeds), not to the power (Known tensions: the 111 W peak is not the
  # level during the pulse).  Objective 0.01421.
  current_coeff_A: 0.0997303           # k_I at 1000 r/min
  current_exp: 3.45706                # n_I
  current_ge_gain: -0.95              # a_I: I = k_I (W/1000)^n_I (1 + a_I g(h)), g the thrust's shape
  pulse_definition: profile           # docs/calibration.md: the published numbers favour it
  ge_model: capped                    # ground-effect form (docs/calibration.md)
aero:
  state_source: power              # what switches C_D and the CP (docs/calibration.md)
# Base vehicle (no IM, no battery) and battery, in closed form from the two composite
# configurations of the performance paper's Table 2 (docs/data.md A3/A4; A2 is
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
#   system1   max altitude m             3.2     3.332   +4.1%
#   system1   climb powered m/s         5.35     5.251   -1.9%
#   system1   peak thrust N              2.6     2.397   -7.8%
#   system1   range m                    0.9    0.9491   +5.5%
#   system1   peak power W               111     110.3   -0.6%
#   system2   max altitude m            17.4     18.78   +7.9%
#   system2   climb powered m/s          3.6      3.88   +7.8%
#   system2   peak thrust N             1.61     1.588   -1.3%
#   system2   range m                   11.9      11.8   -0.8%
#   system2   peak power W                39     39.65   +1.7%
#   jgcd2009  max altitude m            0.77    0.7681   -0.2%
#   jgcd2009  climb powered m/s          0.9    0.7661  -14.9%
#   jgcd2009  peak thrust N             1.17     1.177   +0.6%
#   jgcd2009  distance m                1.57     1.616   +2.9%
#   jgcd2009  peak power W              22.2     21.93   -1.2%
#   jgcd2009  apex time s                1.6     1.514   -5.4%
#   jgcd2009  min u powered m/s        -1.66    -1.418  +14.6%
#   system1   hops per battery           228     222.3   -2.5%
#   system2   hops per battery            33     36.48  +10.6%
#   B4 hop 1  hops per battery           289       284   -1.7%
#   B4 hop 2  hops per battery           245     241.1   -1.6%
#   B4 hop 3  hops per battery           214     207.6   -3.0%
#   B4 hop 4  hops per battery           191       185   -3.1%
