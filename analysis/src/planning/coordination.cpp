// SPDX-License-Identifier: MIT
#include <collmap/analysis/planning/coordination.hpp>

#include "pair/motion_oracle_internal.hpp"
#include "pair/reason_text_internal.hpp"

#include <collmap/analysis/avoidance/speed_reduction.hpp>
#include <collmap/analysis/avoidance/time_delay.hpp>
#include <collmap/analysis/avoidance/translation.hpp>
#include <collmap/analysis/map/collision_box.hpp>
#include <collmap/analysis/map/tlvstc.hpp>
#include <collmap/core/delayed_timing.hpp>
#include <collmap/paths/translated_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace collmap::analysis {

namespace {

using internal::reason_number;

// The region grown by one sample on either side and by `ds` in s: a timing that avoids it at
// the samples keeps away from the true region between samples too, unless bodies slide past
// each other (the certificate decides).
CollisionRegion dilated(const CollisionRegion& region, double ds) {
  std::vector<IntervalSet> out(region.size());
  for (std::size_t k = 0; k < region.size(); ++k) {
    for (std::size_t j = (k == 0 ? 0 : k - 1); j <= k + 1 && j < region.size(); ++j) {
      for (const Interval& i : region.at(j).intervals()) {
        out[k].add(std::max(0.0, i.lo - ds), std::min(region.low_length(), i.hi + ds));
      }
    }
  }
  return CollisionRegion(region.grid(), region.low_length(), std::move(out));
}

// Why a scenario cannot hold `timing` (collmap plan writes every accepted timing into
// resolved.yaml), or nullopt when it can.
std::optional<std::string> unwritable(const Timing& timing) {
  if (profile_spec(timing, ProfileSpec{})) return std::nullopt;
  return std::string("a scenario cannot hold its timing: only a trapezoidal or a servo profile, "
                     "each with a start delay");
}

// A candidate motion for the low robot, before acceptance.
struct Candidate {
  MethodOutcome outcome;
  paths::PathPtr path;
  std::shared_ptr<const Timing> timing;
  double delay = 0.0;
  Vec2 translation = Vec2::Zero();
  Certificate certificate;
};

class Resolver {
 public:
  Resolver(const Robot& low, const Surroundings& around, double period, const LimitsSpec& limits,
           const AnalysisOptions& options)
      : low_(low), own_(low.motion_timing()), around_(around), period_(period), limits_(limits),
        options_(options), grid_(period, end_time()) {}

  // The low robot's own timing: every method starts from it.
  const std::shared_ptr<const Timing>& own() const { return own_; }

  const TimeGrid& grid() const { return grid_; }

  Certificate certify(const paths::PathPtr& path, const std::shared_ptr<const Timing>& timing,
                      std::optional<double> look_first = std::nullopt) const {
    return certify_among(low_, paths::Trajectory(path, timing, low_.heading), around_, period_,
                         options_, look_first);
  }

  double lateness(const Timing& t) const { return t.arrival_time() - own_->arrival_time(); }

  const CollisionRegion& region() {
    if (!region_) region_ = region_among(low_, *low_.path, around_, grid_, options_);
    return *region_;
  }

  // The region grown by one sample and by the top speed (the limit, or the own timing's when it
  // is faster) times the period in s: timings that avoid it keep away from the true region
  // between samples too, so they usually certify at once.
  const CollisionRegion& safe_region() {
    const double speed = std::max(low_.profile->vmax(), own_->max_speed());
    if (!safe_region_) safe_region_ = dilated(region(), speed * period_);
    return *safe_region_;
  }

