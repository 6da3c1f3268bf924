// SPDX-License-Identifier: MIT
#include <collmap/analysis/pair/chosen_avoidance.hpp>

#include "pair/reason_text_internal.hpp"

#include <collmap/analysis/pair/pair_analysis.hpp>
#include <collmap/analysis/pair/surroundings.hpp>
#include <collmap/paths/translated_path.hpp>

#include <algorithm>
#include <ostream>
#include <stdexcept>
#include <string>

namespace collmap::analysis {

namespace {

using internal::reason_number;

}  // namespace

const char* to_string(Method method) {
  switch (method) {
    case Method::None: return "none";
    case Method::Delay: return "delay";
    case Method::SpeedReduction: return "speed_reduction";
    case Method::TranslationCase1: return "translation_case1";
    case Method::TranslationCase2: return "translation_case2";
    case Method::TranslationCase3: return "translation_case3";
    case Method::TranslationCase4: return "translation_case4";
    case Method::OptimalTranslation: return "optimal_translation";
    case Method::SpaceTimePlan: return "space_time_plan";
  }
  return "unknown";
}

std::ostream& operator<<(std::ostream& out, Method method) { return out << to_string(method); }

Method translation_case(int which) {
  switch (which) {
    case 1: return Method::TranslationCase1;
    case 2: return Method::TranslationCase2;
    case 3: return Method::TranslationCase3;
    case 4: return Method::TranslationCase4;
  }
  throw std::invalid_argument("translation_case: expected a case 1..4, got " +
                              std::to_string(which));
}

ChosenAvoidance choose_avoidance(const PairAnalysis& pair, const Robot& low, Policy policy,
                                 const LimitsSpec& limits,
                                 const std::optional<WorkspaceSpec>& workspace) {
  ChosenAvoidance out;
  if (!pair.collides && pair.certificate.certified) {
    out.method = Method::None;
    out.reason = "no collision: the original trajectory is certified collision-free";
    return out;
  }
  const double vmax = low.profile->vmax();
  const double arrival = low.motion_timing()->arrival_time();
  auto outcome = [](Method method, bool ok, double cost, std::string why) {
    return MethodOutcome{method, ok, cost, std::move(why)};
  };
  auto late = [&](double a) { return a - arrival; };
  std::vector<MethodOutcome> tried;
  const bool all = policy == Policy::Auto;
  if (all || policy == Policy::Delay) {
    const DelayAvoidance& d = pair.delay;
    if (!d.minimal) {
      tried.push_back(outcome(Method::Delay, false, 0.0, d.reason));
    } else if (*d.minimal > limits.max_delay) {
      tried.push_back(outcome(Method::Delay, false, 0.0,
                              "needs " + reason_number(*d.minimal) + " s, more than max_delay " +
                                  reason_number(limits.max_delay) + " s"));
    } else if (!d.certificate || !d.certificate->certified) {
      tried.push_back(outcome(Method::Delay, false, 0.0, "the minimal delay touches between samples"));
    } else {
      tried.push_back(outcome(Method::Delay, true, *d.minimal, "start " + reason_number(*d.minimal) + " s later"));
    }
  }
  if (all || policy == Policy::Speed) {
    const SpeedReduction& sr = pair.speed_reduction;
    if (!sr.found) {
      tried.push_back(outcome(Method::SpeedReduction, false, 0.0, sr.reason));
    } else if (late(sr.arrival_time) > limits.max_delay) {
      tried.push_back(outcome(Method::SpeedReduction, false, 0.0,
                              "arrives " + reason_number(late(sr.arrival_time)) +
                                  " s late, more than max_delay " + reason_number(limits.max_delay) + " s"));
    } else if (!pair.speed_reduction_certificate || !pair.speed_reduction_certificate->certified) {
      tried.push_back(outcome(Method::SpeedReduction, false, 0.0,
                              "the speed reduction touches between samples"));
    } else {
      tried.push_back(outcome(Method::SpeedReduction, true, late(sr.arrival_time),
                              "slows down along the path, arrives " + reason_number(late(sr.arrival_time)) +
                                  " s late"));
    }
  }
  auto translation = [&](Method method, const std::optional<Vec2>& delta,
                         const std::string& none) {
    if (!delta) return outcome(method, false, 0.0, none);
    const double d = delta->norm();
    if (d > limits.max_translation) {
      return outcome(method, false, 0.0,
                     "needs " + reason_number(d) + " m, more than max_translation " +
                         reason_number(limits.max_translation) + " m");
    }
    if (workspace) {
      const paths::PathPtr moved = paths::translate(low.path, Vec3(delta->x(), delta->y(), 0.0));
      if (auto why = workspace_violation(low, *moved, *workspace)) return outcome(method, false, 0.0, *why);
    }
    return outcome(method, true, d / vmax,
                   "path moved by " + reason_number(d) + " m along (" + reason_number(delta->x() / std::max(d, 1e-300)) +
                       ", " + reason_number(delta->y() / std::max(d, 1e-300)) + ")");
  };
  if (all || policy == Policy::Translate) {
    for (const TranslationAvoidance& t : pair.translations) {
      const Method name = translation_case(static_cast<int>(t.which));
      std::optional<Vec2> delta;
      if (t.certified_distance) delta = *t.certified_distance * t.direction;
      tried.push_back(translation(name, delta,
                                  t.exact_distance ? "no certified distance up to " +
                                                         reason_number(limits.max_translation) + " m"
                                                   : t.reason));
    }
  }
  if (all || policy == Policy::Optimal) {
    tried.push_back(translation(Method::OptimalTranslation, pair.optimal.certified_vector,
                                pair.optimal.found ? "no certified optimal translation"
                                                   : pair.optimal.reason));
  }
  const MethodOutcome* best = nullptr;
  for (const MethodOutcome& o : tried) {
    if (o.accepted && (best == nullptr || o.cost < best->cost)) best = &o;
  }
  out.outcomes = tried;
  if (best == nullptr) {
    out.reason = "no collision-map method was accepted";
    return out;
  }
  out.method = best->method;
  out.cost = best->cost;
  out.reason = (all ? "least cost (" + reason_number(best->cost) + " s) of " + std::to_string(tried.size()) +
                          " methods"
                    : std::string("policy ") + to_string(policy)) +
               ": " + best->reason;
  return out;
}

}  // namespace collmap::analysis
