#pragma once
// Range checks of numeric command-line flags, shared by every subcommand.
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

namespace softbench::apps {

// Accepts a finite number in [min, max]. CLI::Range is not enough: every comparison with NaN is
// false, so it lets "nan" through, and "inf" passes an unbounded side.
CLI::Validator FiniteIn(double min, double max);

// --size WIDTHxHEIGHT -> {width, height}, or InputError "--size TEXT: expected WIDTHxHEIGHT, e.g. 320x240".
std::pair<int, int> ParseSizeFlag(const std::string& text);

}  // namespace softbench::apps