  Candidate delay() {
    Candidate c;
    c.outcome.method = Method::Delay;
    c.path = low_.path;
    // On the region grown by a sample and vmax * period (see dilated), so that it usually
    // certifies at once; then the next few servo multiples.
    const MinimalDelay md = minimal_delay(safe_region(), *own_, limits_.max_delay);
    if (!md.delay) return reject(c, md.reason);
    for (int extra = 0; extra <= 5; ++extra) {
      const double d = *md.delay + extra * period_;
      if (d > limits_.max_delay + 1e-12) break;
      const std::shared_ptr<const Timing> timing = delayed(own_, d);
      if (auto why = unwritable(*timing)) return reject(c, *why);
      const Certificate cert = certify(c.path, timing);
      if (cert.certified) {
        c.timing = timing;
        c.delay = d;
        c.certificate = cert;
        return accept(c, d, "start " + reason_number(d) + " s later");
      }
    }
    return reject(c, "the minimal delay " + reason_number(*md.delay) +
                         " s and the 5 servo periods after it touch between samples");
  }

  Candidate speed() {
    Candidate c;
    c.outcome.method = Method::SpeedReduction;
    c.path = low_.path;
    const SpeedReduction sr = reduce_speed(safe_region(), own_, *low_.profile, nullptr);
    if (!sr.found) return reject(c, sr.reason);
    if (auto why = unwritable(*sr.timing)) return reject(c, *why);
    const double late = lateness(*sr.timing);
    if (late > limits_.max_delay) {
      return reject(c, "arrives " + reason_number(late) + " s late, more than max_delay " +
                           reason_number(limits_.max_delay) + " s");
    }
    c.timing = sr.timing;
    c.certificate = certify(c.path, c.timing);
    if (!c.certificate.certified) {
      return reject(c, "not certified between samples (clearance " +
                           reason_number(c.certificate.min_clearance) + " m)");
    }
    return accept(c, late, "slows down along the path, arrives " + reason_number(late) + " s late");
  }

  Candidate translate(Method method, const Vec2& dir, const std::optional<double>& d) {
    Candidate c;
    c.outcome.method = method;
    c.timing = own_;
    if (auto why = unwritable(*c.timing)) return reject(c, *why);
    if (!d) {
      return reject(c, "no collision-free translation up to " + reason_number(limits_.max_translation) +
                           " m");
    }
    // Sample-exact exit; pushed on by 1, 2, 4 ... 32 mm until certified, each try looking first
    // where the last one touched.
    std::optional<double> touched_at;
    for (const double dist : internal::certification_pushes(*d, limits_.max_translation)) {
      const Vec2 delta = dist * dir;
      paths::PathPtr moved = paths::translate(low_.path, Vec3(delta.x(), delta.y(), 0.0));
      if (around_.workspace) {
        if (auto why = workspace_violation(low_, *moved, *around_.workspace)) return reject(c, *why);
      }
      const Certificate cert = certify(moved, c.timing, touched_at);
      touched_at = cert.at_time;
      if (cert.certified) {
        c.path = moved;
        c.translation = delta;
        c.certificate = cert;
        return accept(c, dist / low_.profile->vmax(),
                      "path moved by " + reason_number(dist) + " m along (" + reason_number(dir.x()) + ", " +
                          reason_number(dir.y()) + ")");
      }
    }
    return reject(c, "the translation of " + reason_number(*d) +
                         " m and up to 32 mm beyond it touch between samples");
  }

  std::vector<Candidate> translations() {
    internal::MotionOracle oracle(low_, around_, grid_, own_);
    const double step = options_.translation_step;
    const double limit = limits_.max_translation;
    std::vector<Candidate> out;
    // The four cases, with directions from the robot above that is met first.
    const std::optional<std::size_t> first = first_high_met();
    const std::optional<CollisionBox> box = collision_box(region());
    if (first && box) {
      const std::array<Vec2, 4> dirs =
          translation_directions(around_.higher[*first]->trajectory(), *low_.path, *box);
      for (std::size_t i = 0; i < 4; ++i) {
        out.push_back(translate(translation_case(static_cast<int>(i) + 1), dirs[i],
                                oracle.ray_exit(dirs[i], limit, step)));
      }
    }
    const auto best = oracle.shortest_exit(limit, step);
    out.push_back(translate(Method::OptimalTranslation, best ? best->first : Vec2(1.0, 0.0),
                            best ? std::optional<double>(best->second) : std::nullopt));
    return out;
  }

