# The reproduction scorecard: one entry per thesis figure, table and printed number.
#
# status says exactly what was checked (the definitions are cltr.thesis.scorecard.STATUSES,
# shown on the book's scorecard page):
#   reproduced       a printed result recomputed from the thesis's inputs, at the printed
#                    precision (or within the measured spread the rounding of its printed
#                    inputs causes); `recipe` names the data, weights, conventions and any
#                    parameter the thesis does not print
#   input            what a design starts from (a printed plant, weight or matrix used as given)
#   by construction  a count or identity that follows from the method and cannot fail
#   properties hold  a figure: the properties its text states hold on our design; `design`
#                    says whether that is the thesis's design (its gains match the printed
#                    gains) or a substitute, and `design_note` why
#   deviates         the measured difference, and `cause`: damaged beyond recovery,
#                    inconsistent with another printed number, different run, definition
#                    differs, thesis's claim fails, or not established
# `check` names the cltr.thesis.reference figure whose reference check must keep passing;
# `printed` (file:key of data/thesis/) and `computed` (an array of that figure) make the
# number comparison that tests/test_scorecard.py runs. Titles and pages are those of the
# thesis's List of Figures / List of Tables.
- id: Fig. 4.2
  kind: figure
  title: Uncertainty Bound
  page: 90
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the gains match the printed K_c and K_f (section 4.2.3), with the ρ = 800 and q = 10⁹ recorded
    on the 4.2 K_c and K_f rows
  measured: Δ(ω) over an 11 × 9 grid of (k, b); the thesis states only the definition
  reason: the bound is recomputed from its definition (section 4.2.2) on the model that reproduces the
    printed gains
  check: fig_4_2
- id: Fig. 4.3
  kind: figure
  title: LQR Loop Transfer Function and the Uncertainty Bound
  page: 92
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the gains match the printed K_c and K_f (section 4.2.3), with the ρ = 800 and q = 10⁹ recorded
    on the 4.2 K_c and K_f rows
  measured: 'min over ω of abs(1 + L⁻¹(jω))/Δ(ω) = 1.0625 > 1, at ω = 1.414 rad/s (refined off the grid:
    Brent on log ω between grid points, Δ maximized over the continuous (k, b) box by quasi-Newton from
    the 11 × 9 grid (cltr.extrema); the 401-point grid says 1.0632)'
  reason: the stated property (the LQR loop is robustly stable for all admissible k, b) holds, with a
    6 % margin
  check: fig_4_3
- id: Fig. 4.4
  kind: figure
  title: Designed and Recovered Loop Transfer Functions
  page: 94
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the gains match the printed K_c and K_f (section 4.2.3), with the ρ = 800 and q = 10⁹ recorded
    on the 4.2 K_c and K_f rows
  measured: max abs(KG − L)/abs(L) = 0.0031 for ω ≤ 1 rad/s (0.317 at most, above crossover), refined
    off the grid
  reason: the stated property (recovery perfect at low frequencies) holds
  check: fig_4_4
- id: Fig. 4.5
  kind: figure
  title: Step Response
  page: 95
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the gains match the printed K_c and K_f (section 4.2.3), with the ρ = 800 and q = 10⁹ recorded
    on the 4.2 K_c and K_f rows
  measured: all five loops stable; peaks 1.21–1.28, y(40 s) within 0.7 % of 1
  reason: the thesis states no numbers for the responses
  check: fig_4_5
- id: Fig. 4.6
  kind: figure
  title: Uncertainty Bound
  page: 97
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: 'K_c matches the printed gain, but the estimator does not give the printed K(z) denominator
    (the thesis''s noise model is not stated): our K(z) is drawn, and the printed K(z) beside it where
    the text makes a claim about it'
  measured: l_m(θ) over the 11 × 9 (k, b) grid of the ZOH family; the thesis states only the definition
  reason: The OCR copy has no plot images; the bound is recomputed from its definition (section 4.2.1)
    on the model that reproduces the printed gains
  check: fig_4_6
- id: Fig. 4.7
  kind: figure
  title: LQR Return Difference
  page: 99
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: deviates
  design: substitute
  design_note: 'K_c matches the printed gain, but the estimator does not give the printed K(z) denominator
    (the thesis''s noise model is not stated): our K(z) is drawn, and the printed K(z) beside it where
    the text makes a claim about it'
  measured: 'min over θ of abs(1 + L⁻¹)/l_m = 0.9134 < 1 at θ = 1.4147, below one for 0.9891 ≤ θ ≤ 1.4373
    (refined off the grid: Brent on θ between grid points, Δ maximized over the continuous (k, b) box
    by quasi-Newton from the 11 × 9 grid (cltr.extrema); band edges by Brent''s root finder)'
  cause: thesis's claim fails
  reason: the thesis says the robust-stability condition holds; it fails in a band around θ = √2, the
    resonance of the lightly damped corner (k, b) = (2, 0.1)
  check: fig_4_7
- id: Fig. 4.8
  kind: figure
  title: LQR Inverse Return Difference
  page: 100
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: deviates
  design: substitute
  design_note: 'K_c matches the printed gain, but the estimator does not give the printed K(z) denominator
    (the thesis''s noise model is not stated): our K(z) is drawn, and the printed K(z) beside it where
    the text makes a claim about it'
  measured: the inverse return difference is below l_m for 0.9891 ≤ θ ≤ 1.4373 (min ratio 0.9134, refined)
  cause: thesis's claim fails
  reason: 'as Fig. 4.7: the condition fails at the (2, 0.1) resonance'
  check: fig_4_8
- id: Fig. 4.9
  kind: figure
  title: Designed and Recovered Return Difference
  page: 101
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: 'K_c matches the printed gain, but the estimator does not give the printed K(z) denominator
    (the thesis''s noise model is not stated): our K(z) is drawn, and the printed K(z) beside it where
    the text makes a claim about it'
  measured: 'recovery incomplete, as the thesis says: sup over θ of abs(L − KG) = 0.291 (exact H∞ norm),
    up to 33.2 % of abs(1 + L) (refined maximum)'
  reason: G_o(z) has a zero at z = −6.10, so B(CB)⁻¹ is refused and a Kalman current estimator (q = 9.66)
    recovers only partly
  check: fig_4_9
- id: Fig. 4.10
  kind: figure
  title: Designed and Recovered Inverse Return Difference
  page: 102
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: deviates
  design: substitute
  design_note: 'K_c matches the printed gain, but the estimator does not give the printed K(z) denominator
    (the thesis''s noise model is not stated): our K(z) is drawn, and the printed K(z) beside it where
    the text makes a claim about it'
  measured: min over θ of abs(1 + (KG)⁻¹)/l_m = 0.7066 with our K(z), 0.9713 with the printed K(z) (both
    refined)
  cause: thesis's claim fails
  reason: 'The thesis says K(z)G_o(z) satisfies the uncertainty requirement; neither compensator does
    at the (2, 0.1) resonance (a sufficient condition: the printed K(z) still stabilizes all 99 grid members)'
  check: fig_4_10
