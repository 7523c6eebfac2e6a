# Section 4.3: hydraulic actuator, continuous LQG/LTR, H∞ and H∞/CLTR.
# Values are strings exactly as printed (after any correction): see
# section_4_2_double_mass_spring.yaml for the conventions.
section: "4.3 Hydraulic Actuator"
values:
  Go_numerator:
    printed: ["9000"]
    where: section 4.3, G_o(s)
    line: 1992
    raw: "G_{\\circ}(s) = \\frac{9000}{s^3 + 30s^2 + 700s + 1000}"
  Go_denominator:
    printed: ["1", "30", "700", "1000"]
    where: section 4.3, G_o(s)
    line: 1992
    raw: "s^3 + 30s^2 + 700s + 1000"
  bandwidth_specification:
    printed: "30"
    where: section 4.3.1, "a closed loop bandwidth of 30 (rad/sec)"
    line: 2013
    raw: "it is necessary to have a closed loop bandwidth of 30 (rad/sec)"
  lqg_Kc:
    printed: ["28.2905", ".1750", "-3.8196", "-6.1719"]
    where: section 4.3.2, the LQR gain for G_a(s)
    line: 2025
    raw: "K_{c} = [28.2905 .1750 -3.8196 -6.1719]"
    note: H and ρ are not printed
  lqg_Kf:
    printed: ["1.0e7", ".4325e4", "109.0398", ".1557"]
    where: section 4.3.2, the KBF gain
    line: 2033
    raw: "K_{f} = [1.0 \\times 10^{7} + .4325 \\times 10^{4} + 109.0398 .1557]^{T}"
    unread: [1]
    damage: >-
      ".4325 × 10^4" has lost a digit: 0.4325 × 10⁴ would be written 4.325 × 10³, and the
      '+' signs show that the OCR misread the separators here. Which digit is lost nothing
      but a fit decides (the design that reproduces the other three entries gives
      4.43246e4, which a lost leading 4 would match), so the entry is compared with nothing.
  table_4_1_C:
    printed: ["0", "0", "0", "9000"]
    where: Table 4.1, C of G_a(s) (A and B are lost in the OCR)
    line: 2046
    raw: "| <i>C</i> ~[0 | 0 | 0 | 9000] | |"
  W1:
    printed: "gamma * 5 / (s + .001)"
    where: section 4.3.3
    line: 2065
    raw: "W_1(s) = \\gamma \\quad \\frac{5}{s+.001}"
  W2:
    printed: "9.5 (s + 10) / (s + 300)"
    where: section 4.3.3
    line: 2069
    raw: "W_2(s) = \\frac{9.5(s+10)}{(s+300)}"
  hinf_gamma:
    printed: "2.0"
    where: section 4.3.3, the largest γ for which the toolbox found a solution
    line: 2074
    raw: "the desired robustness and performance specifications were achieved by using $\\gamma = 2.0$"
  table_4_2_A:
    printed:
      - ["-3.0000e1", "-7.0000e2", "0", "3.1853e1", "-9.9949e2"]
      - ["1.0000e0", "0", "0", "0", "0"]
      - ["0", "0", "-1.0000e-3", "2.8668e2", "-8.9954e3"]
      - ["0", "-3.1853e-2", "0", "-1.3166e1", "-9.0004e3"]
      - ["0", "9.9949e-1", "0", "-4.1958e-1", "-2.8683e2"]
    where: Table 4.2, A of the augmented plant
    line: 2078
    raw: "| 1 | 3.0000e+001 | -7.0000e+002 | C | 3.1853e+001 | - 9.9949e+ 002 |"
    correction: >-
      row 1 read as [-30 -700 0 31.853 -999.49]: the leading '1' and the 'C' are OCR of
      a bracket and a 0, and the minus sign of -30 is restored because the companion row
      of s^3 + 30s^2 + 700s + 1000 needs it and Table 4.3's A_K(1,1) = -1.2394e4 =
      -30 - K_c(1) with K_c(1) = 1.2364e4 from C_K (both tables agree only with -30).
      Rows 2–5 are as printed.
    evidence:
      - kind: structural identity
        uses: [Go_denominator]
        detail: "row 1 of a companion-form s³ + 30s² + 700s + 1000 starts −30, −700"
      - kind: another printed number
        detail: "Table 4.3's A_K(1,1) = −1.2394e4 = A(1,1) − K_c(1) with K_c(1) = 1.2364e4 from its C_K; only −30 agrees"
        uses: [table_4_3_AK, table_4_3_CK]
  table_4_2_C1:
    printed:
      - ["0", "0", "2.4000e1", "0", "0"]
      - ["0", "0", "0", "0", "0"]
      - ["0", "0", "0", "3.0166e1", "8.5487e4"]
    where: Table 4.2, C_1
    line: 2089
    raw: "| | 0 | 0 | 2.4000e+002 | 0 | 0 |"
    correction: >-
      C_1(1,3) "2.4000e+002" read as 2.4000e+001: the exponent digit misread, W₁ =
      24/(s + .001), i.e. γ = 4.8 in γ·5/(s + .001)
    evidence:
      - kind: another printed number
        detail: >-
          Table 4.3's gain −C_K (its compensator is K_c's observer form, B_K = e₃), used as
          state feedback on the Table 4.2 plant, gives ‖T_cs‖∞ = 0.99995 with 24 and 9.49
          with 240; the toolbox the thesis used fixes the level at 1 (it puts γ into W₁),
          so the table's own gain marks 24
        uses: [table_4_3_CK]
      - kind: another printed number
        detail: >-
          the printed H∞/CLTR gain of section 4.3.4 reaches ‖T_cs‖∞ = 1.00005 on the Table
          4.2 plant with 24 and 9.478 with 240
        uses: [cltr_Kc]
      - kind: external source
        uses: []
        detail: >-
          actdemo.m / josedemo.m (1988 Robust-Control Toolbox): "find a stabilizing
          controller F(s) such that the Hinf-norm of Ty1u1 is minimized and less than one",
          with Gam in W₁; a level-1 design with 240 does not exist (the state-feedback
          optimum of that plant is 2.44)
    note: >-
      the text's γ = 2.0 (section 4.3.3) is not the γ of the table (4.8); the two printed
      numbers disagree
  table_4_2_C2:
    printed: ["0", "0", "0", "2.8668e2", "-8.9954e3"]
    where: Table 4.2, C_2
    line: 2093
    raw: "C_2 = [0 \\quad 0 \\quad 0 \\quad 2.8668e + 002 \\quad -8.9954e + 003]"
    note: B_1, B_2 and the D blocks of Table 4.2 are lost in the OCR
  cltr_Kc:
    printed: ["1e4", "3.50e6", "-1.34e6", "-1.520e7", "4.5005e8"]
    where: section 4.3.4, K_c = 1 × 10^8 [.0001 0.350 -.0134 -.1520 4.5005]
    line: 2121
    raw: "K_{c} = 1 \\times 10^{8} [.0001 \\quad 0.350 \\quad -.0134 \\quad -.1520 \\quad 4.5005]"
    correction: >-
      "0.350" read as .0350: every other entry is within 10 % of 1.1 × the gain that
      Table 4.3's C_K prints (-C_K = 10^8 [.000124 .0318 -.0121 -.138 4.08]), and
      .350 would be 11× off
    evidence:
      - kind: another printed number
        detail: "every other entry is 1.10 × Table 4.3's −C_K = 10⁸[.000124 .0318 −.0121 −.138 4.08]; .350 would be 11× off"
        uses: [table_4_3_CK]
      - kind: dimensions
        uses: [cltr_Kc]
        detail: >-
          the other entries are printed as ".dddd" with four decimals (.0001, -.0134, -.1520,
          4.5005); "0.350" has three and a leading zero, the trace of ".0350" with its point
          misread
  cltr_Kf:
    printed: ["0", "0", "1", "0", "0"]
    where: section 4.3.4, K_f = B_1
    line: 2125
    raw: "K_{f} = \\begin{bmatrix} 0 & 0 & 1 & 0 & 0 \\end{bmatrix}^{T}"
  table_4_3_AK:
    printed:
      - ["-1.2394e4", "-3.1781e6", "1.2135e6", "1.3784e7", "-4.0823e8"]
      - ["1.0000e0", "-5.5737e-32", "-2.6667e-32", "1.2727e-16", "5.2578e-15"]
      - ["0", "0", "-1.0000e-3", "0", "0"]
      - ["2.3323e-31", "-3.1853e-2", "-2.0171e-29", "-1.3166e1", "-9.0004e3"]
      - ["1.1586e-33", "9.9949e-1", "6.5482e-32", "-4.1958e-1", "-2.8683e2"]
    where: Table 4.3, A_K
    line: 2131
    raw: "| | -1.2394e+004 1.0000e+000 | -3.1781e+006 -5.5737e-032 | ..."
    correction: the first printed line interleaves rows 1 and 2 (OCR of a two-line cell)
    evidence:
      - kind: dimensions
        uses: [table_4_2_A]
        detail: "A_K is 5 × 5: the first printed line holds ten numbers, two per cell"
  table_4_3_BK:
    printed: ["-6.6646e-19", "-4.3256e-19", "1.0000e0", "-2.1495e-17", "2.1037e-20"]
    where: Table 4.3, B_K
    line: 2137
    raw: "$$B_{k} = \\begin{bmatrix} -6.6646e - 019 \\\\ -4.3256e - 019 \\\\ 1.0000e + 000 ..."
  table_4_3_CK:
    printed: ["-1.2364e4", "-3.1774e6", "1.2135e6", "1.3784e7", "-4.0823e8"]
    where: Table 4.3, C_K
    line: 2139
    raw: "| $C_{t} = [-1.2364e + 004 - 3.1774e + 006]$ | 1.2135e+006 | 1.3784e+007 | - 4.0823e+ 008] |"
    note: >-
      Table 4.3 is introduced in section 4.3.3 as the H∞ (toolbox) controller, but its
      structure is the H∞/CLTR compensator of 4.3.4: B_K = K_f = e_3 and rows 2–5 of A_K
      equal those of A − K_f C_2. Row 1 of A_K equals row 1 of A minus −C_K to every
      printed digit.
  bandwidth_lqg_ltr:
    printed: "10"
    where: section 4.3.5, "the best bandwidth achieved using LQG/LTR was 10 rad/sec"
    line: 2149
    raw: "The best bandwidth was achieved using LQG/LTR was 10 rad/sec"
  bandwidth_hinf:
    printed: "30"
    where: section 4.3.5, both H∞ designs "produced a bandwidth of 30 rad/sec"
    line: 2149
    raw: "in contrast to the both H_{∞} designs which produced a bandwidth of 30 rad/sec"
  compensator_order:
    printed: "5"
    where: section 4.3.3 ("five states") and 4.3.5 ("the same in all designs")
    line: 2111
    raw: "The final H_{\\bullet} control law has five states"