  Candidate plan(const Fallback& fallback) {
    Candidate c;
    c.outcome.method = Method::SpaceTimePlan;
    if (!fallback) return reject(c, "no fallback planner configured");
    std::string why;
    const double latest = own_->arrival_time() + limits_.max_delay;
    std::optional<FallbackMotion> m = fallback(low_, around_, period_, latest, why);
    if (!m) return reject(c, why.empty() ? "the planner found no motion" : why);
    c.path = m->path;
    c.timing = m->timing;
    if (auto w = unwritable(*c.timing)) return reject(c, *w);
    if (c.timing->start_time() < own_->start_time() - 1e-9) {
      return reject(c, "the planned motion starts at " + reason_number(c.timing->start_time()) +
                           " s, before the robot's own timing starts (" +
                           reason_number(own_->start_time()) + " s)");
    }
    if (around_.workspace) {
      if (auto w = workspace_violation(low_, *c.path, *around_.workspace)) return reject(c, *w);
    }
    const double late = lateness(*c.timing);
    if (late > limits_.max_delay) {
      return reject(c, "arrives " + reason_number(late) + " s late, more than max_delay " +
                           reason_number(limits_.max_delay) + " s");
    }
    c.certificate = certify(c.path, c.timing);
    if (!c.certificate.certified) {
      return reject(c, "the planned motion is not certified (clearance " +
                           reason_number(c.certificate.min_clearance) + " m)");
    }
    const double extra = std::max(0.0, c.path->length() - low_.path->length());
    return accept(c, late + extra / low_.profile->vmax(),
                  m->planner + ": a new path " + reason_number(extra) + " m longer, arrives " +
                      reason_number(late) + " s late");
  }

 private:
  double end_time() const {
    double t = low_.motion_timing()->arrival_time();
    for (const Robot* h : around_.higher) t = std::max(t, h->motion_timing()->arrival_time());
    return t;
  }

  // The robot above whose region the original timing meets first.
  std::optional<std::size_t> first_high_met() const {
    std::optional<std::size_t> best;
    std::size_t best_k = std::numeric_limits<std::size_t>::max();
    for (std::size_t i = 0; i < around_.higher.size(); ++i) {
      Surroundings one{{around_.higher[i]}, nullptr, std::nullopt};
      const CollisionRegion r = region_among(low_, *low_.path, one, grid_, options_);
      const auto k = first_collision(r, *own_);
      if (k && *k < best_k) {
        best_k = *k;
        best = i;
      }
    }
    return best;
  }

  Candidate& reject(Candidate& c, const std::string& why) {
    c.outcome.accepted = false;
    c.outcome.reason = why;
    return c;
  }
  Candidate& accept(Candidate& c, double cost, const std::string& what) {
    c.outcome.accepted = true;
    c.outcome.cost = cost;
    c.outcome.reason = what;
    return c;
  }

  const Robot& low_;
  const std::shared_ptr<const Timing> own_;
  const Surroundings& around_;
  double period_;
  const LimitsSpec& limits_;
  const AnalysisOptions& options_;
  TimeGrid grid_;
  std::optional<CollisionRegion> region_, safe_region_;
};

void adopt(Resolution& r, const Candidate& c, const std::string& why) {
  r.resolved = true;
  r.method = c.outcome.method;
  r.reason = why;
  r.path = c.path;
  r.timing = c.timing;
  r.delay = c.delay;
  r.translation = c.translation;
  r.cost = c.outcome.cost;
  r.certificate = c.certificate;
}

}  // namespace

