// SPDX-License-Identifier: MIT
// analysis/pair: a low robot against those above it: pair analysis and the choice of avoidance.
#pragma once

#include <collmap/analysis/regions/general_region.hpp>

#include <cstddef>
#include <functional>
#include <string>

namespace collmap::analysis {

/// How far a long computation is: `done` of `total` steps of `stage` ("pairs", "robots",
/// "final check", ...).
struct Progress {
  std::string stage;      //!< what is being counted
  std::size_t done = 0;   //!< steps finished
  std::size_t total = 0;  //!< steps in all
};

/// Called with the progress of a long computation, from one thread at a time (the library
/// serializes the calls; it may be a worker thread). Must not throw. Empty: no reports.
using ProgressCallback = std::function<void(const Progress&)>;

/// Options of a pair analysis.
struct AnalysisOptions {
  double max_translation = 10.0;  //!< m, largest translation searched
  double max_delay = 3600.0;      //!< s, largest delay searched
  double certificate_tolerance = 1e-6;  //!< m, accuracy of min_clearance (disc pairs)
  /// m, accuracy of min_clearance for pairs checked with FCL distance queries (meshes, boxes...)
  double query_certificate_tolerance = 1e-4;
  /// Clearance evaluations one certificate may make with FCL queries.
  long query_certificate_evaluations = 6000;
  int certified_substeps = 8;  //!< sub-samples per period for the certified translations
  /// s: first step of the continuous-time checks of several robots (certify_among), refined
  /// where the clearance bound needs it (the result does not depend on it, only the work
  /// does); 0 = the servo period.
  double certificate_step = 0.0;
  GeneralRegionOptions region;  //!< the general region builder's options (non-disc pairs)
  /// m: step of the translation searches of non-disc pairs (a free pocket of A narrower than
  /// this along a search ray may be missed; the ends found are refined to 1e-4 m).
  double translation_step = 5e-3;
  /// Progress of analyze_scenario (pairs analysed) and of the areas (pairs); empty: none.
  ProgressCallback progress;
};

}  // namespace collmap::analysis