- id: Fig. 4.11
  kind: figure
  title: Step Response
  page: 103
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: deviates
  design: substitute
  design_note: 'K_c matches the printed gain, but the estimator does not give the printed K(z) denominator
    (the thesis''s noise model is not stated): our K(z) is drawn, and the printed K(z) beside it where
    the text makes a claim about it'
  measured: our K(z) destabilizes (k, b) = (2, 0.1) (closed-loop spectral radius 1.011); the printed K(z)
    stabilizes all five cases (largest 0.995)
  cause: different run
  reason: Our K(z) reproduces the printed numerator at q = 9.66 but not its denominator. The thesis's
    estimator differs, and its K(z) is the more robust of the two; both are plotted
  check: fig_4_11
- id: Fig. 4.12
  kind: figure
  title: State Feedback Loop Transfer Function
  page: 107
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the gains are the printed K_c and K_f of section 4.3.2 (Q = I, ρ = 1/800, q = 10⁷, Table
    4.1's realization)
  measured: L(s) ≈ 28.28/s, 0 dB crossover 28.28 rad/s
  reason: the text states no property of L beyond the specification; its crossover is measured
  check: fig_4_12
- id: Fig. 4.13
  kind: figure
  title: Designed and Recovered Loop Transfer Functions
  page: 108
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the gains are the printed K_c and K_f of section 4.3.2 (Q = I, ρ = 1/800, q = 10⁷, Table
    4.1's realization)
  measured: max abs(KG_a − L)/abs(L) = 0.126 for ω ≤ 10 rad/s (refined; the 351-point grid says 0.119),
    q = 10⁷ as printed; faster roll-off above crossover
  reason: the thesis states only that K G_a approaches L for the frequencies of interest
  check: fig_4_13
- id: Fig. 4.14
  kind: figure
  title: Sensitivity Function
  page: 109
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the gains are the printed K_c and K_f of section 4.3.2 (Q = I, ρ = 1/800, q = 10⁷, Table
    4.1's realization)
  measured: ‖S‖∞ = 1.108
  reason: the thesis states that S is minimized; no number
  check: fig_4_14
- id: Fig. 4.15
  kind: figure
  title: Complementary Sensitivity Function
  page: 110
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the gains are the printed K_c and K_f of section 4.3.2 (Q = I, ρ = 1/800, q = 10⁷, Table
    4.1's realization)
  measured: T bandwidth 28.29 rad/s, ‖T‖∞ = 1.000
  reason: the text says the bandwidth is close to the desired 30 rad/s, which holds; section 4.3.5's 10
    rad/s does not (see the bandwidth row)
  check: fig_4_15
- id: Fig. 4.16
  kind: figure
  title: Weighting Functions
  page: 112
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the weights as printed (γ = 2)
  measured: W₂⁻¹ crosses 0 dB at 30.12 rad/s; W₁(0) = 1e4 for γ = 2
  reason: weights as printed; The OCR copy has no plot images, so the curve itself cannot be compared
  check: fig_4_16
- id: Fig. 4.17
  kind: figure
  title: Closed-Loop Function
  page: 114
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: substitute
  design_note: DGKF at γ = 2 with a control weight 10⁻³ added (DGKF needs one), drawn at the recorded level
    {fig_4_17.level:.3f}, 1 % above the optimum's proved bracket [{fig_4_17.optimum_bracket[0]:.5f},
    {fig_4_17.optimum_bracket[1]:.5f}] (data/design_levels.yaml); the
    thesis's toolbox controller is not printed
  measured: '|T(jω)| between 0.892 and 1.000 for ω ≤ 10 rad/s (DGKF at level {fig_4_17.level:.3f} with W_KS = 10⁻³)'
  reason: the stated property (closed loop almost one at the frequencies of interest) holds; DGKF needs
    the added control weight because D₁₂ = 0
  check: fig_4_17
- id: Fig. 4.18
  kind: figure
  title: Sensitivity Function
  page: 115
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: substitute
  design_note: DGKF at γ = 2 with a control weight 10⁻³ added (DGKF needs one), drawn at the recorded level
    {fig_4_17.level:.3f}, 1 % above the optimum's proved bracket [{fig_4_17.optimum_bracket[0]:.5f},
    {fig_4_17.optimum_bracket[1]:.5f}]; the thesis's toolbox controller is
    not printed
  measured: ‖W₁S‖∞ = {fig_4_18.weighted_peak:.3f} at level {fig_4_17.level:.3f}
  reason: S lies below W₁⁻¹ as stated
  check: fig_4_18
- id: Fig. 4.19
  kind: figure
  title: Complementary Sensitivity Function
  page: 116
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: substitute
  design_note: DGKF at γ = 2 with a control weight 10⁻³ added (DGKF needs one), drawn at the recorded level
    {fig_4_17.level:.3f}, 1 % above the optimum's proved bracket [{fig_4_17.optimum_bracket[0]:.5f},
    {fig_4_17.optimum_bracket[1]:.5f}]; the thesis's toolbox controller is
    not printed
  measured: ‖W₂T‖∞ = {fig_4_19.weighted_peak:.3f} at level {fig_4_17.level:.3f} (T close to W₂⁻¹ near 30 rad/s)
  reason: T lies below W₂⁻¹ as stated
  check: fig_4_19
- id: Fig. 4.20
  kind: figure
  title: Designed and Recovered Closed-Loop Transfer Functions
  page: 120
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the reproduced H∞/CLTR gain of section 4.3.4 on Table 4.2's plant (W₁ at γ = 4.8, level
    {fig_4_20.level:.6f}, ε = 10⁻⁴), K_f = B₁; the inverse weights drawn are that run's
  measured: 'T_c and T_cs drawn at the thesis''s level {fig_4_20.level:.6f} are the same curve (their difference,
    ‖T_c − T_cs‖∞ / ‖T_cs‖∞ of order 10⁻⁶, is round-off of the 2n-state loop: a diagnostic, not stored)'
  reason: the stated property (designed and recovered closed loops identical) holds
  check: fig_4_20
- id: Fig. 4.21
  kind: figure
  title: Sensitivity Function
  page: 121
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the reproduced H∞/CLTR gain of section 4.3.4 on Table 4.2's plant (W₁ at γ = 4.8, level
    {fig_4_20.level:.6f}, ε = 10⁻⁴), K_f = B₁; the inverse weights drawn are that run's
  measured: ‖W₁S‖∞ = {fig_4_21.weighted_peak:.4f} at the level {fig_4_20.level:.6f}
  reason: S lies below W₁⁻¹ as stated
  check: fig_4_21
- id: Fig. 4.22
  kind: figure
  title: Complementary Sensitivity Function
  page: 122
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: properties hold
  design: thesis
  design_note: the reproduced H∞/CLTR gain of section 4.3.4 on Table 4.2's plant (W₁ at γ = 4.8, level
    {fig_4_20.level:.6f}, ε = 10⁻⁴), K_f = B₁; the inverse weights drawn are that run's
  measured: '‖W₂T‖∞ = {fig_4_22.weighted_peak:.4f} below the level {fig_4_20.level:.6f} (‖[W₁S; W₂T]‖∞ reaches it):
    T close to W₂⁻¹ around its bandwidth {fig_4_22.bandwidth:.1f} rad/s'
  reason: the stated property holds
  check: fig_4_22
