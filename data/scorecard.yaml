# The reproduction scorecard: one entry per thesis figure, table and printed number.
#
# status is one of (DESIGN.md):
#   reproduced           within the printed precision
#   reproduced in shape  a figure whose curves match within a stated dB bound
#   deviates             with the measured difference, the closest reproduction and the
#                        best-supported explanation in `reason`
#   not yet              not attempted; `issue` names the issue that will
# `check` (for reproduced entries) names the cltr.reference figure whose reference check
# must keep passing; tests/test_scorecard.py runs it.
# Titles and pages are those of the thesis's List of Figures / List of Tables.
- id: Fig. 4.2
  kind: figure
  title: Uncertainty Bound
  page: 90
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.3
  kind: figure
  title: LQR Loop Transfer Function and the Uncertainty Bound
  page: 92
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.4
  kind: figure
  title: Designed and Recovered Loop Transfer Functions
  page: 94
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.5
  kind: figure
  title: Step Response
  page: 95
  example: double mass–spring, continuous LQG/LTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.6
  kind: figure
  title: Uncertainty Bound
  page: 97
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.7
  kind: figure
  title: LQR Return Difference
  page: 99
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.8
  kind: figure
  title: LQR Inverse Return Difference
  page: 100
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.9
  kind: figure
  title: Designed and Recovered Return Difference
  page: 101
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.10
  kind: figure
  title: Designed and Recovered Inverse Return Difference
  page: 102
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.11
  kind: figure
  title: Step Response
  page: 103
  example: double mass–spring, discrete LQG/LTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.12
  kind: figure
  title: State Feedback Loop Transfer Function
  page: 107
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.13
  kind: figure
  title: Designed and Recovered Loop Transfer Functions
  page: 108
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.14
  kind: figure
  title: Sensitivity Function
  page: 109
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.15
  kind: figure
  title: Complementary Sensitivity Function
  page: 110
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.16
  kind: figure
  title: Weighting Functions
  page: 112
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.17
  kind: figure
  title: Closed-Loop Function
  page: 114
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.18
  kind: figure
  title: Sensitivity Function
  page: 115
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.19
  kind: figure
  title: Complementary Sensitivity Function
  page: 116
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.20
  kind: figure
  title: Designed and Recovered Closed-Loop Transfer Functions
  page: 120
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.21
  kind: figure
  title: Sensitivity Function
  page: 121
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.22
  kind: figure
  title: Complementary Sensitivity Function
  page: 122
  example: hydraulic actuator, continuous LQG/LTR, H∞, H∞/CLTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Fig. 4.23
  kind: figure
  title: Designed and Recovered Closed-Loop Transfer Functions
  page: 125
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.24
  kind: figure
  title: Sensitivity Function
  page: 126
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.25
  kind: figure
  title: Complementary Sensitivity Function
  page: 127
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.26
  kind: figure
  title: Weighting Functions
  page: 131
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.27
  kind: figure
  title: State-Feedback Transfer Function
  page: 133
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.28
  kind: figure
  title: Designed and Recovered Transfer Function
  page: 135
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.29
  kind: figure
  title: Sensitivity Function
  page: 136
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.30
  kind: figure
  title: Complementary Sensitivity Function
  page: 137
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.31
  kind: figure
  title: Closed-Loop Transfer Function
  page: 138
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.32
  kind: figure
  title: Sensitivity Function
  page: 139
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Fig. 4.33
  kind: figure
  title: Complementary Sensitivity Function
  page: null
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
  note: the OCR copy lists pages 142–145 for Figs 4.33–4.36 in scrambled order
- id: Fig. 4.34
  kind: figure
  title: Designed and Recovered Closed-Loop Transfer Function
  page: null
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
  note: the OCR copy lists pages 142–145 for Figs 4.33–4.36 in scrambled order
- id: Fig. 4.35
  kind: figure
  title: Sensitivity Function
  page: null
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
  note: the OCR copy lists pages 142–145 for Figs 4.33–4.36 in scrambled order
- id: Fig. 4.36
  kind: figure
  title: Complementary Sensitivity Function
  page: null
  example: large space structure, LQG/LTR, H∞, H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
  note: the OCR copy lists pages 142–145 for Figs 4.33–4.36 in scrambled order
- id: Table 4.1
  kind: table
  title: State Space Matrices for G_a(s)
  page: 106
  example: hydraulic actuator, continuous LQG/LTR
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Table 4.2
  kind: table
  title: State Space Matrices of the Augmented System
  page: 113
  example: hydraulic actuator, H∞
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Table 4.3
  kind: table
  title: State Space Matrices for K(s)
  page: 118
  example: hydraulic actuator, H∞
  issue: 5
  status: not yet
  measured: null
  reason: regenerated with issue 5
- id: Table 4.4
  kind: table
  title: State Space Matrices of the Augmented System
  page: 124
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Table 4.5
  kind: table
  title: State Space Matrices for K(z)
  page: 128
  example: hydraulic actuator, discrete H∞/CLTR
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Appendix B, augmented plant
  kind: table
  title: State space realization of the augmented system (large space structure)
  page: 154
  example: large space structure
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
- id: Appendix B, H∞ compensator
  kind: table
  title: State space realization of the H∞ compensator (large space structure)
  page: 155
  example: large space structure
  issue: 6
  status: not yet
  measured: null
  reason: regenerated with issue 6
