# Tests of apps/.
# The learning subcommands, in-process (apps/cmd_learning.cc compiled in) and through the program.
softbench_add_test(apps_learning_cli_test
  SOURCES learning_cli_test.cc ${SOFTBENCH_SOURCE_DIR}/apps/cmd_learning.cc ${SOFTBENCH_SOURCE_DIR}/apps/flag_checks.cc
  LIBS softbench::learning softbench::dataset softbench::report CLI11::CLI11)
# The vision subcommands, in-process (apps/cmd_vision.cc compiled in).
softbench_add_test(apps_vision_cli_test
  SOURCES vision_cli_test.cc ${SOFTBENCH_SOURCE_DIR}/apps/cmd_vision.cc ${SOFTBENCH_SOURCE_DIR}/apps/vision_options.cc
    ${SOFTBENCH_SOURCE_DIR}/apps/stop_signal.cc ${SOFTBENCH_SOURCE_DIR}/apps/flag_checks.cc
  LIBS softbench::vision softbench::dataset CLI11::CLI11 nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# CLI11's parse errors reworded (apps/parse_errors.cc compiled in).
softbench_add_test(apps_parse_errors_test
  SOURCES parse_errors_test.cc ${SOFTBENCH_SOURCE_DIR}/apps/parse_errors.cc LIBS softbench::common CLI11::CLI11)
# softbench_add_program_test(NAME SOURCES ... [LIBS ...]): a test that runs the built `softbench`
# program (so it is built first), labelled sim (the program simulates); linked with softbench::common
# and nlohmann_json (tests/apps/cli_runner.h, the JSON outputs) and LIBS.
function(softbench_add_program_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  softbench_add_test(${name} SOURCES ${ARG_SOURCES}
    LIBS softbench::common nlohmann_json::nlohmann_json ${ARG_LIBS} LABELS sim)
  add_dependencies(${name} softbench)
endfunction()
if(SOFTBENCH_BUILD_SIM)
  # generate and scenes through the real program (exit codes, messages).
  softbench_add_program_test(apps_generate_cli_test SOURCES generate_cli_test.cc)
  # compare through the real program: generate, track, train a tiny model, then compare (~1 min).
  softbench_add_program_test(apps_compare_cli_test SOURCES compare_cli_test.cc LIBS softbench::learning)
  # Every row of docs/bad-input.md through the real program (the test reads the table).
  softbench_add_program_test(apps_bad_input_cli_test SOURCES bad_input_cli_test.cc
    LIBS softbench::dataset softbench::learning ${OpenCV_LIBS})
  # Every output flag of every command pointed at that command's inputs: refused, inputs unchanged.
  softbench_add_program_test(apps_output_safety_cli_test SOURCES output_safety_cli_test.cc LIBS softbench::dataset)
  # Sweeps, determinism and faults through the real program (kills it mid-run; uses GNU parallel).
  softbench_add_program_test(apps_sweep_cli_test SOURCES sweep_cli_test.cc)
  # The same sweep on a real one-node Slurm (daemons started by the test) and with GNU parallel, a
  # shard killed and requeued / resumed in each: byte-identical to a serial run (~20-30 s; root only,
  # skipped when Slurm, munge or parallel is missing). Normal tree only: scripts/test leaves label
  # slurm out of the ASan run (docs/testing.md).
  add_test(NAME sweep_slurm
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm_test.sh $<TARGET_FILE:softbench> ${SOFTBENCH_SOURCE_DIR})
  set_tests_properties(sweep_slurm PROPERTIES LABELS "sweep;slurm" SKIP_RETURN_CODE 77 TIMEOUT 300)
  # Real recordings: import (folder, video, damaged video), then track, train and predict on one.
  softbench_add_program_test(apps_import_cli_test SOURCES import_cli_test.cc LIBS softbench::dataset ${OpenCV_LIBS})
  # Integrity: manifest.sha256, verify, a damaged --resume, a damaged sweep job.
  softbench_add_program_test(apps_verify_cli_test SOURCES verify_cli_test.cc)
  softbench_add_program_test(apps_fault_cli_test SOURCES fault_cli_test.cc)
  # regress through the real program: bad suite/baseline files, determinism, a worsened tracker (~1 min).
  softbench_add_program_test(apps_regress_cli_test SOURCES regress_cli_test.cc)
  # softbench report through the real program: a simulated dataset with results, a recording, bad input.
  # material through the real program: its curve, gnuplot script and plot (~4 s).
  softbench_add_program_test(apps_material_cli_test SOURCES material_cli_test.cc LIBS ${OpenCV_LIBS})
  # stress through the real program: a two-level sweep (~5 s).
  softbench_add_program_test(apps_stress_cli_test SOURCES stress_cli_test.cc)
  # export through the real program: JPEG folder, lossless video tracked like the dataset (~5 s).
  softbench_add_program_test(apps_export_cli_test SOURCES export_cli_test.cc)
  softbench_add_program_test(apps_report_cli_test SOURCES report_cli_test.cc LIBS softbench::dataset)
  # The ci accuracy suite against its committed baseline (docs/regress.md); scripts/test runs it.
  add_test(NAME regress_ci
    COMMAND softbench regress ${SOFTBENCH_SOURCE_DIR}/suites/ci.json --quiet
      --cache ${CMAKE_BINARY_DIR}/regress_cache --junit ${CMAKE_BINARY_DIR}/regress_ci.junit.xml)
  set_tests_properties(regress_ci PROPERTIES LABELS regress TIMEOUT 1200)
  # softbench report in headless Chromium: every image decoded, no script error, a screenshot
  # (build/report_browser_screenshot.png); skipped when no Chromium is installed. Normal tree only:
  # scripts/test leaves label browser out of the ASan run (docs/testing.md).
  add_test(NAME report_browser
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh $<TARGET_FILE:softbench> ${CMAKE_BINARY_DIR}/report_browser_screenshot.png)
  set_tests_properties(report_browser PROPERTIES LABELS "browser" SKIP_RETURN_CODE 77 TIMEOUT 180)
endif()