- id: Fig. 4.23
  kind: figure
  title: Designed and Recovered Closed-Loop Transfer Functions
  page: 125
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: our w-plane H∞/CLTR design at the recorded level {fig_4_23.level:.3f} on Table 4.4's plant (the toolbox demo's weights, Gam = 1.5,
    T = 0.01 s), K_f = B₁; the printed K_c is not drawn because it destabilizes that plant (see the 4.4
    K_c row)
  measured: 'perfect recovery: ‖T_c − T_cs‖∞ is round-off of the w → z map (a diagnostic, not stored; exactly 0 in
    the w-plane)
    at the recorded w-plane level {fig_4_23.level:.3f}, 1 % above the optimum''s proved bracket
    [{fig_4_23.optimum_bracket[0]:.5f}, {fig_4_23.optimum_bracket[1]:.5f}]'
  reason: the stated property (identical curves) holds
  check: fig_4_23
- id: Fig. 4.24
  kind: figure
  title: Sensitivity Function
  page: 126
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: our w-plane H∞/CLTR design at the recorded level {fig_4_23.level:.3f} on Table 4.4's plant (the toolbox demo's weights, Gam = 1.5,
    T = 0.01 s), K_f = B₁; the printed K_c is not drawn because it destabilizes that plant (see the 4.4
    K_c row)
  measured: ‖W₁S‖∞ = {fig_4_24.weighted_peak:.3f} ≤ level {fig_4_23.level:.3f} (W₁ discretized by Tustin, as the w-plane design implies)
  reason: S lies below W₁⁻¹, pushed towards it
  check: fig_4_24
- id: Fig. 4.25
  kind: figure
  title: Complementary Sensitivity Function
  page: 127
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: our w-plane H∞/CLTR design at the recorded level {fig_4_23.level:.3f} on Table 4.4's plant (the toolbox demo's weights, Gam = 1.5,
    T = 0.01 s), K_f = B₁; the printed K_c is not drawn because it destabilizes that plant (see the 4.4
    K_c row)
  measured: '‖W₃T‖∞ = {fig_4_25.weighted_peak:.3f} ≤ level {fig_4_23.level:.3f}: T pushed against W₃⁻¹'
  reason: the stated property holds
  check: fig_4_25
- id: Fig. 4.26
  kind: figure
  title: Weighting Functions
  page: 131
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: properties hold
  design: thesis
  design_note: the weights as printed (γ = 1.5)
  measured: W₁ (γ = 1.5) and W₂ = s/2000 from their printed definitions
  reason: The OCR copy has no plot images; the curves are the definitions
  check: fig_4_26
- id: Fig. 4.27
  kind: figure
  title: State-Feedback Transfer Function
  page: 133
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: properties hold
  design: thesis
  design_note: 'the gains are the printed K_c (every entry) and K_f (10 of 12 entries) of section 4.5.2:
    the toolbox demo''s model, ρ = 3·10⁻⁷, Ξ = 10¹⁵I, r = 10²⁰'
  measured: 'σ̄/σ_ of L = 1.004 at 0.01 rad/s and 1.001 at 10⁶ rad/s: the two singular values coincide'
  reason: The OCR copy has no plot images; the stated property holds with the reconstructed A_g and ρ
    fitted to the printed K_c
  check: fig_4_27
- id: Fig. 4.28
  kind: figure
  title: Designed and Recovered Transfer Function
  page: 135
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: deviates
  design: thesis
  design_note: 'the gains are the printed K_c (every entry) and K_f (10 of 12 entries) of section 4.5.2:
    the toolbox demo''s model, ρ = 3·10⁻⁷, Ξ = 10¹⁵I, r = 10²⁰'
  measured: 'with the printed K_c and K_f themselves (and with ours, which reproduce them) σ(KG_α) is
    21 dB below σ(L) at low frequency: σ̄(L − KG)/σ̄(L) = 0.918 up to 100 rad/s, 1.0007 at most below
    10³ rad/s (refined)'
  cause: thesis's claim fails
  reason: the thesis says KG_α approximates L; its printed K_f's plant rows (≈ 4·10⁷, the Ξ = 10¹⁵I term)
    keep the filter from recovering a relative-degree-2 loop — with Ξ = 0 the gap is 0.19
  check: fig_4_28
- id: Fig. 4.29
  kind: figure
  title: Sensitivity Function
  page: 136
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: properties hold
  design: thesis
  design_note: 'the gains are the printed K_c (every entry) and K_f (10 of 12 entries) of section 4.5.2:
    the toolbox demo''s model, ρ = 3·10⁻⁷, Ξ = 10¹⁵I, r = 10²⁰'
  measured: ‖S‖∞ = 1.265; ‖W₁S‖∞ = 48.7 (the LQG/LTR design is not built to W₁)
  reason: the text states only that S is minimized
  check: fig_4_29
- id: Fig. 4.30
  kind: figure
  title: Complementary Sensitivity Function
  page: 137
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: properties hold
  design: thesis
  design_note: 'the gains are the printed K_c (every entry) and K_f (10 of 12 entries) of section 4.5.2:
    the toolbox demo''s model, ρ = 3·10⁻⁷, Ξ = 10¹⁵I, r = 10²⁰'
  measured: '‖T‖∞ = 1.003, −3 dB bandwidth 239 rad/s; ‖W₂T‖∞ = 0.087 (refined): T is below W₂⁻¹ everywhere'
  reason: the stated property (the robustness bound W₂⁻¹ holds for T) holds
  check: fig_4_30
- id: Fig. 4.31
  kind: figure
  title: Closed-Loop Transfer Function
  page: 138
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: ours at the toolbox's level 1 with W₁ at γ = 1.5 on the toolbox's model; the printed gains are in the toolbox's
    augmented realization, which Appendix B has mostly lost
  measured: '‖[W₁S; W₂T]‖∞ = 0.996 at the toolbox''s level 1 (the optimum at γ = 1.5 lies in the proved
    bracket [{fig_4_31.optimum_bracket[0]:.4f}, {fig_4_31.optimum_bracket[1]:.4f}]): the closed loop is below one'
  reason: The OCR copy has no plot images; the stated property (closed-loop singular values almost one)
    holds
  check: fig_4_31
- id: Fig. 4.32
  kind: figure
  title: Sensitivity Function
  page: 139
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: ours at the toolbox's level 1 with W₁ at γ = 1.5 on the toolbox's model; the printed gains are in the toolbox's
    augmented realization, which Appendix B has mostly lost
  measured: '‖W₁S‖∞ = {fig_4_32.weighted_peak:.3f} at level 1: S pushed against W₁⁻¹'
  reason: The OCR copy has no plot images; the stated property holds
  check: fig_4_32
- id: Fig. 4.33
  kind: figure
  title: Complementary Sensitivity Function
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: ours at the toolbox's level 1 with W₁ at γ = 1.5 on the toolbox's model; the printed gains are in the toolbox's
    augmented realization, which Appendix B has mostly lost
  measured: ‖T‖∞ = 1.183, bandwidth 2687 rad/s (DGKF at level 1)
  reason: The OCR copy has no plot images; T stays under W₂⁻¹ at high frequency
  check: fig_4_33
  note: the OCR copy lists pages 142–145 for Figs 4.33–4.36 in scrambled order
