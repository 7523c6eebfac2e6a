# Section 4.5 and Appendix B: the large space structure (4-state reduced model).
# Conventions as in section_4_2_double_mass_spring.yaml. Gains printed as
# "1.0 × 10^k [..]" are transcribed entry by entry with the exponent, so the printed
# precision is kept.
section: "4.5 Large Space Structure; Appendix B"
values:
  Ag:
    printed:
      - ["-.99", ".0005", ".4899", "1.9219"]
      - [".0009", "-.9876", "1.9010", "-.4918"]
      - ["-.4961", "-1.9005", "-311.7030", "4.9716"]
      - ["-1.9215", ".4907", "-7.7879", "-398.3118"]
    where: section 4.5, A_g of the reduced model
    line: 2249
    raw: "$$A_g = \\begin{bmatrix} -.99 & .005 & .4899 & 1.9219 \\\\ .009 & .9876 & 1.9010 & -.4918 \\\\ -.4961 & -1.9005 & .511.7030 & 4.9716 \\\\ -1.9215 & .4907 & -7.7879 & -398.3118 \\end{bmatrix}$$"
    correction: >-
      four entries corrected. (1,2) ".005" and (2,1) ".009" read as .0005 and .0009 (a zero
      after the point lost); (2,2) ".9876" read as −.9876 (minus lost); (3,3) ".511.7030"
      read as −311.7030 (the minus printed as ".", the leading 3 read as 5). The previous
      reading −511.7030 was chosen because it fitted the LQG/LTR gain best, which made
      that gain's comparison circular; it is withdrawn.
    evidence:
      - kind: external source
        uses: []
        detail: >-
          josedemo.m (data/thesis/external/josedemo_large_space_structure.yaml), the
          toolbox demo the thesis cites as [25] for this model, prints A_g(1,2) = 4.7491e-04,
          A_g(2,1) = 9.0643e-04, A_g(2,2) = -9.8765e-01 and A_g(3,3) = -3.1170e+02; every
          other printed entry rounds from the demo's value
      - kind: structural identity
        uses: []
        detail: >-
          the thesis calls the plant stable (section 4.5.4 takes K_f = B₁); +.9876 at (2,2)
          gives a pole at +0.98
  Bg:
    printed: [[".7827", "-.6140"], [".6130", ".7826"], [".7835", ".5960"], [".6069", "-.7878"]]
    where: section 4.5, B_g
    line: 2251
    raw: "$$B_{g} = \\begin{bmatrix} .7827 & -.6140 \\\\ .6130 & .7826 \\\\ .7835 & .5960 \\\\ .6069 & .7878 \\end{bmatrix}$$"
    correction: (4,2) ".7878" read as −.7878 (minus lost)
    evidence:
      - kind: external source
        uses: []
        detail: josedemo.m prints B_g(4,2) = -7.8784e-01
  Cg:
    printed: [[".7829", ".6128", "-.7816", "-.6061"], ["-.6144", ".7820", "-.5984", ".7884"]]
    where: section 4.5, C_g
    line: 2252
    raw: "$$C_{g} = \\begin{bmatrix} .7829 & .6128 & -.7816 & -6061"
    correction: (1,4) printed "-6061", read as −.6061 (the decimal point lost)
    evidence:
      - kind: external source
        uses: []
        detail: josedemo.m prints C_g(1,4) = -6.0610e-01
      - kind: dimensions
        uses: [Bg, Cg]
        detail: every other entry of B_g and C_g has magnitude below one (unit-norm columns)
  W1_gamma_range:
    printed: ["1", "1.5"]
    where: section 4.5.1, "γ goes from one to 1.5"
    line: 2269
    raw: "where γ goes from one to 1.5."
  lqg_Kc:
    printed:
      - ["1.8311e3", "0.0006e3", "0.7236e3", "0.5734e3", "-0.6206e3", "-0.4594e3"]
      - ["0.0006e3", "1.8308e3", "-0.5655e3", "0.7290e3", "-0.4797e3", "0.5960e3"]
    where: section 4.5.2, the LQR gain (printed as the transpose of this 2 × 6 matrix)
    line: 2303
    raw: "$$K_{e} = 1.0 \\times 10^{3} \\begin{bmatrix} 1.8311 & 0.0006"
    note: the state ordering is integrators first (x_i, x_g); see the book's page
  lqg_Kf:
    printed:
      - ["1.001e10", "-0.0118e10"]
      - ["0.0119e10", "0.9999e10"]
      - ["0.0045e10", "-0.0035e10"]
      - ["0.0039e10", "0.0047e10"]
      - ["0.0014e10", "0.0010e10"]
      - ["0.0007e10", "-0.0010e10"]
    where: section 4.5.2, the KBF gain
    line: 2313
    raw: "$$K_{f} = 1.0 \\times 10^{10} \\begin{bmatrix} 1.001 & -0.0118 \\\\ 0.119 & 0.9999 \\\\ ..."
    correction: (2,1) "0.119" read as 0.0119 (a zero after the point lost)
    evidence:
      - kind: dimensions
        uses: [lqg_Kf]
        decides: false
        detail: >-
          every other entry below one is printed with four decimals (0.9999, 0.0045, …);
          0.119 has three, the pattern of a dropped zero
      - kind: another printed number
        detail: >-
          the printed top block is close to q times a rotation, whose (2,1) entry is minus
          its (1,2) entry, printed −0.0118; 0.119 makes the block's singular values
          1.056 and 0.949 × 10¹⁰, 0.0119 gives 1.001 and 1.000 × 10¹⁰
        uses: [lqg_Kf]
    note: >-
      (1,1) "1.001" also has three decimals and differs from (2,2) = 0.9999, which a
      rotation-like block repeats; it is kept as printed, since the lost digit cannot be
      told
  hinf_gamma:
    printed: "1.5"
    where: section 4.5.3, "The optimal γ was found to be 1.5"
    line: 2324
    raw: "The optimal γ was found to be 1.5"
  hinf_compensator_order:
    printed: "8"
    where: section 4.5.3, "The compensator has eight states"
    line: 2324
    raw: "The compensator has eight states"
  cltr_Kc:
    printed:
      - ["1.8666e9", "-0.3510e9", "0.1602e9", "0.8344e9", "1.5027e9", "-0.1605e9", "-0.0047e9", "-0.0250e9"]
      - ["-1.3926e9", "0.1914e9", "-0.0880e9", "-0.6226e9", "-1.1166e9", "0.0639e9", "0.0022e9", "0.0186e9"]
    where: section 4.5.4, the H∞ state-feedback gain (printed as the transpose)
    line: 2342
    raw: "$$K_{c} = 1.0 \\times 10^{9} \\begin{bmatrix} 1.8666 & -1.3926"
  cltr_Kf:
    printed:
      - ["-40.5808", "54.4904"]
      - ["54.4967", "40.5855"]
      - ["-22.6707", "-16.7456"]
      - ["-16.7562", "22.6844"]
      - ["46.1146", "-52.6214"]
      - ["-52.6213", "-46.1145"]
      - ["-0.0035", "-0.0030"]
      - ["-0.0015", "0.0016"]
    where: section 4.5.4, K_f = B₁ of the Appendix B realization
    line: 2346
    raw: "$$K_{f} = \\begin{bmatrix} -40.5808 & 54.4904"
  bandwidth_hinf:
    printed: "2000"
    where: section 4.5.5, the bandwidth of both H∞ designs
    line: 2357
    raw: "The bandwidth requirement was satisfied using these two compensators which is 2000 rad/sec"
  bandwidth_lqg:
    printed: "300"
    where: section 4.5.5, the best LQG/LTR bandwidth
    line: 2357
    raw: "The bandwidth requirement was satisfied using these two compensators which is 2000 rad/sec"
  appendix_b_A_columns_1_4:
    printed:
      - ["-2.4523e1", "3.2248e-4", "-6.2501e-2", "-1.6091e1"]
      - ["-3.4589e-4", "-2.4529e1", "1.6087e1", "-6.2561e-2"]
      - ["-3.0551e-2", "7.7662e0", "-6.5680e0", "-2.8572e-4"]
      - ["-7.7701e0", "-3.0405e-2", "2.2037e-4", "-6.5741e0"]
      - ["5.9096e1", "-4.7074e0", "2.9958e0", "3.5869e1"]
      - ["4.7067e0", "5.9105e1", "3.5855e1", "2.9969e0"]
      - ["9.1236e-4", "1.4677e-1", "4.3794e-1", "-3.9326e-3"]
      - ["-1.2053e-1", "1.5458e-3", "5.8382e-3", "3.6120e-1"]
    where: Appendix B, A of the augmented plant, columns 1–4 (columns 5–8 are lost)
    line: 2475
    raw: "$$A = \\begin{bmatrix} -2.4523e+001 & 3.2248e-004"
  appendix_b_B1_rows_2_8:
    printed:
      - ["5.4497e1", "4.0586e1"]
      - ["-2.2671e1", "-1.6746e1"]
      - ["-1.6756e1", "2.2684e1"]
      - ["4.6115e1", "-5.2621e1"]
      - ["-5.2621e1", "-4.6114e1"]
      - ["-3.4803e-3", "-3.0010e-3"]
      - ["-1.4600e-3", "1.6267e-3"]
    where: Appendix B, B₁ of the augmented plant (the first row is lost)
    line: 2477
    raw: "$$B_{1} = \\begin{bmatrix} 5.4497e+001 & 4.0586e+001"
  appendix_b_B2_rows_2_8:
    printed:
      - ["-3.9399e0", "-2.9379e0"]
      - ["-8.9808e0", "-6.6341e0"]
      - ["-6.6282e0", "8.9737e0"]
      - ["5.6545e-2", "-6.6836e-2"]
      - ["-1.2732e-1", "-9.7200e-2"]
      - ["2.2025e0", "1.6586e0"]
      - ["1.3792e0", "-1.8046e0"]
    where: Appendix B, B₂ of the augmented plant (one row is lost)
    line: 2477
    raw: "$$B_{1} = \\begin{bmatrix} 5.4497e+001 & 4.0586e+001"
  appendix_b_C1_columns_1_4:
    printed:
      - ["-4.0688e1", "5.4639e1", "-2.4384e1", "-1.8020e1"]
      - ["5.4635e1", "4.0691e1", "-1.8012e1", "2.4394e1"]
      - ["5.7500e-6", "-7.2030e-6", "-3.2723e-5", "-2.5258e-5"]
      - ["-7.4254e-6", "-5.3128e-6", "-2.3847e-5", "3.3487e-5"]
    where: Appendix B, C₁ of the augmented plant, columns 1–4 (rows 1–2 are W₁'s, rows 3–4 W₂'s)
    line: 2479
    raw: "C_{1} = \\begin{bmatrix} -4.0688e + 001 & 5.4639e + 001 & -2.4384e + 001 & -1.8020e + 001"
    correction: (3,1) "5.7500e + 006" read as 5.7500e-006 (the exponent's sign misread)
    evidence:
      - kind: dimensions
        uses: [appendix_b_C1_columns_1_4]
        detail: >-
          every other entry of the W₂ rows is of order 10⁻⁶ to 10⁻⁵; 5.75 × 10⁶ would be
          eleven decades out of its row
      - kind: another printed number
        uses: [appendix_b_D_legible]
        detail: D₁₂'s W₂ entries are of the same order (s/2000 on a plant of unit gain)
  appendix_b_D_legible:
    printed: ["6.0000e-2", "4.1120e-6", "5.2801e-6", "1.0000e0", "1.0000e0"]
    where: >-
      Appendix B, the legible entries of D (the rest is scrambled): D₁₁(2,2), D₁₂'s first W₂
      row, and D₂₁'s two diagonal ones (printed on one line as "1 1 0 0")
    line: 2481
    raw: "0 & 6.0000e - 002 & 0 & 0 & 0 \\\\ 0 & 0 & 0 & 4.1120e - 006 & 5.2801e - 006 \\\\ 1.0000e + 000 & 1.0000e + 000 & 0 & 0"
  appendix_b_compensator_Bk:
    printed:
      - ["-4.0581e1", "5.4490e1"]
      - ["5.4497e1", "4.0586e1"]
      - ["-2.2671e1", "-1.6746e1"]
      - ["-1.6756e1", "2.2684e1"]
      - ["4.6115e1", "-5.2621e1"]
      - ["-5.2621e1", "-4.6114e1"]
      - ["-3.4803e-3", "-3.0010e-3"]
      - ["-1.4600e-3", "1.6267e-3"]
    where: Appendix B, B_K of the H∞ compensator
    line: 2487
    raw: "$$B_{t} = \\begin{bmatrix} 4.0581e+001 & 5.4490e+001"
    correction: >-
      (1,1) "4.0581e+001" read as −4.0581e+001 (minus lost) and (6,1) "-5.1621e+001" read as
      −5.2621e+001 (a 2 read as 1)
    evidence:
      - kind: another printed number
        uses: [cltr_Kf]
        detail: >-
          section 4.5.4 prints K_f = B₁ with (1,1) = −40.5808 and (6,1) = −52.6213, and the
          compensator's B_K is K_f (H∞/CLTR); every other entry of B_K rounds from that K_f
      - kind: another printed number
        uses: [appendix_b_B1_rows_2_8]
        detail: the augmented plant's printed B₁ has −5.2621e+001 in the same place (its row 5)
  appendix_b_compensator_Ck:
    printed:
      - ["-1.8645e9", "3.4857e8", "-1.5909e8", "-8.3341e8"]
      - ["1.3911e9", "-1.8960e8", "8.7195e7", "6.2192e8"]
      - ["-1.5008e9", "1.5868e8", "4.6626e6", "2.4941e7"]
      - ["1.1153e9", "-6.2504e7", "-2.2131e6", "-1.8565e7"]
    where: >-
      Appendix B, C_K of the H∞ compensator as printed, four lines of four; C_K is 2 × 8, read
      as rows 1–2 of columns 1–4 and then of columns 5–8 (the layout of A's printed columns)
    line: 2489
    raw: "$$C_{t} = \\begin{bmatrix} 1.8645e+009 & 3.4857e+008 & -1.5909e+008 & -8.3341e+008"
    correction: >-
      three entries: line 1 "1.8645e+009" read as −1.8645e+009 and line 4 "2.2131e+006" as
      −2.2131e+006 (minus signs lost), line 4 "1.1153e+008" as 1.1153e+009 (an exponent digit)
    evidence:
      - kind: another printed number
        uses: [cltr_Kc]
        detail: >-
          C_K of an H∞/CLTR compensator is −K_c, and section 4.5.4 prints K_c with (1,1) =
          1.8666e9, (2,5) = −1.1166e9 and (2,7) = 0.0022e9; with the three readings every entry
          of C_K is within 2.2 % of −K_c with the same sign and decade, as printed only 13 of
          the 16 are
  appendix_b_compensator_Ak_largest:
    printed: "2.4841e10"
    where: Appendix B, the largest printed entry of A_K (14 of its 16 half-rows survive)
    line: 2485
    raw: "$$\\frac{1}{2} = \\begin{bmatrix} -1.1041e+010"
