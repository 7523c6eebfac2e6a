format: jb-book
root: intro
parts:
  - caption: Reading guide
    chapters:
      - file: notation
      - file: scorecard
      - file: block_diagrams
  - caption: User's guide — your own plant
    chapters:
      - file: guide/index
      - file: guide/reading_a_design
      - file: guide/distillation_ltr
      - file: guide/mixed_sensitivity
      - file: guide/sampled_data
  - caption: Chapter 2 — continuous-time LQG/LTR
    chapters:
      - file: ch2/index
      - file: ch2/sensitivity
      - file: ch2/lqr_loop_shaping
      - file: ch2/doyle_stein
      - file: ch2/observers
      - file: ch2/hinf_dgkf
      - file: ch2/hinf_state_feedback
      - file: ch2/hinf_cltr
  - caption: Chapter 3 — discrete time
    chapters:
      - file: ch3/index
      - file: ch3/discrete_lqg_ltr
      - file: ch3/simplified_siso_bilinear
      - file: ch3/discrete_hinf_cltr
  - caption: Chapter 4 — the worked examples
    chapters:
      - file: ch4/index
      - file: ch4/double_mass_spring
      - file: ch4/hydraulic_actuator
      - file: ch4/discrete_mass_spring
      - file: ch4/discrete_hydraulic
      - file: ch4/large_space_structure
  - caption: Chapter 5 — recommendations and performance
    chapters:
      - file: ch5/index
      - file: ch5/direct_discrete_state_feedback
      - file: ch5/direct_discrete_hinf_cltr
      - file: ch5/delayed_loop_shaping
      - file: ch5/sampled_data_specifications
      - file: ch5/performance
  - caption: After the thesis
    chapters:
      - file: after/index
      - file: after/loop_shaping
      - file: after/controller_reduction
  - caption: Appendices
    chapters:
      - file: appendix_a
  - caption: Back matter
    chapters:
      - file: failure_modes
      - file: bibliography
  - caption: API reference, by topic
    chapters:
      - file: api/index
      - file: api/one_call_designs_and_integral_action
      - file: api/reading_and_keeping_a_design
      - file: api/linear_systems
      - file: api/riccati_equations
      - file: api/lqg_ltr
      - file: api/observers
      - file: api/generalized_plants_and_weights
      - file: api/hinf_synthesis
      - file: api/hinf_cltr
      - file: api/discrete_time
      - file: api/loop_shaping_after_the_thesis
      - file: api/checks_errors_and_renames
      - file: api/plots
      - file: api/benchmarks
      - file: api/thesis_plants_and_printed_numbers
      - file: api/thesis_figure_data
      - file: api/thesis_reference_and_scorecard
