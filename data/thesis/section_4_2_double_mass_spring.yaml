# Section 4.2 (4.1 in the contents): double mass–spring, continuous LQG/LTR.
# Values are strings exactly as printed (after any correction), so that the
# printed precision is kept: a computed number reproduces a printed one when it
# rounds to it, i.e. differs by at most half a unit in the last printed digit.
# `line` is the line of the OCR copy (../shared/seed/000_369575c8dc03f69c.txt).
section: "4.2 Double Mass-Spring System - LQG/LTR Design Method"
values:
  k_range:
    printed: ["1", "2"]
    where: section 4.2, k_min ≤ k ≤ k_max
    line: 1816
    raw: "k_{\\min} = 1 \\le k \\le k_{\\max} = 2"
  b_range:
    printed: [".1", ".5"]
    where: section 4.2, b_min ≤ b ≤ b_max
    line: 1818
    raw: "b_{\\min} = .1 \\le b \\le b_{\\max} = .5"
  nominal_k_b:
    printed: ["1.5", ".25"]
    where: section 4.2.2, "the values of k_0 and b_0 are selected to be 1.5 and .25"
    line: 1882
    raw: "The values of k_0 and b_0 are selected to be 1.5 and .25 respectively."
  transfer_function:
    printed: "(b s + k) / (s^2 (s^2 + 2 b s + 2 k))"
    where: section 4.2.1, d(s)/u(s); also the nominal model of 4.2.2 with (k_0, b_0)
    line: 1841
    raw: "\\frac{d(s)}{u(s)} = \\frac{bs+k}{s^2(s^2+2bs+2k)}"
    note: >-
      follows from the printed equations of motion (two unit masses). The printed gains
      do not: they come from (bs + k)/(s^2(s^2 + bs + k)) — see the book's page.
  C:
    printed: ["k_0", "b_0", "0"]
    where: section 4.2.2, controller-canonical output matrix d = Cx
    line: 1879
    raw: "d = \\begin{bmatrix} k_0 & b_0 & 0 \\end{bmatrix}"
    note: one of the four entries is lost in the OCR (a 1×4 row is needed)
  H:
    printed: ["0", "1.0", ".25", "1.5"]
    where: section 4.2.3
    line: 1890
    raw: "H = [0 \\ 1.0 \\ .25 \\ 1.5]"
  rho:
    printed: "1.0"
    where: section 4.2.3
    line: 1890
    raw: "\\rho = 1.0"
  Kc:
    printed: [".2659", ".1018", ".4077", ".0530"]
    where: section 4.2.3, the LQR gain
    line: 1894
    raw: "K. = [.2659 .1018 .4077 .0530]"
  Kf:
    printed: ["9.9920e8", "3.1735e6", "5.0386e3", "4.000"]
    where: section 4.2.3, the KBF gain
    line: 1907
    raw: "K_{f} = [9.9920 \\times 10^{8} \\quad 3.1735 \\times 10^{6} \\quad 5.0386 \\times 10^{3} \\quad 4.000]^{7}"
    correction: the trailing superscript 7 is the transpose T
    evidence:
      - kind: dimensions
        uses: [transfer_function]
        detail: "the KBF gain of a 4-state SISO plant is a 4 × 1 column: the superscript is the transpose"
