# Reference data from outside the thesis: the 4-state large-space-structure model of the
# 1988 MATLAB Robust-Control Toolbox demo `josedemo.m` ("Demo of H-Infinity design for
# Large space structure", R. Y. Chiang & M. G. Safonov 3/88, revision 1.14.4.3), read from
# the public copy HULCBio/MotionStation, Matlab/toolbox/robust/josedemo.m (commit
# 5ae2ec1477c7b6f0e0a2f047d69eb6d10a871847). The thesis says of this model "the state-space
# realization (A_g, B_g, C_g) of the reduced model is given in [25]", and [25] is that
# toolbox's manual; the demo prints the same matrices to five significant digits.
# Only the numbers are taken; no code of the demo is in this project.
source: "josedemo.m, MATLAB Robust-Control Toolbox (Chiang & Safonov, 1988)"
repository: HULCBio/MotionStation
path: Matlab/toolbox/robust/josedemo.m
values:
  Ag:
    - [-9.9005e-01, 4.7491e-04, 4.8994e-01, 1.9219e+00]
    - [9.0643e-04, -9.8765e-01, 1.9010e+00, -4.9180e-01]
    - [-4.9605e-01, -1.9005e+00, -3.1170e+02, 4.9716e+00]
    - [-1.9215e+00, 4.9069e-01, -7.7879e+00, -3.9831e+02]
  Bg:
    - [7.8273e-01, -6.1398e-01]
    - [6.1298e-01, 7.8260e-01]
    - [7.8349e-01, 5.9597e-01]
    - [6.0685e-01, -7.8784e-01]
  Cg:
    - [7.8291e-01, 6.1279e-01, -7.8163e-01, -6.0610e-01]
    - [-6.1438e-01, 7.8200e-01, -5.9841e-01, 7.8842e-01]
  # W3⁻¹ = 2000/s (the thesis's W₂ = s/2000) and W1⁻¹ = Gam⁻¹·0.01(1 + s/100)²/(1 + s/5000)²,
  # "Gam in our design goes from 1 --> 1.5": the thesis's section 4.5.1 weights.
  W1_gamma_range: [1, 1.5]
