# libFuzzer targets, one per reader (SOFTBENCH_BUILD_FUZZ, clang only; tests/fuzz/README.md).
# Each is also a ctest test labelled `fuzz`: every seed of its corpus once, then ~10 s of fuzzing
# (five fuzzing targets x 10 s, with fuzz_config: less smoke time in scripts/test than the four x 20 s
# before it).
# New inputs go to a scratch folder in the build tree, never into the committed corpus.
set(SOFTBENCH_FUZZ_SECONDS 10 CACHE STRING "Seconds of fuzzing per target in the ctest smoke run")

# REPLAY_ONLY: the smoke run replays the corpus without fuzzing. (fuzz_video was replay-only while
# FFmpeg 5.1's MPEG-4 heap corruption could hit the fuzzer's own process; videos are now decoded in a
# child process, vision/video_decoder_process.h, and it fuzzes like the others.)
function(softbench_add_fuzzer name)
  cmake_parse_arguments(ARG "REPLAY_ONLY" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${SOFTBENCH_WARNINGS})
  target_include_directories(${name} PRIVATE ${SOFTBENCH_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  softbench_sanitizer_defaults(${name})
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch/${name})
  set(seconds ${SOFTBENCH_FUZZ_SECONDS})
  set(runs -1)
  if(ARG_REPLAY_ONLY)
    set(seconds 0)
    set(runs 0)
  endif()
  add_test(NAME fuzz_smoke.${name}
    COMMAND sh -c "mkdir -p '${scratch}' && exec \"$0\" -max_total_time=${seconds} -runs=${runs} -timeout=10 -rss_limit_mb=2560 -print_final_stats=1 '${scratch}' '${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}'"
            $<TARGET_FILE:${name}>)
  set_tests_properties(fuzz_smoke.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

if(SOFTBENCH_BUILD_SIM)
  softbench_add_fuzzer(fuzz_scene SOURCES fuzz_scene.cc LIBS softbench::sim)
  # The suite and baseline readers: experiments/regress_suite.h.
  softbench_add_fuzzer(fuzz_config
    SOURCES fuzz_config.cc
    LIBS softbench::experiments softbench::sim softbench::vision softbench::dataset nlohmann_json::nlohmann_json
      ${OpenCV_LIBS})
  target_compile_definitions(fuzz_config PRIVATE SOFTBENCH_SOURCE_DIR="${SOFTBENCH_SOURCE_DIR}")
endif()
softbench_add_fuzzer(fuzz_dataset SOURCES fuzz_dataset.cc LIBS softbench::dataset)
softbench_add_fuzzer(fuzz_model SOURCES fuzz_model.cc LIBS softbench::learning)
softbench_add_fuzzer(fuzz_image SOURCES fuzz_image.cc LIBS softbench::vision)
softbench_add_fuzzer(fuzz_video SOURCES fuzz_video.cc LIBS softbench::vision)