- id: Fig. 4.34
  kind: figure
  title: Designed and Recovered Closed-Loop Transfer Function
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: ours at the toolbox's level 1 with W₁ at γ = 1.5 on the toolbox's model; the printed gains are in the toolbox's
    augmented realization, which Appendix B has mostly lost
  measured: 'perfect recovery: ‖T_c − T_cs‖∞ = 0 (exact, the 2n-state error system) at the toolbox''s level
    1 (‖T_c‖∞ = 0.993; the state-feedback optimum lies in [{fig_4_34.optimum_bracket[0]:.4f}, {fig_4_34.optimum_bracket[1]:.4f}])'
  reason: The OCR copy has no plot images; the stated property (identical curves) holds
  check: fig_4_34
  note: the OCR copy lists pages 142–145 for Figs 4.33–4.36 in scrambled order
- id: Fig. 4.35
  kind: figure
  title: Sensitivity Function
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: ours at the toolbox's level 1 with W₁ at γ = 1.5 on the toolbox's model; the printed gains are in the toolbox's
    augmented realization, which Appendix B has mostly lost
  measured: ‖W₁S‖∞ = {fig_4_35.weighted_peak:.3f} at level 1
  reason: The OCR copy has no plot images; the stated property holds
  check: fig_4_35
  note: the OCR copy lists pages 142–145 for Figs 4.33–4.36 in scrambled order
- id: Fig. 4.36
  kind: figure
  title: Complementary Sensitivity Function
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: properties hold
  design: substitute
  design_note: ours at the toolbox's level 1 with W₁ at γ = 1.5 on the toolbox's model; the printed gains are in the toolbox's
    augmented realization, which Appendix B has mostly lost
  measured: ‖T‖∞ = 1.180, bandwidth 2666 rad/s (H∞/CLTR at level 1)
  reason: The OCR copy has no plot images; the stated property holds
  check: fig_4_36
  note: the OCR copy lists pages 142–145 for Figs 4.33–4.36 in scrambled order
- id: Table 4.1
  kind: table
  title: State Space Matrices for G_a(s)
  page: 106
  example: hydraulic actuator, continuous LQG/LTR
  issue: 5
  status: input
  measured: C = [0 0 0 9000] used as printed
  reason: C is printed (A and B are lost in the OCR); it is used as given, in the integrator-first realization
    that the printed K_c's loop (L ≈ 28.3/s) and K_f both require
  check: table_4_1
  printed: section_4_3_hydraulic:table_4_1_C
  computed: C
- id: Table 4.2
  kind: table
  title: State Space Matrices of the Augmented System
  page: 113
  example: hydraulic actuator, H∞
  issue: 5
  status: input
  measured: 'with C₁(1,3) read as 2.4000e+001 (exponent digit): W₁ block = 24/(s + .001), i.e. γ = 4.8
    in γ·5/(s + .001); W₂ implied 9.4933(s+10)/(s+300) (the toolbox demo''s 30/3.16 = 9.4937; the text
    prints 9.5); plant block equal to −G_o within 2.7e-5'
  reason: the plant the H∞/CLTR run of 4.3.4 starts from, compared by invariants (B and D blocks lost
    in the OCR, taken from the table's structure); its γ = 4.8 disagrees with the text's 2.0 (see the
    4.3 γ row)
  check: table_4_2
- id: Table 4.3
  kind: table
  title: State Space Matrices for K(s)
  page: 118
  example: hydraulic actuator, H∞/CLTR (printed under H∞)
  issue: 5
  status: reproduced
  measured: C_K's four other entries within 1.46 half units of their five printed digits, inside the spread
    that Table 4.2's rounding causes (largest excess 1.07–2.06, 5th–95th percentile); row 1 of A_K equals
    A's row 1 − K_c to 2.4e-6; as state feedback the gain reaches ‖T_cs‖∞ = 0.99995
  recipe: 'Table 4.2''s plant (W₁ = 24/(s + .001) as corrected), Q = I, ε = 10⁻⁴ by step (4) (the first
    decade with X > 0), the toolbox-run gain K_c = (1/ε)B_HᵀX (twice the printed (2.6.2-2)), γ read from
    the gain''s largest entry: γ = 0.999994; A_K = A − B₂K_c − K_fC₂ and B_K = K_f = e₃ follow'
  reason: the table is the H∞/CLTR compensator of 4.3.4 (B_K = K_f = e₃), not the toolbox's H∞ controller
    the text announces; it is a second run of the same procedure at a slightly higher γ than the printed
    K_c
  check: table_4_3
  compares:
  - section_4_3_hydraulic:table_4_3_CK
  fit: γ = 0.999994 is read from C_K(5), the entry of K_c = C_K's largest magnitude; the factor 1 is
    the one chosen on the 4.3 H∞/CLTR K_c row. The four other C_K entries pass only on the
    rounding-spread clause (within the spread that Table 4.2's rounding causes), not at printed
    precision
  fit_parameters: 1
  remaining: 4
- id: 4.2 K_c
  kind: number
  title: LQR gain K_c = [.2659 .1018 .4077 .0530]
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: reproduced
  measured: every digit, with ρ = 800 and G = (bs+k)/(s²(s²+bs+k)) in companion ordering
  recipe: model (bs + k)/(s²(s² + bs + k)) in companion ordering, printed H, ρ = 800
  reason: 'ρ = 800 is not the printed ρ = 1.0: it was read from this gain (continuous fit 800.19), and
    the same ρ reproduces the discrete example''s K_c (another printed number, where ρ = 10 is printed);
    the model is the one the printed discrete G_o(z) denominator needs'
  check: ch4_mass_spring_puzzle
  printed: section_4_2_double_mass_spring:Kc
  computed: Kc
  fit: ρ = 800 is read from this gain (a continuous fit gives 800.19); the discrete example's K_c, another printed number, is reproduced with the same ρ
  fit_parameters: 1
  remaining: 3
- id: 4.2 K_f
  kind: number
  title: KBF gain K_f = [9.9920e8 3.1735e6 5.0386e3 4.000]ᵀ
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: reproduced
  measured: every digit with q = 10⁹ (R_w = q²BBᵀ); the equations-of-motion model is 8.0e-4 off
  recipe: the same model, R_w = q²BBᵀ with q = 10⁹ (one decade, not printed), R_v = 1
  reason: q is not printed; the decade 10⁹ gives all four entries (one parameter, four entries)
  check: ch4_mass_spring_puzzle
  printed: section_4_2_double_mass_spring:Kf
  computed: Kf
- id: 4.2 H
  kind: number
  title: H = [0 1.0 .25 1.5]
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: input
  measured: used as printed; with it K_c reproduces
  reason: H·adj(sI − A)B = s² + .25s + 1.5 cancels the computed model's flexible mode (the discrete H
    does the same)
  check: ch4_mass_spring_puzzle
- id: 4.2 ρ
  kind: number
  title: ρ = 1.0
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: deviates
  measured: ρ = 1 gives K_c = [1.414 1.354 2.371 1.5] (27× too large); ρ = 800 reproduces every digit
    (fitted 800.19)
  cause: inconsistent with another printed number
  reason: 'the same ρ = 800 also reproduces the discrete example''s K_c, printed with ρ = 10: the printed
    ρ values are not the ones used'
