# Stability analysis tests: the sampled-data loop, delay margins, stability maps, trace classes.
indisim_add_test(NAME analysis_test LABEL unit
  SOURCES
    analyze_command_test.cpp
    delay_margin_test.cpp
    sampled_loop_test.cpp
    stability_map_test.cpp
  LIBS indisim_analyze_command)
indisim_add_test(NAME trace_classifier_test LABEL unit
  SOURCES trace_classifier_test.cpp
  LIBS indisim_analysis)
# Co-simulation sweeps against the analysis: each map is one `indisim batch` of 25 runs; the single
# cases run `indisim run --mode inprocess` (60 times for the crash check). Only their verdicts count,
# not their timing: they run beside other tests (not SERIAL).
indisim_add_test(NAME stability_cosim_test LABEL integration TIMEOUT 240
  SOURCES stability_cosim_test.cpp
  LIBS indisim_analysis)
