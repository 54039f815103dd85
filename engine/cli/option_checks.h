#pragma once
// CLI11 validators for numeric options, for every subcommand. CLI11's own Range,
// PositiveNumber and NonNegativeNumber compare with `<` and so let NaN through (`--png-period
// nan` once wrote 922 PNGs), and an unsigned option reads "-1" as 2^64 - 1. These reject NaN and
// infinities by writing each test as !(lo <= x && x <= hi), and reject a sign on unsigned
// integers. Use them instead of CLI11's numeric checks:
//   app.add_option("--noise", noise_)->check(cli::non_negative());
//   app.add_option("--period", period_)->check(cli::integer_in(1, 1000));
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace shelfplan::cli {

// A finite number in [lo, hi] ((lo, hi] when lo_open).
CLI::Validator number_in(double lo, double hi, bool lo_open = false);
CLI::Validator positive();      // finite, > 0
CLI::Validator non_negative();  // finite, >= 0
CLI::Validator finite();        // any finite number

// An integer written in decimal digits (an optional '-' only when lo < 0) in [lo, hi].
CLI::Validator integer_in(int64_t lo, int64_t hi);
// Digits only, no sign, fits in uint64 (for --seed and counts stored unsigned).
CLI::Validator unsigned_integer();

// The frame's net under every command (main.cpp runs it after parsing): any FLOAT option given
// a non-finite value (nan, inf) and any UINT option given a signed value ("-1" would wrap to
// 2^64 - 1) is an InputError naming the option, whatever checks the command declared.
void check_numeric_results(const CLI::App& app);

// A name from the solver registry (`shelfplan solvers`) or "auto"; the message lists them.
CLI::Validator known_solver();

}  // namespace shelfplan::cli