- id: 4.2 model
  kind: number
  title: G(s) = (bs + k)/(s²(s² + 2bs + 2k)) with k₀ = 1.5, b₀ = .25
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: deviates
  measured: with it no ρ gives K_c (best fit 44 % off) and K_f is 8.0e-4 off; (bs+k)/(s²(s²+bs+k)) reproduces
    both and the discrete (z−1)²(z² − .6093z + .7788)
  cause: inconsistent with another printed number
  reason: the printed gains were computed without the factor 2 the equations of motion give (two unit
    masses)
- id: 4.3 LQG K_c
  kind: number
  title: LQR gain K_c = [28.2905 .1750 −3.8196 −6.1719]
  example: hydraulic actuator, LQG/LTR
  issue: 5
  status: reproduced
  measured: every entry within 0.86 half units of the printed digit; the earlier reading Q = HᵀH with
    H = [1 0 0 0] misses the three small entries by 3500–123 000 half units
  recipe: Table 4.1's realization (integrator state first), Q = I, R = ρ = 1/800 (neither printed; the
    spectral factorization of the printed gain's return difference puts √800 = 28.2843 on the integrator
    state)
  reason: the small entries were called solver residue before; they are the other three states' unit weights
    of Q = I
  check: ch4_hydraulic_puzzle
  printed: section_4_3_hydraulic:lqg_Kc
  computed: Kc
