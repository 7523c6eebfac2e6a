# The levels γ at which the book draws its searched H∞ designs.
#
# A γ search stops anywhere in [γ_opt, γ_opt(1 + tol)], and near the optimum a level
# can be undecided on one CPU and feasible on another; a design taken where the search
# stopped, and every curve drawn from it, is then fixed by round-off (issue 24: Fig 4.31
# moved by 68 % between two machines). So each figure's design is drawn at the level
# recorded here, fixed once by the rule below, and the search's answer is shown as its
# bracket, compared as a bracket.
#
# Two rules, named by each entry (tests/test_design_levels.py recomputes each search
# and checks that its level still follows its rule):
# - margin: 1 % above the upper end of the bracket that the named search returns at
#   tol = 1e-4, rounded up to three significant digits;
# - toolbox: the level 1 at which the 1988 toolbox's hinf runs, with γ inside W₁, as the
#   thesis ran it; used where it lies at least 1 % above the bracket. On the large space
#   structure the margin rule's 0.937 left the DGKF curves spread by 7e-5 across BLAS
#   kernels (X∞, Y∞ near the optimum), level 1 by 1e-5 on the closed loop's realization
#   and 2e-6 on S.
margin: 0.01
digits: 3
levels:
  hydraulic_hinf:
    rule: margin
    level: 0.622
    problem: section 4.3, DGKF on [W₁S; W_KS·KS; W₂T], W₁ at γ = 2, W_KS = 1e-3
    search: hinf_dgkf(balance=False)
    upper_when_recorded: 0.6157493
  hydraulic_cltr:
    rule: margin
    level: 0.601
    problem: section 4.3, H∞/CLTR on [W₁S; W₂T], W₁ at γ = 2 (no control weight)
    search: hinf_cltr(balance=False)
    upper_when_recorded: 0.5949055
  table_4_2_cltr:
    rule: margin
    level: 0.876
    problem: section 4.3.4, H∞/CLTR on Table 4.2's plant as transcribed
    search: hinf_cltr(balance=False)
    upper_when_recorded: 0.8669047
  discrete_hydraulic_cltr:
    rule: margin
    level: 0.905
    problem: section 4.4, w-plane H∞/CLTR with the toolbox demo's weights (the w-plane level)
    search: discrete_hinf_cltr(balance=False)
    upper_when_recorded: 0.8959889
  lss_hinf:
    rule: toolbox
    level: 1.0
    problem: section 4.5, DGKF on [W₁S; W₂T], W₁ at γ = 1.5, W₂ = s/2000
    search: hinf_dgkf(balance=True)
    upper_when_recorded: 0.9275814
  lss_cltr:
    rule: toolbox
    level: 1.0
    problem: section 4.5, H∞/CLTR on the same plant
    search: hinf_cltr(balance=True)
    upper_when_recorded: 0.926968
