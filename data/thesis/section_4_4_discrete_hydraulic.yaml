# Section 4.4: hydraulic actuator, discrete H∞/CLTR through the w-plane.
# Conventions as in section_4_2_double_mass_spring.yaml.
section: "4.4 Hydraulic Actuator - Discrete H∞/CLTR Controller"
values:
  Go_numerator:
    printed: ["-.075", ".553", ".295"]
    where: section 4.4, numerator of the ZOH G_o(z)
    line: 2155
    raw: "G_{c}(z) = \\frac{-.075z^{2} + .553z + .295}{z^{3} - 2.68z^{2} + 2.42z - .741}"
    note: >-
      not the ZOH of G_o(s) at the period the denominator implies (T = 0.01 s gives
      1.389e-3 z² + 5.146e-3 z + 1.196e-3); the printed Table 4.4 D₂₂ = −3.7423e-4 is the
      w-plane feedthrough of the true ZOH numerator, so the design used the right one
  Go_denominator:
    printed: ["1", "-2.68", "2.42", "-.741"]
    where: section 4.4, denominator of the ZOH G_o(z)
    line: 2155
    raw: "G_{c}(z) = \\frac{-.075z^{2} + .553z + .295}{z^{3} - 2.68z^{2} + 2.42z - .741}"
    note: the sampling period is not printed; the constant term e^(−30T) = .741 gives T = 0.01 s
  Kc:
    printed: ["2.96e4", "-3.10e4", "1.119e4", ".099e4", "-.095e4", ".002e4"]
    where: section 4.4, the w-plane state-feedback gain (realization of Table 4.4)
    line: 2168
    raw: "K_c = 1 \\times 10^4 [2.96 - 3.10 \\ 1.119 \\ .099 \\ -.095 \\ .002]"
  Kf:
    printed: ["-2.47", "-.67", "2.12", ".127", "-.095", "-.002"]
    where: section 4.4, K_f = B₁
    line: 2174
    raw: "K_f = [-2.47 - .67 2.12 .127 - .095 - .002]^T"
  table_4_4_A:
    printed:
      - ["-1.8338e-1", "5.6447e-1", "-1.9953e-1", "1.1236e-2", "1.9220e-3", "-1.0285e-4"]
      - ["-5.6277e-1", "-9.1745e-1", "9.7945e-1", "-5.8763e-2", "-7.8623e-3", "-6.1710e-5"]
      - ["-1.8690e-1", "-9.5530e-1", "-2.4363e0", "2.3515e-1", "1.8500e-2", "-6.1665e-3"]
      - ["7.4214e-2", "3.2741e-1", "1.7236e0", "-1.4479e1", "1.7100e1", "-9.2634e-1"]
      - ["4.8057e-2", "2.1360e-1", "1.1491e0", "-2.6411e1", "-1.4104e1", "-6.0311e0"]
      - ["-1.1705e-2", "-5.1787e-2", "-2.7570e-1", "4.5827e0", "6.8348e0", "-3.0015e2"]
    where: Table 4.4, A (columns 1–3 and 4–6 printed as two blocks)
    line: 2184
    raw: "$$A = \\begin{bmatrix} -1.8338e - 001 & 5.6447e - 001 & -1.9953e - 001"
    correction: >-
      the second block (lines 2187–2193) is read as columns 4–6; two signs corrected:
      A(5,5) "1.4104e+001" read as −1.4104e+001 (minus lost) and A(4,1) "-7.4214e-002"
      read as +7.4214e-002 (a spurious minus)
    evidence:
      - kind: dimensions
        uses: []
        detail: "A is 6 × 6 and the first block holds three columns: the second block is columns 4–6"
      - kind: structural identity
        uses: [Go_denominator, "section_4_3_hydraulic:Go_denominator"]
        detail: >-
          the eigenvalues of an augmented plant are the plant's w-plane poles (−1.5229,
          −14.376 ± 21.277j) and the weights' poles (−1, −1, −300); as printed A has
          −0.254 ± 15.81j in place of the complex pair (largest distance 15.1), and of
          all single-entry changes only A(5,5) = −14.104 puts every eigenvalue back
      - kind: structural identity
        uses: [table_4_4_B1, table_4_4_B2, table_4_4_C2, table_4_4_D, Go_numerator, Go_denominator]
        detail: >-
          w reaches y only through D₂₁ = 1, so C₂AᵏB₁ = 0 for every k and y ← u is −G(w);
          with A(5,5) corrected, a search over the sign and decade readings of every entry
          of A, B₁, B₂ and C₂ finds only A(4,1) = +7.4214e-2, with which
          max abs(C₂AᵏB₁)/(‖C₂‖‖Aᵏ‖‖B₁‖) falls from 1.1e-3 (as printed) to below 5e-7 and
          y ← u agrees with −G(w) within 1.3e-4 (2.0 as printed)
  table_4_4_B1:
    printed: ["-2.4730e0", "-6.6997e-1", "2.1180e0", "1.2738e-1", "-9.5108e-2", "-1.9654e-3"]
    where: Table 4.4, B₁
    line: 2196
    raw: "$$B_{1} = \\begin{bmatrix} -2.4730e + 000"
  table_4_4_B2:
    printed: ["1.7890e1", "2.0588e1", "9.8147e0", "-3.6721e0", "-2.4022e0", "5.8162e-1"]
    where: Table 4.4, B₂
    line: 2196
    raw: "$$B_{1} = \\begin{bmatrix} -2.4730e + 000"
  table_4_4_C1:
    printed:
      - ["-1.8059e1", "2.0596e1", "-1.0039e1", "5.9508e-1", "9.0546e-2", "-2.9396e-3"]
      - ["6.0018e-2", "1.1877e-1", "1.6576e-1", "6.3333e-1", "2.1304e0", "5.8696e-1"]
    where: Table 4.4, C₁ (printed transposed; the superscript 7 is T)
    line: 2198
    raw: "$$C_{1}^{7} = \\begin{bmatrix} -1.8059e+001"
  table_4_4_C2:
    printed: ["-1.9083e-1", "-3.0940e-1", "-5.6135e-2", "-3.5700e0", "1.1104e0", "-1.6592e-2"]
    where: Table 4.4, C₂ (printed transposed)
    line: 2198
    raw: "$$C_{1}^{7} = \\begin{bmatrix} -1.8059e+001"
  table_4_4_D:
    printed: [["1.6667e-1", "-6.2372e-5"], ["0", "3.5528e-3"], ["1.0000e0", "-3.7423e-4"]]
    where: Table 4.4, [D₁₁ D₁₂; D₂₁ D₂₂]
    line: 2200
    raw: "$$\\begin{bmatrix} D_{11} & D_{12} \\\\ D_{21} & D_{22} \\end{bmatrix}"
  table_4_5_A:
    printed:
      - ["-6.747e2", "7.0323e2", "-2.4783e2", "-1.2394e1", "1.5802e1", "-2.8887e-1"]
      - ["-7.7262e2", "8.0505e2", "-2.8335e2", "1.4097e1", "1.8051e1", "-3.3008e-1"]
      - ["-3.6117e2", "3.7587e2", "-1.3148e2", "-6.5053e0", "8.4204e0", "-1.5411e-1"]
      - ["1.3007e2", "-1.3536e2", "4.7720e1", "3.2205e0", "-2.8917e0", "5.0374e-2"]
      - ["6.5880e1", "-6.8560e1", "2.4170e1", "9.6868e-1", "-6.8875e-1", "6.2540e-3"]
      - ["-6.3821e0", "6.6416e0", "-2.3415e0", "-1.0252e-1", "1.7571e-1", "-2.0332e-1"]
    where: Table 4.5, A_K (columns 1–4 and 5–6 printed as two blocks)
    line: 2213
    raw: " | A = | -6.747e+002 | 7.0323e+002"
    note: >-
      as transcribed it is not a stable discrete system (eigenvalues −0.73 ± 62j, 1.065,
      1.008): at least one entry is damaged beyond recovery
  table_4_5_B:
    printed: ["6.6702e2", "7.6702e2", "3.6336e2", "-1.2909e2", "-6.5702e2", "6.3427e0"]
    where: Table 4.5, B_K
    line: 2231
    raw: "| B = | 6.6702e+002 |"
  table_4_5_C:
    printed: ["-1.8852e1", "1.9619e1", "-6.9141e0", "-3.4342e-1", "4.4034e-1", "-8.0526e-3"]
    where: Table 4.5, C_K (printed transposed)
    line: 2231
    raw: "| B = | 6.6702e+002 |"
  table_4_5_D:
    printed: "1.8747e1"
    where: Table 4.5, D_K
    line: 2239
    raw: "D = [1.8747e + 001]"
