// SPDX-License-Identifier: MIT
// apps/cli: the command line: parsing, one file per subcommand, output files.
#pragma once

#include <functional>
#include <iosfwd>

namespace CLI {
class App;
}

namespace collmap::cli {

/// Adds `compare [SCENARIO...] [--generate N --seed S --family F] [--planners A,B]
/// [--time-limit S] [--jobs N] [--shard I/N] [--out DIR]` to app: every collision-map method and
/// the OMPL planners on each scenario (see compare_study.hpp), written to DIR/results.csv,
/// DIR/benchmark.log (OMPL's benchmark log format), DIR/compute_time.svg, DIR/arrival_time.svg
/// and, for generated studies, the scenario files DIR/scenarios/<name>.yaml; a summary on out.
/// With --shard I/N only the I-th of N contiguous blocks of the scenarios runs (indices
/// [(I-1) M / N, I M / N) of M); shard 1 writes the CSV header, the others none, so the shards'
/// CSVs concatenated in shard order are the whole study's CSV (collmap rows equal but for
/// compute_time_s, which is measured). Each shard's benchmark.log is a log of its own; give
/// ompl_benchmark_statistics all of them. A progress bar goes to err when err is standard error
/// on a terminal. When the subcommand is parsed, select receives the function that runs it.
void add_compare_command(CLI::App& app, std::function<void(std::function<int()>)> select,
                         std::ostream& out, std::ostream& err);

}  // namespace collmap::cli
