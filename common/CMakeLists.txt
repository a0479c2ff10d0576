softbench_library(common
  SOURCES atomic_output.cc content_hash.cc csv.cc gnuplot_plot.cc input_file.cc json_fields.cc json_input.cc number_list.cc output_guard.cc progress_bar.cc
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json TBB::tbb Threads::Threads)
