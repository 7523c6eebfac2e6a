# Reference data from outside the thesis: the digital hydraulic-actuator design of the
# 1988 MATLAB Robust-Control Toolbox demo `actdemo.m` ("Demo of digital H-infinity
# hydraulic actuator design", R. Y. Chiang & M. G. Safonov 3/88, revision 1.12.4.3), read
# from the public copy HULCBio/MotionStation, Matlab/toolbox/robust/actdemo.m (commit
# 5ae2ec1477c7b6f0e0a2f047d69eb6d10a871847). Sections 4.3 and 4.4 take the actuator from
# [25], that toolbox's manual. Only the numbers are taken; no code of the demo is here.
source: "actdemo.m, MATLAB Robust-Control Toolbox (Chiang & Safonov, 1988)"
repository: HULCBio/MotionStation
path: Matlab/toolbox/robust/actdemo.m
values:
  # G(s) = 9000/(s^3 + 30 s^2 + 700 s + 1000), "[az,bz] = c2d(a,b,0.01)", then
  # "bilin(az,bz,c,d,-1,'Tustin',0.01)": ZOH at T = 0.01 s, then the w-plane.
  plant_numerator: [9000]
  plant_denominator: [1, 30, 700, 1000]
  sampling_period: 0.01
  # The weights are printed as inverses, products of first-order factors (1 + s/c):
  # "W3(s)^-1 = 3.16(1 + s/300)/(1 + s/10)", the complementary-sensitivity weight, and
  # "W1(s)^-1 = Gam^-1 · 0.01(1 + s)^2/(1 + s/30)^2", the sensitivity weight.
  W3_inverse: {gain: 3.16, numerator_corners: [300], denominator_corners: [10]}
  W1_inverse: {gain: 0.01, numerator_corners: [1, 1], denominator_corners: [30, 30]}
  # "where Gam in our design goes from 1 --> 1.5", "a new Gam of 1.5 can push the H-Inf
  # cost function close to its limit".
  Gam: 1.5
