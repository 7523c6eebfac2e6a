# Section "4.3" of the OCR text (4.2 in the contents): double mass–spring, discrete LQG/LTR.
# Conventions as in section_4_2_double_mass_spring.yaml: strings as printed (after any
# correction), `line` is the line of the OCR copy.
section: "4.2 Double Mass-Spring System - Discrete LQG/LTR"
values:
  sampling_period:
    printed: "1.0"
    where: section 4.2.1 (4.3.1 in the OCR text), T_s
    line: 1929
    raw: "Selecting the sampling period to be $T_s = 1.0$ sec."
  Go_numerator:
    printed: [".5", "2"]
    where: section 4.2.1, numerator of the printed G_o(z)
    line: 1931
    raw: "G_{o}(z) = \\frac{.5z+2}{z^{4}+2.6093z^{3}+2.9973z^{2}-2.1669z+.7788}"
    note: >-
      garbled: the ZOH of the model that reproduces every other printed number has a cubic
      numerator 0.09307z³ + 0.6365z² + 0.4234z + 0.01664 (zeros −6.097, −0.699, −0.042;
      the −6.097 zero is why the thesis calls G_o(z) non-minimum phase)
  Go_denominator:
    printed: ["1", "-2.6093", "2.9973", "-2.1669", ".7788"]
    where: section 4.2.1, denominator of the printed G_o(z)
    line: 1931
    raw: "G_{o}(z) = \\frac{.5z+2}{z^{4}+2.6093z^{3}+2.9973z^{2}-2.1669z+.7788}"
    correction: >-
      printed "+2.6093z³": the sign is restored from (z − 1)²(z² − .6093z + .7788), whose
      quadratic factor the printed H repeats; the other coefficients are as printed
    evidence:
      - kind: structural identity
        uses: ["section_4_2_double_mass_spring:transfer_function", sampling_period]
        detail: "the ZOH of a plant with a double integrator has the factor (z − 1)²; with +2.6093 the printed quartic has no root at z = 1"
      - kind: another printed number
        detail: "the printed discrete H repeats the quadratic factor z² − .6093z + .7788"
        uses: [H]
  H:
    printed: ["0", "1.0", "-.6093", ".7788"]
    where: section 4.2.2, LQR weight
    line: 1966
    raw: "H = [0 \\ 1.0 \\ -.6093 \\ .7788], \\rho = 10"
  rho:
    printed: "10"
    where: section 4.2.2, LQR weight
    line: 1966
    raw: "H = [0 \\ 1.0 \\ -.6093 \\ .7788], \\rho = 10"
    note: the printed K_c is reproduced with ρ = 800 (the continuous example's ρ), not 10
  Kc:
    printed: [".2647", "-.3951", ".3486", "-.1821"]
    where: section 4.2.2, the LQR gain
    line: 1977
    raw: "K_c = [.2647 - .3951 .3486 - .1821]"
  K_numerator:
    printed: [".3349", "-.5047", ".444", "-.2341"]
    where: section 4.2.2, numerator of K(z)
    line: 1981
    raw: "K(z) = \\frac{.3349z^3 - .5047z^2 + .444z - .2341}{z^3 + .6705z^2 + .328z - .0007}"
  K_denominator:
    printed: ["1", ".6705", ".328", "-.0007"]
    where: section 4.2.2, denominator of K(z)
    line: 1981
    raw: "K(z) = \\frac{.3349z^3 - .5047z^2 + .444z - .2341}{z^3 + .6705z^2 + .328z - .0007}"