- id: 4.3 LQG K_f
  kind: number
  title: KBF gain K_f = [1.0e7 ·4325e4 109.0398 .1557]ᵀ (the second entry damaged)
  example: hydraulic actuator, LQG/LTR
  issue: 26
  status: reproduced
  measured: the three legible entries to every digit with q = 10⁷ in the Table 4.1 realization; the second,
    printed ".4325 × 10⁴" with a digit lost, is compared with nothing (the design gives 4.43246e4, which
    a lost leading 4 would match)
  recipe: Table 4.1's C in the integrator-first realization, R_w = q²BBᵀ with q = 10⁷ (not printed), R_v
    = 1
  reason: the realization is the one the printed K_c's loop needs (another printed number); the print's
    format proves that the second entry lost a digit but not which, and only the fit would choose it, so
    the earlier reading 4.4325e4 is no longer counted (issue 26's circularity rule)
  check: ch4_hydraulic_puzzle
  printed: section_4_3_hydraulic:lqg_Kf
  computed: Kf
- id: 4.3 G_o
  kind: number
  title: G_o(s) = 9000/(s³ + 30s² + 700s + 1000)
  example: hydraulic actuator
  issue: 5
  status: input
  measured: used as printed; Table 4.2's plant block equals it within 2.7e-5
  reason: the plant the section starts from
  check: table_4_2
- id: 4.3 W₁, W₂
  kind: number
  title: W₁ = γ·5/(s + .001), W₂ = 9.5(s + 10)/(s + 300)
  example: hydraulic actuator, H∞
  issue: 5
  status: input
  measured: used as printed (Fig. 4.16); Table 4.2 implies W₂ within 0.069 % and W₁ with γ = 4.8
  reason: the weights the designs start from
  check: fig_4_16
- id: 4.3 γ
  kind: number
  title: γ = 2.0, the largest γ with a solution
  example: hydraulic actuator, H∞
  issue: 5
  status: deviates
  measured: at γ = 2 the optimum is proved to lie in [{ch4_hydraulic_comparison.hinf_optimum_bracket[0]:.5f},
    {ch4_hydraulic_comparison.hinf_optimum_bracket[1]:.5f}] for DGKF (W_KS = 10⁻³) and in
    [{ch4_hydraulic_comparison.cltr_optimum_bracket[0]:.5f}, {ch4_hydraulic_comparison.cltr_optimum_bracket[1]:.5f}]
    for H∞/CLTR (the ε ≥ 10⁻¹² family of (2.6.2-1), in the thesis's coordinates), both < 1; Table 4.2,
    from which both printed H∞/CLTR gains are reproduced, is built with γ = 4.8
  cause: inconsistent with another printed number
  reason: the text's γ = 2.0 and the γ of Table 4.2 disagree; the gains follow the table
- id: 4.3 H∞/CLTR K_c
  kind: number
  title: K_c = 10⁸[.0001 .0350 −.0134 −.1520 4.5005]
  example: hydraulic actuator, H∞/CLTR
  issue: 5
  status: reproduced
  measured: the four other entries within 0.72 half units of the printed digit; the printed (2.6.2-2),
    ½ of this gain, at its own read level misses two entries by 1.96 and 1.92 half units, so the factor
    is read from the gain's direction, not its scale
  recipe: 'Table 4.2''s plant (W₁ = 24/(s + .001) as corrected), Q = I, ε = 10⁻⁴ by step (4) (the first
    decade with X > 0), the toolbox-run gain K_c = (1/ε)B_HᵀX (twice the printed (2.6.2-2)), γ read from
    the gain''s largest entry: γ = 0.999894 (not printed; step (5) asks for γ below the specified level,
    the toolbox''s 1)'
  reason: the largest entry fixes γ (the gain's scale doubles per 10⁻⁴ of γ there), so it is not counted
    as reproduced; the earlier search with W₁ = 240/(s + .001) and Q = I missed by 67 %
  check: ch4_hydraulic_cltr_puzzle
  printed: section_4_3_hydraulic:cltr_Kc
  computed: printed_gain
  fit: γ = 0.999894 is read from this gain's largest entry (4.5005·10⁸), and the factor 1 of K_c = (1/ε)B_HᵀX
    (the printed (2.6.2-2) has ½) is chosen by the direction of the other four entries
  fit_parameters: 2
  remaining: 4
- id: 4.3 H∞/CLTR K_f
  kind: number
  title: K_f = B₁ = [0 0 1 0 0]ᵀ
  example: hydraulic actuator, H∞/CLTR
  issue: 5
  status: by construction
  measured: 'K_f = B₁ exactly on Table 4.2''s plant (perfect recovery: G_o stable)'
  reason: K_f = B₁ is the method's choice for a stable plant (section 2.6); B₁ = e₃ is read off Table
    4.3's B_K
  check: table_4_3
  printed: section_4_3_hydraulic:cltr_Kf
  computed: ours_Kf
- id: 4.3 bandwidth spec
  kind: number
  title: closed-loop bandwidth 30 rad/s
  example: hydraulic actuator
  issue: 5
  status: by construction
  measured: W₂⁻¹ crosses 0 dB at 30.12 rad/s
  reason: '30 rad/s is where W₂⁻¹ crosses 0 dB: a property of the printed weight, not of a design'
  check: fig_4_16
  printed: section_4_3_hydraulic:bandwidth_specification
  computed: W2_unity_crossing
- id: 4.3.5 LQG/LTR bandwidth
  kind: number
  title: best LQG/LTR bandwidth 10 rad/s
  example: hydraulic actuator, comparison
  issue: 5
  status: deviates
  measured: the design that reproduces the printed gains has a −3 dB bandwidth of 28.28 rad/s (|T(j30)|
    = 0.686)
  cause: inconsistent with another printed number
  reason: the printed gains imply L ≈ 28.3/s; 10 rad/s is not consistent with them
  check: ch4_hydraulic_comparison
- id: 4.3.5 H∞/CLTR bandwidth
  kind: number
  title: 'the H∞/CLTR design: bandwidth 30 rad/s'
  example: hydraulic actuator, comparison
  issue: 26
  status: deviates
  measured: 'the thesis''s own H∞/CLTR design (the reproduced gain on Table 4.2) has a −3 dB bandwidth of
    {ch4_hydraulic_comparison.thesis_cltr_bandwidth:.1f} rad/s (|T(j30)| = {ch4_hydraulic_comparison.thesis_cltr_T_at_30:.3f}),
    6 % above the printed 30'
  cause: not established
  reason: the thesis's own design comes within 6 % of the printed 30, which is also the specification of
    section 4.3.1 (W₂⁻¹ crosses 0 dB at 30.12 rad/s); whether the text quotes the specification, reads a
    plot, or uses another definition of bandwidth is not established
  check: ch4_hydraulic_comparison
- id: 4.3.5 H∞ bandwidth
  kind: number
  title: 'the H∞ (toolbox) design: bandwidth 30 rad/s'
  example: hydraulic actuator, comparison
  issue: 5
  status: deviates
  measured: 'the toolbox''s H∞ controller is not printed; our DGKF substitute at γ = 2 (W_KS = 10⁻³) has
    {ch4_hydraulic_comparison.hinf_bandwidth:.1f} rad/s (|T(j30)| = {ch4_hydraulic_comparison.hinf_T_at_30:.3f}),
    our H∞/CLTR substitute at γ = 2 {ch4_hydraulic_comparison.cltr_bandwidth:.1f} rad/s'
  cause: different run
  reason: the H∞ half of the statement cannot be checked on the thesis's design; our γ = 2 substitutes are
    slower than the printed 30 rad/s
  check: ch4_hydraulic_comparison
- id: 4.3.5 compensator order
  kind: number
  title: five states in every design
  example: hydraulic actuator, comparison
  issue: 5
  status: by construction
  measured: 5, 5 and 5 states (LQG/LTR with its integrator, DGKF, H∞/CLTR)
  reason: an observer-based compensator has the plant's order; these counts cannot fail
  check: ch4_hydraulic_comparison
  printed: section_4_3_hydraulic:compensator_order
  computed: common_order
- id: Table 4.4
  kind: table
  title: State Space Matrices of the Augmented System
  page: 124
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: reproduced
  measured: D to every printed digit (0.73 half units at most); six states; blocks z₁ ← w, z₂ ← u, y ←
    u, y ← w within 1.5e-5 – 1.3e-4 of ours; z₁ ← u 14 %, ill-conditioned in the printed digits (moving
    B₂(1) by 0.8 of its half unit brings it to 1.7 %); as printed, A's eigenvalues miss the plant's by
    15 and C₂AB₁ ≠ 0
  recipe: the ZOH of G_o(s) at T = 0.01 s mapped to the w-plane (Tustin, α = T/2), augmented with the
    toolbox demo actdemo.m's W₁ = 1.5(1 + s/30)²/(0.01(1 + s)²) and W₃ = (1 + s/10)/(3.16(1 + s/300));
    two signs of A corrected from structural identities (recorded in the transcription)
  reason: the text says section 4.4 uses section 4.3's weights, but D₁₁ = 1/6 = W₁(∞) = Gam/9 and the
    six states are those of the demo's biproper W₁ and W₃; with them every legible invariant comes out
  check: table_4_4
  printed: section_4_4_discrete_hydraulic:table_4_4_D
  computed: D
- id: Table 4.5
  kind: table
  title: State Space Matrices for K(z)
  page: 128
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: deviates
  measured: 'D_K of the recovered 4.4 design (the reproduced small-ε K_c on Table 4.4 with K_f = B₁, mapped
    w → z) is {table_4_5.recovered_D:.3f}, and Table 4.4''s rounding moves it only within
    [{table_4_5.recovered_D_spread[0]:.2f}, {table_4_5.recovered_D_spread[1]:.2f}], against the printed
    {table_4_5.printed_D:.3f} (our substitute design at its own level gives {table_4_5.D:.2f}); the printed
    A_K has eigenvalues −0.73 ± 62j, 1.065, 1.008 (not a usable discrete controller)'
  cause: damaged beyond recovery
  reason: at least one entry of the transcribed A_K is damaged beyond recovery, and the printed D_K is
    12 % above what the recovered design gives, far outside the rounding spread; of the printed D_K's
    one-digit misreadings only {table_4_5.printed_D_misreadings_in_spread[0]:.3f} (a 6 read as 8) falls
    inside that spread, and as nothing but this comparison supports it, it is not adopted; our K(z) has
    6 states, as printed, and poles inside the unit circle except the W₁ poles at 0.990
  check: table_4_5
- id: Appendix B, augmented plant
  kind: table
  title: State space realization of the augmented system (large space structure)
  page: 154
  example: large space structure
  issue: 26
  status: deviates
  measured: the 76 legible entries of A (columns 1–4), B₁ and B₂ (rows 2–8) and C₁ (columns 1–4) against
    a state transform of ours, each equation weighted by its printed precision - the best transform found
    leaves {appendix_b.transform_residual[0]:.1f} half units over 80 equations, {appendix_b.redundant_equations[0]:.0f}
    more than the unknowns (T and B's lost row)
  cause: not established
  recipe: the toolbox demo's model (josedemo.m), W₁ at γ = 1.5, W₂ = s/2000
  reason: the residual bounds the distance from above only (B's lost row is found by a local search);
    exploratory fits, not stored because their optimum moves between BLAS kernels, left 2–3 half units
    for a transform of ours moved by its precision, fitted A, B₁, B₂ and C₁'s W₁ rows within it, and put
    the misfit in C₁'s two W₂ rows (eight numbers of order 10⁻⁵, one visibly damaged); the feedthrough
    D is compared in the next entry
  check: appendix_b
- id: Appendix B, augmented plant D
  kind: table
  title: The legible entries of the augmented system's D (large space structure)
  page: 154
  example: large space structure
  issue: 26
  status: reproduced
  measured: 'every digit of the five legible entries: D₁₁(2,2) = W₁(∞) = 0.04γ = 0.06, D₁₂''s W₂ row C_gB_g/2000
    = 4.11204e-6, 5.28008e-6 (printed 4.1120e-6, 5.2801e-6), D₂₁ = I'
  recipe: the toolbox demo's model (josedemo.m), W₁ at γ = 1.5, W₂ = s/2000
  reason: D is realization-invariant; 8 states as printed; the rest of D is scrambled in the OCR
  check: appendix_b
  printed: section_4_5_large_space_structure:appendix_b_D_legible
  computed: D_legible
- id: Appendix B, H∞ compensator
  kind: table
  title: State space realization of the H∞ compensator (large space structure)
  page: 155
  example: large space structure
  issue: 26
  status: deviates
  measured: 'the eigenvalues of the first Markov parameter C_KB_K, which every realization shares, are
    {appendix_b.printed_CkBk_eigenvalues[0]:.4g} and {appendix_b.printed_CkBk_eigenvalues[1]:.4g} from the
    printed B_K and C_K, {appendix_b.thesis_minus_KcKf_eigenvalues[0]:.4g} and {appendix_b.thesis_minus_KcKf_eigenvalues[1]:.4g}
    from section 4.5.4''s printed K_c and K_f (−K_cK_f), and {appendix_b.cltr_CkBk_eigenvalues[0]:.4g} and
    {appendix_b.cltr_CkBk_eigenvalues[1]:.4g} for our H∞/CLTR compensator at the toolbox''s level 1; our DGKF
    compensator at level 1 gives {appendix_b.hinf_CkBk_eigenvalues[0]:.4g} and {appendix_b.hinf_CkBk_eigenvalues[1]:.4g};
    8 states, as printed'
  cause: not established
  reason: 'the printed compensator is the thesis''s H∞/CLTR one - B_K is section 4.5.4''s K_f = B₁ (within
    {appendix_b.thesis_Bk_minus_Kf[0]:.1g}) and C_K is −K_c (each entry within a factor
    [{appendix_b.thesis_Ck_over_minus_Kc[0]:.3f}, {appendix_b.thesis_Ck_over_minus_Kc[1]:.3f}]) once five OCR slips
    are corrected (two lost minus signs in C_K and one in B_K, an exponent digit, a 2 read as 1; see the
    transcription); our H∞/CLTR design misses the invariant by 10 % and 14 %, and which level or ε the thesis
    stopped at is not printed; why our DGKF compensator comes within 0.3 % of it is not established; A_K
    misses two of its sixteen half-rows'
  check: appendix_b
- id: 4.2 discrete G_o(z) denominator
  kind: number
  title: z⁴ − 2.6093z³ + 2.9973z² − 2.1669z + .7788
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: reproduced
  measured: 'every digit: the ZOH (T = 1 s) of (bs + k)/(s²(s² + bs + k)) is (z − 1)²(z² − .6093z + .7788)'
  recipe: ZOH at T = 1 s of the model of the 4.2 K_c row
  reason: the printed '+2.6093' has lost its sign (recorded correction, from the structure (z − 1)² of
    a double integrator)
  check: ch4_discrete_mass_spring_puzzle
  printed: section_4_2d_discrete_mass_spring:Go_denominator
  computed: zoh_denominator
- id: 4.2 discrete G_o(z) numerator
  kind: number
  title: (.5z + 2)
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: deviates
  measured: the ZOH numerator is 0.09307z³ + 0.6365z² + 0.4234z + 0.01664 (zeros −6.097, −0.699, −0.042)
  cause: damaged beyond recovery
  reason: the printed numerator is garbled in the OCR; the ZOH's zero at −6.10 is the non-minimum-phase
    zero the thesis mentions; tried in issue 26 - the ZOH numerator factored, or normalized by any one of
    its coefficients, has no term like .5z or 2; ".5z + 2" is the continuous numerator bs + k at the
    printed ranges' corner b = .5, k = 2 with z for s, which points to a slip in the text rather than the
    OCR (not established)
  check: ch4_discrete_mass_spring_puzzle
- id: 4.2 discrete K_c
  kind: number
  title: LQR gain K_c = [.2647 −.3951 .3486 −.1821]
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: reproduced
  measured: every digit with the printed H and ρ = 800 (controller-canonical G(z))
  recipe: printed H, ρ = 800 (from the continuous K_c; the printed ρ = 10 gives K_c up to 1.9 times larger)
  reason: ρ comes from another printed number, the continuous K_c
  check: ch4_discrete_mass_spring_puzzle
  printed: section_4_2d_discrete_mass_spring:Kc
  computed: Kc
- id: 4.2 discrete K(z)
  kind: number
  title: K(z) = (.3349z³ − .5047z² + .444z − .2341)/(z³ + .6705z² + .328z − .0007)
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: deviates
  measured: with a current estimator at q = 9.66 (R_w = q²BBᵀ) the numerator is (.3354, −.5045, .4441,
    −.2338), within 0.2 %; the denominator z⁴ + .1557z³ + .2245z² − .0581z + .0108 is not the printed
    one
  cause: not established
  reason: the thesis's estimator (its noise model) is not stated; tried in issue 26 with R_w = q²BBᵀ, R_v = 1
    - the perfect-recovery form (3.4.1-5), whose denominator is the filter's alone, over q from 1 to 10⁶,
    and the predictor and current-estimator LQG compensators with q and ρ both free - and none gives the
    printed cubic denominator (its near-zero root 0.0021 suggests a cancelled z, which the current
    estimator's z·N(z)/D(z) has, but D(z) does not follow)
  check: ch4_discrete_mass_spring_puzzle
- id: 4.4 G_o(z) denominator
  kind: number
  title: z³ − 2.68z² + 2.42z − .741
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: reproduced
  measured: every digit at T = 0.01 s
  recipe: ZOH at T = 0.01 s, the period of the toolbox demo actdemo.m that section 4.4 follows
  reason: the sampling period is not printed; it is taken from the demo, and the constant term e^(−30T)
    = .741 agrees (0.00999 s)
  check: ch4_discrete_hydraulic_puzzle
  printed: section_4_4_discrete_hydraulic:Go_denominator
  computed: zoh_denominator
- id: 4.4 G_o(z) numerator
  kind: number
  title: −.075z² + .553z + .295
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: deviates
  measured: the ZOH numerator at T = 0.01 s is 1.389e-3z² + 5.146e-3z + 1.196e-3
  cause: inconsistent with another printed number
  reason: no period fits both printed polynomials; Table 4.4's D₂₂ = −3.7423e-4 is the w-plane feedthrough
    of the true numerator, so the design used it
  check: ch4_discrete_hydraulic_puzzle
- id: 4.4 K_c
  kind: number
  title: K_c = 10⁴[2.96 −3.10 1.119 .099 −.095 .002]
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 26
  status: reproduced
  measured: 'the thesis''s step 1 on the corrected Table 4.4 at the toolbox level γ = 1 gives
    K_c = [{table_4_4.small_eps_Kc[0]:.5g} {table_4_4.small_eps_Kc[1]:.5g} {table_4_4.small_eps_Kc[2]:.5g}
    {table_4_4.small_eps_Kc[3]:.4g} {table_4_4.small_eps_Kc[4]:.4g} {table_4_4.small_eps_Kc[5]:.4g}],
    stabilizing (largest real part {table_4_4.small_eps_Kc_closed_loop_max_real:.2f}); each entry''s
    excess over the print ({table_4_4.small_eps_Kc_excess[0]:.2f}, {table_4_4.small_eps_Kc_excess[1]:.2f},
    {table_4_4.small_eps_Kc_excess[2]:.2f}, {table_4_4.small_eps_Kc_excess[3]:.2f},
    {table_4_4.small_eps_Kc_excess[4]:.2f}, {table_4_4.small_eps_Kc_excess[5]:.2f} half units, signed) lies
    inside the 5th–95th percentile spread that Table 4.4''s rounding causes, the standard of Table 4.3;
    the printed gain''s instability (largest real part +{table_4_4.printed_Kc_closed_loop_max_real:.0f}) is
    what rounding does: our stabilizing gain rounded to the printed digits gives
    +{table_4_4.rounded_Kc_closed_loop_max_real:.1f}'
  recipe: 'Table 4.4 as corrected (A(4,1), A(5,5); see data/thesis), (2.6.2-1) and (2.6.2-2) as printed
    with Q = I at the toolbox level γ = 1, ε in its small-ε limit (10⁻⁸; from there to 10⁻¹⁰ no entry
    moves by more than 1.1·10⁻⁶ of itself), solved in the plant''s own coordinates. Step (4)''s decade rule, the largest ε with X > 0,
    picks ε = {table_4_4.step4_eps:.0e} and a gain {table_4_4.step4_gain_ratio:.2f} times larger: the
    printed gain is the small-ε limit, not that rule''s'
  reason: 'an earlier pass called the printed gain inconsistent with Table 4.4 because it destabilizes the
    plant; the gain the thesis''s own formulas give is stabilizing and agrees within the table''s
    rounding, and the closed loop is so sensitive to K_c(1) that rounding it to three digits destabilizes
    it'
  check: table_4_4
  compares:
  - section_4_4_discrete_hydraulic:Kc
- id: 4.4 K_f = B₁
  kind: number
  title: K_f = [−2.47 −.67 2.12 .127 −.095 −.002]ᵀ
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: by construction
  measured: K_f = B₁ holds in our design (B₁ = e₄, the W₁ state) and in the thesis (its K_f rounds its
    Table 4.4 B₁)
  reason: K_f = B₁ is the method's choice; B₁ depends on the realization, so the entries cannot be compared
  check: table_4_4
- id: 4.5.2 K_c
  kind: number
  title: LQR gain K_c = 10³[1.8311 .0006 …]
  example: large space structure, LQG/LTR
  issue: 6
  status: reproduced
  measured: every entry within half a unit of the printed digit (largest 0.998)
  recipe: the toolbox demo's model (josedemo.m, which the thesis cites as [25]), integrators first, H
    of section 4.5.2, ρ = 3·10⁻⁷ (not printed; the continuous best fit is 3.0001·10⁻⁷)
  reason: the earlier A_g(3,3) = −511.7 had been chosen by fitting this gain (circular) and missed it
    by 2.75 %; the demo prints −311.70 and B_g(4,2) = −.7878
  check: ch4_lss_puzzle
  printed: section_4_5_large_space_structure:lqg_Kc
  computed: Kc
- id: 4.5.2 K_f
  kind: number
  title: KBF gain K_f = 10¹⁰[1.001 −.0118; …]
  example: large space structure, LQG/LTR
  issue: 6
  status: deviates
  measured: 'with the toolbox''s filter R_w = Ξ + r·BBᵀ (ltru), Ξ = 10¹⁵I, r = 10²⁰, R_v = I: 10 of 12
    entries within half a unit; (1,1) 0.99993 against 1.001 (2.1 half units) and (1,2) −0.011927 against
    −0.0118 (2.5); top block turned by 0.683° against the printed 0.681°; the neighbouring decades of
    Ξ miss by 67–463 half units'
  cause: not established
  reason: (1,1) is printed with a lost digit (three decimals) and differs from (2,2) = 0.9999, which the
    block repeats; of the OCR patterns tried on the two entries (a lost digit, swapped digits, one digit
    misread), the readings the block's rotation structure suggests, (1,1) 1.000 (a 0 read as 1) and (1,2)
    −0.0119 (a 9 read as 8), put them within {ch4_lss_puzzle.Kf_excess_rotation_readings[0]:.2f} and
    {ch4_lss_puzzle.Kf_excess_rotation_readings[1]:.2f} half units (1.0001, a lost 0, is 3.3 off); they
    are not adopted, because their only evidence is the same gain's other entries
  check: ch4_lss_puzzle
- id: 4.5.3 optimal γ
  kind: number
  title: The optimal γ was found to be 1.5
  example: large space structure, H∞
  issue: 6
  status: deviates
  measured: the optimal level reaches one at a γ proved to lie in
    [{ch4_lss_comparison.hinf_optimal_weight_scale_bracket[0]:.4f}, {ch4_lss_comparison.hinf_optimal_weight_scale_bracket[1]:.4f}]
    (DGKF) and [{ch4_lss_comparison.cltr_optimal_weight_scale_bracket[0]:.4f}, {ch4_lss_comparison.cltr_optimal_weight_scale_bracket[1]:.4f}]
    (H∞/CLTR state feedback); at γ = 1.5 the DGKF optimum lies in [{fig_4_31.optimum_bracket[0]:.4f},
    {fig_4_31.optimum_bracket[1]:.4f}]
  cause: different run
  reason: 'the toolbox demo josedemo.m stops at the same value with the words "a new Gam of 1.5 can push
    the H-Inf cost function close to its limit": 1.5 is the demo''s choice, not the optimum'
  check: ch4_lss_comparison
- id: 4.5.3 compensator order
  kind: number
  title: eight states
  example: large space structure, H∞
  issue: 6
  status: by construction
  measured: 8 states (4 plant, 4 of W₁)
  reason: the DGKF central controller has the augmented plant's order; the count cannot fail
  check: ch4_lss_comparison
  printed: section_4_5_large_space_structure:hinf_compensator_order
  computed: hinf_order
- id: 4.5.4 K_c
  kind: number
  title: K_c = 10⁹[1.8666 −1.3926; …]
  example: large space structure, H∞/CLTR
  issue: 26
  status: deviates
  measured: 'K_cB₁ does not depend on the realization: with the printed K_f = B₁ the eigenvalues of −K_cB₁
    are {appendix_b.thesis_minus_KcKf_eigenvalues[0]:.4g} and {appendix_b.thesis_minus_KcKf_eigenvalues[1]:.4g},
    ours at the toolbox''s level 1 {appendix_b.cltr_CkBk_eigenvalues[0]:.4g} and {appendix_b.cltr_CkBk_eigenvalues[1]:.4g};
    ‖K_c‖ itself does: ours is {appendix_b.cltr_Kc_norm_at_level_1[0]:.2g} at level 1, the printed 3.2e9'
  cause: not established
  reason: the entries of K_c depend on the realization, the toolbox's, which Appendix B has mostly lost, and
    K_c grows without bound as the level approaches the optimum; the product with B₁ is the comparison that
    survives, and the level and ε at which the thesis stopped are not printed
  check: appendix_b
- id: 4.5.4 K_f = B₁
  kind: number
  title: K_f = [−40.5808 54.4904; …]
  example: large space structure, H∞/CLTR
  issue: 6
  status: by construction
  measured: K_f = B₁ holds in our design and in the thesis (its K_f equals its Appendix B B₁ to 5e-4)
  reason: K_f = B₁ is the method's choice; B₁ depends on the realization, which Appendix B has mostly
    lost
  check: appendix_b
- id: 4.5.5 bandwidths
  kind: number
  title: 2000 rad/s (H∞, H∞/CLTR), 300 rad/s (LQG/LTR)
  example: large space structure, comparison
  issue: 6
  status: deviates
  measured: '−3 dB bandwidths of σ̄(T): 2687 (H∞), 2666 (H∞/CLTR), both at the toolbox''s level 1, and 239
    rad/s (LQG/LTR with the printed gains; the thesis says 300)'
  cause: definition differs
  reason: 2000 rad/s is the W₂⁻¹ crossover, the specification, not the −3 dB point; the LQG/LTR design
    whose gains reproduce the printed ones is slow because its K_f does not recover L (Fig. 4.28), consistent
    with the thesis's 300 rad/s read off its plot
  check: ch4_lss_comparison