Resolution resolve_robot(const Robot& low, const Surroundings& around, double period,
                         Policy policy, const LimitsSpec& limits, const AnalysisOptions& options,
                         const Fallback& fallback) {
  Resolver resolver(low, around, period, limits, options);
  Resolution out;
  out.path = low.path;
  out.timing = resolver.own();
  out.collided = collides(resolver.region(), *out.timing);
  if (around.workspace) {
    if (auto why = workspace_violation(low, *low.path, *around.workspace)) {
      out.reason = "the original path leaves the workspace: " + *why;
      out.certificate = resolver.certify(low.path, out.timing);
      // Only a new path can help.
      const Candidate c = resolver.plan(fallback);
      out.outcomes.push_back(c.outcome);
      if (c.outcome.accepted) adopt(out, c, "the original path leaves the workspace");
      return out;
    }
  }
  if (!out.collided) {
    out.certificate = resolver.certify(low.path, out.timing);
    if (out.certificate.certified) {
      out.resolved = true;
      out.method = Method::None;
      out.reason = "no collision: the original trajectory is certified collision-free";
      return out;
    }
  }

  std::vector<Candidate> tried;
  switch (policy) {
    case Policy::Delay: tried.push_back(resolver.delay()); break;
    case Policy::Speed: tried.push_back(resolver.speed()); break;
    case Policy::Translate: {
      std::vector<Candidate> t = resolver.translations();
      t.pop_back();  // the four cases only
      tried = std::move(t);
      break;
    }
    case Policy::Optimal: tried.push_back(resolver.translations().back()); break;
    case Policy::Auto: {
      tried.push_back(resolver.delay());
      tried.push_back(resolver.speed());
      for (Candidate& c : resolver.translations()) tried.push_back(std::move(c));
      break;
    }
  }
  const Candidate* best = nullptr;
  for (const Candidate& c : tried) {
    out.outcomes.push_back(c.outcome);
    if (c.outcome.accepted && (best == nullptr || c.outcome.cost < best->outcome.cost)) best = &c;
  }
  if (best != nullptr) {
    const std::string why =
        (policy == Policy::Auto ? "least cost (" + reason_number(best->outcome.cost) + " s) of " +
                                      std::to_string(tried.size()) + " methods"
                                : std::string("policy ") + to_string(policy)) +
        ": " + best->outcome.reason;
    adopt(out, *best, why);
    return out;
  }
  const Candidate c = resolver.plan(fallback);
  out.outcomes.push_back(c.outcome);
  if (c.outcome.accepted) {
    adopt(out, c, "no collision-map method was accepted: " + c.outcome.reason);
  } else {
    out.reason = "no method was accepted";
    out.certificate = resolver.certify(low.path, out.timing);
  }
  return out;
}

ScenarioAnalysis analyze_scenario(const Scenario& scenario, const AnalysisOptions& options,
                                  const Fallback& fallback) {
  return analyze_scenario(scenario, make_world(scenario), options, fallback);
}

ScenarioAnalysis analyze_scenario(const Scenario& scenario, const World& world,
                                  const AnalysisOptions& options, const Fallback& fallback) {
  ScenarioAnalysis out = analyze_scenario(scenario, world, options);
  if (!fallback) return out;
  const std::vector<Robot>& robots = world.robots;
  const std::vector<Obstacle>& obstacles = world.obstacles;
  for (PairAnalysis& p : out.pairs) {
    if (p.chosen.method) continue;
    const LimitsSpec& limits = scenario.robots[p.low].limits;
    const Surroundings around{{&robots[p.high]}, &obstacles, scenario.workspace};
    AnalysisOptions o = options;
    o.region.tolerance = scenario.tolerance;
    Resolver resolver(robots[p.low], around, scenario.servo_period, limits, o);
    const Candidate c = resolver.plan(fallback);
    p.chosen.outcomes.push_back(c.outcome);
    if (!c.outcome.accepted) continue;
    p.chosen.method = c.outcome.method;
    p.chosen.cost = c.outcome.cost;
    p.chosen.reason = "no collision-map method was accepted: " + c.outcome.reason;
    p.chosen.path = c.path;
    p.chosen.timing = c.timing;
    p.chosen.certificate = c.certificate;
  }
  return out;
}

}  // namespace collmap::analysis
